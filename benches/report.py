#!/usr/bin/env python3
"""Writes the figures of docs/benchmarks.md (sections Core, Peers, Floor) from the outputs of
benches/run_all.sh; it measures nothing itself. Each generated block sits between
`<!-- bench:NAME -->` and `<!-- /bench:NAME -->`; the rest of the file is left alone.

    .venv/bin/python benches/report.py        (run_all.sh calls it last)

Inputs: target/criterion/*/new/estimates.json (cargo bench -p ftc-core),
target/bench-results/floor.txt (the floor example), target/peers/peer_comparison.json,
target/peers/horizon.json, target/bench-results/machine.txt.
"""

import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "benchmarks.md")
T = os.path.join(ROOT, "target")


def crit(bench_id):
    p = os.path.join(T, "criterion", bench_id, "new", "estimates.json")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return json.load(f)["median"]["point_estimate"]


def load(path):
    p = os.path.join(T, path)
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return json.load(f)


def ns(v):
    return "–" if v is None else f"{v:,.0f} ns" if v >= 100 else f"{v:.1f} ns"


def core_block():
    rows = [
        ("controller/ftc_update", "FTC `update` (paper gains, constraint on)", 1000.0),
        ("controller/ftc_update_unconstrained", "FTC `update` (constraint off)", 1000.0),
        ("controller/ftc_update_hardened_input_stage", "FTC `update` (hardened law, input stage on)", 1000.0),
        ("controller/smc_ndo_update", "SMC+NDO `update`", 1000.0),
        ("controller/pid_update_input_stage", "PID `update` (input stage on)", 1000.0),
        ("plant/rk4_step_1ms", "plant RK4 step, h = 1 ms", 500.0),
        ("blocks/critic_features_Hc", "block: critic features H_c (7 exp)", None),
        ("blocks/actor_features_phi_a", "block: actor features φ_a (7 exp)", None),
        ("blocks/nussbaum_x3", "block: Nussbaum N(χ), 3 axes", None),
        ("blocks/regressor_S_psi_inf", "block: regressor 𝔖, ‖𝔖‖_F, ‖𝔖‖∞", None),
        ("blocks/euler_R_and_Rinv", "block: ℜ(γ) and ℜ(γ)⁻¹ (separate calls)", None),
    ]
    def cpu(bid):
        group, rest = bid.split("/", 1)
        return crit(f"{group}_cpu/{rest}")

    def yes(ok):
        return "yes" if ok else "**no**"

    out = ["| benchmark (criterion median) | wall clock | target | met | thread CPU time | met |", "|---|---:|---:|:---:|---:|:---:|"]
    for bid, label, target in rows:
        v, c = crit(bid), cpu(bid)
        met = "" if target is None or v is None else yes(v <= target)
        cmet = "" if target is None or c is None else yes(c <= target)
        out.append(f"| {label} | {ns(v)} | {'' if target is None else ns(target)} | {met} | {'' if c is None else ns(c)} | {cmet} |")
    u, s = crit("controller/ftc_update"), crit("controller/smc_ndo_update")
    if u and s:
        out.append(f"| ratio FTC / SMC+NDO update, same run | {u / s:.2f} | | | | |")
    hs = crit("controller/ftc_update_hardened_input_stage")
    if u and hs:
        out.append(f"| ratio hardened law with input stage / paper law update, same run | {hs / u:.2f} | | | | |")
    for bid, label in [("closed_loop_30s/bare_loop/paper-case1-dx-m4cm", "30 s closed loop at 1 kHz, bare (no log)"),
                       ("closed_loop_30s/simulate_logged/paper-case1-dx-m4cm", "30 s closed loop at 1 kHz, `sim::simulate` (47-channel log)")]:
        v, c = crit(bid), cpu(bid)
        if v:
            rt = 30e9 / v
            ctxt = "" if c is None else f"{c / 1e6:.1f} ms = {30e9 / c:.0f}×"
            cmet = "" if c is None else yes(30e9 / c >= 1000)
            out.append(f"| {label} | {v / 1e6:.1f} ms = {rt:.0f}× real time | ≥ 1000× | {yes(rt >= 1000)} | {ctxt} | {cmet} |")
    return "\n".join(out)


def horizon_block():
    d = load("peers/horizon.json")
    if not d:
        return "(run benches/horizon.py)"
    f = d["fit"]
    out = ["| horizon | steps | bare loop, CPU | bare loop, wall | `sim::simulate`, CPU | heap growth while the bare loop steps | allocations while stepping | `sim::simulate` peak heap (its log) |",
           "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in d["rows"]:
        out.append(f"| {r['horizon_s']:g} s | {r['steps']} | {r['bare_cpu_median_s'] * 1e3:.2f} ms | {r['bare_median_s'] * 1e3:.2f} ms | "
                   f"{r['simulate_cpu_median_s'] * 1e3:.2f} ms | {r['bare_peak_heap_growth_bytes']} B | {r['bare_allocs_while_stepping']} | "
                   f"{r['simulate_peak_heap_growth_bytes'] / 1e6:.2f} MB |")
    out.append("")
    out.append(f"Linear fit through the origin (CPU time): bare loop {f['bare_ns_per_step']:.0f} ns per step, largest deviation "
               f"{f['bare_max_rel_dev'] * 100:.1f} %; `sim::simulate` {f['simulate_ns_per_step']:.0f} ns per step "
               f"({f['simulate_max_rel_dev'] * 100:.1f} %). Median of {d['repeats']} per point; load average {d.get('loadavg')}.")
    return "\n".join(out)


def peers_block():
    d = load("peers/peer_comparison.json")
    if not d:
        return "(run benches/peer_comparison.py)"
    r = d["runs"]
    rows = [
        ("(a) core, native, `sim::simulate` (47-channel log)", "a_native_simulate"),
        ("(a) core, native, bare loop (no log)", "a_native_bare"),
        ("(b) our 3 FMUs via fmpy, `examples/cosim.py`", "b_fmu_cosim"),
        ("(b) our 3 FMUs via fmpy, minimal master", "b_fmu_minimal"),
        ("(c) NumPy peer", "c_numpy"),
        ("(d) PythonFMU controller + our plant and reference FMUs, minimal master", "d_pythonfmu"),
    ]
    out = [f"{d['preset']}, {d['duration_s']:g} s at 1 kHz; medians of {d['repeats']} runs (native: of {len(r['a_native_bare']['times_s'])}).",
           "",
           "| run | wall median | × real time | wall / (a) | CPU median | CPU / (a) | same work as the core (max \\|Δ attitude\\|) |",
           "|---|---:|---:|---:|---:|---:|---|"]
    for label, k in rows:
        x = r[k]
        chk = x.get("check")
        c = "(reference)" if chk is None else f"{'yes' if chk['ok'] else '**no**'} ({chk['attitude_rad']:.1e} rad)"
        out.append(f"| {label} | {x['median_s'] * 1e3:,.1f} ms | {x['realtime_factor']:,.1f} | {x['ratio_to_a']:,.2f} | "
                   f"{x['cpu_median_s'] * 1e3:,.1f} ms | {x['cpu_ratio_to_a']:,.2f} | {c} |")
    out += ["", "| target (docs/benchmarks.md, Targets) | wall clock | CPU time | met |", "|---|---:|---:|:---:|"]
    for name, t in d["targets"].items():
        met = "yes" if t["met"] else ("**no** (yes on CPU time)" if t["met_on_cpu_time"] else "**no**")
        out.append(f"| {name} | {t['value']:,.1f} | {t['cpu_value']:,.1f} | {met} |")
    m = d["machine"]
    out += ["", f"Load average during the run: {m['loadavg_start']} → {m.get('loadavg_end')} (2 cores)."]
    return "\n".join(out)


def floor_block():
    p = os.path.join(T, "bench-results", "floor.txt")
    if not os.path.exists(p):
        return "(run `cargo run --release -p ftc-core --example floor > target/bench-results/floor.txt`)"
    with open(p) as f:
        lines = f.read().splitlines()
    j = json.loads([x for x in lines if x.startswith("{")][-1])
    c, t = j["counts"], j["ns_per_op"]
    kinds = [("add / sub / mul", "flops", "flop"), ("division", "div", "div"), ("square root", "sqrt", "sqrt"),
             ("exp (libm)", "exp", "exp"), ("sin (libm)", "sin", "sin"), ("cos (libm)", "cos", "cos"), ("tanh (libm)", "tanh", "tanh")]
    out = ["| kind | per update | measured ns each (throughput) | ns |", "|---|---:|---:|---:|"]
    for label, ck, tk in kinds:
        out.append(f"| {label} | {c[ck]} | {t[tk]:.3f} | {c[ck] * t[tk]:.1f} |")
    out.append(f"| **lower bound** | | | **{j['bound_ns']:.0f} ns** (transcendentals {j['transcendental_ns']:.0f}) |")
    out.append(f"| measured `update` median, same run | | | {j['update_median_ns']:.0f} ns = **{j['ratio']:.2f} × the bound** |")
    block = [x for x in lines if x.startswith("block") or (lines.index(x) > 0 and re.match(r"^[a-zA-Z].*\s\d+\s+\d+\s+\d+\s+\d+\s+\d+\s+\d+\s+\d+$", x))]
    if block:
        out += ["", "Counts by block (from the code; `floor` prints this table):", "", "```"] + block + ["```"]
    return "\n".join(out)


def machine_block():
    d = load("peers/peer_comparison.json")
    lines = []
    if d:
        m = d["machine"]
        lines.append(f"- CPU: {m['cpu']}, {m['cores']} cores; memory {m['memory']}; {m['os']}")
        lines.append(f"- {m['rustc']}; Python {m['python']}, NumPy {m['numpy']}, fmpy {m['fmpy']}, pythonfmu {m['pythonfmu']}; commit {m['commit']}")
    p = os.path.join(T, "bench-results", "machine.txt")
    if os.path.exists(p):
        with open(p) as f:
            txt = f.read().splitlines()
        if txt:
            lines.append(f"- run started {txt[0]}; `uptime` before and after: {'; '.join(x.strip() for x in txt if 'load average' in x)}")
    return "\n".join(lines) if lines else "(run benches/run_all.sh)"


def main():
    with open(DOC) as f:
        doc = f.read()
    blocks = {"core": core_block, "horizon": horizon_block, "peers": peers_block, "floor": floor_block, "machine": machine_block}
    for name, fn in blocks.items():
        pat = re.compile(rf"(<!-- bench:{name} -->\n).*?(\n<!-- /bench:{name} -->)", re.S)
        if not pat.search(doc):
            print(f"marker bench:{name} not found in {DOC}", file=sys.stderr)
            continue
        body = fn()
        doc = pat.sub(lambda m, body=body: m.group(1) + body + m.group(2), doc)
    with open(DOC, "w") as f:
        f.write(doc)
    print(f"updated {DOC}")


if __name__ == "__main__":
    sys.exit(main())
