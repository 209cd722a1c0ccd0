# SPDX-FileCopyrightText: 2026 Strider developers
# SPDX-License-Identifier: MIT
"""`strider program` end to end: the paper's LGP semantics (§3.1.3, Table 1, §3.2.3)
seen through the command line, and its errors and help.

Run by CTest with STRIDER_BIN set to the built executable:
    STRIDER_BIN=build/src/app/strider python3 -m unittest -v test_program_cli
"""

import json
import math
import os
import random
import re
import shutil
import subprocess
import tempfile
import unittest

STRIDER = os.environ.get("STRIDER_BIN", "")

ODE_CONSTANTS = {"r53": 0.001, "r54": 0.01, "r55": 0.1}
EVODYN_CONSTANTS = {"r60": 0.1, "r61": 0.01, "r62": 0.001}

# A program that writes nothing: one branch, the last instruction, so it skips nothing.
# Its eval shows the register file exactly as loaded for a run.
NO_WRITE = ["53 53 6 53"]


def setUpModule():
    if not STRIDER or not os.access(STRIDER, os.X_OK):
        raise RuntimeError("set STRIDER_BIN to the built strider executable")


def names(count):
    return [f"r{i}" for i in range(1, count + 1)]


def instructions(text):
    """The (src1, src2, op, dst) tuples of a program text."""
    lines = [line.split("#")[0].split() for line in text.splitlines()]
    return [tuple(int(field) for field in fields) for fields in lines if fields]


def sets(values):
    """--set arguments for a {name: float} dict, each value written to round-trip."""
    return [arg for name, value in values.items() for arg in ("--set", f"{name}={value!r}")]


class CliTestCase(unittest.TestCase):
    """Runs strider on program files written into a fresh temporary directory."""

    def setUp(self):
        tmp = tempfile.TemporaryDirectory(prefix="strider-test-")
        self.addCleanup(tmp.cleanup)
        self.dir = tmp.name
        self.files = 0

    def write(self, text, name=None):
        self.files += 1
        path = os.path.join(self.dir, name or f"program{self.files}.txt")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def program(self, lines, layout="ode"):
        """A program file with a '# layout:' header (none when layout is None)."""
        header = f"# layout: {layout}\n" if layout else ""
        return self.write(header + "".join(line + "\n" for line in lines))

    def strider(self, *args):
        return subprocess.run(
            [STRIDER, *args], capture_output=True, text=True, timeout=60, check=False
        )

    def ok(self, *args):
        """stdout of a run that must succeed silently on stderr."""
        result = self.strider(*args)
        self.assertEqual(result.returncode, 0, f"strider {' '.join(args)}: {result.stderr}")
        self.assertEqual(result.stderr, "")
        return result.stdout

    def eval_pairs(self, path, *args):
        """(name, value) pairs from `program eval --json`, in output order."""
        out = self.ok("program", "eval", path, "--json", *args)
        self.assertTrue(out.endswith("\n"))
        self.assertEqual(out.count("\n"), 1, "--json prints exactly one line")
        document = json.loads(out, object_pairs_hook=lambda pairs: pairs)
        self.assertEqual(len(document), 1)
        key, registers = document[0]
        self.assertEqual(key, "registers")
        return registers

    def eval(self, lines, values=None, layout="ode", extra=()):
        """The registers after one run of a hand-written program, as a dict."""
        path = self.program(lines, layout)
        args = sets(values) if values else []
        return dict(self.eval_pairs(path, *args, *extra))

    def assert_refused(self, args, *fragments):
        """Exit 2, nothing on stdout, one line on stderr starting 'strider: '."""
        result = self.strider(*args)
        self.assertEqual(result.returncode, 2, f"strider {' '.join(args)}: {result.stderr}")
        self.assertEqual(result.stdout, "")
        self.assertTrue(result.stderr.startswith("strider: "), result.stderr)
        self.assertTrue(result.stderr.endswith("\n"), result.stderr)
        self.assertEqual(result.stderr.count("\n"), 1, result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)
        return result.stderr


class OperatorTest(CliTestCase):
    """Table 1's five arithmetic operators, as IEEE doubles."""

    def test_add_sums_src1_and_src2(self):
        r = self.eval(["27 28 1 30"], {"r1": 0.1, "r2": 0.2})
        self.assertEqual(r["r30"], 0.1 + 0.2)

    def test_sub_subtracts_src2_from_src1(self):
        r = self.eval(["27 28 2 30", "28 27 2 31"], {"r1": 0.3, "r2": 0.1})
        self.assertEqual(r["r30"], 0.3 - 0.1)
        self.assertEqual(r["r31"], 0.1 - 0.3)

    def test_mul_multiplies_src1_by_src2(self):
        r = self.eval(["27 28 3 30"], {"r1": 0.1, "r2": 3.3})
        self.assertEqual(r["r30"], 0.1 * 3.3)

    def test_div_divides_src1_by_src2(self):
        r = self.eval(["27 28 4 30", "28 27 4 31"], {"r1": 1.0, "r2": 3.0})
        self.assertEqual(r["r30"], 1.0 / 3.0)
        self.assertEqual(r["r31"], 3.0)

    def test_sin_takes_the_sine_of_src1_and_ignores_src2(self):
        r = self.eval(["27 53 5 30", "27 28 5 31", "28 1 5 32"], {"r1": 0.5, "r2": 1e6})
        self.assertEqual(r["r30"], math.sin(0.5))
        self.assertEqual(r["r31"], math.sin(0.5))
        self.assertEqual(r["r32"], math.sin(1e6))

    def test_paper_example_55_51_3_42_computes_r42_as_r55_times_r51(self):
        # r51 holds the joint angle of r25 (ODE loads r27–r52 from r1–r26).
        r = self.eval(["55 51 3 42"], {"r25": 7.3})
        self.assertEqual(r["r51"], 7.3)
        self.assertEqual(r["r42"], 0.1 * 7.3)

    def test_instructions_run_in_order_each_seeing_earlier_results(self):
        r = self.eval(["27 28 1 29", "29 29 3 29", "29 27 2 30"], {"r1": 0.7, "r2": -1.9})
        r29 = (0.7 + -1.9) * (0.7 + -1.9)
        self.assertEqual(r["r29"], r29)
        self.assertEqual(r["r30"], r29 - 0.7)

    def test_destination_may_also_be_a_source(self):
        r = self.eval(["27 27 3 27", "27 53 1 27"], {"r1": 1.1})
        self.assertEqual(r["r27"], 1.1 * 1.1 + 0.001)

    def test_io_sensor_and_constant_registers_are_unchanged_by_a_run(self):
        values = {"r1": 0.25, "r26": -3.5, "r56": 9.81, "r67": -0.125}
        r = self.eval(["1 56 1 27", "26 67 3 52", "53 55 4 40"], values)
        for name, value in values.items():
            self.assertEqual(r[name], value)
        for name, value in ODE_CONSTANTS.items():
            self.assertEqual(r[name], value)
        self.assertEqual(r["r27"], 0.25 + 9.81)
        self.assertEqual(r["r52"], -3.5 * -0.125)
        self.assertEqual(r["r40"], 0.001 / 0.1)


class ProtectedDivisionTest(CliTestCase):
    """§3.1.3: a denominator exactly equal to zero gives 10^8."""

    def test_division_by_zero_gives_1e8(self):
        r = self.eval(["27 28 4 30"], {"r1": 5.0})
        self.assertEqual(r["r28"], 0.0)
        self.assertEqual(r["r30"], 1e8)

    def test_division_by_negative_zero_gives_1e8(self):
        r = self.eval(["27 28 4 30"], {"r1": 5.0, "r28": -0.0})
        self.assertEqual(math.copysign(1.0, r["r28"]), -1.0, "r28 holds -0.0")
        self.assertEqual(r["r30"], 1e8)

    def test_zero_divided_by_zero_gives_1e8(self):
        r = self.eval(["27 28 4 30"])
        self.assertEqual(r["r30"], 1e8)

    def test_negative_numerator_divided_by_zero_gives_plus_1e8(self):
        r = self.eval(["27 28 4 30"], {"r1": -5.0})
        self.assertEqual(r["r30"], 1e8)

    def test_tiny_nonzero_denominators_divide_normally(self):
        r = self.eval(["27 28 4 30", "27 29 4 31"], {"r1": 1e-3, "r2": 1e-300, "r3": 5e-324})
        self.assertEqual(r["r29"], 5e-324)
        self.assertEqual(r["r30"], 1e-3 / 1e-300)
        self.assertEqual(r["r31"], math.inf)  # 1e-3 / 5e-324 overflows, but is not 1e8

    def test_overflow_gives_non_finite_values_in_json(self):
        r = self.eval(["27 27 3 30", "30 30 2 31", "53 30 2 32"], {"r1": 1e300})
        self.assertEqual(r["r30"], math.inf)
        self.assertTrue(math.isnan(r["r31"]))
        self.assertEqual(r["r32"], -math.inf)


class BranchTest(CliTestCase):
    """Table 1's branches: a false condition skips exactly the next instruction."""

    # r27 = 2 and r28 = 1 (loaded from r1, r2); r53 + r54 = 0.011, r53 + r55 = 0.101.
    VALUES = {"r1": 2.0, "r2": 1.0}
    A = 0.001 + 0.01
    B = 0.001 + 0.1

    def run_branches(self, lines):
        return self.eval(lines, self.VALUES)

    def test_true_greater_executes_the_next_instruction(self):
        r = self.run_branches(["27 28 6 27", "53 54 1 30"])
        self.assertEqual(r["r30"], self.A)

    def test_false_greater_skips_exactly_one_instruction(self):
        r = self.run_branches(["28 27 6 27", "53 54 1 30", "53 55 1 31"])
        self.assertEqual(r["r30"], 0.0)
        self.assertEqual(r["r31"], self.B)

    def test_greater_is_false_for_equal_values(self):
        r = self.run_branches(["27 27 6 27", "53 54 1 30", "53 55 1 31"])
        self.assertEqual(r["r30"], 0.0)
        self.assertEqual(r["r31"], self.B)

    def test_less_equal_is_true_for_equal_values(self):
        r = self.run_branches(["27 27 7 27", "53 54 1 30"])
        self.assertEqual(r["r30"], self.A)

    def test_less_equal_is_true_for_smaller_and_false_for_greater(self):
        r = self.run_branches(["28 27 7 27", "53 54 1 30", "27 28 7 27", "53 55 1 31"])
        self.assertEqual(r["r30"], self.A)
        self.assertEqual(r["r31"], 0.0)

    def test_false_branch_skips_a_following_true_branch_so_the_next_instruction_runs(self):
        r = self.run_branches(["28 27 6 27", "27 28 6 27", "53 54 1 30"])
        self.assertEqual(r["r30"], self.A)

    def test_false_branch_skips_a_following_false_branch_without_evaluating_it(self):
        # The skipped branch would be false, but skipped it skips nothing.
        r = self.run_branches(["28 27 6 27", "28 27 6 27", "53 54 1 30", "53 55 1 31"])
        self.assertEqual(r["r30"], self.A)
        self.assertEqual(r["r31"], self.B)

    def test_chain_of_true_branches_executes_the_guarded_instruction(self):
        r = self.run_branches(["27 28 6 27", "28 27 7 27", "27 27 7 27", "53 54 1 30"])
        self.assertEqual(r["r30"], self.A)

    def test_true_branch_then_false_branch_skips_the_instruction_after_them(self):
        r = self.run_branches(["27 28 6 27", "28 27 6 27", "53 54 1 30", "53 55 1 31"])
        self.assertEqual(r["r30"], 0.0)
        self.assertEqual(r["r31"], self.B)

    def test_branch_as_the_last_instruction_ends_the_program(self):
        for last in ("28 27 6 27", "27 28 6 27"):  # false, true
            with self.subTest(last=last):
                r = self.run_branches(["53 54 1 30", last])
                self.assertEqual(r["r30"], self.A)

    def test_comparisons_with_nan_are_false_for_both_branches(self):
        # r29 = inf, r30 = inf - inf = NaN; NaN > 1 and NaN <= 1 are both false.
        lines = ["27 27 3 29", "29 29 2 30", "30 28 6 27", "53 54 1 31", "30 28 7 27",
                 "53 54 1 32", "53 55 1 33"]
        r = self.eval(lines, {"r1": 1e300, "r2": 1.0})
        self.assertTrue(math.isnan(r["r30"]))
        self.assertEqual(r["r31"], 0.0)
        self.assertEqual(r["r32"], 0.0)
        self.assertEqual(r["r33"], self.B)


class LayoutTest(CliTestCase):
    """The register layouts of §3.1.3 (ode, 67 registers) and §3.2.3 (evodyn, 70)."""

    def test_ode_json_has_exactly_67_registers_r1_to_r67_in_order(self):
        pairs = self.eval_pairs(self.program(NO_WRITE))
        self.assertEqual([name for name, _ in pairs], names(67))

    def test_ode_constants_r53_to_r55_are_0_001_0_01_0_1(self):
        r = self.eval(NO_WRITE)
        for name, value in ODE_CONSTANTS.items():
            self.assertEqual(r[name], value)

    def test_ode_calculation_registers_r27_to_r52_receive_the_io_values(self):
        values = {f"r{i}": 0.5 + i / 7 for i in range(1, 27)}
        r = self.eval(NO_WRITE, values)
        for i in range(1, 27):
            self.assertEqual(r[f"r{i}"], values[f"r{i}"])
            self.assertEqual(r[f"r{i + 26}"], values[f"r{i}"], f"r{i + 26} from r{i}")
        self.assertEqual(r["r27"], r["r1"])
        self.assertEqual(r["r52"], r["r26"])

    def test_ode_sensors_r56_to_r67_hold_the_values_set(self):
        values = {f"r{i}": -1.5 * i for i in range(56, 68)}
        r = self.eval(NO_WRITE, values)
        for name, value in values.items():
            self.assertEqual(r[name], value)

    def test_registers_not_set_start_at_zero(self):
        r = self.eval(NO_WRITE, {"r3": 4.0})
        for name in names(67):
            if name not in ("r3", "r29", *ODE_CONSTANTS):
                self.assertEqual(r[name], 0.0, name)

    def test_set_on_a_calculation_register_overrides_the_load(self):
        for order in (["r1=0.5", "r27=9"], ["r27=9", "r1=0.5"]):
            with self.subTest(order=order):
                path = self.program(["27 53 1 30"])
                r = dict(self.eval_pairs(path, "--set", order[0], "--set", order[1]))
                self.assertEqual(r["r1"], 0.5)
                self.assertEqual(r["r27"], 9.0)
                self.assertEqual(r["r30"], 9.0 + 0.001)

    def test_set_may_be_repeated(self):
        path = self.program(NO_WRITE)
        r = dict(self.eval_pairs(path, "--set", "r1=1", "--set", "r2=2", "--set", "r56=3", "--set=r3=4"))
        self.assertEqual([r["r1"], r["r2"], r["r56"], r["r3"]], [1.0, 2.0, 3.0, 4.0])

    def test_set_values_may_come_before_the_file(self):
        path = self.program(NO_WRITE)
        out = self.ok("program", "eval", "--set", "r1=1", "--set", "r2=2", path, "--json")
        r = json.loads(out)["registers"]
        self.assertEqual([r["r1"], r["r2"], r["r27"]], [1.0, 2.0, 1.0])

    def test_evodyn_has_70_registers_in_order(self):
        pairs = self.eval_pairs(self.program(NO_WRITE, "evodyn"))
        self.assertEqual([name for name, _ in pairs], names(70))

    def test_evodyn_zeroes_r15_to_r59_and_holds_constants_0_1_0_01_0_001(self):
        values = {f"r{i}": 1.0 + i for i in range(1, 15)}
        r = self.eval(NO_WRITE, values, layout="evodyn")
        for name, value in values.items():
            self.assertEqual(r[name], value)
        for i in range(15, 60):
            self.assertEqual(r[f"r{i}"], 0.0, f"r{i}")
        for name, value in EVODYN_CONSTANTS.items():
            self.assertEqual(r[name], value)

    def test_evodyn_sensors_r63_to_r70_hold_the_values_set(self):
        values = {f"r{i}": 0.25 * i for i in range(63, 71)}
        r = self.eval(NO_WRITE, values, layout="evodyn")
        for name, value in values.items():
            self.assertEqual(r[name], value)

    def test_evodyn_program_computes_from_constants(self):
        r = self.eval(["60 62 3 15", "1 63 1 59"], {"r1": 2.0, "r63": 0.5}, layout="evodyn")
        self.assertEqual(r["r15"], 0.1 * 0.001)
        self.assertEqual(r["r59"], 2.5)

    def test_program_without_header_runs_with_layout_option(self):
        path = self.program(["60 61 1 15"], layout=None)
        r = dict(self.eval_pairs(path, "--layout", "evodyn"))
        self.assertEqual(len(r), 70)
        self.assertEqual(r["r15"], 0.1 + 0.01)

    def test_layout_option_agreeing_with_the_header_is_accepted(self):
        path = self.program(NO_WRITE, "ode")
        self.assertEqual(len(self.eval_pairs(path, "--layout", "ode")), 67)

    def test_layout_option_contradicting_the_header_is_refused(self):
        path = self.program(NO_WRITE, "ode")
        self.assert_refused(["program", "eval", path, "--layout", "evodyn"], "evodyn")

    def test_program_without_header_or_layout_option_is_refused(self):
        path = self.program(NO_WRITE, layout=None)
        self.assert_refused(["program", "eval", path], path)

    def test_table_output_lists_each_register_with_value_and_role(self):
        path = self.program(["53 55 1 30"])
        out = self.ok("program", "eval", path, "--set", "r1=0.5", "--set", "r56=2")
        rows = [line.split(None, 2) for line in out.splitlines() if re.match(r"r\d+\s", line)]
        self.assertEqual([row[0] for row in rows], names(67))
        by_name = {row[0]: row for row in rows}
        self.assertEqual(float(by_name["r1"][1]), 0.5)
        self.assertIn("I/O", by_name["r1"][2])
        self.assertEqual(float(by_name["r30"][1]), 0.001 + 0.1)
        self.assertIn("calculation", by_name["r30"][2])
        self.assertEqual(float(by_name["r53"][1]), 0.001)
        self.assertIn("constant", by_name["r53"][2])
        self.assertEqual(float(by_name["r56"][1]), 2.0)
        self.assertIn("sensor", by_name["r56"][2])


class RoundTripTest(CliTestCase):
    """--json numbers read back as exactly the doubles the VRM holds."""

    def test_0_1_round_trips_exactly_into_r1_and_r27(self):
        path = self.program(NO_WRITE)
        out = self.ok("program", "eval", path, "--json", "--set", "r1=0.1")
        self.assertIn('"r1": 0.10000000000000001', out)  # %.17g
        r = json.loads(out)["registers"]
        self.assertEqual(r["r1"], float("0.1"))
        self.assertEqual(r["r27"], float("0.1"))

    def test_17_digit_and_extreme_values_round_trip_exactly(self):
        texts = ["0.12345678901234567", "1.0000000000000002", "-2.2250738585072014e-308",
                 "5e-324", "1.7976931348623157e308", "123456789.12345678", "-0.0"]
        path = self.program(NO_WRITE)
        args = [a for i, text in enumerate(texts, start=1) for a in ("--set", f"r{i}={text}")]
        r = dict(self.eval_pairs(path, *args))
        for i, text in enumerate(texts, start=1):
            expected = float(text)
            for name in (f"r{i}", f"r{i + 26}"):
                self.assertEqual(r[name], expected, name)
                self.assertEqual(math.copysign(1.0, r[name]), math.copysign(1.0, expected))

    def test_computed_values_round_trip_exactly(self):
        r = self.eval(["27 28 4 30", "30 55 3 31", "31 1 5 32"], {"r1": 2.0, "r2": 3.0})
        self.assertEqual(r["r30"], 2.0 / 3.0)
        self.assertEqual(r["r31"], (2.0 / 3.0) * 0.1)
        self.assertEqual(r["r32"], math.sin((2.0 / 3.0) * 0.1))


class ErrorTest(CliTestCase):
    """Bad input: exit 2, one line on stderr starting 'strider: ', nothing on stdout."""

    def test_missing_file(self):
        path = os.path.join(self.dir, "absent.txt")
        self.assert_refused(["program", "eval", path], path)
        self.assert_refused(["program", "show", path], path)
        self.assert_refused(["program", "export-c", path], path)

    def test_directory_given_as_file(self):
        for command in ("show", "eval", "export-c"):
            with self.subTest(command=command):
                self.assert_refused(["program", command, self.dir], self.dir)

    def test_bad_line_names_the_file_and_line(self):
        path = self.write("# layout: ode\n27 28 1 30\n27 28 x 30\n")
        for command in ("show", "eval", "export-c"):
            with self.subTest(command=command):
                message = self.assert_refused(["program", command, path], path)
                self.assertIn(":3:", message)

    def test_line_without_four_fields(self):
        path = self.write("# layout: ode\n\n27 28 1\n")
        self.assertIn(":3:", self.assert_refused(["program", "eval", path]))

    def test_unknown_layout_option(self):
        path = self.program(NO_WRITE, layout=None)
        self.assert_refused(["program", "eval", path, "--layout", "mujoco"], "mujoco")
        self.assert_refused(["program", "random", "--layout", "mujoco"], "mujoco")

    def test_unknown_layout_in_header(self):
        path = self.program(NO_WRITE, layout="mujoco")
        self.assert_refused(["program", "show", path], "mujoco")

    def test_register_out_of_range(self):
        path = self.program(["27 28 1 30", "68 28 1 30"])
        message = self.assert_refused(["program", "eval", path], "r68")
        self.assertIn(":3:", message)  # the header is line 1
        path = self.program(["28 71 1 30"], layout="evodyn")
        self.assert_refused(["program", "eval", path], "r71")

    def test_destination_that_is_not_a_calculation_register(self):
        for dst in ("1", "26", "53", "56", "67"):  # I/O, constant, sensor
            with self.subTest(dst=dst):
                path = self.program([f"27 28 1 {dst}"])
                self.assert_refused(["program", "eval", path], f"r{dst}")

    def test_operator_outside_1_to_7(self):
        for op in ("0", "8", "255"):
            with self.subTest(op=op):
                path = self.program([f"27 28 {op} 30"])
                self.assert_refused(["program", "eval", path], ":2:")

    def test_set_on_a_constant_register(self):
        path = self.program(NO_WRITE)
        message = self.assert_refused(["program", "eval", path, "--set", "r53=1"])
        self.assertEqual(
            message,
            "strider: --set r53: r53 is a constant register (0.001) in layout ode; "
            "--set takes I/O, sensor and calculation registers\n",
        )
        path = self.program(NO_WRITE, layout="evodyn")
        self.assert_refused(["program", "eval", path, "--set", "r60=1"], "r60", "0.1")

    def test_set_on_a_register_outside_the_layout_names_the_range(self):
        path = self.program(NO_WRITE)
        for name in ("r99", "r68", "r0", "r123456789012345678901"):
            with self.subTest(name=name):
                self.assert_refused(["program", "eval", path, "--set", f"{name}=1"],
                                    name, "r1–r67")

    def test_malformed_set(self):
        path = self.program(NO_WRITE)
        for text in ("r1", "x=1", "r1=abc", "r1=1e999", "r1=nan", "r1=inf", "r1=-inf",
                     "r1=", "=1", "r=1", "R1=1", "r1=0.5x", "r1.5=1", "r1=1,5", "r1==1"):
            with self.subTest(text=text):
                self.assert_refused(["program", "eval", path, "--set", text], "--set")

    def test_set_without_a_value(self):
        path = self.program(NO_WRITE)
        self.assert_refused(["program", "eval", path, "--set"])

    def test_same_register_set_twice(self):
        path = self.program(NO_WRITE)
        self.assert_refused(["program", "eval", path, "--set", "r1=1", "--set", "r1=2"], "r1")
        self.assert_refused(["program", "eval", path, "--set", "r1=1", "--set", "r01=1"])

    def test_unknown_option(self):
        path = self.program(NO_WRITE)
        self.assert_refused(["program", "eval", path, "--frobnicate"], "--frobnicate")
        self.assert_refused(["--frobnicate"], "--frobnicate")

    def test_unknown_subcommand(self):
        self.assert_refused(["frobnicate"], "frobnicate")
        self.assert_refused(["program", "frobnicate"], "frobnicate")

    def test_no_subcommand(self):
        self.assert_refused([])
        self.assert_refused(["program"])

    def test_missing_file_argument(self):
        for command in ("show", "eval", "export-c"):
            with self.subTest(command=command):
                self.assert_refused(["program", command], "FILE")

    def test_random_without_layout(self):
        self.assert_refused(["program", "random"], "--layout")

    def test_random_length_outside_1_to_1024(self):
        for length in ("0", "1025", "-1", "1.5", "abc", ""):
            with self.subTest(length=length):
                self.assert_refused(["program", "random", "--layout", "ode", "--length", length])

    def test_random_bad_seed(self):
        for seed in ("-1", "abc", "18446744073709551616", "1e3"):
            with self.subTest(seed=seed):
                self.assert_refused(["program", "random", "--layout", "ode", "--seed", seed])

    def test_export_c_name_that_is_not_a_c_identifier(self):
        path = self.program(NO_WRITE)
        for name in ("1abc", "a-b", "", "int", "my func", "sin", "_Reserved"):
            with self.subTest(name=name):
                self.assert_refused(["program", "export-c", path, "--name", name], f"'{name}'")


class HelpTest(CliTestCase):
    """--help and --version print to stdout and exit 0."""

    def help_text(self, *args):
        return self.ok(*args, "--help")

    def test_strider_help_explains_the_tool_and_lists_subcommands(self):
        out = self.help_text()
        self.assertIn("Linear Genetic Programming", out)
        self.assertIn("program", out)
        self.assertIn("--version", out)

    def test_version_prints_strider_0_1_0(self):
        self.assertEqual(self.ok("--version"), "strider 0.1.0\n")

    def test_program_help_lists_its_subcommands(self):
        out = self.help_text("program")
        for sub in ("show", "eval", "export-c", "random"):
            self.assertIn(sub, out)

    def test_each_program_subcommand_help_mentions_its_options(self):
        expected = {
            "show": ["FILE", "--layout", "--effective", "intron"],
            "eval": ["FILE", "--layout", "--set", "--json", "%.17g", "NaN", "Infinity"],
            "export-c": ["FILE", "--layout", "--name"],
            "random": ["--layout", "--length", "--seed", "⟨L_i⟩", "128"],
        }
        for sub, words in expected.items():
            with self.subTest(sub=sub):
                out = self.help_text("program", sub)
                for word in words:
                    self.assertIn(word, out)


class RandomProgramTest(CliTestCase):
    """`program random`: initial programs as in §2.2, valid input for every command."""

    def random_text(self, *args):
        return self.ok("program", "random", *args)

    def test_same_seed_gives_the_same_program(self):
        a = self.random_text("--layout", "ode", "--seed", "42")
        self.assertEqual(a, self.random_text("--layout", "ode", "--seed", "42"))

    def test_another_seed_gives_another_program(self):
        a = self.random_text("--layout", "ode", "--seed", "42")
        self.assertNotEqual(a, self.random_text("--layout", "ode", "--seed", "43"))

    def test_default_seed_is_1(self):
        self.assertEqual(self.random_text("--layout", "ode"),
                         self.random_text("--layout", "ode", "--seed", "1"))

    def test_text_names_its_layout_in_a_header(self):
        for layout in ("ode", "evodyn"):
            with self.subTest(layout=layout):
                text = self.random_text("--layout", layout)
                self.assertRegex(text, rf"(?m)^# layout: {layout}$")

    def test_lengths_lie_in_1_to_2_mean_minus_1(self):
        for seed in range(1, 21):
            program = instructions(self.random_text("--layout", "ode", "--length", "4",
                                                         "--seed", str(seed)))
            self.assertGreaterEqual(len(program), 1)
            self.assertLessEqual(len(program), 7)
        one = self.random_text("--layout", "ode", "--length", "1")
        self.assertEqual(len(instructions(one)), 1)
        default = instructions(self.random_text("--layout", "ode"))
        self.assertLessEqual(len(default), 255)

    def test_instructions_use_table_1_ops_and_the_layout_registers(self):
        for layout, count, calculation in (("ode", 67, range(27, 53)),
                                           ("evodyn", 70, range(15, 60))):
            with self.subTest(layout=layout):
                program = instructions(self.random_text("--layout", layout, "--length",
                                                             "256", "--seed", "7"))
                for src1, src2, op, dst in program:
                    self.assertIn(op, range(1, 8))
                    self.assertIn(src1, range(1, count + 1))
                    self.assertIn(src2, range(1, count + 1))
                    if op < 6:
                        self.assertIn(dst, calculation)

    def test_output_is_valid_input_for_show_eval_and_export_c(self):
        for layout in ("ode", "evodyn"):
            for seed in ("1", "2", "3"):
                with self.subTest(layout=layout, seed=seed):
                    path = self.write(self.random_text("--layout", layout, "--seed", seed))
                    self.assertNotEqual(self.ok("program", "show", path), "")
                    self.assertNotEqual(self.ok("program", "show", "--effective", path), "")
                    pairs = self.eval_pairs(path, "--set", "r1=0.5", "--set", "r2=-0.25")
                    self.assertEqual(len(pairs), 67 if layout == "ode" else 70)
                    self.assertIn("#include <math.h>", self.ok("program", "export-c", path))


class ListingTest(CliTestCase):
    """`program show`: the listing, with structural introns marked or left out."""

    @staticmethod
    def instruction_lines(listing):
        return [line for line in listing.splitlines() if re.match(r"\s*\d+\s", line)]

    def test_effective_listing_has_no_more_lines_than_the_full_listing(self):
        for seed in range(1, 11):
            text = self.ok("program", "random", "--layout", "ode", "--seed", str(seed))
            path = self.write(text)
            full = self.instruction_lines(self.ok("program", "show", path))
            effective = self.instruction_lines(self.ok("program", "show", "--effective", path))
            self.assertEqual(len(full), len(instructions(text)))
            self.assertLessEqual(len(effective), len(full))

    def test_overwritten_write_is_an_intron_left_out_by_effective(self):
        # r30 = r53 + r54 is overwritten before anything reads it.
        path = self.program(["53 54 1 30", "53 55 1 30"])
        full = self.instruction_lines(self.ok("program", "show", path))
        effective = self.instruction_lines(self.ok("program", "show", "--effective", path))
        self.assertEqual(len(full), 2)
        self.assertIn("intron", full[0])
        self.assertNotIn("intron", full[1])
        self.assertEqual(len(effective), 1)
        self.assertIn("r30", effective[0])

    def test_listing_reads_the_paper_example_as_r42_equals_r55_times_r51(self):
        path = self.program(["55 51 3 42"])
        listing = self.ok("program", "show", path)
        self.assertIn("r42 = r55 * r51", listing)


class ExportCTest(CliTestCase):
    """`program export-c`: a C99 function that computes what the VRM computes."""

    HANDWRITTEN = ["27 28 1 30", "27 28 2 31", "27 28 3 32", "27 28 4 33", "27 28 5 34",
                   "27 28 6 27", "53 54 1 35", "28 27 7 27", "28 27 6 27", "53 55 1 36",
                   "29 29 4 37", "27 28 7 27"]

    def setUp(self):
        super().setUp()
        self.cc = shutil.which("cc")
        if self.cc is None:
            self.skipTest("no cc on PATH")

    def compile(self, source, name="program.c", *flags):
        path = self.write(source, name)
        obj = path[:-2] + ".o"
        result = subprocess.run(
            [self.cc, "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", *flags, "-c",
             path, "-o", obj],
            capture_output=True, text=True, timeout=120, check=False)
        self.assertEqual(result.returncode, 0, result.stderr)
        return obj

    def programs(self):
        yield "handwritten", self.program(self.HANDWRITTEN)
        for layout in ("ode", "evodyn"):
            for seed in ("1", "2"):
                text = self.ok("program", "random", "--layout", layout, "--seed", seed)
                yield f"{layout}-{seed}", self.write(text)

    def test_export_compiles_with_strict_c99(self):
        for label, path in self.programs():
            with self.subTest(program=label):
                self.compile(self.ok("program", "export-c", path), f"{label}.c")

    def test_export_uses_the_name_given(self):
        path = self.program(self.HANDWRITTEN)
        source = self.ok("program", "export-c", path, "--name", "walk_controller")
        self.assertIn("walk_controller(", source)
        self.assertNotIn("strider_program(", source)
        self.compile(source, "named.c")

    def test_exported_function_leaves_every_register_as_eval_does(self):
        # A harness loads the registers eval starts from, calls the exported
        # function, and prints them back with %.17g.
        harness = """
#include <stdio.h>
#include <stdlib.h>
void strider_program(double r[]);
int main(int argc, char **argv) {
    double r[255];
    int i;
    for (i = 1; i < argc; ++i) r[i - 1] = strtod(argv[i], NULL);
    strider_program(r);
    for (i = 1; i < argc; ++i) printf("%.17g\\n", r[i - 1]);
    return 0;
}
"""
        harness_obj = self.compile(harness, "harness.c")
        rng = random.Random(2007)
        for label, path in self.programs():
            with self.subTest(program=label):
                layout = "evodyn" if label.startswith("evodyn") else "ode"
                io_count = 14 if layout == "evodyn" else 26
                values = {f"r{i}": rng.uniform(-2.0, 2.0) for i in range(1, io_count + 1)}
                start = self.eval_pairs(self.program(NO_WRITE, layout), *sets(values))
                after = self.eval_pairs(path, *sets(values))
                obj = self.compile(self.ok("program", "export-c", path), f"{label}.c",
                                   "-ffp-contract=off")
                exe = obj[:-2]
                link = subprocess.run([self.cc, obj, harness_obj, "-o", exe, "-lm"],
                                      capture_output=True, text=True, timeout=120, check=False)
                self.assertEqual(link.returncode, 0, link.stderr)
                run = subprocess.run([exe, *[repr(v) for _, v in start]], capture_output=True,
                                     text=True, timeout=60, check=True)
                got = [float(line) for line in run.stdout.split()]
                self.assertEqual(len(got), len(after))
                for (name, want), value in zip(after, got):
                    if math.isnan(want):
                        self.assertTrue(math.isnan(value), name)
                    else:
                        self.assertEqual(value, want, name)


if __name__ == "__main__":
    unittest.main()
