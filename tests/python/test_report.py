"""Fast test of examples/report.py: a short horizon into a temporary directory must produce
every figure the document links, a complete metrics table and every claim; and the Python
metrics must agree with the core's (the CLI's summary) on the same run."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import ftc_results
import pytest

ROOT = Path(__file__).resolve().parents[2]

DURATION = 1.5


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    docs = tmp / "docs" / "results.md"
    subprocess.run([sys.executable, str(ROOT / "examples" / "report.py"), "--duration", str(DURATION), "--quick",
                    "--docs", str(docs), "--out", str(tmp / "out")], cwd=ROOT, check=True, timeout=600)
    return tmp, docs, docs.read_text()


def test_every_linked_figure_exists_and_every_figure_is_linked(report):
    tmp, docs, text = report
    links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert links, "no figures in the document"
    img_dir = docs.parent / "img" / "results"
    for link in links:
        p = (docs.parent / link).resolve()
        assert p.exists() and p.stat().st_size > 10_000, link
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", link
    on_disk = {p.name for p in img_dir.glob("*.png")}
    assert on_disk == {Path(x).name for x in links}
    # the paper's Figures 3-10 equivalents and the sweep are among them
    for name in ["case1_roll", "case1_pitch", "case1_yaw", "case1_Mx", "case1_My", "case1_Mz", "case1_adaptive",
                 "case2_attitude_paper", "case2_attitude_tuned", "case2_adaptive_paper", "sweep", "effective_gain", "com_sweep"]:
        assert f"{name}.png" in on_disk, name


def section(text, heading):
    """The lines of one `## ` section."""
    i = text.index(heading + "\n")
    j = text.find("\n## ", i + len(heading))
    return text[i:j if j >= 0 else len(text)].splitlines()


def test_table_is_complete(report):
    tmp, docs, text = report
    rows = [l for l in section(text, "## Metrics") if l.startswith("| `")]
    names = {re.match(r"\| `([^`]+)`", l).group(1) for l in rows}
    expected = set()
    for g in ["paper", "tuned"]:
        for s, _ in [("dx-m4cm", 0), ("dx-m1cm", 0), ("dx-p3cm", 0), ("dx-p4.5cm", 0)]:
            expected |= {f"{g}-case1-{s}", f"{g}-case1-smc-ndo-{s}"}
        expected |= {f"{g}-case2-constrained", f"{g}-case2-unconstrained", f"{g}-case2-smc-ndo"}
    assert expected <= names, sorted(expected - names)
    assert any("--remaining" in n for n in names) and any("--thrust" in n for n in names)
    ncols = rows[0].count("|")
    for l in rows:
        assert l.count("|") == ncols, l
        cells = [c.strip() for c in l.strip("|").split("|")]
        assert all(cells), l
        assert cells[13] in ("yes", "**no**"), l
    # one CSV per run
    csvs = {p.stem for p in (tmp / "out").glob("*.csv")}
    assert names <= csvs


def test_claims_and_sections(report):
    _, _, text = report
    claims = [l for l in text.splitlines() if re.match(r"\| [0-9]+ \| ", l)]
    assert len(claims) == 10
    for l in claims:
        assert re.search(r"\*\*(reproduced|partly reproduced|not reproduced)\*\*", l), l
    for sec in ["## Metrics", "## Parameters", "## How each controller was tuned", "## Robustness beyond the paper", "## Other readings",
                "## Ablations", "## Matched baseline", "## Despite ΔJ"]:
        assert sec in text
    assert "shared/" not in text


def test_mechanism_claims_cite_their_ablation_rows(report):
    """Claims 1, 5, 6 and 8-10 rest on a rerun with the mechanism removed (or the baseline
    matched): each cites such a row, and the row is in the metrics table."""
    _, _, text = report
    rows = {re.match(r"\| `([^`]+)`", l).group(1) for l in text.splitlines() if l.startswith("| `")}
    claims = {int(re.match(r"\| ([0-9]+) \|", l).group(1)): l for l in text.splitlines() if re.match(r"\| [0-9]+ \| ", l)}
    for n in (1, 5, 6, 8, 9, 10):
        cited = [c for c in re.findall(r"`([^`]+)`", claims[n]) if "--" in c and "*" not in c]
        assert cited, f"claim {n} cites no ablation row"
        for c in cited:
            assert c in rows, f"claim {n} cites `{c}`, not in the table"
    assert "**ours**" in text
    assert "nan" not in text.lower().replace("nanoseconds", "")


def test_metrics_of_a_logged_run_are_the_cores(tmp_path):
    """A run without the core's summary (as an FMU co-simulation returns it) is judged by the
    core (`ftc metrics`): the same figures, to the bit, as the native run's own summary, and a
    run that stopped early is not bounded."""
    sc = ftc_results.duration_override(ftc_results.preset("paper-case2-smc-ndo"), 6.0)
    sc["transient"] = 1.0
    run = ftc_results.simulate_native(sc, tmp_path / "r.csv")
    core = run.pop("_summary")
    assert core["time_outside_constraint"] > 0, "the check would be vacuous"
    assert ftc_results.metrics(run, sc) == core
    run["_stopped_early"] = "plant state not finite"
    assert core["bounded"] and not ftc_results.metrics(run, sc)["bounded"]
    assert ftc_results.CHANNELS[:4] == ["time", "roll", "pitch", "yaw"]


def test_hardened_section_every_repair_breaks_its_target_without_it(report):
    """The hardened law's section: the paper's six claims, the 20 family runs, and one
    ablation row per repair whose verdict is computed from the runs (none may say that the
    repair has no effect or misses its own target)."""
    _, _, text = report
    lines = section(text, "## The hardened law")
    # The second pass has its own tables (test_hardened_second_pass_is_computed below).
    lines = lines[:lines.index(SECOND_PASS)]
    claims = [l for l in lines if re.match(r"\| [1-6]\. ", l)]
    assert len(claims) == 6
    family = [l for l in lines if l.startswith("| `family-")]
    assert len(family) == 20
    # Case 1, Case 2 and the family run through the FMUs, each equal to its native run.
    runs = [l for l in lines if re.match(r"\| `(paper|hardened|tuned|family)-", l)]
    assert len(runs) == 14 + 20
    assert all(l.rstrip().endswith("| ✓ |") for l in runs), [l for l in runs if not l.rstrip().endswith("| ✓ |")]
    repairs = {"moment_limit", "anti_windup", "nussbaum_start", "nussbaum_lobe", "chi_dead_zone", "critic_projection",
               "reward_margin", "critic_scaling", "gain_scaling"}
    rows = {m.group(1): l for l in lines if (m := re.match(r"\| [^|]*\(`([a-z_]+)`\) \|", l))}
    assert set(rows) == repairs, sorted(set(rows) ^ repairs)
    # Open findings of the second pass, stated rather than hidden: with the reference model and
    # the disturbance observer, the Nussbaum start and the gain scaling no longer change their
    # targets on these scenarios. Any other row must break without its repair; these two must
    # say so.
    known = {"nussbaum_start": "| **no effect shown** |", "gain_scaling": "| **no effect shown** |"}
    for key, l in rows.items():
        assert l.rstrip().endswith(known.get(key, "| breaks without it |")), f"{key}: {l}"


SECOND_PASS = "### Second pass: defaults, motor lag and lead, shaping, governor, observer, reward, saturation feedback"


def test_hardened_second_pass_is_computed(report):
    """The second pass of the hardened section (examples/report_second_pass.py): the Case 2
    table against the tuned SMC+NDO, the authority budget of the 20 family scenarios with a
    verdict each, the motor-lag sweep (4 airframes × 5 time constants) and one computed
    ablation row per second-pass repair."""
    _, _, text = report
    lines = section(text, "## The hardened law")
    lines = lines[lines.index(SECOND_PASS):]
    case2 = [l for l in lines if re.match(r"\| (hardened, every repair|tuned SMC\+NDO|paper's law) \|", l)]
    assert len(case2) == 3, case2
    budget = [l for l in lines if l.startswith("| `family-")]
    assert len(budget) == 20
    assert all(re.search(r"\| (feasible|infeasible|trim only)[^|]* \|$", l.rstrip()) for l in budget), budget
    # Only the Crazyflie's half rotor loss lacks a trim (tests/family.rs computes the same).
    assert [l.split("`")[1] for l in budget if "infeasible" in l] == ["family-crazyflie-rotor50"]
    lag = [l for l in lines if re.match(r"\| (crazyflie|small|iris|lee) \| [0-9.]+ \|", l)]
    assert len(lag) == 20
    rows = {m.group(1): l for l in lines if (m := re.match(r"\| [^|]*\(`([a-z_]+)`\) \|", l))}
    assert set(rows) == {"actuator_bandwidth", "allocation_limit", "gain_return", "reference_shaping",
                         "reference_governor", "motor_lead", "reward_past_reference", "saturation_feedback",
                         "disturbance_observer"}, sorted(rows)
    # Every second-pass repair must break its target without it.
    for key, l in rows.items():
        assert l.rstrip().endswith("| breaks without it |"), f"{key}: {l}"
