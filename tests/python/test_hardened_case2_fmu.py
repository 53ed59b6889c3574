"""The paper's Case 2 through the FMUs as a user switches the law: FtcController.fmu with only
`law = hardened` selected and what describes the vehicle set: its moment limits and inertia
(the plant FMU's own `moment_limit_*`, `inertia_*`) and `ideal_actuators` (the moment-level
plant has no motor lag; the law refuses an unset `actuator_time_constant` otherwise),
flying QuadrotorPlant.fmu with the Case 2 CoM offset. Every other parameter keeps its FMU
start value.

Claim: 0 s outside the constraint set after the 2 s transient and a start-up peak below the
boundary bᵢ = kbᵢ √c_κᵢ (eq. (18)). The same claim fails under the old design, where the
hardened law ran the paper's gains (k₁, k_a, k_N, ℓΓ, λ, Λc and the critic widths): here
the hardened_* gains set to those values, read from the same FMU's start values.
"""

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import CASE2_OFFSET, fmu_path
from cosim import run_case

TRANSIENT = 2.0  # s: the scenarios' `transient`
DURATION = 30.0  # s: Case 2's horizon
AXES = ("x", "y", "z")


def start_values(name):
    """Start values of an FMU's variables, by name (floats; enumerations as their index)."""
    md = read_model_description(fmu_path(name))
    return {v.name: float(v.start) if v.type == "Real" else v.start for v in md.modelVariables if v.start is not None}


def law_value(name):
    """The FMI enumeration value of the `law` item `name` (items are numbered from 1)."""
    md = read_model_description(fmu_path("FtcController"))
    law = next(t for t in md.typeDefinitions if t.name == "Law")
    return next(int(i.value) for i in law.items if i.name == name)


def hardened_user_setup():
    """What a user sets: `law = hardened` and the vehicle's limits (the plant's u_max)."""
    plant = start_values("QuadrotorPlant")
    ctrl = {"law": law_value("hardened"), "ideal_actuators": True}
    ctrl.update({f"moment_limit_{a}": plant[f"moment_limit_{a}"] for a in AXES})
    ctrl.update({f"nominal_inertia_{a}": plant[f"inertia_{a * 2}"] for a in AXES})
    return ctrl


def paper_gains_under_hardened():
    """The old design: the hardened law with the paper's gains (the FMU's start values of
    the fields the paper's law reads) in place of its own defaults."""
    c = start_values("FtcController")
    gains = {f"hardened_attitude_gain_{a}": c[f"k1_{a}"] for a in AXES}
    gains.update({f"hardened_rate_gain_{a}": c["ka"] for a in AXES})
    gains.update({
        "hardened_adaptation_gain": c["kn"],
        "hardened_penalty_gain": c["ell_gamma"],
        "hardened_discount": c["discount"],
        "hardened_critic_rate": c["critic_rate"],
        "hardened_critic_width": c["critic_rbf_width_1"],
    })
    return gains


def boundary():
    c = start_values("FtcController")
    return np.array([c[f"kb_{a}"] * np.sqrt(c[f"c_kappa_{a}"]) for a in AXES])


def case2(ctrl):
    """(seconds outside the set after the transient, largest max_i |γᵢ|/bᵢ before it)."""
    out = run_case("FtcController", plant={"com_offset_x": CASE2_OFFSET}, ctrl=ctrl, stop=DURATION)
    t = out["time"]
    dt = t[1] - t[0]
    ratio = np.max(np.abs(np.stack([out["roll"], out["pitch"], out["yaw"]])) / boundary()[:, None], axis=0)
    late = t >= TRANSIENT
    assert np.all(np.isfinite(ratio)), "non-finite attitude"
    return float(np.sum(ratio[late] > 1.0) * dt), float(np.max(ratio[~late]))


@pytest.fixture(scope="module")
def user_run():
    return case2(hardened_user_setup())


def test_hardened_law_from_its_defaults_holds_case2_inside_the_set(user_run):
    outside, peak = user_run
    print(f"law = hardened, limits set: {outside:.3f} s outside after {TRANSIENT} s, peak {peak:.3f} b")
    assert outside == 0.0, f"{outside} s outside the constraint set after {TRANSIENT} s"
    assert peak < 1.0, f"start-up peak {peak} b, not below the boundary"


def test_the_same_claim_fails_with_the_paper_gains_under_the_hardened_law(user_run):
    # The claim above is about the hardened law's own gains: replace them by the paper's and
    # it no longer holds (the old design, where `law = hardened` read k1, ka, kn, ...).
    ctrl = {**hardened_user_setup(), **paper_gains_under_hardened()}
    outside, peak = case2(ctrl)
    print(f"paper gains under the hardened law: {outside:.3f} s outside, peak {peak:.3f} b")
    assert outside > 0.0 or peak >= 1.0, f"old design passes too: {outside} s outside, peak {peak} b"
