"""A third master: ecos (ecospy 0.7.2, requirements.txt), the OSP community's co-simulation
engine. It loads FMUs with fmi4c and ships its CLI `ecos` and libecosc inside the wheel.

* every FMU alone, through the CLI (`ecos simulate --path X.fmu`) and the Python API
  (EcosSimulationStructure), against the project's own fmpy objects stepped alone
  (cosim.Unit / cosim.Unit3);
* examples/system/paper-case1.ssp through both, against test_system's Jacobi reference;
* FMI 3.0: QuadrotorPlant and AttitudeReference alone, and in closed loop with the FMI 2.0
  controller from an SSP file, against fmpy's FMU3Slave in the same schedule. The two FMI 3.0
  controllers abort ecos in fmi4c (docs/fmu.md, "ecos"): that is asserted as the expected
  failure, with the importer's message, so the test turns red once ecos is fixed.

ecos steps the components in parallel (Jacobi, like fmpy's SSP master and libcosim): every FMU
steps from t_k with the connector values of t_k. The tolerance is 1e-12 because the reference
does the same floating-point operations in the same order: any difference is a misread
parameter, connection, time or ordering, never rounding.
"""

import csv
import os
import subprocess
import sys
import zipfile

import numpy as np
import pytest

import ecospy

from test_system import H, ORDER, RECORDED, ROOT, SSP

FMU_DIR = os.path.join(ROOT, "target", "fmu")
FMU3_DIR = os.path.join(FMU_DIR, "fmi3")
ECOS = os.path.join(os.path.dirname(ecospy.__file__), "binaries", "ecos")
NAMES = ["FtcController", "SmcNdoController", "PidController", "QuadrotorPlant", "AttitudeReference"]
CONTROLLERS = ["FtcController", "SmcNdoController", "PidController"]
TOL = 1e-12
ALONE_STOP = 2.0
ALONE_N = 2000
# fmi4c (inside ecospy 0.7.2) frees the Clock's intervalVariability string twice.
FMI4C_DOUBLE_FREE = "double free or corruption"


def ecos_cli(path, cwd, stop, step=H, extra=()):
    return subprocess.run([ECOS, "simulate", "--path", path, "--stopTime", repr(stop), "--stepSize", repr(step), *extra],
                          cwd=cwd, capture_output=True, text=True, timeout=600)


def read_csv(cwd):
    """The CSV ecos writes into results/ under its working directory: {column: array}."""
    found = [os.path.join(d, f) for d, _, fs in os.walk(cwd) for f in fs if f.endswith(".csv")]
    assert len(found) == 1, found
    with open(found[0]) as f:
        rows = list(csv.reader(f))
    head = [h.strip() for h in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:] if r], dtype=float)
    return {h: data[:, i] for i, h in enumerate(head)}


# ----------------------------------------------------------------------------- the reference

def load(name, fmi):
    import cosim

    return cosim.Unit(name, FMU_DIR) if fmi == 2 else cosim.Unit3(name, FMU3_DIR)


def initialize(u, stop):
    if hasattr(u, "initialize"):
        u.initialize(0.0, stop)
    else:
        u.check(u.fmu.fmi2SetupExperiment(u.fmu.component, 0, 0.0, 0.0, 1, stop), "setupExperiment")
        u.check(u.fmu.fmi2EnterInitializationMode(u.fmu.component), "enter")
        u.check(u.fmu.fmi2ExitInitializationMode(u.fmu.component), "exit")
    u.read_outputs()


def jacobi(fmi, params, n, record, stop):
    """The project's fmpy objects (cosim.Unit for FMI 2.0, cosim.Unit3 = FMU3Slave for 3.0),
    {component: 2 or 3}, stepped as ecos steps them: every FMU from t_k (ecos accumulates t += h) with the
    connector values of t_k, the connectors starting at the FMUs' initial outputs. Inputs
    that no other component provides keep their start values. Returns {(component, variable):
    array of the value after each of the n steps}."""
    units = {c: load(c, v) for c, v in fmi.items()}
    try:
        for c, u in units.items():
            u.set(**params.get(c, {}))
            initialize(u, stop)
        for c, u in units.items():
            u.keep_inputs([i for i in u.inputs if any(s != c and i in units[s].out_index for s in units)])
        links = {c: [(units[s], units[s].out_index[i]) for i in u.inputs for s in units if s != c and i in units[s].out_index]
                 for c, u in units.items()}
        rec = {k: np.empty(n) for k in record}
        t = 0.0
        for k in range(n):
            conn = {c: np.array([s.out[j] for s, j in links[c]]) for c in units}
            for c, u in units.items():
                if len(conn[c]):
                    u.inp[:] = conn[c]
                    u.write_inputs()
                u.do_step(t, H)
                u.read_outputs()
            for c, v in record:
                rec[(c, v)][k] = units[c].out[units[c].out_index[v]]
            t += H
        return rec
    finally:
        for u in units.values():
            u.free()


def outputs(name, fmi):
    u = load(name, fmi)
    try:
        return list(u.outputs)
    finally:
        u.free()


def compare(got, ref, what, tol=TOL):
    worst = 0.0
    for key, r in ref.items():
        g = np.asarray(got[key], dtype=float)
        assert g.shape == r.shape, f"{what}: {key} has {g.shape}, expected {r.shape}"
        d = float(np.max(np.abs(g - r)))
        assert d <= tol, f"{what}: {key[0]}.{key[1]} differs from the fmpy reference by {d:.3e} (tolerance {tol:g})"
        worst = max(worst, d)
    print(f"{what}: max |diff| vs the fmpy reference = {worst:.3e}")
    return worst


def ecos_api(tmp_path, job):
    """ecos's Python API in a child process (tests/portable/ecos_api.py): (values by (c, v),
    times, the child's CompletedProcess). The values are saved before the simulation is freed."""
    job = dict(job, step=H)
    jp, out = tmp_path / "job.json", tmp_path / "out.npz"
    jp.write_text(__import__("json").dumps(job))
    r = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__), "ecos_api.py"), str(jp), str(out)],
                       capture_output=True, text=True, timeout=900)
    assert out.exists(), f"ecos wrote no values (rc {r.returncode}):\n{r.stderr[-2000:]}"
    d = np.load(out)
    return {tuple(k): d["values"][:, i] for i, k in enumerate(job["record"])}, d["time"], r


def assert_ran(r, what):
    assert r.returncode == 0, f"{what}: ecos exited {r.returncode}:\n{r.stderr[-2000:]}"


def assert_fmi4c_abort(r, what):
    """The expected failure: fmi4c (in ecospy 0.7.2) frees the Clock's intervalVariability
    string twice when it frees the FMU (docs/fmu.md, "ecos"), and glibc aborts (SIGABRT). When
    this assertion fails because ecos exited 0, the importer is fixed: move the FMI 3.0
    controllers to the passing tests and update README and docs/fmu.md."""
    assert r.returncode in (-6, 134), f"{what}: expected the fmi4c abort, got exit {r.returncode}:\n{r.stderr[-2000:]}"
    assert FMI4C_DOUBLE_FREE in r.stderr, f"{what}: aborted, but not with fmi4c's double free:\n{r.stderr[-2000:]}"


SSP3 = os.path.join(ROOT, "examples", "system", "paper-case1-fmi3.ssp")
LOOP_N = 30000
LOOP_STOP = 30.0


@pytest.fixture(scope="module")
def system_files():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "system", "make_system.py"), "--check"], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, f"make_system.py --check failed:\n{r.stdout}\n{r.stderr}"
    assert os.path.exists(SSP) and os.path.exists(SSP3)


# ----------------------------------------------------------------------------- FMUs alone

ALONE = [(n, 2) for n in NAMES] + [(n, 3) for n in NAMES]


def alone_id(p):
    return f"{p[0]}-fmi{p[1]}"


@pytest.mark.parametrize("case", ALONE, ids=alone_id)
def test_each_fmu_runs_alone_under_the_ecos_cli(tmp_path, case):
    name, fmi = case
    path = os.path.join(FMU_DIR if fmi == 2 else FMU3_DIR, name + ".fmu")
    r = ecos_cli(path, tmp_path, ALONE_STOP)
    if fmi == 3 and name in CONTROLLERS:
        assert_fmi4c_abort(r, f"ecos simulate {name} (FMI 3.0)")
    else:
        assert_ran(r, f"ecos simulate {name} (FMI {fmi}.0)")
    got = read_csv(tmp_path)
    # Row 0 is the initial state, then one row per step; the CSV prints 6 decimals.
    assert len(got["time"]) == ALONE_N + 1
    outs = outputs(name, fmi)
    ref = jacobi({name: fmi}, {}, ALONE_N, [(name, v) for v in outs], ALONE_STOP)
    compare({(name, v): got[f"instance::{v}[REAL]"][1:] for v in outs}, ref, f"ecos CLI, {name} FMI {fmi}.0 alone", tol=5.0000001e-7)


@pytest.mark.parametrize("case", ALONE, ids=alone_id)
def test_each_fmu_runs_alone_under_the_ecos_python_api(tmp_path, case):
    name, fmi = case
    path = os.path.join(FMU_DIR if fmi == 2 else FMU3_DIR, name + ".fmu")
    outs = outputs(name, fmi)
    # A controller alone at rest commands nothing: give it an attitude error to act on.
    inputs = {"roll": 0.05, "q": 0.1} if name in CONTROLLERS else {}
    job = {"models": {name: path}, "record": [[name, v] for v in outs], "steps": ALONE_N,
           "params": {f"{name}::{k}": v for k, v in inputs.items()}}
    got, times, r = ecos_api(tmp_path, job)
    if fmi == 3 and name in CONTROLLERS:
        assert_fmi4c_abort(r, f"ecospy {name} (FMI 3.0)")
    else:
        assert_ran(r, f"ecospy {name} (FMI {fmi}.0)")
    ref = jacobi({name: fmi}, {name: inputs}, ALONE_N, [(name, v) for v in outs], ALONE_STOP)
    compare(got, ref, f"ecospy, {name} FMI {fmi}.0 alone")
    assert any(np.ptp(v) > 0 for v in got.values()), f"{name}: no output moved"


# ----------------------------------------------------------------------------- the SSP systems

PAPER = {c: 2 for c in ORDER}
# Parameters other than the FMUs' defaults, set through ecos (set_real before init) and in the
# reference: the comparison then also shows ecos applies what it is given.
CHANGED = {"QuadrotorPlant": {"com_offset_x": 0.03}, "FtcController": {"ka": 2.0, "k1_x": 3.0}}


@pytest.mark.parametrize("changed", [False, True], ids=["ssv", "ssv+set_real"])
def test_ssp_runs_under_the_ecos_python_api_as_the_jacobi_reference(system_files, tmp_path, changed):
    params = CHANGED if changed else {}
    job = {"ssp": SSP, "record": [list(k) for k in RECORDED], "steps": LOOP_N,
           "params": {f"{c}::{k}": v for c, p in params.items() for k, v in p.items()}}
    got, times, r = ecos_api(tmp_path, job)
    assert_ran(r, "ecospy paper-case1.ssp")
    assert times[-1] == pytest.approx(LOOP_STOP, abs=1e-9)
    ref = jacobi(PAPER, params, LOOP_N, RECORDED, LOOP_STOP)
    compare(got, ref, "ecospy paper-case1.ssp" + (" with changed parameters" if changed else ""))
    assert np.ptp(got[("QuadrotorPlant", "roll")]) > 0.05


def test_ssp_runs_under_the_ecos_cli(system_files, tmp_path):
    r = ecos_cli(SSP, tmp_path, LOOP_STOP)
    assert_ran(r, "ecos simulate paper-case1.ssp")
    compare_cli_loop(read_csv(tmp_path), PAPER, "ecos CLI paper-case1.ssp")


def compare_cli_loop(got, fmi, what):
    # Row 0 is the initial state. ecos accumulates t += h and stops once t is within its own
    # tolerance of stopTime, so at 30 s the CLI writes 29 999 or 30 000 steps; the CSV prints
    # 6 decimals (tolerance: half the last digit).
    n = len(got["time"]) - 1
    assert n in (LOOP_N - 1, LOOP_N), n
    ref = jacobi(fmi, {}, LOOP_N, RECORDED, LOOP_STOP)
    compare({k: got[f"{k[0]}::{k[1]}[REAL]"][1:] for k in RECORDED}, {k: v[:n] for k, v in ref.items()}, what, tol=5.0000001e-7)
    assert np.ptp(got["QuadrotorPlant::roll[REAL]"]) > 0.05


def test_fmi3_ssp_runs_under_ecos_as_fmpys_fmu3slave_loop(system_files, tmp_path):
    # Two importers for FMI 3.0: ecos's run of the FMI 3.0 system equals fmpy's FMU3Slave
    # objects in ecos's schedule. ecos then aborts when it frees the controller (fmi4c).
    got, times, r = ecos_api(tmp_path, {"ssp": SSP3, "record": [list(k) for k in RECORDED], "steps": LOOP_N})
    assert_fmi4c_abort(r, "ecospy paper-case1-fmi3.ssp")
    ref = jacobi({c: 3 for c in ORDER}, {}, LOOP_N, RECORDED, LOOP_STOP)
    compare(got, ref, "ecospy paper-case1-fmi3.ssp")
    assert np.ptp(got[("QuadrotorPlant", "roll")]) > 0.05


def test_fmi3_ssp_under_the_ecos_cli(system_files, tmp_path):
    r = ecos_cli(SSP3, tmp_path, LOOP_STOP)
    assert_fmi4c_abort(r, "ecos simulate paper-case1-fmi3.ssp")
    compare_cli_loop(read_csv(tmp_path), {c: 3 for c in ORDER}, "ecos CLI paper-case1-fmi3.ssp")


# ----------------------------------------------------------------------------- the reproducer

def minimal_fmu(tmp_path, clock):
    """FtcController's FMI 3.0 binary with the smallest modelDescription.xml: the independent
    `time` and, if `clock` is given, one Clock element with those attributes."""
    src = os.path.join(FMU3_DIR, "FtcController.fmu")
    with zipfile.ZipFile(src) as z:
        entries = [(i, z.read(i.filename)) for i in z.infolist()]
    md = dict((i.filename, data) for i, data in entries)["modelDescription.xml"].decode()
    token = md.split('instantiationToken="', 1)[1].split('"', 1)[0]
    clock_xml = f'    <Clock name="sample_clock" valueReference="1" causality="input" {clock}/>\n' if clock else ""
    xml = ('<?xml version="1.0" encoding="UTF-8"?>\n'
           f'<fmiModelDescription fmiVersion="3.0" modelName="FtcController" instantiationToken="{token}">\n'
           '  <CoSimulation modelIdentifier="FtcController"/>\n  <ModelVariables>\n'
           '    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>\n'
           f'{clock_xml}  </ModelVariables>\n  <ModelStructure/>\n</fmiModelDescription>\n')
    out = tmp_path / "FtcController.fmu"
    with zipfile.ZipFile(out, "w") as w:
        for i, data in entries:
            w.writestr(i, xml if i.filename == "modelDescription.xml" else data)
    return str(out)


# Every value the standard allows for the required attribute (fmi3ClockAttributes), and the
# form the standard gives for an interval known before initialization (intervalDecimal).
CLOCKS = ['intervalVariability="fixed"', 'intervalVariability="fixed" intervalDecimal="0.001"',
          'intervalVariability="constant" intervalDecimal="0.001"', 'intervalVariability="tunable"',
          'intervalVariability="changing"', 'intervalVariability="countdown"', 'intervalVariability="triggered"']


def test_minimal_reproducer_without_a_clock_runs(tmp_path):
    assert_ran(ecos_cli(minimal_fmu(tmp_path, None), tmp_path, 1.0, extra=("--noCsv",)), "minimal FMU without a Clock")


@pytest.mark.parametrize("clock", CLOCKS)
def test_minimal_reproducer_with_any_clock_aborts_in_fmi4c(tmp_path, clock):
    # The expected failure, reduced: one Clock element of any conformant form.
    assert_fmi4c_abort(ecos_cli(minimal_fmu(tmp_path, clock), tmp_path, 1.0, extra=("--noCsv",)), f"minimal FMU, Clock {clock}")
