"""The Python module against the command-line tool: same columns, same numbers, same errors.

Run by ctest as: python3 test_module.py BUILD_DIR SOURCE_DIR (PYTHONPATH=BUILD_DIR/python).
"""
import math
import os
import subprocess
import sys
import unittest

import numpy as np

BUILD, SOURCE = sys.argv[1], sys.argv[2]
import dsdsa  # noqa: E402  (after the path is known)

CASE = os.path.join(SOURCE, "data/ch5/case1.toml")
SHUTTLE = os.path.join(SOURCE, "data/ch6/shuttle/reference.toml")


def cli(*args):
    """dsdsa-sim's table: (columns, rows of cell strings), and its exit status and stderr."""
    p = subprocess.run([os.path.join(BUILD, "dsdsa-sim"), *args, "-q"], capture_output=True, text=True)
    lines = [l for l in p.stdout.splitlines() if not l.startswith("#")]
    if not lines:
        return [], [], p.returncode, p.stderr
    return lines[0].split("\t"), [l.split("\t") for l in lines[1:]], p.returncode, p.stderr


class Simulate(unittest.TestCase):
    def check_same(self, result, columns, rows):
        self.assertEqual(result["metadata"]["columns"], columns)
        self.assertEqual(sorted(k for k in result if k != "metadata"), sorted(columns))
        for j, name in enumerate(columns):
            values = result[name]
            self.assertIsInstance(values, np.ndarray)
            self.assertEqual(values.dtype, np.float64)
            self.assertEqual(len(values), len(rows))
            for i, v in enumerate(values):
                # The CLI prints the very same double to 12 digits: both formatters agree.
                self.assertEqual(dsdsa.format_cell(float(v)), rows[i][j], f"{name} row {i}")
                self.assertEqual("" if math.isnan(v) else "%.12g" % v, rows[i][j], f"{name} row {i}")

    def test_chapter5_case_matches_dsdsa_sim(self):
        r = dsdsa.simulate(CASE, theta_end_deg=5, step_deg=0.5)
        columns, rows, rc, _ = cli(CASE, "--theta-end", "5", "--step", "0.5")
        self.assertEqual(rc, 0)
        self.check_same(r, columns, rows)
        self.assertFalse(r["metadata"]["stopped"])
        self.assertGreater(r["metadata"]["rhs_evaluations"], 0)

    def test_overrides_and_options_as_on_the_command_line(self):
        sets = ["central_body.j1_kgm2=1.1e6"]
        r = dsdsa.simulate(SHUTTLE, set=sets, orbits=0.05, step_deg=2, rtol=1e-8)
        columns, rows, rc, _ = cli(SHUTTLE, "--set", sets[0], "--orbits", "0.05", "--step", "2",
                                   "--rtol", "1e-8")
        self.assertEqual(rc, 0)
        self.check_same(r, columns, rows)
        nominal = dsdsa.simulate(SHUTTLE, orbits=0.05, step_deg=2, rtol=1e-8)
        self.assertFalse(np.array_equal(nominal["pitch_deg"], r["pitch_deg"]))

    def test_span_in_time_matches_dsdsa_sim(self):
        r = dsdsa.simulate(CASE, minutes=3, step_min=0.25)
        columns, rows, rc, _ = cli(CASE, "--minutes", "3", "--step-min", "0.25")
        self.assertEqual(rc, 0)
        self.check_same(r, columns, rows)
        self.assertEqual(len(rows), 13)  # t = 0, 0.25, ..., 3 min
        self.assertEqual(r["metadata"]["minutes"], 3.0)
        self.assertEqual(r["metadata"]["step_min"], 0.25)
        np.testing.assert_allclose(r["t_min"], 0.25 * np.arange(13), rtol=0, atol=1e-9)
        # A span in true anomaly leaves none in time.
        by_angle = dsdsa.simulate(CASE, theta_end_deg=5, step_deg=0.5)
        self.assertEqual(by_angle["metadata"]["minutes"], 0.0)

    def test_span_in_time_is_checked_as_dsdsa_sim_checks_it(self):
        cases = [  # keywords, the same options of dsdsa-sim
            ({"minutes": 3}, ["--minutes", "3"]),  # no step in time
            ({"step_min": 0.5}, ["--step-min", "0.5"]),  # no span in time
            ({"minutes": -1, "step_min": 0.5}, ["--minutes", "-1", "--step-min", "0.5"]),
            ({"minutes": 3, "step_min": 0}, ["--minutes", "3", "--step-min", "0"]),
            ({"minutes": 1e9, "step_min": 1e-6}, ["--minutes", "1e9", "--step-min", "1e-6"]),
        ]
        for kwargs, args in cases:
            with self.subTest(kwargs=kwargs):
                with self.assertRaises(ValueError) as e:
                    dsdsa.simulate(CASE, **kwargs)
                _, _, rc, err = cli(CASE, *args)
                self.assertEqual(rc, 2)
                self.assertEqual("dsdsa-sim: " + str(e.exception), err.strip())
        # A span in time with one in true anomaly, or a step of each, and a NaN: refused by
        # both (by CLI11 on the command line, with its own words).
        for kwargs, args in [
            ({"minutes": float("nan"), "step_min": 1}, ["--minutes", "nan", "--step-min", "1"]),
            ({"minutes": 3, "step_min": 0.5, "theta_end_deg": 5},
             ["--minutes", "3", "--step-min", "0.5", "--theta-end", "5"]),
            ({"minutes": 3, "step_min": 0.5, "orbits": 1},
             ["--minutes", "3", "--step-min", "0.5", "--orbits", "1"]),
            ({"minutes": 3, "step_min": 0.5, "step_deg": 1},
             ["--minutes", "3", "--step-min", "0.5", "--step", "1"]),
        ]:
            with self.subTest(kwargs=kwargs):
                with self.assertRaises(ValueError):
                    dsdsa.simulate(CASE, **kwargs)
                self.assertEqual(cli(CASE, *args)[2], 2)


class Load(unittest.TestCase):
    def test_columns_and_coordinates(self):
        f = dsdsa.load(CASE)
        columns, _, _, _ = cli(CASE, "--theta-end", "1")
        self.assertEqual(f.columns, columns)
        self.assertEqual(f.coordinates[:3], ["yaw", "roll", "pitch"])
        self.assertEqual(f.source, CASE)

    def test_bad_input_is_a_value_error_with_the_tools_message(self):
        with self.assertRaises(ValueError) as e:
            dsdsa.load(CASE, set=["central_body.mass_kgg=1"])
        _, _, rc, err = cli(CASE, "--set", "central_body.mass_kgg=1")
        self.assertEqual(rc, 2)
        self.assertEqual("dsdsa-sim: " + str(e.exception), err.strip())


class Interrupt(unittest.TestCase):
    """Ctrl-C during simulate: KeyboardInterrupt at once, not when the run ends (issue 31)."""

    CHILD = """
import signal, sys, time
import dsdsa
before = signal.getsignal(signal.SIGINT)
print("ready", flush=True)
start = time.monotonic()
try:
    dsdsa.simulate(sys.argv[1], orbits=5000, step_deg=90)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted %.3f" % (time.monotonic() - start), flush=True)
r = dsdsa.simulate(sys.argv[1], theta_end_deg=2)  # the next run is not interrupted
print("again", r["metadata"]["stopped"], flush=True)
print("restored", signal.getsignal(signal.SIGINT) is before, flush=True)
"""

    def test_ctrl_c_raises_keyboard_interrupt_promptly(self):
        import signal
        import time
        child = subprocess.Popen([sys.executable, "-c", self.CHILD, CASE], stdout=subprocess.PIPE,
                                 text=True, env=os.environ)
        try:
            self.assertEqual(child.stdout.readline().strip(), "ready")
            time.sleep(0.5)  # inside simulate (the file loads in milliseconds)
            sent = time.monotonic()
            child.send_signal(signal.SIGINT)
            out, _ = child.communicate(timeout=5)
            elapsed = time.monotonic() - sent
        finally:
            child.kill()
        lines = out.splitlines()
        self.assertTrue(lines and lines[0].startswith("interrupted"), out)
        self.assertLess(elapsed, 2.0)
        self.assertEqual(lines[1:], ["again False", "restored True"])


class Paths(unittest.TestCase):
    def test_a_directory_is_an_input_error(self):
        with self.assertRaises(dsdsa.InputError) as e:
            dsdsa.load(SOURCE)
        self.assertIn("directory", str(e.exception))
        with self.assertRaises(dsdsa.InputError):
            dsdsa.simulate(SOURCE, theta_end_deg=1)

    def test_a_nul_byte_is_a_value_error_not_a_shorter_path(self):
        for f in (dsdsa.load, dsdsa.simulate, dsdsa.linearize, dsdsa.equilibria):
            with self.subTest(f=f.__name__):
                with self.assertRaises(ValueError) as e:
                    f(CASE + "\0ignored")
                self.assertIn("NUL", str(e.exception))


class Equilibria(unittest.TestCase):
    def test_same_rows_as_the_tool(self):
        f = os.path.join(SOURCE, "data/ch4/orientation-a-stable.toml")
        p = subprocess.run([os.path.join(BUILD, "dsdsa-equilibria"), f, "--starts", "20"],
                           capture_output=True, text=True, check=True)
        lines = [l.split("\t") for l in p.stdout.splitlines() if not l.startswith("#")]
        header, rows = lines[0], lines[1:]
        r = dsdsa.equilibria(f, starts=20)
        self.assertEqual(len(r["index"]), len(rows))
        for j, name in enumerate(header):
            for i, row in enumerate(rows):
                v = r[name][i]
                text = v if isinstance(v, str) else dsdsa.format_cell(float(v))
                self.assertEqual(text, row[j], f"{name} row {i}")
        self.assertIn("stable", r["k_verdict"])


class Linearize(unittest.TestCase):
    def test_tsv_and_json_load_directly_and_agree_with_the_module(self):
        import json
        tool = os.path.join(BUILD, "dsdsa-linearize")
        f = os.path.join(SOURCE, "data/ch4/orientation-a-stable.toml")
        tsv = subprocess.run([tool, f], capture_output=True, text=True, check=True).stdout
        js = json.loads(subprocess.run([tool, f, "--format", "json"], capture_output=True,
                                       text=True, check=True).stdout)
        M = np.loadtxt(tsv.splitlines())  # numpy skips the '#' lines itself
        n = M.shape[0]
        A, B = M[:, :n], M[:, n:]
        self.assertTrue(np.array_equal(A, np.array(js["A"])))  # 17 digits: the same doubles
        self.assertTrue(np.array_equal(B, np.array(js["B"])))
        r = dsdsa.linearize(f)
        self.assertTrue(np.array_equal(r["A"], A))
        self.assertTrue(np.array_equal(r["B"], B))
        self.assertEqual(r["states"], js["states"])
        self.assertEqual(r["inputs"], ["torque_x_nm", "torque_y_nm", "torque_z_nm"])


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=1)
