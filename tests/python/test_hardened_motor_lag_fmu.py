"""Slow motors through the FMUs: QuadrotorPlant.fmu in rotor-level mode with 50 ms and 80 ms
motors, flown by FtcController.fmu with the hardened law from its defaults. A user sets
`law = hardened` and what describes the vehicle: `moment_limit_*` (the authority about
hover), `nominal_inertia_*` and `actuator_time_constant` (the motors' τ_m). Every other
controller parameter keeps its FMU start value.

Each airframe's plant is its `family-*-nominal` / `family-*-rotor30` preset (rotor data,
disturbance, the seeded rotor and onset of the 30 % loss), set through the parameter
registry (`ftc registry`) with the motor time constant replaced.

Claims: without a fault a command sits at its limit < 5 % of the time; with a 30 % loss of
one rotor the run stays bounded.
"""

import json
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT, fmu_path
from cosim import CoSim
from test_hardened_fmu import start_values

# Through the FMUs: the two airframes whose loop the motor lag limits (with the lag ceiling on
# the rate gain removed, small and lee at 80 ms were the runs pinned at the limit). The native
# motor-lag sweep in docs/results.md covers all four airframes from 5 to 80 ms.
AIRFRAMES = ["small", "lee"]
MOTORS = [0.05, 0.08]  # s
PINNED = 0.05  # the targets' threshold: at the limit more than 5 % of the time is pinned
AT_LIMIT = 0.999  # |τᵢ| ≥ 0.999 uᵢ counts as at the limit (the examples' measure)


def ftc(*args):
    cmd = ["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", *args]
    return subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def law_value(name):
    md = read_model_description(fmu_path("FtcController"))
    law = next(t for t in md.typeDefinitions if t.name == "Law")
    return next(int(i.value) for i in law.items if i.name == name)


def fly(registry, preset, tau_m):
    """One run of `preset`'s plant with motors of time constant `tau_m`; the controller from
    its defaults plus the vehicle's description. Returns (scenario, recorded channels)."""
    sc = json.loads(ftc("show", preset))
    plant = sc["plant"]
    assert plant["rotor_level"], f"{preset} is not rotor-level"
    plant["rotors"]["time_constant"] = tau_m
    vehicle = sc["controller"]["params"]
    ctrl = {"law": law_value("hardened"), "actuator_time_constant": tau_m}
    for i, a in enumerate("xyz"):
        ctrl[f"moment_limit_{a}"] = vehicle["moment_limit"][i]
        ctrl[f"nominal_inertia_{a}"] = vehicle["nominal_inertia"][i]
    with CoSim("FtcController") as sim:
        sim.set("QuadrotorPlant", **start_values(registry["plant"], plant))
        sim.set("FtcController", **ctrl)
        out = sim.run(stop=sc["duration"], step=sc["step"])
    return sc, out


def at_limit(sc, out):
    """Share of the samples with any |τᵢ| ≥ 0.999 uᵢ (the controller's outputs Mx, My, Mz)."""
    lim = sc["controller"]["params"]["moment_limit"]
    hit = np.zeros(len(out["time"]), dtype=bool)
    for i, m in enumerate(("Mx_cmd", "My_cmd", "Mz_cmd")):
        hit |= np.abs(out[m]) >= AT_LIMIT * lim[i]
    return float(np.mean(hit))


def bounded(out):
    """The core's envelope (crates/ftc-core/src/metrics.rs): finite, |γ − γc| < 1 rad and
    |ω| < 50 rad/s throughout."""
    ok = all(np.all(np.isfinite(out[c])) for c in ("roll", "pitch", "yaw", "p", "q", "r"))
    ok &= all(np.max(np.abs(out[a] - out[a + "_ref"])) < 1.0 for a in ("roll", "pitch", "yaw"))
    return bool(ok and all(np.max(np.abs(out[w])) < 50.0 for w in ("p", "q", "r")))


@pytest.mark.parametrize("tau_m", MOTORS)
@pytest.mark.parametrize("airframe", AIRFRAMES)
def test_slow_motors_no_fault_command_not_pinned(registry, airframe, tau_m):
    sc, out = fly(registry, f"family-{airframe}-nominal", tau_m)
    share = at_limit(sc, out)
    print(f"{airframe}, τ_m = {tau_m} s, no fault: at the limit {100 * share:.2f} % of the time")
    assert bounded(out), f"{airframe}, τ_m = {tau_m} s: not bounded"
    assert share < PINNED, f"{airframe}, τ_m = {tau_m} s: at the limit {100 * share:.1f} % of the time"


@pytest.mark.parametrize("tau_m", MOTORS)
@pytest.mark.parametrize("airframe", AIRFRAMES)
def test_slow_motors_30_percent_rotor_loss_bounded(registry, airframe, tau_m):
    sc, out = fly(registry, f"family-{airframe}-rotor30", tau_m)
    eff = sc["plant"]["rotors"]["effectiveness"]
    assert min(eff) == pytest.approx(0.7), "no 30 % rotor loss in the run"
    share = at_limit(sc, out)
    print(f"{airframe}, τ_m = {tau_m} s, 30 % loss: at the limit {100 * share:.2f} % of the time")
    assert bounded(out), f"{airframe}, τ_m = {tau_m} s, 30 % rotor loss: not bounded"
