"""Each claim of examples/claims.py on a small fabricated metrics table: the verdict follows
the numbers (reproduced, partly, not), without running anything."""
from __future__ import annotations

import copy

import claims
import pytest

OFFS = ["dx-m4cm", "dx-p4.5cm"]


def row(name, rms=0.01, bounded=True, controller="ftc", com=0.0, **extra):
    ex = {"rms_pre_shift": 0.01, "rms_post_shift": 0.011, "mean_rms_post_shift": 0.01, "mean_rms_after_fault": 0.01,
          "max_before_22": 0.02, "max_after_22": 0.02, "t_unbounded": None, "outside_after_transient": 0.0,
          "chi_absmax": 1.0, "chi_growth_last_third": 0.1, "gamma_hat_absmax": 0.0, "penalty_max": 0.0, "kappa_hat_max": 0.0}
    ex.update(extra)
    params = {"kb": [0.5] * 3, "c_kappa": [1.0] * 3, "chi_max": 50.0}
    return {
        "scenario": {"name": name, "controller": {"type": controller, "params": params},
                     "plant": {"com_offset": [com, 0.0, 0.0], "inertia": [0.08, 0.08, 0.14], "mass": 4.34}},
        "metrics": {"name": name, "controller": controller, "rms_error": [rms] * 3, "bounded": bounded,
                    "fault_peaks": [{"event": "com_offset", "max_error": [0.02] * 3}],
                    "time_outside_constraint": 0.0, "largest_excursion": 0.0},
        "extra": ex, "reading": "paper's reading",
    }


class Table:
    def __init__(self, rows):
        self.rows = rows

    def get(self, name):
        for r in self.rows:
            if r["scenario"]["name"] == name:
                return r
        raise KeyError(name)


def evidence():
    """A table where every claim has what it reads: both gain sets, Case 1 and Case 2, the
    ablations, the ΔJ sweep."""
    rows = []
    for g in ("paper", "tuned"):
        for s, cm in zip(OFFS, (-0.04, 0.045)):
            rows.append(row(f"{g}-case1-{s}", com=cm))
            rows.append(row(f"{g}-case1-smc-ndo-{s}", controller="smc_ndo", com=cm))
        rows.append(row(f"{g}-case2-constrained", com=0.045))
        rows.append(row(f"{g}-case2-unconstrained", com=0.045))
        rows.append(row(f"{g}-case2-smc-ndo", rms=0.02, controller="smc_ndo", com=0.045))
    abl = [row("dj-40cm"), row("dj-40cm--no-adaptive-bound"), row("dj-40cm--no-actor"), row("dj-40cm--fixed-gain"),
           row("matched", rms=0.02, controller="smc_ndo")]
    for g in ("paper", "tuned"):
        for k in ("no-penalty", "no-gamma-in-actor", "no-critic-paths", "no-actor", "no-adaptive-bound", "fixed-gain"):
            abl.append(row(f"{g}-case2-constrained--{k}"))
    sweep = {(g, c): [(0, 1.0, True), (40, 1.0 if c == "ftc" else 1.5, True)] for g in ("paper", "tuned") for c in ("ftc", "smc_ndo")}
    V = {"sweep": sweep, "dx_paper": 40, "dx_tuned": None, "dj_cm": 40, "dj_base": "dj-40cm", "abl": Table(abl),
         "matched_name": "matched", "gains": {"ftc_min": 1.0, "ftc_max": 2.0, "smc_jk": [1.0] * 3, "smc_bl": [0.5] * 3},
         "fixed_gain": {"paper": 3.0, "tuned": 4.0}}
    return claims.Evidence(Table(rows), [], V, OFFS)


def set_rms(r, v):
    r["metrics"]["rms_error"] = [v] * 3


def verdict(fn, ev):
    c, v, txt = fn(ev)
    assert c and txt
    return v


def test_despite_dj_needs_the_baseline_to_degrade_and_a_mechanism_to_matter():
    ev = evidence()
    ev.V["abl"].get("dj-40cm--no-actor")["extra"]["mean_rms_post_shift"] = 0.02
    assert verdict(claims.despite_dj, ev) == "**reproduced**"
    ev.V["abl"].get("dj-40cm--no-actor")["extra"]["mean_rms_post_shift"] = 0.0105
    assert verdict(claims.despite_dj, ev) == "**not reproduced**"
    assert "no adaptive mechanism" in claims.despite_dj(ev)[2]
    ev = evidence()
    ev.V["abl"].get("dj-40cm--no-actor")["extra"]["mean_rms_post_shift"] = 0.02
    ev.V["dx_paper"] = None
    assert verdict(claims.despite_dj, ev) == "**not reproduced**"


def test_smc_diverges_reads_boundedness_and_growth():
    ev = evidence()
    assert verdict(claims.smc_diverges, ev) == "**not reproduced**"
    ev.get("paper-case1-smc-ndo-dx-m4cm")["metrics"]["bounded"] = False
    assert verdict(claims.smc_diverges, ev) == "**reproduced**"
    ev = evidence()
    ev.get("tuned-case1-smc-ndo-dx-p4.5cm")["extra"]["rms_post_shift"] = 0.02
    assert verdict(claims.smc_diverges, ev) == "**partly reproduced**"


def test_degrades_with_offset_needs_a_spread_of_5_percent():
    ev = evidence()
    assert verdict(claims.degrades_with_offset, ev) == "**not reproduced**"
    set_rms(ev.get("paper-case1-dx-p4.5cm"), 0.02)
    assert verdict(claims.degrades_with_offset, ev) == "**reproduced**"
    set_rms(ev.get("paper-case1-dx-p4.5cm"), 0.0106)
    assert verdict(claims.degrades_with_offset, ev) == "**reproduced**"
    set_rms(ev.get("paper-case1-dx-p4.5cm"), 0.0104)
    assert verdict(claims.degrades_with_offset, ev) == "**not reproduced**"


def test_unconstrained_fails_at_22_s():
    ev = evidence()
    assert verdict(claims.unconstrained_fails, ev) == "**not reproduced**"
    assert "Nothing happens at 22 s" in claims.unconstrained_fails(ev)[2]
    ev.get("paper-case2-unconstrained")["extra"]["max_after_22"] = 0.05
    assert verdict(claims.unconstrained_fails, ev) == "**reproduced**"
    ev = evidence()
    ev.get("paper-case2-unconstrained")["metrics"]["bounded"] = False
    assert verdict(claims.unconstrained_fails, ev) == "**reproduced**"


def constraint_case(t_unconstrained, t_no_penalty, exc=(0.0, 0.1)):
    ev = evidence()
    ev.get("paper-case2-unconstrained")["metrics"]["time_outside_constraint"] = t_unconstrained
    ev.get("paper-case2-constrained")["metrics"]["largest_excursion"] = exc[0]
    ev.get("paper-case2-unconstrained")["metrics"]["largest_excursion"] = exc[1]
    ev.V["abl"].get("paper-case2-constrained--no-penalty")["metrics"]["time_outside_constraint"] = t_no_penalty
    return ev


def test_constraint_holds_only_if_the_penalty_is_the_cause():
    assert verdict(claims.constraint_holds, constraint_case(2.0, 1.5)) == "**reproduced**"
    ev = constraint_case(2.0, 0.5)
    assert verdict(claims.constraint_holds, ev) == "**not reproduced**"
    assert "The penalty is not the cause" in claims.constraint_holds(ev)[2]
    ev = constraint_case(2.0, 1.5)
    ev.get("paper-case2-constrained")["metrics"]["time_outside_constraint"] = 0.1
    assert verdict(claims.constraint_holds, ev) == "**partly reproduced**"


def test_beats_smc_at_paper_matched_and_tuned_gains():
    ev = evidence()
    assert verdict(claims.beats_smc, ev) == "**reproduced**"
    set_rms(ev.V["abl"].get("matched"), 0.005)
    assert verdict(claims.beats_smc, ev) == "**partly reproduced**"
    assert "gain mismatch" in claims.beats_smc(ev)[2]
    set_rms(ev.get("tuned-case2-smc-ndo"), 0.005)
    assert verdict(claims.beats_smc, ev) == "**not reproduced**"
    ev = evidence()
    set_rms(ev.get("tuned-case2-smc-ndo"), 0.005)
    assert verdict(claims.beats_smc, ev) == "**partly reproduced**"
    assert "With equal tuning the baseline is better" in claims.beats_smc(ev)[2]


def test_bounded_counts_every_run():
    ev = evidence()
    assert verdict(claims.bounded, ev) == "**reproduced**"
    n = len(ev.col.rows)
    ev.col.rows[3]["metrics"]["bounded"] = False
    assert verdict(claims.bounded, ev) == "**not reproduced**"
    assert f"{n - 1} of {n} runs bounded" in claims.bounded(ev)[2]


@pytest.mark.parametrize("fn,key,metric", [(claims.nussbaum_gain, "fixed-gain", "mean_rms_after_fault"),
                                           (claims.actor, "no-actor", None),
                                           (claims.adaptive_bound, "no-adaptive-bound", None)])
def test_mechanism_claims_need_their_ablation_to_worsen_by_10_percent(fn, key, metric):
    def worsen(ev, gs, f):
        r = ev.V["abl"].get(f"{gs}-case2-constrained--{key}")
        if metric:
            r["extra"][metric] *= f
        else:
            set_rms(r, r["metrics"]["rms_error"][0] * f)

    ev = evidence()
    assert verdict(fn, ev) == "**not reproduced**"
    worsen(ev, "paper", 1.2)
    assert verdict(fn, ev) == "**partly reproduced**"
    worsen(ev, "tuned", 1.2)
    assert verdict(fn, ev) == "**reproduced**"
    ev2 = copy.deepcopy(evidence())
    worsen(ev2, "paper", 1.05)
    worsen(ev2, "tuned", 1.05)
    assert verdict(fn, ev2) == "**not reproduced**"
    ev3 = evidence()
    ev3.V["abl"].get(f"paper-case2-constrained--{key}")["metrics"]["bounded"] = False
    assert verdict(fn, ev3) == "**partly reproduced**"


def test_claims_lists_every_claim_in_order():
    out = claims.claims(evidence().col, [], evidence().V, OFFS)
    assert len(out) == len(claims.CLAIMS) == 10
    assert out[6][0].startswith("All closed-loop signals stay bounded")
