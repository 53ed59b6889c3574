"""The registry (`ftc registry`) against what the build writes: every FMU's inputs and outputs
in its FMI 2.0 and 3.0 modelDescription.xml are the registry's ports (name, causality, unit),
in order; the report's source column and docs/paper-map.md's table read the registry."""

import os

import pytest
from fmpy import read_model_description

from conftest import FMU_DIR, NAMES, ROOT
from ftc_results import preset
from registry_sources import check, registry, source_text


def registry_rows(model):
    """(name, causality, unit) of every element of every port of `model`, in FMU order."""
    return [(e, p["causality"], p["unit"]) for p in registry()["interfaces"][model] for e in p["elements"]]


def fmu_rows(path):
    """(name, causality, unit) of the inputs and outputs of the FMU at `path`. FMI 3.0's
    input clock `sample_clock` is the glue's scheduling, not a port of the model."""
    md = read_model_description(path)
    io = [v for v in md.modelVariables if v.causality in ("input", "output") and v.type != "Clock"]
    return [(v.name, v.causality, unit(v)) for v in io]


def unit(v):
    """The unit of a variable: its own, or its declared type's (the FMUs declare Angle, …)."""
    return v.unit or (v.declaredType.unit if v.declaredType is not None else None) or ""


@pytest.mark.parametrize("fmi", ["2.0", "3.0"])
@pytest.mark.parametrize("model", NAMES)
def test_fmu_inputs_and_outputs_are_the_registry_ports(model, fmi):
    path = os.path.join(FMU_DIR, *(["fmi3"] if fmi == "3.0" else []), model + ".fmu")
    have = fmu_rows(path)
    assert have, path
    assert have == registry_rows(model)


def test_the_controllers_diagnostics_are_marked():
    for model in ("FtcController", "SmcNdoController", "PidController"):
        ports = registry()["interfaces"][model]
        assert [p["name"] for p in ports if p["causality"] == "output" and not p["diagnostic"]] == ["moment"]


def test_every_field_of_the_presets_has_a_source_cell():
    # The report's parameter table: one cell per top-level field, none without a source.
    for name, table in (("paper-case1-dx-m4cm", "ftc"), ("paper-case1-smc-ndo-dx-m4cm", "smc_ndo")):
        p = preset(name)
        for k in ("step", "duration", "transient"):
            assert source_text("scenario", k)
        for k in p["plant"]:
            assert source_text("plant", k).startswith(("paper: ", "**ours**: "))
        for k in p["controller"]["params"]:
            assert source_text(table, k).startswith(("paper: ", "**ours**: "))
    assert source_text("plant", "mass").startswith("**ours**: ")
    assert source_text("ftc", "k1") == "paper: Section 6"


def test_paper_map_table_is_generated_from_the_registry():
    assert check(os.path.join(ROOT, "docs", "paper-map.md")) == 0
