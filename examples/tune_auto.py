#!/usr/bin/env python3
"""Auto-tune a controller for an airframe: CMA-ES (Optuna's CmaEsSampler) over a small
training campaign that the campaign runner evaluates (rayon natively, or shards on Dask).

    python examples/tune_auto.py --airframe my-quad.json --controller ftc_hardened \\
        --trials 60 --out tuned/my-quad-ftc_hardened [--seed 0] [--resume] [--threads N]
        [--dask-workers N | --scheduler ADDRESS] [--quiet]

--airframe is an airframe file (examples/airframes/*.json, or one's own; `ftc airframe check
FILE` checks it) or the name of a family airframe (crazyflie, small, iris, lee). The training
cases are the family recipe applied to that airframe (quad_ftc.airframe_presets).

Controllers and their parameter spaces are the table CONTROLLERS (scenario JSON paths,
ranges, log scale); the training cases are CASES, the score's weights WEIGHTS (all described
in docs/controllers.md). The study lives in OUT/study.db (Optuna RDB storage, SQLite): a
killed run continues with --resume and ends with the same trials as an uninterrupted one.

Outputs in OUT: tuned-scenario.json (the tuned controller as a scenario fragment),
fmu-start-values.json (FMU start values to paste) and tuned.ssv (SSP parameter values),
training/*.json (the training campaign with the default and the tuned controller, for
`ftc campaign`), report.md and history.png (the optimisation history).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import math
import sys
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from xml.sax.saxutils import quoteattr

AIRFRAMES = ["crazyflie", "small", "iris", "lee"]

# Failure in training: the user's criterion (docs/controllers.md): |γ − γc| ≥ 0.35 rad or
# |ω| ≥ 50 rad/s at any sample; the campaign runner stops such a run there.
FAIL_ANGLE = 0.35
FAIL_RATE = 50.0
ENVELOPE = {"max_angle_error": FAIL_ANGLE, "max_rate": FAIL_RATE, "stop_early": True}
METRICS = ["rms_error", "max_error_overall", "time_at_limit", "command_variation",
           "settling_time"]


@dataclass(frozen=True)
class Param:
    """A tuned quantity: one value written at every scenario JSON path of `paths`."""
    name: str
    paths: tuple[str, ...]
    lo: float
    hi: float
    log: bool = True


@dataclass(frozen=True)
class Controller:
    """A tunable controller: its base (the controller object for an airframe, from the
    family preset), its parameter space, and the presets it is compared with."""
    name: str
    base: str  # "hardened": the family preset's controller; "ftc"/"smc_ndo"/"pid": defaults
    space: tuple[Param, ...]
    fmu: str
    presets: dict = field(default_factory=dict)


def axes(p: str) -> tuple[str, ...]:
    return tuple(f"{p}[{i}]" for i in range(3))


def roll_pitch(p: str) -> tuple[str, ...]:
    return (f"{p}[0]", f"{p}[1]")


# Paths are relative to the scenario; `controller.params.k1[0]` is the roll gain k₁.
CONTROLLERS = {
    "ftc": Controller(
        "ftc", "ftc",
        (Param("k1", axes("controller.params.k1"), 0.1, 30.0),
         Param("ka", ("controller.params.ka",), 0.1, 100.0),
         Param("kn", ("controller.params.kn",), 0.05, 50.0),
         Param("ell_gamma", ("controller.params.ell_gamma",), 0.01, 10.0)),
        "FtcController",
        {"paper": {}, "tuned-preset": {"k1": [4.0] * 3, "ka": 12.0, "kn": 0.8}}),
    "ftc_hardened": Controller(
        "ftc_hardened", "hardened",
        # The hardened law reads its gains from `hardened` (FtcParams::effective).
        (Param("attitude_gain", axes("controller.params.hardened.attitude_gain"), 1.0, 60.0),
         Param("rate_gain", axes("controller.params.hardened.rate_gain"), 1.0, 500.0),
         Param("adaptation_gain", ("controller.params.hardened.adaptation_gain",), 0.5, 200.0),
         Param("discount", ("controller.params.hardened.discount",), 0.1, 0.95, log=False)),
        "FtcController",
        {"hardened-preset": {}}),
    "smc_ndo": Controller(
        "smc_ndo", "smc_ndo",
        (Param("surface_slope", axes("controller.params.surface_slope"), 0.3, 60.0),
         Param("reaching_gain", axes("controller.params.reaching_gain"), 0.1, 200.0),
         Param("switching_gain", axes("controller.params.switching_gain"), 0.01, 20.0),
         Param("observer_gain", ("controller.params.observer_gain",), 1.0, 1000.0),
         Param("boundary_layer", ("controller.params.boundary_layer",), 0.001, 1.0)),
        "SmcNdoController",
        {"paper": {}, "tuned-preset": {"surface_slope": [8.0] * 3, "reaching_gain": [24.0] * 3,
                                       "observer_gain": 200.0}}),
    # The PX4-style cascade: attitude P (P1), rate PID (P4, P5) with the derivative's
    # low-pass (P3) and the integrator's limit; ranges span a decade or more around the
    # defaults (PidParams::from_bandwidth at 40 rad/s: K_att 10, K_p 40, K_i 400, K_d 0.1,
    # f_d 30 Hz, f_I 0.6). The rate limit and the output limit are the airframe's, not tuned.
    "pid": Controller(
        "pid", "pid",
        (Param("attitude_gain", axes("controller.params.attitude_gain"), 1.0, 60.0),
         Param("rate_p", axes("controller.params.rate_p"), 5.0, 500.0),
         Param("rate_i", axes("controller.params.rate_i"), 1.0, 10000.0),
         Param("rate_d", axes("controller.params.rate_d"), 0.005, 1.0),
         Param("derivative_cutoff", ("controller.params.derivative_cutoff",), 5.0, 200.0),
         Param("integrator_limit", ("controller.params.integrator_limit",), 0.1, 1.0,
               log=False)),
        "PidController",
        # `PidParams::from_bandwidth` at 40 rad/s with the airframe's inertia and limits: the
        # PX4-derived hand preset (the base itself).
        {"default": {}}),
}

# The training cases (family presets of the airframe), each a campaign over the
# controllers of one CMA-ES generation. Rotor losses: two rotors of opposite spin, each at
# two Sobol-drawn onset times in [3, 7) s (after the transient, before the 8 s switch).
CASES = ["nominal", "rotor30", "rotor50", "com-shift", "roll-step"]
ROTOR_TIMES = [3.0, 7.0]
ROTORS = [0, 1]

# Score of a run (lower is better), summed over these terms, averaged per case, then over
# the cases: RMS after the transient over its target, 2 % settling of the roll step over
# 0.5 s, the largest per-axis time-at-limit fraction over 5 %, and the largest normalised
# command variation (full-range swings per second) times 0.02. A failed run scores
# FAIL_PENALTY plus FAIL_PENALTY times the fraction of the horizon it did not fly.
RMS_TARGET = {"nominal": 0.01, "rotor30": 0.02, "rotor50": 0.04, "com-shift": 0.02}
WEIGHTS = {"rms": 1.0, "settling": 1.0, "limit": 1.0, "variation": 0.02}
SETTLING_TARGET = 0.5
LIMIT_TARGET = 0.05
FAIL_PENALTY = 100.0


def set_path(obj, path: str, value) -> None:
    """Set `a.b[2].c` in a JSON object."""
    parts = []
    for part in path.split("."):
        while "[" in part:
            head, rest = part.split("[", 1)
            if head:
                parts.append(head)
            idx, part = rest.split("]", 1)
            parts.append(int(idx))
        if part:
            parts.append(part)
    node = obj
    for p in parts[:-1]:
        node = node[p]
    node[parts[-1]] = value


@dataclass(frozen=True)
class AirframeCases:
    """An airframe and its training bases: `name` (a family id or the file's `name`),
    `source` (the --airframe argument), `digest` (sha256 of the file, None for a family name),
    `scenarios` {case: scenario} and `bases` {case: a campaign `base`: the preset name for a
    family airframe, the scenario object for a file}."""
    name: str
    source: str
    digest: str | None
    scenarios: dict
    bases: dict


@lru_cache(maxsize=None)
def _load_airframe(arg: str, digest: str | None) -> AirframeCases:
    import quad_ftc

    if digest is None:
        scenarios = {c: quad_ftc.scenario(f"family-{arg}-{c}") for c in CASES}
        return AirframeCases(arg, arg, None, scenarios,
                             {c: f"family-{arg}-{c}" for c in CASES})
    presets = quad_ftc.airframe_presets(arg)
    name = presets[0]["name"][len("family-"):-len("-nominal")]
    scenarios = dict(zip(CASES, presets))
    return AirframeCases(name, arg, digest, scenarios, dict(scenarios))


def airframe_cases(airframe) -> AirframeCases:
    """`airframe` as AirframeCases: a family name, or the path of an airframe file (a
    string ending in .json or naming an existing file). A bad file raises the core's error,
    which names the field's JSON path."""
    if isinstance(airframe, AirframeCases):
        return airframe
    arg = str(airframe)
    if arg in AIRFRAMES and not Path(arg).is_file():
        return _load_airframe(arg, None)
    text = Path(arg).read_bytes()
    return _load_airframe(str(Path(arg).resolve()), hashlib.sha256(text).hexdigest())


def base_controller(ctl: Controller, airframe) -> dict:
    """The controller object the tuner starts from on this airframe (trial 0)."""
    import quad_ftc

    sc = airframe_cases(airframe).scenarios["nominal"]
    plant = sc["plant"]
    if ctl.base == "hardened":
        return copy.deepcopy(sc["controller"])
    if ctl.base == "ftc":
        c = quad_ftc.scenario({"name": "x", "controller": {"type": "ftc"}})["controller"]
        # Same output limit as the hardened law on this airframe: the hover authority.
        c["params"]["moment_limit"] = list(plant["moment_limit"])
        return c
    if ctl.base == "smc_ndo":
        c = quad_ftc.scenario({"name": "x", "controller": {"type": "smc_ndo"}})["controller"]
        # The observer's model is the airframe's inertia, not the paper's.
        c["params"]["inertia"] = list(plant["inertia"])
        c["params"]["inertia_products"] = list(plant["inertia_products"])
        return c
    if ctl.base == "pid":
        c = quad_ftc.scenario({"name": "x", "controller": {"type": "pid"}})["controller"]
        # The airframe's inertia (the derivative's J*) and hover authority (the output limit).
        c["params"]["inertia"] = list(plant["inertia"])
        c["params"]["inertia_products"] = list(plant["inertia_products"])
        c["params"]["moment_limit"] = list(plant["moment_limit"])
        return c
    raise ValueError(f"controller {ctl.name}: unknown base {ctl.base!r}")


def with_params(base: dict, ctl: Controller, values: dict) -> dict:
    """The base controller with each tuned value written at its paths."""
    sc = {"controller": copy.deepcopy(base)}
    for p in ctl.space:
        for path in p.paths:
            set_path(sc, path, float(values[p.name]))
    return sc["controller"]


def preset_controller(ctl: Controller, airframe, name: str) -> dict:
    """A comparison preset (the paper's gains, the hand-tuned gains) on this airframe."""
    c = base_controller(ctl, airframe)
    for k, v in ctl.presets[name].items():
        c["params"][k] = v
    return c


def start_values(ctl: Controller, base: dict) -> dict:
    """The base's values of the tuned parameters, clipped into their ranges (trial 0)."""
    sc = {"controller": base}
    out = {}
    for p in ctl.space:
        node = sc
        parts = p.paths[0].replace("[", ".").replace("]", "").split(".")
        for q in parts:
            node = node[int(q)] if q.isdigit() else node[q]
        out[p.name] = min(max(float(node), p.lo), p.hi)
    return out


def training_specs(airframe, controllers: list[dict], labels: list[str],
                   seed: int) -> list[dict]:
    """The training campaign: one campaign file per case (in CASES order) over the given
    controllers."""
    af = airframe_cases(airframe)
    ctl = {"path": "controller", "name": "controller", "values": controllers,
           "labels": labels}
    common = {"seed": seed, "metrics": METRICS, "envelope": ENVELOPE, "part_size": 4096}
    specs = []
    for case in CASES:
        s = {"name": f"train-{af.name}-{case}",
             "description": f"tuner training case {case} on {af.name} (examples/tune_auto.py)",
             "base": af.bases[case], "factors": [ctl],
             "design": {"type": "grid"}, **common}
        if case.startswith("rotor"):
            loss = 1.0 - int(case[5:]) / 100.0
            rows = [[loss if j == r else 1.0 for j in range(4)] for r in ROTORS]
            s["factors"] = [
                ctl,
                {"path": "plant.rotors.effectiveness", "name": "rotor_effectiveness",
                 "values": rows, "labels": [f"rotor{r + 1}" for r in ROTORS]},
                {"path": "plant.rotors.effectiveness_time[0]", "name": "fault_time",
                 "also": [f"plant.rotors.effectiveness_time[{j}]" for j in (1, 2, 3)],
                 "range": ROTOR_TIMES}]
            s["design"] = {"type": "sobol", "runs": 2}
        specs.append(s)
    return specs


def run_score(case: str, row: dict, horizon: float) -> float:
    """The score of one run (see WEIGHTS)."""
    vals = [row[f"{m}_{a}"] for m in METRICS for a in "xyz"]
    if row["failed"] or not all(math.isfinite(v) for v in vals):
        t = row["failure_time"]
        lost = 1.0 if t is None or not math.isfinite(t) else max(0.0, 1.0 - t / horizon)
        return FAIL_PENALTY * (1.0 + lost)
    j = 0.0
    if case in RMS_TARGET:
        j += WEIGHTS["rms"] * max(row[f"rms_error_{a}"] for a in "xyz") / RMS_TARGET[case]
    if case == "roll-step":
        j += WEIGHTS["settling"] * row["settling_time_x"] / SETTLING_TARGET
    j += WEIGHTS["limit"] * max(row[f"time_at_limit_{a}"] for a in "xyz") / LIMIT_TARGET
    j += WEIGHTS["variation"] * max(row[f"command_variation_{a}"] for a in "xyz")
    return j


# --- evaluation: natively (rayon) or on Dask, the same rows either way ---

def _shard_bytes(spec_text: str, i: int, n: int) -> bytes:
    import quad_ftc

    return quad_ftc.campaign_parquet(spec_text, i, n, 1)


class Evaluator:
    """Runs campaign files: natively on a rayon pool, or as shards on a Dask cluster."""

    def __init__(self, threads=None, client=None):
        self.threads, self.client, self.runs = threads, client, 0

    def table(self, spec: dict):
        import io

        import pyarrow as pa
        import pyarrow.parquet as pq
        import quad_ftc

        text = json.dumps(spec)
        if self.client is None:
            t = quad_ftc.campaign(text, threads=self.threads)
        else:
            total = quad_ftc.campaign_size(text)
            n = max(1, min(total, 2 * len(self.client.scheduler_info()["workers"])))
            futs = [self.client.submit(_shard_bytes, text, i, n, pure=False) for i in range(n)]
            parts = [pq.read_table(io.BytesIO(b)) for b in self.client.gather(futs)]
            t = pa.concat_tables(parts).sort_by("id")
        self.runs += t.num_rows
        return t

    def scores(self, airframe, controllers: list[dict], seed: int) -> list[dict]:
        """Per controller: the score and the per-case mean scores."""
        af = airframe_cases(airframe)
        labels = [f"c{k}" for k in range(len(controllers))]
        per = [{c: [] for c in CASES} for _ in controllers]
        for case, spec in zip(CASES, training_specs(af, controllers, labels, seed)):
            horizon = af.scenarios[case]["duration"]
            for row in self.table(spec).to_pylist():
                per[labels.index(row["controller"])][case].append(
                    run_score(case, row, horizon))
        out = []
        for p in per:
            cases = {c: sum(v) / len(v) for c, v in p.items()}
            out.append({"score": sum(cases.values()) / len(cases), "cases": cases})
        return out


# --- the optimisation ---

def popsize(n_params: int) -> int:
    """CMA-ES's default population, 4 + ⌊3 ln n⌋ (Hansen 2016)."""
    return 4 + int(3 * math.log(n_params))


def distributions(ctl: Controller):
    import optuna

    return {p.name: optuna.distributions.FloatDistribution(p.lo, p.hi, log=p.log)
            for p in ctl.space}


def trial_seed(seed: int, number: int) -> int:
    h = hashlib.sha256(f"{seed}:{number}".encode()).digest()
    return int.from_bytes(h[:4], "little")


def sampler_for(seed: int, number: int, n_params: int):
    """A fresh CMA-ES sampler for trial `number`: its random draws depend on (seed, number)
    only, and CMA-ES's state is restored from the storage, so a resumed study asks the same
    points as an uninterrupted one. CMA-ES starts at the centre of the (log) ranges with σ a
    sixth of the narrowest; trial 0, the controller's own gains, is evaluated first."""
    import optuna

    return optuna.samplers.CmaEsSampler(
        seed=trial_seed(seed, number), popsize=popsize(n_params), n_startup_trials=0,
        warn_independent_sampling=False)


def config_of(args, ctl: Controller) -> dict:
    af = airframe_cases(args.airframe)
    # A file is named by its content: an edited file is another study.
    airframe = af.name if af.digest is None else {"name": af.name, "sha256": af.digest}
    # So is the controller it starts from, every default of its law included: a study scored
    # under other defaults (an older law) is another study, not one to resume.
    base = json.dumps(base_controller(ctl, af), sort_keys=True).encode()
    return {"airframe": airframe, "controller": ctl.name, "seed": args.seed,
            "base_sha256": hashlib.sha256(base).hexdigest(),
            "space": [[p.name, list(p.paths), p.lo, p.hi, p.log] for p in ctl.space],
            "cases": CASES, "weights": WEIGHTS, "rms_target": RMS_TARGET,
            "envelope": ENVELOPE}


def open_study(storage: str, name: str, config: dict, resume: bool):
    import optuna

    try:
        study = optuna.load_study(study_name=name, storage=storage)
    except KeyError:
        study = None
    if study is not None and not resume:
        raise SystemExit(f"tune_auto: study `{name}` already exists in {storage}: pass --resume "
                         "to continue it, or use another --out")
    if study is None:
        study = optuna.create_study(study_name=name, storage=storage, direction="minimize")
        study.set_user_attr("config", config)
    elif study.user_attrs.get("config") != config:
        raise SystemExit(f"tune_auto: study `{name}` in {storage} was made with another "
                         "configuration (airframe, controller or its defaults, seed, space, cases "
                         "or weights): use another --out, or delete it to tune afresh")
    return study


def tune(args, ctl: Controller, evaluator: Evaluator, log=sys.stderr):
    """Run (or continue) the study to `args.trials` trials; returns the study."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    af = airframe_cases(args.airframe)
    base = base_controller(ctl, af)
    x0 = start_values(ctl, base)
    dists = distributions(ctl)
    pop = popsize(len(ctl.space))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    storage = f"sqlite:///{out / 'study.db'}"
    study = open_study(storage, f"{af.name}-{ctl.name}", config_of(args, ctl), args.resume)
    start = time.perf_counter()
    done_at_start = None
    while True:
        trials = study.get_trials(deepcopy=False)
        State = optuna.trial.TrialState
        if done_at_start is None:
            done_at_start = sum(t.state.is_finished() for t in trials)
        # Trials a killed run left asked but not told: evaluate them now, by their numbers.
        pending = [t for t in trials if t.state == State.RUNNING]
        batch = []
        for t in pending:
            params = dict(t.params)
            if set(params) != set(dists):
                # Killed while the trial's point was written: ask its sampler again (the
                # same seed and CMA-ES state give the same point).
                study.sampler = sampler_for(args.seed, t.number, len(ctl.space))
                tr = optuna.trial.Trial(study, t._trial_id)
                params = {q.name: tr.suggest_float(q.name, q.lo, q.hi, log=q.log)
                          for q in ctl.space}
            batch.append((t.number, params))
        if not batch:
            n = len(trials)
            if n >= args.trials:
                break
            # Trial 0 is the controller's own gains; then whole CMA-ES generations (trial
            # numbers 1 + g·pop … pop + g·pop), so generations never depend on where a run
            # was killed.
            end = 1 if n == 0 else min(args.trials, 1 + ((n - 1) // pop + 1) * pop)
            if n == 0:
                study.enqueue_trial(x0)
            for k in range(n, end):
                study.sampler = sampler_for(args.seed, k, len(ctl.space))
                t = study.ask(fixed_distributions=dists)
                batch.append((t.number, dict(t.params)))
        controllers = [with_params(base, ctl, p) for _, p in batch]
        res = evaluator.scores(af, controllers, args.seed)
        for (num, _), r in zip(batch, res):
            study.set_user_attr(f"cases:{num}", r["cases"])
            study.tell(num, r["score"])
        if not args.quiet:
            done = sum(t.state.is_finished() for t in study.get_trials(deepcopy=False))
            best = study.best_trial
            dt = time.perf_counter() - start
            new = max(1, done - done_at_start)
            eta = (args.trials - done) * dt / new
            print(f"tune {af.name}/{ctl.name}: trial {done}/{args.trials}, best "
                  f"{best.value:.4g} (trial {best.number}), {evaluator.runs} runs, "
                  f"{evaluator.runs / max(dt, 1e-9):.0f} runs/s, ETA {eta:.0f} s",
                  file=log, flush=True)
    return study


def best_of(study):
    """The best complete trial (lowest score; the lowest number among equal scores)."""
    import optuna

    done = [t for t in study.get_trials(deepcopy=False)
            if t.state == optuna.trial.TrialState.COMPLETE]
    return min(done, key=lambda t: (t.value, t.number))


# --- outputs ---

def fmu_start_values(controller: dict) -> dict:
    """{FMU variable: start value} of every controller parameter, from the parameter
    registry (its flat FMU names and scenario paths)."""
    import quad_ftc

    reg = quad_ftc.registry()
    table = reg["ftc" if controller["type"] == "ftc" else controller["type"]]
    params = controller["params"]
    out = {}
    for e in table:
        for flat, path in zip(e["flat"], e["elements"]):
            v = params
            for part in path.replace("[", ".").replace("]", "").split("."):
                v = v[int(part)] if part.isdigit() else v[part]
            if e["kind"] == "choice":
                v = e["items"].index(v) + 1  # FMI enumeration values start at 1
            out[flat] = v
    return out


def ssv_text(fmu: str, values: dict, name: str) -> str:
    """An SSP 1.0 parameter-value file setting `fmu.<variable>` for each value."""
    ns = 'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssv:ParameterSet {ns} version="1.0" name={quoteattr(name)}>',
             "  <ssv:Parameters>"]
    for k, v in values.items():
        if isinstance(v, bool):
            val = f'<ssv:Boolean value="{str(v).lower()}"/>'
        elif isinstance(v, int):
            val = f'<ssv:Integer value="{v}"/>'
        else:
            val = f'<ssv:Real value="{float(v)!r}"/>'
        lines.append(f'    <ssv:Parameter name={quoteattr(f"{fmu}.{k}")}>{val}</ssv:Parameter>')
    lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>", ""]
    return "\n".join(lines)


def write_outputs(args, ctl: Controller, study, log=sys.stderr) -> dict:
    """Write the tuned controller in every form; returns the summary."""
    import optuna

    out = Path(args.out)
    af = airframe_cases(args.airframe)
    base = base_controller(ctl, af)
    best = best_of(study)
    tuned = with_params(base, ctl, best.params)
    default = study.trials[0]
    summary = {"airframe": af.name, "airframe_source": af.source, "controller": ctl.name, "seed": args.seed,
               "trials": len(study.trials), "best_trial": best.number,
               "best_score": best.value, "default_score": default.value,
               "params": {p.name: best.params[p.name] for p in ctl.space},
               "cases": study.user_attrs[f"cases:{best.number}"]}
    (out / "tuned-scenario.json").write_text(json.dumps({"controller": tuned}, indent=2) + "\n")
    sv = fmu_start_values(tuned)
    (out / "fmu-start-values.json").write_text(json.dumps({ctl.fmu: sv}, indent=2) + "\n")
    (out / "tuned.ssv").write_text(ssv_text(ctl.fmu, sv, f"{af.name}-{ctl.name}-tuned"))
    (out / "training").mkdir(exist_ok=True)
    for case, s in zip(CASES, training_specs(af, [base, tuned], ["default", "tuned"],
                                             args.seed)):
        (out / "training" / f"{case}.json").write_text(json.dumps(s, indent=2) + "\n")
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        ax = optuna.visualization.matplotlib.plot_optimization_history(study)
    ax.set_yscale("log")
    ax.set_title(f"{af.name} / {ctl.name}: optimisation history")
    ax.figure.savefig(out / "history.png", dpi=90, bbox_inches="tight")
    plt.close(ax.figure)
    rows = "\n".join(f"| {p.name} | {x0:.6g} | {best.params[p.name]:.6g} | "
                     f"[{p.lo:g}, {p.hi:g}]{' log' if p.log else ''} |"
                     for p, x0 in zip(ctl.space, start_values(ctl, base).values()))
    dc, bc = study.user_attrs["cases:0"], study.user_attrs[f"cases:{best.number}"]
    cases = "\n".join(f"| {c} | {dc[c]:.4g} | {bc[c]:.4g} |" for c in CASES)
    (out / "report.md").write_text(f"""# Tuning {ctl.name} on {af.name}

CMA-ES (Optuna CmaEsSampler, population {popsize(len(ctl.space))}), seed {args.seed},
{len(study.trials)} trials; best trial {best.number}. Score (lower is better; weights in
docs/controllers.md): default {default.value:.4g}, tuned {best.value:.4g}.

| parameter | start (the controller's own) | tuned | range |
|---|---|---|---|
{rows}

| training case | default score | tuned score |
|---|---|---|
{cases}

![optimisation history](history.png)

Replay a training case: `ftc campaign training/rotor30.json --out runs-rotor30` (the default
and the tuned controller). Files: tuned-scenario.json, fmu-start-values.json, tuned.ssv.
""")
    if not args.quiet:
        print(f"tune {af.name}/{ctl.name}: best {best.value:.4g} (trial {best.number}; "
              f"default {default.value:.4g}) -> {out}", file=log)
    return summary


def make_client(args):
    if args.scheduler is None and args.dask_workers is None:
        return None, None
    from dask.distributed import Client, LocalCluster

    if args.scheduler is not None:
        return Client(args.scheduler), None
    cluster = LocalCluster(n_workers=args.dask_workers, threads_per_worker=1,
                           processes=True, dashboard_address=None)
    return Client(cluster), cluster


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--airframe", required=True,
                    help="an airframe file (JSON, as examples/airframes/*.json) or a family "
                         f"airframe's name ({', '.join(AIRFRAMES)})")
    ap.add_argument("--controller", required=True, choices=sorted(CONTROLLERS))
    ap.add_argument("--trials", type=int, default=60, help="budget: trials (default 60)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", required=True, help="output directory (holds study.db)")
    ap.add_argument("--resume", action="store_true", help="continue the study in --out")
    ap.add_argument("--threads", type=int, default=None, help="native threads (default: cores)")
    ap.add_argument("--dask-workers", type=int, default=None,
                    help="evaluate on a Dask LocalCluster of N single-threaded workers")
    ap.add_argument("--scheduler", default=None, help="evaluate on this Dask scheduler")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    if args.trials < 1:
        ap.error(f"--trials {args.trials}: allowed 1 or more")
    if args.threads is not None and args.threads < 1:
        ap.error(f"--threads {args.threads}: allowed 1 or more")
    if args.dask_workers is not None and args.dask_workers < 1:
        ap.error(f"--dask-workers {args.dask_workers}: allowed 1 or more")
    if args.airframe not in AIRFRAMES or Path(args.airframe).is_file():
        if not Path(args.airframe).is_file():
            ap.error(f"--airframe {args.airframe}: no such file; give an airframe file (JSON) "
                     f"or one of {', '.join(AIRFRAMES)}")
        try:
            airframe_cases(args.airframe)
        except ValueError as e:  # the core's message names the field's JSON path
            ap.error(f"--airframe {args.airframe}: {e}")
    return args


def main(argv=None) -> dict:
    args = parse_args(argv)
    ctl = CONTROLLERS[args.controller]
    client, cluster = make_client(args)
    try:
        study = tune(args, ctl, Evaluator(args.threads, client))
        return write_outputs(args, ctl, study)
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()


if __name__ == "__main__":
    main()
