#!/usr/bin/env python3
"""The fair controller benchmark, docs/controllers.md: every controller tuned by
examples/tune_auto.py with the same budget on each family airframe, then judged with the
paper's and hand-tuned gains on a held-out Sobol fault campaign (another seed, wider ranges).

    python examples/controllers_report.py [--trials N] [--points N] [--airframes a,b]
    python examples/controllers_report.py --check

Tuning studies are kept in target/controllers/ (resumed, so a regeneration reuses them).
The held-out campaign files are written to examples/campaigns/heldout-<airframe>.json (for
replaying a run), the failure maps to docs/fig/controllers-<airframe>.png.

--check is the cheap CI form: it runs the whole pipeline at a reduced budget (one airframe,
trial 0 and six CMA-ES trials per controller, 24 points) twice and fails unless both give the same text, then
checks the checked-in docs/controllers.md against itself: every table row's interval is the
Wilson interval of its counts, every verdict is the one computed from its table, and every
held-out campaign file it names exists and has the size the table states.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import tempfile
import time
from pathlib import Path

import tune_auto

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

DOC = ROOT / "docs" / "controllers.md"
FIG = ROOT / "docs" / "fig"
CAMPAIGNS = ROOT / "examples" / "campaigns"
STUDIES = ROOT / "target" / "controllers"
HELDOUT_SEED = 90210
TUNE_SEED = 0
DEFAULT_TRIALS = 17
DEFAULT_POINTS = 256
# Stuck rotor 3 from a time in [2, 18) s: in the 10 s horizon for half of the points.
STUCK_TIMES = [2.0, 18.0]
Z95 = 1.959963984540054
# The reduced run of --check: one airframe, trial 0 and six trials of the first CMA-ES
# generation, 24 points (five controllers and nine variants fit the runs four and seven took).
CHECK_TRIALS = 7
CHECK_POINTS = 24


def wilson(k: int, n: int) -> tuple[float, float]:
    """95 % Wilson score interval of k failures in n trials (Wilson 1927)."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + Z95 * Z95 / n
    c = (p + Z95 * Z95 / (2 * n)) / d
    h = Z95 * math.sqrt(p * (1 - p) / n + Z95 * Z95 / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def variants(airframe: str, tuned: dict) -> list[tuple[str, dict]]:
    """(label, controller) of every judged variant: tuned, then the comparison presets."""
    out = []
    for name, ctl in tune_auto.CONTROLLERS.items():
        out.append((f"{name} tuned", tuned[name]))
        for p in ctl.presets:
            out.append((f"{name} {p}", tune_auto.preset_controller(ctl, airframe, p)))
    return out


def heldout_spec(airframe: str, labelled: list[tuple[str, dict]], points: int) -> dict:
    """The held-out campaign: wider than training, another seed, faults at any time."""
    import quad_ftc

    sc = quad_ftc.scenario(f"family-{airframe}-nominal")
    tau = sc["plant"]["rotors"]["time_constant"]
    dx = quad_ftc.scenario(f"family-{airframe}-com-shift")["plant"]["com_offset"][0]
    return {
        "name": f"heldout-{airframe}",
        "description": f"held-out fault campaign on {airframe} (examples/controllers_report.py):"
                       " rotor 1 loses 0-60 % at any time, rotor 3 sticks (half the points),"
                       " CoM shift ±2× the training's, disturbance scale 0-2, motor time "
                       "constant ±50 %",
        "base": f"family-{airframe}-nominal",
        "factors": [
            {"path": "controller", "name": "controller", "values": [c for _, c in labelled],
             "labels": [n for n, _ in labelled]},
            {"path": "plant.rotors.effectiveness[0]", "name": "effectiveness",
             "range": [0.4, 1.0]},
            {"path": "plant.rotors.effectiveness_time[0]", "name": "fault_time",
             "range": [0.0, sc["duration"]]},
            {"path": "plant.rotors.stuck_time", "name": "stuck_time", "range": STUCK_TIMES},
            {"path": "plant.com_offset[0]", "name": "com_offset_x", "range": [-2 * dx, 2 * dx]},
            {"path": "plant.com_offset_time", "name": "com_time", "range": [0.0, sc["duration"]]},
            {"path": "plant.disturbance.scale", "name": "disturbance_scale", "range": [0.0, 2.0]},
            {"path": "plant.rotors.time_constant", "name": "motor_time_constant",
             "range": [0.5 * tau, 1.5 * tau]},
        ],
        "set": {"plant.rotors.stuck_rotor": 3},
        "design": {"type": "sobol", "runs": points},
        "seed": HELDOUT_SEED,
        "metrics": tune_auto.METRICS,
        "envelope": tune_auto.ENVELOPE,
        "part_size": 4096,
    }


# Rotor sign pattern of the allocation (ftc-core rotor.rs): Mx = ly Σ sx T, My = lx Σ sy T,
# Mz = c Σ sz T.
SX, SY, SZ = [-1, 1, 1, -1], [1, -1, 1, -1], [1, 1, -1, -1]


def feasible(plant: dict, row: dict, duration: float) -> bool:
    """The authority budget: rotor thrusts within each rotor's remaining range exist that
    give the demanded moments for every sign of the demand (disturbance peak × scale per
    axis, plus m g |Δx| about pitch), at a collective thrust within ±20 % of the weight; a
    stuck rotor (rotor 3, if it sticks in the horizon) holds its hover thrust."""
    import numpy as np

    r = plant["rotors"]
    m, g = plant["mass"], 9.81
    lx, ly = r["arm_length"] * math.cos(r["arm_angle"]), r["arm_length"] * math.sin(r["arm_angle"])
    c = r["drag_coefficient"] / r["thrust_coefficient"]
    t_lo = r["thrust_coefficient"] * r["speed_min"] ** 2
    t_hi = r["thrust_coefficient"] * r["speed_max"] ** 2
    e = np.array([row["effectiveness"], 1.0, 1.0, 1.0])
    amp = np.array(plant["disturbance"]["amplitude"]) * row["disturbance_scale"]
    demand = np.abs(amp) + np.array([0.0, m * g * abs(row["com_offset_x"]), 0.0])
    stuck = row["stuck_time"] < duration
    A = np.array([[1, 1, 1, 1], [ly * s for s in SX], [lx * s for s in SY], [c * s for s in SZ]],
                 dtype=float)
    lo, hi = e * t_lo, e * t_hi
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                mom = demand * np.array([sx, sy, sz])
                if stuck:
                    free = [0, 1, 3]
                    th = np.empty(4)
                    th[2] = m * g / 4
                    rhs = mom - A[1:, 2] * th[2]
                    th[free] = np.linalg.solve(A[1:, free], rhs)
                    if not (np.all(th >= lo - 1e-12) and np.all(th <= hi + 1e-12)
                            and 0.8 * m * g <= th.sum() <= 1.2 * m * g):
                        return False
                else:
                    ok = False
                    for t in np.linspace(0.8, 1.2, 41) * m * g:
                        th = np.linalg.solve(A, np.concatenate([[t], mom]))
                        if np.all(th >= lo - 1e-12) and np.all(th <= hi + 1e-12):
                            ok = True
                            break
                    if not ok:
                        return False
    return True


def quantile(xs, q):
    if not xs:
        return float("nan")
    xs = sorted(xs)
    k = (len(xs) - 1) * q
    f = math.floor(k)
    return xs[f] + (xs[min(f + 1, len(xs) - 1)] - xs[f]) * (k - f)


def summarise(rows: list[dict], labels: list[str]) -> list[dict]:
    """Per variant: feasible points, failures among them, the interval and quantiles."""
    out = []
    for lab in labels:
        rs = [r for r in rows if r["controller"] == lab and r["feasible"]]
        ok = [r for r in rs if not r["failed"]]
        k, n = sum(r["failed"] for r in rs), len(rs)
        lo, hi = wilson(k, n)
        mx = lambda r, m: max(r[f"{m}_{a}"] for a in "xyz")  # noqa: E731
        out.append({
            "label": lab, "n": n, "k": k, "p": k / n if n else float("nan"), "lo": lo, "hi": hi,
            "rms50": quantile([mx(r, "rms_error") for r in ok], 0.5),
            "rms90": quantile([mx(r, "rms_error") for r in ok], 0.9),
            "limit": quantile([mx(r, "time_at_limit") for r in ok], 0.5),
            "variation": quantile([mx(r, "command_variation") for r in ok], 0.5),
            "settling": quantile([r["settling_time_x"] for r in ok], 0.5),
        })
    return out


def verdict(airframe: str, table: list[dict]) -> str:
    """Which controller to fly, in plain words, from the table alone: the lowest P(fail)
    over the feasible points, the lowest median RMS among equal P(fail); then whether its
    interval lies below the others' or which ones it cannot be told from."""
    ranked = sorted(table, key=lambda r: (r["p"], r["rms50"], r["label"]))
    best = ranked[0]
    ties = [r["label"] for r in ranked[1:] if r["lo"] <= best["hi"]]
    head = (f"**{airframe}: fly {best['label']}.** P(fail) {best['p']:.3f} "
            f"[{best['lo']:.3f}, {best['hi']:.3f}], median RMS {best['rms50']:.4g} rad")
    if not ties:
        return head + "; its interval lies below every other."
    return (head + f"; by failures it cannot be told from {', '.join(ties)} (their intervals "
            f"overlap), {len(table) - 1 - len(ties)} others are worse.")


def fmt(x, spec=".4g"):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def failure_map(airframe: str, rows: list[dict], labels: list[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(labels)
    cols = 4
    fig, axs = plt.subplots((n + cols - 1) // cols, cols, figsize=(3.2 * cols, 2.8 * ((n + cols - 1) // cols)),
                            sharex=True, sharey=True, squeeze=False)
    for ax, lab in zip(axs.flat, labels):
        rs = [r for r in rows if r["controller"] == lab]
        for sel, colour, mk, name in (
                (lambda r: not r["feasible"], "0.75", ".", "infeasible"),
                (lambda r: r["feasible"] and not r["failed"], "tab:green", ".", "held"),
                (lambda r: r["feasible"] and r["failed"], "tab:red", "x", "failed")):
            pts = [r for r in rs if sel(r)]
            ax.scatter([1 - r["effectiveness"] for r in pts],
                       [r["disturbance_scale"] for r in pts], s=9, c=colour, marker=mk,
                       label=name, linewidths=0.8)
        ax.set_title(lab, fontsize=8)
    for ax in axs.flat[n:]:
        ax.axis("off")
    for ax in axs[-1]:
        ax.set_xlabel("rotor 1 loss", fontsize=8)
    for ax in axs[:, 0]:
        ax.set_ylabel("disturbance scale", fontsize=8)
    axs.flat[0].legend(fontsize=6, loc="upper left")
    fig.suptitle(f"{airframe}: held-out failures (x) by rotor loss and disturbance", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=80, metadata={"Software": None})
    plt.close(fig)


def generate(airframes, trials: int, points: int, studies: Path, campaigns: Path, fig: Path,
             log=sys.stderr, threads=None) -> str:
    import quad_ftc

    L = ["# Which controller to fly: a fair fault benchmark", "",
         "Generated by `python examples/controllers_report.py` "
         f"(`--trials {trials} --points {points}`; check with `--check`). Do not edit.", ""]
    L += tuner_text() + method_text(trials, points)
    verdicts, hardened_best = [], []
    for a in airframes:
        tuned = {}
        tune_rows = []
        for name in tune_auto.CONTROLLERS:
            out = studies / f"{a}-{name}"
            t0 = time.perf_counter()
            s = tune_auto.main(["--airframe", a, "--controller", name, "--trials", str(trials),
                                "--seed", str(TUNE_SEED), "--out", str(out), "--resume",
                                "--quiet"] + ([] if threads is None else ["--threads", str(threads)]))
            print(f"controllers: tuned {a}/{name} in {time.perf_counter() - t0:.1f} s "
                  f"(best {s['best_score']:.4g}, default {s['default_score']:.4g})", file=log)
            tuned[name] = json.loads((out / "tuned-scenario.json").read_text())["controller"]
            tune_rows.append(s)
        labelled = variants(a, tuned)
        labels = [n for n, _ in labelled]
        spec = heldout_spec(a, labelled, points)
        spec_path = campaigns / f"heldout-{a}.json"
        spec_path.write_text(json.dumps(spec, indent=2) + "\n")
        t0 = time.perf_counter()
        table = quad_ftc.campaign(json.dumps(spec), threads=threads)
        print(f"controllers: held-out {a}: {table.num_rows} runs in "
              f"{time.perf_counter() - t0:.1f} s", file=log)
        sc = quad_ftc.scenario(spec["base"])
        rows = table.to_pylist()
        feas = {}
        for r in rows:
            key = r["id"] % points
            if key not in feas:
                feas[key] = feasible(sc["plant"], r, sc["duration"])
            r["feasible"] = feas[key]
        summ = summarise(rows, labels)
        failure_map(a, rows, labels, fig / f"controllers-{a}.png")
        L += airframe_text(a, tune_rows, summ, rows, spec_path, points, sum(feas.values()))
        v = verdict(a, summ)
        L += ["### Verdict", "", v, ""]
        verdicts.append(v)
        h = next(r for r in summ if r["label"] == "ftc_hardened tuned")
        low = min(r["p"] for r in summ)
        others = [r for r in summ if r["label"] != h["label"]]
        hb = min(others, key=lambda r: (r["p"], r["rms50"], r["label"]))
        hardened_best.append((a, h["p"] <= low, h, hb))
    L += ["## Summary", ""] + [f"- {v}" for v in verdicts] + [""]
    wins = [a for a, won, _, _ in hardened_best if won]
    where = "; ".join(f"{a}: {h['p']:.3f} [{h['lo']:.3f}, {h['hi']:.3f}] against {b['label']}'s "
                      f"{b['p']:.3f} [{b['lo']:.3f}, {b['hi']:.3f}]"
                      for a, won, h, b in hardened_best if not won)
    clear = [a for a, won, h, b in hardened_best if won and h["hi"] < b["lo"]]
    L += [f"The tuned hardened FTC has the lowest P(fail) (ties included) on {len(wins)} of "
          f"{len(airframes)} airframes ({', '.join(wins) or 'none'}); its interval lies below "
          f"every other on {len(clear)} ({', '.join(clear) or 'none'})."
          + (f" Where it is not the lowest: {where}." if where else ""), ""]
    return "\n".join(L)


def tuner_text() -> list[str]:
    rows = []
    for name, ctl in tune_auto.CONTROLLERS.items():
        space = "; ".join(f"{p.name} [{p.lo:g}, {p.hi:g}]{' log' if p.log else ''} at "
                          + ", ".join(f"`{q}`" for q in p.paths) for p in ctl.space)
        rows.append(f"| {name} | {ctl.base} | {space} | {ctl.fmu} |")
    return [
        "## The tuner", "",
        "```",
        "python examples/tune_auto.py --airframe iris --controller ftc_hardened --trials 17 \\",
        "    --out tuned/iris-ftc_hardened [--seed 0] [--resume] [--threads N] \\",
        "    [--dask-workers N | --scheduler ADDRESS]",
        "```", "",
        "- **Optimiser: Optuna's `CmaEsSampler`** (Optuna with the `cmaes` package, pinned in "
        "requirements.txt). CMA-ES suits a handful of continuous gains on log scales with a "
        "noisy-looking, non-smooth score (failures are steps); Optuna adds what a hand-written "
        "loop lacks: RDB storage (SQLite, `OUT/study.db`) that records every trial for resume "
        "and inspection, and the optimisation-history plot. The `cmaes`/`argmin` crates would "
        "keep the loop in Rust but bring no storage or resume; the runner is already native, so "
        "Python costs nothing measurable per trial (a trial is 11 runs of up to 10 s).",
        "- **Evaluation:** a trial's score is a small training campaign (the `ftc campaign` "
        "files in `OUT/training/`) run by the campaign runner: natively on rayon "
        "(`quad_ftc.campaign`), or as shards on a Dask cluster (`--dask-workers N` starts a "
        "LocalCluster, `--scheduler` joins one). One CMA-ES generation (population 4 + ⌊3 ln n⌋) "
        "is one campaign, so all its runs are parallel. Rows depend only on the spec and the run "
        "id, so both paths give the same scores, bit for bit, and the same trials. Optuna's own "
        "Dask integration (`optuna_integration.DaskStorage`) runs whole trials in parallel "
        "workers instead; their order then depends on timing, so the same seed would not give "
        "the same result: it is not used.",
        "- **Same seed, same result; resume.** Each trial's sampler is seeded from (seed, trial "
        "number) and CMA-ES's state is restored from the storage; generations are fixed blocks of "
        "trial numbers. A killed run continues with `--resume`: trials asked but never told are "
        "evaluated first, by their stored points, so the study ends with the trials of an "
        "uninterrupted run (tests/python/test_tune_auto.py kills one mid-generation).",
        "- **Outputs** in OUT: `tuned-scenario.json` (the controller as a scenario fragment), "
        "`fmu-start-values.json` (every FMU parameter of the controller, from the parameter "
        "registry, to paste), `tuned.ssv` (the same as SSP parameter values), `training/*.json` "
        "(the training cases with the default and the tuned controller: `ftc campaign "
        "OUT/training/rotor30.json --out runs`), `report.md` and `history.png`.",
        "- **Adding a controller** is one entry of `CONTROLLERS` in examples/tune_auto.py: its "
        "base (the controller object on an airframe), the parameter space as scenario JSON paths "
        "with ranges (log scale for gains), its FMU and its comparison presets.", "",
        "| controller | base | parameter space (range, scale, scenario paths) | FMU |",
        "|---|---|---|---|", *rows, ""]


def method_text(trials: int, points: int) -> list[str]:
    w = tune_auto.WEIGHTS
    return [
        "## Method", "",
        f"- **Tuning.** Each controller is tuned by `examples/tune_auto.py` with the same budget, "
        f"{trials} trials (trial 0 = the controller's own gains, then CMA-ES generations), "
        f"seed {TUNE_SEED}, on each airframe's training campaign: the family presets "
        "`nominal` (disturbance at 10 % of the hover authority), `rotor30` and `rotor50` "
        f"(rotors {', '.join(str(r + 1) for r in tune_auto.ROTORS)}, each at 2 Sobol onset "
        "times in [3, 7) s), `com-shift`, `roll-step`.",
        f"- **Score** (lower is better), per run: RMS after the transient over its target "
        f"({', '.join(f'{k} {v:g} rad' for k, v in tune_auto.RMS_TARGET.items())}) × {w['rms']:g}"
        f"; roll-step 2 % settling over {tune_auto.SETTLING_TARGET:g} s × {w['settling']:g}; "
        f"the largest per-axis time-at-limit fraction over {tune_auto.LIMIT_TARGET:g} × "
        f"{w['limit']:g}; the largest normalised command variation Σ|Δτ|/(limit·T) (1/s) × "
        f"{w['variation']:g}. A failed run scores {tune_auto.FAIL_PENALTY:g} × (1 + the "
        "fraction of the horizon it did not fly). Runs are averaged per case, cases averaged.",
        f"- **Failure** (training and held-out): |γᵢ − γcᵢ| ≥ {tune_auto.FAIL_ANGLE:g} rad or "
        f"|ωᵢ| ≥ {tune_auto.FAIL_RATE:g} rad/s at any sample — the run is stopped there. "
        "0.35 rad (20°) is about three times the largest commanded attitude: a vehicle that far "
        "off its command has lost the task.",
        "- **Held-out campaign** (seed "
        f"{HELDOUT_SEED}, {points} Sobol points per controller, the same points for all): "
        "rotor 1 loses 0–60 % at any time in the 10 s run; rotor 3 sticks at a time in "
        f"[{STUCK_TIMES[0]:g}, {STUCK_TIMES[1]:g}) s (inside the run for about half the points); "
        "CoM shift Δx within ±2× the training's, at any time; disturbance scale 0–2; motor time "
        "constant ±50 %. Base: the airframe's `family-<airframe>-nominal` (the paper's reference "
        "profile).",
        "- **Feasibility** by the authority budget: a point is feasible if rotor thrusts within "
        "each rotor's remaining range (rotor 1 × its effectiveness; a stuck rotor 3 holds its "
        "hover thrust) give the demanded moments for every sign of the demand — disturbance "
        "peak × scale per axis plus m g |Δx| about pitch — at a collective thrust within ±20 % "
        "of the weight. P(fail) is over the feasible points, with a 95 % Wilson interval.",
        "- Columns: RMS = the largest per-axis RMS after the transient (median and 90 % "
        "quantile), limit = median largest per-axis time-at-limit fraction, variation = median "
        "largest normalised command variation (1/s), settling = median 2 % settling of roll "
        "after the 8 s step (s; 2 s = not settled), all over the feasible runs that held.",
        "- Compared with the tuned controllers: the paper's gains (`ftc paper`, `smc_ndo paper`; "
        "SMC+NDO with the airframe's inertia as its model), the hand-tuned presets "
        "(`ftc tuned-preset`, `smc_ndo tuned-preset`: `FtcParams::tuned`, `SmcNdoParams::tuned`), "
        "the hardened law's own airframe defaults (`ftc_hardened hardened-preset`, the "
        "family presets' controller) and the PX4-style PID's defaults (`pid default`: "
        "`PidParams::from_bandwidth` at 40 rad/s — K_att 10, K_p 40, K_i 400, K_d 0.1, "
        "f_d 30 Hz, f_I 0.6 — with the airframe's inertia and hover authority as J* and "
        "output limit; the PID has no paper gains).", ""]


def airframe_text(a, tune_rows, summ, rows, spec_path, points, n_feasible) -> list[str]:
    # Named as the full generation writes it (--check's reduced runs write to a temporary
    # directory, and their text must not depend on its name).
    rel = f"{CAMPAIGNS.relative_to(ROOT)}/{spec_path.name}"
    L = [f"## {a}", "",
         "| controller | trials | training score, own gains | tuned | tuned parameters |",
         "|---|---|---|---|---|"]
    for s in tune_rows:
        ps = ", ".join(f"{k} {v:.4g}" for k, v in s["params"].items())
        L.append(f"| {s['controller']} | {s['trials']} | {s['default_score']:.4g} | "
                 f"{s['best_score']:.4g} | {ps} |")
    L += ["", f"Held-out: `{rel}`, {points} points per controller, "
          f"{n_feasible} feasible.", "",
          "| controller | feasible | failed | P(fail) | 95 % interval | RMS median | RMS 90 % "
          "| limit | variation | settling |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in summ:
        L.append(f"| {r['label']} | {r['n']} | {r['k']} | {fmt(r['p'], '.3f')} | "
                 f"[{r['lo']:.3f}, {r['hi']:.3f}] | {fmt(r['rms50'])} | {fmt(r['rms90'])} | "
                 f"{fmt(r['limit'], '.3f')} | {fmt(r['variation'])} | {fmt(r['settling'], '.3g')} |")
    worst = sorted([r for r in rows if r["feasible"]],
                   key=lambda r: (not r["failed"], r["failure_time"] or 0.0,
                                  -max(r[f"max_error_overall_{x}"] for x in "xyz"), r["id"]))[:5]
    L += ["", f"![failure map](fig/controllers-{a}.png)", "",
          "Worst feasible runs (failed first, earliest failure; then the largest peak error). "
          f"Replay: `ftc campaign {rel} --show ID > run.json && ftc simulate run.json "
          "--out run.csv`.", "",
          "| id | controller | loss | fault time | stuck at | Δx (m) | dist. scale | τ_m (s) "
          "| failed at (s) | max error (rad) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in worst:
        L.append(f"| {r['id']} | {r['controller']} | {1 - r['effectiveness']:.2f} | "
                 f"{r['fault_time']:.2f} | {r['stuck_time']:.2f} | {r['com_offset_x']:.4f} | "
                 f"{r['disturbance_scale']:.2f} | {r['motor_time_constant']:.4f} | "
                 f"{fmt(r['failure_time'], '.3f')} | "
                 f"{max(r[f'max_error_overall_{x}'] for x in 'xyz'):.3g} |")
    L.append("")
    return L


TABLE_ROW = re.compile(r"^\| (\S+ \S+) \| (\d+) \| (\d+) \| ([\d.–]+) \| \[([\d.]+), ([\d.]+)\] "
                       r"\| ([^|]+) \|")


def check_doc(text: str) -> list[str]:
    """Problems of a checked-in report: intervals not the Wilson interval of their counts,
    verdicts other than the ones computed from their tables, missing campaign files."""
    problems = []
    sections = re.split(r"^## ", text, flags=re.M)[1:]
    airframes = [s for s in sections if s.split("\n", 1)[0] in tune_auto.AIRFRAMES]
    if not airframes:
        problems.append("no airframe section")
    for s in airframes:
        a = s.split("\n", 1)[0]
        table = []
        for line in s.splitlines():
            m = TABLE_ROW.match(line)
            if not m:
                continue
            n, k = int(m.group(2)), int(m.group(3))
            lo, hi = wilson(k, n)
            if (f"{lo:.3f}", f"{hi:.3f}") != (m.group(5), m.group(6)):
                problems.append(f"{a} {m.group(1)}: interval [{m.group(5)}, {m.group(6)}] is not "
                                f"the Wilson interval of {k}/{n} [{lo:.3f}, {hi:.3f}]")
            rms = m.group(7).strip()
            table.append({"label": m.group(1), "n": n, "k": k,
                          "p": k / n if n else float("nan"), "lo": lo, "hi": hi,
                          "rms50": float("nan") if rms == "–" else float(rms)})
        if len(table) < len(tune_auto.CONTROLLERS):
            problems.append(f"{a}: {len(table)} held-out rows")
            continue
        want = verdict(a, [{**r, "p": round(r["p"], 12)} for r in table])
        got = re.search(r"### Verdict\n\n(.*)\n", s)
        if got is None or got.group(1) != want:
            problems.append(f"{a}: the verdict is not the one its table gives:\n  {want}")
        camp = re.search(r"Held-out: `([^`]+)`, (\d+) points", s)
        if camp is None or not (ROOT / camp.group(1)).exists():
            problems.append(f"{a}: held-out campaign file missing")
        else:
            import quad_ftc

            n_runs = quad_ftc.campaign_size(str(ROOT / camp.group(1)))
            if n_runs != int(camp.group(2)) * len(table):
                problems.append(f"{a}: {camp.group(1)} has {n_runs} runs, the table "
                                f"{int(camp.group(2)) * len(table)}")
    return problems


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=DEFAULT_TRIALS)
    ap.add_argument("--points", type=int, default=DEFAULT_POINTS)
    ap.add_argument("--airframes", default=",".join(tune_auto.AIRFRAMES))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--check", action="store_true", help="reduced run twice + the doc's checks")
    args = ap.parse_args(argv)
    airframes = args.airframes.split(",")
    bad = [a for a in airframes if a not in tune_auto.AIRFRAMES]
    if bad:
        ap.error(f"--airframes: unknown {bad}; allowed {', '.join(tune_auto.AIRFRAMES)}")
    if args.trials < 1 or args.points < 1:
        ap.error("--trials and --points: allowed 1 or more")
    if args.check:
        t0 = time.perf_counter()
        texts = []
        for _ in range(2):
            with tempfile.TemporaryDirectory() as d:
                d = Path(d)
                for sub in ("studies", "campaigns", "fig"):
                    (d / sub).mkdir()
                texts.append(generate(["crazyflie"], CHECK_TRIALS, CHECK_POINTS, d / "studies",
                                      d / "campaigns", d / "fig", threads=args.threads))
        problems = [] if texts[0] == texts[1] else ["two reduced runs gave different text"]
        problems += [f"reduced run: {p}" for p in check_doc(texts[0])
                     if "campaign file missing" not in p and "runs, the table" not in p]
        problems += [f"{DOC.relative_to(ROOT)}: {p}" for p in check_doc(DOC.read_text())]
        for p in problems:
            print(f"controllers --check: {p}", file=sys.stderr)
        print(f"controllers --check: {'FAILED' if problems else 'ok'} "
              f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
        return 1 if problems else 0
    STUDIES.mkdir(parents=True, exist_ok=True)
    FIG.mkdir(exist_ok=True)
    text = generate(airframes, args.trials, args.points, STUDIES, CAMPAIGNS, FIG,
                    threads=args.threads)
    DOC.write_text(text)
    print(f"controllers: wrote {DOC.relative_to(ROOT)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
