#!/usr/bin/env python3
"""Turn a campaign directory into the failure-envelope section of docs/campaigns.md.

    python examples/envelope.py DIR [--spec examples/campaigns/envelope.json]
           [--doc docs/campaigns.md] [--fig docs/fig] [--bins 8]
           [--command "the command that made DIR"]

Reads the Parquet dataset in DIR (``ftc campaign`` or ``examples/campaign_dask.py``), bins the
runs over CoM offset x loss of effectiveness and fault time x loss of effectiveness, and for
each controller (and each law variant, when the campaign has a ``law`` column) draws the
failure probability per cell with its 95 % Wilson score interval. The worst runs are listed
with their ids, replayable with ``ftc campaign SPEC --show ID``. The section between the
``<!-- envelope:begin -->`` and ``<!-- envelope:end -->`` markers of the doc is replaced.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

Z95 = 1.959963984540054  # two-sided 95 % normal quantile


def wilson(k: np.ndarray, n: np.ndarray, z: float = Z95):
    """Wilson score interval of k successes in n trials: (lo, hi); NaN where n = 0."""
    k, n = np.asarray(k, float), np.asarray(n, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = k / n
        den = 1 + z * z / n
        centre = (p + z * z / (2 * n)) / den
        half = z / den * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return centre - half, centre + half


def binned(x, y, failed, xr, yr, bins):
    """Counts (k failed, n runs) on a bins x bins grid over ranges xr, yr (rows: y)."""
    xe = np.linspace(xr[0], xr[1], bins + 1)
    ye = np.linspace(yr[0], yr[1], bins + 1)
    n, _, _ = np.histogram2d(y, x, bins=[ye, xe])
    k, _, _ = np.histogram2d(y[failed], x[failed], bins=[ye, xe])
    return k, n, xe, ye


def factor_range(spec: dict, name: str):
    for f in spec["factors"]:
        if (f.get("name") or f["path"]) == name and f.get("range"):
            return tuple(f["range"])
    raise SystemExit(f"envelope: the campaign has no range factor named `{name}`")


def group_columns(table) -> list[str]:
    cols = ["controller"]
    if "law" in table.column_names:
        cols.append("law")
    return [c for c in cols if c in table.column_names]


def draw(groups, maps, spec, bins, fig_dir: Path, stem: str):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    for (xname, yname, xlabel, ylabel) in maps:
        fig, axes = plt.subplots(1, len(groups), figsize=(5.2 * len(groups), 4.6),
                                 squeeze=False, constrained_layout=True)
        for ax, (label, rows) in zip(axes[0], groups):
            xr, yr = factor_range(spec, xname), factor_range(spec, yname)
            k, n, xe, ye = binned(rows[xname], rows[yname], rows["failed"], xr, yr, bins)
            lo, hi = wilson(k, n)
            with np.errstate(invalid="ignore", divide="ignore"):
                p = k / n
            im = ax.imshow(p, origin="lower", aspect="auto", vmin=0, vmax=1, cmap="magma_r",
                           extent=[xe[0], xe[-1], ye[0], ye[-1]])
            for i in range(bins):
                for j in range(bins):
                    if n[i, j] == 0:
                        continue
                    cx, cy = (xe[j] + xe[j + 1]) / 2, (ye[i] + ye[i + 1]) / 2
                    colour = "white" if p[i, j] > 0.55 else "black"
                    ax.text(cx, cy, f"{p[i, j]:.2f}\n[{lo[i, j]:.2f},{hi[i, j]:.2f}]",
                            ha="center", va="center", fontsize=5.5, color=colour)
            ax.set_title(f"{label}: P(fail), 95 % Wilson interval ({int(n.sum())} runs)",
                         fontsize=9)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
        fig.colorbar(im, ax=axes[0].tolist(), label="failure probability")
        path = fig_dir / f"{stem}_{xname}_{yname}.png"
        fig.savefig(path, dpi=130)
        plt.close(fig)
        files.append(path)
    return files


def marginal_table(groups, yname, spec, bins) -> list[str]:
    yr = factor_range(spec, yname)
    edges = np.linspace(yr[0], yr[1], bins + 1)
    head = "| " + yname + " | " + " | ".join(label for label, _ in groups) + " |"
    lines = [head, "|" + "---|" * (len(groups) + 1)]
    for b in range(bins):
        cells = []
        for _, rows in groups:
            sel = (rows[yname] >= edges[b]) & (rows[yname] < edges[b + 1] if b < bins - 1
                                               else rows[yname] <= edges[b + 1])
            n = int(sel.sum())
            k = int(rows["failed"][sel].sum())
            lo, hi = wilson(np.array(k), np.array(n))
            cells.append(f"{k}/{n} = {k / max(n, 1):.3f} [{float(lo):.3f}, {float(hi):.3f}]")
        lines.append(f"| {edges[b]:.3f} – {edges[b + 1]:.3f} | " + " | ".join(cells) + " |")
    return lines


def main(argv=None) -> int:
    import pyarrow.parquet as pq

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--spec", default="examples/campaigns/envelope.json",
                    help="campaign file, as named in the replay commands")
    ap.add_argument("--doc", default="docs/campaigns.md")
    ap.add_argument("--fig", default="docs/fig")
    ap.add_argument("--bins", type=int, default=8)
    ap.add_argument("--worst", type=int, default=5, help="worst runs listed per group")
    ap.add_argument("--command", default=None, help="the command that made DIR (for the doc)")
    ap.add_argument("--offset", default="com_offset_x")
    ap.add_argument("--loe", default="effectiveness")
    ap.add_argument("--time", default="fault_time")
    a = ap.parse_args(argv)

    table = pq.read_table(a.dir).sort_by("id")
    spec = json.loads(table.schema.metadata[b"ftc_campaign.spec"])
    cols = group_columns(table)
    data = {c: table.column(c).to_numpy(zero_copy_only=False) for c in table.column_names}
    data["failed"] = data["failed"].astype(bool)
    keys = sorted(set(zip(*[data[c] for c in cols])))
    groups = []
    for key in keys:
        sel = np.ones(table.num_rows, bool)
        for c, v in zip(cols, key):
            sel &= data[c] == v
        groups.append(("/".join(str(v) for v in key), {c: v[sel] for c, v in data.items()}))

    fig_dir = Path(a.fig)
    fig_dir.mkdir(parents=True, exist_ok=True)
    maps = [(a.offset, a.loe, "CoM offset Δx (m)", "remaining effectiveness l (all axes)"),
            (a.time, a.loe, "fault onset time (s)", "remaining effectiveness l (all axes)")]
    stem = f"campaign_{spec['name']}"
    files = draw(groups, maps, spec, a.bins, fig_dir, stem)

    doc = Path(a.doc)
    out = ["<!-- envelope:begin (generated by examples/envelope.py; do not edit by hand) -->", ""]
    total = table.num_rows
    out.append(f"Campaign `{spec['name']}`: {total} runs of {spec.get('description', '')}.")
    if a.command:
        out += ["", "Made by:", "", "```sh", a.command,
                f"python examples/envelope.py {a.dir} --spec {a.spec}", "```"]
    out.append("")
    for label, rows in groups:
        k, n = int(rows["failed"].sum()), len(rows["failed"])
        lo, hi = wilson(np.array(k), np.array(n))
        out.append(f"- **{label}**: {k} of {n} runs failed, P(fail) = {k / n:.3f} "
                   f"(95 % Wilson [{float(lo):.3f}, {float(hi):.3f}]).")
    out.append("")
    for f in files:
        rel = Path("fig") / f.name if doc.parent == fig_dir.parent else f
        out += [f"![{f.stem}]({rel.as_posix()})", ""]
    out += ["Failure probability against the loss of effectiveness alone (all CoM offsets and "
            "fault times pooled), failed/runs = p̂ [95 % Wilson]:", ""]
    out += marginal_table(groups, a.loe, spec, a.bins) + [""]
    out += ["Worst runs (failed first, earliest failure; then the largest peak error). Replay one "
            "with `ftc campaign SPEC --show ID > run.json && ftc simulate run.json --out run.csv`:",
            ""]
    factor_cols = [f.get("name") or f["path"] for f in spec["factors"] if f.get("range")]
    out.append("| group | id | " + " | ".join(factor_cols)
               + " | failed | failure time (s) | max error (rad) | replay |")
    out.append("|" + "---|" * (len(factor_cols) + 6))
    for label, rows in groups:
        peak = np.max([rows[c] for c in ("max_error_overall_x", "max_error_overall_y",
                                          "max_error_overall_z") if c in rows], axis=0)
        ft = np.where(rows["failed"], np.nan_to_num(rows["failure_time"].astype(float),
                                                     nan=math.inf), math.inf)
        order = np.lexsort((-peak, ft, ~rows["failed"]))[: a.worst]
        for i in order:
            vals = " | ".join(f"{rows[c][i]:.4g}" for c in factor_cols)
            t = f"{rows['failure_time'][i]:.3f}" if rows["failed"][i] else "–"
            out.append(f"| {label} | {rows['id'][i]} | {vals} | {bool(rows['failed'][i])} | {t} "
                       f"| {peak[i]:.3g} | `ftc campaign {a.spec} --show {rows['id'][i]}` |")
    out += ["", "<!-- envelope:end -->"]
    text = doc.read_text() if doc.exists() else ""
    begin, end = "<!-- envelope:begin", "<!-- envelope:end -->"
    block = "\n".join(out)
    if begin in text and end in text:
        i, j = text.index(begin), text.index(end) + len(end)
        text = text[:i] + block + text[j:]
    else:
        text = text + ("\n" if text else "") + block + "\n"
    doc.write_text(text)
    print(f"envelope: {total} runs, {len(groups)} groups -> {doc}, "
          + ", ".join(str(f) for f in files), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
