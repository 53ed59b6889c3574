"""The FMI cross-check tree (`cargo xtask cross-check` -> target/cross-check/) and the
fmi-ls-ref reference results inside every FMU (docs/fmu.md, "Reference results").

- fmpy's validator (`python -m fmpy.cross_check.validate_vendor_repo`) finds 0 problems. It
  only looks at FMI 1.0/2.0 and the platforms c-code, darwin64, linux32, linux64, win32,
  win64, so its per-FMU check (`validate_test_fmu`) is also run on every other directory
  (FMI 3.0, aarch64-linux).
- Each reference file has at most 10 variables, every file is under 1 MB, the reference
  spans StartTime to StopTime, the input file holds every continuous input.
- Each `_ref.csv` is what fmpy computes with the FMU and its `_in.csv`, to 1e-12.
- Each `.fmu` carries the layered standard's manifest and files, and they are the tree's.
"""

import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file

from conftest import FMU_DIR, NAMES, ROOT

TREE = os.path.join(ROOT, "target", "cross-check")
VERSION = re.search(r'^version = "([^"]+)"', open(os.path.join(ROOT, "Cargo.toml")).read(), re.M).group(1)
PLATFORMS = ["linux64", "win64", "aarch64-linux"]
FMI = {"2.0": FMU_DIR, "3.0": os.path.join(FMU_DIR, "fmi3")}
LS_DIR = "extra/org.fmi-standard.fmi-ls-ref"
LS_NS = "http://fmi-standard.org/fmi-ls-manifest"
LS_DESCRIPTION = "Layered Standard providing information on related files included in an FMU."
# The role pattern of the layered standard's schema (fmi3LayeredStandardReferenceManifest.xsd, v1.0.0-beta.1).
ROLE = re.compile(r"(document|requirement|specification|model|parameter|system|testcase|experiment(/(smoke-test|validation|uncertainty-analysis))?|result|method|rationale|report|request|delivery|configuration|signature|serialized-state(/.*)?|meta-data|other)")
TOL = 1e-12


def model_dir(fmi, platform, name):
    return os.path.join(TREE, "fmus", fmi, "cs", platform, "quad-ftc", VERSION, name)


@pytest.fixture(scope="session")
def tree():
    """target/cross-check, written afresh from the FMUs of `cargo xtask fmu`."""
    r = subprocess.run(["cargo", "xtask", "cross-check"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, f"cargo xtask cross-check failed:\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    return TREE


def all_dirs():
    return [(f, p, n) for f in FMI for p in PLATFORMS for n in NAMES]


def test_fmpy_validator_reports_no_problem(tree):
    r = subprocess.run([sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", tree], capture_output=True, text=True)
    print(r.stdout)
    assert f"0 problems found in {tree}" in r.stdout, r.stdout
    assert r.returncode == 0, r.stdout + r.stderr
    # It counts every model directory, whether or not its version and platform are ones it checks.
    assert f"Validated {len(all_dirs())} FMUs and 0 results" in r.stdout, r.stdout


@pytest.mark.parametrize("fmi,platform,name", all_dirs())
def test_every_directory_passes_the_validators_checks(tree, fmi, platform, name):
    """validate_test_fmu for the directories the command-line validator skips too."""
    assert validate_test_fmu(model_dir(fmi, platform, name)) == []


@pytest.mark.parametrize("fmi,platform,name", all_dirs())
def test_files_within_the_rules(tree, fmi, platform, name):
    d = model_dir(fmi, platform, name)
    expected = {f"{name}.fmu", f"{name}_ref.csv", f"{name}_ref.opt", "README.md"}
    md = read_model_description(os.path.join(d, name + ".fmu"))
    inputs = [v.name for v in md.modelVariables if v.causality == "input" and v.type in ("Real", "Float64") and v.variability == "continuous"]
    if inputs:
        expected.add(f"{name}_in.csv")
    assert set(os.listdir(d)) == expected
    for f in os.listdir(d):
        assert os.path.getsize(os.path.join(d, f)) < (10e6 if f.endswith(".fmu") else 1e6), f
    with open(os.path.join(d, f"{name}_ref.csv")) as fh:
        header = fh.readline().rstrip("\n").split(",")
    assert header[0] == '"time"' and all(h.startswith('"') and h.endswith('"') for h in header), header
    assert 1 <= len(header) - 1 <= 10, header
    opt = read_ref_opt_file(os.path.join(d, f"{name}_ref.opt"))
    ref = read_csv(os.path.join(d, f"{name}_ref.csv"))
    assert ref["time"][0] == opt["StartTime"] and ref["time"][-1] == pytest.approx(opt["StopTime"], abs=1e-12)
    assert np.all(np.diff(ref["time"]) > 0)
    if inputs:
        inp = read_csv(os.path.join(d, f"{name}_in.csv"))
        assert list(inp.dtype.names) == ["time"] + inputs, "every continuous input, in modelDescription order"
        assert inp["time"][-1] == pytest.approx(opt["StopTime"], abs=1e-12)


def fmpy_reference(fmu, name, d):
    """fmpy's run of the FMU with the directory's input file, on the reference's rows."""
    opt = read_ref_opt_file(os.path.join(d, f"{name}_ref.opt"))
    ref = read_csv(os.path.join(d, f"{name}_ref.csv"))
    in_path = os.path.join(d, f"{name}_in.csv")
    inp = read_csv(in_path) if os.path.exists(in_path) else None
    res = simulate_fmu(fmu, start_time=opt["StartTime"], stop_time=opt["StopTime"], output_interval=opt["StepSize"], input=inp, output=list(ref.dtype.names[1:]))
    every = int(round(opt["OutputIntervalLength"] / opt["StepSize"]))
    return ref, res[::every]


@pytest.mark.parametrize("fmi", list(FMI))
@pytest.mark.parametrize("name", NAMES)
def test_reference_is_what_fmpy_computes(tree, fmi, name):
    d = model_dir(fmi, "linux64", name)
    for p in PLATFORMS[1:]:
        for f in os.listdir(d):
            with open(os.path.join(d, f), "rb") as a, open(os.path.join(model_dir(fmi, p, name), f), "rb") as b:
                same = a.read() == b.read()
            assert same or f == "README.md", f"{p}/{f} differs from linux64's"
    ref, res = fmpy_reference(os.path.join(d, name + ".fmu"), name, d)
    assert len(res) == len(ref)
    assert np.max(np.abs(res["time"] - ref["time"])) <= TOL
    worst = max((float(np.max(np.abs(res[n] - ref[n]))), n) for n in ref.dtype.names[1:])
    print(f"FMI {fmi} {name}: {len(ref)} rows, max |fmpy - ref| = {worst[0]:.3e} ({worst[1]})")
    assert worst[0] <= TOL, f"{worst[1]} differs by {worst[0]:.3e}"
    # Same doubles in, same arithmetic: the run is bit-identical. 1e-12 alone would let a
    # recorder that steps with a constant 1 ms instead of fmpy's t(k+1) - t(k) through (it
    # was tried: 6.8e-13 in the plant's roll).
    for n in ref.dtype.names:
        assert np.array_equal(res[n], ref[n]), f"{n}: fmpy's run is not bit-identical to the reference"
    moving = [n for n in ref.dtype.names[1:] if np.ptp(ref[n]) > 0]
    assert moving, "the reference never changes: the comparison would be vacuous"


@pytest.mark.parametrize("fmi", list(FMI))
@pytest.mark.parametrize("name", NAMES)
def test_fmu_carries_fmi_ls_ref(tree, fmi, name):
    """The layered standard's manifest and files, as its specification (v1.0.0-beta.1) asks."""
    path = os.path.join(FMI[fmi], name + ".fmu")
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        manifest = z.read(f"{LS_DIR}/fmi-ls-manifest.xml")
        files = {n[len(LS_DIR) + 1:]: z.read(n) for n in names if n.startswith(LS_DIR + "/")}
        doc = z.read("documentation/fmi-ls-ref.txt").decode()
        index = z.read("documentation/index.html").decode()
    root = ET.fromstring(manifest)
    assert root.tag == "fmiReferences"
    assert root.attrib == {f"{{{LS_NS}}}fmi-ls-name": "org.fmi-standard.fmi-ls-ref", f"{{{LS_NS}}}fmi-ls-version": "1.0.0-beta.1", f"{{{LS_NS}}}fmi-ls-description": LS_DESCRIPTION}
    related = root.findall("Related")
    assert [c.tag for c in root] == ["Related"] * len(related)
    sources = set()
    for r in related:
        assert set(r.attrib) == {"type", "source", "role", "description"}
        assert ROLE.fullmatch(r.attrib["role"]), r.attrib["role"]
        assert r.attrib["type"] == "text/csv" and r.attrib["description"]
        assert all(c.tag == "Label" and c.attrib.get("name") for c in r)
        sources.add(r.attrib["source"])
    roles = {r.attrib["source"]: r.attrib["role"] for r in related}
    assert roles[f"{name}_ref.csv"] == "result" and roles[f"{name}_ref.opt"] == "experiment"
    # Every described file is in the archive, next to the manifest, and nothing else is there.
    assert set(files) == sources | {"fmi-ls-manifest.xml"}
    # The files are the tree's, which fmpy reproduces (test_reference_is_what_fmpy_computes).
    d = model_dir(fmi, "linux64", name)
    for f in sources:
        with open(os.path.join(d, f), "rb") as fh:
            assert files[f] == fh.read(), f
    assert "fmi-ls-ref.txt" in index and name in doc


def test_cross_check_refuses_without_fmi3(tree, tmp_path):
    """Without target/fmu/fmi3 the command fails and says what to run (no silent 2.0-only tree)."""
    target = tmp_path / "target"
    os.makedirs(target / "fmu")
    for n in NAMES:
        os.symlink(os.path.join(FMU_DIR, n + ".fmu"), target / "fmu" / (n + ".fmu"))
    # The xtask binary that `cargo xtask cross-check` (the tree fixture) just built, pointed at
    # a target directory with only the FMI 2.0 FMUs.
    exe = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "debug", "xtask")
    r = subprocess.run([exe, "cross-check"], cwd=ROOT, env=dict(os.environ, CARGO_TARGET_DIR=str(target)), capture_output=True, text=True)
    assert r.returncode != 0
    assert "fmi3" in r.stderr and "run `cargo xtask fmu` first" in r.stderr, r.stderr
    assert not os.path.exists(target / "cross-check"), "nothing may be written"
