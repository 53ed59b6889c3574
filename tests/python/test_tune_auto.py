"""The auto-tuner (examples/tune_auto.py) end to end at a tiny budget: its outputs agree with
each other and with the runner, a run killed mid-generation and resumed ends with the same
trials as an uninterrupted one, and the Dask path gives the same trials as the native one."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

quad_ftc = pytest.importorskip("quad_ftc")
optuna = pytest.importorskip("optuna")

ROOT = Path(__file__).resolve().parents[2]
import tune_auto  # noqa: E402  (after the importorskip above)

AIRFRAME, CONTROLLER = "crazyflie", "ftc_hardened"
POP = tune_auto.popsize(len(tune_auto.CONTROLLERS[CONTROLLER].space))
# Trial 0 (the controller's own gains) and two CMA-ES generations: the second is asked
# from the state the first one told, restored from the storage.
TRIALS = 1 + 2 * POP
ARGS = ["--airframe", AIRFRAME, "--controller", CONTROLLER, "--trials", str(TRIALS),
        "--seed", "7"]


def trials_of(out):
    study = optuna.load_study(study_name=f"{AIRFRAME}-{CONTROLLER}",
                              storage=f"sqlite:///{out / 'study.db'}")
    return [(t.number, t.state.name, t.params, t.value) for t in study.trials]


def cli(out, *extra, **kw):
    return subprocess.Popen([sys.executable, str(ROOT / "examples" / "tune_auto.py"), *ARGS,
                             "--out", str(out), *extra], cwd=ROOT, stderr=subprocess.PIPE,
                            text=True, **kw)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("tune") / "a"
    p = cli(out, "--threads", "2")
    _, err = p.communicate(timeout=600)
    assert p.returncode == 0, err
    return out, err


def test_end_to_end_outputs_agree(uninterrupted):
    out, err = uninterrupted
    # Progress: one line per generation with the best so far.
    assert f"trial {TRIALS}/{TRIALS}" in err and "runs/s" in err, err
    summary = json.loads((out / "summary.json").read_text())
    tr = trials_of(out)
    assert len(tr) == TRIALS and all(s == "COMPLETE" for _, s, _, _ in tr)
    best = min(tr, key=lambda t: (t[3], t[0]))
    assert summary["best_trial"] == best[0] and summary["best_score"] == best[3]
    ctl = tune_auto.CONTROLLERS[CONTROLLER]
    base = tune_auto.base_controller(ctl, AIRFRAME)
    # Trial 0 is the controller's own gains (the family preset's hardened law).
    assert tr[0][2] == tune_auto.start_values(ctl, base)
    tuned = json.loads((out / "tuned-scenario.json").read_text())["controller"]
    assert tuned == tune_auto.with_params(base, ctl, best[2])
    assert tuned["params"]["hardened"]["attitude_gain"] == [best[2]["attitude_gain"]] * 3
    # The written training campaign re-run by the runner gives the best trial's score.
    ev = tune_auto.Evaluator(threads=2)
    again = ev.scores(AIRFRAME, [tuned], 7)[0]["score"]
    assert again == best[3]
    for case in tune_auto.CASES:
        spec = json.loads((out / "training" / f"{case}.json").read_text())
        assert spec["factors"][0]["labels"] == ["default", "tuned"]
        assert spec["factors"][0]["values"][1] == tuned
        assert quad_ftc.campaign_size(spec) >= 2
    # FMU start values: every registry entry, the tuned values among them; the .ssv the same.
    sv = json.loads((out / "fmu-start-values.json").read_text())["FtcController"]
    assert sv["hardened_attitude_gain_x"] == sv["hardened_attitude_gain_z"] == best[2]["attitude_gain"]
    assert sv["hardened_rate_gain_y"] == best[2]["rate_gain"]
    assert sv["law"] == 2 and sv["moment_limit_y"] == tuned["params"]["moment_limit"][1]
    from fmpy.ssp.ssd import read_ssv

    ps = read_ssv(str(out / "tuned.ssv"))
    got = {p.name: p.value for p in ps.parameters}
    assert len(got) == len(sv)
    for k, v in sv.items():
        g = got[f"FtcController.{k}"]
        assert (g == str(v).lower()) if isinstance(v, bool) else float(g) == float(v), k
    assert (out / "history.png").stat().st_size > 1000
    assert "![optimisation history](history.png)" in (out / "report.md").read_text()


def test_killed_and_resumed_equals_uninterrupted(uninterrupted, tmp_path):
    out = tmp_path / "b"
    p = cli(out, "--threads", "2")
    # Kill it inside the first CMA-ES generation (after trial 0 is told).
    for line in p.stderr:
        if f"trial 1/{TRIALS}" in line:
            break
    time.sleep(0.3)
    p.send_signal(signal.SIGKILL)
    p.wait(timeout=60)
    left = trials_of(out)
    assert len(left) < TRIALS, "the run finished before it was killed"
    assert any(s == "RUNNING" for _, s, _, _ in left), left  # asked, never told
    again = cli(out, "--threads", "2", "--resume")
    _, err = again.communicate(timeout=600)
    assert again.returncode == 0, err
    assert trials_of(out) == trials_of(uninterrupted[0])
    # Without --resume an existing study is refused, naming the option.
    r = cli(out)
    _, err = r.communicate(timeout=120)
    assert r.returncode != 0 and "--resume" in err


def test_dask_local_cluster_equals_native(uninterrupted, tmp_path):
    out = tmp_path / "c"
    p = cli(out, "--dask-workers", "2")
    _, err = p.communicate(timeout=600)
    assert p.returncode == 0, err
    assert trials_of(out) == trials_of(uninterrupted[0])
    a = json.loads((uninterrupted[0] / "summary.json").read_text())
    b = json.loads((out / "summary.json").read_text())
    assert a["params"] == b["params"] and a["best_score"] == b["best_score"]


def test_bad_input_is_refused_with_its_option(tmp_path):
    for extra, word in ((["--trials", "0"], "--trials"), (["--threads", "0"], "--threads")):
        r = subprocess.run([sys.executable, str(ROOT / "examples" / "tune_auto.py"),
                            "--airframe", AIRFRAME, "--controller", CONTROLLER,
                            "--out", str(tmp_path / "x"), *extra],
                           cwd=ROOT, capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and word in r.stderr, r.stderr
    assert not (tmp_path / "x").exists()


def test_a_study_made_under_other_controller_defaults_is_not_resumed(tmp_path, monkeypatch):
    """The study's key holds the digest of the controller the tuner starts from (every default
    of its law on this airframe): a study made before the law's defaults changed is refused on
    --resume, instead of being continued with trials the old law scored."""
    import types

    ctl = tune_auto.CONTROLLERS[CONTROLLER]
    args = types.SimpleNamespace(airframe=AIRFRAME, seed=7)
    storage = f"sqlite:///{tmp_path / 'study.db'}"
    now = tune_auto.config_of(args, ctl)
    tune_auto.open_study(storage, "s", now, resume=False)
    real = tune_auto.base_controller

    def older(c, af):
        b = real(c, af)
        b["params"]["hardened"]["observer_bandwidth"] = 50.0
        return b

    monkeypatch.setattr(tune_auto, "base_controller", older)
    with pytest.raises(SystemExit, match="or its defaults"):
        tune_auto.open_study(storage, "s", tune_auto.config_of(args, ctl), resume=True)
    monkeypatch.setattr(tune_auto, "base_controller", real)
    assert tune_auto.open_study(storage, "s", tune_auto.config_of(args, ctl), resume=True)
