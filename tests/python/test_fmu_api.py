"""FMI API behaviour: FMU state save/restore/serialize, reset, independent instances, and
refused calls (illegal sequence, unknown value reference, NaN input, out-of-range
parameter, unknown log category, unsupported functions): each returns fmi2Error with a
logged message and the process and the instance carry on."""

import ctypes

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cosim import CoSim, Unit, FMU_DIR

ERROR = 3


def run_span(sim, t0, t1, h=1e-3):
    """Step the loop from t0 to t1; return every Real output of every unit at every step."""
    n = int(round((t1 - t0) / h))
    rows = []
    for k in range(n):
        sim.step(t0 + k * h, h)
        rows.append(np.concatenate([u.out.copy() for u in sim.units.values()]))
    return np.array(rows)


def test_fmu_state_save_restore_and_serialize_are_bit_identical():
    with CoSim() as sim:
        sim.initialize(0.0, 30.0)
        run_span(sim, 0.0, 12.0)
        states = {r: u.fmu.getFMUstate() for r, u in sim.units.items()}
        blobs = {r: u.fmu.serializeFMUstate(states[r]) for r, u in sim.units.items()}
        first = run_span(sim, 12.0, 20.0)
        for r, u in sim.units.items():
            u.fmu.setFMUstate(states[r])
            u.read_outputs()
        second = run_span(sim, 12.0, 20.0)
        assert np.array_equal(first, second)
        # The serialized form restores the same state, also into a fresh FMUstate.
        for r, u in sim.units.items():
            s = u.fmu.deSerializeFMUstate(blobs[r])
            u.fmu.setFMUstate(s)
            u.fmu.freeFMUstate(s)
            u.fmu.freeFMUstate(states[r])
            u.read_outputs()
        third = run_span(sim, 12.0, 20.0)
        assert np.array_equal(first, third)


def test_corrupt_serialized_state_is_refused_and_logged():
    with CoSim() as sim:
        sim.initialize(0.0, 30.0)
        run_span(sim, 0.0, 0.1)
        u = sim.units["controller"]
        s = u.fmu.getFMUstate()
        blob = bytearray(u.fmu.serializeFMUstate(s))
        blob[40] ^= 0xFF
        with pytest.raises(FMICallException) as e:
            u.fmu.deSerializeFMUstate(bytes(blob))
        assert e.value.status == ERROR
        assert "checksum" in u.messages[-1][3]
        # A state of another FMU type is refused by its GUID.
        other = sim.units["plant"].fmu.serializeFMUstate(sim.units["plant"].fmu.getFMUstate())
        with pytest.raises(FMICallException):
            u.fmu.deSerializeFMUstate(other)
        assert "GUID" in u.messages[-1][3]
        run_span(sim, 0.1, 0.2)  # still usable


def test_reset_reproduces_the_first_run():
    with CoSim() as sim:
        sim.set("QuadrotorPlant", com_offset_x=0.03)
        sim.initialize(0.0, 30.0)
        first = run_span(sim, 0.0, 6.0)
        for u in sim.units.values():
            u.fmu.reset()
        sim.units["plant"].set(com_offset_x=0.03)
        sim.initialize(0.0, 30.0)
        second = run_span(sim, 0.0, 6.0)
        assert np.array_equal(first, second)


def test_two_instances_in_one_process_are_independent():
    a_alone = None
    with CoSim() as a:
        a.initialize(0.0, 30.0)
        a_alone = run_span(a, 0.0, 6.0)
    with CoSim() as b:
        b.set("QuadrotorPlant", com_offset_x=0.045)
        b.set("FtcController", ka=3.0)
        b.initialize(0.0, 30.0)
        b_alone = run_span(b, 0.0, 6.0)
    with CoSim() as a, CoSim() as b:
        b.set("QuadrotorPlant", com_offset_x=0.045)
        b.set("FtcController", ka=3.0)
        a.initialize(0.0, 30.0)
        b.initialize(0.0, 30.0)
        ra, rb = [], []
        for k in range(6000):
            t = k * 1e-3
            a.step(t, 1e-3)
            b.step(t, 1e-3)
            ra.append(np.concatenate([u.out.copy() for u in a.units.values()]))
            rb.append(np.concatenate([u.out.copy() for u in b.units.values()]))
    assert np.array_equal(np.array(ra), a_alone)
    assert np.array_equal(np.array(rb), b_alone)
    assert not np.array_equal(a_alone, b_alone)


@pytest.fixture
def ctrl():
    u = Unit("FtcController", FMU_DIR)
    yield u
    u.free()


def vr(u, name):
    return u.vars[name].valueReference


def last(u):
    return u.messages[-1]


def expect_error(u, fn, *words):
    n = len(u.messages)
    with pytest.raises(FMICallException) as e:
        fn()
    assert e.value.status == ERROR
    assert len(u.messages) > n, "no message was logged"
    _, status, category, text = last(u)
    assert status == ERROR and category == "logStatusError"
    for w in words:
        assert w in text, text
    return text


def init(u, stop=30.0):
    u.fmu.setupExperiment(startTime=0.0, stopTime=stop)
    u.fmu.enterInitializationMode()
    u.fmu.exitInitializationMode()


def test_illegal_call_sequences(ctrl):
    f = ctrl.fmu
    expect_error(ctrl, lambda: f.doStep(0.0, 1e-3), "fmi2DoStep", "illegal call sequence", "Instantiated")
    expect_error(ctrl, lambda: f.exitInitializationMode(), "fmi2ExitInitializationMode", "illegal call sequence")
    expect_error(ctrl, lambda: f.getReal([0]), "fmi2GetReal", "illegal call sequence")
    init(ctrl)
    expect_error(ctrl, lambda: f.setupExperiment(startTime=0.0), "fmi2SetupExperiment", "illegal call sequence")
    expect_error(ctrl, lambda: f.setReal([vr(ctrl, "ka")], [2.0]), "fmi2SetReal", "ka", "variability fixed")
    expect_error(ctrl, lambda: f.setReal([vr(ctrl, "Mx")], [1.0]), "Mx", "causality output")
    expect_error(ctrl, lambda: f.doStep(0.5, 1e-3), "currentCommunicationPoint = 0.5")
    expect_error(ctrl, lambda: f.doStep(0.0, 0.0), "communicationStepSize = 0")
    expect_error(ctrl, lambda: f.doStep(0.0, 40.0), "stopTime")
    f.doStep(0.0, 1e-3)  # the instance still works
    f.terminate()
    expect_error(ctrl, lambda: f.doStep(1e-3, 1e-3), "illegal call sequence", "Terminated")
    assert f.getReal([vr(ctrl, "Mx")])[0] == f.getReal([vr(ctrl, "Mx")])[0]


def test_unknown_value_references_and_wrong_types(ctrl):
    init(ctrl)
    f = ctrl.fmu
    n = len(ctrl.vars)
    expect_error(ctrl, lambda: f.getReal([9999]), "unknown value reference 9999", f"0..{n - 1}")
    expect_error(ctrl, lambda: f.setReal([n], [0.0]), f"unknown value reference {n}")
    expect_error(ctrl, lambda: f.getInteger([vr(ctrl, "roll")]), "`roll`", "not Integer")
    expect_error(ctrl, lambda: f.getString([0]), "fmi2GetString")
    f.doStep(0.0, 1e-3)


def test_nan_input_is_refused_and_the_value_kept(ctrl):
    init(ctrl)
    f = ctrl.fmu
    f.setReal([vr(ctrl, "roll")], [0.01])
    expect_error(ctrl, lambda: f.setReal([vr(ctrl, "roll")], [float("nan")]), "`roll`", "not finite")
    expect_error(ctrl, lambda: f.setReal([vr(ctrl, "p")], [float("inf")]), "`p`", "not finite")
    assert f.getReal([vr(ctrl, "roll")])[0] == 0.01
    f.doStep(0.0, 1e-3)
    assert np.isfinite(f.getReal([vr(ctrl, "Mx")])[0])


def test_out_of_range_parameters_are_refused_with_the_range(ctrl):
    f = ctrl.fmu
    expect_error(ctrl, lambda: f.setReal([vr(ctrl, "ka")], [-1.0]), "parameter `ka`", "-1", "allowed range (0, 1000000]")
    expect_error(ctrl, lambda: f.setReal([vr(ctrl, "discount")], [1.5]), "`discount`", "(0, 1)")
    expect_error(ctrl, lambda: f.setInteger([vr(ctrl, "penalty")], [7]), "`penalty`", "PenaltyMode", "1=as_printed")
    # A combination only the whole parameter set can check is refused at exit initialization.
    f.setReal([vr(ctrl, "chi_max"), vr(ctrl, "chi_initial_x")], [1.0, 5.0])
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    expect_error(ctrl, lambda: f.exitInitializationMode(), "fmi2ExitInitializationMode", "chi_initial[0]", "chi_initial_x", "[-1, 1]")
    f.setReal([vr(ctrl, "chi_initial_x")], [0.5])
    f.exitInitializationMode()
    f.doStep(0.0, 1e-3)


def test_plant_rejects_non_positive_definite_inertia():
    u = Unit("QuadrotorPlant", FMU_DIR)
    try:
        u.set(inertia_xy=0.2)
        u.fmu.setupExperiment(startTime=0.0)
        u.fmu.enterInitializationMode()
        expect_error(u, lambda: u.fmu.exitInitializationMode(), "`inertia`", "positive definite")
    finally:
        u.free()


def test_debug_logging_categories(ctrl):
    f = ctrl.fmu
    expect_error(ctrl, lambda: f.setDebugLogging(True, ["logNonsense"]), "unknown log category `logNonsense`", "logEvents", "logAll")
    f.setDebugLogging(True, ["logEvents"])
    n = len(ctrl.messages)
    init(ctrl)
    events = [m for m in ctrl.messages[n:] if m[2] == "logEvents"]
    assert any("initialized" in m[3] for m in events)
    assert all(m[0] == "FtcController" for m in ctrl.messages)


def test_unsupported_calls_return_error_and_say_why(ctrl):
    init(ctrl)
    dll = ctrl.fmu.dll
    c = ctrl.fmu.component
    for name, args, why in [
        ("fmi2SetTime", [ctypes.c_double(0.0)], "Co-Simulation-only"),
        ("fmi2EnterEventMode", [], "Co-Simulation-only"),
        ("fmi2CancelStep", [], "fmi2Pending"),
        ("fmi2GetDirectionalDerivative", [None, ctypes.c_size_t(0), None, ctypes.c_size_t(0), None, None], "providesDirectionalDerivative"),
    ]:
        fn = getattr(dll, name)
        fn.restype = ctypes.c_int
        assert fn(ctypes.c_void_p(c), *args) == ERROR
        assert name in last(ctrl)[3] and why in last(ctrl)[3]
    # Status queries that are provided.
    v = ctypes.c_int(7)
    assert ctrl.fmu.fmi2GetBooleanStatus(c, 3, ctypes.byref(v)) == 0 and v.value == 0
    ctrl.fmu.doStep(0.0, 1e-3)


def test_guid_mismatch_refuses_instantiation():
    from fmpy.fmi2 import FMU2Slave
    from cosim import make_callbacks

    u = Unit("AttitudeReference", FMU_DIR)
    try:
        sink = []
        bad = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=u.unzipdir, modelIdentifier="AttitudeReference", instanceName="bad")
        with pytest.raises(Exception, match="instantiate"):
            bad.instantiate(callbacks=make_callbacks(sink))
        assert sink and "fmuGUID" in sink[-1][3] and "does not match" in sink[-1][3]
    finally:
        u.free()
