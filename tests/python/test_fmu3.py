"""The FMI 3.0 FMUs (target/fmu/fmi3/) as users meet them through fmpy: validated, run in
closed loop with FMU3Slave against the FMI 2.0 loop, the controllers driven through
FMU3ScheduledExecution, FMU states serialized and restored, terminals read."""

import ctypes
import os
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from lxml import etree
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3ScheduledExecution, FMU3Slave, fmi3IntervalQualifier
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, NAMES
from cosim import CoSim, run_case

FMU3_DIR = os.path.join(FMU_DIR, "fmi3")
CONTROLLERS = ["FtcController", "SmcNdoController", "PidController"]
# The bound. The loops run the same code on the same time grid; observed: exactly 0.
TOL = 1e-12
INTERVAL_CHANGED = 2  # fmi3IntervalChanged


def fmu3(name):
    return os.path.join(FMU3_DIR, name + ".fmu")


def worst(a, b):
    """Largest difference over every channel of two runs (same keys, same grid)."""
    assert a.keys() == b.keys()
    assert np.array_equal(a["time"], b["time"])
    return max(float(np.max(np.abs(a[k] - b[k]))) for k in a)


@pytest.mark.parametrize("name", NAMES)
def test_validate_fmu3_reports_nothing(name):
    assert validate_fmu(fmu3(name)) == []


@pytest.mark.parametrize("name", NAMES)
def test_fmi3_description_matches_fmi2_names_units_and_starts(name):
    v2 = {v.name: v for v in read_model_description(os.path.join(FMU_DIR, name + ".fmu")).modelVariables}
    md3 = read_model_description(fmu3(name))
    v3 = {v.name: v for v in md3.modelVariables}
    assert md3.fmiVersion == "3.0"
    assert set(v3) - set(v2) == ({"time", "sample_clock"} if name in CONTROLLERS else {"time"})
    type3 = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "Enumeration": "Enumeration"}
    for n, a in v2.items():
        b = v3[n]
        assert (b.valueReference, b.causality, b.variability, b.unit) == (a.valueReference, a.causality, a.variability, a.unit), n
        assert b.type == type3[a.type], n
        assert (b.start is None) == (a.start is None), n
        if a.start is not None and a.type == "Real":
            assert float(b.start) == float(a.start), n


@pytest.fixture(scope="module")
def fmi2_runs():
    """The FMI 2.0 closed loops the FMI 3.0 ones must equal: Case 1 at −4 cm (30 s) with the
    FTC, Case 2 (10 s) with SMC+NDO and with the PID."""
    return {
        "FtcController": run_case("FtcController", plant={"com_offset_x": -0.04}),
        "SmcNdoController": run_case("SmcNdoController", plant={"com_offset_x": 0.045}, stop=10.0),
        "PidController": run_case("PidController", plant={"com_offset_x": 0.045}, stop=10.0),
    }


def run3(controller, **kw):
    if controller == "FtcController":
        return run_case("FtcController", plant={"com_offset_x": -0.04}, fmi=3, **kw)
    return run_case(controller, plant={"com_offset_x": 0.045}, stop=10.0, fmi=3, **kw)


@pytest.mark.parametrize("controller", CONTROLLERS)
@pytest.mark.parametrize("event_mode", [False, True], ids=["clock-inside-doStep", "clock-in-event-mode"])
def test_fmu3slave_closed_loop_equals_fmi2(fmi2_runs, controller, event_mode):
    out = run3(controller, event_mode=event_mode)
    assert np.max(np.abs(out["Mx_cmd"])) > 0.01  # the controller acts
    assert worst(out, fmi2_runs[controller]) <= TOL


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_scheduled_execution_gives_the_same_moments(fmi2_runs, controller):
    # cosim.UnitSE: the controller's partition is activated by hand at every tick of
    # sample_clock (fmi3ActivateModelPartition), with the inputs set before it.
    out = run3(controller, scheduled=True)
    assert worst(out, fmi2_runs[controller]) <= TOL


def test_scheduled_execution_with_coarse_steps_ticks_every_sample():
    # A 10 ms communication step holds 10 ticks of the 1 ms clock: the master activates the
    # partition 10 times, as the FMI 2.0 FMU substeps 10 times with the inputs held.
    a = run_case("FtcController", plant={"com_offset_x": 0.03}, stop=5.0, step=0.01)
    b = run_case("FtcController", plant={"com_offset_x": 0.03}, stop=5.0, step=0.01, fmi=3, scheduled=True)
    assert worst(a, b) <= TOL


def scheduled(name, **start):
    md = read_model_description(fmu3(name))
    fmu = FMU3ScheduledExecution(guid=md.guid, unzipDirectory=extract(fmu3(name)), modelIdentifier=md.scheduledExecution.modelIdentifier, instanceName="se")
    fmu.instantiate()
    vars_ = {v.name: v for v in md.modelVariables}
    fmu.enterInitializationMode(startTime=0.0, stopTime=10.0)
    for k, x in start.items():
        fmu.setFloat64([vars_[k].valueReference], [x])
    return fmu, vars_


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_clock_interval_is_the_sample_time_parameter(controller):
    for st in (0.001, 0.0025):
        fmu, v = scheduled(controller, sample_time=st)
        vr = (ctypes.c_uint32 * 1)(v["sample_clock"].valueReference)
        out, q, shift = (ctypes.c_double * 1)(), (fmi3IntervalQualifier * 1)(), (ctypes.c_double * 1)(7.0)
        fmu.getIntervalDecimal(vr, out, q)
        fmu.getShiftDecimal(vr, shift)
        assert (out[0], q[0], shift[0]) == (st, INTERVAL_CHANGED, 0.0)
        fmu.exitInitializationMode()
        fmu.terminate()
        fmu.freeInstance()


def test_activation_time_may_not_go_back():
    fmu, v = scheduled("FtcController")
    fmu.exitInitializationMode()
    clock = v["sample_clock"].valueReference
    fmu.activateModelPartition(clock, 0.0)
    fmu.activateModelPartition(clock, 0.001)
    with pytest.raises(FMICallException, match="fmi3ActivateModelPartition"):
        fmu.activateModelPartition(clock, 0.0005)
    with pytest.raises(FMICallException):
        fmu.activateModelPartition(v["Mx"].valueReference, 0.002)  # not a clock
    fmu.freeInstance()


@pytest.mark.parametrize("name", ["QuadrotorPlant", "AttitudeReference"])
def test_unclocked_fmus_refuse_event_mode_and_scheduled_execution(name):
    md = read_model_description(fmu3(name))
    assert md.scheduledExecution is None
    d = extract(fmu3(name))
    msgs = []
    log = lambda env, status, cat, msg: msgs.append(msg.decode())  # noqa: E731
    with pytest.raises(Exception, match="Failed to instantiate"):
        FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=name, instanceName="x").instantiate(eventModeUsed=True, logMessage=log)
    with pytest.raises(Exception, match="Failed to instantiate"):
        FMU3ScheduledExecution(guid=md.guid, unzipDirectory=d, modelIdentifier=name, instanceName="x").instantiate(logMessage=log)
    assert any("hasEventMode = false" in m for m in msgs)
    assert any("no Scheduled Execution interface" in m for m in msgs)


def test_fmi2_guid_is_refused_by_fmi3_instantiate():
    md2 = read_model_description(os.path.join(FMU_DIR, "FtcController.fmu"))
    msgs = []
    fmu = FMU3Slave(guid=md2.guid, unzipDirectory=extract(fmu3("FtcController")), modelIdentifier="FtcController", instanceName="x")
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(logMessage=lambda env, status, cat, msg: msgs.append(msg.decode()))
    assert any("instantiationToken" in m for m in msgs)


def record(sim, t0, n, h):
    """n steps from t0; the controller's outputs and the plant's attitude after each."""
    c, p = sim.units["controller"], sim.units["plant"]
    rows = []
    for k in range(n):
        sim.step(t0 + k * h, h)
        rows.append(np.concatenate([c.out, p.out]))
    return np.array(rows)


@pytest.mark.parametrize("mode", ["co-simulation", "scheduled"])
def test_serialized_fmu_state_restores_a_bit_identical_continuation(mode):
    h, k = 1e-3, 2000
    kw = dict(fmi=3, scheduled=(mode == "scheduled"))
    with CoSim("FtcController", **kw) as sim:
        sim.set("QuadrotorPlant", com_offset_x=0.045)
        sim.initialize(0.0, 30.0)
        record(sim, 0.0, k, h)  # past the fault at 1 s: adaptive states away from their start
        saved = {}
        for role, u in sim.units.items():
            s = u.fmu.getFMUState()
            saved[role] = (u.fmu.serializeFMUState(s), getattr(u, "ticks", None), getattr(u, "start", None), getattr(u, "period", None))
            u.fmu.freeFMUState(s)
        first = record(sim, k * h, k, h)
    # A second set of instances, never stepped, takes the serialized states and continues.
    with CoSim("FtcController", **kw) as sim:
        sim.initialize(0.0, 30.0)
        for role, u in sim.units.items():
            data, ticks, start, period = saved[role]
            s = u.fmu.deserializeFMUState(data)
            u.fmu.setFMUState(s)
            u.fmu.freeFMUState(s)
            if ticks is not None:
                u.ticks, u.start, u.period = ticks, start, period
            u.read_outputs()
        second = record(sim, k * h, k, h)
    assert first.shape == second.shape and np.all(np.isfinite(first))
    assert np.array_equal(first, second)
    assert np.max(np.abs(first[:, 0])) > 0.01


def test_fmi2_serialized_state_is_refused_by_the_fmi3_fmu():
    with CoSim("FtcController") as sim2, CoSim("FtcController", fmi=3) as sim3:
        sim2.initialize(0.0, 1.0)
        sim3.initialize(0.0, 1.0)
        f2 = sim2.units["controller"].fmu
        s = f2.getFMUState()
        data = f2.serializeFMUState(s)
        u3 = sim3.units["controller"]
        with pytest.raises(FMICallException, match="fmi3DeserializeFMUState"):
            u3.fmu.deserializeFMUState(data)
        assert any(b"GUID" in m or b"token" in m or b"does not match" in m for _, _, m in u3.messages)


def terminals(name):
    with zipfile.ZipFile(fmu3(name)) as z:
        text = z.read("terminalsAndIcons/terminalsAndIcons.xml")
    # The standard's schema, as fmpy ships it (validate_fmu does not read this file).
    schema = etree.XMLSchema(file=os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi3", "fmi3TerminalsAndIcons.xsd"))
    doc = etree.fromstring(text)
    assert schema.validate(doc), [str(e) for e in schema.error_log]
    root = ET.fromstring(text)
    assert root.tag == "fmiTerminalsAndIcons" and root.get("fmiVersion") == "3.0"
    return {t.get("name"): t for t in root.iter("Terminal")}


def test_terminals_connect_controller_plant_and_reference():
    md = {n: {v.name: v for v in read_model_description(fmu3(n)).modelVariables} for n in NAMES}
    want = {
        "FtcController": {"attitude_measurement": "input", "attitude_reference": "input", "moment_command": "output"},
        "SmcNdoController": {"attitude_measurement": "input", "attitude_reference": "input", "moment_command": "output"},
        "PidController": {"attitude_measurement": "input", "attitude_reference": "input", "moment_command": "output"},
        "QuadrotorPlant": {"attitude_measurement": "output", "moment_command": "input"},
        "AttitudeReference": {"attitude_reference": "output"},
    }
    members = {}
    for name, terms in want.items():
        found = terminals(name)
        assert set(found) == set(terms), name
        for tname, causality in terms.items():
            t = found[tname]
            assert t.get("matchingRule") == "plug"
            m = [(e.get("memberName"), e.get("variableName"), e.get("variableKind")) for e in t.iter("TerminalMemberVariable")]
            for _member, var, kind in m:
                assert kind == "signal"
                assert md[name][var].causality == causality, (name, var)
            # plug: the other side of the connection has every member under the same name
            members.setdefault(tname, set()).add(tuple(x[0] for x in m))
    assert all(len(v) == 1 for v in members.values()), members


def slave(name, **kw):
    md = read_model_description(fmu3(name))
    msgs = []
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu3(name)), modelIdentifier=name, instanceName="api")
    fmu.instantiate(logMessage=lambda env, status, cat, msg: msgs.append(msg.decode()), **kw)
    return fmu, {v.name: v for v in md.modelVariables}, msgs


def test_refused_calls_name_the_call_and_the_variable_and_change_nothing():
    fmu, v, msgs = slave("FtcController")
    fmu.enterInitializationMode(startTime=0.0, stopTime=1.0)
    ka = v["ka"].valueReference
    before = fmu.getFloat64([ka])
    with pytest.raises(FMICallException):
        fmu.setFloat64([ka], [-1.0])
    assert "fmi3SetFloat64" in msgs[-1] and "`ka`" in msgs[-1] and "allowed range" in msgs[-1]
    assert fmu.getFloat64([ka]) == before
    with pytest.raises(FMICallException):
        fmu.getInt32([v["penalty"].valueReference])  # an enumeration: Int64 in FMI 3.0
    assert "fmi3GetInt32" in msgs[-1] and "Enumeration" in msgs[-1]
    assert fmu.getInt64([v["penalty"].valueReference]) == [int(v["penalty"].start)]
    with pytest.raises(FMICallException):
        fmu.doStep(0.0, 1e-3)  # still in the initialization mode
    assert "fmi3DoStep" in msgs[-1] and "illegal call sequence" in msgs[-1]
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setFloat64([v["roll"].valueReference], [float("nan")])
    assert "`roll`" in msgs[-1] and "not finite" in msgs[-1]
    with pytest.raises(FMICallException):
        fmu.setFloat64([v["time"].valueReference], [1.0])
    assert "independent" in msgs[-1]
    fmu.doStep(0.0, 1e-3)
    assert fmu.getFloat64([v["time"].valueReference]) == [1e-3]
    with pytest.raises(FMICallException):
        fmu.enterEventMode()  # instantiated without eventModeUsed
    assert "eventModeUsed" in msgs[-1]
    fmu.reset()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    assert fmu.getFloat64([v["time"].valueReference]) == [0.0]
    fmu.terminate()
    fmu.freeInstance()


def test_unsupported_calls_say_why():
    fmu, v, msgs = slave("QuadrotorPlant")
    fmu.enterInitializationMode(startTime=0.0)  # a get state: the refusal names the type
    with pytest.raises(FMICallException):
        fmu.getFloat32([v["Mx"].valueReference])
    assert "no Float32 variables" in msgs[-1]
    with pytest.raises(FMICallException):
        fmu.enterConfigurationMode()
    assert "not supported" in msgs[-1]
    fmu.freeInstance()
