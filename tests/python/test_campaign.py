"""quad_ftc against the ftc CLI: the same closed loop and campaign rows, bit for bit."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

quad_ftc = pytest.importorskip("quad_ftc")
pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")

ROOT = Path(__file__).resolve().parents[2]
SMOKE = ROOT / "examples" / "campaigns" / "smoke.json"
ENVELOPE = ROOT / "examples" / "campaigns" / "envelope.json"


def ftc(*args, **kw):
    return subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", *args],
                          cwd=ROOT, check=True, capture_output=True, text=True, **kw)


def read_csv_exact(path):
    """The CSV with Python's correctly rounded float parse, one array per column."""
    lines = Path(path).read_text().splitlines()
    header = lines[0].split(",")
    rows = [[float(c) for c in line.split(",")] for line in lines[1:]]
    data = np.array(rows, dtype=np.float64)
    return {h: data[:, i] for i, h in enumerate(header)}


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("preset", ["paper-case2-constrained", "paper-case2-smc-ndo"])
def test_simulate_equals_cli_csv_bit_for_bit(tmp_path, preset):
    sc = json.loads(ftc("show", preset).stdout)
    sc["duration"] = 3.0
    f = tmp_path / "s.json"
    f.write_text(json.dumps(sc))
    ftc("simulate", str(f), "--out", str(tmp_path / "r.csv"))
    cli = read_csv_exact(tmp_path / "r.csv")
    py = quad_ftc.simulate(sc)
    assert list(cli) == list(quad_ftc.CHANNELS)
    for ch in quad_ftc.CHANNELS:
        assert same_bits(py[ch], cli[ch]), ch
    assert "stopped_early" not in py


def test_metrics_of_a_simulated_run_equal_the_cli_summary(tmp_path):
    """quad_ftc.metrics judges a run with the core's definitions: on simulate's channels it
    gives `ftc simulate`'s summary; a run that stopped early is not bounded; a missing channel
    is refused by name."""
    sc = json.loads(ftc("show", "hardened-case2-constrained").stdout)
    sc["duration"] = 3.0
    f = tmp_path / "s.json"
    f.write_text(json.dumps(sc))
    ftc("simulate", str(f), "--out", os.devnull, "--summary", str(tmp_path / "m.json"))
    run = quad_ftc.simulate(sc)
    assert quad_ftc.metrics(run, sc) == json.loads((tmp_path / "m.json").read_text())
    assert not quad_ftc.metrics({**run, "stopped_early": "test"}, sc)["bounded"]
    del run["sat_x"]
    with pytest.raises(quad_ftc.QuadFtcError, match="no channel `sat_x`"):
        quad_ftc.metrics(run, sc)


def table_of_dir(d):
    t = pq.read_table(d)
    return t.sort_by("id")


def test_native_campaign_same_rows_for_1_and_2_threads_and_1_and_3_shards(tmp_path):
    ftc("campaign", str(SMOKE), "--out", str(tmp_path / "t1"), "--threads", "1")
    ftc("campaign", str(SMOKE), "--out", str(tmp_path / "t2"), "--threads", "2")
    for i in range(3):
        ftc("campaign", str(SMOKE), "--out", str(tmp_path / "s3"), "--shard", f"{i}/3", "--resume")
    t1, t2, s3 = (pq.read_table(tmp_path / d) for d in ("t1", "t2", "s3"))
    assert t1.num_rows == 200
    assert t1.column("id").to_pylist() == list(range(200))  # parts in id order, no gaps
    assert t1.equals(t2) and t1.equals(s3.sort_by("id"))
    assert len(list((tmp_path / "s3").glob("part-*"))) > len(list((tmp_path / "t1").glob("part-*")))


def test_campaign_equals_cli_rows_for_any_shard_split(tmp_path):
    ftc("campaign", str(SMOKE), "--out", str(tmp_path / "cli"), "--threads", "2")
    cli = table_of_dir(tmp_path / "cli")
    whole = quad_ftc.campaign(SMOKE, shard=(0, 1), threads=1)
    assert whole.num_rows == 200 == quad_ftc.campaign_size(str(SMOKE))
    assert whole.equals(cli), "quad_ftc.campaign != ftc campaign"
    assert whole.schema.metadata == cli.schema.metadata
    thirds = pa.concat_tables([quad_ftc.campaign(json.loads(SMOKE.read_text()), shard=(i, 3))
                               for i in range(3)])
    assert thirds.equals(whole)
    failed = whole.column("failed").to_pylist()
    assert 0 < sum(failed) < 200  # both outcomes occur, so the columns are exercised
    ft = whole.column("failure_time").to_pylist()
    assert all((t is not None) == f for t, f in zip(ft, failed))


def test_step_objects_reproduce_simulate_bit_for_bit():
    sc = json.loads(ftc("show", "paper-case2-constrained").stdout)
    sc["duration"] = 1.0
    ref = quad_ftc.simulate(sc)
    plant = quad_ftc.Plant(sc["plant"])
    ctrl = quad_ftc.Ftc(sc["controller"]["params"])
    reference = quad_ftc.Reference(sc["reference"])
    h = sc["step"]
    n = round(sc["duration"] / h)
    roll, tau_x = np.empty(n), np.empty(n)
    for k in range(n):
        t = k * h
        plant.set_time(t)
        att, rates = plant.attitude, plant.rates
        ra, rr = reference.at(t)
        tau = ctrl.update(att, rates, ra, rr, h)
        plant.step(h, tau)
        roll[k], tau_x[k] = att[0], tau[0]
    assert same_bits(roll, ref["roll"])
    assert same_bits(tau_x, ref["Mx_cmd"])
    assert ctrl.status()["bound_estimate"] == ref["h_hat"][-1]


def test_errors_are_python_exceptions_with_the_core_message(tmp_path):
    with pytest.raises(quad_ftc.QuadFtcError, match=r"discount.*1\.5.*\(0, 1\)"):
        quad_ftc.Ftc({"discount": 1.5})
    with pytest.raises(ValueError, match="masss"):
        quad_ftc.Plant({"masss": 1.0})
    with pytest.raises(quad_ftc.QuadFtcError, match="known presets"):
        quad_ftc.simulate("no-such-preset")
    spec = json.loads(SMOKE.read_text())
    spec["factors"][1]["range"] = [0.1, 0.1]
    with pytest.raises(quad_ftc.QuadFtcError, match=r"factors\[1\]\.range.*min < max"):
        quad_ftc.campaign(spec)
    with pytest.raises(quad_ftc.QuadFtcError, match="shard"):
        quad_ftc.campaign(SMOKE, shard=(3, 3))
    # A refused update keeps the state: the next good update gives the same τ as a fresh one.
    c, fresh = quad_ftc.Ftc(), quad_ftc.Ftc()
    z = np.zeros(3)
    a = np.array([0.01, 0.02, 0.03])
    with pytest.raises(quad_ftc.QuadFtcError, match="not finite"):
        c.update(np.array([np.nan, 0.0, 0.0]), z, z, z, 1e-3)
    assert same_bits(c.update(a, z, z, z, 1e-3), fresh.update(a, z, z, z, 1e-3))
    with pytest.raises(quad_ftc.QuadFtcError, match="3 float64"):
        c.update(np.zeros(2), z, z, z, 1e-3)


def test_envelope_campaign_hardened_value_is_the_hardened_preset_controller():
    """docs/campaigns.md's hardened maps are only about the hardened law if the campaign's
    inline controller resolves to the one the `hardened-*` presets fly."""
    spec = json.loads(ENVELOPE.read_text())
    labels = next(f["labels"] for f in spec["factors"] if f["path"] == "controller")
    runs = spec["design"]["runs"]
    ids = {json.loads(ftc("campaign", str(ENVELOPE), "--show", str(i)).stdout)["controller"].get("params", {}).get("law"): i
           for i in (0, runs, 2 * runs)}
    assert labels == ["ftc", "ftc_hardened", "smc_ndo"] and "hardened" in ids, ids
    resolved = json.loads(ftc("campaign", str(ENVELOPE), "--show", str(ids["hardened"])).stdout)["controller"]
    preset = json.loads(ftc("show", "hardened-case1-dx-p3cm").stdout)["controller"]
    assert resolved == preset
