"""Portable FMUs: the system files in examples/system/ run under real third-party masters.

* paper-case1.ssp under fmpy's SSP master (fmpy.ssp.simulation.simulate_ssp),
* OspSystemStructure.xml under DNV's libcosim (libcosimpy, from_osp_config_file),

each for 30 s at 1 ms. Both masters are Jacobi-type (every FMU steps from t_k with the
inputs of t_k), while examples/cosim.py's CoSim is Gauss-Seidel (the plant gets the
controller's new moments in the same step), so their trajectories differ from CoSim.run by
a one-step delay, not by rounding. To compare to 1e-6 the reference is the project's own
fmpy master (cosim.Unit: loading, parameters, fmi2 calls) stepped in the third-party
master's schedule, with the parameters of the preset set through cosim_bridge. A match
proves the master read the file as meant: the connections by name, every parameter value,
the step size and the order. (Both masters turn out bit-identical to it: 0.0 difference.)
"""

import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SYSDIR = os.path.join(ROOT, "examples", "system")
SSP = os.path.join(SYSDIR, "paper-case1.ssp")
OSP = os.path.join(SYSDIR, "OspSystemStructure.xml")
ORDER = ["FtcController", "QuadrotorPlant", "AttitudeReference"]
H = 1e-3
STOP = 30.0
N = 30000
TOL = 1e-6
RECORDED = [("QuadrotorPlant", "roll"), ("QuadrotorPlant", "pitch"), ("QuadrotorPlant", "yaw"), ("QuadrotorPlant", "p"), ("FtcController", "Mx"), ("FtcController", "My"), ("FtcController", "Mz"), ("AttitudeReference", "roll_ref"), ("AttitudeReference", "pitch_ref"), ("AttitudeReference", "yaw_ref")]


@pytest.fixture(scope="module")
def system_files():
    """The checked-in files must be what make_system.py generates now; it also zips the .ssp."""
    env = {**os.environ, "PYTHONPATH": os.path.join(ROOT, "examples")}
    r = subprocess.run([sys.executable, os.path.join(SYSDIR, "make_system.py"), "--check"], cwd=ROOT, capture_output=True, text=True, env=env)
    assert r.returncode == 0, f"make_system.py --check failed:\n{r.stdout}\n{r.stderr}"
    assert os.path.exists(SSP)


def jacobi_reference(zero_initial_inputs, accumulate_time, time_ns=False):
    """The project's fmpy master objects (cosim.Unit) with the preset's parameters, stepped
    Jacobi-style: all FMUs step from t with the connector values of t, then the values move.
    Returns {(fmu, variable): array of the value after each of the N steps}."""
    import cosim
    import cosim_bridge
    from ftc_results import preset

    sc = preset("paper-case1-dx-m4cm")
    units = {n: cosim.Unit(n, cosim.FMU_DIR) for n in ORDER}
    try:
        units["QuadrotorPlant"].set(**cosim_bridge.plant_params(sc["plant"]))
        units["FtcController"].set(**cosim_bridge.ftc_params(sc["controller"]["params"]))
        for u in units.values():
            u.check(u.fmu.fmi2SetupExperiment(u.fmu.component, 0, 0.0, 0.0, 1, STOP), "setupExperiment")
            u.check(u.fmu.fmi2EnterInitializationMode(u.fmu.component), "enter")
            u.check(u.fmu.fmi2ExitInitializationMode(u.fmu.component), "exit")
            u.read_outputs()
        # Inputs no other FMU provides keep their own value (the plant's thrust: hover).
        for n, u in units.items():
            u.keep_inputs([i for i in u.inputs if any(s != n and i in units[s].out_index for s in ORDER)])
        links = {n: [(i, src, units[src].out_index[name]) for i, name in enumerate(u.inputs) for src in ORDER if src != n and name in units[src].out_index] for n, u in units.items()}
        conn = {n: (np.zeros(len(u.inputs)) if zero_initial_inputs else np.array([units[s].out[j] for _, s, j in links[n]])) for n, u in units.items()}
        rec = {k: np.empty(N) for k in RECORDED}
        t = 0.0
        for k in range(N):
            tk = t if accumulate_time else ((k * 1_000_000) / 1e9 if time_ns else k * H)
            # libcosim keeps time in integer ns and passes fmi2DoStep t = ns / 1e9 and
            # h = t(k+1) - t(k) in double (its to_double_duration), which differs from 1e-3 in the last bits.
            hk = ((k + 1) * 1_000_000) / 1e9 - tk if time_ns else H
            for n in ORDER:
                u = units[n]
                u.inp[:] = conn[n]
                u.write_inputs()
                u.do_step(tk, hk)
                u.read_outputs()
            for n in ORDER:
                conn[n] = np.array([units[s].out[j] for _, s, j in links[n]])
            for (n, v) in RECORDED:
                rec[(n, v)][k] = units[n].out[units[n].out_index[v]]
            t += H
        return rec
    finally:
        for u in units.values():
            u.free()


def compare(got, ref, master):
    worst = 0.0
    for key in RECORDED:
        assert got[key].shape == (N,), f"{master}: {key} has {got[key].shape[0]} samples, expected {N}"
        assert np.all(np.isfinite(got[key])), f"{master}: {key} is not finite"
        d = float(np.max(np.abs(got[key] - ref[key])))
        assert d <= TOL, f"{master}: {key[0]}.{key[1]} differs from the project's master by {d:.3e}"
        worst = max(worst, d)
    roll = got[("QuadrotorPlant", "roll")]
    assert np.ptp(roll) > 0.05, f"{master}: the roll did not follow the paper's reference (range {np.ptp(roll):.3g} rad)"
    print(f"{master}: 30 s, max |diff| vs the project's fmpy master = {worst:.3e}")


def test_ssp_runs_under_fmpy(system_files):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssd, read_ssv

    ssd = read_ssd(SSP)  # validates against the SSP 1.0 schema
    assert [c.name for c in ssd.system.elements] == ORDER
    # fmpy reads the system's ParameterBinding but simulate_ssp applies only the parameter set
    # it is given: hand it the one the SSD binds.
    pset = read_ssv(SSP, resource="resources/paper-case1.ssv")
    # every plant and FTC parameter of the preset, as the registry maps them
    import cosim_bridge
    from ftc_results import preset

    sc = preset("paper-case1-dx-m4cm")
    mapped = {f"QuadrotorPlant.{k}" for k in cosim_bridge.plant_params(sc["plant"])}
    mapped |= {f"FtcController.{k}" for k in cosim_bridge.ftc_params(sc["controller"]["params"])}
    assert {p.name for p in pset.parameters} == mapped, len(pset.parameters)
    # fmpy 0.3.32's read_ssv keeps a Boolean value as the text "true"/"false", which its
    # master then sets as bool(text): "false" would switch rotor_level on. Hand it booleans.
    for p in pset.parameters:
        if p.type == "Boolean":
            assert p.value in ("true", "false"), (p.name, p.value)
            p.value = p.value == "true"
    res = simulate_ssp(SSP, stop_time=STOP, step_size=H, parameter_set=pset)
    # fmpy records one row per step (the connector values after it) and accumulates t += h;
    # its `while time < stop_time` may add one step at the end.
    assert res.shape[0] in (N, N + 1), res.shape
    got = {(n, v): np.asarray(res[f"{n}.{v}"][:N], dtype=float) for n, v in RECORDED}
    # fmpy's master starts every connector at 0.0 (not at the FMUs' initial outputs).
    compare(got, jacobi_reference(zero_initial_inputs=True, accumulate_time=True), "fmpy simulate_ssp")


def test_osp_runs_under_libcosim(system_files):
    libcosimpy = pytest.importorskip("libcosimpy", reason="libcosimpy (requirements.txt) is not installed")
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    del libcosimpy
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_osp_config_file(OSP)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    assert sorted(idx) == sorted(ORDER), idx
    refs = {n: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for n, i in idx.items()}
    obs = CosimObserver.create_time_series(buffer_size=N + 10)
    ex.add_observer(obs)
    for n, v in RECORDED:
        obs.start_time_series(idx[n], refs[n][v], CosimVariableType.REAL)
    assert ex.simulate_until(int(STOP * 1e9)), "libcosim simulate_until failed"
    got = {}
    for n, v in RECORDED:
        times, steps, values = obs.time_series_real_samples(idx[n], refs[n][v], 1, N + 10)
        got[(n, v)] = np.asarray(values, dtype=float)[:N]
    # libcosim transfers the FMUs' initial outputs before the first step; time is k*h exactly.
    compare(got, jacobi_reference(zero_initial_inputs=False, accumulate_time=False, time_ns=True), "libcosim (OSP)")
