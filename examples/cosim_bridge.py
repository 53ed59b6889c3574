"""Scenario files (`ftc show <preset>`) → FMU start values, run through examples/cosim.py.

The mapping is read from the parameter registry (`ftc registry`), not written here: every
entry of the `plant`, `ftc` and `smc_ndo` tables names the scenario path of each element
(`rotors.effectiveness[2]`, `hardened.max_gain`) and the FMU variable that carries it
(`rotor_effectiveness_3`, `hardened_max_gain`); a choice is the FMU's Enumeration item
1, 2, … in the registry's order. The reference goes to AttitudeReference.fmu's profile
parameters (`<axis>_kind`, `_initial`, `_step_count`, `_step_time_k`, `_step_value_k`,
`_ramp_*`, `_sine_*`). A parameter the registry gains reaches the FMU without a change here.

Nothing is dropped silently: `fmu_start_values(scenario)` raises `Unmappable` naming the
field's JSON path and the reason when a field has no registry entry, its FMU lacks the
variable, or the reference does not fit the FMU (more switch points than it has).

`run_scenario(scenario)` sets those values, lets cosim.CoSim connect and step the FMUs, and
records the channels of `ftc_core::sim::CHANNELS` (`sat_*` are the plant's `saturated_*`) and
the controller's real diagnostic outputs (the registry's ports marked `diagnostic`).
Channels no FMU exports are derived the way the core defines them: the baseline's
`constraint_measure` = Σ (γᵢ/k_b)² with the default FTC k_b (sim.rs).
"""
from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

import numpy as np
from fmpy import read_model_description

import cosim  # the FMU work's master; not edited here
from ftc_results import CHANNELS, default_ftc_params
from registry_sources import registry

AX = "xyz"
ANGLES = ("roll", "pitch", "yaw")
CONTROLLERS = {"ftc": ("FtcController", "ftc"), "smc_ndo": ("SmcNdoController", "smc_ndo")}
# Scenario fields that are not FMU parameters, and where they go instead.
MASTER_FIELDS = {
    "name": "label only",
    "description": "label only",
    "duration": "the master's stop time",
    "step": "the master's communication step (and SmcNdoController.sample_time)",
    "transient": "metrics only (ftc_results.metrics)",
}


class Unmappable(ValueError):
    """A scenario field that no FMU parameter carries; `path` is its JSON path."""

    def __init__(self, path: str, reason: str):
        super().__init__(f"scenario field `{path}`: {reason}; the FMU backend refuses the run (use backend=\"native\")")
        self.path = path
        self.reason = reason


def diagnostics(model: str) -> list:
    """The real diagnostic outputs of the controller FMU `model`, in FMU order (registry ports)."""
    ports = registry()["interfaces"][model]
    return [e for p in ports if p["diagnostic"] and p["kind"] == "real" for e in p["elements"]]


def port_elements(model: str, *names: str) -> list:
    """The FMU variables of the ports `names` of `model`, in the order given (registry ports)."""
    ports = {p["name"]: p["elements"] for p in registry()["interfaces"][model]}
    return [e for n in names for e in ports[n]]


@lru_cache(maxsize=None)
def fmu_variables(name: str, fmu_dir: str = cosim.FMU_DIR) -> dict:
    """{variable name: fmpy ModelVariable} of target/fmu/<name>.fmu."""
    return {v.name: v for v in read_model_description(str(Path(fmu_dir) / f"{name}.fmu")).modelVariables}


def leaves(node, path: str = ""):
    """(JSON path, value) of every scalar in `node`: `a.b`, `a[2]`."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, f"{path}.{k}" if path else k)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{path}[{i}]")
    else:
        yield path, node


def element(params: dict, path: str):
    """`rotors.effectiveness[2]` → params["rotors"]["effectiveness"][2] (KeyError if absent)."""
    v = params
    for part in path.split("."):
        m = re.fullmatch(r"(\w+)\[(\d+)\]", part)
        v = v[m.group(1)][int(m.group(2))] if m else v[part]
    return v


def table_values(table: list, params: dict, prefix: str, fmu: str) -> dict:
    """FMU start values of `params` (a scenario's `plant` or `controller.params`) through the
    registry `table`; every leaf of `params` must be an element of the table."""
    fmu_vars = fmu_variables(fmu)
    out, covered = {}, set()
    for e in table:
        for flat, path in zip(e["flat"], e["elements"]):
            try:
                v = element(params, path)
            except (KeyError, IndexError, TypeError):
                continue  # left out of the file: the core's default, which is the FMU's start value
            covered.add(path)
            if flat not in fmu_vars:
                raise Unmappable(f"{prefix}.{path}", f"{fmu}.fmu has no variable `{flat}` (registry name of this element)")
            if e["kind"] == "choice":
                if v not in e["items"]:
                    raise Unmappable(f"{prefix}.{path}", f"{v!r} is not one of {e['items']}")
                v = e["items"].index(v) + 1  # FMI enumeration values start at 1
            out[flat] = v
    for path, _ in leaves(params):
        if path not in covered:
            raise Unmappable(f"{prefix}.{path}", f"not in the registry's parameter table of {fmu}, so no FMU variable carries it")
    return out


# Reference signal fields (ftc_core::Signal, serde tag `kind`) → AttitudeReference suffixes.
SIGNAL_FIELDS = {
    "constant": {"value": "initial"},
    "steps": {"initial": "initial", "steps": None},
    "ramp": {"initial": "initial", "start": "ramp_start", "slope": "ramp_slope"},
    "sine": {"offset": "initial", "amplitude": "sine_amplitude", "frequency": "sine_frequency", "phase": "sine_phase"},
}


def reference_values(reference: dict) -> dict:
    """AttitudeReference.fmu start values of a scenario's `reference`."""
    fmu_vars = fmu_variables("AttitudeReference")
    out = {}
    for path, _ in leaves(reference):
        if path.split(".")[0].split("[")[0] not in ANGLES:
            raise Unmappable(f"reference.{path}", "AttitudeReference.fmu has a profile for roll, pitch and yaw only")
    for axis in ANGLES:
        if axis not in reference:
            continue  # the default profile's axis, which is the FMU's start value
        sig = reference[axis]
        kinds = [it.name for it in fmu_vars[f"{axis}_kind"].declaredType.items]
        kind = sig.get("kind")
        if kind not in kinds or kind not in SIGNAL_FIELDS:
            raise Unmappable(f"reference.{axis}.kind", f"{kind!r} is not a signal kind of AttitudeReference.fmu ({kinds})")
        out[f"{axis}_kind"] = kinds.index(kind) + 1
        for field, value in sig.items():
            if field == "kind":
                continue
            if field not in SIGNAL_FIELDS[kind]:
                raise Unmappable(f"reference.{axis}.{field}", f"not a field of a `{kind}` signal")
            if field == "steps":
                slots = sum(1 for n in fmu_vars if re.fullmatch(rf"{axis}_step_time_\d+", n))
                if len(value) > slots:
                    raise Unmappable(f"reference.{axis}.steps", f"{len(value)} switch points; AttitudeReference.fmu takes at most {slots}")
                out[f"{axis}_step_count"] = len(value)
                for k, (t, v) in enumerate(value, start=1):
                    out[f"{axis}_step_time_{k}"] = t
                    out[f"{axis}_step_value_{k}"] = v
            else:
                out[f"{axis}_{SIGNAL_FIELDS[kind][field]}"] = value
    return out


def fmu_start_values(scenario: dict) -> dict:
    """{FMU name: {variable: start value}} for every field of the scenario, or Unmappable."""
    reg = registry()
    for k in scenario:
        if k not in MASTER_FIELDS and k not in ("plant", "controller", "reference"):
            raise Unmappable(k, "not a scenario field the FMU backend knows")
    ctrl = scenario.get("controller", {"type": "ftc", "params": {}})
    for k in ctrl:
        if k not in ("type", "params"):
            raise Unmappable(f"controller.{k}", "not a controller field the FMU backend knows")
    if ctrl.get("type") not in CONTROLLERS:
        raise Unmappable("controller.type", f"{ctrl.get('type')!r} has no controller FMU (one of {sorted(CONTROLLERS)})")
    fmu, table = CONTROLLERS[ctrl["type"]]
    values = {
        "QuadrotorPlant": table_values(reg["plant"], scenario.get("plant", {}), "plant", "QuadrotorPlant"),
        fmu: table_values(reg[table], ctrl.get("params", {}), "controller.params", fmu),
        "AttitudeReference": reference_values(scenario.get("reference", {})),
    }
    if ctrl["type"] == "smc_ndo":
        # The baseline's law has no sample time; its FMU holds it (registry SMC_SAMPLE_TIME).
        values[fmu][reg["smc_sample_time"]["flat"][0]] = float(scenario.get("step", 1e-3))
    return values


def plant_params(p: dict) -> dict:
    """QuadrotorPlant start values of a scenario's `plant`."""
    return table_values(registry()["plant"], p, "plant", "QuadrotorPlant")


def ftc_params(c: dict) -> dict:
    """FtcController start values of a scenario's `controller.params` (FTC)."""
    return table_values(registry()["ftc"], c, "controller.params", "FtcController")


def smc_params(c: dict) -> dict:
    """SmcNdoController start values of a scenario's `controller.params` (SMC+NDO)."""
    return table_values(registry()["smc_ndo"], c, "controller.params", "SmcNdoController")


def run_scenario(scenario: dict) -> dict:
    values = fmu_start_values(scenario)  # refuses before any FMU is loaded
    kind = scenario["controller"]["type"]
    h = float(scenario["step"])
    n = int(round(float(scenario["duration"]) / h))
    ctrl_name = CONTROLLERS[kind][0]
    with cosim.CoSim(controller=ctrl_name) as sim:
        for fmu, v in values.items():
            sim.set(fmu, **v)
        sim.initialize(0.0, float(scenario["duration"]))
        pl, ct, rf = sim.units["plant"], sim.units["controller"], sim.units["reference"]
        # Before the step: the plant's state and the commanded attitude (registry ports).
        # The plant's roll..r are what its sensors report; the log's roll..r are the truth.
        state = port_elements("QuadrotorPlant", "attitude", "rates")
        pre = [(c, pl, pl.out_index[c + "_true"]) for c in state]
        pre += [(c + "_measured", pl, pl.out_index[c]) for c in state]
        pre += [(c, rf, rf.out_index[c]) for c in port_elements("AttitudeReference", "reference")]
        post = [(f"M{a}_cmd", ct, ct.out_index[f"M{a}"]) for a in AX] + [(f"M{a}", pl, pl.out_index[f"M{a}_applied"]) for a in AX]
        diag = diagnostics(ctrl_name)
        post += [(c, ct, ct.out_index[c]) for c in diag]
        # The plant's own saturation flags: |τ| > u_max, or any rotor clipped (rotor level).
        sat_vr = [pl.vars[f"saturated_{a}"].valueReference for a in AX]
        # The governor's flags (FtcController only; Boolean outputs).
        lim_vr = [ct.vars[f"reference_limited_{a}"].valueReference for a in AX if f"reference_limited_{a}" in ct.vars]
        data = {c: np.zeros(n) for c in CHANNELS}
        for c in diag:
            data[c] = np.zeros(n)
        stopped = None
        for k in range(n):
            t = k * h
            data["time"][k] = t
            for c, u, j in pre:
                data[c][k] = u.out[j]
            try:
                sim.step(t, h)
            except cosim.FmuError as e:
                stopped = f"t = {t}: {e}"
                for c in data:
                    data[c] = data[c][:k]
                break
            for c, u, j in post:
                data[c][k] = u.out[j]
            for a, b in zip(AX, pl.fmu.getBoolean(sat_vr)):
                data[f"sat_{a}"][k] = 1.0 if b else 0.0
            if lim_vr:
                for a, b in zip(AX, ct.fmu.getBoolean(lim_vr)):
                    data[f"reference_limited_{a}"][k] = 1.0 if b else 0.0
            if not np.all(np.isfinite(pl.out[[pl.out_index[x] for x in ("roll", "pitch", "yaw", "p", "q", "r")]])):
                stopped = f"t = {t + h}: plant state is not finite"
                for c in data:
                    data[c] = data[c][:k + 1]
                break
    if kind == "ftc":
        data["kappa_hat_sum"] = data.pop("kappa_hat_x") + data.pop("kappa_hat_y") + data.pop("kappa_hat_z")
    else:
        kb = np.array(default_ftc_params()["kb"])
        data["constraint_measure"] = sum((data[a] / kb[i]) ** 2 for i, a in enumerate(["roll", "pitch", "yaw"]))
    if stopped:
        data["_stopped_early"] = stopped
    return data
