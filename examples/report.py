"""Generate docs/results.md: rerun the paper's cases, the alternative readings, the tuning and
the robustness sweep, and write every figure and table. No number in the document is typed
by hand: each one is computed below from a run.

    python examples/report.py                 # writes docs/results.md and docs/img/results/*.png
    python examples/report.py --check         # reruns everything, fails if docs/results.md differs
    python examples/report.py --duration 2 --quick --docs /tmp/r.md --img-dir /tmp/img --out /tmp/out

Backends: the Case 1/Case 2 runs and the reruns under other readings co-simulate the FMUs
through fmpy (examples/cosim.py) when it is available; the tuning search and the robustness
sweep (hundreds of runs) use the native CLI, and every FMU run is compared with the native run
of the same scenario (column "= native" of the table).
"""
from __future__ import annotations

import argparse
import difflib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

import ftc_plots
import paper_case1
import paper_case2
import report_hardened
import report_sensors
from claims import (ABLATIONS, CASE2_ABLATIONS, CONSTRAINT_SHARE, DEGRADED, DJ_ABLATIONS, SHOWS_EFFECT, claims, mean_rms,
                    per_axis)
from registry_sources import source_text
from ftc_results import (AXES, CHANNELS, ROOT, boundary, default_backend, duration_override, fmt, metrics, preset,
                         simulate_native, summary_native, variant, write_summary)

EQUAL_TOL = 1e-9
RECOVERED_THRESHOLD = 0.05  # rad: "recovered" = max |γ − γc| over the last 5 s below this
LAST_WINDOW = 5.0
SWEEP_OFFSETS_CM = [-6, -4, -2, 0, 2, 4, 6]
SWEEP_EFFS = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
QUICK_OFFSETS_CM = [-6, 0, 6]
QUICK_EFFS = [0.2, 1.0]

# The readings of docs/readings.md that we rerun under the alternative.
READINGS = [
    {
        "key": "remaining",
        "title": "effectiveness read as *remaining* (0.2, 0.17, 0.2)",
        "default": "λ = diag{0.2, 0.17, 0.2} is the *lost* fraction: effectiveness 0.8, 0.83, 0.8 after 5 s",
        "plant": {"effectiveness": [0.2, 0.17, 0.2]},
        "cases": ("case1", "case2"),
    },
    {
        "key": "thrust",
        "title": "eccentric moment from thrust, ρ̄ × [0, 0, m g]",
        "default": "eq. (7) as printed, Λ = v × ρ̄ (control moment × offset)",
        "plant": {"eccentric": "thrust"},
        "cases": ("case1", "case2"),
    },
    {
        "key": "signed",
        "title": "signed penalty, −ℓΓ sign(z₁ᵢ) Γ̂ᵢ (pᵀκ̂c)",
        "default": "penalty (28) as printed, the same direction on every axis",
        "ftc": {"penalty": "signed"},
        "cases": ("case2",),
    },
    {
        "key": "active-critic",
        "title": "an active critic (ours): Λc = 50, critic widths 0.5, signed penalty, ℓΓ = 1, l_κ = 20",
        "default": "the paper's critic: Λc = 0.75, widths b = 10 (flat features), ℓΓ = 0.15; l_κ = 1 (ours)",
        "ftc": {"critic_rate": 50.0, "critic_rbf": {"centres": [-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5], "widths": [0.5] * 7},
                "penalty": "signed", "ell_gamma": 1.0, "kappa_leakage": 20.0},
        "cases": ("case2",),
    },
]

# Where each parameter value comes from (the values themselves are read from the scenario files).

def v2s(v):
    if isinstance(v, bool):
        return "on" if v else "off"
    if isinstance(v, (int, float)):
        return f"{v:.6g}"
    if isinstance(v, str):
        return f"`{v}`"
    if isinstance(v, list):
        if all(x == v[0] for x in v):
            return f"{v2s(v[0])} ×{len(v)}"
        return "[" + ", ".join(v2s(x) for x in v) + "]"
    if isinstance(v, dict):
        return "; ".join(f"{k} {v2s(x)}" for k, x in v.items())
    return str(v)


# ----------------------------------------------------------------------------- per-run extras

def mean_rms_axes(t, err, lo, hi):
    """RMS of |γᵢ − γcᵢ| per axis over [lo, hi) (NaN when the window is empty)."""
    w = (t >= lo) & (t < hi)
    return np.sqrt((err[w] ** 2).mean(axis=0)) if w.any() else np.full(3, np.nan)

def window_stats(run, bnd=None, transient=2.0):
    t = run["time"]
    err = np.abs(np.column_stack([run[a] - run[a + "_ref"] for a in AXES]))

    def mx(lo, hi):
        w = (t >= lo) & (t < hi)
        return float(err[w].max()) if w.any() else float("nan")

    def rms(lo, hi):
        w = (t >= lo) & (t < hi)
        return float(np.sqrt((err[w] ** 2).mean())) if w.any() else float("nan")

    tend = float(t[-1]) + (t[1] - t[0] if len(t) > 1 else 0.0)
    lw = min(LAST_WINDOW, tend / 2)
    return {
        "rms_pre_shift": rms(2.0, 10.0), "rms_post_shift": rms(10.0, tend + 1),
        "rms_after_fault": rms(5.0, tend + 1), "mean_rms_after_fault": float(np.mean(mean_rms_axes(t, err, 5.0, tend + 1))),
        "mean_rms_post_shift": float(np.mean(mean_rms_axes(t, err, 10.0, tend + 1))),
        "max_before_22": mx(12.0, 22.0), "max_after_22": mx(22.0, tend + 1),
        "max_last": mx(tend - lw, tend + 1),
        "t_unbounded": (float(t[np.argmax((err >= 1.0).any(axis=1))]) if (err >= 1.0).any() else None),
        "outside_after_transient": float(((np.abs(np.column_stack([run[a] for a in AXES])) > bnd).any(axis=1) & (t >= transient)).sum() * (t[1] - t[0])) if bnd is not None else float("nan"),
        "chi_absmax": float(max(np.abs(run[f"chi_{x}"]).max() for x in "xyz")),
        "chi_growth_last_third": float(max(abs(run[f"chi_{x}"][-1] - run[f"chi_{x}"][int(2 * len(t) / 3)]) for x in "xyz")),
        "gamma_hat_absmax": float(max(np.abs(run[f"gamma_hat_{x}"]).max() for x in "xyz")),
        "penalty_max": float(np.abs(run["penalty_norm"]).max()),
        "kappa_hat_max": float(np.abs(run["kappa_hat_sum"]).max()),
    }


class Collector:
    """Keeps, for each run, its metrics and window statistics, and checks FMU runs against the
    native CLI."""

    def __init__(self, compare_native):
        self.rows = []
        self.compare_native = compare_native
        self.max_native_diff = 0.0

    def hook(self, reading="paper's reading"):
        def on_run(sc, run, m):
            extra = window_stats(run, boundary(sc), float(sc["transient"]))
            if self.compare_native and run.get("_backend") == "fmu":
                nat = simulate_native(sc)
                d = max(float(np.nanmax(np.abs(run[c] - nat[c]))) for c in CHANNELS if c in run and len(run[c]) == len(nat[c]))
                extra["native_diff"] = d
                self.max_native_diff = max(self.max_native_diff, d)
            self.rows.append({"scenario": sc, "metrics": m, "extra": extra, "reading": reading, "backend": run.get("_backend")})
        return on_run

    def get(self, name):
        for r in self.rows:
            if r["scenario"]["name"] == name:
                return r
        raise KeyError(name)


# ----------------------------------------------------------------------------- alternative readings

def reading_transform(rd):
    def tr(sc):
        s = json.loads(json.dumps(sc))
        s["name"] = f"{sc['name']}--{rd['key']}"
        for k, v in rd.get("plant", {}).items():
            s = variant(s, s["name"], **{f"plant__{k}": v})
        if s["controller"]["type"] == "ftc":
            for k, v in rd.get("ftc", {}).items():
                s = variant(s, s["name"], **{f"controller__params__{k}": v})
        return s
    return tr


# ----------------------------------------------------------------------------- ablations

COM_SWEEP_CM = [0, 10, 20, 30, 40, 45, 50, 55, 60, 65, 70, 75, 80]
QUICK_COM_SWEEP_CM = [0, 60]



def fixed_gain_value(run, fault_time):
    """The constant that replaces N(χ) in the `fixed-gain` ablation: the mean over the axes of the
    N(χᵢ) the adaptive run has reached at the fault (or at its end, if shorter), so the ablated
    controller starts the fault with the same gain but cannot raise it."""
    t = run["time"]
    k = int(np.searchsorted(t, fault_time)) if t[-1] >= fault_time else len(t) - 1
    k = min(k, len(t) - 1)
    return float(np.mean([run[f"N_{x}"][k] for x in "xyz"]))


def ablated(sc, key, name=None, fixed_gain=None):
    """A copy of the FTC scenario `sc` with the mechanism `key` of ABLATIONS removed."""
    _, params, switches = ABLATIONS[key]
    s = json.loads(json.dumps(sc))
    s["name"] = name or f"{sc['name']}--{key}"
    p = s["controller"]["params"]
    for k, v in params.items():
        if k not in p:
            raise KeyError(f"controller.params.{k}: no such FTC parameter")
        p[k] = v
    if switches:
        if "ablation" not in p:
            raise KeyError("controller.params.ablation: this ftc CLI has no ablation switches (rebuild it from main)")
        sw = dict(switches)
        if "fixed_gain" in sw:
            if not fixed_gain or fixed_gain <= 0:
                raise ValueError(f"fixed_gain must be > 0, got {fixed_gain}")
            sw["fixed_gain"] = fixed_gain
        p["ablation"] = dict(p["ablation"], **sw)
    return s


def run_batch(scens, out_dir, hook, workers=2, keep=()):
    """Native runs of `scens` (two at a time), CSV per run in `out_dir`, each handed to `hook`
    in the order given; returns the runs named in `keep`."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    kept = {}

    def one(sc):
        return sc, simulate_native(sc, out_dir / f"{sc['name']}.csv")

    with ThreadPoolExecutor(workers) as ex:
        for sc, r in ex.map(one, scens):
            hook(sc, r, metrics(r, sc))
            if sc["name"] in keep:
                kept[sc["name"]] = r
    return kept


def com_sweep(duration, quick, log, workers=2):
    """Case 1 (Δx along x at 10 s), both controllers, both gain sets, the shift grown until the
    nominal-inertia baseline degrades; returns {(gains, controller): [(cm, ratio, bounded)]} with
    ratio = RMS error after the shift / the same window of the run without the shift."""
    sizes = QUICK_COM_SWEEP_CM if quick else COM_SWEEP_CM
    bases = [("paper", "ftc", "paper-case1-dx-p4.5cm"), ("paper", "smc_ndo", "paper-case1-smc-ndo-dx-p4.5cm"),
             ("tuned", "ftc", "tuned-case1-dx-p4.5cm"), ("tuned", "smc_ndo", "tuned-case1-smc-ndo-dx-p4.5cm")]
    jobs = []
    for g, c, name in bases:
        b = duration_override(preset(name), duration)
        for cm in sizes:
            jobs.append(((g, c), cm, variant(b, f"{name}--dx{cm:g}cm", plant__com_offset=[cm / 100.0, 0.0, 0.0])))
    t0 = time.time()

    def one(j):
        r = simulate_native(j[2])
        return float(np.mean(window_stats(r)["mean_rms_post_shift"])), bool(r["_summary"]["bounded"])

    with ThreadPoolExecutor(workers) as ex:
        res = list(ex.map(one, jobs))
    out = {}
    for (key, cm, _), (rms, bd) in zip(jobs, res):
        out.setdefault(key, []).append([cm, rms, bd])
    for rows in out.values():
        ref = rows[0][1]
        for r in rows:
            r[1] = r[1] / ref if (r[2] and ref > 0) else float("nan")
    log(f"  CoM-shift sweep: {len(jobs)} native runs in {time.time() - t0:.0f} s")
    return {k: [tuple(r) for r in v] for k, v in out.items()}


def degraded_at(rows):
    """First shift (cm) at which the run is unbounded or its ratio reaches DEGRADED."""
    for cm, ratio, bd in rows:
        if cm > 0 and (not bd or (np.isfinite(ratio) and ratio >= DEGRADED)):
            return cm
    return None


# ----------------------------------------------------------------------------- matched baseline

def rate_gains_smc(p):
    """The baseline's linearised rate-loop gain at hover, ∂τ/∂s at s = 0: J*ᵢ(Kᵢ + k_swᵢ/φ)
    (tanh(s/φ) has slope 1/φ at 0); also J*ᵢKᵢ alone."""
    j = np.array(p["inertia"])
    k = np.array(p["reaching_gain"])
    sw = np.array(p["switching_gain"]) / p["boundary_layer"]
    return j * (k + sw), j * k


def matched_smc(ftc_run, ftc_sc, smc_sc, transient):
    """SMC+NDO with its linearised closed-loop bandwidths at hover matched to the FTC's.

    Linearised about hover (γ = ω = 0, no disturbance) the FTC's rate loop is J ż₃ = −k_a N(χ) z₃:
    𝔖 of (36) vanishes with ω and ω̇c, so the robust term ĥΨ tanh(·) does too, and the actor's
    features are flat (b = 10), so f̂ has no slope. Its rate bandwidth is k_a N(χᵢ)/J*ᵢ, with
    N(χᵢ) taken at its mean after the transient; its attitude bandwidth is k₁. The baseline's
    are Kᵢ + k_swᵢ/φ and c_s. Matched: c_s = k₁ and Kᵢ = k_a N̄ᵢ/J*ᵢ − k_swᵢ/φ; every other
    baseline parameter (observer, boundary layer, command filter) unchanged."""
    fp = ftc_sc["controller"]["params"]
    t = ftc_run["time"]
    w = t >= transient
    nbar = np.array([float(ftc_run[f"N_{x}"][w].mean()) for x in "xyz"])
    s = json.loads(json.dumps(smc_sc))
    s["name"] = f"{smc_sc['name']}--matched-bandwidth"
    p = s["controller"]["params"]
    j = np.array(ftc_sc["plant"]["inertia"])
    k = fp["ka"] * nbar / j - np.array(p["switching_gain"]) / p["boundary_layer"]
    if np.any(k <= 0):
        raise ValueError(f"matched reaching gain not positive: {k}")
    p["surface_slope"] = list(fp["k1"])
    p["reaching_gain"] = [float(x) for x in k]
    return s, nbar


def reading_of(sc):
    """The *reading* column of a verdict run, from its name."""
    parts = sc["name"].split("--")[1:]
    words = []
    for p in parts:
        if p in ABLATIONS:
            words.append(f"ablation: {p}")
        elif p == "matched-bandwidth":
            words.append("matched bandwidth")
        elif p.startswith("dx"):
            words.append(f"Δx = {p[2:-2]} cm")
        else:
            words.append(p)
    return ", ".join(words)


def verdict_runs(args, out_dir, img_dir, figs, log):
    """The runs behind the verdicts (native CLI): the ablation of each mechanism on Case 2,
    the baseline at matched bandwidth, the CoM-shift sweep and the ablations at the shift it
    finds. Returns the inputs of `claims` and of the sections *Ablations*, *Matched baseline*
    and *Despite ΔJ*."""
    abl = Collector(compare_native=False)
    hook = lambda sc, r, m: abl.hook(reading_of(sc))(sc, r, m)  # noqa: E731
    base, fixed = {}, {}
    scens = []
    for gs in ("paper", "tuned"):
        b = duration_override(preset(f"{gs}-case2-constrained"), args.duration)
        rb = simulate_native(b)
        base[gs] = (b, rb)
        fixed[gs] = fixed_gain_value(rb, float(b["plant"]["fault_time"]))
        scens += [ablated(b, k, fixed_gain=fixed[gs]) for k in CASE2_ABLATIONS]
    b, rb = base["paper"]
    smc_p = duration_override(preset("paper-case2-smc-ndo"), args.duration)
    matched, nbar = matched_smc(rb, b, smc_p, float(b["transient"]))
    scens.append(matched)
    log(f"  ablations and matched baseline: {len(scens)} native runs")
    run_batch(scens, out_dir, hook)

    sweep_rows = com_sweep(args.duration, args.quick, log)
    dxp = degraded_at(sweep_rows[("paper", "smc_ndo")])
    dxt = degraded_at(sweep_rows[("tuned", "smc_ndo")])
    cm = dxp if dxp is not None else max(r[0] for r in sweep_rows[("paper", "smc_ndo")])
    dj = []
    for name in ("paper-case1-dx-p4.5cm", "paper-case1-smc-ndo-dx-p4.5cm"):
        dj.append(variant(duration_override(preset(name), args.duration), f"{name}--dx{cm:g}cm", plant__com_offset=[cm / 100.0, 0.0, 0.0]))
    dj += [ablated(dj[0], k, fixed_gain=fixed["paper"]) for k in DJ_ABLATIONS]
    log(f"  ablations at Δx = {cm:g} cm: {len(dj)} native runs")
    run_batch(dj, out_dir, hook)

    # Effective rate gains: the FTC's k_a·N(χ(t)) against the baseline's J*(K + k_sw/φ).
    bt, rt = base["tuned"]
    g_pe, jk_pe = rate_gains_smc(smc_p["controller"]["params"])
    g_m, jk_m = rate_gains_smc(matched["controller"]["params"])
    smc_t = preset("tuned-case2-smc-ndo")["controller"]["params"]
    g_t, jk_t = rate_gains_smc(smc_t)
    ka_p, ka_t = b["controller"]["params"]["ka"], bt["controller"]["params"]["ka"]
    w = rb["time"] >= float(b["transient"])
    kn = np.column_stack([ka_p * rb[f"N_{x}"] for x in "xyz"])[w]
    times = [t for t in (2.0, 5.0, 10.0, 20.0) if t <= rb["time"][-1]] + [float(rb["time"][-1])]

    def at(run, ka, t):
        k = min(int(np.searchsorted(run["time"], t)), len(run["time"]) - 1)
        return [ka * run[f"N_{x}"][k] for x in "xyz"]

    gains = {
        "ftc_min": float(kn.min()) if kn.size else float("nan"), "ftc_max": float(kn.max()) if kn.size else float("nan"),
        "smc_jk": jk_pe, "smc_bl": g_pe - jk_pe, "times": times,
        "ftc_paper": [at(rb, ka_p, t) for t in times], "ftc_tuned": [at(rt, ka_t, t) for t in times],
        "smc": [("paper-equivalent", smc_p["controller"]["params"], jk_pe, g_pe), ("matched bandwidth", matched["controller"]["params"], jk_m, g_m),
                ("tuned", smc_t, jk_t, g_t)],
        "nbar": nbar,
    }
    p = img_dir / "effective_gain.png"
    ftc_plots.effective_gains([("paper gains", rb, ka_p, {"color": "tab:blue"}), ("tuned", rt, ka_t, {"color": "tab:purple"})],
                              [("paper-equivalent", g_pe, {"color": "tab:green", "ls": ":"}), ("matched bandwidth", g_m, {"color": "tab:olive", "ls": "--"}),
                               ("tuned", g_t, {"color": "tab:red", "ls": "-."})],
                              p, "Case 2: the FTC's effective rate gain k_a·N(χ) and the baseline's J*(K + k_sw/φ)")
    figs["effective_gain"] = p
    p = img_dir / "com_sweep.png"
    styles = {("paper", "ftc"): {"color": "tab:blue"}, ("paper", "smc_ndo"): {"color": "tab:green", "ls": ":"},
              ("tuned", "ftc"): {"color": "tab:purple"}, ("tuned", "smc_ndo"): {"color": "tab:red", "ls": "-."}}
    ftc_plots.com_shift_sweep([(f"{'FTC' if c == 'ftc' else 'SMC+NDO'}, {gs} gains", [r[0] for r in rows], [r[1] for r in rows], styles[(gs, c)])
                               for (gs, c), rows in sorted(sweep_rows.items())], DEGRADED, p,
                              "Case 1: CoM shift along x at 10 s, RMS error after it relative to no shift")
    figs["com_sweep"] = p
    return {"abl": abl, "sweep": sweep_rows, "dx_paper": dxp, "dx_tuned": dxt, "dj_cm": cm,
            "dj_base": dj[0]["name"], "dj_smc": dj[1]["name"], "matched_name": matched["name"], "gains": gains, "fixed_gain": fixed,
            "dj_mass": float(b["plant"]["mass"]), "dj_inertia": b["plant"]["inertia"]}


# ----------------------------------------------------------------------------- tuning

def run_tune_example(log):
    """`cargo run --release -p ftc-core --example tune`: the grid search behind the tuned presets."""
    out = subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "ftc-core", "--example", "tune"], cwd=ROOT,
                         check=True, capture_output=True, text=True).stdout
    rows = []
    best = {}
    for line in out.splitlines():
        if line.startswith("# best"):
            ctrl = line.split()[2].rstrip(":")
            best[ctrl] = line
            continue
        if line.startswith("controller,") or not line.strip():
            continue
        c, s, g = line.split(",", 2)
        gains = {kv.split("=")[0]: float(kv.split("=")[1]) for kv in g.split()}
        rows.append((c, float(s) if s.lower() != "nan" else float("nan"), gains))
    log(f"  tune example: {len(rows)} candidates")
    return rows, best


def refine_scores(duration, log, workers=2):
    """Our refinement of the same search, for both controllers alike: the 3×3×3 grid of
    {½, 1, 2} × each tuned gain (the example's winners touch its grid edges)."""
    base = [duration_override(preset(f"paper-case1-{s}"), duration) for s, _ in paper_case1.OFFSETS]
    ftc_t = preset("tuned-case1-dx-m4cm")["controller"]["params"]
    smc_t = preset("tuned-case1-smc-ndo-dx-m4cm")["controller"]["params"]
    cands = []
    for f1 in (0.5, 1, 2):
        for f2 in (0.5, 1, 2):
            for f3 in (0.5, 1, 2):
                cands.append(("ftc", {"k1": ftc_t["k1"][0] * f1, "ka": ftc_t["ka"] * f2, "kN": ftc_t["kn"] * f3}))
                cands.append(("smc_ndo", {"c_s": smc_t["surface_slope"][0] * f1, "K": smc_t["reaching_gain"][0] * f2, "L": smc_t["observer_gain"] * f3}))

    def scen(ctrl, g, b):
        s = json.loads(json.dumps(b))
        if ctrl == "ftc":
            s["controller"] = {"type": "ftc", "params": dict(preset("paper-case1-dx-m4cm")["controller"]["params"], k1=[g["k1"]] * 3, ka=g["ka"], kn=g["kN"])}
        else:
            s["controller"] = {"type": "smc_ndo", "params": dict(preset("paper-case1-smc-ndo-dx-m4cm")["controller"]["params"],
                                                                surface_slope=[g["c_s"]] * 3, reaching_gain=[g["K"]] * 3, observer_gain=g["L"])}
        return s

    jobs = [(ci, b) for ci in range(len(cands)) for b in base]
    with ThreadPoolExecutor(workers) as ex:
        sums = list(ex.map(lambda j: summary_native(scen(cands[j[0]][0], cands[j[0]][1], j[1])), jobs))
    out = []
    for ci, (ctrl, g) in enumerate(cands):
        ms = [sums[k] for k, j in enumerate(jobs) if j[0] == ci]
        ok = all(m["bounded"] and m["saturated_fraction"] <= 0.01 for m in ms)
        score = max(sum(m["rms_error"]) / 3 for m in ms) if ok else float("nan")
        out.append((ctrl, score, g))
    log(f"  refinement: {len(cands)} candidates × {len(base)} scenarios")
    return out


# ----------------------------------------------------------------------------- sweep

def sweep(duration, quick, log, workers=2):
    offs = QUICK_OFFSETS_CM if quick else SWEEP_OFFSETS_CM
    effs = QUICK_EFFS if quick else SWEEP_EFFS
    jobs = []
    for ctrl, name in [("ftc", "tuned-case1-dx-m4cm"), ("smc_ndo", "tuned-case1-smc-ndo-dx-m4cm")]:
        base = duration_override(preset(name), duration)
        d = float(base["duration"])
        base["transient"] = d - min(LAST_WINDOW, d / 2)  # so the CLI's max_error is the last-window max
        for axis, k in [("x", 0), ("y", 1)]:
            for i, e in enumerate(effs):
                for j, o in enumerate(offs):
                    off = [0.0, 0.0, 0.0]
                    off[k] = o / 100.0
                    s = variant(base, f"sweep-{ctrl}-{axis}{o}-{e}", plant__com_offset=off, plant__effectiveness=[e] * 3)
                    jobs.append(((ctrl, axis), i, j, s))
    t0 = time.time()
    with ThreadPoolExecutor(workers) as ex:
        sums = list(ex.map(lambda j: summary_native(j[3]), jobs))
    maps = {}
    for (key, i, j, _), m in zip(jobs, sums):
        maps.setdefault(key, np.full((len(effs), len(offs)), np.nan))
        maps[key][i, j] = max(m["max_error"]) if m["bounded"] else np.nan
    log(f"  sweep: {len(jobs)} native runs in {time.time() - t0:.0f} s")
    return maps, offs, effs


# ----------------------------------------------------------------------------- document

def table_rows(rows, rel):
    head = ("| run | controller | gains | reading | RMS φ/θ/ψ (rad) | IAE φ/θ/ψ (rad·s) | max φ/θ/ψ (rad) | "
            "max in 3 s after fault at 5 s | max in 3 s after CoM shift at 10 s | ∫τ² dt x/y/z (N²m²s) | "
            "time outside (s) | largest excursion (rad) | saturated | bounded | = native |")
    lines = [head, "|" + "|".join(["---"] * (head.count("|") - 1)) + "|"]
    for r in rows:
        m, sc = r["metrics"], r["scenario"]
        peaks = {p["event"]: p["max_error"] for p in m["fault_peaks"]}
        gains = "tuned" if sc["name"].startswith("tuned") else "paper"
        nd = r["extra"].get("native_diff")
        eq = "—" if nd is None else ("✓" if nd <= EQUAL_TOL else "✗")
        lines.append("| " + " | ".join([
            f"`{sc['name']}`", "FTC" if m["controller"] == "ftc" else "SMC+NDO", gains, r["reading"],
            per_axis(m["rms_error"]), per_axis(m["iae"]), per_axis(m["max_error"]),
            per_axis(peaks.get("effectiveness", [float("nan")] * 3)), per_axis(peaks.get("com_offset", [float("nan")] * 3)),
            per_axis(m["control_effort"]), fmt(m["time_outside_constraint"]), fmt(m["largest_excursion"]),
            fmt(m["saturated_fraction"]), "yes" if m["bounded"] else "**no**", eq]) + " |")
    return lines


def img(figs, key, rel, caption):
    p = figs[key]
    alt = caption.replace("[", "(").replace("]", ")")
    return f"![{alt}]({rel}/{Path(p).name})\n\n*{caption}*\n"


def verdict_sections(V, figs, rel, col):
    """Sections *Ablations*, *Matched baseline* and *Despite ΔJ* (the evidence the claims cite)."""
    L = ["## Ablations\n"]
    L.append("Each mechanism the paper credits, removed by a switch of the scenario file and rerun natively on Case 2 (Δx = 4.5 cm); the runs are the rows "
             "`*-case2-constrained--<ablation>` of the table above (column *reading*). A claim about a mechanism is **reproduced** or **partly reproduced** only "
             f"if its ablation shows the effect: removing the mechanism worsens the claimed metric by at least {SHOWS_EFFECT:.0%}, or, for the time outside "
             f"the constraint set, gives back at least {CONSTRAINT_SHARE:.0%} of the reduction the constraint brings.\n")
    L.append("| ablation | removed | paper gains: mean RMS (rad) | time outside (s) | largest excursion (rad) | tuned: mean RMS (rad) | time outside (s) |\n|---|---|---|---|---|---|---|")
    A = V["abl"].get
    for key in ["no-constraint"] + CASE2_ABLATIONS:
        cells = []
        for gs in ("paper", "tuned"):
            r = col.get(f"{gs}-case2-unconstrained") if key == "no-constraint" else A(f"{gs}-case2-constrained--{key}")
            m = r["metrics"]
            cells += [fmt(mean_rms(r)), fmt(m["time_outside_constraint"], 4)] + ([fmt(m["largest_excursion"])] if gs == "paper" else [])
        L.append(f"| {key} | {ABLATIONS[key][0]} | " + " | ".join(cells) + " |")
    cells = []
    for gs in ("paper", "tuned"):
        m = col.get(f"{gs}-case2-constrained")
        cells += [fmt(mean_rms(m)), fmt(m["metrics"]["time_outside_constraint"], 4)] + ([fmt(m["metrics"]["largest_excursion"])] if gs == "paper" else [])
    L.append("| none | (the full law) | " + " | ".join(cells) + " |")
    L.append(f"\nThe `no-constraint` row is the paper's own control group, `*-case2-unconstrained`. The `fixed-gain` constant is N = {fmt(V['fixed_gain']['paper'])} (paper gains) "
             f"and {fmt(V['fixed_gain']['tuned'])} (tuned): the mean over the axes of the N(χᵢ) the adaptive run has reached at the fault.\n")

    G = V["gains"]
    L.append("## Matched baseline\n")
    nb = G["nbar"]
    mp = G["smc"][1][1]
    L.append("The paper-equivalent SMC+NDO gains copy the FTC's numbers (c_s = k₁, K = k_a), but the two laws use them differently: the FTC's rate-loop gain is "
             "k_a·N(χ), the baseline's J*(K + k_sw/φ). The comparison at matched closed-loop conditions matches the **linearised bandwidths at hover**. "
             "About hover (γ = ω = 0, no disturbance) the FTC's rate loop is J ż₃ = −k_a N(χ) z₃ (the regressor 𝔖 of (36) vanishes with ω and ω̇c, so the robust "
             "term ĥΨ tanh(·) does too; with b = 10 the actor's features are flat, so f̂ has no slope), a rate bandwidth k_a N(χᵢ)/J*ᵢ and an attitude bandwidth k₁. "
             "The baseline's are Kᵢ + k_swᵢ/φ and c_s. Matched: c_s = k₁ and Kᵢ = k_a N̄ᵢ/J*ᵢ − k_swᵢ/φ, with N̄ᵢ the mean of N(χᵢ) after the transient of the "
             f"paper-gain run (N̄ = {per_axis(nb)}); this gives K = {per_axis(mp['reaching_gain'])} and c_s = {per_axis(mp['surface_slope'])}. "
             f"Observer, boundary layer and filter are unchanged. Run: row `{V['matched_name']}`. The tuned-both comparison (rows `tuned-case2-*`) stays.\n")
    hdr = " | ".join(f"t = {fmt(t)} s" for t in G["times"])
    L.append(f"| controller | rate gain (N·m·s/rad), x / y / z | {hdr} |\n|---|---|" + "---|" * len(G["times"]))
    L.append("| FTC, paper gains | k_a·N(χ(t)) | " + " | ".join(per_axis(v) for v in G["ftc_paper"]) + " |")
    L.append("| FTC, tuned | k_a·N(χ(t)) | " + " | ".join(per_axis(v) for v in G["ftc_tuned"]) + " |")
    for label, _, jk, gg in G["smc"]:
        L.append(f"| SMC+NDO, {label} | J*K (constant) | " + " | ".join(per_axis(jk) for _ in G["times"]) + " |")
        L.append(f"| SMC+NDO, {label} | J*(K + k_sw/φ) (constant) | " + " | ".join(per_axis(gg) for _ in G["times"]) + " |")
    L.append("")
    L.append(img(figs, "effective_gain", rel, "The FTC's effective rate gain k_a·N(χ) over time beside the baseline's constant J*(K + k_sw/φ) (paper-equivalent, matched, tuned)"))

    L.append("## Despite ΔJ\n")
    sw = V["sweep"]
    m, jst = V["dj_mass"], V["dj_inertia"]
    L.append("Case 1 with the CoM shift along x at 10 s grown until the nominal-inertia baseline degrades measurably: RMS error from 10 s to the end at least "
             f"×{DEGRADED:g} of the same window of the run without the shift, or the run unbounded. The shift Δx adds mΔx² to J_yy and J_zz (parallel axis, (5)–(6)). "
             "Each cell: RMS after the shift / RMS without it (— = unbounded).\n")
    keys = [("paper", "ftc"), ("paper", "smc_ndo"), ("tuned", "ftc"), ("tuned", "smc_ndo")]
    L.append("| Δx | ΔJ_yy / J*_yy | " + " | ".join(f"{'FTC' if c == 'ftc' else 'SMC+NDO'}, {gs}" for gs, c in keys) + " |\n|---|---|" + "---|" * len(keys))
    for i, (cm, _, _) in enumerate(sw[keys[0]]):
        L.append(f"| {cm:g} cm | {fmt(m * (cm / 100) ** 2 / jst[1])} | " + " | ".join(fmt(sw[k][i][1]) if sw[k][i][2] else "—" for k in keys) + " |")
    L.append("")
    dxp, dxt = V["dx_paper"], V["dx_tuned"]
    L.append(f"Found: the paper-equivalent baseline degrades from Δx = {fmt(dxp) if dxp is not None else '— (not within the grid)'} cm, the tuned baseline from "
             f"{fmt(dxt) if dxt is not None else '— (not within the grid)'} cm. At {V['dj_cm']:g} cm the FTC (paper gains) and its ablations are rows "
             f"`{V['dj_base']}*`, the baseline row `{V['dj_smc']}`.\n")
    L.append(img(figs, "com_sweep", rel, "CoM-shift sweep: RMS error after the shift relative to no shift, both controllers, both gain sets"))
    return L


def build_document(res, rel, backend_cases, args):
    col, alt_rows, figs = res["col"], res["alt_rows"], res["figs"]
    L = []
    L.append("# Results: reproducing Yang et al., Drones 2023, 7, 107\n")
    L.append("Generated by `python examples/report.py` (check with `python examples/report.py --check`). "
             "Every number below is computed by that script from the runs it makes; nothing is typed by hand.\n")
    L.append(f"- Case 1 and Case 2: backend **{backend_cases}** "
             f"({'FtcController.fmu / SmcNdoController.fmu against QuadrotorPlant.fmu through fmpy, `examples/cosim.py`' if backend_cases == 'fmu' else 'the native `ftc` CLI — the FMUs were not available when this was generated'}).")
    if backend_cases == "fmu":
        L.append(f"  Every one of those runs was rerun with the native CLI on the same scenario file: largest difference over all logged channels {fmt(col.max_native_diff)} (tolerance {EQUAL_TOL:g}; column \"= native\").")
    L.append(f"- Reruns under other readings: backend **{res['alt_backend']}**. Tuning search and robustness sweep: the native `ftc` CLI (same core, hundreds of runs).")
    L.append(f"- Horizon {fmt(res['duration'])} s, step {fmt(res['step'])} s; metrics after the {fmt(res['transient'])} s transient unless stated.\n")
    L.append("Scripts: `examples/paper_case1.py` and `examples/paper_case2.py` (CSV per run in `out/`, figures, `out/summary.json`), `examples/report.py` (this document).\n")

    L.append("## The paper's claims, one by one\n")
    L.append("| # | claim | verdict | evidence |\n|---|---|---|---|")
    for i, (c, v, e) in enumerate(claims(col, alt_rows, res["verdicts"], [o for o, _ in paper_case1.OFFSETS]), 1):
        # A bare | (as in |γ|) would end the table cell.
        L.append(f"| {i} | {c.replace('|', chr(92) + '|')} | {v} | {e.replace('|', chr(92) + '|')} |")
    L.append("")
    L.append("Reading choices (what the paper says, what we chose, why) are in `docs/readings.md`, the equation-to-code map in `docs/paper-map.md`; the reruns under each alternative are in the table below (column *reading*) and in the section *Other readings*.\n")

    L.append("## Metrics\n")
    L.append("One row per controller × case (and per alternative reading). Errors |γ − γc| per axis roll φ / pitch θ / yaw ψ. "
             "RMS, IAE, max: after the transient. Fault windows: the 3 s after the fault at 5 s and after the CoM shift at 10 s. "
             "∫τ² dt of the commanded moment. Time outside: time with some |γᵢ| above k_b√c_κ; the baseline is judged against the FTC's default boundary. "
             "Saturated: fraction of steps with some axis at its limit. Bounded: |γ − γc| < 1 rad and |ω| < 50 rad/s throughout. "
             "= native: the FMU run equals the native run to within the tolerance.\n")
    L.extend(table_rows(col.rows + alt_rows + res["verdicts"]["abl"].rows, rel))
    L.append("")
    L.extend(verdict_sections(res["verdicts"], figs, rel, col))

    L.append("## Figures: Case 1 (paper Figs. 3–8)\n")
    L.append("The paper's α, β, μ are our roll φ, pitch θ, yaw ψ; its δa, δe, δr are Mx, My, Mz. "
             "Each figure: left FTC, right SMC+NDO; top the paper's (paper-equivalent) gains, bottom the tuned gains; one line per CoM offset.\n")
    for k, cap in [("case1_roll", "Case 1 roll (Fig. 3)"), ("case1_yaw", "Case 1 yaw (Fig. 4)"), ("case1_pitch", "Case 1 pitch (Fig. 5)"),
                   ("case1_My", "Case 1 pitch moment (Fig. 6)"), ("case1_Mx", "Case 1 roll moment (Fig. 7)"), ("case1_Mz", "Case 1 yaw moment (Fig. 8)"),
                   ("case1_adaptive", "Case 1 FTC adaptive states χ, N(χ), Γ̂, ĥ (Δx = −4 and 4.5 cm)")]:
        L.append(img(figs, k, rel, cap))
    L.append("## Figures: Case 2 (paper Figs. 9–10)\n")
    for k, cap in [("case2_attitude_paper", "Case 2, paper gains: constrained vs unconstrained FTC and SMC+NDO, with the constraint boundary"),
                   ("case2_attitude_tuned", "Case 2, tuned gains: constrained vs unconstrained FTC and SMC+NDO"),
                   ("case2_adaptive_paper", "Case 2, paper gains: χ, N(χ), Γ̂, ĥ with and without the constraint"),
                   ("case2_adaptive_tuned", "Case 2, tuned gains: χ, N(χ), Γ̂, ĥ"),
                   ("case2_moments_paper", "Case 2, paper gains: applied moments"), ("case2_moments_tuned", "Case 2, tuned gains: applied moments")]:
        L.append(img(figs, k, rel, cap))

    L.append("## Other readings\n")
    L.append("Each reading of the paper that changes a claim, rerun under the alternative (rows with that *reading* in the table).\n")
    for rd in READINGS:
        L.append(f"### {rd['title']}\n")
        L.append(f"Default: {rd['default']}. Rerun: {', '.join('Case 1 (paper gains)' if c == 'case1' else 'Case 2 (both gain sets)' for c in rd['cases'])}.\n")
        for k in sorted(f for f in figs if f.startswith(f"alt_{rd['key'].replace('-', '_')}_")):
            L.append(img(figs, k, rel, f"{rd['title']}: {k}"))

    L.append("## How each controller was tuned\n")
    L.append("`cargo run --release -p ftc-core --example tune` (crates/ftc-core/examples/tune.rs): the same grid search for both controllers — "
             "three gains each, the same number of candidates per gain, every other parameter at its default; each candidate is scored on the four Case 1 scenarios "
             "by the worst, over the four, of the mean RMS error after the transient; candidates that leave the bounded set or saturate more than 1 % of the time are discarded. "
             "The winners are the `tuned` presets.\n")
    tune = res.get("tune")
    if tune:
        rows, best = tune
        for ctrl in ("ftc", "smc_ndo"):
            rs = sorted([r for r in rows if r[0] == ctrl and math.isfinite(r[1])], key=lambda r: r[1])
            nan = sum(1 for r in rows if r[0] == ctrl and not math.isfinite(r[1]))
            L.append(f"**{'FTC' if ctrl == 'ftc' else 'SMC+NDO'}** — {len(rs) + nan} candidates, {nan} discarded; best five:\n")
            L.append("| gains | worst mean RMS (rad) |\n|---|---|")
            for _c, s, gg in rs[:5]:
                L.append(f"| {', '.join(f'{k} = {v:g}' for k, v in gg.items())} | {fmt(s, 4)} |")
            L.append("")
        L.append(img(figs, "tuning", rel, "Tuning scores of the example's grid (best value of the third gain)"))
    else:
        L.append("*(tuning search skipped in this quick run)*\n")
    ref = res.get("refine")
    if ref:
        edge_txt = []
        if tune:
            for ctrl in ("ftc", "smc_ndo"):
                rs = [r for r in tune[0] if r[0] == ctrl]
                fin = [r for r in rs if math.isfinite(r[1])]
                if not fin:
                    continue
                b = min(fin, key=lambda r: r[1])[2]
                on = [k for k in b if b[k] in (min(r[2][k] for r in rs), max(r[2][k] for r in rs))]
                edge_txt.append(f"{'FTC' if ctrl == 'ftc' else 'SMC+NDO'}: {', '.join(on) if on else 'none'}")
        L.append(f"Gains of the example's winners that lie on the edge of its grid — {'; '.join(edge_txt) if edge_txt else '(not run)'}. "
                 "A winner on an edge means the search stopped at its grid, not at an optimum, so this report refines both alike: "
                 "the 3 × 3 × 3 grid of ½, 1 and 2 times each tuned gain, same score.\n")
        L.append("| controller | tuned preset score | best refined gains | refined score |\n|---|---|---|---|")
        for ctrl in ("ftc", "smc_ndo"):
            rs = [r for r in ref if r[0] == ctrl and math.isfinite(r[1])]
            mid = [r for r in ref if r[0] == ctrl][13]  # factors (1, 1, 1)
            b = min(rs, key=lambda r: r[1]) if rs else None
            L.append(f"| {'FTC' if ctrl == 'ftc' else 'SMC+NDO'} | {fmt(mid[1], 4)} | {', '.join(f'{k} = {v:g}' for k, v in b[2].items()) if b else '—'} | {fmt(b[1], 4) if b else '—'} |")
        L.append("")
        fb = min((r for r in ref if r[0] == "ftc" and math.isfinite(r[1])), key=lambda r: r[1])
        sb = min((r for r in ref if r[0] == "smc_ndo" and math.isfinite(r[1])), key=lambda r: r[1])
        L.append(f"After refinement the ratio of the FTC's score to the baseline's is {fmt(fb[1] / sb[1])} (before: "
                 f"{fmt([r for r in ref if r[0] == 'ftc'][13][1] / [r for r in ref if r[0] == 'smc_ndo'][13][1])}). The table and figures use the `tuned` presets.")
        edges = []
        for ctrl, b in (("FTC", fb), ("SMC+NDO", sb)):
            centre = [r for r in ref if r[0] == ("ftc" if ctrl == "FTC" else "smc_ndo")][13][2]
            on_edge = [k for k in b[2] if b[2][k] != centre[k]]
            edges.append(f"{ctrl}: {', '.join(on_edge) if on_edge else 'none'}")
        L.append(f"Gains of the refined winners that lie on the edge of the refined grid — {'; '.join(edges)}. "
                 "Where a winner lies on an edge the search has not converged: the score keeps falling as the gains grow, "
                 "until the saturation or boundedness filter stops it. The comparison is therefore one of equal search effort, not of each controller's best.")
        ft = g_tuned = col.get("tuned-case2-constrained")["metrics"]["control_effort"]
        stt = col.get("tuned-case2-smc-ndo")["metrics"]["control_effort"]
        L.append(f"Control effort ∫τ² dt (sum of axes), Case 2 tuned: FTC {fmt(sum(ft))}, SMC+NDO {fmt(sum(stt))} N²m²s.\n")
        del g_tuned
    L.append("## Robustness beyond the paper\n")
    sw = res["sweep"]
    maps, offs, effs = sw
    L.append(f"Tuned gains, both controllers; CoM offset {offs[0]}…{offs[-1]} cm along x or along y at 10 s × remaining effectiveness "
             f"{effs[0]:g}…{effs[-1]:g} (the same on every axis) from 5 s; disturbances as in the paper; native CLI. "
             f"**Recovered** means the largest |γᵢ − γcᵢ| over the last {fmt(min(LAST_WINDOW, res['duration'] / 2))} s is below {RECOVERED_THRESHOLD:g} rad.\n")
    L.append("| controller | offset axis | cells | bounded | recovered | worst last-window error (rad) |\n|---|---|---|---|---|---|")
    for key in sorted(maps):
        v = maps[key]
        nbd = int(np.sum(~np.isnan(v)))
        nrec = int(np.sum(v[~np.isnan(v)] < RECOVERED_THRESHOLD))
        L.append(f"| {'FTC' if key[0] == 'ftc' else 'SMC+NDO'} | {key[1]} | {v.size} | {nbd} | {nrec} | {fmt(float(np.nanmax(v))) if nbd else '—'} |")
    L.append("")
    for key in sorted(maps):
        v = maps[key]
        rows_rec = [effs[i] for i in range(len(effs)) if np.all(v[i] < RECOVERED_THRESHOLD)]
        rows_b = [effs[i] for i in range(len(effs)) if np.all(~np.isnan(v[i]))]
        L.append(f"- {'FTC' if key[0] == 'ftc' else 'SMC+NDO'}, offset along {key[1]}: recovered at every offset for effectiveness ≥ "
                 f"{fmt(min(rows_rec)) if rows_rec else '— (none)'}; bounded at every offset for effectiveness ≥ {fmt(min(rows_b)) if rows_b else '— (none)'}.")
    bp = preset("tuned-case1-dx-m4cm")["plant"]
    l_star = max(bp["disturbance"]["amplitude"]) * bp["disturbance"]["scale"] / min(bp["moment_limit"])
    L.append(f"- Authority: with u_max = {fmt(min(bp['moment_limit']))} N·m the remaining moment l·u_max falls below the largest disturbance amplitude "
             f"({fmt(max(bp['disturbance']['amplitude']) * bp['disturbance']['scale'])} N·m) for l < {fmt(l_star)}; below that neither controller can reject the disturbance, whatever the CoM offset.")
    L.append("")
    L.append(img(figs, "sweep", rel, "Recovered region (green) of both controllers"))

    L.append(report_hardened.section(res["hardened"], rel))
    L.append("## Real sensors\n")
    L.append(report_sensors.BEGIN + res["sensors"] + report_sensors.END + "\n")
    L.append("## Parameters\n")
    L.append("Values read from the scenario files (`ftc show <preset>`); **ours** marks a value the paper does not give.\n")
    p1 = preset("paper-case1-dx-m4cm")
    t1 = preset("tuned-case1-dx-m4cm")
    s1 = preset("paper-case1-smc-ndo-dx-m4cm")
    st1 = preset("tuned-case1-smc-ndo-dx-m4cm")
    L.append("| parameter | paper's reading (default) | tuned | source |\n|---|---|---|---|")
    for k in ("step", "duration", "transient"):
        L.append(f"| scenario `{k}` | {v2s(p1[k])} | | {source_text('scenario', k)} |")
    L.append(f"| reference | {v2s(p1['reference']['roll'])}; pitch {v2s(p1['reference']['pitch'])}; yaw {v2s(p1['reference']['yaw'])} | | paper (Section 6); roll before 1 s **ours** |")
    for k, v in p1["plant"].items():
        L.append(f"| plant `{k}` | {v2s(v)} | | {source_text('plant', k)} |")
    for k, v in p1["controller"]["params"].items():
        tv = t1["controller"]["params"][k]
        L.append(f"| FTC `{k}` | {v2s(v)} | {v2s(tv) if tv != v else ''} | {source_text('ftc', k)} |")
    for k, v in s1["controller"]["params"].items():
        tv = st1["controller"]["params"][k]
        L.append(f"| SMC+NDO `{k}` | {v2s(v)} | {v2s(tv) if tv != v else ''} | {source_text('smc_ndo', k)} |")
    L.append("")
    return "\n".join(L) + "\n"


# ----------------------------------------------------------------------------- main

def generate(args, log):
    backend = args.backend or default_backend()
    out_dir, img_dir = Path(args.out), Path(args.img_dir)
    img_dir.mkdir(parents=True, exist_ok=True)
    col = Collector(compare_native=(backend == "fmu"))
    figs = {}
    log(f"Case 1 ({backend})")
    r1 = paper_case1.run(out_dir, img_dir, args.duration, backend, log=log, on_run=col.hook())
    figs.update(r1["figures"])
    write_summary(out_dir, "case1", r1["table"], r1["backend"])
    del r1
    log(f"Case 2 ({backend})")
    r2 = paper_case2.run(out_dir, img_dir, args.duration, backend, log=log, on_run=col.hook())
    figs.update(r2["figures"])
    write_summary(out_dir, "case2", r2["table"], r2["backend"])
    del r2
    alt_backend = args.alt_backend or "native"
    alt_col = Collector(compare_native=(alt_backend == "fmu"))
    for rd in READINGS:
        tr = reading_transform(rd)
        tag = "alt_" + rd["key"].replace("-", "_")
        log(f"Reading: {rd['key']}")
        if "case1" in rd["cases"]:
            r = paper_case1.run(out_dir, img_dir, args.duration, alt_backend, log=log, gains=["paper"], transform=tr, tag=tag + "_case1",
                                title_extra=f" — {rd['key']}", axes=("pitch",), moments=False, adaptive=False, on_run=alt_col.hook(rd["key"]))
            figs.update(r["figures"])
            del r
        if "case2" in rd["cases"]:
            r = paper_case2.run(out_dir, img_dir, args.duration, alt_backend, log=log, transform=tr, tag=tag + "_case2",
                                title_extra=f" — {rd['key']}", moments=False, adaptive=(rd["key"] in ("signed", "active-critic")),
                                on_run=alt_col.hook(rd["key"]), members=None if "plant" in rd else ("constrained", "unconstrained"))
            figs.update(r["figures"])
            del r
    col.max_native_diff = max(col.max_native_diff, alt_col.max_native_diff)
    log("Ablations, matched baseline, CoM-shift sweep (native)")
    verdicts = verdict_runs(args, out_dir, img_dir, figs, log)
    res = {"col": col, "alt_rows": alt_col.rows, "figs": figs, "alt_backend": alt_backend, "verdicts": verdicts}
    sc0 = col.rows[0]["scenario"]
    res.update(duration=float(sc0["duration"]), step=float(sc0["step"]), transient=float(sc0["transient"]))
    if not args.quick:
        log("Tuning (cargo run --release -p ftc-core --example tune)")
        res["tune"] = run_tune_example(log)
        ftc_plots.tuning_maps(res["tune"][0], img_dir / "tuning.png")
        figs["tuning"] = img_dir / "tuning.png"
        res["refine"] = refine_scores(args.duration, log)
    log("Robustness sweep (native)")
    res["sweep"] = sweep(args.duration, args.quick, log)
    ftc_plots.heatmaps(res["sweep"][0], res["sweep"][1], res["sweep"][2], RECOVERED_THRESHOLD, img_dir / "sweep.png",
                       "Robustness: CoM offset × remaining effectiveness, tuned gains")
    figs["sweep"] = img_dir / "sweep.png"
    log(f"Hardened law: Case 1, Case 2, vehicle family ({backend}), one ablation per repair (native)")
    res["hardened"] = report_hardened.run(img_dir, args.duration, log, backend=backend)
    figs.update(res["hardened"]["figs"])
    log("Real sensors: every law, noise x motor lag, heading, mechanisms (native examples)")
    res["sensors"] = report_sensors.section()
    docs = Path(args.docs)
    rel = os.path.relpath(img_dir, docs.parent)
    return build_document(res, rel, backend, args), figs


def main(argv=None):
    ap = argparse.ArgumentParser(description="Generate docs/results.md")
    ap.add_argument("--check", action="store_true", help="regenerate into a temporary directory and fail if docs/results.md differs")
    ap.add_argument("--duration", type=float, default=None, help="shorter horizon (s); for the test")
    ap.add_argument("--quick", action="store_true", help="skip the tuning search and use a 3×2 sweep grid (for the test)")
    ap.add_argument("--backend", choices=["fmu", "native"], default=None, help="Case 1/2 runs (default: fmu when examples/cosim.py exists)")
    ap.add_argument("--alt-backend", choices=["fmu", "native"], default=None, help="reruns under other readings (default: native)")
    ap.add_argument("--docs", type=Path, default=ROOT / "docs" / "results.md")
    ap.add_argument("--img-dir", type=Path, default=None, help="figures (default: docs/img/results next to --docs)")
    ap.add_argument("--out", type=Path, default=ROOT / "out", help="CSV per run")
    args = ap.parse_args(argv)
    if args.img_dir is None:
        args.img_dir = args.docs.parent / "img" / "results"
    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    t0 = time.time()
    if args.check:
        committed = args.docs.read_text() if args.docs.exists() else ""
        with tempfile.TemporaryDirectory() as tmp:
            # Same relative layout as the real document so image links compare equal.
            a2 = argparse.Namespace(**vars(args))
            a2.docs = Path(tmp) / "docs" / "results.md"
            a2.img_dir = a2.docs.parent / os.path.relpath(args.img_dir, args.docs.parent)
            a2.out = Path(tmp) / "out"
            text, _ = generate(a2, log)
        if text != committed:
            sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), text.splitlines(True), str(args.docs), "regenerated"))
            log(f"report --check: {args.docs} differs from what report.py writes ({time.time() - t0:.0f} s)")
            return 1
        log(f"report --check: {args.docs} is up to date ({time.time() - t0:.0f} s)")
        return 0
    text, figs = generate(args, log)
    args.docs.parent.mkdir(parents=True, exist_ok=True)
    args.docs.write_text(text)
    log(f"wrote {args.docs} and {len(figs)} figures in {args.img_dir} ({time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
