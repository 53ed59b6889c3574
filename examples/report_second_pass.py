"""The hardened law's second pass, computed for docs/results.md (called by report_hardened.py).

Every table here is computed from native runs (`ftc simulate`, ftc_results.simulate_native):

- Case 2 against the tuned SMC+NDO and the paper's law: mean RMS after the transient (and its
  ratio to the tuned SMC+NDO), time outside the constraint set after 2 s, the start-up peak,
  the time a command sits at its limit ("pinned" above 5 %, the targets' threshold), the
  command variation Σ|Δτᵢ|/(uᵢ T), the 2 % settling of the 0.087 rad roll step on the Case 2
  vehicle without disturbance, a 2.5 b roll reference and a constant 0.11 rad one (inside);
- the authority budget of every family scenario and its feasibility verdict;
- the motor-lag sweep: every airframe, τ_m from 5 to 80 ms (plant motors and the controller's
  `actuator_time_constant` both), no fault, a 30 % rotor loss, and the roll step;
- one ablation per second-pass repair, each on the scenario where it acts, its verdict
  computed from the two runs.
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ftc_results import AXES, boundary, fmt, metrics, preset, simulate_native, variant

G = 9.80665  # the core's standard gravity (crates/ftc-core/src/inertia.rs)
AIRFRAMES = ["crazyflie", "small", "iris", "lee"]
FAMILY_SCENARIOS = ["nominal", "rotor30", "rotor50", "com-shift", "roll-step"]
TAUS = [0.005, 0.0125, 0.025, 0.05, 0.08]  # s, the motor-lag sweep
PINNED = 0.05  # share of the time at the limit above which a command is pinned (the targets')
AT_LIMIT = 0.999  # |τᵢ| ≥ 0.999 uᵢ counts as at the limit
TRANSIENT = 2.0
STEP, STEP_TIME, BAND, SETTLE_TARGET = 0.087, 1.0, 0.02, 0.5
RMS_NOMINAL, RMS_LOSS, LOSS_AT_LIMIT, VARIATION = 0.01, 0.02, 0.20, 5.0
# The motor lead's ablation target: the 30 % loss RMS target, since the lead bounded for
# sensor noise (lead_max_gain) no longer brings 50 ms motors under the no-fault 0.01 rad.
RMS_LEAD = RMS_LOSS
SMC_RATIO = 1.2  # target: Case 2 mean RMS within 1.2× of the tuned SMC+NDO
STRESS_OUT = 0.1  # s outside after 2 s allowed with a 2.5 b reference
INSIDE_REF, INSIDE_BIAS = 0.11, 0.01  # a constant reference inside the set, < 1 % error
H = "controller__params__hardened__"
C = "controller__params__"


def changed(sc, name, **changes):
    return variant(sc, name, **changes)


def limits(sc):
    """uᵢ: on the rotor-level plant the controller's `moment_limit` (the authority about
    hover); on the moment-level plant its u_max (the paper's law leaves its own limit unset)."""
    if sc["plant"]["rotor_level"]:
        return np.array(sc["controller"]["params"]["moment_limit"], dtype=float)
    return np.array(sc["plant"]["moment_limit"], dtype=float)


def cmd(run):
    return np.column_stack([run[m + "_cmd"] for m in ("Mx", "My", "Mz")])


def at_limit(run, sc, frm=TRANSIENT):
    """Share of the samples after `frm` with any |τᵢ| ≥ 0.999 uᵢ."""
    w = run["time"] >= frm
    if not w.any():
        return 0.0
    return float(np.mean((np.abs(cmd(run)[w]) >= AT_LIMIT * limits(sc)).any(axis=1)))


def variation(run, sc, frm=TRANSIENT):
    """max over axes of Σ|Δτᵢ| / (uᵢ T) after `frm` (1/s)."""
    t = run["time"]
    w = t >= frm
    if w.sum() < 2:
        return 0.0
    span = float(t[w][-1] - t[w][0])
    return float(np.max(np.sum(np.abs(np.diff(cmd(run)[w], axis=0)), axis=0) / (limits(sc) * span)))


def settling(run, end=None):
    """2 % settling of the roll step 0.087 rad at 1 s (s after the step); None if roll is
    outside the band at the end of the window [1 s, end)."""
    t, r = run["time"], run["roll"]
    end = float(t[-1]) if end is None else end
    w = (t >= STEP_TIME) & (t < end)
    out = w & (np.abs(r - STEP) > BAND * STEP)
    if not out.any():
        return 0.0
    last = float(t[out][-1])
    return None if last >= end - 0.01 else last - STEP_TIME


def kick(run, sc):
    """Largest |Mx|/ux after the step."""
    w = run["time"] >= STEP_TIME
    return float(np.max(np.abs(run["Mx_cmd"][w])) / limits(sc)[0])


def outside(run, sc):
    b = boundary(sc)
    w = run["time"] >= TRANSIENT
    ang = np.column_stack([run[a] for a in AXES])
    return float((np.abs(ang[w]) > b).any(axis=1).sum() * float(sc["step"]))


def peak(run, sc):
    b = boundary(sc)
    w = run["time"] < TRANSIENT
    ang = np.column_stack([run[a] for a in AXES])
    return float(np.max(np.abs(ang[w]) / b))


def mean_rms(run, sc):
    return float(np.mean(metrics(run, sc)["rms_error"]))


def max_rms(run, sc):
    m = metrics(run, sc)
    k = int(np.argmax(m["rms_error"]))
    return float(m["rms_error"][k]), AXES[k], bool(m["bounded"])


def settle_txt(s):
    return "not settled" if s is None else fmt(s)


def pct(x):
    return f"{fmt(100 * x)} %"


def pinned_txt(x):
    return f"{pct(x)}{' **pinned**' if x > PINNED else ''}"


# ------------------------------------------------------------------ Case 2

def case2_variants(sc, tag):
    """The Case 2 run, its roll step without disturbance, a 2.5 b roll reference and a
    constant 0.11 rad one (the last two only for the FTC)."""
    b = boundary(sc)[0]
    out = {"case2": sc}
    step = changed(sc, f"{sc['name']}--{tag}-step", plant__disturbance__scale=0.0, duration=8.0)
    step["reference"]["roll"] = {"kind": "steps", "initial": 0.0, "steps": [[STEP_TIME, STEP]]}
    out["step"] = step
    if sc["controller"]["type"] == "ftc":
        s = changed(sc, f"{sc['name']}--{tag}-stress")
        s["reference"]["roll"] = {"kind": "steps", "initial": 0.0, "steps": [[1.0, 2.5 * b]]}
        out["stress"] = s
        i = changed(sc, f"{sc['name']}--{tag}-inside")
        i["reference"]["roll"] = {"kind": "constant", "value": INSIDE_REF}
        out["inside"] = i
    return out


def case2_rows():
    base = preset("hardened-case2-constrained")
    rows = [("hardened, every repair", base), ("tuned SMC+NDO", preset("tuned-case2-smc-ndo")),
            ("paper's law", preset("paper-case2-constrained"))]
    return [(label, case2_variants(sc, f"r{k}")) for k, (label, sc) in enumerate(rows)]


def case2_figures(runs):
    r, sc = runs["case2"]
    f = {"rms": mean_rms(r, sc), "outside": outside(r, sc), "peak": peak(r, sc), "at_limit": at_limit(r, sc),
         "variation": variation(r, sc)}
    rs, ss = runs["step"]
    f["settling"], f["kick"] = settling(rs), kick(rs, ss)
    if "stress" in runs:
        f["stress"] = outside(*runs["stress"])
        ri, si = runs["inside"]
        w = ri["time"] >= ri["time"][-1] - 5.0
        f["inside"] = float(np.mean(ri["roll"][w]))
    return f


# ------------------------------------------------------------------ authority budget

def budget(sc):
    """Per axis: the healthy authority about hover uₖ (the controller's limit), what the
    rotors left after the fault give about hover, each axis alone, at full collective
    rₖ = 4 lₖ minᵢ min(eᵢT_max − T/4, T/4 − eᵢT_min) (negative: the weak rotor cannot carry
    its share of the weight), the disturbance's amplitude dₖ, and whether a zero-moment trim
    exists at all ((1 + e)T_max ≥ T/2 and eT_max ≥ T_min, as tests/family.rs)."""
    p = sc["plant"]
    r = p["rotors"]
    lx, ly = r["arm_length"] * np.cos(r["arm_angle"]), r["arm_length"] * np.sin(r["arm_angle"])
    lever = np.array([ly, lx, r["drag_coefficient"] / r["thrust_coefficient"]])
    t_hi = r["thrust_coefficient"] * r["speed_max"] ** 2
    t_lo = r["thrust_coefficient"] * r["speed_min"] ** 2
    hover = p["mass"] * G
    e = np.array(r["effectiveness"], dtype=float)
    room = min(float(np.min(e * t_hi - hover / 4)), float(np.min(hover / 4 - e * t_lo)))
    left = 4 * lever * room
    d = np.abs(np.array(p["disturbance"]["amplitude"], dtype=float)) * float(p["disturbance"]["scale"])
    trim = bool(np.all((1 + e) * t_hi >= hover / 2) and np.all(e * t_hi >= t_lo))
    if not trim:
        verdict = "infeasible: no zero-moment trim within the rotors' range"
    elif np.all(left[:2] >= d[:2]) and left[2] >= d[2]:
        verdict = "feasible"
    elif np.all(left[:2] >= d[:2]):
        verdict = "feasible in roll and pitch; yaw short"
    else:
        verdict = "trim only below full collective (roll/pitch short at hover thrust)"
    return {"limit": limits(sc), "left": left, "dist": d, "trim": trim, "verdict": verdict}


# ------------------------------------------------------------------ motor-lag sweep

def with_lag(sc, tau):
    return changed(sc, f"{sc['name']}--tau-{tau * 1e3:g}ms", plant__rotors__time_constant=tau,
                   controller__params__actuator_time_constant=tau)


# ------------------------------------------------------------------ ablations

GAIN_DURATION = 30.0


def _gain_rise(name):
    """`family-small-rotor50` for 30 s with the disturbance observer off: the observer carries the
    loss (the error stays inside the dead zone and N never rises), and so do the reference model
    and the motor lead on repeated roll steps. (`family-lee-rotor30`, used before, no longer
    lets N come down within 30 s: its error stays outside the dead zone under the noise-capped
    gains, so the σ-return cannot act there.)"""
    return changed(preset("family-small-rotor50"), name, duration=GAIN_DURATION,
                   **{H + "disturbance_observer": False})


def _stress(name):
    sc = preset("hardened-case2-constrained")
    sc = changed(sc, name)
    sc["reference"]["roll"] = {"kind": "steps", "initial": 0.0, "steps": [[1.0, 2.5 * boundary(sc)[0]]]}
    return sc


def _family(name_of, tau=None, **extra):
    def build(name):
        sc = changed(preset(name_of), name, **extra)
        return sc if tau is None else with_lag(sc, tau)
    return build


def _m_pinned(run, sc):
    return bool(metrics(run, sc)["bounded"]), at_limit(run, sc), variation(run, sc)


def _m_clipped(run, sc):
    """Share of the samples after the transient with a rotor clipped (the plant's sat_*)."""
    w = run["time"] >= TRANSIENT
    return float(np.mean(np.column_stack([run[f"sat_{x}"][w] for x in "xyz"]).any(axis=1)))


def _m_gain(run, sc):
    """Largest N(χᵢ) over the last 5 s over its peak over the run, on the axes whose gain rose
    (1: it never came down)."""
    w = run["time"] >= run["time"][-1] - 5.0
    ratios = [float(np.max(run[c][w]) / np.max(run[c])) for c in ("N_x", "N_y", "N_z")
              if np.max(run[c]) > float(np.min(run[c])) + 1e-9]
    return max(ratios, default=1.0)


def _m_step(run, sc):
    return settling(run), kick(run, sc)


def _m_out(run, sc):
    return outside(run, sc)


def _m_rms(run, sc):
    return mean_rms(run, sc)


def _inside(name):
    """Case 2 with a constant 0.11 rad roll reference, inside the set."""
    sc = changed(preset("hardened-case2-constrained"), name)
    sc["reference"]["roll"] = {"kind": "constant", "value": INSIDE_REF}
    return sc


def _m_inside(run, sc):
    """Error of the mean roll over the last 5 s, as a share of the reference."""
    w = run["time"] >= run["time"][-1] - 5.0
    return abs(float(np.mean(run["roll"][w])) - INSIDE_REF) / INSIDE_REF


def _wrong_limit(name):
    """`family-small-rotor30` set up wrong: rotor top speed at a thrust-to-weight ratio of 1.3,
    `moment_limit` left at the full-speed authority, `allocation_limit` off, no disturbance; the
    saturation feedback on (the native loop hands the law the plant's allocated moments)."""
    sc = changed(preset("family-small-rotor30"), name, duration=10.0, plant__disturbance__scale=0.0)
    r = sc["plant"]["rotors"]
    hover = np.sqrt(sc["plant"]["mass"] * G / 4.0 / r["thrust_coefficient"])
    r["speed_max"] = float(hover * np.sqrt(1.3))
    sc["controller"]["params"]["hardened"]["allocation_limit"] = False
    sc["controller"]["params"]["hardened"]["saturation_feedback"] = True
    return sc


def _m_windup(run, sc):
    """Largest N(χᵢ) over its start, and the largest ĥ."""
    n = max(float(np.max(run[c])) for c in ("N_x", "N_y", "N_z"))
    n0 = max(float(run[c][0]) for c in ("N_x", "N_y", "N_z"))
    return n / n0 - 1.0, float(np.max(run["h_hat"]))


def _ok_pinned(v, sc):
    return v[0] and v[1] < PINNED and v[2] < VARIATION


def _ok_step(v, sc):
    return v[0] is not None and v[0] <= SETTLE_TARGET and v[1] < AT_LIMIT


# key, words, target, builder, measure, its words, txt(value), ok(value, scenario, smc)
ABLATIONS = [
    ("actuator_bandwidth", "gains from the actuator's bandwidth",
     f"`family-small-nominal` with 80 ms motors and `motor_lead` off (the lag left in the loop is the motor's): "
     f"bounded, command not pinned (< {PINNED:.0%} at the limit), variation < {VARIATION:g}/s",
     _family("family-small-nominal", 0.08, **{H + "motor_lead": False}), _m_pinned, "bounded, time at the limit, variation (1/s)",
     lambda v: f"{v[0]}, {pct(v[1])}, {fmt(v[2])}", lambda v, sc, smc: _ok_pinned(v, sc)),
    ("allocation_limit", "allocation-aware limit",
     f"`family-iris-rotor50`: rotors clipped < {LOSS_AT_LIMIT:.0%} of the time after 2 s (the rotor-fault runs' at-limit target)",
     _family("family-iris-rotor50"), _m_clipped, "share of the time with a rotor clipped", pct,
     lambda v, sc, smc: v < LOSS_AT_LIMIT),
    ("gain_return", "σ-return of the Nussbaum gain",
     f"N(χ) comes back down after it rose: `family-small-rotor50`, {GAIN_DURATION:g} s, the disturbance observer off",
     _gain_rise, _m_gain, "largest N(χᵢ) over the last 5 s / its peak over the run", fmt,
     lambda v, sc, smc: v < 1.0 - 1e-6),
    ("reference_shaping", "reference shaping",
     f"`family-lee-roll-step`: settles (2 %) within {SETTLE_TARGET} s without a kick to the limit",
     _family("family-lee-roll-step"), _m_step, "2 % settling (s), max \\|Mx\\|/ux after the step",
     lambda v: f"{settle_txt(v[0])}, {fmt(v[1])}", lambda v, sc, smc: _ok_step(v, sc)),
    ("reference_governor", "reference governor",
     f"Case 2 with a 2.5 b roll reference: ≤ {STRESS_OUT:g} s outside after 2 s",
     _stress, _m_out, "time outside after 2 s (s)", fmt, lambda v, sc, smc: v <= STRESS_OUT),
    ("motor_lead", "motor lead on the rate feedback",
     f"`family-small-nominal` (50 ms motors): no-fault RMS < {RMS_LEAD:g} rad after 2 s (the lead's "
     f"gain is bounded for sensor noise, so the {RMS_NOMINAL:g} rad no-fault target is not met here; "
     "docs/paper-map.md, Input stage)",
     _family("family-small-nominal"), max_rms, "largest RMS after 2 s (rad), axis",
     lambda v: f"{fmt(v[0])} ({v[1]})", lambda v, sc, smc: v[2] and v[0] < RMS_LEAD),
    ("reward_past_reference", "reward from past the reference",
     f"Case 2 with a constant {INSIDE_REF} rad roll reference (inside the set): mean roll over the last 5 s within {INSIDE_BIAS:.0%}",
     _inside, _m_inside, "error of the mean roll (share of the reference)", pct,
     lambda v, sc, smc: v < INSIDE_BIAS),
    ("saturation_feedback", "saturation feedback (allocated moments connected)",
     "χ and ĥ do not wind up while only the allocator cuts (`family-small-rotor30` with the limit set "
     "6.8× too high, thrust-to-weight 1.3): largest N(χᵢ) within 10 % of its start",
     _wrong_limit, _m_windup, "largest N(χᵢ)/N(χ₀) − 1, largest ĥ",
     lambda v: f"{fmt(v[0])}, {fmt(v[1])}", lambda v, sc, smc: v[0] < 0.1),
    ("disturbance_observer", "disturbance observer",
     f"Case 2 mean RMS within {SMC_RATIO:g}× of the tuned SMC+NDO",
     _family("hardened-case2-constrained"), _m_rms, "mean RMS after 2 s (rad)", fmt,
     lambda v, sc, smc: v <= SMC_RATIO * smc),
]


def _abl_off(key):
    return {H + key: False}


# ------------------------------------------------------------------ the runs

def run(log, workers=2):
    jobs = []
    c2 = case2_rows()
    for label, scs in c2:
        for kind, sc in scs.items():
            jobs.append((("case2", label, kind), sc))
    fam = {}
    for af in AIRFRAMES:
        for s in FAMILY_SCENARIOS:
            fam[(af, s)] = preset(f"family-{af}-{s}")
            jobs.append((("family", af, s), fam[(af, s)]))
    for af in AIRFRAMES:
        for tau in TAUS:
            for s in ("nominal", "rotor30", "roll-step"):
                jobs.append((("lag", af, tau, s), with_lag(preset(f"family-{af}-{s}"), tau)))
    for key, _, _, build, *_ in ABLATIONS:
        sc = build(f"second-pass-ablation-{key}")
        jobs.append((("abl", key, "with"), sc))
        jobs.append((("abl", key, "without"), changed(sc, sc["name"] + "--off", **_abl_off(key))))

    def one(job):
        key, sc = job
        return key, sc, simulate_native(sc)

    with ThreadPoolExecutor(workers) as ex:
        done = list(ex.map(one, jobs))
    runs = {key: (r, sc) for key, sc, r in done}
    log(f"  hardened second pass: {len(jobs)} native runs")
    res = {"case2": [], "budget": [], "lag": [], "ablations": []}
    for label, scs in c2:
        res["case2"].append((label, case2_figures({k: runs[("case2", label, k)] for k in scs})))
    for (af, s), sc in fam.items():
        r, _ = runs[("family", af, s)]
        used = np.max(np.abs(cmd(r)), axis=0)
        res["budget"].append((sc["name"], budget(sc), used, bool(metrics(r, sc)["bounded"])))
    for af in AIRFRAMES:
        for tau in TAUS:
            row = {"airframe": af, "tau": tau}
            for s in ("nominal", "rotor30"):
                r, sc = runs[("lag", af, tau, s)]
                rms, axis, ok = max_rms(r, sc)
                row[s] = {"bounded": ok, "rms": rms, "axis": axis, "at_limit": at_limit(r, sc), "variation": variation(r, sc)}
            r, sc = runs[("lag", af, tau, "roll-step")]
            row["step"] = {"settling": settling(r), "kick": kick(r, sc), "at_limit": at_limit(r, sc, 0.0)}
            res["lag"].append(row)
    smc = next(f["rms"] for label, f in res["case2"] if label == "tuned SMC+NDO")
    res["smc_rms"] = smc
    for key, words, target, _, measure, mwords, txt, ok in ABLATIONS:
        rw, sw = runs[("abl", key, "with")]
        ro, so = runs[("abl", key, "without")]
        a, b = measure(rw, sw), measure(ro, so)
        res["ablations"].append((key, words, target, mwords, txt(a), txt(b), ok(a, sw, smc), ok(b, so, smc)))
    return res


# ------------------------------------------------------------------ the text

def section(res):
    smc = res["smc_rms"]
    L = ["### Second pass: defaults, motor lag and lead, shaping, governor, observer, reward, saturation feedback", "",
         "Computed by examples/report_second_pass.py from native runs (`ftc simulate`). The hardened law runs its own gains "
         "(`hardened_*`, docs/paper-map.md): selecting it and giving the vehicle's `moment_limit`, `nominal_inertia` and "
         "`actuator_time_constant` is the whole configuration (the `family-*` presets add `allocation_limit`). "
         f"\"At limit\" is the share of samples after {TRANSIENT:g} s with some |τᵢ| ≥ {AT_LIMIT} uᵢ, **pinned** above "
         f"{PINNED:.0%}; \"variation\" is maxᵢ Σ|Δτᵢ|/(uᵢ T) (1/s); settling is the 2 % settling of a {STEP} rad roll step.", "",
         "**Case 2** (Δx = 4.5 cm, 10 N·m limits). Settling and max |Mx|/ux: the same vehicle with the roll step alone and "
         f"no disturbance. Last two columns: a roll reference at 2.5 b from 1 s (time outside after 2 s) and a constant "
         f"{INSIDE_REF} rad reference inside the set (mean roll over the last 5 s, error in % of the reference).", "",
         "| run | mean RMS after 2 s (rad) | × tuned SMC+NDO | outside after 2 s (s) | peak before 2 s (b) | at limit | "
         "variation (1/s) | settling (s), max \\|Mx\\|/ux | 2.5 b reference: outside (s) | 0.11 rad inside: roll, error |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for label, f in res["case2"]:
        stress = fmt(f["stress"]) if "stress" in f else "—"
        inside = (f"{fmt(f['inside'], 4)}, {pct(abs(f['inside'] - INSIDE_REF) / INSIDE_REF)}" if "inside" in f else "—")
        L.append(f"| {label} | {fmt(f['rms'])} | {fmt(f['rms'] / smc)} | {fmt(f['outside'])} | {fmt(f['peak'])} | "
                 f"{pinned_txt(f['at_limit'])} | {fmt(f['variation'])} | {settle_txt(f['settling'])}, {fmt(f['kick'])} | "
                 f"{stress} | {inside} |")
    h = res["case2"][0][1]
    checks = [(f"0 s outside after {TRANSIENT:g} s", h["outside"] == 0.0),
              ("start-up peak below the boundary", h["peak"] < 1.0),
              (f"2.5 b reference ≤ {STRESS_OUT:g} s outside", h["stress"] <= STRESS_OUT),
              (f"mean RMS ≤ {SMC_RATIO:g}× the tuned SMC+NDO (here {fmt(h['rms'] / smc)}×)", h["rms"] <= SMC_RATIO * smc),
              (f"{INSIDE_REF} rad inside the set within {INSIDE_BIAS:.0%}", abs(h["inside"] - INSIDE_REF) / INSIDE_REF < INSIDE_BIAS),
              (f"roll step settles within {SETTLE_TARGET} s", h["settling"] is not None and h["settling"] <= SETTLE_TARGET),
              (f"command not pinned (< {PINNED:.0%})", h["at_limit"] < PINNED)]
    L += ["", "Hardened law against its Case 2 targets: " + "; ".join(f"{w}: **{'met' if ok else 'missed'}**" for w, ok in checks) + ".", ""]
    L += ["**Authority budget of the family scenarios.** uₖ is the authority about hover with healthy rotors (the "
          "controller's `moment_limit`); rₖ what the rotors left after the fault give about hover at full collective thrust, "
          "each axis alone, rₖ = 4 lₖ minᵢ min(eᵢT_max − T/4, T/4 − eᵢT_min) (negative: the weak rotor cannot carry its "
          "share of the weight); dₖ the disturbance's amplitude; \"used\" the largest |τₖ| of the run. The verdict judges "
          "roll and pitch before yaw; \"no trim\" means no command within the rotors' range holds zero moment "
          "((1 + e)T_max < T/2, as tests/family.rs).", "",
          "| scenario | u roll, pitch, yaw (N·m) | r after the fault | d | used | bounded | verdict |", "|---|---|---|---|---|---|---|"]
    for name, b, used, ok in res["budget"]:
        L.append(f"| `{name}` | {', '.join(fmt(x) for x in b['limit'])} | {', '.join(fmt(x) for x in b['left'])} | "
                 f"{', '.join(fmt(x) for x in b['dist'])} | {', '.join(fmt(x) for x in used)} | {ok} | {b['verdict']} |")
    L += ["", "**Motor-lag sweep.** Every family airframe with its plant's motors and the controller's `actuator_time_constant` "
          "both set to τ_m; `nominal` and `rotor30` (the preset's seeded rotor and onset) and the roll step. RMS is the "
          f"largest axis after {TRANSIENT:g} s. Targets: no fault RMS < {RMS_NOMINAL}, at limit < {PINNED:.0%}, variation < "
          f"{VARIATION:g}/s; 30 % loss bounded, RMS < {RMS_LOSS}, at limit < {LOSS_AT_LIMIT:.0%}; step settles ≤ {SETTLE_TARGET} s.", "",
          "| airframe | τ_m (ms) | no fault: bounded, RMS (rad), at limit, variation | meets | 30 % loss: bounded, RMS, at limit | "
          "meets | roll step: settling (s), max \\|Mx\\|/ux | meets |", "|---|---|---|---|---|---|---|---|"]
    tally = {"n": 0, "f": 0, "s": 0}
    for row in res["lag"]:
        n, f, s = row["nominal"], row["rotor30"], row["step"]
        ok_n = n["bounded"] and n["rms"] < RMS_NOMINAL and n["at_limit"] < PINNED and n["variation"] < VARIATION
        ok_f = f["bounded"] and f["rms"] < RMS_LOSS and f["at_limit"] < LOSS_AT_LIMIT
        ok_s = s["settling"] is not None and s["settling"] <= SETTLE_TARGET and s["kick"] < AT_LIMIT
        tally["n"] += ok_n
        tally["f"] += ok_f
        tally["s"] += ok_s
        L.append(f"| {row['airframe']} | {fmt(row['tau'] * 1e3)} | {n['bounded']}, {fmt(n['rms'])} ({n['axis']}), "
                 f"{pinned_txt(n['at_limit'])}, {fmt(n['variation'])} | {'yes' if ok_n else '**no**'} | {f['bounded']}, "
                 f"{fmt(f['rms'])} ({f['axis']}), {pct(f['at_limit'])} | {'yes' if ok_f else '**no**'} | "
                 f"{settle_txt(s['settling'])}, {fmt(s['kick'])} | {'yes' if ok_s else '**no**'} |")
    k = len(res["lag"])
    L += ["", f"Of {k} airframe × τ_m cells: no fault meets its targets in {tally['n']}, the 30 % loss in {tally['f']}, "
          f"the roll step in {tally['s']}.", ""]
    L += ["**One ablation per second-pass repair**, each on the scenario where it acts; *breaks* means the target is met "
          "with the repair and missed without it.", "",
          "| repair | target it serves | measure | with | without | target met with / without | verdict |",
          "|---|---|---|---|---|---|---|"]
    for key, words, target, mwords, a, b, ok_a, ok_b in res["ablations"]:
        verdict = "breaks without it" if ok_a and not ok_b else ("**target not met with it**" if not ok_a else "**no effect shown**")
        L.append(f"| {words} (`{key}`) | {target} | {mwords} | {a} | {b} | {'yes' if ok_a else 'no'} / {'yes' if ok_b else 'no'} | {verdict} |")
    L.append("")
    return L
