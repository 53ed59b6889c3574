"""A second, independent master: DNV's libcosim (libcosimpy) loads the same FMUs, connects
them by name and runs paper-case1. libcosim's fixed-step algorithm is Jacobi-type: every
FMU steps from t_k with the inputs of t_k, so the plant receives the controller's moments
one communication step (1 ms) later than in the native loop. The run must still satisfy
the closed-loop bounds of the native run (crates/ftc-core: boundedness and the tracking
errors after the 2 s transient), which a 1 ms delay inside a loop of ~1 rad/s bandwidth
cannot change by more than a few percent."""

import numpy as np
import pytest

from conftest import CASE1, fmu_path

libcosim = pytest.importorskip("libcosimpy")
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

STEP_NS = 1_000_000  # 1 ms
STOP_NS = 30_000_000_000
N = STOP_NS // STEP_NS
TRANSIENT = 2.0
AXES = ["roll", "pitch", "yaw"]


def causality(v):
    c = v.causality
    return c.value if hasattr(c, "value") else int(c)


def run_libcosim(dx):
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_step_size(STEP_NS)
    idx = {n: ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path(n), instance_name=n)) for n in ["FtcController", "QuadrotorPlant", "AttitudeReference"]}
    vars_ = {n: {v.name.decode(): v for v in ex.slave_variables(i)} for n, i in idx.items()}
    links = 0
    for dst, dv in vars_.items():
        for name, v in dv.items():
            if causality(v) != CosimVariableCausality.INPUT.value:
                continue
            for src, sv in vars_.items():
                if src != dst and name in sv and causality(sv[name]) == CosimVariableCausality.OUTPUT.value:
                    assert ex.connect_real_variables(idx[src], sv[name].reference, idx[dst], v.reference) == 0  # libcosim: 0 = success
                    links += 1
    # Mx My Mz into the plant; 6 measurements + 6 reference signals into the controller; the
    # plant's allocated moments back into it (saturation feedback, which the paper's law ignores).
    assert links == 3 + 12 + 3
    plant = vars_["QuadrotorPlant"]
    assert ex.real_initial_value(idx["QuadrotorPlant"], plant["com_offset_x"].reference, dx) in (0, True)
    obs = CosimObserver.create_time_series(buffer_size=N + 10)
    ex.add_observer(obs)
    rec = [("QuadrotorPlant", a) for a in AXES] + [("AttitudeReference", a + "_ref") for a in AXES] + [("FtcController", "Mx")]
    for s, n in rec:
        obs.start_time_series(idx[s], vars_[s][n].reference, CosimVariableType.REAL)
    assert ex.simulate_until(STOP_NS)
    out = {}
    for s, n in rec:
        times, steps, values = obs.time_series_real_samples(idx[s], vars_[s][n].reference, 1, N + 10)
        out["time"] = np.array(times) * 1e-9
        out[n] = np.array(values)
    return out


def metrics(run):
    t = np.asarray(run["time"])
    m = t >= TRANSIENT
    err = {a: np.asarray(run[a])[m] - np.asarray(run[a + "_ref"])[m] for a in AXES}
    return {a: (float(np.sqrt(np.mean(e**2))), float(np.max(np.abs(e)))) for a, e in err.items()}


@pytest.mark.parametrize("preset,dx", CASE1)
def test_libcosim_runs_paper_case1_within_the_native_bounds(native, preset, dx):
    out = run_libcosim(dx)
    assert len(out["time"]) == N
    for k, v in out.items():
        assert np.all(np.isfinite(v)), k
    # Bounded: the attitude never leaves (-pi/2, pi/2) (the kinematics' singularity).
    for a in AXES:
        assert np.max(np.abs(out[a])) < np.pi / 2
    ref = metrics(native[preset])
    got = metrics(out)
    for a in AXES:
        rms_n, max_n = ref[a]
        rms_l, max_l = got[a]
        assert rms_l <= 1.05 * rms_n, f"{a}: rms {rms_l} vs native {rms_n}"
        assert max_l <= 1.05 * max_n, f"{a}: max {max_l} vs native {max_n}"
