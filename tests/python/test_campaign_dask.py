"""Dask: a real LocalCluster of 2 worker processes runs a campaign through quad_ftc; its
dataset equals the native one, and a worker killed mid-campaign loses and doubles no run."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

quad_ftc = pytest.importorskip("quad_ftc")
distributed = pytest.importorskip("dask.distributed")
pq = pytest.importorskip("pyarrow.parquet")

ROOT = Path(__file__).resolve().parents[2]
SMOKE = ROOT / "examples" / "campaigns" / "smoke.json"
import campaign_dask  # noqa: E402  (after the importorskip above: it imports dask)


def native(spec_path, out):
    subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "ftc-cli", "--", "campaign",
                    str(spec_path), "--out", str(out), "--progress", "off"],
                   cwd=ROOT, check=True, capture_output=True)
    return pq.read_table(out).sort_by("id")


def test_local_cluster_of_two_processes_equals_native(tmp_path):
    out = tmp_path / "dask"
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "campaign_dask.py"), str(SMOKE),
                        "--out", str(out), "--workers", "2", "--shards", "7"],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "200 runs" in r.stderr and "shard 7/7" in r.stderr, r.stderr
    parts = sorted(p.name for p in out.iterdir())
    assert parts == [campaign_dask.part_name(i, 7) for i in range(7)]
    dask_rows = pq.read_table(out).sort_by("id")
    assert dask_rows.num_rows == 200
    assert dask_rows.equals(native(SMOKE, tmp_path / "native"))


def test_worker_killed_mid_campaign_leaves_every_id_once(tmp_path):
    spec = json.loads(SMOKE.read_text())
    spec["set"] = {"duration": 12.0, "transient": 0.5}  # ~0.1 s per run: shards take seconds
    spec["factors"][3]["range"] = [0.2, 10.0]
    spec_text = json.dumps(spec)
    out = str(tmp_path / "dask")
    shards = 16
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    client = distributed.Client(cluster)
    try:
        pids = client.run(os.getpid)
        futures = campaign_dask.submit(client, spec_text, out, shards)
        # Wait until one shard has finished and the victim is computing another.
        victim, busy = None, []
        deadline = time.time() + 120
        while time.time() < deadline and victim is None:
            done = sum(f.done() for f in futures)
            executing = client.run(
                lambda dask_worker: [str(ts.key) for ts in dask_worker.state.executing])
            for addr, keys in executing.items():
                if done >= 1 and keys:
                    victim, busy = addr, keys
                    break
            time.sleep(0.05)
        assert victim is not None, "no worker was ever seen computing a shard"
        os.kill(pids[victim], signal.SIGKILL)
        runs, _ = campaign_dask.wait(futures, shards, log=open(os.devnull, "w"))
        assert runs == 200  # each future's rows counted once
    finally:
        client.close()
        cluster.close()
    campaign_dask.clean_temporaries(out)
    # The killed shard(s) were rerun elsewhere and written once.
    for key in busy:
        i = int(key.split("-")[1])
        assert os.path.exists(os.path.join(out, campaign_dask.part_name(i, shards))), key
    t = pq.read_table(out)
    ids = sorted(t.column("id").to_pylist())
    assert ids == list(range(200)), "a run id is missing or doubled"
    spec_path = tmp_path / "spec.json"
    spec_path.write_text(spec_text)
    assert t.sort_by("id").equals(native(spec_path, tmp_path / "native"))


SENSORS = ROOT / "examples" / "campaigns" / "sensors.json"


def test_sensor_campaign_on_dask_equals_native(tmp_path):
    """examples/campaigns/sensors.json (gyro noise, attitude noise and bias sampled, a sample
    delay of 0 or 2, hardened law against the PID): the Dask cluster's dataset equals the
    native one, bit for bit, and the sensors did act (the noise-free corner differs)."""
    out = tmp_path / "dask"
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "campaign_dask.py"), str(SENSORS),
                        "--out", str(out), "--workers", "2", "--shards", "3"],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    dask_rows = pq.read_table(out).sort_by("id")
    native_rows = native(SENSORS, tmp_path / "native")
    assert dask_rows.num_rows == 96
    assert dask_rows.equals(native_rows)
    noise = dask_rows.column("gyro_noise").to_pylist()
    variation = dask_rows.column("command_variation_x").to_pylist()
    assert len(set(noise)) == 24 and len(set(variation)) > 40, "the sensor factors did not vary the runs"
