//! Every controller of the core runs in a campaign: the PID baseline beside the FTC and
//! SMC+NDO, on the same points, each run what `simulate` replays.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_campaign::load_str;

const SPEC: &str = r#"{
  "name": "controllers",
  "base": "paper-case1-dx-p3cm",
  "set": {"duration": 1.0, "transient": 0.5},
  "factors": [
    {"path": "controller", "name": "controller",
     "values": [{"type": "ftc"}, {"type": "smc_ndo"},
                {"type": "pid", "params": {"rate_p": [30, 30, 30]}}],
     "labels": ["ftc", "smc_ndo", "pid"]},
    {"path": "plant.com_offset[0]", "range": [-0.08, 0.08]}
  ],
  "design": {"type": "sobol", "runs": 4},
  "seed": 5
}"#;

#[test]
fn pid_runs_in_a_campaign_as_simulate_replays_it() {
    let c = load_str(SPEC).unwrap();
    assert_eq!(c.total(), 12);
    for id in 8..12 {
        let s = c.scenario(id).unwrap();
        assert_eq!(s.controller.name(), "pid", "run {id}");
        let ftc_core::ControllerParams::Pid { params } = s.controller else { unreachable!() };
        assert_eq!(params.rate_p, [30.0; 3]);
        // Same inner point as the FTC's run id − 8.
        assert_eq!(c.point(id).1[1].0, c.point(id - 8).1[1].0);
        let (row, log) = c.run(id, true).unwrap();
        assert_eq!(row.id, id);
        let replay = ftc_core::sim::simulate(&s).unwrap();
        let log = log.unwrap();
        assert_eq!(log.controller, "pid");
        for (a, b) in log.data.iter().zip(replay.data.iter()) {
            assert_eq!(a[..], b[..log.len()]);
        }
        assert!(log.col("Mx_cmd").iter().any(|v| *v != 0.0), "run {id}: the PID never acted");
    }
}
