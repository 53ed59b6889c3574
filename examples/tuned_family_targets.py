#!/usr/bin/env python3
"""The family targets for the tuned controllers of docs/controllers.md: each tuned controller
(target/controllers/<airframe>-<controller>/tuned-scenario.json, written by
examples/controllers_report.py) flown on the airframe's family presets, against the targets
RMS < 0.01 rad nominal, < 0.02 rad at 30 % rotor loss, 2 % settling ≤ 0.5 s (roll step),
time at the limit < 5 % nominal; each marked feasible or not by the authority budget
(controllers_report.feasible at the preset's own fault, disturbance and offset).

    python examples/tuned_family_targets.py [--controllers ftc_hardened,pid]
"""

from __future__ import annotations

import argparse
import json

import controllers_report as cr
import tune_auto

TARGETS = {"nominal": ("rms_error", 0.01), "rotor30": ("rms_error", 0.02),
           "roll-step": ("settling_time", 0.5)}
LIMIT_NOMINAL = 0.05


def main(argv=None) -> int:
    import quad_ftc

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--controllers", default="ftc_hardened")
    args = ap.parse_args(argv)
    print("| airframe | controller | case | feasible | metric | value | target | met |")
    print("|---|---|---|---|---|---|---|---|")
    for a in tune_auto.AIRFRAMES:
        for c in args.controllers.split(","):
            path = cr.STUDIES / f"{a}-{c}" / "tuned-scenario.json"
            ctl = json.loads(path.read_text())["controller"]
            for case, (metric, target) in TARGETS.items():
                base = f"family-{a}-{case}"
                sc = quad_ftc.scenario(base)
                p = sc["plant"]
                e = p["rotors"]["effectiveness"]
                # The family fault is on one rotor; feasible() models rotor 1's loss, and by
                # the X's symmetry any single rotor's loss needs the same authority.
                row = {"effectiveness": min(e), "disturbance_scale": p["disturbance"]["scale"],
                       "com_offset_x": p["com_offset"][0], "stuck_time": 1e9}
                if case == "roll-step":
                    row["disturbance_scale"] = 0.0
                ok_budget = cr.feasible(p, row, sc["duration"])
                spec = {"name": f"targets-{a}-{c}-{case}", "base": base,
                        "factors": [{"path": "controller", "name": "controller",
                                     "values": [ctl], "labels": ["tuned"]}],
                        "design": {"type": "grid"}, "seed": 0,
                        "metrics": tune_auto.METRICS, "envelope": tune_auto.ENVELOPE}
                r = quad_ftc.campaign(spec).to_pylist()[0]
                checks = [(metric, max(r[f"{metric}_{x}"] for x in "xyz") if metric != "settling_time"
                           else r["settling_time_x"], target)]
                if case == "nominal":
                    checks.append(("time_at_limit", max(r[f"time_at_limit_{x}"] for x in "xyz"),
                                   LIMIT_NOMINAL))
                for m, v, t in checks:
                    met = "failed" if r["failed"] else ("yes" if v < t or (m == "settling_time"
                                                                          and v <= t) else "no")
                    print(f"| {a} | {c} | {case} | {'yes' if ok_budget else 'no'} | {m} | "
                          f"{v:.4g} | {t:g} | {met} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
