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

sys.path.insert(0, str(Path(__file__).resolve().parent))

import ftc_plots  # noqa: E402
import paper_case1  # noqa: E402
import paper_case2  # noqa: E402
from ftc_results import (AXES, CHANNELS, ROOT, boundary, default_backend, duration_override, fmt, preset,  # noqa: E402
                         simulate_native, summary_native, variant)

EQUAL_TOL = 1e-9
RECOVERED_THRESHOLD = 0.05  # rad: "recovered" = max |γ − γc| over the last 5 s below this
LAST_WINDOW = 5.0
SWEEP_OFFSETS_CM = [-6, -4, -2, 0, 2, 4, 6]
SWEEP_EFFS = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
QUICK_OFFSETS_CM = [-6, 0, 6]
QUICK_EFFS = [0.2, 1.0]

# The readings of shared/design/paper-notes.md that we rerun under the alternative.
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
SOURCES = {
    "plant.inertia": ("ours", "Lee et al. multirotor model (paper gives no J*)"),
    "plant.inertia_products": ("ours", "J* diagonal; products of inertia come only from ΔJ, eqs. (5)–(6)"),
    "plant.mass": ("ours", "Lee et al. multirotor model (paper gives no m)"),
    "plant.com_offset": ("paper", "Section 6, Case 1 (Case 2 uses the largest offset: 'similar conditions', ours)"),
    "plant.com_offset_time": ("paper", "Section 6: 'in the 10th second'"),
    "plant.effectiveness": ("paper, reading ours", "λ = diag{0.2, 0.17, 0.2} read as the lost fraction (paper-notes)"),
    "plant.fault_time": ("paper", "Section 6: 'as the 5th second'"),
    "plant.stuck_moment": ("ours", "no stuck fault in the paper's simulations"),
    "plant.stuck_time": ("ours", "unused (no stuck fault)"),
    "plant.moment_limit": ("ours", "u_max of (9) never given; must exceed the disturbance over the remaining effectiveness"),
    "plant.disturbance": ("paper", "Section 6, d_f1..d_f3"),
    "plant.eccentric": ("paper, as printed", "eq. (7) read literally; thrust form is the alternative"),
    "plant.initial_attitude": ("paper", "Section 6"),
    "plant.initial_rates": ("paper", "Section 6"),
    "plant.substeps": ("ours", "RK4 substeps per communication step"),
    "scenario.step": ("ours", "sample time never given"),
    "scenario.duration": ("paper", "horizon of Figures 3–10"),
    "scenario.transient": ("ours", "metrics ignore the initial transient"),
    "ftc.k1": ("paper", "Section 6"), "ftc.ka": ("paper", "Section 6"), "ftc.kn": ("paper", "Section 6"),
    "ftc.eta": ("paper", "Section 6"), "ftc.ell_gamma": ("paper", "Section 6"), "ftc.c_kappa": ("paper", "Section 6"),
    "ftc.discount": ("paper", "Section 6"), "ftc.critic_rate": ("paper", "Section 6 (Λc)"),
    "ftc.eta_kappa": ("paper", "Section 6 (ηκ = Λc)"), "ftc.actor_rate": ("paper", "Section 6 (Λa)"),
    "ftc.actor_leakage": ("paper", "k_a reused in (43)"),
    "ftc.critic_rbf": ("paper", "Section 6 centres and b"), "ftc.actor_rbf": ("paper", "Section 6 centres and b"),
    "ftc.h_leakage": ("ours", "leakage l_ĥ not given"), "ftc.k_vartheta": ("ours", "k_ϑ not given"),
    "ftc.kb": ("ours", "k_b not given; puts the boundary above the references"),
    "ftc.interval": ("ours", "T not given"), "ftc.critic_leakage": ("ours", "ℓc not given"),
    "ftc.kappa_leakage": ("ours", "l_κ not given (κ̂c reading of (25), paper-notes)"),
    "ftc.filter_time_constant": ("ours", "ω̇c is not available; first-order command filter"),
    "ftc.chi_max": ("ours", "projection bound keeping N(χ) finite"),
    "ftc.chi_initial": ("paper (Lemma 1)", "χ(0) = 0"), "ftc.h_initial": ("ours", "ĥ(0) not given"),
    "ftc.constraint_enabled": ("paper", "on; off is Case 2's control group"),
    "ftc.penalty": ("paper, as printed", "signed is the alternative"),
    "ftc.sample_time": ("ours", "sample time never given"),
    "smc_ndo.surface_slope": ("ours", "paper gives no SMC+NDO gains; paper-equivalent = the FTC's k1"),
    "smc_ndo.reaching_gain": ("ours", "paper-equivalent = the FTC's k_a"),
    "smc_ndo.switching_gain": ("ours", "boundary-layer switching term"),
    "smc_ndo.boundary_layer": ("ours", "tanh boundary layer"),
    "smc_ndo.observer_gain": ("ours", "observer bandwidth well above the disturbance frequencies (Chen's NDO rule, smc_ndo.rs)"),
    "smc_ndo.inertia": ("ours", "the nominal J* (the baseline relies on it)"),
    "smc_ndo.inertia_products": ("ours", "nominal J* diagonal"),
    "smc_ndo.filter_time_constant": ("ours", "same command filter as the FTC"),
}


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

def per_axis(v, digits=3):
    return " / ".join(fmt(x, digits) for x in v)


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


def mean_rms(r):
    return sum(r["metrics"]["rms_error"]) / 3


def claims(col, alt_rows, figs, rel):
    """The paper's claims one by one, each with its verdict computed from the rows."""
    out = []
    g = col.get
    offs = [s for s, _ in paper_case1.OFFSETS]

    def alt(name, key):
        for r in alt_rows:
            if r["scenario"]["name"] == f"{name}--{key}":
                return r
        return None

    def bounded_all(names):
        return all(g(n)["metrics"]["bounded"] for n in names)

    # C1 FTC tracks through the CoM shift.
    ftc_names = [f"paper-case1-{s}" for s in offs]
    worst = max(mean_rms(g(n)) for n in ftc_names)
    peak10 = max(max(p["max_error"]) for n in ftc_names for p in g(n)["metrics"]["fault_peaks"] if p["event"] == "com_offset")
    ok = bounded_all(ftc_names) and worst < 0.05
    pre = max(g(n)["extra"]["rms_pre_shift"] for n in ftc_names)
    post = max(g(n)["extra"]["rms_post_shift"] for n in ftc_names)
    v = "**reproduced**" if ok else "**not reproduced**"
    alt_txt = []
    for key in ("remaining", "thrust"):
        rs = [alt(n, key) for n in ftc_names]
        if all(rs):
            alt_txt.append(f"under *{key}*: bounded {'in all four' if all(r['metrics']['bounded'] for r in rs) else '**not** in all four'}, worst mean RMS {fmt(max(mean_rms(r) for r in rs))} rad")
    out.append(("The FTC keeps good tracking despite the unknown ΔJ after the CoM shift (Figs. 3–8, (·)₃…(·)₆).", v,
                f"Paper gains, four offsets: all bounded = {bounded_all(ftc_names)}, worst mean RMS after the transient {fmt(worst)} rad, "
                f"RMS before / after the shift (worst offset) {fmt(pre)} / {fmt(post)} rad, largest error in the 3 s after the shift {fmt(peak10)} rad. "
                f"Rows `paper-case1-*`; figures `case1_roll/pitch/yaw`. Readings that matter: effectiveness, eccentric model; {'; '.join(alt_txt)}."))

    # C2 SMC+NDO diverges after the CoM shift.
    smc_names = [f"paper-case1-smc-ndo-{s}" for s in offs] + [f"tuned-case1-smc-ndo-{s}" for s in offs]
    smc_b = bounded_all(smc_names)
    growth = max(g(n)["extra"]["rms_post_shift"] / g(n)["extra"]["rms_pre_shift"] for n in smc_names)
    alt_div = []
    for key in ("remaining", "thrust"):
        rs = [alt(f"paper-case1-smc-ndo-{s}", key) for s in offs]
        if all(rs):
            nb = sum(not r["metrics"]["bounded"] for r in rs)
            gr = max(r["extra"]["rms_post_shift"] / r["extra"]["rms_pre_shift"] for r in rs)
            fr = [alt(f"paper-case1-{s}", key) for s in offs]
            nbf = sum(not r["metrics"]["bounded"] for r in fr if r)
            tu = [r["extra"]["t_unbounded"] for r in rs if r["extra"]["t_unbounded"] is not None]
            txt = f"under *{key}*: {nb} of 4 SMC+NDO runs unbounded"
            if tu:
                txt += f" (error above 1 rad from t = {fmt(min(tu))}…{fmt(max(tu))} s)"
            txt += f", RMS after/before the shift up to ×{fmt(gr)}; the FTC under the same reading: {nbf} of 4 unbounded"
            if key == "remaining":
                pl0 = rs[0]["scenario"]["plant"]
                auth = min(e * u for e, u in zip(pl0["effectiveness"], pl0["moment_limit"]))
                dmax = max(pl0["disturbance"]["amplitude"]) * pl0["disturbance"]["scale"]
                txt += f" (the remaining authority, at least {fmt(auth)} N·m per axis, is below the {fmt(dmax)} N·m disturbance: a loss of authority, not of (J*)⁻¹)"
            alt_div.append(txt)
    v = "**not reproduced**" if smc_b and growth < 1.5 else ("**reproduced**" if not smc_b else "**partly reproduced**")
    pl = g(f"paper-case1-smc-ndo-{offs[-1]}")["scenario"]["plant"]
    jd = np.array(pl["inertia"])
    dx = float(np.linalg.norm(pl["com_offset"]))
    rho = np.array(pl["com_offset"])
    dj = pl["mass"] * (np.dot(rho, rho) * np.eye(3) - np.outer(rho, rho))
    rel_dj = float(np.max(np.abs(np.diag(dj)) / jd))
    out.append(("The SMC-based controller that relies on (J*)⁻¹ diverges after the CoM shift at 10 s (Figs. 3–5, α/β/μ_com).", v,
                f"SMC+NDO, paper-equivalent and tuned gains, four offsets each: all bounded = {smc_b}; RMS error after the shift over RMS before it is at most ×{fmt(growth)} "
                f"({'no divergence: ' if smc_b and growth < 1.5 else ''}the largest shift, {fmt(100 * dx)} cm, changes the diagonal of J by at most {fmt(100 * rel_dj)} %, which the observer absorbs as part of the lumped disturbance). "
                f"Rows `*-case1-smc-ndo-*`; figures `case1_*` right-hand column. Readings that matter: effectiveness, eccentric model; {'; '.join(alt_div)}."))

    # C3 degradation with the offset.
    dxs = [100 * g(f"paper-case1-{s}")["scenario"]["plant"]["com_offset"][0] for s in offs]
    by_abs = sorted(range(len(offs)), key=lambda i: abs(dxs[i]))

    def trend(a):
        sp = (max(a) - min(a)) / min(a)
        mono = all(a[i] < a[i + 1] for i in range(len(a) - 1))
        mono_abs = all(a[by_abs[i]] < a[by_abs[i + 1]] for i in range(len(a) - 1))
        return sp, mono, mono_abs

    def trend_txt(a):
        sp, mono, mono_abs = trend(a)
        return (f"mean RMS {', '.join(fmt(x) for x in a)} rad, spread {fmt(100 * sp)} %, "
                f"{'rising' if mono else 'not rising'} from (·)₃ to (·)₆, {'rising' if mono_abs else 'not rising'} with |Δx|")

    ms = [mean_rms(g(f"paper-case1-{s}")) for s in offs]
    spread, mono, mono_abs = trend(ms)
    v = "**reproduced**" if (mono or mono_abs) and spread >= 0.05 else ("**partly reproduced**" if spread >= 0.05 else "**not reproduced**")
    alt_sp = []
    for key in ("remaining", "thrust"):
        rs = [alt(f"paper-case1-{s}", key) for s in offs]
        if all(rs):
            a = [mean_rms(r) for r in rs]
            alt_sp.append(f"under *{key}*: {trend_txt(a)}")
    out.append(("Tracking degrades, with larger oscillations, as the CoM moves further (from (·)₃ to (·)₆).", v,
                f"FTC, paper gains, Δx = {', '.join(fmt(x) for x in dxs)} cm: {trend_txt(ms)}. A spread under 5 % counts as no effect. "
                f"Rows `paper-case1-*`. Readings that matter: eccentric model (as printed, Λ scales with the applied moment, not with the thrust), effectiveness; {'; '.join(alt_sp)}."))

    # C4 unconstrained fails at 22 s.
    u = g("paper-case2-unconstrained")
    ut = g("tuned-case2-unconstrained")
    fails = (not u["metrics"]["bounded"]) or u["extra"]["max_after_22"] > 2 * u["extra"]["max_before_22"]
    v = "**reproduced**" if fails else "**not reproduced**"
    alt_u = []
    for key in ("remaining", "thrust"):
        r = alt("paper-case2-unconstrained", key)
        if r:
            rc = alt("paper-case2-constrained", key)
            tu = r["extra"]["t_unbounded"]
            tc_ = rc["extra"]["t_unbounded"] if rc else None
            alt_u.append(f"under *{key}*: bounded {r['metrics']['bounded']}"
                         + (f" (error above 1 rad from t = {fmt(tu)} s; the constrained FTC {'from t = ' + fmt(tc_) + ' s' if tc_ is not None else 'stays bounded'})" if tu is not None else
                            f", max error after / before 22 s {fmt(r['extra']['max_after_22'])} / {fmt(r['extra']['max_before_22'])} rad"))
    out.append(("Without the state constraint the fault-tolerant control fails at 22 s (Figs. 9–10, control group).", v,
                f"Unconstrained FTC, Δx = 4.5 cm: bounded = {u['metrics']['bounded']} (paper gains) / {ut['metrics']['bounded']} (tuned); max error in 22 s…end "
                f"{fmt(u['extra']['max_after_22'])} rad against {fmt(u['extra']['max_before_22'])} rad in 12–22 s (paper gains).{' Nothing happens at 22 s in our runs.' if not fails else ''} "
                f"Row `paper-case2-unconstrained`; figure `case2_attitude_paper`. Readings that matter: every plant reading; {'; '.join(alt_u)}."))

    # C5 constraint keeps / pulls back the state.
    c, uu = g("paper-case2-constrained"), g("paper-case2-unconstrained")
    tc, tu = c["metrics"]["time_outside_constraint"], uu["metrics"]["time_outside_constraint"]
    ec, eu = c["metrics"]["largest_excursion"], uu["metrics"]["largest_excursion"]
    v = "**reproduced**" if tc == 0 and tu > 0 else ("**partly reproduced**" if tc < tu else "**not reproduced**")
    alt_c = []
    for key in ("signed", "active-critic", "remaining", "thrust"):
        r = alt("paper-case2-constrained", key)
        ru = alt("paper-case2-unconstrained", key)
        if r:
            ref_u = ru if ru else uu
            alt_c.append(f"under *{key}*: {fmt(r['metrics']['time_outside_constraint'])} s outside (unconstrained {fmt(ref_u['metrics']['time_outside_constraint'])} s), largest excursion {fmt(r['metrics']['largest_excursion'])} rad, peak penalty ‖·‖ {fmt(r['extra']['penalty_max'])} rad/s")
    out.append(("The critic-based state constraint keeps the attitude in the constraint set and pulls it back when it crosses the boundary (Case 2, Section 7).", v,
                f"Paper gains, Δx = 4.5 cm, boundary k_b√c_κ = {fmt(float(np.sqrt(0.23) * 0.25), 4)} rad: time outside {fmt(tc)} s constrained vs {fmt(tu)} s unconstrained, largest excursion {fmt(ec)} vs {fmt(eu)} rad; "
                f"peak penalty ‖ℓΓΓ̂(pᵀκ̂c)‖ {fmt(c['extra']['penalty_max'])} rad/s, peak |Γ̂| {fmt(c['extra']['gamma_hat_absmax'])}. Time outside after the transient: {fmt(c['extra']['outside_after_transient'])} s constrained vs {fmt(uu['extra']['outside_after_transient'])} s unconstrained. "
                f"Rows `paper-case2-*`; figures `case2_attitude_paper`, `case2_adaptive_paper`. Readings that matter: penalty sign, critic widths/rate, κ̂c reading; {'; '.join(alt_c)}."))

    # C6 FTC beats SMC+NDO.
    fp, sp = mean_rms(g("paper-case2-constrained")), mean_rms(g("paper-case2-smc-ndo"))
    ft, st = mean_rms(g("tuned-case2-constrained")), mean_rms(g("tuned-case2-smc-ndo"))
    v = "**reproduced**" if fp < sp and ft < st else ("**partly reproduced**" if fp < sp or ft < st else "**not reproduced**")
    out.append(("The proposed scheme tracks better than SMC+NDO (Case 2 comparison).", v,
                f"Mean RMS FTC / SMC+NDO: {fmt(fp)} / {fmt(sp)} rad with the paper's (and paper-equivalent) gains, {fmt(ft)} / {fmt(st)} rad when both are tuned by the same search. "
                f"{'With fair tuning the baseline is better.' if st < ft else ''} Rows `*-case2-constrained`, `*-case2-smc-ndo`; figures `case2_attitude_paper`, `case2_attitude_tuned`. Readings that matter: effectiveness, eccentric model, the baseline's gains (the paper gives none)."))

    # C7 boundedness.
    nb = sum(r["metrics"]["bounded"] for r in col.rows)
    chi = max(r["extra"]["chi_absmax"] for r in col.rows if r["metrics"]["controller"] == "ftc")
    chi_max = col.rows[0]["scenario"]["controller"]["params"].get("chi_max", float("nan"))
    by_reading = {}
    for r in alt_rows:
        b = by_reading.setdefault(r["reading"], [0, 0])
        b[0] += r["metrics"]["bounded"]
        b[1] += 1
    v = "**reproduced**" if nb == len(col.rows) else "**not reproduced**"
    out.append(("All closed-loop signals stay bounded (Theorem 1).", v,
                f"Paper's reading: {nb} of {len(col.rows)} runs bounded (|γ − γc| < 1 rad, |ω| < 50 rad/s throughout); largest |χ| {fmt(chi)} (projection bound χ_max = {fmt(chi_max)}); "
                f"χ still changes by up to {fmt(max(r['extra']['chi_growth_last_third'] for r in col.rows if r['metrics']['controller'] == 'ftc'))} over the last third of the horizon, "
                f"so boundedness is shown over the horizon only, not convergence of the Nussbaum states. "
                f"Other readings: " + "; ".join(f"*{k}* {b[0]} of {b[1]}" for k, b in by_reading.items()) + ". "
                "Figures `case1_adaptive`, `case2_adaptive_*`."))
    return out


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
    for i, (c, v, e) in enumerate(claims(col, alt_rows, figs, rel), 1):
        L.append(f"| {i} | {c} | {v} | {e} |")
    L.append("")
    L.append("Reading choices are listed in `shared/design/paper-notes.md` and `docs/paper-map.md`; the reruns under each alternative are in the table below (column *reading*) and in the section *Other readings*.\n")

    L.append("## Metrics\n")
    L.append("One row per controller × case (and per alternative reading). Errors |γ − γc| per axis roll φ / pitch θ / yaw ψ. "
             "RMS, IAE, max: after the transient. Fault windows: the 3 s after the fault at 5 s and after the CoM shift at 10 s. "
             "∫τ² dt of the commanded moment. Time outside: time with some |γᵢ| above k_b√c_κ; the baseline is judged against the FTC's default boundary. "
             "Saturated: fraction of steps with some axis at its limit. Bounded: |γ − γc| < 1 rad and |ω| < 50 rad/s throughout. "
             "= native: the FMU run equals the native run to within the tolerance.\n")
    L.extend(table_rows(col.rows + alt_rows, rel))
    L.append("")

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

    L.append("## Parameters\n")
    L.append("Values read from the scenario files (`ftc show <preset>`); **ours** marks a value the paper does not give.\n")
    p1 = preset("paper-case1-dx-m4cm")
    t1 = preset("tuned-case1-dx-m4cm")
    s1 = preset("paper-case1-smc-ndo-dx-m4cm")
    st1 = preset("tuned-case1-smc-ndo-dx-m4cm")
    L.append("| parameter | paper's reading (default) | tuned | source |\n|---|---|---|---|")
    for k in ("step", "duration", "transient"):
        src = SOURCES[f"scenario.{k}"]
        L.append(f"| scenario `{k}` | {v2s(p1[k])} | | {'**ours**' if src[0] == 'ours' else src[0]}: {src[1]} |")
    L.append(f"| reference | {v2s(p1['reference']['roll'])}; pitch {v2s(p1['reference']['pitch'])}; yaw {v2s(p1['reference']['yaw'])} | | paper (Section 6); roll before 1 s **ours** |")
    for k, v in p1["plant"].items():
        src = SOURCES.get(f"plant.{k}", ("?", ""))
        L.append(f"| plant `{k}` | {v2s(v)} | | {'**ours**' if src[0] == 'ours' else src[0]}: {src[1]} |")
    for k, v in p1["controller"]["params"].items():
        src = SOURCES.get(f"ftc.{k}", ("?", ""))
        tv = t1["controller"]["params"][k]
        L.append(f"| FTC `{k}` | {v2s(v)} | {v2s(tv) if tv != v else ''} | {'**ours**' if src[0] == 'ours' else src[0]}: {src[1]} |")
    for k, v in s1["controller"]["params"].items():
        src = SOURCES.get(f"smc_ndo.{k}", ("?", ""))
        tv = st1["controller"]["params"][k]
        L.append(f"| SMC+NDO `{k}` | {v2s(v)} | {v2s(tv) if tv != v else ''} | {'**ours**' if src[0] == 'ours' else src[0]}: {src[1]} |")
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
    paper_case1.write_summary(out_dir, "case1", r1["table"], r1["backend"])
    del r1
    log(f"Case 2 ({backend})")
    r2 = paper_case2.run(out_dir, img_dir, args.duration, backend, log=log, on_run=col.hook())
    figs.update(r2["figures"])
    paper_case1.write_summary(out_dir, "case2", r2["table"], r2["backend"])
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
    res = {"col": col, "alt_rows": alt_col.rows, "figs": figs, "alt_backend": alt_backend}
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
