"""The tuner on a user's own airframe file (written here, not one of examples/airframes/),
and its tuned `.ssv` applied by fmpy's SSP master (fmpy.ssp.simulation.simulate_ssp): the
FMUs then fly the tuned native run.

fmpy's master is Jacobi-type: every FMU steps from t_k with the connector values after the
previous step (all 0.0 before the first), and it accumulates t += h. The native run is
therefore the core's own step objects (quad_ftc.Plant, the controller, Reference) stepped
in that schedule; the core's `simulate` closes the loop Gauss-Seidel-style (the plant gets
the new command in the same step), a one-step command delay away, so it is not the
reference here. The FMUs wrap the same core objects, so the tolerance is 1e-12 on every
recorded signal: equal operations in the same order give equal doubles, and 1e-12 leaves
room only for nothing but the last bits (the same master without the tuned .ssv moves them
by 1e-6 or more; checked below).
"""

import json
import subprocess
import sys
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
import pytest

quad_ftc = pytest.importorskip("quad_ftc")
pytest.importorskip("optuna")

import tune_auto  # noqa: E402  (after the importorskip above)

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
TOL = 1e-12
# A user's 250-class quad: not a family airframe, so nothing here is a preset.
MY_QUAD = {
    "name": "my-quad",
    "description": "a 250-class quad as its owner measured it",
    "mass": {"value": 0.65, "unit": "kg", "source": "kitchen scale, with battery"},
    "inertia": {"value": [2.9e-3, 3.1e-3, 5.4e-3], "products": [0.0, 0.0, 0.0],
                "source": "bifilar pendulum"},
    "rotors": {
        "arm_length": {"value": 0.125, "unit": "m", "source": "frame drawing"},
        "arm_angle": {"value": 45.0, "unit": "deg", "source": "X frame"},
        "spin": {"value": ["ccw", "ccw", "cw", "cw"], "source": "PX4 quad-X order"},
        "thrust_coefficient": {"value": 3.0e-6, "unit": "N/(rad/s)^2", "source": "thrust stand"},
        "moment_constant": {"value": 0.016, "unit": "m", "source": "thrust stand"},
        "speed_min": {"value": 0.0, "unit": "rad/s", "source": "ESC idle off"},
        "speed_max": {"value": 1100.0, "unit": "rad/s", "source": "thrust stand, full throttle"},
        "motor_time_constant": {"value": 0.02, "unit": "s", "source": "step response"},
    },
}
SEED = 3
# Per controller: trial 0 (its own gains) and one CMA-ES generation.
CONTROLLERS = ["ftc_hardened", "pid"]
CASE = "rotor30"
STOP = 4.0
H = 1e-3


def write_airframe(path: Path, **changes) -> Path:
    a = json.loads(json.dumps(MY_QUAD))
    for k, v in changes.items():
        a[k]["value"] = v
    path.write_text(json.dumps(a, indent=2))
    return path


def tune_cli(airframe: Path, controller: str, out: Path, *extra):
    n = 1 + tune_auto.popsize(len(tune_auto.CONTROLLERS[controller].space))
    return subprocess.run(
        [sys.executable, str(ROOT / "examples" / "tune_auto.py"), "--airframe", str(airframe),
         "--controller", controller, "--trials", str(n), "--seed", str(SEED), "--threads", "2",
         "--out", str(out), *extra], cwd=ROOT, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def tuned(tmp_path_factory):
    d = tmp_path_factory.mktemp("my-quad")
    airframe = write_airframe(d / "my-quad.json")
    outs = {}
    for c in CONTROLLERS:
        r = tune_cli(airframe, c, d / c)
        assert r.returncode == 0, r.stderr
        outs[c] = d / c
    return airframe, outs


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_the_tuner_takes_a_users_airframe_file(tuned, controller):
    airframe, outs = tuned
    out = outs[controller]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["airframe"] == "my-quad" and summary["airframe_source"] == str(airframe)
    assert summary["best_score"] <= summary["default_score"]
    # The training cases fly the file's vehicle: the plant the core builds from the file
    # (a scenario naming it, the core's own path), with the family recipe on top.
    own = quad_ftc.scenario({"name": "own", "airframe": str(airframe),
                           "controller": {"type": "pid"}})
    spec = json.loads((out / "training" / "nominal.json").read_text())
    base = spec["base"]
    assert base["name"] == "family-my-quad-nominal"
    for k in ("mass", "inertia", "moment_limit"):
        assert base["plant"][k] == own["plant"][k], k
    assert base["plant"]["rotors"] == own["plant"]["rotors"]
    assert quad_ftc.campaign_size(spec) == 2  # the default and the tuned controller
    # The tuned controller's limits and nominal inertia are the file's.
    tuned_c = json.loads((out / "tuned-scenario.json").read_text())["controller"]
    limit_key = {"ftc_hardened": "moment_limit", "pid": "moment_limit"}[controller]
    assert tuned_c["params"][limit_key] == own["plant"]["moment_limit"]
    if controller == "pid":
        assert tuned_c["params"]["inertia"] == own["controller"]["params"]["inertia"]


def test_an_edited_file_is_another_study_and_a_bad_file_is_refused(tuned, tmp_path):
    airframe, outs = tuned
    edited = write_airframe(tmp_path / "my-quad.json", mass=0.7)
    r = tune_cli(edited, "pid", outs["pid"], "--resume")
    assert r.returncode != 0 and "another configuration" in r.stderr, r.stderr
    bad = write_airframe(tmp_path / "bad.json", mass=-0.65)
    r = tune_cli(bad, "pid", tmp_path / "x")
    assert r.returncode == 2 and "mass.value" in r.stderr, r.stderr
    assert not (tmp_path / "x").exists()
    r = tune_cli(tmp_path / "missing.json", "pid", tmp_path / "x")
    assert r.returncode == 2 and "no such file" in r.stderr, r.stderr


# --- the tuned .ssv under fmpy's SSP master ---

def ssp_archive(path: Path, controller_fmu: str) -> Path:
    """An SSP of controller, plant and reference (that order), wired by name. Only
    connected connectors are declared: fmpy's master writes every declared input each step,
    and the plant's unconnected `thrust` must keep its hover default."""
    from fmpy import read_model_description

    order = [controller_fmu, "QuadrotorPlant", "AttitudeReference"]
    vs = {n: {v.name: v for v in read_model_description(str(FMU_DIR / f"{n}.fmu")).modelVariables}
          for n in order}
    conns = [(s, v, d) for d in order for v, var in vs[d].items() if var.causality == "input"
             for s in order if s != d and v in vs[s] and vs[s][v].causality == "output"]
    used = {(s, v, "output") for s, v, _ in conns} | {(d, v, "input") for _, v, d in conns}
    L = ['<?xml version="1.0" encoding="UTF-8"?>',
         '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/'
         'SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/'
         'SystemStructureDescription" version="1.0" name="tuned">',
         '  <ssd:System name="tuned">', "    <ssd:Elements>"]
    for n in order:
        L.append(f'      <ssd:Component name="{n}" type="application/x-fmu-sharedlibrary" '
                 f'source="resources/{n}.fmu">')
        L.append("        <ssd:Connectors>")
        for v, var in vs[n].items():
            if (n, v, var.causality) in used:
                L.append(f'          <ssd:Connector name={quoteattr(v)} kind="{var.causality}">'
                         "<ssc:Real/></ssd:Connector>")
        L += ["        </ssd:Connectors>", "      </ssd:Component>"]
    L += ["    </ssd:Elements>", "    <ssd:Connections>"]
    L += [f'      <ssd:Connection startElement="{s}" startConnector="{v}" endElement="{d}" '
          f'endConnector="{v}"/>' for s, v, d in conns]
    L += ["    </ssd:Connections>", "  </ssd:System>", "</ssd:SystemStructureDescription>", ""]
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", "\n".join(L))
        for n in order:
            z.write(FMU_DIR / f"{n}.fmu", f"resources/{n}.fmu")
    return path


def native_jacobi(scenario: dict, n: int) -> dict:
    """The core's step objects in fmpy's schedule: at step k the controller sees the plant
    and reference outputs after step k−1 (zeros at k = 0), the plant holds the controller's
    command of step k−1 (zero at k = 0), and t accumulates t += h."""
    kind = scenario["controller"]["type"]
    ctl = {"ftc": quad_ftc.Ftc, "pid": quad_ftc.Pid}[kind](scenario["controller"]["params"])
    plant = quad_ftc.Plant(scenario["plant"])
    ref = quad_ftc.Reference(scenario["reference"])
    z = np.zeros(3)
    att, rates, ra, rr, cmd = z, z, z, z, z
    rec = {k: np.empty(n) for k in ("roll", "pitch", "yaw", "p", "Mx", "My", "Mz")}
    t = 0.0
    for k in range(n):
        new_cmd = ctl.update(att, rates, ra, rr, H)
        plant.set_time(t)
        new_att, new_rates = plant.step(H, cmd)
        ra, rr = ref.at(t + H)
        att, rates, cmd = new_att, new_rates, new_cmd
        for i, a in enumerate(("roll", "pitch", "yaw")):
            rec[a][k] = att[i]
        rec["p"][k] = rates[0]
        for i, a in enumerate("xyz"):
            rec[f"M{a}"][k] = cmd[i]
        t += H
    return rec


def ssp_run(ssp: Path, controller_fmu: str, psets) -> dict:
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import ParameterSet

    pset = ParameterSet(parameters=[p for s in psets for p in s.parameters])
    for p in pset.parameters:
        # fmpy 0.3's read_ssv keeps Booleans as the text "true"/"false" and its master sets
        # bool(text), which turns "false" on: hand it booleans.
        if p.type == "Boolean":
            p.value = p.value == "true"
    res = simulate_ssp(str(ssp), stop_time=STOP, step_size=H, parameter_set=pset)
    n = int(round(STOP / H))
    out = {a: np.asarray(res[f"QuadrotorPlant.{a}"][:n], float)
           for a in ("roll", "pitch", "yaw", "p")}
    for a in "xyz":
        out[f"M{a}"] = np.asarray(res[f"{controller_fmu}.M{a}"][:n], float)
    return out


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_tuned_ssv_under_fmpy_ssp_master_is_the_tuned_native_run(tuned, controller, tmp_path):
    from fmpy.ssp.ssd import read_ssv

    for n in ("QuadrotorPlant", "AttitudeReference", tune_auto.CONTROLLERS[controller].fmu):
        if not (FMU_DIR / f"{n}.fmu").exists():
            pytest.skip(f"{n}.fmu not built (cargo xtask fmu --host-only)")
    _, outs = tuned
    out = outs[controller]
    fmu = tune_auto.CONTROLLERS[controller].fmu
    # The tuned scenario: a training case of the file's airframe with the tuned fragment.
    case = json.loads((out / "training" / f"{CASE}.json").read_text())
    sc = quad_ftc.scenario({**case["base"], **json.loads((out / "tuned-scenario.json").read_text())})
    # A rotor loses 30 % inside the run, so the fault path is flown too.
    sc["plant"]["rotors"]["effectiveness"] = [0.7, 1.0, 1.0, 1.0]
    sc["plant"]["rotors"]["effectiveness_time"] = [2.5, 0.0, 0.0, 0.0]
    # The plant's values as an .ssv, the way `ftc airframe ssv` or cosim_bridge give them.
    import cosim_bridge

    plant_ssv = tmp_path / "plant.ssv"
    plant_ssv.write_text(tune_auto.ssv_text("QuadrotorPlant",
                                            cosim_bridge.plant_params(sc["plant"]), "plant"))
    ssp = ssp_archive(tmp_path / "tuned.ssp", fmu)
    tuned_ssv = read_ssv(str(out / "tuned.ssv"))
    assert {p.name.split(".", 1)[0] for p in tuned_ssv.parameters} == {fmu}
    got = ssp_run(ssp, fmu, [read_ssv(str(plant_ssv)), tuned_ssv])
    n = int(round(STOP / H))
    want = native_jacobi(sc, n)
    worst = {k: float(np.max(np.abs(got[k] - want[k]))) for k in want}
    assert np.ptp(want["roll"]) > 0.05 and np.max(np.abs(want["Mx"])) > 0.0
    assert all(np.all(np.isfinite(v)) for v in got.values())
    bad = {k: e for k, e in worst.items() if not e <= TOL}
    assert not bad, f"fmpy's SSP master with tuned.ssv differs from the native run: {bad}"
    print(f"{controller}: SSP vs native, max |diff| {max(worst.values()):.3e}")
    # The .ssv is what made the difference: the same master without it (the controller FMU's
    # start values) flies another run. Not the untuned gains: where the study keeps its trial
    # 0 (the controller's own defaults scored best), those are the tuned run.
    other = ssp_run(ssp, fmu, [read_ssv(str(plant_ssv))])
    assert max(float(np.max(np.abs(other[k] - want[k]))) for k in want) > 1e-6
