"""QuadrotorPlant.fmu in rotor-level mode, as users meet it: fmpy's master and the
native simulator must agree bit for bit, and a rotor loss acts at its onset, not before."""

import json
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, fmu_path, load_csv
from cosim import CoSim, FmuError, Unit, FMU_DIR

G = 9.80665  # the core's standard gravity (crates/ftc-core/src/inertia.rs)

# A rotor-level run of the paper's vehicle (the plant's default rotor data: the `lee`
# airframe), rotor 1 losing 30 % at 3.2 s, a 1 % paper disturbance, a CoM shift at 10 s.
SCENARIO = {
    "name": "rotor-level-equality",
    "duration": 12.0,
    "plant": {
        "rotor_level": True,
        "com_offset": [0.03, 0.0, 0.0],
        "disturbance": {"scale": 0.01},
        "rotors": {"effectiveness": [0.7, 1.0, 1.0, 1.0], "effectiveness_time": [3.2, 0.0, 0.0, 0.0]},
    },
}
FMU_PLANT = {
    "rotor_level": True,
    "com_offset_x": 0.03,
    "disturbance_scale": 0.01,
    "rotor_effectiveness_1": 0.7,
    "rotor_fault_time_1": 3.2,
}


@pytest.fixture(scope="module")
def native_rotor_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("rotor")
    (d / "s.json").write_text(json.dumps(SCENARIO))
    out = d / "run.csv"
    subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", "simulate", str(d / "s.json"), "--out", str(out)], cwd=ROOT, check=True, capture_output=True)
    return load_csv(out)


def test_rotor_level_closed_loop_is_the_native_one_bit_for_bit(native_rotor_run):
    nat = native_rotor_run
    with CoSim("FtcController") as sim:
        sim.set("QuadrotorPlant", **FMU_PLANT)
        fmu = sim.run(stop=SCENARIO["duration"], step=1e-3)
    assert np.array_equal(fmu["time"], nat["time"])
    differ = [k for k, v in fmu.items() if not np.array_equal(v, nat[k])]
    assert not differ, f"channels not bit-identical to the native run: {differ}"
    # The run must exercise the rotors: the applied moments differ from the commands.
    assert np.max(np.abs(nat["Mx"] - nat["Mx_cmd"])) > 1e-6


def test_rotor_loss_acts_at_its_onset_and_not_before():
    # Zero moments, no lag, no disturbance: every rotor carries m g / 4 until rotor 3 loses
    # 40 % at 0.25 s; from then on it carries 0.6 of that, and the others are unchanged.
    start = {"rotor_level": True, "motor_time_constant": 0.0, "rotor_effectiveness_3": 0.6, "rotor_fault_time_3": 0.25,
             "disturbance_scale": 0.0, "com_offset_time": 100.0, "initial_roll": 0.0, "initial_pitch": 0.0, "initial_yaw": 0.0}
    out = ["rotor_thrust_1", "rotor_thrust_3", "Mx_applied", "roll"]
    res = simulate_fmu(fmu_path("QuadrotorPlant"), start_time=0.0, stop_time=0.5, step_size=1e-3, output_interval=1e-3, start_values=start, output=out)
    t = res["time"]
    hover = 4.34 * G / 4
    # An output at t reports the step that ended at t: the step [0.249, 0.25] is healthy.
    before, after = t < 0.25 + 1e-9, t > 0.25 + 1e-9
    np.testing.assert_allclose(res["rotor_thrust_3"][before], hover, rtol=1e-12)
    np.testing.assert_allclose(res["rotor_thrust_3"][after], 0.6 * hover, rtol=1e-12)
    np.testing.assert_allclose(res["rotor_thrust_1"], hover, rtol=1e-12)
    assert np.all(res["roll"][before] == 0.0)
    # Front-left rotor 3 weakens: the vehicle rolls left (negative roll).
    assert res["Mx_applied"][-1] < 0 and res["roll"][-1] < 0


def test_non_finite_command_is_refused_with_the_state_kept():
    # fmi2SetReal refuses the NaN (the input keeps its value), so the step that follows
    # uses the last finite command and the outputs before it are untouched.
    from fmpy.fmi1 import FMICallException
    u = Unit("QuadrotorPlant", FMU_DIR)
    try:
        u.set(rotor_level=True)
        for call in (u.fmu.fmi2SetupExperiment(u.fmu.component, 0, 0.0, 0.0, 0, 0.0), u.fmu.fmi2EnterInitializationMode(u.fmu.component), u.fmu.fmi2ExitInitializationMode(u.fmu.component)):
            u.check(call, "init")
        u.set(My=0.01)
        u.do_step(0.0, 1e-3)
        u.read_outputs()
        kept = u.out.copy()
        with pytest.raises((FmuError, FMICallException)):
            u.set(My=float("nan"))
        assert any("My" in m[3] for m in u.messages), u.messages
        u.read_outputs()
        assert np.array_equal(u.out, kept)
        u.do_step(1e-3, 1e-3)
        u.read_outputs()
        assert np.all(np.isfinite(u.out))
    finally:
        u.free()
