# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
"""`strider view`: the page a headless Chromium opens from disk (no errors, no network, a
3-D scene that changes with time), its embedded data against the trajectory file as h5py
reads it, older files as stick figures, run files replayed, and bad input refused."""

import base64
import io
import json
import os
import re
import subprocess
import tempfile
import unittest

import h5py
import numpy as np
from PIL import Image

from headless_chromium import Chromium

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")


def strider(*args):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=300)


def embedded(html_path):
    """The page's data block, parsed."""
    with open(html_path, encoding="utf-8") as f:
        text = f.read()
    match = re.search(r'<script type="application/json" id="strider-data">(.*?)</script>',
                      text, re.S)
    return json.loads(match.group(1))


def array(b64, dtype, shape):
    return np.frombuffer(base64.b64decode(b64), dtype=dtype).reshape(shape)


class ViewTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        # humanoid26: a random ODE-mode program, which falls within a second.
        with open(cls.path("p.txt"), "w") as f:
            f.write(strider("program", "random", "--layout", "ode", "--length", "64",
                            "--seed", "7").stdout)
        r = strider("replay", "--program", cls.path("p.txt"), "--config",
                    os.path.join(CONFIGS, "quick.toml"), "--record", cls.path("h26.h5"),
                    "--record-every", "2")
        assert r.returncode == 0, r.stderr
        # biped14: an EvoDyn-mode program with made-up reals (amplitudes, frequencies).
        with open(cls.path("e.txt"), "w") as f:
            f.write(strider("program", "random", "--layout", "evodyn", "--seed", "7").stdout)
        with open(cls.path("r.txt"), "w") as f:
            f.write("\n".join(["0.5"] * 14 + ["6.0"] * 14 + ["0.0"] * 56) + "\n")
        r = strider("replay", "--program", cls.path("e.txt"), "--reals", cls.path("r.txt"),
                    "--config", os.path.join(CONFIGS, "quick-evodyn.toml"), "--seconds", "1",
                    "--record", cls.path("b14.h5"), "--record-every", "10")
        assert r.returncode == 0, r.stderr
        # A trajectory as files were before orientations and shapes.
        with open(cls.path("h26.h5"), "rb") as src, open(cls.path("old.h5"), "wb") as dst:
            dst.write(src.read())
        with h5py.File(cls.path("old.h5"), "a") as f:
            del f["observables/body_orientations"]
            del f["shapes"]
        cls.browser = Chromium()  # scripts/setup.sh installs Debian's chromium

    @classmethod
    def path(cls, name):
        return os.path.join(cls.tmp.name, name)

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()
        cls.tmp.cleanup()

    def view(self, *args):
        out = self.path(f"view-{abs(hash(args))}.html")
        r = strider("view", *args, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out

    def scene_shot(self):
        """A screenshot of the 3-D scene's canvas only (not the plots or the clock)."""
        box = self.browser.evaluate(
            "(() => { const r = document.getElementById('scene').getBoundingClientRect();"
            " return {x: r.x, y: r.y, width: r.width, height: r.height}; })()")
        return Image.open(io.BytesIO(self.browser.screenshot(box))).convert("RGB")

    def assert_plays(self, html, t1, t2):
        """Opens the page: no errors or requests, a varied scene that differs at t1 and t2."""
        self.browser.open(html)
        self.browser.evaluate(f"strider.seek({t1})")
        first = np.asarray(self.scene_shot(), dtype=np.int16)
        self.browser.evaluate(f"strider.seek({t2})")
        second = np.asarray(self.scene_shot(), dtype=np.int16)
        self.assertEqual(self.browser.errors(), [])
        page = "file://" + os.path.abspath(html)
        self.assertEqual([u for u in self.browser.requests() if u.split("#")[0] != page], [])
        colours = len(np.unique(first.reshape(-1, 3), axis=0))
        self.assertGreater(colours, 50, "the scene is blank or nearly so")
        self.assertGreater(float(first.std()), 5.0)
        changed = np.mean(np.any(first != second, axis=2))
        self.assertGreater(changed, 0.001, "the scene does not change with time")

    def test_humanoid26_trajectory_plays_offline_with_solid_bodies(self):
        html = self.view(self.path("h26.h5"))
        self.assert_plays(html, 0.05, 0.7)
        self.assertEqual(self.browser.evaluate("strider.robots"), 1)
        hud = self.browser.evaluate("document.getElementById('hud').textContent")
        self.assertIn("humanoid26", hud)
        self.assertNotIn("stick figure", hud)

    def test_biped14_trajectory_plays(self):
        html = self.view(self.path("b14.h5"))
        self.assert_plays(html, 0.05, 0.6)
        self.assertIn("biped14", self.browser.evaluate(
            "document.getElementById('hud').textContent"))

    def test_a_time_in_the_address_opens_paused_there(self):
        html = self.view(self.path("h26.h5"))
        self.browser.open(html + "#t=0.5")
        self.assertAlmostEqual(self.browser.evaluate("strider.time()"), 0.5, places=6)

    def test_embedded_data_equals_the_trajectory_file(self):
        data = embedded(self.view(self.path("h26.h5")))
        (robot,) = data["robots"]
        with h5py.File(self.path("h26.h5"), "r") as f:
            obs = f["observables"]
            n = len(obs["body_positions/step"])
            b = len(f["body_names"])
            j = len(f["joint_names"])
            self.assertEqual(robot["samples"], n)
            self.assertEqual(robot["model"], f.attrs["model"])
            self.assertEqual(robot["body_names"], list(f["body_names"].asstr()[()]))
            self.assertEqual(robot["joint_bodies"], f["joint_bodies"][()].tolist())
            np.testing.assert_array_equal(array(robot["step"], "<i4", (n,)),
                                          obs["body_positions/step"][()])
            for key, name, shape in [
                    ("time", "centre_of_mass/time", (n,)),
                    ("centre_of_mass", "centre_of_mass/value", (n, 3)),
                    ("left_foot", "left_foot/value", (n, 3)),
                    ("right_foot", "right_foot/value", (n, 3)),
                    ("body_positions", "body_positions/value", (n, b, 3)),
                    ("joint_anchors", "joint_anchors/value", (n, j, 3)),
                    ("body_orientations", "body_orientations/value", (n, b, 4))]:
                # float32 of the file's float64: the same rounding, so equal exactly.
                np.testing.assert_array_equal(array(robot[key], "<f4", shape),
                                              obs[name][()].astype(np.float32), err_msg=key)
            np.testing.assert_array_equal(array(robot["foot_contact"], "u1", (n, 2)),
                                          obs["foot_contact/value"][()])
            shapes = f["shapes"]
            self.assertEqual([s["body"] for s in robot["shapes"]], shapes["body"][()].tolist())
            self.assertEqual([s["kind"] for s in robot["shapes"]],
                             list(shapes["kind"].asstr()[()]))
            np.testing.assert_array_equal([s["size"] for s in robot["shapes"]], shapes["size"][()])
            # Each body's orientation is a unit quaternion; the start pose is unrotated.
            q = obs["body_orientations/value"][()]
            np.testing.assert_allclose(np.linalg.norm(q, axis=2), 1.0, atol=1e-9)
            np.testing.assert_allclose(q[0, :, 0], 1.0, atol=0.05)
        self.assertEqual(json.loads(robot["result"])["termination"], "fall")

    def test_shapes_are_the_models_bodies(self):
        with h5py.File(self.path("h26.h5"), "r") as f:
            names = list(f["body_names"].asstr()[()])
            kinds = dict(zip((names[k] for k in f["shapes/body"][()]), f["shapes/kind"].asstr()[()]))
            sizes = dict(zip((names[k] for k in f["shapes/body"][()]), f["shapes/size"][()]))
        # docs/models.md: the thigh a capsule of r 0.060, length 0.3675; the pelvis a box.
        self.assertEqual(kinds["left_thigh"], "capsule")
        np.testing.assert_allclose(sizes["left_thigh"][:2], [0.060, 0.3675], atol=1e-4)
        self.assertEqual(kinds["pelvis"], "box")
        np.testing.assert_allclose(sizes["pelvis"], [0.150, 0.2865, 0.165], atol=1e-4)
        with h5py.File(self.path("b14.h5"), "r") as f:
            # biped14's upper body is one body of several shapes.
            bodies = f["shapes/body"][()]
            self.assertGreater(len(bodies), len(set(bodies.tolist())))

    def test_a_file_without_orientations_opens_as_a_stick_figure(self):
        html = self.view(self.path("old.h5"))
        (robot,) = embedded(html)["robots"]
        self.assertIsNone(robot["body_orientations"])
        self.assertEqual(robot["shapes"], [])
        self.assert_plays(html, 0.05, 0.7)
        self.assertIn("stick figure", self.browser.evaluate(
            "document.getElementById('hud').textContent"))

    def test_a_run_file_replays_its_champion_and_compare_shows_two(self):
        run = self.path("tiny.h5")
        r = strider("evolve", "--config", os.path.join(CONFIGS, "quick.toml"),
                    "--set", "run.tournaments=10", "--set", "termination.duration_s=2",
                    "--set", "population.size=8", "--out", run)
        self.assertEqual(r.returncode, 0, r.stderr)
        html = self.view(run)
        (robot,) = embedded(html)["robots"]
        with h5py.File(run, "r") as f:
            recorded = f["champion"].attrs.get("fitness") if "champion" in f else None
        result = json.loads(robot["result"])
        for key in ("fitness", "distance_m", "mean_speed_mps", "termination"):
            self.assertIn(key, result)
        if recorded is not None:
            self.assertEqual(result["fitness"], recorded)
        self.assertIn("champion of", robot["label"])
        both = self.view(run, "--compare", self.path("h26.h5"))
        self.assertEqual(len(embedded(both)["robots"]), 2)
        self.assert_plays(both, 0.05, 0.7)
        self.assertEqual(self.browser.evaluate("strider.robots"), 2)
        hud = self.browser.evaluate("document.getElementById('hud').textContent")
        self.assertIn("fitness", hud)

    def assert_refused(self, target, *args, words=()):
        out = self.path("refused.html")
        r = strider("view", target, *args, "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("strider: "), lines[0])
        for w in words:
            self.assertIn(w, lines[0])
        self.assertFalse(os.path.exists(out))

    def test_bad_input_gives_one_line_and_exit_2(self):
        text = self.path("not.h5")
        with open(text, "w") as f:
            f.write("not hdf5\n")
        self.assert_refused(text, words=["not an HDF5 file"])
        self.assert_refused(self.path("missing.h5"), words=["missing.h5"])
        other = self.path("other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = np.zeros(3)
        self.assert_refused(other, words=["other.h5"])
        broken = self.path("broken.h5")
        with open(self.path("h26.h5"), "rb") as src, open(broken, "wb") as dst:
            dst.write(src.read())
        with h5py.File(broken, "a") as f:
            del f["observables/body_positions"]
        self.assert_refused(broken, words=["body_positions"])
        with h5py.File(broken, "a") as f:
            f["observables/body_positions"] = np.zeros(1)  # back, but joints name no bodies
            f["joint_bodies"][0, 1] = 99
        self.assert_refused(broken, words=["joint_bodies", "99"])
        self.assert_refused(self.path("h26.h5"), "--deme", "1", words=["--deme"])


if __name__ == "__main__":
    unittest.main()
