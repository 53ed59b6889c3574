"""Case 2 of Yang et al. (Drones 2023, 7, 107), Figures 9–10.

Δx = 4.5 cm at 10 s (the paper: "similar simulation conditions"): the FTC with the state
constraint, the same FTC without it (the paper's control group, said to fail at 22 s), and the
SMC+NDO baseline; each controller FMU against QuadrotorPlant.fmu through fmpy, with the paper's
gains and with our tuned gains.

    python examples/paper_case2.py [--out out] [--duration S] [--backend fmu|native]

Writes out/<run>.csv, out/fig/case2_*.png and the "case2" entry of out/summary.json.
"""
from __future__ import annotations

from pathlib import Path

import ftc_plots
from ftc_results import case_main, default_backend, duration_override, metrics, preset, simulate

MEMBERS = [("constrained", "FTC, constrained", {"color": "tab:blue"}),
           ("unconstrained", "FTC, unconstrained", {"color": "tab:orange", "ls": "--"}),
           ("smc-ndo", "SMC+NDO", {"color": "tab:green", "ls": ":"})]
GAINS = ["paper", "tuned"]


def scenarios(duration=None, gains=GAINS, transform=None, members=None):
    out = []
    for g in gains:
        for suffix, label, style in MEMBERS:
            if members is not None and suffix not in members:
                continue
            sc = duration_override(preset(f"{g}-case2-{suffix}"), duration)
            if transform is not None:
                sc = transform(sc)
            out.append((g, suffix, label, style, sc))
    return out


def run(out_dir: Path, fig_dir: Path, duration=None, backend=None, log=print, gains=GAINS, transform=None, tag="case2", title_extra="", on_run=None,
        moments=True, adaptive=True, members=None):
    """`transform(scenario) -> scenario` reruns Case 2 under another reading (report.py)."""
    backend = backend or default_backend()
    runs, table = {}, []
    for g, suffix, label, style, sc in scenarios(duration, gains, transform, members):
        r = simulate(sc, csv_path=out_dir / f"{sc['name']}.csv", backend=backend)
        m = metrics(r, sc)
        if on_run is not None:
            on_run(sc, r, m)
        log(f"  [{backend}] {sc['name']:44s} rms {['%.4f' % v for v in m['rms_error']]} outside {m['time_outside_constraint']:.2f}s bounded {m['bounded']}")
        runs.setdefault(g, []).append((label, r, style, sc))
        table.append({"case": "Case 2", "gains": g, "member": suffix, "scenario": sc, "metrics": m})
    figs = {}
    for g in gains:
        members = runs[g]
        constrained_sc = members[0][3]
        p = fig_dir / f"{tag}_attitude_{g}.png"
        fig_no = "9–10" if not title_extra else "9–10, other reading"
        ftc_plots.constrained_vs_unconstrained([(lab, r, st) for lab, r, st, _ in members], constrained_sc, p,
                                               f"{tag.replace('_', ' ')}: constrained vs unconstrained FTC and SMC+NDO, {g} gains{title_extra} (paper Fig. {fig_no})")
        figs[f"{tag}_attitude_{g}"] = p
        if moments:
            p = fig_dir / f"{tag}_moments_{g}.png"
            ftc_plots.moments_panel([(lab, r, st) for lab, r, st, _ in members], p, f"{tag.replace('_', ' ')}: applied moments, {g} gains{title_extra}")
            figs[f"{tag}_moments_{g}"] = p
        if adaptive:
            p = fig_dir / f"{tag}_adaptive_{g}.png"
            ftc_plots.adaptive_states([(lab, r) for lab, r, _, _ in members[:2]], p,
                                      f"{tag.replace('_', ' ')}: χ, N(χ), Γ̂, ĥ of the FTC with and without the constraint, {g} gains{title_extra}")
            figs[f"{tag}_adaptive_{g}"] = p
    return {"runs": runs, "table": table, "figures": figs, "backend": backend}


def main(argv=None):
    case_main(__doc__, run, "case2", argv)


if __name__ == "__main__":
    main()
