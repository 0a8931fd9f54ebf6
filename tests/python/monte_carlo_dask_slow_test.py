"""Runs examples/monte_carlo_dask.py with a few samples on a local Dask cluster of two worker
processes (docs/python.md "Scaling past one machine") and checks that every sample ran, that the
cluster's numbers are those of the same samples run here without Dask, bit for bit, and that the
outcomes are physical. Slow: starting a cluster and 3-D runs take tens of seconds.
"""
import importlib.util
import json
import os
import subprocess
import sys
import unittest

import sideswipe

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLE = os.path.join(ROOT, "examples", "monte_carlo_dask.py")
SAMPLES = 6


def load_example():
    spec = importlib.util.spec_from_file_location("monte_carlo_dask", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class MonteCarloDaskTest(unittest.TestCase):
    def test_cluster_runs_every_sample_as_a_direct_run_would(self):
        done = subprocess.run([sys.executable, EXAMPLE, "--samples", str(SAMPLES), "--batch", "2",
                               "--workers", "2", "--json"], capture_output=True, text=True,
                              cwd=ROOT, timeout=900)
        self.assertEqual(done.returncode, 0, done.stderr)
        report = json.loads(done.stdout)
        self.assertEqual(report["ran"], SAMPLES, report["failed"])

        example = load_example()
        scene_path = os.path.join(ROOT, "data", "tests", "O3.toml")
        base = {"solver.end_time_s": 2.0}
        ranges = example.input_ranges(os.path.join(ROOT, "data", "uncertainty", "defaults.toml"),
                                      sideswipe.load_scene(scene_path, set=base).resolved)
        # Two samples again, here: the numbers do not depend on where a sample ran.
        for index in (0, SAMPLES - 1):
            rows = example.run_batch(scene_path, base, [(index, example.draw(ranges, 1, index))])
            self.assertEqual(rows[0][1], report["outcomes"][str(index)])

        p = report["percentiles"]
        for name in p:
            self.assertLessEqual(p[name]["p5"], p[name]["p50"], name)
            self.assertLessEqual(p[name]["p50"], p[name]["p95"], name)
        # The target at rest is pushed: it gains speed and slides along the bullet's path.
        self.assertGreater(p["target_delta_v_kph"]["p5"], 0.0)
        self.assertGreater(p["sliding_distance_m"]["p5"], 0.0)


if __name__ == "__main__":
    unittest.main()
