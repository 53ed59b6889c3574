"""Type stubs of quad_ftc."""

import os
from typing import Any, Mapping

import pyarrow

from ._native import (CHANNELS as CHANNELS, Ftc as Ftc, Pid as Pid, Plant as Plant,
                      QuadFtcError as QuadFtcError, Reference as Reference, SmcNdo as SmcNdo,
                      airframe_presets_json as airframe_presets_json,
                      campaign_parquet as campaign_parquet, campaign_size as campaign_size,
                      metrics_json as metrics_json,
                      registry_json as registry_json, scenario_json as scenario_json,
                      simulate as simulate)

def airframe_presets(airframe: str | os.PathLike[str]) -> list[dict[str, Any]]: ...

def metrics(run: Mapping[str, Any], scenario: str | os.PathLike[str] | Mapping[str, Any]
            ) -> dict[str, Any]: ...

def registry() -> dict[str, Any]: ...

def scenario(spec: str | os.PathLike[str] | Mapping[str, Any]) -> dict[str, Any]: ...

def campaign(spec: str | os.PathLike[str] | Mapping[str, Any], shard: tuple[int, int] = (0, 1),
             threads: int | None = None) -> pyarrow.Table: ...
