"""The FMUs as users meet them: validated by fmpy, co-simulated by an fmpy master and
compared with the native simulator, simulated alone with an input table."""

import ctypes

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import CASE1, CASE2_OFFSET, NAMES, fmu_path
from cosim import CoSim, run_case

# Same time grid, same order of operations, same code: the FMU loop must reproduce the
# native loop to rounding. 1e-9 is the acceptance bound (observed: exactly 0).
TOL = 1e-9


@pytest.mark.parametrize("name", NAMES)
def test_validate_fmu_reports_nothing(name):
    assert validate_fmu(fmu_path(name)) == []


def assert_matches(fmu, nat):
    assert len(fmu["time"]) == len(nat["time"])
    assert np.array_equal(fmu["time"], nat["time"])
    worst = {}
    for k, v in fmu.items():
        assert k in nat, k
        assert np.all(np.isfinite(v)), k
        worst[k] = float(np.max(np.abs(v - nat[k])))
    bad = {k: e for k, e in worst.items() if not e <= TOL}
    assert not bad, f"channels differ from the native run by more than {TOL}: {bad}"


@pytest.mark.parametrize("preset,dx", CASE1)
def test_paper_case1_matches_native(native, preset, dx):
    out = run_case("FtcController", plant={"com_offset_x": dx})
    assert_matches(out, native[preset])


@pytest.mark.parametrize(
    "preset,controller,ctrl",
    [
        ("paper-case2-constrained", "FtcController", None),
        ("paper-case2-unconstrained", "FtcController", {"constraint_enabled": False}),
        ("paper-case2-smc-ndo", "SmcNdoController", None),
    ],
)
def test_paper_case2_matches_native(native, preset, controller, ctrl):
    out = run_case(controller, plant={"com_offset_x": CASE2_OFFSET}, ctrl=ctrl)
    assert_matches(out, native[preset])


def test_plant_alone_with_input_table():
    # Pure roll from rest with faults, offset and disturbance off: J11 ṗ = Mx, so
    # p(t) = Mx t / J11 and φ(t) = Mx t² / (2 J11); RK4 is exact for this polynomial.
    j11, mx = 0.0820, 0.082
    inp = np.array([(0.0, mx, 0.0, 0.0), (2.0, mx, 0.0, 0.0)], dtype=[("time", np.float64), ("Mx", np.float64), ("My", np.float64), ("Mz", np.float64)])
    start = {"disturbance_scale": 0.0, "initial_roll": 0.0, "initial_pitch": 0.0, "initial_yaw": 0.0, "fault_time": 100.0, "com_offset_time": 100.0}
    res = simulate_fmu(fmu_path("QuadrotorPlant"), start_time=0.0, stop_time=1.0, step_size=1e-3, output_interval=1e-3, input=inp, start_values=start, output=["roll", "p", "pitch", "Mx_applied"])
    t = res["time"]
    assert t[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(res["p"], mx * t / j11, rtol=0, atol=1e-12)
    np.testing.assert_allclose(res["roll"], mx * t**2 / (2 * j11), rtol=0, atol=1e-12)
    assert np.all(res["pitch"] == 0.0)
    np.testing.assert_allclose(res["Mx_applied"][1:], mx, rtol=0, atol=1e-15)


def test_variable_communication_steps_follow_the_clock():
    # Steps of 0.5 ms and 1.5 ms alternate; the run stays finite and time-consistent.
    with CoSim() as sim:
        sim.initialize(0.0, 2.0)
        t = 0.0
        for k in range(1000):
            h = 0.0005 if k % 2 == 0 else 0.0015
            sim.step(t, h)
            t += h
        ctrl = sim.units["controller"]
        assert np.all(np.isfinite(ctrl.out))
        for u in sim.units.values():
            v = ctypes.c_double()
            assert u.fmu.fmi2GetRealStatus(u.fmu.component, 2, ctypes.byref(v)) == 0  # fmi2LastSuccessfulTime
            assert v.value == pytest.approx(t, abs=1e-12)
