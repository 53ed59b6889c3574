"""Scenario files (`ftc show <preset>`) → FMU parameters, run through examples/cosim.py.

`run_scenario(scenario)` sets every plant and controller parameter of the scenario on
QuadrotorPlant.fmu and FtcController.fmu / SmcNdoController.fmu (AttitudeReference.fmu keeps
its default, the paper's profile; other references are refused), lets cosim.CoSim connect and
step them, and records the channels of `ftc_core::sim::CHANNELS`. Channels no FMU exports are
derived the way the core defines them: `sat_*` = |τ_cmd| > u_max (plant.rs), the baseline's
`constraint_measure` = Σ (γᵢ/k_b)² with the default FTC k_b (sim.rs).
"""
from __future__ import annotations


import numpy as np

import cosim  # the FMU work's master; not edited here
from ftc_results import CHANNELS, default_ftc_params, preset

AX = "xyz"
ECCENTRIC = {"as_printed": 1, "thrust": 2, "none": 3}
PENALTY = {"as_printed": 1, "signed": 2}


def plant_params(p: dict) -> dict:
    out = {}
    for i, a in enumerate(AX):
        out[f"inertia_{a}{a}"] = p["inertia"][i]
        out[f"com_offset_{a}"] = p["com_offset"][i]
        out[f"effectiveness_{a}"] = p["effectiveness"][i]
        out[f"stuck_moment_{a}"] = p["stuck_moment"][i]
        out[f"moment_limit_{a}"] = p["moment_limit"][i]
        out[f"disturbance_amplitude_{a}"] = p["disturbance"]["amplitude"][i]
        out[f"disturbance_frequency_{a}"] = p["disturbance"]["frequency"][i]
        out[f"disturbance_phase_{a}"] = p["disturbance"]["phase"][i]
    for k, name in enumerate(["xy", "xz", "yz"]):
        out[f"inertia_{name}"] = p["inertia_products"][k]
    for i, a in enumerate(["roll", "pitch", "yaw"]):
        out[f"initial_{a}"] = p["initial_attitude"][i]
    for i, a in enumerate("pqr"):
        out[f"initial_{a}"] = p["initial_rates"][i]
    out.update(mass=p["mass"], com_offset_time=p["com_offset_time"], fault_time=p["fault_time"], stuck_time=p["stuck_time"],
               disturbance_scale=p["disturbance"]["scale"], eccentric_model=ECCENTRIC[p["eccentric"]], substeps=p["substeps"])
    return out


def ftc_params(c: dict) -> dict:
    out = {}
    for i, a in enumerate(AX):
        out[f"k1_{a}"] = c["k1"][i]
        out[f"c_kappa_{a}"] = c["c_kappa"][i]
        out[f"kb_{a}"] = c["kb"][i]
        out[f"chi_initial_{a}"] = c["chi_initial"][i]
    for layer in ("critic_rbf", "actor_rbf"):
        for j in range(7):
            out[f"{layer}_centre_{j + 1}"] = c[layer]["centres"][j]
            out[f"{layer}_width_{j + 1}"] = c[layer]["widths"][j]
    for k in ["ka", "kn", "eta", "h_leakage", "k_vartheta", "ell_gamma", "discount", "interval", "critic_rate", "critic_leakage",
              "eta_kappa", "kappa_leakage", "actor_rate", "actor_leakage", "filter_time_constant", "chi_max", "h_initial", "sample_time"]:
        out[k] = c[k]
    out["constraint_enabled"] = bool(c["constraint_enabled"])
    out["penalty"] = PENALTY[c["penalty"]]
    return out


def smc_params(c: dict) -> dict:
    out = {}
    for i, a in enumerate(AX):
        out[f"surface_slope_{a}"] = c["surface_slope"][i]
        out[f"reaching_gain_{a}"] = c["reaching_gain"][i]
        out[f"switching_gain_{a}"] = c["switching_gain"][i]
        out[f"inertia_{a}{a}"] = c["inertia"][i]
    for k, name in enumerate(["xy", "xz", "yz"]):
        out[f"inertia_{name}"] = c["inertia_products"][k]
    out.update(boundary_layer=c["boundary_layer"], observer_gain=c["observer_gain"], filter_time_constant=c["filter_time_constant"])
    return out


_PAPER_REFERENCE = None


def run_scenario(scenario: dict) -> dict:
    global _PAPER_REFERENCE
    if _PAPER_REFERENCE is None:
        _PAPER_REFERENCE = preset("paper-case1-dx-m4cm")["reference"]
    if scenario["reference"] != _PAPER_REFERENCE:
        raise ValueError(f"{scenario['name']}: only the paper's reference profile is mapped to AttitudeReference.fmu")
    kind = scenario["controller"]["type"]
    cp = scenario["controller"]["params"]
    h = float(scenario["step"])
    n = int(round(float(scenario["duration"]) / h))
    ctrl_name = "FtcController" if kind == "ftc" else "SmcNdoController"
    with cosim.CoSim(controller=ctrl_name) as sim:
        sim.set("QuadrotorPlant", **plant_params(scenario["plant"]))
        if kind == "ftc":
            sim.set(ctrl_name, **ftc_params(cp))
        else:
            sim.set(ctrl_name, **smc_params(dict(cp)), sample_time=h)
        sim.initialize(0.0, float(scenario["duration"]))
        pl, ct, rf = sim.units["plant"], sim.units["controller"], sim.units["reference"]
        pre = [(c, pl, pl.out_index[c]) for c in ["roll", "pitch", "yaw", "p", "q", "r"]]
        pre += [(c, rf, rf.out_index[c]) for c in ["roll_ref", "pitch_ref", "yaw_ref"]]
        post = [(f"M{a}_cmd", ct, ct.out_index[f"M{a}"]) for a in AX] + [(f"M{a}", pl, pl.out_index[f"M{a}_applied"]) for a in AX]
        diag = ([f"chi_{a}" for a in AX] + [f"N_{a}" for a in AX] + ["h_hat"] + [f"gamma_hat_{a}" for a in AX]
                + ["constraint_measure", "penalty_norm"] + [f"kappa_hat_{a}" for a in AX]) if kind == "ftc" else \
            [f"dist_est_{a}" for a in AX] + [f"sliding_{a}" for a in AX]
        post += [(c, ct, ct.out_index[c]) for c in diag]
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
            if not np.all(np.isfinite(pl.out[[pl.out_index[x] for x in ("roll", "pitch", "yaw", "p", "q", "r")]])):
                stopped = f"t = {t + h}: plant state is not finite"
                for c in data:
                    data[c] = data[c][:k + 1]
                break
    lim = np.array(scenario["plant"]["moment_limit"])
    for i, a in enumerate(AX):
        data[f"sat_{a}"] = (np.abs(data[f"M{a}_cmd"]) > lim[i]).astype(float)
    if kind == "ftc":
        data["kappa_hat_sum"] = data.pop("kappa_hat_x") + data.pop("kappa_hat_y") + data.pop("kappa_hat_z")
    else:
        kb = np.array(default_ftc_params()["kb"])
        data["constraint_measure"] = sum((data[a] / kb[i]) ** 2 for i, a in enumerate(["roll", "pitch", "yaw"]))
    if stopped:
        data["_stopped_early"] = stopped
    return data
