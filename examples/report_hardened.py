"""The hardened law's section of docs/results.md (called by examples/report.py).

Reruns Case 1 and Case 2 with `law = hardened` beside the paper's law, the paper's claims under
the hardened law, the vehicle family (`family-*` presets) against the targets of the hardened
law, a 300 s run for the settling of χ and ĥ, and one ablation per repair: the same scenario
with that repair switched off, judged against the target the repair serves. With the FMU
backend (the default, as for the paper's sections) the Case 1, Case 2 and family runs go
through the FMUs (`ftc_results.simulate(..., backend="fmu")`) and each is compared with the
native run of the same scenario (column "= native"); the ablations, the gain-scaling and the
k₁ rows are native (`ftc simulate`).
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import ftc_plots
import report_second_pass
from ftc_results import AXES, CHANNELS, boundary, fmt, metrics, preset, simulate, simulate_native, variant

OFFSETS = ["dx-m4cm", "dx-m1cm", "dx-p3cm", "dx-p4.5cm"]
AIRFRAMES = ["crazyflie", "small", "iris", "lee"]
FAMILY_SCENARIOS = ["nominal", "rotor30", "rotor50", "com-shift", "roll-step"]
# Targets of the hardened law (docs/paper-map.md, "Hardened law").
RMS_NOMINAL, RMS_ROTOR30 = 0.01, 0.02
STEP, STEP_TIME, SETTLE_BAND, SETTLE_TARGET = 0.087, 1.0, 0.02, 0.5
LONG_RUN, LONG_WINDOW, SETTLED = 300.0, 100.0, 1e-3
# A reference outside the constraint set: roll asked for 1.17 b from 1 s on.
STRESS_ROLL = 0.14
STRESS_OUT = 0.1  # s: "holds the set" = at most this long outside after 2 s (of 28 s asked outside)
# Ablation "breaks the target" when the ablated run misses it; the rules are in REPAIRS.
PINNED = 0.05  # a command at its limit more than 5 % of the run is pinned (the targets' threshold)
EQUAL_TOL = 1e-9  # "= native": the same tolerance as the paper's sections (examples/report.py)


def with_changes(sc, name, changes):
    """Copy of `sc` named `name` with dotted-path changes ("controller.params.ka": 1.0):
    ftc_results.variant with its `__` separators spelled as dots."""
    return variant(sc, name, **{path.replace(".", "__"): v for path, v in changes.items()})


H = "controller.params.hardened."
C = "controller.params."


def stress(name):
    sc = preset("hardened-case2-constrained")
    sc["reference"]["roll"] = {"kind": "steps", "initial": 0.0, "steps": [[1.0, STRESS_ROLL]]}
    sc["description"] = f"hardened Case 2 with the roll reference at {STRESS_ROLL} rad (outside the set) from 1 s"
    # The critic alone: the reference governor would keep the reference inside the set.
    return with_changes(sc, name, {H + "reference_governor": False})


# Roll reference switching ±0.2 rad every second: the critic unlearns, and without the
# projection Γ̂ goes negative (crates/ftc-core/tests/hardened.rs uses the same sequence).
SWITCHING_ROLL = [[1.0, 0.2], [2.0, 0.0], [3.0, -0.2], [4.0, 0.2], [5.0, -0.2], [6.0, 0.0]]


def switching(name):
    sc = preset("hardened-case2-constrained")
    sc["reference"]["roll"] = {"kind": "steps", "initial": 0.0, "steps": SWITCHING_ROLL}
    sc["description"] = "hardened Case 2 with the roll reference switching between ±0.2 rad every second"
    return with_changes(sc, name, {H + "reference_governor": False})


def saturating(name):
    """Case 2 with 6 N·m of authority (plant and command) against 5.5 N·m disturbances."""
    return with_changes(preset("hardened-case2-constrained"), name,
                        {"plant.moment_limit": [6.0] * 3, C + "moment_limit": [6.0] * 3})


OFFSET_START = 0.1  # rad on every axis at t = 0


def offset_start(name):
    return with_changes(preset("hardened-case2-constrained"), name, {"plant.initial_attitude": [OFFSET_START] * 3})


def long_run(name):
    return with_changes(preset("hardened-case2-constrained"), name, {"duration": LONG_RUN})


# ------------------------------------------------------------------ measures of one run

def at_limit_axes(run, sc):
    """Share of the run each command Mx, My, Mz sits at its limit."""
    lim = sc["controller"]["params"]["moment_limit"]
    return [float(np.mean(np.abs(run[m + "_cmd"]) >= lim[i] * (1 - 1e-12))) for i, m in enumerate(["Mx", "My", "Mz"])]


def at_limit_txt(shares):
    k = int(np.argmax(shares))
    return f"{fmt(100 * shares[k])} % ({'xyz'[k]})"


def max_cmd_ratio(run, sc):
    lim = sc["controller"]["params"]["moment_limit"]
    return max(float(np.max(np.abs(run[m + "_cmd"]))) / lim[i] for i, m in enumerate(["Mx", "My", "Mz"]))


def outside_after(run, sc):
    """Time (s) with some |γᵢ| ≥ bᵢ after the transient, and max |roll|/b_roll after it."""
    b = boundary(sc)
    t = run["time"]
    after = t >= float(sc["transient"])
    ang = np.column_stack([run[a] for a in AXES])
    if not after.any():
        return 0.0, 0.0  # a run shorter than the transient (the report's quick test)
    out = (np.abs(ang[after]) >= b).any(axis=1)
    return float(out.sum() * float(sc["step"])), float(np.max(np.abs(run["roll"][after])) / b[0])


def startup_excursion(run, sc):
    """Largest |γᵢ|/bᵢ in the transient window (the start-up)."""
    b = boundary(sc)
    w = run["time"] < float(sc["transient"])
    return max(float(np.max(np.abs(run[a][w]))) / b[i] for i, a in enumerate(AXES))


def spread(run, cols, window):
    w = run["time"] >= run["time"][-1] - window
    return max(float(np.max(run[c][w]) - np.min(run[c][w])) for c in cols)


def settling(run):
    """Last time roll leaves the 2 % band of the step, minus the step time; None if unsettled."""
    t, r = run["time"], run["roll"]
    out = (t >= STEP_TIME) & (np.abs(r - STEP) > SETTLE_BAND * STEP)
    if not out.any():
        return 0.0
    last = float(t[out][-1])
    return None if last >= t[-1] - 0.01 else last - STEP_TIME


def err_at(run, time):
    k = int(np.searchsorted(run["time"], time))
    return max(abs(float(run[a][k] - run[a + "_ref"][k])) for a in AXES)


def mean_rms(m):
    return float(np.mean(m["rms_error"]))


# ------------------------------------------------------------------ repairs and ablations

def _limit_measure(run, sc):
    """Largest |command| over the plant's u_max (the limit the repaired run uses)."""
    u = sc["plant"]["moment_limit"]
    return max(float(np.max(np.abs(run[m + "_cmd"]))) / u[i] for i, m in enumerate(["Mx", "My", "Mz"]))


def _windup_measure(run, sc):
    return float(run["h_hat"][-1])


def _start_measure(run, sc):
    return err_at(run, 0.2)


def _lobe_measure(run, sc):
    n = np.concatenate([run[c] for c in ("N_x", "N_y", "N_z")])
    return (float(np.min(n)), float(np.max(n)))


def _settle_measure(run, sc):
    return spread(run, ["chi_x", "chi_y", "chi_z", "h_hat"], LONG_WINDOW)


def _gamma_measure(run, sc):
    return min(float(np.min(run[c])) for c in ("gamma_hat_x", "gamma_hat_y", "gamma_hat_z"))


def _stress_measure(run, sc):
    return outside_after(run, sc)[0]


# key, words, repair's target, scenario builder, changes that remove it, measure, its words,
# rule(with, without, scenario) -> (target met with, target met without)
REPAIRS = [
    ("moment_limit", "command limits", "|command| ≤ moment_limit (both laws)", saturating,
     # Without the command limit: the controller's limit far above the actuator's (the
     # hardened law refuses the unset 1e12, since its gains scale to the limit).
     {C + "moment_limit": [1e6] * 3}, _limit_measure, "max |command| / u_max (6 N·m of authority)", lambda a, b, sc: (a <= 1.0, b <= 1.0)),
    ("anti_windup", "anti-windup", "ĥ does not wind up while the command is at its limit", saturating,
     {H + "anti_windup": False}, _windup_measure, "ĥ at 30 s (6 N·m of authority)",
     lambda a, b, sc: (a <= 10 * max(b, 1e-9), b <= 10 * max(a, 1e-9))),
    ("nussbaum_start", "Nussbaum start χ₀", "closed loop from the first sample: |error| at 0.2 s from a 0.1 rad start", offset_start,
     {H + "nussbaum_start": False}, _start_measure, "max |γᵢ − γcᵢ| at 0.2 s (rad)",
     lambda a, b, sc: (a < OFFSET_START, b < OFFSET_START)),
    ("nussbaum_lobe", "one Nussbaum lobe", "N(χ) stays in (0, max_gain]", lambda n: with_changes(saturating(n), n, {H + "anti_windup": False}),
     {H + "nussbaum_lobe": False}, _lobe_measure, "min, max N(χ) (6 N·m, anti-windup off)",
     lambda a, b, sc: tuple(x[0] > 0 and x[1] <= sc["controller"]["params"]["hardened"]["max_gain"] * (1 + 1e-9) for x in (a, b))),
    ("chi_dead_zone", "dead zone on χ̇, ĥ̇", f"χ and ĥ change by < {SETTLED:g} over the last {LONG_WINDOW:g} s of {LONG_RUN:g} s", long_run,
     {H + "chi_dead_zone": False}, _settle_measure, f"largest change of χᵢ, ĥ over the last {LONG_WINDOW:g} s", lambda a, b, sc: (a < SETTLED, b < SETTLED)),
    ("critic_projection", "critic projection", "Γ̂ ≥ 0", switching,
     {H + "critic_projection": False}, _gamma_measure, "min Γ̂ (roll reference switching ±0.2 rad)", lambda a, b, sc: (a >= 0.0, b >= 0.0)),
    ("reward_margin", "reward from the margin", "the critic learns before the crossing: time outside after 2 s with the reference outside the set",
     stress, {H + "reward_margin": 1.0}, _stress_measure, "time outside the set after 2 s (s)", None),
    ("critic_scaling", "critic and penalty scaled to the boundary", "the penalty holds the set: time outside after 2 s with the reference outside it",
     stress, {H + "critic_scaling": False}, _stress_measure, "time outside the set after 2 s (s)", None),
]


def repair_runs(log, workers):
    """Each repair's scenario with and without it, plus the penalty's own ablation (ℓΓ = 0)."""
    jobs = []
    for key, _, _, build, off, *_ in REPAIRS:
        sc = build(f"hardened-ablation-{key}")
        jobs.append((key, "with", sc))
        jobs.append((key, "without", with_changes(sc, sc["name"] + "--off", off)))
    s = stress("hardened-ablation-critic_scaling")
    for key in ("critic_scaling", "reward_margin"):
        jobs.append((key, "no_penalty", with_changes(s, s["name"] + "--ell0", {H + "penalty_gain": 0.0})))
    jobs.append(("critic_scaling", "unconstrained", with_changes(s, s["name"] + "--unconstrained", {C + "constraint_enabled": False})))

    def one(job):
        key, which, sc = job
        return key, which, sc, simulate_native(sc)

    with ThreadPoolExecutor(workers) as ex:
        done = list(ex.map(one, jobs))
    out = {}
    for key, which, sc, run in done:
        log(f"  ablation {key:18s} {which:13s}")
        out.setdefault(key, {})[which] = (sc, run)
    return out


TRADE_AIRFRAMES = ["small", "lee"]  # the airframes with the 0.05 s motor lag
TRADE_K1 = [12.0, 6.0]


def trade_off_rows(log, workers):
    """The attitude gain k₁ against the two family targets it pulls apart: RMS under the
    vehicle's disturbances (nominal) and the 2 % settling of the roll step."""
    jobs = []
    for af in TRADE_AIRFRAMES:
        for k1 in TRADE_K1:
            for kind in ("nominal", "roll-step"):
                sc = with_changes(preset(f"family-{af}-{kind}"), f"family-{af}-{kind}--k1-{k1:g}", {H + "attitude_gain": [k1] * 3})
                jobs.append((af, k1, kind, sc))
    with ThreadPoolExecutor(workers) as ex:
        runs = list(ex.map(lambda j: (*j, simulate_native(j[3])), jobs))
    rows = {}
    for af, k1, kind, sc, run in runs:
        r = rows.setdefault((af, k1), {"tau_m": sc["plant"]["rotors"]["time_constant"]})
        if kind == "nominal":
            r["rms"] = max(metrics(run, sc)["rms_error"])
        else:
            r["settling"] = settling(run)
            r["at_limit"] = at_limit_axes(run, sc)
    log(f"  k1 trade-off: {len(jobs)} runs")
    return rows


def gain_scaling_rows(log, workers):
    """Family, no fault: the share of time a command sits at its limit with and without
    gain scaling (without it the dimensionless gains are read as N·m/(rad/s))."""
    jobs = [(af, gs, with_changes(preset(f"family-{af}-nominal"), f"family-{af}-nominal--gain-scaling-{gs}", {H + "gain_scaling": gs}))
            for af in AIRFRAMES for gs in (True, False)]
    with ThreadPoolExecutor(workers) as ex:
        runs = list(ex.map(lambda j: (j[0], j[1], j[2], simulate_native(j[2])), jobs))
    rows = {}
    for af, gs, sc, run in runs:
        m = metrics(run, sc)
        rows.setdefault(af, {})[gs] = (at_limit_axes(run, sc), max(m["rms_error"]), m["bounded"])
    log("  gain scaling: 8 runs")
    return rows


# ------------------------------------------------------------------ the runs

def run_checked(sc, backend):
    """One run through `backend`; an FMU run is compared with the native run of the same
    scenario (largest difference over every logged channel, in run["_native_diff"])."""
    r = simulate(sc, backend=backend)
    if backend == "fmu":
        nat = simulate_native(sc)
        same = len(r["time"]) == len(nat["time"])
        r["_native_diff"] = max(float(np.max(np.abs(r[c] - nat[c]))) for c in CHANNELS) if same else float("inf")
    return r


def native_eq(run):
    """The "= native" cell of a run (or a family row)."""
    d = run.get("_native_diff", run.get("native_diff"))
    return "—" if d is None else ("✓" if d <= EQUAL_TOL else "✗")


def run(img_dir, duration, log, workers=2, backend="native"):
    """All runs of the section; `duration` shortens Case 1/2 (the test); the family and the
    ablations always run in full. `backend="fmu"` runs Case 1, Case 2 and the family through
    the FMUs, each checked against the native run."""
    res = {"case1": {}, "case2": {}, "family": [], "figs": {}, "backend": backend}

    def dur(sc):
        if duration is not None:
            sc = dict(sc, duration=min(float(sc["duration"]), duration))
        return sc

    names = [f"{law}-case1-{o}" for law in ("paper", "hardened") for o in OFFSETS]
    names += [f"{law}-case2-{m}" for law in ("paper", "hardened") for m in ("constrained", "unconstrained")]
    names += ["tuned-case2-smc-ndo", "paper-case2-smc-ndo"]
    scs = [dur(preset(n)) for n in names]
    with ThreadPoolExecutor(workers) as ex:
        runs = list(ex.map(lambda sc: run_checked(sc, backend), scs))
    for sc, r in zip(scs, runs):
        key = "case1" if "case1" in sc["name"] else "case2"
        res[key][sc["name"]] = (sc, r, metrics(r, sc))
    log(f"  hardened: Case 1 and Case 2, {len(scs)} runs ({backend})")
    fam = [preset(f"family-{af}-{s}") for af in AIRFRAMES for s in FAMILY_SCENARIOS]
    with ThreadPoolExecutor(workers) as ex:
        fr = list(ex.map(lambda sc: run_checked(sc, backend), fam))
    for sc, r in zip(fam, fr):
        m = metrics(r, sc)
        res["family"].append({"scenario": sc, "metrics": m, "at_limit": at_limit_axes(r, sc), "max_cmd": max_cmd_ratio(r, sc),
                              "settling": settling(r) if sc["name"].endswith("roll-step") else None, "native_diff": r.get("_native_diff")})
    log(f"  hardened: vehicle family, {len(fam)} runs ({backend})")
    # The ablations keep their full horizons even in a quick report: they are native and cheap.
    res["repairs"] = repair_runs(log, workers)
    res["gain_scaling"] = gain_scaling_rows(log, workers)
    res["trade_off"] = trade_off_rows(log, workers)
    res["second"] = report_second_pass.run(log, workers)
    # Figures: Case 1 roll and yaw of both laws; Case 2 attitude; the long run's χ and ĥ.
    c1 = {"paper": [], "hardened": []}
    for o in OFFSETS:
        for law in c1:
            c1[law].append((o, res["case1"][f"{law}-case1-{o}"][1]))
    for a in ("roll", "yaw"):
        p = img_dir / f"hardened_case1_{a}.png"
        ftc_plots.law_grid(c1, a, p, f"{ftc_plots.AXIS_WORDS[a]} (rad)",
                           f"Case 1, {a}: paper's law (left) and hardened law (right), four CoM offsets", reference=a + "_ref")
        res["figs"][f"hardened_case1_{a}"] = p
    members = []
    for n, lab, st in (("hardened-case2-constrained", "hardened, constrained", {"color": "tab:blue"}),
                       ("hardened-case2-unconstrained", "hardened, unconstrained", {"color": "tab:orange", "ls": "--"}),
                       ("paper-case2-constrained", "paper's law, constrained", {"color": "tab:grey", "alpha": 0.6})):
        members.append((lab, res["case2"][n][1], st))
    p = img_dir / "hardened_case2_attitude.png"
    ftc_plots.constrained_vs_unconstrained(members, res["case2"]["hardened-case2-constrained"][0], p,
                                           "Case 2: hardened law with and without the constraint, and the paper's law")
    res["figs"]["hardened_case2_attitude"] = p
    p = img_dir / "hardened_case2_moments.png"
    ftc_plots.moments_panel(members, p, "Case 2: applied moments, hardened and paper's law (limit 10 N·m)")
    res["figs"]["hardened_case2_moments"] = p
    if "chi_dead_zone" in res["repairs"]:
        lr = res["repairs"]["chi_dead_zone"]
        p = img_dir / "hardened_long_run.png"
        ftc_plots.adaptive_states([("hardened", lr["with"][1]), ("hardened, no dead zone", lr["without"][1])], p,
                                  f"hardened law, {LONG_RUN:g} s of Case 2: χ, N(χ), Γ̂ and ĥ with and without the dead zone")
        res["figs"]["hardened_long_run"] = p
    return res


# ------------------------------------------------------------------ the text

def _claims(res):
    c1, c2 = res["case1"], res["case2"]
    rows = []
    h1 = [c1[f"hardened-case1-{o}"][2] for o in OFFSETS]
    p1 = [c1[f"paper-case1-{o}"][2] for o in OFFSETS]
    worst_h, worst_p = max(mean_rms(m) for m in h1), max(mean_rms(m) for m in p1)
    ok = all(m["bounded"] for m in h1) and worst_h < 0.05
    rows.append(("1. Good tracking despite ΔJ after the CoM shift (Figs. 3–8).", "holds" if ok else "does not hold",
                 f"Four offsets: bounded = {all(m['bounded'] for m in h1)}, worst mean RMS after the transient {fmt(worst_h)} rad "
                 f"(paper's law {fmt(worst_p)} rad). As in the paper's section, the paper's offsets do not degrade the baseline either."))
    rows.append(("2. The SMC+NDO baseline diverges after the shift.", "— (baseline)",
                 "A claim about the baseline, which the law variant does not change: see the paper's section."))
    ms = [mean_rms(m) for m in h1]
    sp = (max(ms) - min(ms)) / min(ms) if min(ms) > 0 else 0.0
    mono = all(ms[i] < ms[i + 1] for i in range(3))
    rows.append(("3. Tracking degrades as the CoM moves further.", "holds" if mono and sp >= 0.05 else "does not hold",
                 f"Mean RMS {', '.join(fmt(x) for x in ms)} rad for Δx = −4, −1, 3, 4.5 cm: spread {fmt(100 * sp)} % "
                 f"({'rising' if mono else 'not rising'}); under 5 % counts as no effect."))
    u = c2["hardened-case2-unconstrained"]
    t = u[1]["time"]
    err = np.max(np.abs(np.column_stack([u[1][a] - u[1][a + "_ref"] for a in AXES])), axis=1)
    pre, post = err[(t >= 2) & (t < 22)], err[t >= 22]
    before = float(np.max(pre)) if pre.size else 0.0
    after = float(np.max(post)) if post.size else 0.0
    fails = (not u[2]["bounded"]) or after > 2 * before
    rows.append(("4. Without the constraint the FTC fails at about 22 s.", "holds" if fails else "does not hold",
                 f"Hardened, unconstrained: bounded = {u[2]['bounded']}, largest error before / after 22 s {fmt(before)} / {fmt(after)} rad."))
    con = c2["hardened-case2-constrained"]
    toc, _ = outside_after(con[1], con[0])
    tou, _ = outside_after(u[1], u[0])
    rep = res["repairs"].get("critic_scaling")
    if rep:
        s_with = _stress_measure(rep["with"][1], rep["with"][0])
        s_ell0 = _stress_measure(rep["no_penalty"][1], rep["no_penalty"][0])
        s_unc = _stress_measure(rep["unconstrained"][1], rep["unconstrained"][0])
        penalty_acts = s_with < 0.5 * s_ell0
        ctext = (f" With the roll reference outside the set ({STRESS_ROLL} rad), the time outside after 2 s is {fmt(s_with)} s with the penalty, "
                 f"{fmt(s_ell0)} s with ℓΓ = 0 and {fmt(s_unc)} s without the constraint.")
    else:
        penalty_acts, ctext = False, ""
    if toc == 0 and penalty_acts:
        v = "holds"
    else:
        v = "does not hold"
    why = "" if penalty_acts else " The set is kept by the gains, not by the penalty: with the penalty removed the result is the same."
    rows.append(("5. The constraint keeps the attitude inside the set.", v,
                 f"Case 2: time outside after 2 s {fmt(toc)} s constrained, {fmt(tou)} s unconstrained; start-up excursion "
                 f"{fmt(startup_excursion(con[1], con[0]))} b.{ctext}{why}"))
    hm = mean_rms(con[2])
    sm, pm = mean_rms(c2["tuned-case2-smc-ndo"][2]), mean_rms(c2["paper-case2-smc-ndo"][2])
    rows.append(("6. The FTC tracks better than the SMC+NDO baseline.", "holds" if hm < sm else "does not hold",
                 f"Case 2 mean RMS after the transient: hardened {fmt(hm)} rad, tuned SMC+NDO {fmt(sm)} rad, paper-equivalent SMC+NDO {fmt(pm)} rad "
                 "(gains not matched: the paper's section has the matched-bandwidth comparison)."))
    return rows


def _family_table(res):
    lines = ["| preset | bounded | RMS roll, pitch, yaw (rad) | target | max \\|cmd\\|/limit | time at limit (axis) | 2 % settling (s) | meets "
             "| = native |", "|---|---|---|---|---|---|---|---|---|"]
    met = 0
    for row in res["family"]:
        sc, m = row["scenario"], row["metrics"]
        kind = sc["name"].split("-", 2)[2]
        rms = max(m["rms_error"])
        ok = m["bounded"] and row["max_cmd"] <= 1.0
        if kind == "nominal":
            target, ok = f"RMS < {RMS_NOMINAL}", ok and rms < RMS_NOMINAL
        elif kind == "rotor30":
            target, ok = f"RMS < {RMS_ROTOR30}", ok and rms < RMS_ROTOR30
        elif kind == "roll-step":
            target = f"settles ≤ {SETTLE_TARGET} s"
            ok = ok and row["settling"] is not None and row["settling"] <= SETTLE_TARGET
        else:
            target = "bounded, within limit"
        met += ok
        st = "—" if row["settling"] is None and kind != "roll-step" else ("not settled" if row["settling"] is None else fmt(row["settling"]))
        lines.append(f"| `{sc['name']}` | {m['bounded']} | {', '.join(fmt(x) for x in m['rms_error'])} | {target} | {fmt(row['max_cmd'])} | "
                     f"{at_limit_txt(row['at_limit'])} | {st} | {'yes' if ok else '**no**'} | {native_eq(row)} |")
    return lines, met


def _measure_txt(v):
    if isinstance(v, tuple):
        return ", ".join(fmt(x) for x in v)
    return fmt(v)


def _backend_txt(res):
    runs = [r for key in ("case1", "case2") for _, r, _ in res[key].values()]
    if res.get("backend") != "fmu":
        return ("Every run is native (`ftc simulate`); tests/python/test_fmu_backend.py shows the FMU backend gives the same "
                "(column \"= native\": —, not compared here).")
    worst = max([r["_native_diff"] for r in runs] + [row["native_diff"] for row in res["family"]])
    return ("The Case 1, Case 2 and family runs go through the FMUs (FtcController.fmu / SmcNdoController.fmu, QuadrotorPlant.fmu and "
            "AttitudeReference.fmu through fmpy, `ftc_results.simulate(..., backend=\"fmu\")`, every scenario field set through the "
            "parameter registry) and each was rerun natively on the same scenario file: largest difference over all logged channels "
            f"{fmt(worst)} (tolerance {EQUAL_TOL:g}; column \"= native\"). The ablations, the gain-scaling and the k₁ rows are native "
            "(`ftc simulate`).")


def section(res, rel):
    """Markdown of the hardened law's section."""
    L = ["## The hardened law", "",
         "`law = hardened` keeps the paper's structure and adds the repairs of docs/paper-map.md (*Hardened law*). Presets `hardened-*` "
         f"and `family-*`. {_backend_txt(res)} "
         "Each verdict below is computed from the runs by examples/report_hardened.py.", "",
         "### The paper's claims under the hardened law", "",
         "| claim | hardened law | evidence |", "|---|---|---|"]
    for c, v, e in _claims(res):
        L.append(f"| {c} | **{v}** | {e} |")
    L += ["", "### Case 1 and Case 2", "",
          "| run | bounded | RMS roll, pitch, yaw (rad) | max \\|cmd\\| (N·m) | time outside after 2 s (s) | = native |", "|---|---|---|---|---|---|"]
    for key in ("case1", "case2"):
        for name, (sc, r, m) in res[key].items():
            if sc["controller"]["type"] != "ftc":
                cmd = max(float(np.max(np.abs(r[c + "_cmd"]))) for c in ("Mx", "My", "Mz"))
            else:
                cmd = max_cmd_ratio(r, sc) * sc["controller"]["params"]["moment_limit"][0]
            L.append(f"| `{name}` | {m['bounded']} | {', '.join(fmt(x) for x in m['rms_error'])} | {fmt(cmd)} | {fmt(outside_after(r, sc)[0])} | {native_eq(r)} |")
    L.append("")
    for k, cap in (("hardened_case1_roll", "Case 1 roll, paper's law and hardened law"), ("hardened_case1_yaw", "Case 1 yaw"),
                   ("hardened_case2_attitude", "Case 2 attitude, hardened law with and without the constraint"),
                   ("hardened_case2_moments", "Case 2 applied moments")):
        L += [f"![{cap}]({rel}/{res['figs'][k].name})", ""]
    fam, met = _family_table(res)
    L += ["### The vehicle family", "",
          f"Four airframes (crazyflie ≈ 30 g, small ≈ 0.5 kg, iris ≈ 1.5 kg, lee = the 4.34 kg Lee et al. vehicle we fly as the paper's plant; sources in docs/paper-map.md), "
          f"rotor-level plant, one set of dimensionless gains. {met} of {len(res['family'])} runs meet their target.", ""] + fam + [""]
    L += ["### One ablation per repair", "",
          "Each repair's scenario run with the repair and without it; *breaks* means that without it the target the repair serves is missed.", "",
          "| repair | target it serves | measure | with | without | target met with / without | verdict |", "|---|---|---|---|---|---|---|"]
    for key, words, target, _, _, measure, mwords, rule in REPAIRS:
        rp = res["repairs"][key]
        a = measure(rp["with"][1], rp["with"][0])
        b = measure(rp["without"][1], rp["without"][0])
        if rule is None:
            e = measure(rp["no_penalty"][1], rp["no_penalty"][0])
            ok_a, ok_b = a <= STRESS_OUT, b <= STRESS_OUT
            mwords += f" (met: ≤ {STRESS_OUT:g} s; with ℓΓ = 0, the actor alone: {fmt(e)} s)"
        else:
            ok_a, ok_b = rule(a, b, rp["with"][0])
        verdict = "breaks without it" if ok_a and not ok_b else ("**target not met with it**" if not ok_a else "**no effect shown**")
        cells = [f"{words} (`{key}`)", target, mwords, _measure_txt(a), _measure_txt(b),
                 f"{'yes' if ok_a else 'no'} / {'yes' if ok_b else 'no'}", verdict]
        L.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    gs = res["gain_scaling"]
    pinned_on = [af for af in AIRFRAMES if max(gs[af][True][0]) > PINNED]
    pinned_off = [af for af in AIRFRAMES if max(gs[af][False][0]) > PINNED]
    newly = [af for af in pinned_off if af not in pinned_on]
    v = "breaks without it" if newly else "**no effect shown**"
    L.append(f"| gain scaling (`gain_scaling`) | one set of gains fits 30 g to 5 kg: the gains do not pin an airframe's command at its limit "
             f"(> {PINNED:.0%} of the run) | largest share of time at the limit, `family-*-nominal`, with / without: "
             + "; ".join(f"{af} {at_limit_txt(gs[af][True][0])} / {at_limit_txt(gs[af][False][0])}" for af in AIRFRAMES)
             + f" | {', '.join(pinned_on) or 'none'} pinned | {', '.join(pinned_off) or 'none'} pinned | "
             f"newly pinned without it: {', '.join(newly) or 'none'} | {v} |")
    L += ["", "Without gain scaling the RMS error is no worse (" + "; ".join(
        f"{af} {fmt(gs[af][True][1])} / {fmt(gs[af][False][1])} rad" for af in AIRFRAMES)
        + ", with / without): the cost is a command that chatters between its limits, which RMS does not see.", ""]
    L += trade_off_text(res["trade_off"])
    L += report_second_pass.section(res["second"])
    if "hardened_long_run" in res["figs"]:
        L += [f"![χ and ĥ over {LONG_RUN:g} s]({rel}/{res['figs']['hardened_long_run'].name})", ""]
    return "\n".join(L)


def trade_off_text(rows):
    """Why the family's roll steps miss 0.5 s on the airframes with a slow motor."""
    L = ["### Where the family misses its targets", "",
         f"The roll steps of {' and '.join(TRADE_AIRFRAMES)} (the airframes with the slowest motors) miss {SETTLE_TARGET} s. "
         f"Their nominal and roll-step scenarios rerun with the attitude gain k₁ at {' and '.join(fmt(k) for k in TRADE_K1)} 1/s "
         "show the two targets pulling apart:", "",
         "| airframe | motor lag τ_m (s) | k₁ (1/s) | nominal: max RMS (rad) | roll step: 2 % settling (s) | roll step: time at limit (axis) |",
         "|---|---|---|---|---|---|"]
    for (af, k1), r in rows.items():
        st = "not settled" if r["settling"] is None else fmt(r["settling"])
        L.append(f"| {af} | {fmt(r['tau_m'])} | {fmt(k1)} | {fmt(r['rms'])} | {st} | {at_limit_txt(r['at_limit'])} |")
    both = [f"{af} k₁ = {fmt(k1)}" for (af, k1), r in rows.items()
            if r["rms"] < RMS_NOMINAL and r["settling"] is not None and r["settling"] <= SETTLE_TARGET]
    L += ["", f"Settings meeting both RMS < {RMS_NOMINAL} and settling ≤ {SETTLE_TARGET} s: {', '.join(both) or 'none'}. "
          "A gain that follows the actuator's bandwidth, or a step reference shaped to the authority, is the open repair.", ""]
    return L
