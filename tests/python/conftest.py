"""Shared fixtures: the FMUs (built by `cargo xtask fmu`), the master in examples/cosim.py
and the native simulator's CSVs (`ftc simulate`) to compare against."""

import json
import os
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU_DIR = os.path.join(ROOT, "target", "fmu")
NAMES = ["FtcController", "SmcNdoController", "PidController", "QuadrotorPlant", "AttitudeReference"]

# The presets' parameters (crates/ftc-core/src/scenario/presets.rs): Case 1 offsets and Case 2.
CASE1 = [("paper-case1-dx-m4cm", -0.04), ("paper-case1-dx-m1cm", -0.01), ("paper-case1-dx-p3cm", 0.03), ("paper-case1-dx-p4.5cm", 0.045)]
CASE2_OFFSET = 0.045


def pytest_configure(config):
    missing = [n for n in NAMES for d in (FMU_DIR, os.path.join(FMU_DIR, "fmi3")) if not os.path.exists(os.path.join(d, n + ".fmu"))]
    if missing:
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True)


def fmu_path(name):
    return os.path.join(FMU_DIR, name + ".fmu")


def load_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {h: data[:, i] for i, h in enumerate(header)}


@pytest.fixture(scope="session")
def native(tmp_path_factory):
    """Native runs of paper-case1 and paper-case2 by the CLI, keyed by preset name."""
    d = tmp_path_factory.mktemp("native")
    runs = {}
    for group in ("paper-case1", "paper-case2"):
        out = d / "run.csv"
        subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", "simulate", group, "--out", str(out)], cwd=ROOT, check=True, capture_output=True)
    for f in os.listdir(d):
        if f.startswith("run.") and f.endswith(".csv"):
            runs[f[len("run."):-len(".csv")]] = load_csv(d / f)
    return runs


@pytest.fixture(scope="session")
def registry():
    """The parameter registry as `ftc registry` exports it (tables of every FMU)."""
    cmd = ["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", "registry"]
    return json.loads(subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout)
