"""The core's parameter and port registry (`ftc registry`), and the source cells the report and
docs/paper-map.md print from it: whether a value is the paper's or ours, with the citation.

`python examples/registry_sources.py` prints the paper-map's "Section 6: values" table;
`--check docs/paper-map.md` fails when the checked-in table differs from it.
"""
from __future__ import annotations

import json
import subprocess
import sys
from functools import lru_cache

from ftc_results import ROOT, ensure_cli, preset


@lru_cache(maxsize=1)
def registry() -> dict:
    """`ftc registry`: every parameter table with element paths, FMU names and sources, and
    every FMU's ports."""
    out = subprocess.run([str(ensure_cli()), "registry"], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def entries(table: str, key: str) -> list:
    """The registry entries of the scenario field `key` of `table` (`hardened` → every
    `hardened.*` entry); KeyError when there is none."""
    found = [e for e in registry()[table] if e["name"] == key or e["name"].startswith(key + ".")]
    if not found:
        raise KeyError(f"`{table}.{key}` has no registry entry (crates/ftc-core/src/registry)")
    return found


def source_text(table: str, key: str) -> str:
    """`paper: Section 6` or `**ours**: why`, one part per source of the field's entries."""
    parts: dict = {}
    for e in entries(table, key):
        cites = parts.setdefault(e["source"], [])
        if e["cite"] not in cites:
            cites.append(e["cite"])
    return "; ".join(f"{'**ours**' if s == 'ours' else s}: {'; '.join(c)}" for s, c in parts.items())


def value_text(v) -> str:
    if isinstance(v, list):
        return f"{value_text(v[0])} ×{len(v)}" if all(x == v[0] for x in v) else ", ".join(value_text(x) for x in v)
    if isinstance(v, dict):
        return "; ".join(f"{k} {value_text(x)}" for k, x in v.items())
    return f"{v:.6g}" if isinstance(v, float) else str(v)


PAPER_MAP_START = "<!-- registry table: python examples/registry_sources.py -->"
PAPER_MAP_END = "<!-- end registry table -->"


def paper_map_table() -> str:
    """Every field of the Case 1 preset the paper or the plant model sets: symbol, field,
    value and source, all from the registry and `ftc show`."""
    p = preset("paper-case1-dx-m4cm")
    rows = ["| Symbol | Field | Value | Source |", "|---|---|---|---|"]
    groups = [("scenario", {k: p[k] for k in ("duration", "step")}), ("plant", p["plant"]),
              ("ftc", p["controller"]["params"])]
    for table, values in groups:
        for key, v in values.items():
            es = entries(table, key)
            if key in ("hardened", "ablation", "rotors") or (table == "ftc" and es[0]["name"] == "law"):
                continue  # the hardened law's and the rotor model's fields: docs/fmu.md
            symbol = es[0]["symbol"] or "—"
            rows.append(f"| {symbol} | {table} `{key}` | {value_text(v)} | {source_text(table, key)} |")
    return PAPER_MAP_START + "\n" + "\n".join(rows) + "\n" + PAPER_MAP_END


def check(path: str) -> int:
    text = open(path, encoding="utf-8").read()
    start, end = text.find(PAPER_MAP_START), text.find(PAPER_MAP_END)
    have = text[start:end + len(PAPER_MAP_END)] if start >= 0 and end > start else ""
    if have != paper_map_table():
        print(f"{path}: the registry table differs; run `python examples/registry_sources.py --write {path}`")
        return 1
    return 0


def write(path: str) -> None:
    text = open(path, encoding="utf-8").read()
    start, end = text.find(PAPER_MAP_START), text.find(PAPER_MAP_END)
    text = text[:start] + paper_map_table() + text[end + len(PAPER_MAP_END):]
    open(path, "w", encoding="utf-8").write(text)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        sys.exit(check(sys.argv[2]))
    if len(sys.argv) == 3 and sys.argv[1] == "--write":
        write(sys.argv[2])
    else:
        print(paper_map_table())
