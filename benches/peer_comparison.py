#!/usr/bin/env python3
"""Peer comparison (what the same law costs elsewhere): the same 30 s closed loop at
1 kHz (preset paper-case1-dx-m4cm), on the same machine, in one run:

  (a)  the core natively (crates/ftc-core/examples/bench_loop.rs): sim::simulate with its
       47-channel log, and the bare loop (plant + controller + reference, no log);
  (b)  our FMUs (FtcController + QuadrotorPlant + AttitudeReference) through fmpy, with the
       project's master examples/cosim.py, and with the minimal master below that (d) uses;
  (c)  the NumPy peer (benches/peers/numpy_ftc.py);
  (d)  the NumPy controller packaged with pythonfmu (benches/peers/ftc_pythonfmu.py),
       stepped through fmpy against our QuadrotorPlant.fmu and AttitudeReference.fmu.

Every peer's trajectory is checked against the core's CSV (`ftc simulate`), so that all do
the same work. Prints each median time and its ratio to (a); writes the figures to
target/peers/peer_comparison.json (docs/benchmarks.md quotes them).

    .venv/bin/python benches/peer_comparison.py              # full run (~5-10 min on 2 cores)
    .venv/bin/python benches/peer_comparison.py --quick      # 5 s horizon, 1 repeat: smoke test

Builds what it needs (release binaries, the FMUs if target/fmu lacks them, the PythonFMU FMU).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PEERS = os.path.join(ROOT, "benches", "peers")
OUT = os.path.join(ROOT, "target", "peers")
FMU_DIR = os.path.join(ROOT, "target", "fmu")
PRESET = "paper-case1-dx-m4cm"
sys.path.insert(0, PEERS)
sys.path.insert(0, os.path.join(ROOT, "examples"))

import numpy_ftc  # noqa: E402

# Tolerances of the trajectory checks. The core is bit-reproducible; the FMUs run the same
# core (same libm), so they must match to rounding; the NumPy peer uses NumPy's exp/sin
# (not libm's), so it differs in the last bits, which the loop amplifies only mildly.
TOL_ATTITUDE_FMU = 1e-9
TOL_ATTITUDE_PEER = 1e-7
TOL_MOMENT_REL_PEER = 1e-6


def ensure_pythonfmu():
    """Installs the pinned pythonfmu (requirements.txt) into this interpreter's venv if absent."""
    try:
        import pythonfmu  # noqa: F401
        return
    except ImportError:
        pass
    with open(os.path.join(ROOT, "requirements.txt")) as f:
        pin = next((line.strip() for line in f if line.startswith("pythonfmu==")), "pythonfmu")
    print(f"+ {sys.executable} -m pip install {pin}", flush=True)
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", pin], check=True)


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    return subprocess.run(cmd, cwd=ROOT, check=True, **kw)


def machine():
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            mem = f.readline().split(":", 1)[1].strip()
    except OSError:
        pass
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    import fmpy
    import pythonfmu
    return {
        "cpu": cpu, "cores": os.cpu_count(), "memory": mem, "os": platform.platform(),
        "python": platform.python_version(), "numpy": np.__version__, "fmpy": fmpy.__version__,
        "pythonfmu": pythonfmu.__version__, "rustc": rustc, "commit": commit,
        "loadavg_start": [round(x, 2) for x in os.getloadavg()],
    }


def build(skip_fmu_build):
    run(["cargo", "build", "--release", "-q", "-p", "ftc-core", "--example", "bench_loop"])
    run(["cargo", "build", "--release", "-q", "-p", "ftc-cli"])
    needed = ["FtcController", "QuadrotorPlant", "AttitudeReference"]
    if not all(os.path.exists(os.path.join(FMU_DIR, n + ".fmu")) for n in needed):
        if skip_fmu_build:
            raise SystemExit(f"{FMU_DIR} lacks the FMUs; run `cargo xtask fmu`")
        run(["cargo", "xtask", "fmu"])
    os.makedirs(OUT, exist_ok=True)
    run([sys.executable, "-m", "pythonfmu", "build", "-f", os.path.join(PEERS, "ftc_pythonfmu.py"),
         os.path.join(PEERS, "numpy_ftc.py"), "-d", OUT], stdout=subprocess.DEVNULL)


def core_reference(duration):
    csv = os.path.join(OUT, "core.csv")
    run(["target/release/ftc", "simulate", PRESET, "--out", csv, "--duration", str(duration)], stdout=subprocess.DEVNULL)
    return numpy_ftc.load_core_csv(csv)


def native(duration, repeats):
    exe = os.path.join(ROOT, "target", "release", "examples", "bench_loop")
    out = subprocess.run([exe, "loop", "--preset", PRESET, "--duration", str(duration), "--repeats", str(repeats)],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)


# ---------------------------------------------------------------- FMU masters

def minimal_master(controller_fmu, controller_dir, duration, h=1e-3):
    """Gauss-Seidel like examples/cosim.py (controller, plant, reference at each t_k), built
    from its Unit class, recording only the checked channels. Returns (seconds, log)."""
    from cosim import Unit

    units = {"controller": Unit(controller_fmu, controller_dir), "plant": Unit("QuadrotorPlant", FMU_DIR),
             "reference": Unit("AttitudeReference", FMU_DIR)}
    try:
        # An input no unit provides (the plant's collective `thrust`) keeps the FMU's value.
        for u in units.values():
            u.keep_inputs([n for n in u.inputs if any(o is not u and n in o.out_index for o in units.values())])
        links = {}
        for role, u in units.items():
            src = []
            for i, name in enumerate(u.inputs):
                owners = [o for o in units.values() if o is not u and name in o.out_index]
                if len(owners) != 1:
                    raise ValueError(f"input {u.name}.{name} has {len(owners)} sources")
                src.append((i, owners[0], owners[0].out_index[name]))
            links[role] = src
        for u in units.values():
            c = u.fmu.component
            u.check(u.fmu.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, duration), "setupExperiment")
            u.check(u.fmu.fmi2EnterInitializationMode(c), "enterInitializationMode")
            u.check(u.fmu.fmi2ExitInitializationMode(c), "exitInitializationMode")
            u.read_outputs()
        n = int(round(duration / h))
        log = np.empty((n, 10))
        plant, ctl = units["plant"], units["controller"]
        pre = [plant.out_index[v] for v in ("roll", "pitch", "yaw", "p", "q", "r")]
        post = [ctl.out_index[v] for v in ("Mx", "My", "Mz")]
        order = [(units[r], links[r]) for r in ("controller", "plant", "reference")]
        c0, t0 = time.thread_time(), time.perf_counter()
        for k in range(n):
            t = k * h
            log[k, 0] = t
            log[k, 1:7] = plant.out[pre]
            for u, link in order:
                for i, src, j in link:
                    u.inp[i] = src.out[j]
                u.write_inputs()
                u.do_step(t, h)
                u.read_outputs()
            log[k, 7:10] = ctl.out[post]
        return time.perf_counter() - t0, time.thread_time() - c0, log
    finally:
        for u in units.values():
            u.free()


def cosim_master(duration, h=1e-3):
    """The project's reusable master, examples/cosim.py, as a user would call it."""
    from cosim import CoSim

    with CoSim(controller="FtcController", fmu_dir=FMU_DIR) as sim:
        c0, t0 = time.thread_time(), time.perf_counter()
        out = sim.run(stop=duration, step=h)
        seconds, cpu = time.perf_counter() - t0, time.thread_time() - c0
    log = np.column_stack([out[c] for c in numpy_ftc.LOG_COLUMNS])
    return seconds, cpu, log


# ---------------------------------------------------------------- main

def check(name, log, core, tol_att, tol_rel_moment):
    c = numpy_ftc.compare(log, core)
    ok = c["attitude_rad"] <= tol_att and c["moment_Nm"] <= tol_rel_moment * max(1.0, c["moment_scale_Nm"]) and c["steps"] == len(core)
    print(f"  check {name}: max |Δattitude| = {c['attitude_rad']:.2e} rad, max |Δrate| = {c['rates_rad_s']:.2e} rad/s, "
          f"max |Δτ_cmd| = {c['moment_Nm']:.2e} N·m (of {c['moment_scale_Nm']:.1f}) over {c['steps']} steps -> {'same work' if ok else 'MISMATCH'}", flush=True)
    c["ok"] = bool(ok)
    return c


def timed(label, fn, repeats):
    """Runs fn (-> wall s, thread CPU s, log) `repeats` times: medians, all walls, last log."""
    times, cpus, last = [], [], None
    for i in range(repeats):
        s, c, last = fn()
        times.append(s)
        cpus.append(c)
        print(f"  {label}: run {i + 1}/{repeats}: {s:.3f} s wall, {c:.3f} s CPU", flush=True)
    return statistics.median(times), statistics.median(cpus), times, last


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration", type=float, default=30.0, help="closed-loop horizon (s), default 30")
    ap.add_argument("--repeats", type=int, default=3, help="repeats of each Python-driven run (median), default 3")
    ap.add_argument("--native-repeats", type=int, default=21, help="repeats of the native loops, default 21")
    ap.add_argument("--quick", action="store_true", help="5 s horizon, 1 repeat (smoke test)")
    ap.add_argument("--skip-fmu-build", action="store_true", help="fail instead of running `cargo xtask fmu` when FMUs are missing")
    ap.add_argument("--json", default=os.path.join(OUT, "peer_comparison.json"))
    a = ap.parse_args()
    if a.quick:
        a.duration, a.repeats, a.native_repeats = 5.0, 1, 5

    ensure_pythonfmu()
    info = machine()
    build(a.skip_fmu_build)
    core = core_reference(a.duration)
    res = {"machine": info, "preset": PRESET, "duration_s": a.duration, "step_s": 1e-3, "repeats": a.repeats, "runs": {}}

    print("(a) core, native", flush=True)
    nat = native(a.duration, a.native_repeats)
    res["runs"]["a_native_simulate"] = {"median_s": nat["simulate_median_s"], "cpu_median_s": nat["simulate_cpu_median_s"], "times_s": nat["simulate_s"]}
    res["runs"]["a_native_bare"] = {"median_s": nat["bare_median_s"], "cpu_median_s": nat["bare_cpu_median_s"], "times_s": nat["bare_s"],
                                    "allocs_while_stepping": nat["bare_allocs_while_stepping"]}
    print(f"  sim::simulate median {nat['simulate_median_s'] * 1e3:.2f} ms wall ({nat['simulate_cpu_median_s'] * 1e3:.2f} ms CPU), "
          f"bare loop median {nat['bare_median_s'] * 1e3:.2f} ms wall ({nat['bare_cpu_median_s'] * 1e3:.2f} ms CPU), {a.native_repeats} repeats", flush=True)

    print("(b) our FMUs through fmpy", flush=True)
    m, mc, ts, log = timed("examples/cosim.py CoSim.run", lambda: cosim_master(a.duration), a.repeats)
    res["runs"]["b_fmu_cosim"] = {"median_s": m, "cpu_median_s": mc, "times_s": ts, "check": check("FMUs (cosim.py)", log, core, TOL_ATTITUDE_FMU, 1e-9)}
    m, mc, ts, log = timed("minimal master", lambda: minimal_master("FtcController", FMU_DIR, a.duration), a.repeats)
    res["runs"]["b_fmu_minimal"] = {"median_s": m, "cpu_median_s": mc, "times_s": ts, "check": check("FMUs (minimal master)", log, core, TOL_ATTITUDE_FMU, 1e-9)}

    print("(c) NumPy peer", flush=True)

    def numpy_run():
        c0, t0 = time.thread_time(), time.perf_counter()
        log = numpy_ftc.simulate(duration=a.duration)
        return time.perf_counter() - t0, time.thread_time() - c0, log

    m, mc, ts, log = timed("NumPy closed loop", numpy_run, a.repeats)
    res["runs"]["c_numpy"] = {"median_s": m, "cpu_median_s": mc, "times_s": ts, "check": check("NumPy peer", log, core, TOL_ATTITUDE_PEER, TOL_MOMENT_REL_PEER)}

    print("(d) PythonFMU controller + our plant FMU through fmpy", flush=True)
    m, mc, ts, log = timed("PythonFMU, minimal master", lambda: minimal_master("FtcPythonController", OUT, a.duration), a.repeats)
    res["runs"]["d_pythonfmu"] = {"median_s": m, "cpu_median_s": mc, "times_s": ts, "check": check("PythonFMU peer", log, core, TOL_ATTITUDE_PEER, TOL_MOMENT_REL_PEER)}
    res["machine"]["loadavg_end"] = [round(x, 2) for x in os.getloadavg()]

    r = res["runs"]
    base = r["a_native_simulate"]["median_s"]
    base_cpu = r["a_native_simulate"]["cpu_median_s"]
    rows = [
        ("(a) core native, sim::simulate (47-channel log)", "a_native_simulate"),
        ("(a) core native, bare loop (no log)", "a_native_bare"),
        ("(b) our 3 FMUs via fmpy, examples/cosim.py", "b_fmu_cosim"),
        ("(b) our 3 FMUs via fmpy, minimal master", "b_fmu_minimal"),
        ("(c) NumPy peer", "c_numpy"),
        ("(d) PythonFMU controller + our plant/ref FMUs, minimal master", "d_pythonfmu"),
    ]
    print()
    print(f"== peer comparison: {PRESET}, {a.duration:g} s at 1 kHz, medians, one run on {info['cpu']} ({info['cores']} cores), "
          f"load {info['loadavg_start']} -> {res['machine']['loadavg_end']} ==")
    print("ratios to (a) = sim::simulate; 'CPU' = the thread's CPU time, which leaves out waiting for a core")
    print(f"{'run':<64} {'wall median':>12} {'x real time':>12} {'/ (a)':>8} {'CPU median':>12} {'CPU / (a)':>10}")
    for label, key in rows:
        s, c = r[key]["median_s"], r[key]["cpu_median_s"]
        r[key]["realtime_factor"] = a.duration / s
        r[key]["ratio_to_a"] = s / base
        r[key]["cpu_realtime_factor"] = a.duration / c
        r[key]["cpu_ratio_to_a"] = c / base_cpu
        print(f"{label:<64} {s * 1e3:>9.1f} ms {a.duration / s:>12.1f} {s / base:>8.2f} {c * 1e3:>9.1f} ms {c / base_cpu:>10.2f}")
    def both(f):
        return f("median_s"), f("cpu_median_s")

    targets = {
        "native closed loop >= 1000x real time (bare)": (both(lambda k: a.duration / r["a_native_bare"][k]), 1000.0),
        "native closed loop >= 1000x real time (sim::simulate)": (both(lambda k: a.duration / r["a_native_simulate"][k]), 1000.0),
        "NumPy peer / core (sim::simulate) >= 100": (both(lambda k: r["c_numpy"][k] / r["a_native_simulate"][k]), 100.0),
        "PythonFMU peer / our FMUs (same minimal master) >= 5": (both(lambda k: r["d_pythonfmu"][k] / r["b_fmu_minimal"][k]), 5.0),
    }
    res["targets"] = {}
    print()
    for name, ((wall, cpu), target) in targets.items():
        met = wall >= target
        res["targets"][name] = {"value": wall, "cpu_value": cpu, "target": target, "met": met, "met_on_cpu_time": cpu >= target}
        print(f"  {name}: wall {wall:.1f} -> {'met' if met else 'MISSED'}; CPU time {cpu:.1f} -> {'met' if cpu >= target else 'missed'}")
    checks_ok = all(v.get("check", {"ok": True})["ok"] for v in r.values())
    res["all_checks_same_work"] = checks_ok
    os.makedirs(os.path.dirname(a.json), exist_ok=True)
    with open(a.json, "w") as f:
        json.dump(res, f, indent=1)
    print(f"\nwrote {a.json}")
    if not checks_ok:
        print("a peer's trajectory does not match the core's: the comparison is not of the same work", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
