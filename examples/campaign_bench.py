#!/usr/bin/env python3
"""Benchmark (not a test): campaign throughput, native on 1 and 2 cores, Dask, and fmpy for
scale, plus the Python bindings' and `ftc simulate`'s costs, measured in one run.

    python examples/campaign_bench.py [--runs 400] [--workers 2] [--fmpy-runs 1]
                                      [--doc docs/campaigns.md]

Prints a table of figures and their ratios to the bare closed loop; with --doc it also
replaces the section between ``<!-- throughput:begin -->`` and ``<!-- throughput:end -->``.
Nothing here asserts on time. Needs the release CLI and bench_loop (built here) and, for the
fmpy row, the FMUs in target/fmu (``cargo xtask fmu --host-only``; the row is skipped if absent).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
PRESET = "paper-case1-dx-p3cm"


def sh(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True, **kw)


def bench_spec(runs: int) -> dict:
    """Case 1 runs (30 s) that all stay in the envelope, so every run costs a full loop."""
    return {
        "name": "bench", "base": PRESET,
        "factors": [{"path": "plant.com_offset[0]", "range": [-0.04, 0.045]}],
        "design": {"type": "sobol", "runs": runs}, "seed": 1,
        "envelope": {"stop_early": False}, "part_size": 64,
    }


def timed(cmd) -> float:
    t0 = time.perf_counter()
    sh(cmd)
    return time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=400)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--fmpy-runs", type=int, default=1)
    ap.add_argument("--doc", default=None)
    ap.add_argument("--no-build", action="store_true", help="use the binaries already built")
    a = ap.parse_args(argv)

    if not a.no_build:
        sh(["cargo", "build", "--release", "-q", "-p", "ftc-cli"])
        sh(["cargo", "build", "--release", "-q", "-p", "ftc-core", "--example", "bench_loop"])
    ftc = str(TARGET / "release" / "ftc")
    loop = json.loads(sh([str(TARGET / "release" / "examples" / "bench_loop"), "loop",
                          "--preset", PRESET, "--repeats", "11"]).stdout)
    bare, logged = loop["bare_median_s"], loop["simulate_median_s"]

    rows = []  # (what, runs/s, seconds per run, note)
    with tempfile.TemporaryDirectory() as tmp:
        spec_path = Path(tmp) / "bench.json"
        spec_path.write_text(json.dumps(bench_spec(a.runs)))
        native = {}
        for threads in (1, 2):
            out = Path(tmp) / f"native{threads}"
            s = timed([ftc, "campaign", str(spec_path), "--out", str(out), "--threads",
                       str(threads), "--progress", "off"])
            native[threads] = a.runs / s
            rows.append((f"native campaign, {threads} core{'s' if threads > 1 else ''}",
                         a.runs / s, s / a.runs * threads, f"{a.runs} runs in {s:.2f} s"))

        import campaign_dask
        runs, s = campaign_dask.run(str(spec_path), str(Path(tmp) / "dask"), None, a.workers,
                                    4 * a.workers)
        dask_rate = runs / s
        rows.append((f"Dask LocalCluster, {a.workers} worker processes", dask_rate,
                     s / runs * a.workers, f"{runs} runs in {s:.2f} s (cluster start excluded)"))

        fmpy_rate = None
        if all((TARGET / "fmu" / f"{n}.fmu").exists()
               for n in ("FtcController", "QuadrotorPlant", "AttitudeReference")):
            from cosim import run_case
            walls = []
            for _ in range(a.fmpy_runs):
                t0 = time.perf_counter()
                run_case("FtcController", stop=30.0, step=1e-3)
                walls.append(time.perf_counter() - t0)
            w = statistics.median(walls)
            fmpy_rate = 1 / w
            rows.append(("fmpy, 3 FMUs (examples/cosim.py), 1 core", fmpy_rate, w,
                         f"median of {a.fmpy_runs}"))

        import numpy as np
        import quad_ftc
        sims = []
        for _ in range(7):
            t0 = time.perf_counter()
            quad_ftc.simulate(PRESET)
            sims.append(time.perf_counter() - t0)
        py_sim = statistics.median(sims)
        ctrl = quad_ftc.Ftc()
        att, z = np.array([0.01, 0.02, 0.01]), np.zeros(3)
        n = 20000
        t0 = time.perf_counter()
        for _ in range(n):
            ctrl.update(att, z, z, z, 1e-3)
        per_call = (time.perf_counter() - t0) / n
        # The native update costs less than a whole bare-loop step, so the call time minus
        # that step bounds the Python overhead from below, the call time from above.
        native_step = bare / loop["steps"]

        csv_walls = []
        for _ in range(7):
            csv_walls.append(timed([ftc, "simulate", PRESET, "--out", str(Path(tmp) / "r.csv")]))
        csv_wall = statistics.median(csv_walls)

    lines = [
        f"Measured by `python examples/campaign_bench.py --runs {a.runs}` on this machine "
        f"({os.cpu_count()} cores); 30 s Case 1 runs ({PRESET}, h = 1 ms, none stopping early).",
        "",
        "| runner | runs/s | core-seconds per run | ratio | note |",
        "|---|---|---|---|---|",
        f"| bare closed loop (bench_loop, no log) | {1 / bare:.1f} | {bare:.4f} | 1.00 × bare | "
        f"median of 11 |",
        f"| logged loop (`sim::simulate`) | {1 / logged:.1f} | {logged:.4f} | "
        f"{logged / bare:.2f} × bare | what a campaign run executes |",
    ]
    for what, rate, cost, note in rows:
        lines.append(f"| {what} | {rate:.1f} | {cost:.4f} | {cost / bare:.2f} × bare per run | "
                     f"{note} |")
    lines += [
        "",
        f"- Native 2 cores / 1 core: **{native[2] / native[1]:.2f} ×** (target ≥ 1.8 ×).",
        f"- Dask / native 2 cores: **{dask_rate / native[2]:.2f} ×** (target ≥ 0.85 ×).",
    ]
    if fmpy_rate:
        lines.append(f"- Native 2 cores / fmpy: **{native[2] / fmpy_rate:.0f} ×**.")
    lines += [
        f"- `quad_ftc.simulate` of 30 s: {py_sim * 1e3:.1f} ms = **{py_sim / logged:.2f} ×** the "
        f"logged native loop, {py_sim / bare:.2f} × the bare loop (target ≤ 1.2 ×).",
        f"- `Ftc.update` called from Python: {per_call * 1e6:.2f} µs per call; the whole native "
        f"step (plant + controller) is {native_step * 1e6:.2f} µs, so the call overhead is "
        f"≤ {per_call * 1e6:.2f} µs and ≥ {(per_call - native_step) * 1e6:.2f} µs (target ≤ 2 µs).",
        f"- `ftc simulate {PRESET} --out r.csv` (30 s, full 38-channel CSV): "
        f"**{csv_wall * 1e3:.0f} ms** for the whole process, median of 7 (target ≤ 100 ms).",
    ]
    text = "\n".join(lines)
    print(text)
    if a.doc:
        doc = Path(a.doc)
        body = doc.read_text()
        b, e = "<!-- throughput:begin -->", "<!-- throughput:end -->"
        i, j = body.index(b) + len(b), body.index(e)
        doc.write_text(body[:i] + "\n" + text + "\n" + body[j:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
