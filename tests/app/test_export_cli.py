"""`strider export RUN.h5 --format text|c|json` on real runs (ODE mode, EvoDyn mode, two
ranks): what it prints is the run file's champion, and the text replays it exactly."""

import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import h5py

STRIDER = os.environ["STRIDER_BIN"]
CONFIGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "configs")
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
# Tiny but real runs, a few seconds each.
ODE = ["--set", "population.size=8", "--set", "run.tournaments=30",
       "--set", "termination.duration_s=4", "--set", "run.stats_interval=10",
       "--set", "run.checkpoint_interval=10", "--set", "population.initial_length=32"]
EVODYN = ["--config", os.path.join(CONFIGS, "quick-evodyn.toml"),
          "--set", "population.size=8", "--set", "run.generations=3",
          "--set", "termination.duration_s=4", "--set", "run.stats_interval=7",
          "--set", "run.checkpoint_interval=7", "--set", "population.initial_length=32"]
JSON_KEYS = ["file", "mode", "deme", "tournament", "id", "origin_deme", "parent_1", "parent_2",
             "fitness", "steps", "duration_s", "distance_m", "mean_speed_mps", "energy_j",
             "termination", "program", "instructions", "reals", "real_names"]
PROVENANCE = re.compile(r"# exported from (.*), deme (\d+), champion id (\d+) \(origin deme "
                        r"(\d+)\), fitness (\S+) at tournament (\d+)")
REAL_LINE = re.compile(r"# real (\S+) = (\S+)")


def strider(*args):
    return subprocess.run([STRIDER, *args], capture_output=True, text=True, timeout=600)


def real_names():
    """evodyn_real_name(j) for j = 0 … 83, as docs/episode.md names them."""
    names = [f"{p}_{i}" for p in ("A", "k", "δ") for i in range(1, 15)]
    return names + [f"c({n})" for n in names]


class ExportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.runs = {}
        for name, args in {"ode": ODE, "evodyn": EVODYN}.items():
            path = os.path.join(cls.tmp.name, name + ".h5")
            r = strider("evolve", "--out", path, *args)
            assert r.returncode == 0, r.stderr
            cls.runs[name] = path

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def export(self, *args):
        r = strider("export", *args)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")
        return r.stdout

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def refused(self, *args):
        r = strider("export", *args)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertEqual(r.stdout, "")
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("strider: "), lines[0])
        return lines[0]

    def champion(self, mode):
        """The run file's /champion as h5py reads it."""
        with h5py.File(self.runs[mode], "r") as f:
            g = f["champion"]
            return {"attrs": dict(g.attrs), "instructions": g["instructions"][()].tolist(),
                    "reals": g["reals"][()].tolist(), "config": f.attrs["config"]}

    # --format text

    def test_text_is_the_champions_program_after_where_it_came_from(self):
        for mode in ("ode", "evodyn"):
            with self.subTest(mode=mode):
                c = self.champion(mode)
                text = self.export(self.runs[mode])
                lines = text.splitlines(keepends=True)
                m = PROVENANCE.fullmatch(lines[0].rstrip("\n"))
                self.assertIsNotNone(m, lines[0])
                self.assertEqual(m.group(1), self.runs[mode])
                self.assertEqual(int(m.group(2)), int(c["attrs"]["deme"]))
                self.assertEqual(int(m.group(3)), int(c["attrs"]["id"]))
                self.assertEqual(int(m.group(4)), int(c["attrs"]["origin_deme"]))
                self.assertEqual(float(m.group(5)), float(c["attrs"]["fitness"]))
                self.assertEqual(int(m.group(6)), int(c["attrs"]["tournament"]))
                program = c["attrs"]["program"]
                self.assertTrue(program.startswith(f"# strider program\n# layout: {mode}\n"))
                rest = "".join(lines[1:])
                self.assertTrue(rest.startswith(program), rest[:200])
                # The instruction lines are /champion/instructions.
                body = [ln.split() for ln in program.splitlines() if not ln.startswith("#")]
                self.assertEqual([[int(x) for x in ln] for ln in body], c["instructions"])
                reals = rest[len(program):]
                if mode == "ode":
                    self.assertEqual(reals, "")
                    continue
                real_lines = reals.splitlines()
                self.assertEqual(real_lines[0], "# reals: the 84 reals of EvoDyn mode (A_i, k_i, "
                                 "δ_i, then their rate constants c), one a line")
                self.assertEqual(len(real_lines), 85)
                parsed = [REAL_LINE.fullmatch(ln) for ln in real_lines[1:]]
                self.assertTrue(all(parsed), real_lines[1:4])
                self.assertEqual([p.group(1) for p in parsed], real_names())
                self.assertEqual([float(p.group(2)) for p in parsed], c["reals"])

    def test_program_show_reads_the_exported_file(self):
        for mode in ("ode", "evodyn"):
            with self.subTest(mode=mode):
                path = self.write(mode + ".txt", self.export(self.runs[mode]))
                r = strider("program", "show", path)
                self.assertEqual(r.returncode, 0, r.stderr)
                n = len(self.champion(mode)["instructions"])
                self.assertTrue(r.stdout.startswith(f"# layout {mode}: {n} instructions"),
                                r.stdout[:100])

    def test_exported_text_replays_to_the_recorded_fitness_bit_for_bit(self):
        for mode in ("ode", "evodyn"):
            with self.subTest(mode=mode):
                c = self.champion(mode)
                program = self.write(mode + ".txt", self.export(self.runs[mode]))
                config = self.write(mode + ".toml", c["config"])
                # EvoDyn mode too without --reals: the file's '# real' lines are the reals.
                r = strider("replay", "--program", program, "--config", config, "--json")
                self.assertEqual(r.returncode, 0, r.stderr)
                replay = json.loads(r.stdout)
                self.assertEqual(replay["fitness"].hex(), float(c["attrs"]["fitness"]).hex())
                self.assertEqual(replay["steps"], int(c["attrs"]["steps"]))
                self.assertEqual(replay["state_hash"], "%016x" % int(c["attrs"]["state_hash"]))

    def test_reals_option_wins_over_the_files_real_lines(self):
        c = self.champion("evodyn")
        program = self.write("e.txt", self.export(self.runs["evodyn"]))
        config = self.write("e.toml", c["config"])
        zeros = self.write("zeros.txt", "0\n" * 84)
        with open(program) as f:
            plain = self.write("plain.txt",
                               "".join(ln for ln in f if not ln.startswith("# real ")))
        runs = {}
        for name, prog in (("own", program), ("plain", plain)):
            r = strider("replay", "--program", prog, "--reals", zeros, "--config", config, "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            runs[name] = json.loads(r.stdout)
        self.assertEqual(runs["own"], runs["plain"])
        self.assertEqual(runs["own"]["energy_j"], 0.0)  # no torque at all: the zeros ran
        self.assertNotEqual(runs["own"]["state_hash"], "%016x" % int(c["attrs"]["state_hash"]))

    def test_replay_names_the_file_and_line_of_a_bad_real_line(self):
        c = self.champion("evodyn")
        config = self.write("e.toml", c["config"])
        text = self.export(self.runs["evodyn"])
        lines = text.splitlines(keepends=True)
        first = next(i for i, ln in enumerate(lines) if ln.startswith("# real "))
        swapped = lines[:]
        swapped[first], swapped[first + 1] = swapped[first + 1], swapped[first]
        cases = {
            "swapped": (swapped, first + 1, "real 'A_2' where A_1 belongs"),
            "short": (lines[:-1], first + 83, "after 83 reals; EvoDyn mode needs all 84"),
            "extra": (lines + ["# real A_1 = 1\n"], len(lines) + 1, "a real after the 84"),
            "bad": (lines[:first] + ["# real A_1 = 1,5\n"] + lines[first + 1:], first + 1,
                    "A_1 = '1,5' is not a number"),
            "no equals": (lines[:first] + ["# real A_1 1.5\n"] + lines[first + 1:], first + 1,
                          "expected '# real NAME = VALUE'"),
        }
        for name, (text_lines, line, says) in cases.items():
            with self.subTest(case=name):
                path = self.write(name.replace(" ", "_") + ".txt", "".join(text_lines))
                r = strider("replay", "--program", path, "--config", config, "--json")
                self.assertEqual(r.returncode, 2, r.stdout)
                self.assertEqual(r.stdout, "")
                self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
                self.assertIn(f"strider: {path}:{line}: ", r.stderr)
                self.assertIn(says, r.stderr)
        # Without any '# real' line EvoDyn mode asks for the reals.
        plain = self.write("plain.txt", "".join(ln for ln in lines if not ln.startswith("# real ")))
        r = strider("replay", "--program", plain, "--config", config)
        self.assertEqual(r.returncode, 2)
        self.assertIn("needs the 84 reals", r.stderr)
        self.assertIn("--reals FILE", r.stderr)

    # --format c

    @unittest.skipUnless(shutil.which("cc"), "no C compiler")
    def test_c_compiles_and_its_reals_are_the_runs(self):
        for mode in ("ode", "evodyn"):
            with self.subTest(mode=mode):
                c = self.champion(mode)
                source = self.export(self.runs[mode], "--format", "c")
                path = self.write(mode + ".c", source)
                cc = subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-pedantic", "-c",
                                     path, "-o", self.path(mode + ".o")],
                                    capture_output=True, text=True, timeout=120)
                self.assertEqual(cc.returncode, 0, cc.stderr)
                self.assertEqual(cc.stderr, "", "no warnings")
                registers = 67 if mode == "ode" else 70
                self.assertIn(f"void strider_champion(double r[{registers}])", source)
                # The function is exactly program export-c's of the champion's program.
                program = self.write(mode + ".txt", c["attrs"]["program"])
                alone = strider("program", "export-c", program, "--name", "strider_champion")
                self.assertEqual(alone.returncode, 0, alone.stderr)
                self.assertTrue(source.split("\n", 1)[1].startswith(alone.stdout))
                array = re.search(r"^const double strider_champion_reals\[84\] = \{\n"
                                  r"(.*?)\};\n", source, re.S | re.M)
                if mode == "ode":
                    self.assertIsNone(array)
                    self.assertEqual(source.split("\n", 1)[1], alone.stdout)
                    continue
                entries = re.findall(r"^    (\S+), /\* (\S+) \*/$", array.group(1), re.M)
                self.assertEqual(len(entries), 84)
                self.assertEqual([float(v) for v, _ in entries], c["reals"])
                self.assertEqual([n for _, n in entries], real_names())

    def test_c_takes_a_function_name_and_checks_it(self):
        source = self.export(self.runs["evodyn"], "--format", "c", "--name", "gait")
        self.assertIn("void gait(double r[70])", source)
        self.assertIn("\nconst double gait_reals[84] = {", source)
        self.assertIn("not a C identifier", self.refused(self.runs["ode"], "--format", "c",
                                                         "--name", "2fast"))
        self.assertIn("--name goes with --format c", self.refused(self.runs["ode"], "--name", "g"))

    # --format json

    def test_json_is_the_champions_record_instructions_and_reals(self):
        for mode in ("ode", "evodyn"):
            with self.subTest(mode=mode):
                c = self.champion(mode)
                out = self.export(self.runs[mode], "--format", "json")
                self.assertEqual(out.count("\n"), 1, "one line")
                j = json.loads(out)
                self.assertEqual(list(j), JSON_KEYS)
                a = c["attrs"]
                self.assertEqual(j["file"], self.runs[mode])
                self.assertEqual(j["mode"], mode)
                for key in ("deme", "tournament", "id", "origin_deme", "parent_1", "parent_2",
                            "steps"):
                    self.assertEqual(j[key], int(a[key]), key)
                for key in ("fitness", "duration_s", "distance_m", "mean_speed_mps", "energy_j"):
                    self.assertEqual(j[key].hex(), float(a[key]).hex(), key)
                self.assertEqual(j["termination"], a["termination_name"])
                self.assertEqual(j["program"], a["program"])
                self.assertEqual(j["instructions"], c["instructions"])
                self.assertEqual(j["reals"], c["reals"])
                self.assertEqual(len(j["reals"]), 84 if mode == "evodyn" else 0)
                self.assertEqual(j["real_names"], real_names() if mode == "evodyn" else [])

    # bad input

    def test_individual_is_a_member_of_the_last_population_as_survey_lists_it(self):
        for mode in ("ode", "evodyn"):
            run = self.runs[mode]
            out = strider("survey", "--from", run, "--json")
            self.assertEqual(out.returncode, 0, out.stderr)
            episodes = json.loads(out.stdout)["episodes"]
            self.assertEqual(len(episodes), 8)
            for i in (0, 7):
                text = self.export(run, "--individual", str(i))
                self.assertIn(f", deme 0, individual {i} of the population, id ", text)
                program = self.write(f"{mode}-{i}.txt", text)
                config = self.write(f"{mode}.toml", self.champion(mode)["config"])
                r = strider("replay", "--program", program, "--config", config, "--json")
                self.assertEqual(r.returncode, 0, r.stderr)
                # The member replays to the episode survey ran for it, bit for bit.
                self.assertEqual(json.loads(r.stdout)["fitness"], episodes[i]["fitness"],
                                 (mode, i))
                j = json.loads(self.export(run, "--individual", str(i), "--format", "json"))
                self.assertEqual(j["fitness"], episodes[i]["fitness"])
                self.assertEqual(j["deme"], 0)
        self.assertIn("holds individuals 0…7", self.refused(self.runs["ode"], "--individual", "8"))
        self.assertIn("holds individuals 0…7", self.refused(self.runs["ode"], "--individual", "-1"))
        self.assertIn("has demes 0…0",
                      self.refused(self.runs["ode"], "--individual", "0", "--deme", "1"))

    def test_each_bad_input_is_one_line_and_exit_2(self):
        run = self.runs["ode"]
        self.assertIn("nope.h5", self.refused(self.path("nope.h5")))
        self.assertIn("not.h5", self.refused(self.write("not.h5", "# strider program\n")))
        # An HDF5 file that is not a run file: a trajectory.
        trajectory = self.path("traj.h5")
        program = self.write("p.txt", self.champion("ode")["attrs"]["program"])
        r = strider("replay", "--program", program, "--seconds", "0.1", "--record", trajectory)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("not a Strider run file", self.refused(trajectory))
        newer = self.path("newer.h5")
        shutil.copy(run, newer)
        with h5py.File(newer, "r+") as f:
            f.attrs["schema_version"] = 99
        self.assertIn("schema version 99 is newer", self.refused(newer))
        empty = self.path("empty.h5")
        shutil.copy(run, empty)
        with h5py.File(empty, "r+") as f:
            del f["champion"]
        self.assertEqual(self.refused(empty), f"strider: {empty} holds no champion yet")
        self.assertEqual(self.refused(run, "--deme", "1"),
                         f"strider: --deme 1: {run} has champions for demes 0…0")
        self.assertIn("--deme -1", self.refused(run, "--deme", "-1"))
        self.assertIn("--format", self.refused(run, "--format", "xml"))
        self.assertIn("RUN.h5", self.refused())
        self.assertIn(self.dir.name, self.refused(self.dir.name))

    def test_help_explains_every_format(self):
        r = strider("export", "--help")
        self.assertEqual(r.returncode, 0, r.stderr)
        help_text = " ".join(r.stdout.split())
        for says in ("text: a program file", "c: the program as a standalone C99 function",
                     "json: one line", "--deme"):
            self.assertIn(says, help_text)


@unittest.skipUnless(shutil.which("mpirun"), "Open MPI's mpirun is not installed")
class TwoDemeExportTest(unittest.TestCase):
    def test_deme_option_gives_that_demes_last_champion(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "two.h5")
            r = subprocess.run(["mpirun", "-np", "2", "--oversubscribe", STRIDER, "evolve",
                                "--out", run, *ODE], capture_output=True, text=True,
                               timeout=600, env=MPI_ENV)
            self.assertEqual(r.returncode, 0, r.stderr)
            with h5py.File(run, "r") as f:
                last = {k: f[f"demes/{k}/champions"][-1] for k in (0, 1)}
                overall = int(f["champion"].attrs["id"])
            for k in (0, 1):
                out = strider("export", run, "--deme", str(k), "--format", "json")
                self.assertEqual(out.returncode, 0, out.stderr)
                j = json.loads(out.stdout)
                self.assertEqual(j["deme"], k)
                self.assertEqual(j["id"], int(last[k]["id"]))
                self.assertEqual(j["tournament"], int(last[k]["tournament"]))
                self.assertEqual(j["fitness"], float(last[k]["fitness"]))
                program = last[k]["program"]  # h5py gives a table's strings as bytes
                self.assertEqual(j["program"], program.decode() if isinstance(program, bytes)
                                 else program)
                text = strider("export", run, "--deme", str(k))
                self.assertEqual(text.returncode, 0, text.stderr)
                self.assertIn(f", deme {k}, champion id {int(last[k]['id'])} ", text.stdout)
                self.assertTrue(text.stdout.split("\n", 1)[1].startswith(j["program"]))
            both = json.loads(strider("export", run, "--format", "json").stdout)
            self.assertEqual(both["id"], overall)
            self.assertIn(both["id"], [int(last[k]["id"]) for k in (0, 1)])


if __name__ == "__main__":
    unittest.main()
