"""Figures of the paper-reproduction scripts (matplotlib, Agg, deterministic PNG metadata)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ftc_results import AXES, MOMENTS, boundary, savefig  # noqa: E402

OFFSET_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
AXIS_WORDS = {"roll": "roll φ (paper: α)", "pitch": "pitch θ (paper: β)", "yaw": "yaw ψ (paper: μ)"}
MOMENT_WORDS = {"Mx": "roll moment Mx (paper: δa)", "My": "pitch moment My (paper: δe)", "Mz": "yaw moment Mz (paper: δr)"}


def _thin(x, k=5):
    return x[::k]


def _offset_panel(ax, members, channel, reference, title):
    """One Case 1 panel: a line per CoM offset, the reference, the fault (5 s) and shift (10 s)."""
    for (label, run), col in zip(members, OFFSET_COLOURS):
        ax.plot(_thin(run["time"]), _thin(run[channel]), color=col, lw=0.9, label=label)
    if reference and members:
        r = members[0][1]
        ax.plot(_thin(r["time"]), _thin(r[reference]), "k--", lw=1.0, label="reference")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.axvline(5.0, color="grey", lw=0.6, ls=":")
    ax.axvline(10.0, color="grey", lw=0.6, ls=":")
    ax.legend(fontsize=7, loc="upper right", ncol=2)


def case1_grid(runs, channel, path, ylabel, title, reference=None):
    """2×2: rows = gain sets, columns = controllers; one line per CoM offset.
    `runs[(gains, controller)]` is a list of (label, run)."""
    gains = sorted({g for g, _ in runs}, key=["paper", "tuned"].index)
    ctrls = ["ftc", "smc_ndo"]
    fig, axs = plt.subplots(len(gains), 2, figsize=(12, 3.6 * len(gains)), sharex=True, squeeze=False)
    for i, g in enumerate(gains):
        for j, c in enumerate(ctrls):
            ax = axs[i][j]
            _offset_panel(ax, runs.get((g, c), []), channel, reference,
                          f"{'FTC' if c == 'ftc' else 'SMC+NDO'}, {'paper' if g == 'paper' else 'tuned'} gains")
            ax.set_ylabel(ylabel)
            if i == len(gains) - 1:
                ax.set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def law_grid(runs, channel, path, ylabel, title, reference=None):
    """1×2: the FTC under the paper's law and under the hardened law, one line per CoM offset.
    `runs[law]` is a list of (label, run)."""
    fig, axs = plt.subplots(1, 2, figsize=(12, 3.8), sharey=True)
    for ax, law in zip(axs, ("paper", "hardened")):
        _offset_panel(ax, runs.get(law, []), channel, reference, "paper's law" if law == "paper" else "hardened law")
        ax.set_xlabel("time (s)")
    axs[0].set_ylabel(ylabel)
    fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def adaptive_states(runs, path, title):
    """χ, N(χ), Γ̂ and ĥ over time; `runs` is a list of (label, run) of FTC runs."""
    fig, axs = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    styles = ["-", "--", ":", "-."]
    for (label, run), ls in zip(runs, styles):
        t = _thin(run["time"])
        for k, x in enumerate("xyz"):
            col = ["tab:blue", "tab:orange", "tab:green"][k]
            axs[0][0].plot(t, _thin(run[f"chi_{x}"]), color=col, ls=ls, lw=0.9, label=f"χ_{x} {label}")
            axs[0][1].plot(t, _thin(run[f"N_{x}"]), color=col, ls=ls, lw=0.9, label=f"N(χ_{x}) {label}")
            axs[1][0].plot(t, _thin(run[f"gamma_hat_{x}"]), color=col, ls=ls, lw=0.9, label=f"Γ̂_{x} {label}")
        axs[1][1].plot(t, _thin(run["h_hat"]), ls=ls, lw=0.9, label=f"ĥ {label}")
    for ax, yl in zip(axs.flat, ["χ", "N(χ)", "Γ̂ (critic output)", "ĥ (adaptive bound)"]):
        ax.set_ylabel(yl)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, ncol=2, loc="upper right")
    for ax in axs[1]:
        ax.set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def constrained_vs_unconstrained(runs, scenario_for_boundary, path, title):
    """One panel per axis: reference, each run, and the constraint boundary ±k_b√c_κ.
    `runs` is a list of (label, run, style)."""
    b = boundary(scenario_for_boundary)
    fig, axs = plt.subplots(3, 1, figsize=(11, 9), sharex=True)
    for k, a in enumerate(AXES):
        ax = axs[k]
        for label, run, style in runs:
            ax.plot(_thin(run["time"]), _thin(run[a]), lw=0.9, label=label, **style)
        r = runs[0][1]
        ax.plot(_thin(r["time"]), _thin(r[a + "_ref"]), "k--", lw=1.0, label="reference")
        ax.axhline(b[k], color="crimson", lw=1.2, ls="-.", label=f"constraint ±{b[k]:.4f} rad")
        ax.axhline(-b[k], color="crimson", lw=1.2, ls="-.")
        ax.set_ylabel(f"{AXIS_WORDS[a]} (rad)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=3)
    axs[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def moments_panel(runs, path, title):
    """Applied moments of each run, one panel per axis; `runs` is a list of (label, run, style)."""
    fig, axs = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    for k, m in enumerate(MOMENTS):
        for label, run, style in runs:
            axs[k].plot(_thin(run["time"]), _thin(run[m]), lw=0.8, label=label, **style)
        axs[k].set_ylabel(f"{MOMENT_WORDS[m]} (N·m)", fontsize=8)
        axs[k].grid(alpha=0.3)
        axs[k].legend(fontsize=7, loc="upper right")
    axs[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def heatmaps(maps, offsets_cm, effs, threshold, path, title):
    """`maps[(controller, axis)]` = 2-D array [eff, offset] of last-5-s max error (NaN = unbounded)."""
    keys = sorted(maps)
    fig, axs = plt.subplots(2, 2, figsize=(12, 7.5), squeeze=False)
    cmap = matplotlib.colors.ListedColormap(["#d73027", "#fee08b", "#1a9850"])
    for ax, key in zip(axs.flat, keys):
        v = maps[key]
        cls = np.where(np.isnan(v), 0, np.where(v < threshold, 2, 1))
        ax.imshow(cls, origin="lower", aspect="auto", cmap=cmap, vmin=0, vmax=2,
                  extent=[-0.5, len(offsets_cm) - 0.5, -0.5, len(effs) - 0.5])
        for i in range(len(effs)):
            for j in range(len(offsets_cm)):
                txt = "div" if np.isnan(v[i, j]) else f"{v[i, j]:.3f}"
                ax.text(j, i, txt, ha="center", va="center", fontsize=6)
        ax.set_xticks(range(len(offsets_cm)))
        ax.set_xticklabels([f"{o:g}" for o in offsets_cm], fontsize=7)
        ax.set_yticks(range(len(effs)))
        ax.set_yticklabels([f"{e:g}" for e in effs], fontsize=7)
        ctrl, axis = key
        ax.set_xlabel(f"CoM offset Δ{axis} (cm)")
        ax.set_ylabel("remaining effectiveness (all axes)")
        ax.set_title(f"{'FTC' if ctrl == 'ftc' else 'SMC+NDO'} (tuned), offset along {axis}", fontsize=10)
    fig.suptitle(f"{title}\ngreen: recovered (max error in last 5 s < {threshold} rad), yellow: bounded only, red: unbounded; cell text = max error (rad)", fontsize=9)
    fig.tight_layout()
    savefig(fig, path)


def tuning_maps(rows, path):
    """Grid-search scores: for each controller a heat map over its first two gains at the best
    value of the third. `rows` = list of (controller, score, {gain: value})."""
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, ctrl in zip(axs, ["ftc", "smc_ndo"]):
        rs = [r for r in rows if r[0] == ctrl]
        if not rs:
            continue
        names = list(rs[0][2])
        finite = [r for r in rs if np.isfinite(r[1])]
        best = min(finite, key=lambda r: r[1])
        third = best[2][names[2]]
        xs = sorted({r[2][names[1]] for r in rs})
        ys = sorted({r[2][names[0]] for r in rs})
        grid = np.full((len(ys), len(xs)), np.nan)
        for _c, s, g in rs:
            if g[names[2]] == third:
                grid[ys.index(g[names[0]]), xs.index(g[names[1]])] = s
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis_r")
        for i in range(len(ys)):
            for j in range(len(xs)):
                ax.text(j, i, "—" if np.isnan(grid[i, j]) else f"{grid[i, j]:.4f}", ha="center", va="center", fontsize=7, color="w")
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([f"{x:g}" for x in xs])
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([f"{y:g}" for y in ys])
        ax.set_xlabel(names[1])
        ax.set_ylabel(names[0])
        ax.set_title(f"{'FTC' if ctrl == 'ftc' else 'SMC+NDO'}: worst-case mean RMS (rad), {names[2]} = {third:g}", fontsize=9)
        fig.colorbar(im, ax=ax)
    fig.tight_layout()
    savefig(fig, path)


def effective_gains(ftc_runs, baselines, path, title):
    """The FTC's rate gain k_a·N(χᵢ(t)) per axis beside the baseline's constant J*ᵢ(K + k_sw/φ).
    `ftc_runs`: list of (label, run, k_a, style); `baselines`: list of (label, [g_x, g_y, g_z], style)."""
    fig, axs = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    for k, x in enumerate("xyz"):
        ax = axs[k]
        for label, run, ka, style in ftc_runs:
            ax.plot(_thin(run["time"]), _thin(ka * run[f"N_{x}"]), lw=0.9, label=f"FTC k_a·N(χ), {label}", **style)
        for label, g, style in baselines:
            ax.axhline(g[k], lw=1.1, label=f"SMC+NDO J*(K + k_sw/φ), {label}", **style)
        ax.set_ylabel(f"{AXIS_WORDS[AXES[k]]} rate gain (N·m·s/rad)", fontsize=8)
        ax.set_yscale("symlog", linthresh=0.1)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="lower right", ncol=2)
    axs[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def com_shift_sweep(rows, threshold, path, title):
    """RMS error after the CoM shift over the same window without the shift, against the shift.
    `rows`: list of (label, [shift cm], [ratio or NaN when unbounded], style)."""
    fig, ax = plt.subplots(figsize=(9, 5))
    for label, xs, ys, style in rows:
        ax.plot(xs, ys, marker="o", lw=1.0, label=label, **style)
        bad = [x for x, y in zip(xs, ys) if not np.isfinite(y)]
        if bad:
            ax.plot(bad, [threshold * 1.5] * len(bad), "x", ms=9, color=style.get("color", "k"))
    ax.axhline(threshold, color="crimson", ls="-.", lw=1.0, label=f"degraded: ratio ≥ {threshold:g}")
    ax.set_xlabel("CoM shift Δx at 10 s (cm)")
    ax.set_ylabel("RMS error after the shift / without it")
    ax.set_yscale("log")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title + " (× = unbounded)", fontsize=9)
    fig.tight_layout()
    savefig(fig, path)
