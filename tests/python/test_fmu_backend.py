"""The report's FMU backend (`ftc_results.simulate(..., backend="fmu")`, examples/cosim_bridge.py)
sets every field of a scenario on the FMUs, with the mapping read from the parameter registry
(`ftc registry`), or refuses the run and names the field's JSON path.

A hardened preset (law, hardened.*, moment_limit, …) and a rotor-level family preset (rotors.*,
a roll-step reference) run through the FMUs equal the native run to 1e-12 on every channel:
a field left at the FMU's default would show as a difference."""

import copy

import numpy as np
import pytest

import cosim_bridge
from ftc_results import CHANNELS, preset, simulate

TOL = 1e-12
# hardened: the law switch and every hardened.* field; family: the rotor-level plant, the
# 30 g airframe's gains and limits, a step reference other than the paper's.
# family-lee-nominal: the heaviest airframe, with the allocation-shaped limit on.
PRESETS = ["hardened-case2-constrained", "family-crazyflie-roll-step", "family-lee-nominal"]


@pytest.mark.parametrize("name", PRESETS)
def test_fmu_backend_equals_native(name):
    sc = preset(name)
    values = cosim_bridge.fmu_start_values(sc)
    if name.startswith("hardened"):
        assert sc["controller"]["params"]["law"] == "hardened"
        assert values["FtcController"]["law"] == 2  # FMI enumeration item 2 of (paper, hardened)
    else:
        assert sc["plant"]["rotor_level"] and values["QuadrotorPlant"]["rotor_level"] is True
        if name.endswith("roll-step"):
            assert sc["reference"] != preset("paper-case1-dx-m4cm")["reference"]
    fmu = simulate(sc, backend="fmu")
    nat = simulate(sc, backend="native")
    assert "_stopped_early" not in fmu
    assert len(fmu["time"]) == len(nat["time"]) == round(sc["duration"] / sc["step"])
    worst = {c: float(np.max(np.abs(fmu[c] - nat[c]))) for c in CHANNELS}
    bad = {c: d for c, d in worst.items() if not d <= TOL}
    assert not bad, f"{name}: channels differ from the native run: {bad}"
    assert np.ptp(fmu["roll"]) > 0.01  # the loop moved


def test_every_registry_parameter_reaches_the_fmu():
    # The registry's own list, not a copy: each element of each table becomes a start value.
    reg = cosim_bridge.registry()
    for name, table, fmu in (("hardened-case2-constrained", "ftc", "FtcController"),
                             ("family-crazyflie-rotor30", "plant", "QuadrotorPlant"),
                             ("paper-case2-smc-ndo", "smc_ndo", "SmcNdoController")):
        values = cosim_bridge.fmu_start_values(preset(name))[fmu]
        flats = {f for e in reg[table] for f in e["flat"]}
        assert flats <= set(values), (name, sorted(flats - set(values)))


def refused(sc):
    with pytest.raises(cosim_bridge.Unmappable) as e:
        simulate(sc, backend="fmu")
    return e.value


def test_a_reference_with_more_switch_points_than_the_fmu_has_is_refused():
    sc = preset("hardened-case2-constrained")
    # The core takes up to 8 switch points, AttitudeReference.fmu 4.
    sc["reference"]["roll"] = {"kind": "steps", "initial": 0.0, "steps": [[1.0 + k, 0.01 * k] for k in range(5)]}
    simulate(dict(sc, duration=0.01), backend="native")  # the native simulator takes it
    e = refused(sc)
    assert e.path == "reference.roll.steps"
    assert "at most 4" in str(e) and "`reference.roll.steps`" in str(e)


@pytest.mark.parametrize("where,path", [
    (("plant", "rotors"), "plant.rotors.spin_direction"),
    (("controller", "params", "hardened"), "controller.params.hardened.spin_direction"),
    ((), "spin_direction"),
])
def test_a_field_without_a_registry_entry_is_refused_with_its_path(where, path):
    sc = copy.deepcopy(preset("family-crazyflie-rotor30"))
    node = sc
    for k in where:
        node = node[k]
    node["spin_direction"] = [1, -1, 1, -1]
    with pytest.raises(cosim_bridge.Unmappable) as e:
        cosim_bridge.fmu_start_values(sc)
    assert e.value.path.startswith(path), e.value.path
    assert f"`{e.value.path}`" in str(e.value)
