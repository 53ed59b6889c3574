"""docs/controllers.md's arithmetic: the Wilson interval against hand values, the verdict
rule, the authority budget, and the doc check that catches an edited table or verdict."""

import math
from pathlib import Path

import pytest

quad_ftc = pytest.importorskip("quad_ftc")
ROOT = Path(__file__).resolve().parents[2]
import controllers_report as cr  # noqa: E402  (after the importorskip above)


def test_wilson_interval_by_hand():
    # 0 of 7: upper end z²/(n + z²) = 3.8415/10.8415.
    lo, hi = cr.wilson(0, 7)
    assert lo == pytest.approx(0.0, abs=1e-15) and hi == pytest.approx(3.841458820694124 / 10.841458820694124, abs=1e-12)
    # 5 of 10: centre 0.5, half width z·sqrt(0.025 + z²/400)/(1 + z²/10).
    z = cr.Z95
    h = z * math.sqrt(0.025 + z * z / 400) / (1 + z * z / 10)
    lo, hi = cr.wilson(5, 10)
    assert lo == pytest.approx(0.5 - h, abs=1e-12) and hi == pytest.approx(0.5 + h, abs=1e-12)
    assert cr.wilson(0, 0) == (0.0, 1.0)


def row(label, k, n, rms):
    lo, hi = cr.wilson(k, n)
    return {"label": label, "k": k, "n": n, "p": k / n, "lo": lo, "hi": hi, "rms50": rms}


def test_verdict_separates_by_interval_then_rms():
    clear = cr.verdict("x", [row("a", 1, 200, 0.02), row("b", 60, 200, 0.01)])
    assert clear.startswith("**x: fly a.**") and "below every other" in clear
    # Equal P(fail): the lower median RMS; overlapping intervals are named, the rest counted.
    tie = cr.verdict("x", [row("a", 0, 40, 0.02), row("b", 0, 40, 0.01), row("c", 3, 40, 0.001),
                           row("d", 30, 40, 0.001)])
    assert tie.startswith("**x: fly b.**"), tie
    assert "cannot be told from a, c (" in tie and "1 others are worse" in tie, tie


def test_authority_budget():
    plant = quad_ftc.scenario("family-iris-nominal")["plant"]
    base = {"effectiveness": 1.0, "disturbance_scale": 1.0, "com_offset_x": 0.0, "stuck_time": 15.0}
    assert cr.feasible(plant, base, 10.0)  # the healthy vehicle holds its own preset
    assert not cr.feasible(plant, {**base, "effectiveness": 0.4}, 10.0)  # 60 % loss
    # A 30 % loss is held by four working rotors, not with rotor 3 stuck inside the horizon.
    assert cr.feasible(plant, {**base, "effectiveness": 0.7}, 10.0)
    assert not cr.feasible(plant, {**base, "effectiveness": 0.7, "stuck_time": 5.0}, 10.0)
    # A demand beyond the hover authority on one axis is infeasible whatever else.
    auth = plant["moment_limit"][0]
    amp = plant["disturbance"]["amplitude"][0]
    assert not cr.feasible(plant, {**base, "disturbance_scale": 1.01 * auth / amp}, 10.0)
    # All three axes at 0.3 of their own authority share the rotors: 0.9 of the room.
    assert cr.feasible(plant, {**base, "disturbance_scale": 0.3 * auth / amp}, 10.0)


def test_checked_in_doc_passes_and_an_edited_one_does_not():
    text = (ROOT / "docs" / "controllers.md").read_text()
    assert cr.check_doc(text) == []
    lines = text.splitlines()
    i = next(k for k, l in enumerate(lines) if cr.TABLE_ROW.match(l))
    m = cr.TABLE_ROW.match(lines[i])
    edited = lines[i].replace(f"| {m.group(3)} |", f"| {int(m.group(3)) + 1} |", 1)
    bad = "\n".join(lines[:i] + [edited] + lines[i + 1:])
    assert any("Wilson interval" in p for p in cr.check_doc(bad))
    verdict = next(l for l in lines if l.startswith("**") and ": fly " in l)
    other = verdict.replace(": fly ", ": fly not ", 1)
    assert any("verdict" in p for p in cr.check_doc(text.replace(verdict, other, 1)))
