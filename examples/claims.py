"""The paper's claims, one function each: every function takes the evidence (the rows of the
runs, the reruns under other readings, the ablations and sweeps of examples/report.py) and
returns (claim, verdict, evidence text) with the verdict computed from the rows.
tests/python/test_claims.py checks each on a small fabricated table.
"""
from __future__ import annotations

import math

import numpy as np

from ftc_results import boundary, fmt

Claim = tuple[str, str, str]

# An ablation "shows the effect" of a mechanism when removing it worsens the claimed metric by at
# least this fraction (mean RMS error, or the error after the event the claim is about).
SHOWS_EFFECT = 0.10
# For the constraint the effect is the shorter time outside the set: removing a mechanism shows
# it when it gives back at least this share of the reduction (unconstrained − constrained).
CONSTRAINT_SHARE = 0.5
# "Degrades measurably": RMS error after the CoM shift at least this multiple of the RMS error
# over the same window of the same run without the shift (or the run unbounded).
DEGRADED = 1.10

# The paper's mechanisms, each removed by a switch of the scenario file (FtcParams): key ->
# (what is removed, FTC parameters to set, `ablation` switches to set).
ABLATIONS = {
    "no-constraint": ("the whole state constraint (`constraint_enabled = false`)", {"constraint_enabled": False}, {}),
    "no-penalty": ("the penalty of (28) (`ell_gamma = 0`)", {"ell_gamma": 0.0}, {}),
    "no-gamma-in-actor": ("Γ̂ in the actor's error term of (42)–(43) (`no_gamma_in_actor`)", {}, {"no_gamma_in_actor": True}),
    "no-critic-paths": ("both paths of the critic: `ell_gamma = 0` and `no_gamma_in_actor`", {"ell_gamma": 0.0}, {"no_gamma_in_actor": True}),
    "no-actor": ("the actor (`no_actor`: f̂ = 0, Ŵa frozen at 0)", {}, {"no_actor": True}),
    "no-adaptive-bound": ("the adaptive bound (`no_adaptive_bound`: ĥ frozen at ĥ(0), tanh term removed)", {}, {"no_adaptive_bound": True}),
    "fixed-gain": ("the Nussbaum adaptation (`fixed_gain`: N(χ) replaced by a constant, χ frozen)", {}, {"fixed_gain": None}),
}
MECHANISM_WORDS = {"no-adaptive-bound": "the adaptive bound", "no-actor": "the actor", "fixed-gain": "the Nussbaum adaptation (N fixed)"}
CASE2_ABLATIONS = ["no-penalty", "no-gamma-in-actor", "no-critic-paths", "no-actor", "no-adaptive-bound", "fixed-gain"]
DJ_ABLATIONS = ["no-adaptive-bound", "no-actor", "fixed-gain"]


def mean_rms(r):
    return sum(r["metrics"]["rms_error"]) / 3


def rad_txt(x):
    """A metric value for the claims: "unbounded" for a run that left the bounded set."""
    return "unbounded" if x == float("inf") else (f"{fmt(x)} rad" if math.isfinite(x) else "—")


def pct_txt(worse):
    return "∞" if worse == float("inf") else (f"{'+' if worse >= 0 else ''}{fmt(100 * worse, 3)}" if math.isfinite(worse) else "—")


def per_axis(v, digits=3):
    return " / ".join(fmt(x, digits) for x in v)


def same_metrics(a, b):
    """Two rows with the same figures of merit (names aside)."""
    ka = {k: v for k, v in a["metrics"].items() if k != "name"}
    kb = {k: v for k, v in b["metrics"].items() if k != "name"}
    return ka == kb


class Evidence:
    """What the claims read: `col` (the rows of the paper's cases: `.rows`, `.get(name)`), the
    reruns under other readings (`alt_rows`), the verdict runs `V` (ablations, sweeps, gains) and
    the Case 1 offset suffixes (`dx-m4cm`, …)."""

    def __init__(self, col, alt_rows, V, offsets):
        self.col, self.alt_rows, self.V, self.offs = col, alt_rows, V, list(offsets)

    def get(self, name):
        return self.col.get(name)

    def alt(self, name, key):
        """The rerun of `name` under reading `key`, or None."""
        for r in self.alt_rows:
            if r["scenario"]["name"] == f"{name}--{key}":
                return r
        return None

    def bounded_all(self, names):
        return all(self.get(n)["metrics"]["bounded"] for n in names)


def despite_dj(ev: Evidence) -> Claim:
    """C1: the FTC tracks through the CoM shift despite ΔJ; put to a test by a sweep of the shift and the ablations."""
    g, offs, alt, bounded_all, V = ev.get, ev.offs, ev.alt, ev.bounded_all, ev.V
    ftc_names = [f"paper-case1-{s}" for s in offs]
    worst = max(mean_rms(g(n)) for n in ftc_names)
    peak10 = max(max(p["max_error"]) for n in ftc_names for p in g(n)["metrics"]["fault_peaks"] if p["event"] == "com_offset")
    pre = max(g(n)["extra"]["rms_pre_shift"] for n in ftc_names)
    post = max(g(n)["extra"]["rms_post_shift"] for n in ftc_names)
    sw = V["sweep"]
    dxp, dxt = V["dx_paper"], V["dx_tuned"]
    sizes = [r[0] for r in sw[("paper", "smc_ndo")]]

    def ratio_at(key, cm):
        return next((r[1] for r in sw[key] if r[0] == cm), float("nan"))

    holds = bounded_all(ftc_names) and worst < 0.05
    big = max(abs(100 * g(n)["scenario"]["plant"]["com_offset"][0]) for n in ftc_names)
    txt = (f"Paper gains, the paper's four offsets: all bounded = {bounded_all(ftc_names)}, worst mean RMS after the transient {fmt(worst)} rad, "
           f"RMS before / after the shift (worst offset) {fmt(pre)} / {fmt(post)} rad, largest error in the 3 s after the shift {fmt(peak10)} rad. ")
    if dxp is None or dxp > big:
        txt += (f"The paper's offsets (up to {fmt(big)} cm) are below the smallest shift that degrades the baseline, so they do not test \"despite ΔJ\"; "
                "the sweep of section *Despite ΔJ* does. ")
    cm = V["dj_cm"]
    base = V["abl"].get(V["dj_base"])
    b_rms = base["extra"]["mean_rms_post_shift"]
    shows, parts = [], []
    for key in DJ_ABLATIONS:
        r = V["abl"].get(f"{V['dj_base']}--{key}")
        a_rms = r["extra"]["mean_rms_post_shift"] if r["metrics"]["bounded"] else float("inf")
        worse = (float("inf") if a_rms == float("inf") else a_rms / b_rms - 1) if b_rms > 0 else float("nan")
        if worse >= SHOWS_EFFECT:
            shows.append(key)
        parts.append(f"without {MECHANISM_WORDS[key]} {rad_txt(a_rms)} ({pct_txt(worse)} %, row `{V['dj_base']}--{key}`)")
    abl_txt = (f"Ablations at {cm:g} cm, mean RMS after the shift (with every mechanism {rad_txt(b_rms)}, row `{V['dj_base']}`): {'; '.join(parts)}. ")
    if dxp is None:
        v = "**not reproduced**"
        txt += (f"Sweep of the shift, {sizes[1]:g}…{sizes[-1]:g} cm: the paper-equivalent baseline never degrades by ×{DEGRADED:g}, "
                "so the claim is not put to a test within the grid. " + abl_txt)
    else:
        fr = ratio_at(("paper", "ftc"), dxp)
        sr = ratio_at(("paper", "smc_ndo"), dxp)
        ftc_holds = holds and math.isfinite(fr) and fr < DEGRADED
        txt += (f"Sweep of the shift: the paper-equivalent baseline first degrades at Δx = {dxp:g} cm (RMS after the shift "
                f"{'×' + fmt(sr) if math.isfinite(sr) else 'unbounded'} of the same window without it), the tuned baseline at "
                f"{fmt(dxt) + ' cm' if dxt is not None else '— (never within the grid)'}; the FTC at {dxp:g} cm: "
                f"{'×' + fmt(fr) if math.isfinite(fr) else 'unbounded'}. " + abl_txt)
        if ftc_holds and shows:
            v = "**reproduced**"
            txt += f"The FTC holds where the baseline degrades, and the effect needs {', '.join(shows)}. "
        elif ftc_holds:
            v = "**not reproduced**"
            txt += ("The FTC does hold where the baseline degrades, but no adaptive mechanism of the paper is the cause: removing each changes the error "
                    f"by less than {SHOWS_EFFECT:.0%}. What causes it is that the FTC law contains no model of J (no J*), so ΔJ enters only as a change "
                    "of plant gain and an extra disturbance, while the baseline inverts the nominal J*. ")
        else:
            v = "**not reproduced**"
            txt += "The FTC degrades as well. "
    alt_txt = []
    for key in ("remaining", "thrust"):
        rs = [alt(n, key) for n in ftc_names]
        if all(rs):
            alt_txt.append(f"under *{key}*: bounded {'in all four' if all(r['metrics']['bounded'] for r in rs) else '**not** in all four'}, worst mean RMS {fmt(max(mean_rms(r) for r in rs))} rad")
    return ("The FTC keeps good tracking despite the unknown ΔJ after the CoM shift (Figs. 3–8, (·)₃…(·)₆).", v,
                txt + f"Rows `paper-case1-*`; figures `case1_roll/pitch/yaw`, `com_sweep`. Readings that matter: effectiveness, eccentric model; {'; '.join(alt_txt)}.")


def smc_diverges(ev: Evidence) -> Claim:
    """C2: the SMC+NDO baseline, which relies on (J*)⁻¹, diverges after the CoM shift."""
    g, offs, alt, bounded_all, V = ev.get, ev.offs, ev.alt, ev.bounded_all, ev.V
    sw, dxp, dxt = V["sweep"], V["dx_paper"], V["dx_tuned"]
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
    return ("The SMC-based controller that relies on (J*)⁻¹ diverges after the CoM shift at 10 s (Figs. 3–5, α/β/μ_com).", v,
                f"SMC+NDO, paper-equivalent and tuned gains, four offsets each: all bounded = {smc_b}; RMS error after the shift over RMS before it is at most ×{fmt(growth)} "
                f"({'no divergence: ' if smc_b and growth < 1.5 else ''}the largest shift, {fmt(100 * dx)} cm, changes the diagonal of J by at most {fmt(100 * rel_dj)} %, which the observer absorbs as part of the lumped disturbance). "
                f"Beyond the paper's offsets (section *Despite ΔJ*): the paper-equivalent baseline degrades from Δx = {fmt(dxp) + ' cm' if dxp is not None else '— (not within the grid)'}, "
                f"the tuned one from {fmt(dxt) + ' cm' if dxt is not None else '— (not within the grid)'}"
                f"{' (unbounded there)' if dxt is not None and not next(r[2] for r in sw[('tuned', 'smc_ndo')] if r[0] == dxt) else ''}. "
                f"Rows `*-case1-smc-ndo-*`; figures `case1_*` right-hand column, `com_sweep`. Readings that matter: effectiveness, eccentric model; {'; '.join(alt_div)}.")


def degrades_with_offset(ev: Evidence) -> Claim:
    """C3: tracking degrades as the CoM moves further (from (·)₃ to (·)₆)."""
    g, offs, alt = ev.get, ev.offs, ev.alt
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
    return ("Tracking degrades, with larger oscillations, as the CoM moves further (from (·)₃ to (·)₆).", v,
                f"FTC, paper gains, Δx = {', '.join(fmt(x) for x in dxs)} cm: {trend_txt(ms)}. A spread under 5 % counts as no effect. "
                f"Rows `paper-case1-*`. Readings that matter: eccentric model (as printed, Λ scales with the applied moment, not with the thrust), effectiveness; {'; '.join(alt_sp)}.")


def unconstrained_fails(ev: Evidence) -> Claim:
    """C4: without the state constraint the control fails at 22 s."""
    g, alt = ev.get, ev.alt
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
    return ("Without the state constraint the fault-tolerant control fails at 22 s (Figs. 9–10, control group).", v,
                f"Unconstrained FTC, Δx = 4.5 cm: bounded = {u['metrics']['bounded']} (paper gains) / {ut['metrics']['bounded']} (tuned); max error in 22 s…end "
                f"{fmt(u['extra']['max_after_22'])} rad against {fmt(u['extra']['max_before_22'])} rad in 12–22 s (paper gains).{' Nothing happens at 22 s in our runs.' if not fails else ''} "
                f"Row `paper-case2-unconstrained`; figure `case2_attitude_paper`. Readings that matter: every plant reading; {'; '.join(alt_u)}.")


def constraint_holds(ev: Evidence) -> Claim:
    """C5: the critic-based constraint keeps the attitude in the set and pulls it back; each critic path removed in turn."""
    g, alt, V = ev.get, ev.alt, ev.V
    c, uu = g("paper-case2-constrained"), g("paper-case2-unconstrained")
    tc, tu = c["metrics"]["time_outside_constraint"], uu["metrics"]["time_outside_constraint"]
    ec, eu = c["metrics"]["largest_excursion"], uu["metrics"]["largest_excursion"]
    A = V["abl"].get
    share = {}
    for key in ("no-penalty", "no-gamma-in-actor", "no-critic-paths"):
        tm = A(f"paper-case2-constrained--{key}")["metrics"]["time_outside_constraint"]
        share[key] = ((tm - tc) / (tu - tc) if tu > tc else float("nan"), tm)
    pen_shows = math.isfinite(share["no-penalty"][0]) and share["no-penalty"][0] >= CONSTRAINT_SHARE
    act_shows = math.isfinite(share["no-gamma-in-actor"][0]) and share["no-gamma-in-actor"][0] >= CONSTRAINT_SHARE
    same_as_off = same_metrics(A("paper-case2-constrained--no-critic-paths"), uu)
    if tc == 0 and tu > 0 and pen_shows:
        v = "**reproduced**"
    elif tc < tu and ec < eu and pen_shows:
        v = "**partly reproduced**"
    else:
        v = "**not reproduced**"
    cause = ""
    if tc < tu and not pen_shows:
        cause = (f"The penalty is not the cause: without it (ℓΓ = 0) the time outside is {fmt(share['no-penalty'][1], 4)} s "
                 f"({fmt(100 * share['no-penalty'][0], 2)} % of the reduction given back). "
                 + (f"The cause is Γ̂ in the actor's error term of (42)–(43): removed from there, with the penalty kept, the time outside is "
                    f"{fmt(share['no-gamma-in-actor'][1], 4)} s against {fmt(tu, 4)} s unconstrained ({fmt(100 * share['no-gamma-in-actor'][0], 3)} % given back). "
                    if act_shows else "Neither critic path alone gives back half of the reduction. ")
                 + ("The largest excursion is the same with and without the constraint. " if ec >= eu else ""))
    ct, ut = g("tuned-case2-constrained"), g("tuned-case2-unconstrained")
    tuned_same = same_metrics(ct, ut)
    tuned_txt = ""
    if tuned_same and ct["extra"]["gamma_hat_absmax"] == 0 and ct["extra"]["kappa_hat_max"] == 0:
        tuned_txt = ("The tuned constrained and unconstrained rows are identical because the critic never activates with the tuned gains: the state never "
                     f"leaves the set ({fmt(ct['metrics']['time_outside_constraint'])} s outside), so the reward κ(z₁) of (18) stays 0 and Γ̂ and κ̂c stay exactly 0. ")
    elif tuned_same:
        tuned_txt = "The tuned constrained and unconstrained rows are identical. "
    alt_c = []
    for key in ("signed", "active-critic", "remaining", "thrust"):
        r = alt("paper-case2-constrained", key)
        ru = alt("paper-case2-unconstrained", key)
        if r:
            ref_u = ru if ru else uu
            alt_c.append(f"under *{key}*: {fmt(r['metrics']['time_outside_constraint'])} s outside (unconstrained {fmt(ref_u['metrics']['time_outside_constraint'])} s), largest excursion {fmt(r['metrics']['largest_excursion'])} rad, peak penalty ‖·‖ {fmt(r['extra']['penalty_max'])} rad/s")
    return ("The critic-based state constraint keeps the attitude in the constraint set and pulls it back when it crosses the boundary (Case 2, Section 7).", v,
                f"Paper gains, Δx = 4.5 cm, boundary k_b√c_κ = {fmt(float(boundary(c['scenario'])[0]), 4)} rad: time outside {fmt(tc, 4)} s constrained vs {fmt(tu, 4)} s unconstrained, largest excursion {fmt(ec)} vs {fmt(eu)} rad; "
                f"peak penalty ‖ℓΓΓ̂(pᵀκ̂c)‖ {fmt(c['extra']['penalty_max'])} rad/s, peak |Γ̂| {fmt(c['extra']['gamma_hat_absmax'])}. Time outside after the transient: {fmt(c['extra']['outside_after_transient'])} s constrained vs {fmt(uu['extra']['outside_after_transient'])} s unconstrained. "
                f"Ablations: without the penalty {fmt(share['no-penalty'][1], 4)} s (row `paper-case2-constrained--no-penalty`), "
                f"without Γ̂ in the actor {fmt(share['no-gamma-in-actor'][1], 4)} s (row `paper-case2-constrained--no-gamma-in-actor`), "
                f"without both {fmt(share['no-critic-paths'][1], 4)} s (row `paper-case2-constrained--no-critic-paths`, {'identical to' if same_as_off else 'not identical to'} the unconstrained run). "
                f"A mechanism shows the effect when removing it gives back at least {CONSTRAINT_SHARE:.0%} of the reduction. {cause}{tuned_txt}"
                f"Rows `paper-case2-*`; figures `case2_attitude_paper`, `case2_adaptive_paper`. Readings that matter: penalty sign, critic widths/rate, κ̂c reading; {'; '.join(alt_c)}.")


def beats_smc(ev: Evidence) -> Claim:
    """C6: the FTC tracks better than SMC+NDO: paper gains, matched bandwidth, both tuned."""
    g, V = ev.get, ev.V
    fp, sp = mean_rms(g("paper-case2-constrained")), mean_rms(g("paper-case2-smc-ndo"))
    ft, st = mean_rms(g("tuned-case2-constrained")), mean_rms(g("tuned-case2-smc-ndo"))
    m = V["abl"].get(V["matched_name"])
    sm = mean_rms(m)
    win_m, win_t = fp < sm, ft < st
    if fp < sp and win_m and win_t:
        v = "**reproduced**"
    elif win_m or win_t:
        v = "**partly reproduced**"
    else:
        v = "**not reproduced**"
    eg = V["gains"]
    gtxt = (f"Effective rate gain (section *Matched baseline*): the FTC's k_a·N(χ) ranges over {fmt(eg['ftc_min'])}…{fmt(eg['ftc_max'])} N·m·s/rad after the transient (paper gains), "
            f"the paper-equivalent baseline's J*K is {per_axis(eg['smc_jk'])} plus {per_axis(eg['smc_bl'])} from the boundary layer (J*k_sw/φ). ")
    return ("The proposed scheme tracks better than SMC+NDO (Case 2 comparison).", v,
                f"Mean RMS FTC / SMC+NDO: {fmt(fp)} / {fmt(sp)} rad with the paper's (and paper-equivalent) gains; {fmt(fp)} / {fmt(sm)} rad with the baseline's linearised "
                f"bandwidths at hover matched to the FTC's (row `{V['matched_name']}`); {fmt(ft)} / {fmt(st)} rad when both are tuned by the same search. " + gtxt
                + ("The paper-gain win is a gain mismatch: at matched bandwidth the baseline is better. " if fp < sp and not win_m else "")
                + ("With equal tuning the baseline is better. " if not win_t else "")
                + "Rows `*-case2-constrained`, `*-case2-smc-ndo*`; figures `case2_attitude_paper`, `case2_attitude_tuned`, `effective_gain`. Readings that matter: effectiveness, eccentric model, the baseline's gains (the paper gives none).")


def bounded(ev: Evidence) -> Claim:
    """C7: all closed-loop signals stay bounded (Theorem 1)."""
    col, alt_rows = ev.col, ev.alt_rows
    nb = sum(r["metrics"]["bounded"] for r in col.rows)
    chi = max(r["extra"]["chi_absmax"] for r in col.rows if r["metrics"]["controller"] == "ftc")
    chi_max = col.rows[0]["scenario"]["controller"]["params"].get("chi_max", float("nan"))
    by_reading = {}
    for r in alt_rows:
        b = by_reading.setdefault(r["reading"], [0, 0])
        b[0] += r["metrics"]["bounded"]
        b[1] += 1
    v = "**reproduced**" if nb == len(col.rows) else "**not reproduced**"
    return ("All closed-loop signals stay bounded (Theorem 1).", v,
                f"Paper's reading: {nb} of {len(col.rows)} runs bounded (|γ − γc| < 1 rad, |ω| < 50 rad/s throughout); largest |χ| {fmt(chi)} (projection bound χ_max = {fmt(chi_max)}); "
                f"χ still changes by up to {fmt(max(r['extra']['chi_growth_last_third'] for r in col.rows if r['metrics']['controller'] == 'ftc'))} over the last third of the horizon, "
                f"so boundedness is shown over the horizon only, not convergence of the Nussbaum states. "
                f"Other readings: " + "; ".join(f"*{k}* {b[0]} of {b[1]}" for k, b in by_reading.items()) + ". "
                "Figures `case1_adaptive`, `case2_adaptive_*`.")


def mechanism(ev: Evidence, key: str, claim: str, metric: str, mlabel: str) -> Claim:
    """A rate-loop mechanism's claim from its ablation `key` on Case 2 (Δx = 4.5 cm), paper and
    tuned gains: reproduced when removing it worsens `metric` by SHOWS_EFFECT on both."""
    g, V = ev.get, ev.V
    parts, n_show, n = [], 0, 0
    for gs in ("paper", "tuned"):
        b = g(f"{gs}-case2-constrained")
        a = V["abl"].get(f"{gs}-case2-constrained--{key}")
        vb = mean_rms(b) if metric == "mean_rms" else b["extra"][metric]
        va = (mean_rms(a) if metric == "mean_rms" else a["extra"][metric]) if a["metrics"]["bounded"] else float("inf")
        worse = (float("inf") if va == float("inf") else va / vb - 1) if vb > 0 else float("nan")
        n += 1
        n_show += bool(worse >= SHOWS_EFFECT)
        extra = ""
        if key == "fixed-gain":
            extra = f", N = {fmt(V['fixed_gain'][gs])}"
        parts.append(f"{gs} gains: {rad_txt(vb)} with it, {rad_txt(va)} without ({pct_txt(worse)} %{extra}; row `{gs}-case2-constrained--{key}`)")
    v = "**reproduced**" if n_show == n else ("**partly reproduced**" if n_show else "**not reproduced**")
    what = ABLATIONS[key][0]
    txt = (f"Removed: {what}. {mlabel[0].upper() + mlabel[1:]}, {'; '.join(parts)}. The mechanism shows the effect when removing it worsens this by at least {SHOWS_EFFECT:.0%}"
           + (" (the constant is the mean N(χᵢ) the adaptive run has reached at the fault)" if key == "fixed-gain" else "") + ".")
    if n_show == 0:
        txt += (" Removing it changes the tracking by less than that, so the tracking does not come from this mechanism"
                + (": a constant gain of the size N(χ) had reached does as well, i.e. the size of the gain matters, not its adaptation." if key == "fixed-gain" else
                   ": it comes from the fixed-gain part of the law (k₁, k_a) and N(χ)."))
    return (claim, v, txt)


def nussbaum_gain(ev: Evidence) -> Claim:
    """C8: the Nussbaum gain compensates the loss of effectiveness ((14)–(15), (41))."""
    return mechanism(ev, "fixed-gain", "The Nussbaum gain compensates the unknown loss of effectiveness after the fault at 5 s ((14)–(15), (41)).",
                     "mean_rms_after_fault", "mean RMS from the fault at 5 s to the end")


def actor(ev: Evidence) -> Claim:
    """C9: the actor network compensates the unknown dynamics f ((38)–(43))."""
    return mechanism(ev, "no-actor", "The actor network compensates the unknown dynamics f and improves tracking ((38)–(43)).",
                     "mean_rms", "mean RMS after the transient")


def adaptive_bound(ev: Evidence) -> Claim:
    """C10: the adaptive bound ĥ and its robust term cover the remaining uncertainty ((36)–(37), (41))."""
    return mechanism(ev, "no-adaptive-bound", "The adaptive bound ĥ with its robust term covers the remaining uncertainty, ΔJ included ((36)–(37), (41)).",
                     "mean_rms", "mean RMS after the transient")


# In the order of the document's table.
CLAIMS = [despite_dj, smc_diverges, degrades_with_offset, unconstrained_fails, constraint_holds, beats_smc, bounded,
          nussbaum_gain, actor, adaptive_bound]


def claims(col, alt_rows, V, offsets) -> list[Claim]:
    """Every claim with its verdict, in the document's order."""
    ev = Evidence(col, alt_rows, V, offsets)
    return [c(ev) for c in CLAIMS]
