"""Tests of the Python module (docs/python.md): the summary equals the CLI's summary.json bit for
bit, the time history equals the CLI's CSV to its ten digits, bad input raises ValueError and a run
that cannot finish RuntimeError with the CLI's messages, threads give the same numbers as a serial
loop and run while the GIL is free, and the studies give what their commands print.

Run by ctest (python/CMakeLists.txt) with PYTHONPATH at the built module and SIDESWIPE_BINARY at
the CLI; from the repository root.
"""
import concurrent.futures
import csv
import json
import os
import shutil
import subprocess
import tempfile
import threading
import unittest

import numpy as np

import sideswipe

O3 = "data/tests/O3.toml"
BINARY = os.environ.get("SIDESWIPE_BINARY", "build/release/sideswipe")

# The time-history CSV writes ten significant digits: a cell is within half a unit of its tenth
# digit of the value, a relative 5e-10; 1e-9 leaves room for the last digit's rounding.
CSV_DIGITS_RTOL = 1e-9


def run_cli(*args):
    """The CLI's exit code and stderr."""
    done = subprocess.run([BINARY, *args], capture_output=True, text=True)
    return done.returncode, done.stderr


def cli_message(stderr, prefix):
    """The message the CLI printed after `prefix` ("sideswipe: error: ")."""
    line = [l for l in stderr.splitlines() if l.startswith(prefix)]
    return line[0][len(prefix):] if line else None


class SummaryTest(unittest.TestCase):
    def test_summary_equals_cli_summary_json(self):
        sets = {"impact.approach_speed_kph": 6.0, "contact.stiffness_lbf_per_in": 120}
        with tempfile.TemporaryDirectory() as out:
            code, err = run_cli("simulate", O3, "--out", out,
                                "--set", "impact.approach_speed_kph=6.0",
                                "--set", "contact.stiffness_lbf_per_in=120")
            self.assertEqual(code, 0, err)
            with open(os.path.join(out, "summary.json")) as f:
                cli = json.load(f)
            with open(os.path.join(out, "timeseries.csv")) as f:
                rows = list(csv.reader(l for l in f if not l.startswith("#")))
        result = sideswipe.simulate(sideswipe.load_scene(O3, set=sets), model="spring")
        # Every number of the document, the provenance (version, resolved scene) included.
        self.assertEqual(result.summary, cli)
        header, cells = rows[0], np.array(rows[1:], dtype=float)
        self.assertEqual(list(result.timeseries.keys()), header)
        for i, name in enumerate(header):
            np.testing.assert_allclose(result.timeseries[name], cells[:, i], rtol=CSV_DIGITS_RTOL,
                                       atol=0, err_msg=name)

    def test_each_model_runs(self):
        scene = sideswipe.load_scene(O3, set={"solver.end_time_s": 1.5})
        for model in ("spring", "smac", "impulse"):
            result = sideswipe.simulate(scene, model=model)
            self.assertEqual(result.summary["model"], model)
            # Momentum goes from the bullet to the target: the target at rest gains speed.
            self.assertGreater(result.summary["target"]["delta_v_end_kph"], 0.0, model)


class BadInputTest(unittest.TestCase):
    def scratch_out(self):
        """A folder that does not exist yet (a run that fails writes nothing there)."""
        folder = tempfile.mkdtemp(prefix="sideswipe_module_test_")
        self.addCleanup(shutil.rmtree, folder, True)
        return os.path.join(folder, "out")

    def assert_same_message(self, error_type, cli_args, call, cli_prefix):
        code, err = run_cli(*cli_args)
        self.assertEqual(code, 2 if error_type is ValueError else 3, err)
        with self.assertRaises(error_type) as caught:
            call()
        self.assertEqual(str(caught.exception), cli_message(err, cli_prefix))

    def test_negative_speed_raises_value_error_with_cli_message(self):
        self.assert_same_message(
            ValueError,
            ["simulate", O3, "--set", "impact.approach_speed_kph=-5", "--out", os.devnull],
            lambda: sideswipe.load_scene(O3, set={"impact.approach_speed_kph": -5}),
            "sideswipe: error: ")

    def test_unknown_key_and_missing_file_raise_value_error(self):
        self.assert_same_message(
            ValueError, ["simulate", O3, "--set", "impact.nonsense=1", "--out", os.devnull],
            lambda: sideswipe.load_scene(O3, set={"impact.nonsense": 1}), "sideswipe: error: ")
        with self.assertRaises(ValueError):
            sideswipe.load_scene("data/tests/no_such_scene.toml")

    def test_step_limit_raises_runtime_error_with_cli_message(self):
        scene = sideswipe.load_scene(O3, set={"solver.max_steps": 10})
        self.assert_same_message(
            RuntimeError,
            ["simulate", O3, "--set", "solver.max_steps=10", "--out", self.scratch_out()],
            lambda: sideswipe.simulate(scene), "sideswipe: model error: ")

    def test_unknown_model_and_value_type_raise_value_error(self):
        scene = sideswipe.load_scene(O3)
        with self.assertRaises(ValueError):
            sideswipe.simulate(scene, model="bullet")
        with self.assertRaises(ValueError) as caught:
            sideswipe.load_scene(O3, set={"impact.approach_speed_kph": {"a": 1}})
        self.assertIn("impact.approach_speed_kph", str(caught.exception))


class ThreadsTest(unittest.TestCase):
    SPEEDS_KPH = [4.0, 5.0, 6.0, 7.0, 8.0, 9.0]

    @staticmethod
    def run_speed(speed_kph):
        scene = sideswipe.load_scene(O3, set={"impact.approach_speed_kph": speed_kph})
        return sideswipe.simulate(scene).summary

    def test_threads_give_the_serial_numbers(self):
        serial = [self.run_speed(v) for v in self.SPEEDS_KPH]
        with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
            threaded = list(pool.map(self.run_speed, self.SPEEDS_KPH))
        self.assertEqual(serial, threaded)
        # A faster approach transfers more momentum (paper Table 3, series O).
        delta_v = [s["target"]["delta_v_kph"] for s in serial]
        self.assertEqual(delta_v, sorted(delta_v))

    def test_gil_is_released_while_a_model_runs(self):
        # A 3-D run takes tens of milliseconds inside C++. Were the GIL held, this thread could
        # not run a single Python statement until the run returned; released, it runs thousands.
        scene = sideswipe.load_scene(O3, set={"solver.end_time_s": 2.0})
        started, done = threading.Event(), threading.Event()

        def worker():
            started.set()
            sideswipe.simulate(scene, model="scene3d")
            done.set()

        thread = threading.Thread(target=worker)
        thread.start()
        started.wait()
        statements = 0
        while not done.is_set():
            statements += 1
        thread.join()
        self.assertGreater(statements, 1000)


class StudiesTest(unittest.TestCase):
    def test_tune_matches_the_cli(self):
        done = subprocess.run([BINARY, "tune", O3, "--json"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        cli = json.loads(done.stdout)
        tuned = sideswipe.tune(sideswipe.load_scene(O3))
        # The CLI prints six significant digits.
        self.assertAlmostEqual(tuned["value"] / cli["k_lbf_per_in"], 1.0, delta=1e-5)
        self.assertEqual(tuned["iterations"], cli["iterations"])
        # tune matches the measured sliding distance within 1 mm (docs/model.md).
        self.assertLess(abs(tuned["measure_m"] - tuned["target_m"]), 1e-3)

    def test_sweep_reproduces_the_sliding_distance(self):
        family = sideswipe.sweep(sideswipe.load_scene(O3), angles="10:20:5")
        points = family["points"]
        self.assertTrue(points["solved"].all())
        np.testing.assert_allclose(points["angle_deg"], [10.0, 15.0, 20.0])
        # Each solved speed reproduces the measured sliding distance within the solve's 1 mm.
        self.assertLess(np.max(np.abs(points["sliding_distance_m"] - family["target_sliding_m"])),
                        1e-3)

    def test_reconstruct_interval_is_ordered_and_seeded(self):
        scene = sideswipe.load_scene(O3)
        first = sideswipe.reconstruct(scene, samples=40, seed=7, threads=2)
        second = sideswipe.reconstruct(scene, samples=40, seed=7, threads=1)
        p = first["closing_speed_kph"]
        self.assertLessEqual(p["p5"], p["p50"])
        self.assertLessEqual(p["p50"], p["p95"])
        # The samples are bit-identical for any thread count (studies/reconstruction.h).
        self.assertEqual(first["closing_speed_kph"], second["closing_speed_kph"])
        self.assertEqual(len(first["sample_values"]["closing_speed_mps"]), 40)


if __name__ == "__main__":
    unittest.main()
