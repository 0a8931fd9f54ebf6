#!/usr/bin/env python3
"""A Monte Carlo of the 3-D model (scene3d) on a Dask cluster: the way to scale a study past one
machine (docs/python.md "Scaling past one machine").

Each sample draws the uncertain inputs of the ranges file (default data/uncertainty/defaults.toml:
stiffness, approach angle, both friction coefficients, masses, yaw inertias, contact point)
uniformly, runs the 3-D scene at the test's own speed and keeps the target's delta-V, its peak
a_x and the sliding distance; the 5/50/95 percentiles are printed beside the measured values.
Sample i draws from numpy's generator seeded with (seed, i), so the numbers do not depend on the
cluster, the batch size or the order in which workers finish.

Without --scheduler a local cluster of --workers processes is started; with --scheduler
tcp://host:8786 the samples go to a running `dask scheduler` whose `dask worker`s (on any number
of machines) can import sideswipe (PYTHONPATH at the build's python/ folder) and read the scene
at the same path.

  PYTHONPATH=build/release/python python3 examples/monte_carlo_dask.py --samples 200
"""
import argparse
import json
import os
import sys
import tomllib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The outcome of each sample: (name, summary section, summary key).
OUTCOMES = [("target_delta_v_kph", "target", "delta_v_kph"),
            ("target_peak_ax_g", "target", "peak_ax_g"),
            ("sliding_distance_m", "contact", "sliding_distance_m")]


def input_ranges(ranges_path, resolved):
    """{set key: (lo, hi)} from an [uncertainty] file: [lo, hi] as written, plus_minus and
    plus_minus_percent around the scene's resolved (SI) value. measured.* keys are evidence, not
    inputs of a run, and are left out."""
    with open(ranges_path, "rb") as f:
        table = tomllib.load(f)["uncertainty"]
    ranges = {}
    for key, spec in table.items():
        section, name = key.split(".", 1)
        if section == "measured" or section == "defaults":
            continue
        if isinstance(spec, list):
            ranges[key] = (float(spec[0]), float(spec[1]))
            continue
        value = resolved[section][name]
        half = spec["plus_minus"] if "plus_minus" in spec else \
            abs(value) * spec["plus_minus_percent"] / 100.0
        ranges[key] = (value - half, value + half)
    return ranges


def draw(ranges, seed, index):
    """The set values of sample `index`."""
    rng = np.random.default_rng([seed, index])
    return {key: float(rng.uniform(lo, hi)) for key, (lo, hi) in sorted(ranges.items())}


def run_batch(scene_path, base_sets, samples):
    """Runs each (index, sets) of `samples` with the 3-D model on a worker; returns
    (index, outcomes, error) rows. A sample whose input is refused or whose run cannot finish
    keeps its message instead of its outcomes."""
    import sideswipe  # imported on the worker
    rows = []
    for index, sets in samples:
        try:
            scene = sideswipe.load_scene(scene_path, set={**base_sets, **sets})
            summary = sideswipe.simulate(scene, model="scene3d").summary
            rows.append((index, [summary[s][k] for _, s, k in OUTCOMES], None))
        except (ValueError, RuntimeError) as error:
            rows.append((index, None, str(error)))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=os.path.join(ROOT, "data/tests/O3.toml"))
    parser.add_argument("--ranges", default=os.path.join(ROOT, "data/uncertainty/defaults.toml"))
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--batch", type=int, default=4, help="samples per Dask task")
    parser.add_argument("--end-time-s", type=float, default=2.0,
                        help="simulated time of each run (solver.end_time_s)")
    parser.add_argument("--workers", type=int, default=2, help="local cluster: worker processes")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler instead")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()

    import sideswipe
    from dask.distributed import Client, LocalCluster

    scene_path = os.path.abspath(args.scene)
    base_sets = {"solver.end_time_s": args.end_time_s}
    scene = sideswipe.load_scene(scene_path, set=base_sets)  # bad input fails here, not on workers
    ranges = input_ranges(args.ranges, scene.resolved)
    samples = [(i, draw(ranges, args.seed, i)) for i in range(args.samples)]
    batches = [samples[i:i + args.batch] for i in range(0, len(samples), args.batch)]

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        # One thread per worker process: the model releases the GIL, but processes also keep
        # Bullet's and the allocator's state apart, as separate machines would.
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    with client:
        futures = client.map(run_batch, [scene_path] * len(batches), [base_sets] * len(batches),
                             batches, pure=False)
        rows = sorted(row for batch in client.gather(futures) for row in batch)
    if cluster is not None:
        cluster.close()

    done = [row for row in rows if row[1] is not None]
    failed = [{"sample": i, "error": e} for i, _, e in rows if e is not None]
    values = np.array([row[1] for row in done], dtype=float).reshape(len(done), len(OUTCOMES))
    percentiles = {name: dict(zip(("p5", "p50", "p95"),
                                  np.percentile(values[:, j], [5, 50, 95]).tolist()))
                   for j, (name, _, _) in enumerate(OUTCOMES)} if done else {}
    measured = scene.resolved["measured"]
    report = {"scene": scene.id, "model": "scene3d", "samples": args.samples, "seed": args.seed,
              "ran": len(done), "failed": failed, "ranges": ranges, "percentiles": percentiles,
              "outcomes": {str(i): v for i, v, _ in done},
              "measured": {"target_delta_v_kph": None if measured["delta_v_mps"] is None
                           else measured["delta_v_mps"] * 3.6,
                           "target_peak_ax_g": measured["peak_ax_g"]}}
    if args.json:
        json.dump(report, sys.stdout)
        print()
        return
    print(f"{scene.id}, scene3d: {len(done)} of {args.samples} samples ran "
          f"(seed {args.seed}, {len(batches)} tasks)")
    for name, p in percentiles.items():
        print(f"  {name:<20} 5% {p['p5']:9.4f}   50% {p['p50']:9.4f}   95% {p['p95']:9.4f}")
    print(f"  measured: target delta-V {report['measured']['target_delta_v_kph']} km/h, "
          f"peak a_x {report['measured']['target_peak_ax_g']} g")
    for f in failed:
        print(f"  sample {f['sample']}: {f['error']}", file=sys.stderr)


if __name__ == "__main__":
    main()
