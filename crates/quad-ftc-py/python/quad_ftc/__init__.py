"""quad_ftc: the ftc-core quadrotor attitude controllers, plant and fault campaigns, natively.

- ``simulate(scenario)`` runs a scenario (preset name, file, JSON text or dict) and returns a
  dict of NumPy arrays, one per logged channel (the columns of ``ftc simulate --out``).
- ``Ftc``, ``SmcNdo``, ``Pid``, ``Plant`` and ``Reference`` are step objects for Python
  simulators.
- ``campaign(spec, shard=(i, n))`` runs one shard of a campaign and returns a
  ``pyarrow.Table``, one row per run, identical to the rows ``ftc campaign`` writes.

Errors the core refuses raise ``QuadFtcError`` (a ``ValueError``) with the core's message.
"""

from __future__ import annotations

import io
import json
import os
from typing import Any, Mapping

from ._native import (  # noqa: F401  (re-exported)
    CHANNELS,
    Ftc,
    Pid,
    Plant,
    QuadFtcError,
    Reference,
    SmcNdo,
    airframe_presets_json,
    campaign_parquet,
    campaign_size,
    metrics_json,
    registry_json,
    scenario_json,
    simulate,
)

__all__ = [
    "CHANNELS",
    "Ftc",
    "Pid",
    "Plant",
    "QuadFtcError",
    "Reference",
    "SmcNdo",
    "airframe_presets",
    "airframe_presets_json",
    "campaign",
    "campaign_parquet",
    "campaign_size",
    "registry",
    "registry_json",
    "scenario",
    "scenario_json",
    "simulate",
]


def _spec_arg(spec: str | os.PathLike | Mapping[str, Any]) -> str:
    if isinstance(spec, os.PathLike):
        return os.fspath(spec)
    if isinstance(spec, Mapping):
        return json.dumps(spec)
    return spec


def scenario(spec: str | os.PathLike | Mapping[str, Any]) -> dict:
    """The scenario (preset name, file, JSON text or dict) with every default filled in, as
    ``ftc show`` prints it."""
    return json.loads(scenario_json(_spec_arg(spec)))


def airframe_presets(airframe: str | os.PathLike) -> list[dict]:
    """The five family scenarios (nominal, rotor30, rotor50, com-shift, roll-step) of an
    airframe file, named ``family-<name>-<scenario>``, with every default filled in."""
    with open(airframe, encoding="utf-8") as f:
        text = f.read()
    return json.loads(airframe_presets_json(text))


def metrics(run: Mapping[str, Any], scenario: str | os.PathLike | Mapping[str, Any]) -> dict:
    """The core's metrics (RMS, IAE, time outside the set, time at the limit, settling …) of a
    run: a dict of one array per channel of ``CHANNELS``, as ``simulate`` returns it or as
    any simulator logged the same channels, flown on ``scenario``."""
    return json.loads(metrics_json(dict(run), _spec_arg(scenario)))


def registry() -> dict:
    """Every parameter of the plant and controllers: name, FMU names, scenario paths, unit,
    range (``ftc registry``)."""
    return json.loads(registry_json())


def campaign(spec: str | os.PathLike | Mapping[str, Any], shard: tuple[int, int] = (0, 1),
             threads: int | None = None):
    """Run shard ``shard = (i, n)`` of a campaign; return its rows as a ``pyarrow.Table``.

    ``spec`` is a campaign file path, its JSON text, or a dict. Rows are sorted by run id and
    depend only on the spec and the id, so any split into shards gives the same rows.
    ``threads`` caps the native worker threads (None: one per core). The GIL is released
    while the runs compute.
    """
    import pyarrow.parquet as pq

    i, n = shard
    data = campaign_parquet(_spec_arg(spec), int(i), int(n), threads)
    return pq.read_table(io.BytesIO(data))
