"""Saturation feedback through the FMUs: QuadrotorPlant.fmu's outputs Mx_allocated,
My_allocated, Mz_allocated (the moment its allocator realised from the command, before rotor
faults and motor lag) connected to FtcController.fmu's inputs of the same names, with
`hardened_saturation_feedback = true`.

The case is the core test `allocated_moment_stops_the_windup_the_limit_model_misses_
saturation_feedback` (crates/ftc-core/tests/hardened.rs): `family-small-rotor30` with the
rotors' top speed lowered to a thrust-to-weight ratio of 1.3, the controller's moment_limit
left at the full-speed authority, allocation_limit off and no disturbance, so after the 30 %
rotor loss the rotors clip where the law's own limit model never cuts.

Claims: the FMU run with the feedback connected equals the native run with it (`ftc simulate`
of the same scenario file), and the feedback stops the windup: the largest N(χ) rises less
than half as far above its start, and the largest ĥ stays below 3/4 of the run without it.
"""

import json
import subprocess

import numpy as np
import pytest

from conftest import ROOT, load_csv
from cosim import CoSim
from test_hardened_fmu import start_values

PRESET = "family-small-rotor30"
THRUST_TO_WEIGHT = 1.3
GRAVITY = 9.80665
FEEDBACK = ["Mx_allocated", "My_allocated", "Mz_allocated"]


def ftc(*args):
    cmd = ["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", *args]
    return subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def scenario(feedback):
    sc = json.loads(ftc("show", PRESET))
    plant, ctrl = sc["plant"], sc["controller"]["params"]
    r = plant["rotors"]
    hover = (plant["mass"] * GRAVITY / 4 / r["thrust_coefficient"]) ** 0.5
    r["speed_max"] = hover * THRUST_TO_WEIGHT**0.5
    plant["disturbance"]["scale"] = 0.0
    sc["duration"] = 10.0
    ctrl["hardened"]["allocation_limit"] = False
    ctrl["hardened"]["saturation_feedback"] = feedback
    return sc


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("satfb")
    reg = json.loads(ftc("registry"))
    out = {}
    for feedback in (True, False):
        sc = scenario(feedback)
        path = d / f"feedback-{feedback}.json"
        path.write_text(json.dumps(sc))
        ftc("simulate", str(path), "--out", str(d / f"native-{feedback}.csv"))
        with CoSim("FtcController") as sim:
            links = {sim.units["controller"].inputs[i]: (src.name, src.outputs[j]) for i, src, j in sim.links["controller"]}
            sim.set("QuadrotorPlant", **start_values(reg["plant"], sc["plant"]))
            sim.set("FtcController", **start_values(reg["ftc"], sc["controller"]["params"]))
            fmu = sim.run(stop=sc["duration"], step=sc["step"])
        out[feedback] = (sc, fmu, load_csv(d / f"native-{feedback}.csv"), links)
    return out


def test_the_plant_feeds_the_controller_its_allocated_moment(runs):
    _, _, _, links = runs[True]
    for name in FEEDBACK:
        assert links[name] == ("QuadrotorPlant", name)


def test_fmu_run_with_the_feedback_equals_the_native_run(runs):
    _, fmu, nat, _ = runs[True]
    keys = ("roll", "pitch", "yaw", "p", "q", "r", "Mx_cmd", "My_cmd", "Mz_cmd", "Mx", "My", "Mz")
    for k in keys + ("chi_x", "chi_y", "chi_z", "h_hat"):
        np.testing.assert_allclose(fmu[k], nat[k], rtol=0, atol=1e-12, err_msg=k)


def test_the_feedback_stops_the_windup(runs):
    growth, h = {}, {}
    for feedback in (True, False):
        _, fmu, _, _ = runs[feedback]
        growth[feedback] = max(float(np.max(fmu[f"N_{a}"])) for a in "xyz") - 1.0
        h[feedback] = float(np.max(fmu["h_hat"]))
        err = max(float(np.max(np.abs(fmu[a] - fmu[a + "_ref"]))) for a in ("roll", "pitch", "yaw"))
        print(f"feedback {feedback}: max N - 1 = {growth[feedback]:.3f}, max ĥ = {h[feedback]:.3f}, max |γ - γc| = {err:.3f} rad")
        assert err < 1.0, f"feedback {feedback}: not bounded"
    assert growth[True] < 0.5 * growth[False]
    assert h[True] < 0.75 * h[False]
