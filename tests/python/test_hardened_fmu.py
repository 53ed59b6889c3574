"""FtcController.fmu with the hardened law and the 30 g airframe's limits flies
QuadrotorPlant.fmu in rotor-level mode through a 30 % rotor loss, as a user would wire it in
fmpy: bounded, |Mx|, |My|, |Mz| never above the limits, and equal to the native run.

Every FMU start value comes from the scenario through the parameter registry (`ftc registry`):
the flat FMU name of each element and the scenario path it reads, so nothing is typed twice.
"""

import json
import re
import subprocess

import numpy as np
import pytest

from conftest import ROOT, load_csv
from cosim import CoSim

PRESET = "family-crazyflie-rotor30"


def ftc(*args):
    cmd = ["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", *args]
    return subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def element(params, path):
    """`rotors.effectiveness[2]` → params["rotors"]["effectiveness"][2]."""
    v = params
    for part in path.split("."):
        m = re.fullmatch(r"(\w+)\[(\d+)\]", part)
        v = v[m.group(1)][int(m.group(2))] if m else v[part]
    return v


def start_values(table, params):
    """FMU start values of every registry entry of `table`, read from the scenario's params."""
    out = {}
    for e in table:
        for flat, path in zip(e["flat"], e["elements"]):
            v = element(params, path)
            if e["kind"] == "choice":
                v = e["items"].index(v) + 1  # FMI enumeration values start at 1
            out[flat] = v
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("hardened")
    reg = json.loads(ftc("registry"))
    sc = json.loads(ftc("show", PRESET))
    ctrl = sc["controller"]["params"]
    assert ctrl["law"] == "hardened" and sc["plant"]["rotor_level"], "the preset is not the case"
    ftc("simulate", PRESET, "--out", str(d / "native.csv"))
    with CoSim("FtcController") as sim:
        sim.set("QuadrotorPlant", **start_values(reg["plant"], sc["plant"]))
        sim.set("FtcController", **start_values(reg["ftc"], ctrl))
        fmu = sim.run(stop=sc["duration"], step=sc["step"])
    return sc, fmu, load_csv(d / "native.csv")


def test_hardened_controller_flies_the_rotor_level_plant_within_its_limits(runs):
    sc, fmu, _ = runs
    limit = sc["controller"]["params"]["moment_limit"]
    rotors = sc["plant"]["rotors"]
    assert min(rotors["effectiveness"]) == pytest.approx(0.7), "no 30 % rotor loss in the run"
    # Bounded: the same envelope as the core's metrics (|γ − γc| < 1 rad, |ω| < 50 rad/s).
    for a, r in (("roll", "roll_ref"), ("pitch", "pitch_ref"), ("yaw", "yaw_ref")):
        assert np.all(np.isfinite(fmu[a])) and np.max(np.abs(fmu[a] - fmu[r])) < 1.0, a
    for w in ("p", "q", "r"):
        assert np.max(np.abs(fmu[w])) < 50.0, w
    # FtcController's outputs Mx, My, Mz (recorded as *_cmd; Mx.. are the plant's applied
    # moments) never exceed the limit. The hardened law's own gains no longer drive the
    # command to it here, so this bounds the output and says nothing about the clamp.
    cmd = ("Mx_cmd", "My_cmd", "Mz_cmd")
    for i, m in enumerate(cmd):
        assert np.max(np.abs(fmu[m])) <= limit[i], m


def test_hardened_fmu_run_equals_the_native_run(runs):
    _, fmu, nat = runs
    for k in ("roll", "pitch", "yaw", "p", "q", "r", "Mx_cmd", "My_cmd", "Mz_cmd", "Mx", "My", "Mz"):
        np.testing.assert_allclose(fmu[k], nat[k], rtol=0, atol=1e-12, err_msg=k)
