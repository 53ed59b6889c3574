#!/usr/bin/env python3
"""Cost against horizon (does the per-step cost stay flat?): the native closed loop at
1 kHz for horizons of 1 s to 300 s, timed (median of repeats) with its heap use, plotted to docs/img/bench_horizon.png.

    .venv/bin/python benches/horizon.py [--repeats 7] [--horizons 1,2,5,10,20,30,60,120,300]

Figures come from crates/ftc-core/examples/bench_loop.rs (`horizon` mode): the bare loop
(plant + controller + reference) and sim::simulate (which also keeps a 47-channel log).
Each point is timed in wall clock and in the thread's CPU time (which leaves out waiting
for a core on a shared machine); the linear fit uses CPU time.
Memory is the peak live heap above what was live before the loop, from a counting global
allocator: flat (zero) for the bare loop, linear for the log by design (38 x 8 bytes a step).
"""

import argparse
import json
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--horizons", default="1,2,5,10,20,30,60,120,300")
    ap.add_argument("--png", default=os.path.join(ROOT, "docs", "img", "bench_horizon.png"))
    ap.add_argument("--json", default=os.path.join(ROOT, "target", "peers", "horizon.json"))
    ap.add_argument("--replot", action="store_true", help="redraw the PNG from --json without measuring")
    a = ap.parse_args()
    if a.replot:
        with open(a.json) as f:
            d = json.load(f)
        a.repeats = d["repeats"]
    else:
        subprocess.run(["cargo", "build", "--release", "-q", "-p", "ftc-core", "--example", "bench_loop"], cwd=ROOT, check=True)
        exe = os.path.join(ROOT, "target", "release", "examples", "bench_loop")
        out = subprocess.run([exe, "horizon", "--horizons", a.horizons, "--repeats", str(a.repeats)], capture_output=True, text=True, check=True).stdout
        d = json.loads(out)
        d["loadavg"] = [round(x, 2) for x in os.getloadavg()]
    rows = d["rows"]
    h = np.array([r["horizon_s"] for r in rows], dtype=float)
    tb = np.array([r["bare_median_s"] for r in rows])
    mb = np.array([r["bare_peak_heap_growth_bytes"] for r in rows], dtype=float)
    ms = np.array([r["simulate_peak_heap_growth_bytes"] for r in rows], dtype=float)
    cb = np.array([r["bare_cpu_median_s"] for r in rows])
    cs = np.array([r["simulate_cpu_median_s"] for r in rows])
    # Linear fits through the origin: cost per simulated second, and the worst deviation.
    kb = float((h @ cb) / (h @ h))
    ks = float((h @ cs) / (h @ h))
    kbw = float((h @ tb) / (h @ h))
    d["fit"] = {
        "on": "thread CPU time",
        "bare_s_per_sim_s": kb, "simulate_s_per_sim_s": ks,
        "bare_max_rel_dev": float(np.max(np.abs(cb - kb * h) / (kb * h))),
        "simulate_max_rel_dev": float(np.max(np.abs(cs - ks * h) / (ks * h))),
        "bare_ns_per_step": kb * 1e6, "simulate_ns_per_step": ks * 1e6,
        "bare_wall_ns_per_step": kbw * 1e6,
        "bare_wall_max_rel_dev": float(np.max(np.abs(tb - kbw * h) / (kbw * h))),
    }
    os.makedirs(os.path.dirname(a.json), exist_ok=True)
    with open(a.json, "w") as f:
        json.dump(d, f, indent=1)

    print(f"{'horizon':>8} {'steps':>7} {'bare wall':>10} {'bare CPU':>10} {'sim wall':>10} {'sim CPU':>10} {'bare heap':>10} {'sim heap':>10} {'allocs':>7}")
    for r in rows:
        print(f"{r['horizon_s']:>7g}s {r['steps']:>7} {r['bare_median_s'] * 1e3:>8.2f}ms {r['bare_cpu_median_s'] * 1e3:>8.2f}ms "
              f"{r['simulate_median_s'] * 1e3:>8.2f}ms {r['simulate_cpu_median_s'] * 1e3:>8.2f}ms "
              f"{r['bare_peak_heap_growth_bytes']:>9}B {r['simulate_peak_heap_growth_bytes'] / 1e6:>8.2f}MB {r['bare_allocs_while_stepping']:>7}")
    f = d["fit"]
    print(f"linear fit on CPU time: bare {f['bare_ns_per_step']:.0f} ns/step (max deviation {f['bare_max_rel_dev'] * 100:.1f} %), "
          f"simulate {f['simulate_ns_per_step']:.0f} ns/step (max deviation {f['simulate_max_rel_dev'] * 100:.1f} %); load {d['loadavg']}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax1.loglog(h, cb * 1e3, "o-", label="bare loop (plant + FTC + reference), CPU")
    ax1.loglog(h, cs * 1e3, "s-", label="sim::simulate (+ 47-channel log), CPU")
    ax1.loglog(h, tb * 1e3, "o", mfc="none", color="C0", alpha=0.6, label="bare loop, wall clock")
    ax1.loglog(h, kb * h * 1e3, "k:", lw=1, label=f"linear fit, {f['bare_ns_per_step']:.0f} ns/step")
    ax1.loglog(h, h * 1e3 / 1000.0, "r--", lw=1, label="1000x real time")
    ax1.set_xlabel("simulated horizon (s), 1 kHz")
    ax1.set_ylabel("time (ms), median")
    ax1.set_title("Cost scales linearly with horizon")
    ax1.legend(fontsize=8)
    ax1.grid(True, which="both", alpha=0.3)
    ax2.plot(h, mb / 1e6, "o-", label="bare loop: heap growth while stepping (0 B, 0 allocations)")
    ax2.plot(h, ms / 1e6, "s-", label="sim::simulate: the log it returns (38 x 8 B per step)")
    ax2.set_xlabel("simulated horizon (s), 1 kHz")
    ax2.set_ylabel("peak live heap above start (MB)")
    ax2.set_title("Memory: flat per step (the log is the output)")
    ax2.legend(fontsize=8)
    ax2.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"ftc-core, paper-case1-dx-m4cm, median of {a.repeats} (load {d['loadavg'][0]})", fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(a.png), exist_ok=True)
    fig.savefig(a.png, dpi=110)
    print(f"wrote {a.png} and {a.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
