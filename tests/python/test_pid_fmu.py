"""PidController.fmu as users meet it: its closed loop through fmpy (FMI 2.0 and 3.0) equals
the native `ftc simulate pid-case2` run to 1e-12 in every channel, and 20 bad calls are each
refused with fmi2Error and a logged message naming the call or the variable, the instance
carrying on."""

import ctypes
import os
import subprocess

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import CASE2_OFFSET, ROOT, load_csv
from cosim import FMU_DIR, Unit, run_case

ERROR = 3
TOL = 1e-12


@pytest.fixture(scope="module")
def native_pid(tmp_path_factory):
    out = tmp_path_factory.mktemp("native-pid") / "run.csv"
    subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", "simulate", "pid-case2", "--out", str(out)], cwd=ROOT, check=True, capture_output=True)
    return load_csv(out)


def worst_against_native(fmu, nat):
    assert np.array_equal(fmu["time"], nat["time"])
    worst = {}
    for k, v in fmu.items():
        if k.startswith("rate_setpoint_"):
            continue  # not a native channel
        # The native log holds the integrator as -dist_est (the moment it holds against d).
        ref = -nat["dist_est_" + k[-1]] if k.startswith("integrator_") else nat[k]
        assert np.all(np.isfinite(v)), k
        worst[k] = float(np.max(np.abs(v - ref)))
    return worst


@pytest.mark.parametrize("fmi", [2, 3])
def test_pid_closed_loop_equals_native(native_pid, fmi):
    out = run_case("PidController", plant={"com_offset_x": CASE2_OFFSET}, fmi=fmi)
    assert np.max(np.abs(out["Mx_cmd"])) > 0.1  # the controller acts
    assert np.max(np.abs(out["integrator_y"])) > 0.1  # and integrates against d
    worst = worst_against_native(out, native_pid)
    bad = {k: e for k, e in worst.items() if not e <= TOL}
    assert not bad, f"channels differ from the native run by more than {TOL}: {bad}"


@pytest.fixture
def pid():
    u = Unit("PidController", FMU_DIR)
    yield u
    u.free()


def vr(u, name):
    return u.vars[name].valueReference


def init(u):
    u.fmu.setupExperiment(startTime=0.0, stopTime=30.0)
    u.fmu.enterInitializationMode()
    u.fmu.exitInitializationMode()


def refused(u, fn, *words):
    n = len(u.messages)
    with pytest.raises(FMICallException) as e:
        fn()
    assert e.value.status == ERROR
    assert len(u.messages) > n, "no message was logged"
    _, status, category, text = u.messages[-1]
    assert status == ERROR and category == "logStatusError"
    for w in words:
        assert w in text, text
    return 1


def test_twenty_bad_calls_are_refused_and_the_instance_carries_on(pid):
    f = pid.fmu
    c = f.component
    n = 0
    # Before initialization.
    n += refused(pid, lambda: f.doStep(0.0, 1e-3), "fmi2DoStep", "illegal call sequence")
    n += refused(pid, lambda: f.exitInitializationMode(), "fmi2ExitInitializationMode", "illegal call sequence")
    n += refused(pid, lambda: f.getReal([0]), "fmi2GetReal", "illegal call sequence")
    # Out-of-range parameters, each named with its range.
    n += refused(pid, lambda: f.setReal([vr(pid, "rate_p_x")], [-1.0]), "`rate_p_x`", "(0, 100000]")
    n += refused(pid, lambda: f.setReal([vr(pid, "integrator_limit")], [1.5]), "`integrator_limit`", "[0, 1]")
    n += refused(pid, lambda: f.setReal([vr(pid, "derivative_cutoff")], [0.0]), "`derivative_cutoff`", "(0, 100000]")
    n += refused(pid, lambda: f.setReal([vr(pid, "moment_limit_z")], [float("inf")]), "`moment_limit_z`")
    n += refused(pid, lambda: f.setReal([vr(pid, "sample_time")], [0.0]), "`sample_time`", "(0, 1]")
    n += refused(pid, lambda: f.setDebugLogging(True, ["logNonsense"]), "unknown log category `logNonsense`")
    # A combination only the whole set can check: J* not positive definite, at exit init.
    f.setReal([vr(pid, "inertia_xy")], [1.0])
    f.setupExperiment(startTime=0.0, stopTime=30.0)
    f.enterInitializationMode()
    n += refused(pid, lambda: f.exitInitializationMode(), "fmi2ExitInitializationMode", "`inertia`", "positive definite")
    f.setReal([vr(pid, "inertia_xy")], [0.0])
    f.exitInitializationMode()
    # Initialized.
    n += refused(pid, lambda: f.setupExperiment(startTime=0.0), "fmi2SetupExperiment", "illegal call sequence")
    n += refused(pid, lambda: f.setReal([vr(pid, "rate_p_x")], [2.0]), "fmi2SetReal", "variability fixed")
    n += refused(pid, lambda: f.setReal([vr(pid, "Mx")], [1.0]), "Mx", "causality output")
    n += refused(pid, lambda: f.setReal([vr(pid, "roll")], [float("nan")]), "`roll`", "not finite")
    n += refused(pid, lambda: f.setReal([vr(pid, "q")], [float("inf")]), "`q`", "not finite")
    nvars = len(pid.vars)
    n += refused(pid, lambda: f.getReal([9999]), "unknown value reference 9999", f"0..{nvars - 1}")
    n += refused(pid, lambda: f.getInteger([vr(pid, "roll")]), "`roll`", "not Integer")
    n += refused(pid, lambda: f.doStep(0.5, 1e-3), "currentCommunicationPoint = 0.5")
    n += refused(pid, lambda: f.doStep(0.0, 0.0), "communicationStepSize = 0")
    fn = f.dll.fmi2SetTime
    fn.restype = ctypes.c_int
    assert fn(ctypes.c_void_p(c), ctypes.c_double(0.0)) == ERROR
    assert "fmi2SetTime" in pid.messages[-1][3] and "Co-Simulation-only" in pid.messages[-1][3]
    n += 1
    assert n == 20
    # The instance still works after every refusal.
    f.setReal([vr(pid, "roll")], [0.05])
    f.doStep(0.0, 1e-3)
    mx = f.getReal([vr(pid, "Mx")])[0]
    assert np.isfinite(mx) and mx < 0.0  # rolled right: a left moment
    assert os.path.exists(os.path.join(FMU_DIR, "PidController.fmu"))
