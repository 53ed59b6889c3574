#!/usr/bin/env python3
"""Run a fault campaign on a Dask cluster: one task per shard, through ``quad_ftc``.

    python examples/campaign_dask.py SPEC.json --out DIR [--scheduler ADDRESS] [--workers N]
                                     [--shards K]

Without ``--scheduler`` a ``LocalCluster`` of N single-threaded worker processes is started
(N = the number of cores). Each task runs shard i of K natively (``quad_ftc.campaign``, one
native thread, the GIL released) and writes it as ``DIR/part-shard-<i>-of-<K>.parquet``:
under a temporary name first, then renamed, so every part file present is complete. A
worker lost mid-campaign has its shards rescheduled by Dask; a retried shard writes the same
file name with the same rows, so no run is lost and none is counted twice. Shards whose part
already exists are skipped (a crashed campaign resumes). The parts form one Parquet dataset:
``pyarrow.parquet.read_table(DIR)``; rows equal those of ``ftc campaign`` for the same spec.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
import uuid
from pathlib import Path


def part_name(i: int, n: int) -> str:
    return f"part-shard-{i:06d}-of-{n:06d}.parquet"


def run_shard(spec_text: str, i: int, n: int, out: str) -> tuple[int, int, int]:
    """Run shard i of n and write its part atomically; returns (i, runs, failed)."""
    import pyarrow.parquet as pq
    import quad_ftc

    table = quad_ftc.campaign(spec_text, shard=(i, n), threads=1)
    final = os.path.join(out, part_name(i, n))
    tmp = os.path.join(out, f".{part_name(i, n)}.{uuid.uuid4().hex}.tmp")
    pq.write_table(table, tmp)
    with open(tmp, "rb") as f:
        os.fsync(f.fileno())
    os.replace(tmp, final)
    failed = int(sum(table.column("failed").to_pylist()))
    return i, table.num_rows, failed


def default_shards(spec: dict, total: int, workers: int) -> int:
    """One shard per part of the native runner's size, but at least 4 per worker."""
    size = int(spec.get("part_size", 512))
    return max(1, min(total, max(math.ceil(total / size), 4 * workers)))


def submit(client, spec_text: str, out: str, shards: int):
    """Futures of the shards whose part is not yet in `out`."""
    os.makedirs(out, exist_ok=True)
    todo = [i for i in range(shards) if not os.path.exists(os.path.join(out, part_name(i, shards)))]
    return [client.submit(run_shard, spec_text, i, shards, out, key=f"shard-{i}-of-{shards}",
                          retries=2, pure=False) for i in todo]


def wait(futures, total_shards: int, log=sys.stderr) -> tuple[int, int]:
    """Wait for the shards, printing progress with rate and ETA; returns (runs, failed)."""
    from dask.distributed import as_completed

    start = time.perf_counter()
    runs = failed = done = 0
    for fut in as_completed(futures):
        _, r, f = fut.result()
        runs, failed, done = runs + r, failed + f, done + 1
        dt = time.perf_counter() - start
        rate = runs / dt if dt > 0 else 0.0
        eta = (len(futures) - done) * dt / done
        print(f"dask campaign: shard {done}/{len(futures)} of {total_shards}, {runs} runs, "
              f"{rate:.1f} runs/s, ETA {eta:.0f} s", file=log, flush=True)
    return runs, failed


def clean_temporaries(out: str) -> None:
    """Drop the temporary files of attempts killed mid-write."""
    for p in Path(out).glob(".part-shard-*.tmp"):
        p.unlink(missing_ok=True)


def run(spec_path: str, out: str, scheduler: str | None, workers: int, shards: int | None):
    import quad_ftc
    from dask.distributed import Client, LocalCluster

    spec_text = Path(spec_path).read_text()
    total = quad_ftc.campaign_size(spec_text)  # checks the spec before any worker starts
    spec = json.loads(spec_text)
    n = shards or default_shards(spec, total, workers)
    if scheduler:
        cluster, client = None, Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        start = time.perf_counter()
        futures = submit(client, spec_text, out, n)
        runs, failed = wait(futures, n)
        seconds = time.perf_counter() - start
        clean_temporaries(out)
        print(f"dask campaign {spec.get('name')}: {runs} runs ({failed} failed) in {seconds:.2f} s"
              f" = {runs / max(seconds, 1e-9):.1f} runs/s on {len(client.scheduler_info()['workers'])}"
              f" workers; {n} shards in {out}", file=sys.stderr)
        return runs, seconds
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scheduler", help="address of a running scheduler (default: LocalCluster)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                    help="LocalCluster worker processes (default: one per core)")
    ap.add_argument("--shards", type=int, help="number of tasks (default: one per part)")
    a = ap.parse_args(argv)
    if a.workers < 1 or (a.shards is not None and a.shards < 1):
        ap.error("--workers and --shards must be ≥ 1")
    import quad_ftc
    try:
        run(a.spec, a.out, a.scheduler, a.workers, a.shards)
    except quad_ftc.QuadFtcError as e:
        print(f"campaign_dask: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
