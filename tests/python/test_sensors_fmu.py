"""Real sensors through the FMUs, as a user sets them up: QuadrotorPlant.fmu with its sensor
model on (gyro white noise 0.01 rad/s and attitude-estimate noise 0.002 rad, 1 σ per 1 ms
step), connected by name to a controller FMU set from its defaults plus the vehicle's values
(moment limits about hover, nominal inertia, motor time constant). The plant's `roll`..`r`
outputs are the measured signals, so connect-by-name gives them to the controller; the
truth (`roll_true`..) is what the figures judge.

Claims:
- the hardened law on the 50 ms and 80 ms family airframes (small, lee): every axis's
  command varies by less than 5 limits per second and sits at its limit < 5 % of the time;
- a 1.5 rad heading step settles (2 %) within 1.5× the least time the yaw authority allows,
  with `reference_limited_z` never set; with `hardened_yaw_bound` the reference is cut and
  the output says so;
- each refusal of an unset vehicle reaches the FMI log naming the parameter or input;
- the PID from its defaults plus the vehicle's values, the motor time constant included,
  stays bounded on the 30 g airframe with 72 ms motors.
"""

import json

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cosim import CoSim, FmuError, FMU_DIR, Unit
from test_hardened_fmu import start_values
from test_hardened_motor_lag_fmu import bounded, ftc, law_value

NOISE = {"gyro_noise": 0.01, "attitude_noise": 0.002, "sensor_seed": 11}
VARIATION = 5.0  # limits per second, per axis
PINNED = 0.05  # at the limit more than 5 % of the time is pinned


def vehicle(sc, tau_m):
    """What a user states about the vehicle: limits, inertia, motor time constant."""
    v = sc["controller"]["params"]
    ctrl = {"actuator_time_constant": tau_m}
    for i, a in enumerate("xyz"):
        ctrl[f"moment_limit_{a}"] = v["moment_limit"][i]
        ctrl[f"nominal_inertia_{a}"] = v["nominal_inertia"][i]
    return ctrl


def plant_of(sc, tau_m, sensors=True):
    plant = sc["plant"]
    plant["rotors"]["time_constant"] = tau_m
    if sensors:
        plant["sensors"].update(
            {"gyro_noise": 0.01, "attitude_noise": 0.002, "seed": NOISE["sensor_seed"]}
        )
    return plant


def variation(out, lim):
    """Σ|Δτᵢ|/(uᵢ T) per axis over the run (the core's metrics::command_variation)."""
    span = out["time"][-1] - out["time"][0]
    return [
        float(np.sum(np.abs(np.diff(out[m]))) / (lim[i] * span))
        for i, m in enumerate(("Mx_cmd", "My_cmd", "Mz_cmd"))
    ]


def at_limit(out, lim):
    return [float(np.mean(np.abs(out[m]) >= 0.999 * lim[i])) for i, m in enumerate(("Mx_cmd", "My_cmd", "Mz_cmd"))]


def fly_hardened(registry, airframe, tau_m, ctrl_extra=None):
    sc = json.loads(ftc("show", f"family-{airframe}-nominal"))
    ctrl = {"law": law_value("hardened"), **vehicle(sc, tau_m), **(ctrl_extra or {})}
    with CoSim("FtcController") as sim:
        sim.set("QuadrotorPlant", **start_values(registry["plant"], plant_of(sc, tau_m)))
        sim.set("FtcController", **ctrl)
        out = sim.run(stop=sc["duration"], step=sc["step"])
    return sc, out


@pytest.mark.parametrize("tau_m", [0.05, 0.08])
@pytest.mark.parametrize("airframe", ["small", "lee"])
def test_sensor_noise_hardened_command_is_smooth(registry, airframe, tau_m):
    sc, out = fly_hardened(registry, airframe, tau_m)
    lim = sc["controller"]["params"]["moment_limit"]
    var, pinned = variation(out, lim), at_limit(out, lim)
    print(f"{airframe}, τ_m = {tau_m} s, noise: variation {var} 1/s, at the limit {pinned}")
    assert bounded(out)
    assert not np.allclose(out["roll"], out["roll_measured"]), "the sensors are not on"
    assert max(var) < VARIATION, f"{airframe}, {tau_m} s: variation {var}"
    assert max(pinned) < PINNED, f"{airframe}, {tau_m} s: at the limit {pinned}"


def heading_step(registry, bound):
    """crazyflie (its own 12.5 ms motors), level, a 1.5 rad heading step at 1 s."""
    sc = json.loads(ftc("show", "family-crazyflie-roll-step"))
    tau_m = sc["plant"]["rotors"]["time_constant"]
    plant = plant_of(sc, tau_m, sensors=False)
    plant["initial_attitude"] = [0.0, 0.0, 0.0]
    plant["disturbance"]["scale"] = 0.0
    ctrl = {"law": law_value("hardened"), **vehicle(sc, tau_m), "hardened_yaw_bound": bound}
    ref = {"roll_kind": 1, "roll_initial": 0.0, "pitch_kind": 1, "pitch_initial": 0.0,
           "yaw_kind": 2, "yaw_initial": 0.0, "yaw_step_count": 1, "yaw_step_time_1": 1.0,
           "yaw_step_value_1": 1.5}
    with CoSim("FtcController") as sim:
        sim.set("QuadrotorPlant", **start_values(registry["plant"], plant))
        sim.set("FtcController", **ctrl)
        sim.set("AttitudeReference", **ref)
        out = sim.run(stop=6.0, step=sc["step"], booleans=True)
    # α_z = u_z/J_z, the angular-acceleration authority `ftc airframe check` prints.
    v = sc["controller"]["params"]
    return out, v["moment_limit"][2] / v["nominal_inertia"][2]


def test_heading_step_settles_and_is_not_limited(registry):
    out, alpha = heading_step(registry, bound=False)
    least = 2.0 * np.sqrt(1.5 / alpha)
    t, yaw = out["time"], out["yaw"]
    outside = t[(t >= 1.0) & (np.abs(yaw - 1.5) > 0.02 * 1.5)]
    settle = (outside[-1] if len(outside) else 1.0) - 1.0
    print(f"1.5 rad heading step: settled in {settle:.3f} s, least {least:.3f} s")
    assert settle <= 1.5 * least, f"{settle} s > 1.5 × {least} s"
    assert not out["reference_limited_z"].any()
    roll_pitch = max(np.sqrt(np.mean(out["roll"] ** 2)), np.sqrt(np.mean(out["pitch"] ** 2)))
    assert roll_pitch < 0.01, f"roll/pitch RMS {roll_pitch} during the turn"


def test_heading_step_with_the_yaw_bound_is_limited_and_says_so(registry):
    out, _ = heading_step(registry, bound=True)
    after = out["time"] >= 1.0
    assert out["reference_limited_z"][after].all(), "the cut reference was not reported"
    assert abs(out["yaw"][-1] - 1.5) > 1.0, "with the bound the heading should stay near 0"


def refused(controller, params, steps=1, allocated=False):
    """Instantiate, set `params`, initialize and step; the FmuError raised (or None)."""
    u = Unit(controller, FMU_DIR)
    try:
        u.set(**params)
        if allocated:
            u.set(Mx_allocated=0.0)
        fmu = u.fmu
        u.check(fmu.fmi2SetupExperiment(fmu.component, 0, 0.0, 0.0, 0, 1.0), "setupExperiment")
        u.check(fmu.fmi2EnterInitializationMode(fmu.component), "enterInitializationMode")
        u.check(fmu.fmi2ExitInitializationMode(fmu.component), "exitInitializationMode")
        for k in range(steps):
            u.do_step(k * 1e-3, 1e-3)
    except (FmuError, FMICallException):
        return " ".join(m[-1] for m in u.messages)
    finally:
        u.free()
    return None


def test_hardened_refuses_an_unset_inertia_through_the_fmu():
    log = refused("FtcController", {"law": law_value("hardened"), "moment_limit_x": 1.0,
                                    "moment_limit_y": 1.0, "moment_limit_z": 0.1,
                                    "actuator_time_constant": 0.02})
    assert log is not None and "nominal_inertia_x" in log, log


def test_hardened_refuses_an_unset_motor_time_constant_through_the_fmu():
    base = {"law": law_value("hardened"), "moment_limit_x": 1.0, "moment_limit_y": 1.0,
            "moment_limit_z": 0.1, "nominal_inertia_x": 0.01, "nominal_inertia_y": 0.01,
            "nominal_inertia_z": 0.02}
    log = refused("FtcController", base)
    assert log is not None and "actuator_time_constant" in log and "ideal_actuators" in log, log
    assert refused("FtcController", {**base, "ideal_actuators": True}) is None


def test_saturation_feedback_without_its_inputs_is_refused_naming_them():
    params = {"law": law_value("hardened"), "moment_limit_x": 1.0, "moment_limit_y": 1.0,
              "moment_limit_z": 0.1, "nominal_inertia_x": 0.01, "nominal_inertia_y": 0.01,
              "nominal_inertia_z": 0.02, "actuator_time_constant": 0.02,
              "hardened_saturation_feedback": True, "hardened_anti_windup": True}
    log = refused("FtcController", params)
    assert log is not None and "Mx_allocated" in log, log
    # Connected (set once), the same FMU steps.
    assert refused("FtcController", params, steps=3, allocated=True) is None


def test_pid_defaults_with_the_motor_time_constant_stay_bounded_on_72_ms_motors(registry):
    sc = json.loads(ftc("show", "family-crazyflie-nominal"))
    plant = plant_of(sc, 0.072, sensors=True)
    v = sc["controller"]["params"]
    ctrl = {"actuator_time_constant": 0.072}
    for i, a in enumerate("xyz"):
        ctrl[f"moment_limit_{a}"] = v["moment_limit"][i]
        ctrl[f"inertia_{a * 2}"] = v["nominal_inertia"][i]
    plant["disturbance"]["scale"] = 0.0
    with CoSim("PidController") as sim:
        sim.set("QuadrotorPlant", **start_values(registry["plant"], plant))
        sim.set("PidController", **ctrl)
        out = sim.run(stop=sc["duration"], step=sc["step"])
    err = max(np.sqrt(np.mean((out[a] - out[a + "_ref"]) ** 2)) for a in ("roll", "pitch", "yaw"))
    print(f"PID, crazyflie, 72 ms motors, noise: RMS error {err:.4f} rad")
    assert bounded(out)
    assert err < 0.05, f"RMS error {err}"
