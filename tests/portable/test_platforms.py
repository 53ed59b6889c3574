"""Portable FMUs: every platform binary in the FMUs runs, and agrees with linux64.

The Rust harness (crates/fmu-harness) is built for linux64, win64 and aarch64-linux; each
build loads that platform's binaries out of the extracted FMUs the way an importer does
(dlopen / LoadLibrary, instantiate, init, 1000 x doStep, get, free) and prints every output
after every step. win64 runs under Wine (/usr/lib/wine/wine64, WINEARCH=win64, one WINEPREFIX
made for the session), aarch64-linux under qemu-aarch64-static with the Debian cross sysroot. Both
trajectories must equal the linux64 one to 1e-12. Both FMI versions: the FMI 2.0 FMUs
(target/fmu/, folders linux64, win64, aarch64-linux) through fmi2*, the FMI 3.0 FMUs
(target/fmu/fmi3/, folders x86_64-linux, x86_64-windows, aarch64-linux) through fmi3*
Co-Simulation without event mode.

The cross-check references (`cargo xtask cross-check`, recorded on linux64) are also
re-recorded by the win64 and aarch64-linux builds of `fmu-harness run` on their own
binaries: the text must be the same, byte for byte.

Needs target/fmu/*.fmu and target/fmu/fmi3/*.fmu from `cargo xtask fmu` (all platforms, not
--host-only) and the toolchain of scripts/setup.sh.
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
WINESERVER = "/usr/lib/wine/wineserver"
QEMU = "qemu-aarch64-static"
SYSROOT = "/usr/aarch64-linux-gnu"
TRIPLES = {"linux64": "x86_64-unknown-linux-gnu", "win64": "x86_64-pc-windows-gnu", "aarch64-linux": "aarch64-unknown-linux-gnu"}
# Per FMI version: the FMUs' directory and each platform's folder under binaries/.
VERSIONS = {
    "2.0": (FMU_DIR, {"linux64": "linux64", "win64": "win64", "aarch64-linux": "aarch64-linux"}),
    "3.0": (os.path.join(FMU_DIR, "fmi3"), {"linux64": "x86_64-linux", "win64": "x86_64-windows", "aarch64-linux": "aarch64-linux"}),
}
TOL = 1e-12


def need(path_or_tool, why):
    if shutil.which(path_or_tool) is None and not os.path.exists(path_or_tool):
        pytest.fail(f"{path_or_tool} not found: {why}; run `bash scripts/setup.sh`")


@pytest.fixture(scope="session")
def extracted(tmp_path_factory):
    """FMI version -> directory of the four FMUs, extracted; fails if any lacks a platform's binary."""
    out = {}
    for fmi, (fmu_dir, folders) in VERSIONS.items():
        root = tmp_path_factory.mktemp("fmus" + fmi.replace(".", ""))
        for name in FMUS:
            path = os.path.join(fmu_dir, name + ".fmu")
            if not os.path.exists(path):
                pytest.fail(f"{path} not found; run `cargo xtask fmu` (without --host-only)")
            with zipfile.ZipFile(path) as z:
                names = set(z.namelist())
                for folder in folders.values():
                    entry = f"binaries/{folder}/{name}.{'dll' if 'win' in folder else 'so'}"
                    assert entry in names, f"{path} lacks {entry}; build with `cargo xtask fmu` (not --host-only)"
                z.extractall(root / name)
        out[fmi] = root
    return out


@pytest.fixture(scope="session")
def harness(tmp_path_factory):
    """platform -> harness executable, one cargo build per target."""
    out = {}
    for platform, triple in TRIPLES.items():
        r = subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "fmu-harness", "--target", triple], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 0, f"cargo build -p fmu-harness --target {triple} failed:\n{r.stderr[-3000:]}"
        exe = os.path.join(TARGET_DIR, triple, "release", "fmu-harness" + (".exe" if platform == "win64" else ""))
        assert os.path.exists(exe), exe
        out[platform] = exe
    # Wine: the harness and the bcryptprimitives shim side by side (test-only; see the shim's source).
    bindir = tmp_path_factory.mktemp("winbin")
    shutil.copy(out["win64"], bindir / "fmu-harness.exe")
    src = os.path.join(ROOT, "tests", "portable", "shim", "bcryptprimitives.c")
    r = subprocess.run(["x86_64-w64-mingw32-gcc", "-shared", "-O2", "-o", str(bindir / "bcryptprimitives.dll"), src, "-ladvapi32"], capture_output=True, text=True)
    assert r.returncode == 0, f"building the Wine shim failed:\n{r.stderr}"
    out["win64"] = str(bindir / "fmu-harness.exe")
    return out


@pytest.fixture(scope="session")
def wineprefix(tmp_path_factory):
    """One Wine prefix for the session, made by `wineboot --init` before any FMU runs in it.
    On a machine where Wine was just installed, its first start once exited 1 with no output
    at all (not reproduced since): the prefix's bring-up is tried twice, with the first
    attempt's output shown, so that only Wine's own start-up is retried, never a harness run."""
    need(WINE, "Debian's wine64 runs the win64 harness")
    prefix = tmp_path_factory.mktemp("wine") / "prefix"
    env = dict(os.environ, WINEARCH="win64", WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
    tries = []
    for _ in range(2):
        r = subprocess.run([WINE, "wineboot", "--init"], env=env, capture_output=True, text=True, timeout=300)
        subprocess.run([WINESERVER, "-w"], env=env, timeout=300)
        tries.append(f"exit {r.returncode}: {r.stdout[-1000:]}{r.stderr[-1000:]}")
        if r.returncode == 0 and (prefix / "system.reg").exists():
            if len(tries) > 1:
                print(f"Wine's first start failed, the second succeeded: {tries[0]}")
            return prefix
    pytest.fail("wineboot --init failed twice:\n" + "\n".join(tries))


def execute(platform, exe, args, cwd, wineprefix, timeout=600):
    """Run the harness of `platform` with `args` (paths relative to `cwd`); returns stdout."""
    if platform == "linux64":
        cmd, env = [exe] + args, None
    elif platform == "win64":
        need(WINE, "Debian's wine64 runs the win64 harness")
        env = dict(os.environ, WINEARCH="win64", WINEPREFIX=str(wineprefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")
        # Relative paths: Wine maps the Unix working directory onto drive Z:.
        cmd = [WINE, exe] + args
    else:
        need(QEMU, "Debian's qemu-user-static runs the aarch64 harness")
        need(SYSROOT, "the aarch64 cross sysroot (libc6-arm64-cross) holds the loader and libc")
        cmd, env = [QEMU, "-L", SYSROOT, exe] + args, None
    r = subprocess.run(cmd, cwd=str(cwd), env=env, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(cmd)} exited {r.returncode}:\n{r.stderr[-3000:]}"
    return r.stdout


def closed_loop(fmi, platform, exe, extracted, controller, tmp_path, wineprefix=None):
    root = extracted[fmi]
    folder = VERSIONS[fmi][1][platform]
    text = execute(platform, exe, [os.path.relpath(root, tmp_path), folder, controller], tmp_path, wineprefix)
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    header = lines[0].split(",")
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    return header, data


@pytest.mark.parametrize("controller", ["FtcController", "SmcNdoController"])
@pytest.mark.parametrize("platform", ["win64", "aarch64-linux"])
@pytest.mark.parametrize("fmi", list(VERSIONS))
def test_platform_matches_linux64(fmi, platform, controller, extracted, harness, tmp_path, request):
    ref_header, ref = closed_loop(fmi, "linux64", harness["linux64"], extracted, controller, tmp_path)
    assert ref.shape[0] == 1000, ref.shape
    roll = ref[:, ref_header.index("QuadrotorPlant.roll")]
    assert np.all(np.isfinite(ref)) and np.ptp(roll) > 1e-3, "the linux64 closed loop did not move; the comparison would be vacuous"
    prefix = request.getfixturevalue("wineprefix") if platform == "win64" else None
    header, data = closed_loop(fmi, platform, harness[platform], extracted, controller, tmp_path, prefix)
    assert header == ref_header
    assert data.shape == ref.shape
    diff = np.abs(data - ref)
    worst = np.unravel_index(np.argmax(diff), diff.shape)
    print(f"FMI {fmi} {platform} {controller}: max |diff| vs linux64 = {diff.max():.3e} ({header[worst[1]]} at row {worst[0]}); bit-identical: {np.array_equal(data, ref)}")
    assert diff.max() <= TOL, f"{platform} differs from linux64 by {diff.max():.3e} in {header[worst[1]]} at row {worst[0]}"


@pytest.mark.parametrize("controller", ["FtcController", "SmcNdoController"])
def test_fmi3_loop_is_the_fmi2_loop(controller, extracted, harness, tmp_path):
    """One library, two interfaces: the FMI 3.0 closed loop on linux64 is the FMI 2.0 one."""
    h2, d2 = closed_loop("2.0", "linux64", harness["linux64"], extracted, controller, tmp_path)
    h3, d3 = closed_loop("3.0", "linux64", harness["linux64"], extracted, controller, tmp_path)
    assert h3 == h2 and d3.shape == d2.shape
    assert np.max(np.abs(d3 - d2)) <= TOL


@pytest.fixture(scope="session")
def cross_check_tree():
    r = subprocess.run(["cargo", "xtask", "cross-check"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, f"cargo xtask cross-check failed:\n{r.stderr[-3000:]}"
    return os.path.join(TARGET_DIR, "cross-check", "fmus")


@pytest.mark.parametrize("platform", ["win64", "aarch64-linux"])
@pytest.mark.parametrize("fmi", list(VERSIONS))
def test_cross_check_reference_on_platform(fmi, platform, cross_check_tree, extracted, harness, tmp_path_factory, request):
    """The win64 / aarch64-linux binaries record the cross-check references of linux64 exactly."""
    version = os.listdir(os.path.join(cross_check_tree, fmi, "cs", platform, "quad-ftc"))
    assert len(version) == 1, version
    work = tmp_path_factory.mktemp("xc")
    prefix = request.getfixturevalue("wineprefix") if platform == "win64" else None
    for name in FMUS:
        d = os.path.join(cross_check_tree, fmi, "cs", platform, "quad-ftc", version[0], name)
        opt = dict(line.split(", ") for line in open(os.path.join(d, name + "_ref.opt")).read().splitlines())
        with open(os.path.join(d, name + "_ref.csv")) as f:
            ref = f.read()
        outputs = [h.strip('"') for h in ref.splitlines()[0].split(",")[1:]]
        args = [os.path.relpath(extracted[fmi] / name, work), VERSIONS[fmi][1][platform], "--stop", opt["StopTime"], "--step", opt["StepSize"], "--interval", opt["OutputIntervalLength"], "--outputs", ",".join(outputs)]
        if os.path.exists(os.path.join(d, name + "_in.csv")):
            shutil.copy(os.path.join(d, name + "_in.csv"), work / "in.csv")
            args += ["--input", "in.csv"]
        text = execute(platform, harness[platform], ["run"] + args, work, prefix)
        assert text == ref, f"FMI {fmi} {name} on {platform}: the recorded reference differs from {d}"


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
