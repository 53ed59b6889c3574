"""Portable FMUs: every platform binary in the FMUs runs, and agrees with linux64.

The Rust harness (crates/fmu-harness) is built for linux64, win64 and aarch64-linux; each
build loads that platform's binaries out of the extracted FMUs the way an importer does
(dlopen / LoadLibrary, fmi2Instantiate, init, 1000 x fmi2DoStep, fmi2GetReal, free) and
prints every output after every step. win64 runs under Wine (/usr/lib/wine/wine64,
WINEARCH=win64, a fresh WINEPREFIX), aarch64-linux under qemu-aarch64-static with the
Debian cross sysroot. Both trajectories must equal the linux64 one to 1e-12.

Needs target/fmu/*.fmu from `cargo xtask fmu` (all platforms, not --host-only) and the
toolchain of scripts/setup.sh.
"""

import os
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU_DIR = os.path.join(ROOT, "target", "fmu")
TARGET_DIR = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
FMUS = ["AttitudeReference", "FtcController", "SmcNdoController", "QuadrotorPlant"]
WINE = "/usr/lib/wine/wine64"
QEMU = "qemu-aarch64-static"
SYSROOT = "/usr/aarch64-linux-gnu"
TRIPLES = {"linux64": "x86_64-unknown-linux-gnu", "win64": "x86_64-pc-windows-gnu", "aarch64-linux": "aarch64-unknown-linux-gnu"}
TOL = 1e-12


def need(path_or_tool, why):
    if shutil.which(path_or_tool) is None and not os.path.exists(path_or_tool):
        pytest.fail(f"{path_or_tool} not found: {why}; run `bash scripts/setup.sh`")


@pytest.fixture(scope="session")
def extracted(tmp_path_factory):
    """The four FMUs, extracted; fails if any lacks a platform's binary."""
    root = tmp_path_factory.mktemp("fmus")
    for name in FMUS:
        path = os.path.join(FMU_DIR, name + ".fmu")
        if not os.path.exists(path):
            pytest.fail(f"{path} not found; run `cargo xtask fmu` (without --host-only)")
        with zipfile.ZipFile(path) as z:
            names = set(z.namelist())
            for folder, ext in [("linux64", "so"), ("win64", "dll"), ("aarch64-linux", "so")]:
                entry = f"binaries/{folder}/{name}.{ext}"
                assert entry in names, f"{name}.fmu lacks {entry}; build with `cargo xtask fmu` (not --host-only)"
            z.extractall(root / name)
    return root


@pytest.fixture(scope="session")
def harness(tmp_path_factory):
    """platform folder -> harness executable, one cargo build per target."""
    out = {}
    for folder, triple in TRIPLES.items():
        r = subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "fmu-harness", "--target", triple], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 0, f"cargo build -p fmu-harness --target {triple} failed:\n{r.stderr[-3000:]}"
        exe = os.path.join(TARGET_DIR, triple, "release", "fmu-harness" + (".exe" if folder == "win64" else ""))
        assert os.path.exists(exe), exe
        out[folder] = exe
    # Wine: the harness and the bcryptprimitives shim side by side (test-only; see the shim's source).
    bindir = tmp_path_factory.mktemp("winbin")
    shutil.copy(out["win64"], bindir / "fmu-harness.exe")
    src = os.path.join(ROOT, "tests", "portable", "shim", "bcryptprimitives.c")
    r = subprocess.run(["x86_64-w64-mingw32-gcc", "-shared", "-O2", "-o", str(bindir / "bcryptprimitives.dll"), src, "-ladvapi32"], capture_output=True, text=True)
    assert r.returncode == 0, f"building the Wine shim failed:\n{r.stderr}"
    out["win64"] = str(bindir / "fmu-harness.exe")
    return out


def run(cmd, cwd, env=None, timeout=600):
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(cmd)} exited {r.returncode}:\n{r.stderr[-3000:]}"
    lines = [ln.strip() for ln in r.stdout.splitlines() if ln.strip()]
    header = lines[0].split(",")
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    return header, data


def run_platform(folder, exe, extracted, controller, tmp_path):
    if folder == "linux64":
        return run([exe, str(extracted), folder, controller], cwd=str(extracted))
    if folder == "win64":
        need(WINE, "Debian's wine64 runs the win64 harness")
        env = dict(os.environ, WINEARCH="win64", WINEPREFIX=str(tmp_path / "wineprefix"), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
        # A relative path: Wine maps the Unix working directory onto drive Z:.
        return run([WINE, exe, os.path.relpath(extracted, tmp_path), folder, controller], cwd=str(tmp_path), env=env)
    need(QEMU, "Debian's qemu-user-static runs the aarch64 harness")
    need(SYSROOT, "the aarch64 cross sysroot (libc6-arm64-cross) holds the loader and libc")
    return run([QEMU, "-L", SYSROOT, exe, str(extracted), folder, controller], cwd=str(extracted))


@pytest.mark.parametrize("controller", ["FtcController", "SmcNdoController"])
@pytest.mark.parametrize("folder", ["win64", "aarch64-linux"])
def test_platform_matches_linux64(folder, controller, extracted, harness, tmp_path):
    ref_header, ref = run_platform("linux64", harness["linux64"], extracted, controller, tmp_path)
    assert ref.shape[0] == 1000, ref.shape
    roll = ref[:, ref_header.index("QuadrotorPlant.roll")]
    assert np.all(np.isfinite(ref)) and np.ptp(roll) > 1e-3, "the linux64 closed loop did not move; the comparison would be vacuous"
    header, data = run_platform(folder, harness[folder], extracted, controller, tmp_path)
    assert header == ref_header
    assert data.shape == ref.shape
    diff = np.abs(data - ref)
    worst = np.unravel_index(np.argmax(diff), diff.shape)
    print(f"{folder} {controller}: max |diff| vs linux64 = {diff.max():.3e} ({header[worst[1]]} at row {worst[0]}); bit-identical: {np.array_equal(data, ref)}")
    assert diff.max() <= TOL, f"{folder} differs from linux64 by {diff.max():.3e} in {header[worst[1]]} at row {worst[0]}"


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validate_fmu_reports_nothing(name):
    """Three platforms in one FMU: fmpy's validation still finds no problem."""
    from fmpy import supported_platforms
    from fmpy.validation import validate_fmu

    path = os.path.join(FMU_DIR, name + ".fmu")
    assert os.path.exists(path), f"{path} not found; run `cargo xtask fmu`"
    assert validate_fmu(path) == []
    # fmpy names only the x86 platforms it could load; aarch64-linux is the FMI 3.0 tuple (docs/fmu.md).
    assert {"linux64", "win64"} <= set(supported_platforms(path))
