"""Case 1 of Yang et al. (Drones 2023, 7, 107), Figures 3–8.

CoM offset Δx = −4, −1, 3, 4.5 cm at 10 s on top of the loss-of-effectiveness fault at 5 s and
the sinusoidal disturbances; FtcController.fmu and SmcNdoController.fmu each against
QuadrotorPlant.fmu through fmpy, with the paper's gains and with our tuned gains.

    python examples/paper_case1.py [--out out] [--duration S] [--backend fmu|native]

Writes out/<run>.csv (one per run), out/fig/case1_*.png and the "case1" entry of
out/summary.json.
"""
from __future__ import annotations

from pathlib import Path

import ftc_plots
from ftc_results import case_main, default_backend, duration_override, metrics, preset, simulate

OFFSETS = [("dx-m4cm", "Δx = −4 cm"), ("dx-m1cm", "Δx = −1 cm"), ("dx-p3cm", "Δx = 3 cm"), ("dx-p4.5cm", "Δx = 4.5 cm")]
GAINS = ["paper", "tuned"]


def scenarios(duration=None, gains=GAINS, transform=None):
    """(gains, controller, offset label, scenario) of every Case 1 run."""
    out = []
    for g in gains:
        for ctrl, infix in [("ftc", "case1"), ("smc_ndo", "case1-smc-ndo")]:
            for suffix, label in OFFSETS:
                sc = duration_override(preset(f"{g}-{infix}-{suffix}"), duration)
                if transform is not None:
                    sc = transform(sc)
                out.append((g, ctrl, label, sc))
    return out


def run(out_dir: Path, fig_dir: Path, duration=None, backend=None, log=print, gains=GAINS, transform=None, tag="case1",
        title_extra="", axes=("roll", "pitch", "yaw"), moments=True, adaptive=True, on_run=None):
    """`transform(scenario) -> scenario` reruns Case 1 under another reading (report.py);
    `on_run(scenario, run, metrics)` sees each run before it is kept for the figures."""
    backend = backend or default_backend()
    runs, table = {}, []
    for g, ctrl, label, sc in scenarios(duration, gains, transform):
        r = simulate(sc, csv_path=out_dir / f"{sc['name']}.csv", backend=backend)
        m = metrics(r, sc)
        if on_run is not None:
            on_run(sc, r, m)
        log(f"  [{backend}] {sc['name']:34s} rms {['%.4f' % v for v in m['rms_error']]} bounded {m['bounded']}")
        runs.setdefault((g, ctrl), []).append((label, r))
        table.append({"case": "Case 1", "gains": g, "offset": label, "scenario": sc, "metrics": m})
    figs = {}
    name = tag.replace("_", " ")
    for a in axes:
        fig_no = {"roll": 3, "pitch": 5, "yaw": 4}[a]
        p = fig_dir / f"{tag}_{a}.png"
        ftc_plots.case1_grid(runs, a, p, f"{ftc_plots.AXIS_WORDS[a]} (rad)",
                             f"{name}, {ftc_plots.AXIS_WORDS[a]} vs reference (paper Fig. {fig_no}){title_extra}; fault at 5 s, CoM shift at 10 s", reference=a + "_ref")
        figs[f"{tag}_{a}"] = p
    if moments:
        for m_, fig_no in [("Mx", 7), ("My", 6), ("Mz", 8)]:
            p = fig_dir / f"{tag}_{m_}.png"
            ftc_plots.case1_grid(runs, m_, p, "N·m", f"{name}, applied {ftc_plots.MOMENT_WORDS[m_]} (paper Fig. {fig_no}){title_extra}")
            figs[f"{tag}_{m_}"] = p
    if adaptive:
        p = fig_dir / f"{tag}_adaptive.png"
        sel = [runs[(gains[0], "ftc")][0], runs[(gains[0], "ftc")][-1]]
        ftc_plots.adaptive_states(sel, p, f"{name}, FTC ({gains[0]} gains): Nussbaum state χ, N(χ), critic Γ̂ and ĥ{title_extra}")
        figs[f"{tag}_adaptive"] = p
    return {"runs": runs, "table": table, "figures": figs, "backend": backend}


def main(argv=None):
    case_main(__doc__, run, "case1", argv)


if __name__ == "__main__":
    main()
