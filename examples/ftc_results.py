"""Shared helpers of the paper-reproduction scripts (paper_case1.py, paper_case2.py, report.py).

- Scenarios are the core's scenario files: `ftc show <preset>` prints them, we edit the JSON.
- `simulate(scenario)` runs one closed loop through a backend:
    * "fmu":    FtcController/SmcNdoController.fmu against QuadrotorPlant.fmu through fmpy
                (examples/cosim.py, the FMU work's master);
    * "native": the `ftc` CLI (crates/ftc-cli), same core, used for the robustness sweep.
  Both give one array per channel of `ftc_core::sim::CHANNELS`.
- `metrics(run, scenario)` asks the core for the figures of merit (`ftc metrics`), and
  `CHANNELS` is the core's channel list (`ftc channels`): nothing here restates them.
"""
from __future__ import annotations

import copy
import json
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
FTC_BIN = ROOT / "target" / "release" / "ftc"
FMU_DIR = ROOT / "target" / "fmu"

AXES = ["roll", "pitch", "yaw"]
RATES = ["p", "q", "r"]
MOMENTS = ["Mx", "My", "Mz"]



# ----------------------------------------------------------------------------- CLI / presets

# What the CLI is built from: a binary older than any of these is rebuilt, so a checkout that
# adds a subcommand (`channels`, `metrics`) is not met by a stale `ftc`.
CLI_SOURCES = ["crates/ftc-core/src", "crates/ftc-cli/src", "crates/ftc-campaign/src", "examples/airframes"]


_CLI_CHECKED = False


def cli_is_stale() -> bool:
    built = FTC_BIN.stat().st_mtime
    return any(p.stat().st_mtime > built for d in CLI_SOURCES for p in (ROOT / d).rglob("*") if p.is_file())


def ensure_cli() -> Path:
    """Build the native CLI if it is missing or older than its sources (it prints the presets
    and runs the sweep). The examples need only `show`, `simulate`, `channels` and `metrics`, so
    it is built without the `campaign` feature (no rayon or Parquet: about half the build);
    `cargo build --release -p ftc-cli` (or any `cargo run -p ftc-cli`) builds the full CLI over
    it."""
    global _CLI_CHECKED
    if not _CLI_CHECKED and (not FTC_BIN.exists() or cli_is_stale()):
        subprocess.run(["cargo", "build", "--release", "-p", "ftc-cli", "--no-default-features", "--quiet"], cwd=ROOT, check=True)
        # Cargo found it up to date or rebuilt it; either way it is current now (a source
        # the CLI does not depend on must not trigger a build on every call).
        os.utime(FTC_BIN)
    _CLI_CHECKED = True
    return FTC_BIN


_PRESETS: dict = {}

# ftc_core::sim::CHANNELS, in CSV column order, as the core lists them.
CHANNELS = json.loads(subprocess.run([str(ensure_cli()), "channels"], cwd=ROOT, check=True, capture_output=True,
                                     text=True).stdout)


def preset(name: str) -> dict:
    """The scenario file of a built-in preset (`ftc show <name>`), a fresh copy each call."""
    if name not in _PRESETS:
        out = subprocess.run([str(ensure_cli()), "show", name], cwd=ROOT, check=True, capture_output=True, text=True).stdout
        _PRESETS[name] = json.loads(out)
    return copy.deepcopy(_PRESETS[name])


def variant(scenario: dict, name: str, description: str | None = None, **changes) -> dict:
    """A copy of `scenario` with dotted-path changes, e.g. plant__effectiveness=[0.2, 0.17, 0.2]
    or controller__params__penalty="signed"."""
    s = copy.deepcopy(scenario)
    s["name"] = name
    if description is not None:
        s["description"] = description
    for key, value in changes.items():
        path = key.split("__")
        node = s
        for p in path[:-1]:
            node = node[p]
        if path[-1] not in node:
            raise KeyError(f"{key}: no such field in the scenario file")
        node[path[-1]] = value
    return s


def controller_kind(scenario: dict) -> str:
    return scenario["controller"]["type"]


def boundary(scenario: dict) -> np.ndarray:
    """k_b √c_κ per axis: the FTC's own, or the default FTC's for the baseline
    (ftc_core::sim::boundary_for)."""
    if controller_kind(scenario) == "ftc":
        p = scenario["controller"]["params"]
    else:
        p = default_ftc_params()
    return np.array(p["kb"]) * np.sqrt(np.array(p["c_kappa"]))


_DEFAULT_FTC = None


def default_ftc_params() -> dict:
    global _DEFAULT_FTC
    if _DEFAULT_FTC is None:
        _DEFAULT_FTC = preset("paper-case1-dx-m4cm")["controller"]["params"]
    return _DEFAULT_FTC


# ----------------------------------------------------------------------------- backends

def fmu_available() -> bool:
    try:
        import cosim  # noqa: F401
    except ImportError:
        return False
    return True


def default_backend() -> str:
    """"fmu" (the point of the case scripts), unless FTC_BACKEND says otherwise."""
    b = os.environ.get("FTC_BACKEND", "fmu")
    if b == "fmu" and not fmu_available():
        raise SystemExit("examples/cosim.py (the fmpy master) cannot be imported; use --backend native or FTC_BACKEND=native")
    return b


def ensure_fmus() -> None:
    names = ["FtcController", "SmcNdoController", "QuadrotorPlant"]
    if not all((FMU_DIR / f"{n}.fmu").exists() for n in names):
        subprocess.run(["cargo", "xtask", "fmu", "--host-only"], cwd=ROOT, check=True)


def simulate_native(scenario: dict, csv_path: Path | None = None) -> dict:
    """Run one scenario with the `ftc` CLI; returns {channel: array} plus "_summary"."""
    ensure_cli()
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "scenario.json"
        spec.write_text(json.dumps(scenario))
        csv = Path(csv_path) if csv_path is not None else Path(tmp) / "run.csv"
        summ = Path(tmp) / "summary.json"
        subprocess.run([str(FTC_BIN), "simulate", str(spec), "--out", str(csv), "--summary", str(summ)],
                       cwd=ROOT, check=True, capture_output=True, text=True)
        # An open file, not a path: numpy resolves a path against the working directory,
        # which fmpy changes (and an FMU's cleanup may delete) while another thread loads.
        with open(csv) as fh:
            data = np.loadtxt(fh, delimiter=",", skiprows=1, ndmin=2)
        summary = json.loads(summ.read_text())
    run = {c: data[:, i] for i, c in enumerate(CHANNELS)}
    run["_summary"] = summary
    run["_backend"] = "native"
    return run


def summary_native(scenario: dict) -> dict:
    """Only the CLI's metrics (CSV discarded): the fast path of the robustness sweep."""
    ensure_cli()
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "scenario.json"
        spec.write_text(json.dumps(scenario))
        summ = Path(tmp) / "summary.json"
        subprocess.run([str(FTC_BIN), "simulate", str(spec), "--out", os.devnull, "--summary", str(summ)],
                       cwd=ROOT, check=True, capture_output=True, text=True)
        return json.loads(summ.read_text())


def simulate_fmu(scenario: dict, csv_path: Path | None = None) -> dict:
    """Co-simulate the scenario through fmpy with examples/cosim.py."""
    ensure_fmus()
    import cosim_bridge  # local adapter from scenario files to cosim.py (examples/cosim_bridge.py)
    run = cosim_bridge.run_scenario(scenario)
    run["_backend"] = "fmu"
    if csv_path is not None:
        write_csv(run, csv_path)
    return run


def simulate(scenario: dict, csv_path: Path | None = None, backend: str | None = None) -> dict:
    backend = backend or default_backend()
    if backend == "fmu":
        return simulate_fmu(scenario, csv_path)
    if backend == "native":
        return simulate_native(scenario, csv_path)
    raise ValueError(f"unknown backend {backend!r} (fmu | native)")


def write_csv(run: dict, path: Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = np.column_stack([run[c] for c in CHANNELS])
    np.savetxt(path, data, delimiter=",", header=",".join(CHANNELS), comments="", fmt="%.17g")


# ----------------------------------------------------------------------------- metrics

def metrics(run: dict, scenario: dict) -> dict:
    """The figures of merit of a run, computed by the core (`ftc metrics`, the definitions of
    crates/ftc-core/src/metrics.rs). A native run carries the core's own summary; any other
    (an FMU co-simulation) is handed to the core as a CSV in shortest round-trip form, so the
    figures are the same to the bit as for the same channels logged natively."""
    if "_summary" in run:
        return run["_summary"]
    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "scenario.json"
        spec.write_text(json.dumps(scenario))
        csv = Path(tmp) / "run.csv"
        data = np.column_stack([np.asarray(run[c], dtype=float) for c in CHANNELS])
        with open(csv, "w") as fh:
            fh.write(",".join(CHANNELS) + "\n")
            fh.writelines(",".join(map(repr, row)) + "\n" for row in data.tolist())
        cmd = [str(ensure_cli()), "metrics", str(csv), "--scenario", str(spec)]
        if run.get("_stopped_early"):
            cmd += ["--stopped-early", str(run["_stopped_early"])]
        out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if out.returncode != 0:
            raise RuntimeError(f"ftc metrics: {out.stderr.strip()}")
        return json.loads(out.stdout)


def last_window_max_error(run: dict, window: float) -> list:
    t = run["time"]
    w = t >= t[-1] - window + 1e-12
    err = np.abs(np.column_stack([run[a] - run[a + "_ref"] for a in AXES]))
    return err[w].max(axis=0).tolist()


# ----------------------------------------------------------------------------- formatting

def fmt(x: float, digits: int = 3) -> str:
    """Deterministic rounding for the report: `digits` significant figures."""
    if x is None or not np.isfinite(x):
        return "—"
    if x == 0:
        return "0"
    return f"{x:.{digits}g}" if abs(x) >= 1e-3 else f"{x:.{digits - 1}e}"


def savefig(fig, path: Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90, metadata={"Software": None})
    import matplotlib.pyplot as plt
    plt.close(fig)


def duration_override(scenario: dict, duration: float | None) -> dict:
    if duration is None:
        return scenario
    s = copy.deepcopy(scenario)
    s["duration"] = float(duration)
    s["transient"] = min(float(s["transient"]), float(duration) / 2)
    return s


def write_summary(out_dir: Path, key: str, table: list, backend: str):
    """Merge one case's table into `out_dir/summary.json` under `key`."""
    path = out_dir / "summary.json"
    data = json.loads(path.read_text()) if path.exists() else {}
    data[key] = {"backend": backend, "runs": [{k: v for k, v in row.items() if k != "scenario"} for row in table]}
    path.write_text(json.dumps(data, indent=2) + "\n")
    return path


def case_main(doc: str, run, key: str, argv=None):
    """The command line shared by paper_case1.py and paper_case2.py: run the case, write its
    CSVs, figures and summary entry."""
    import argparse

    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "out")
    ap.add_argument("--duration", type=float, default=None, help="shorter horizon (s) for a quick run")
    ap.add_argument("--backend", choices=["fmu", "native"], default=None)
    a = ap.parse_args(argv)
    res = run(a.out, a.out / "fig", a.duration, a.backend)
    s = write_summary(a.out, key, res["table"], res["backend"])
    n = key.replace("case", "case ")
    print(f"{n}: {len(res['table'])} runs ({res['backend']}), CSVs in {a.out}, figures in {a.out / 'fig'}, summary {s}")
