//! The built-in single-run presets (paper, tuned, hardened, PID, family) and their named
//! groups.

use super::family::family_presets;
use super::*;

/// The four Case 1 CoM offsets along x (m) and their preset suffixes.
pub const CASE1_OFFSETS: [(f64, &str); 4] =
    [(-0.04, "dx-m4cm"), (-0.01, "dx-m1cm"), (0.03, "dx-p3cm"), (0.045, "dx-p4.5cm")];

/// Case 2's CoM offset (m): the largest of Case 1 (the paper only says "similar conditions").
pub const CASE2_OFFSET: f64 = 0.045;

fn base(name: String, description: String, dx: f64, controller: ControllerParams) -> Scenario {
    Scenario {
        name,
        description,
        duration: 30.0,
        step: 0.001,
        transient: 2.0,
        plant: PlantParams { com_offset: [dx, 0.0, 0.0], ..PlantParams::default() },
        controller,
        reference: ReferenceProfile::paper(),
    }
}

pub(super) fn ftc(p: FtcParams) -> ControllerParams {
    ControllerParams::Ftc { params: p }
}
fn smc(p: SmcNdoParams) -> ControllerParams {
    ControllerParams::SmcNdo { params: p }
}

/// Every single-run preset, in a stable order.
pub fn presets() -> Vec<Scenario> {
    let mut v = Vec::new();
    for (gains, tag) in [("paper", "paper's gains"), ("tuned", "our tuned gains")] {
        let (f, s) = if gains == "paper" {
            (FtcParams::default(), SmcNdoParams::default())
        } else {
            (FtcParams::tuned(), SmcNdoParams::tuned())
        };
        for (dx, suffix) in CASE1_OFFSETS {
            v.push(base(
                format!("{gains}-case1-{suffix}"),
                format!("Case 1, FTC ({tag}), CoM offset Δx = {} cm at 10 s", dx * 100.0),
                dx,
                ftc(f),
            ));
        }
        for (dx, suffix) in CASE1_OFFSETS {
            v.push(base(
                format!("{gains}-case1-smc-ndo-{suffix}"),
                format!("Case 1, SMC+NDO ({tag}), CoM offset Δx = {} cm at 10 s", dx * 100.0),
                dx,
                smc(s),
            ));
        }
        v.push(base(
            format!("{gains}-case2-constrained"),
            format!("Case 2, FTC with the state constraint ({tag}), Δx = 4.5 cm"),
            CASE2_OFFSET,
            ftc(f),
        ));
        v.push(base(
            format!("{gains}-case2-unconstrained"),
            format!("Case 2, FTC without the state constraint ({tag}), Δx = 4.5 cm"),
            CASE2_OFFSET,
            ftc(FtcParams { constraint_enabled: false, ..f }),
        ));
        v.push(base(
            format!("{gains}-case2-smc-ndo"),
            format!("Case 2, SMC+NDO baseline ({tag}), Δx = 4.5 cm"),
            CASE2_OFFSET,
            smc(s),
        ));
    }
    let plant = PlantParams::default();
    let h = hardened_for(&plant);
    for (dx, suffix) in CASE1_OFFSETS {
        v.push(base(
            format!("hardened-case1-{suffix}"),
            format!("Case 1, hardened FTC, CoM offset Δx = {} cm at 10 s", dx * 100.0),
            dx,
            ftc(h),
        ));
    }
    v.push(base(
        "hardened-case2-constrained".into(),
        "Case 2, hardened FTC with the state constraint, Δx = 4.5 cm".into(),
        CASE2_OFFSET,
        ftc(h),
    ));
    v.push(base(
        "hardened-case2-unconstrained".into(),
        "Case 2, hardened FTC without the state constraint, Δx = 4.5 cm".into(),
        CASE2_OFFSET,
        ftc(FtcParams { constraint_enabled: false, ..h }),
    ));
    let pid = ControllerParams::Pid { params: pid_for(&plant) };
    for (dx, suffix) in CASE1_OFFSETS {
        v.push(base(
            format!("pid-case1-{suffix}"),
            format!(
                "Case 1, PX4-style PID (default gains), CoM offset Δx = {} cm at 10 s",
                dx * 100.0
            ),
            dx,
            pid,
        ));
    }
    v.push(base(
        "pid-case2".into(),
        "Case 2, PX4-style PID (default gains), Δx = 4.5 cm".into(),
        CASE2_OFFSET,
        pid,
    ));
    v.extend(family_presets());
    v
}

/// Named groups of presets (`paper-case1` is the four offsets).
pub fn preset_groups() -> Vec<(&'static str, Vec<String>)> {
    let mut g = Vec::new();
    for gains in ["paper", "tuned"] {
        let case1: Vec<String> =
            CASE1_OFFSETS.iter().map(|(_, s)| format!("{gains}-case1-{s}")).collect();
        let case1s: Vec<String> =
            CASE1_OFFSETS.iter().map(|(_, s)| format!("{gains}-case1-smc-ndo-{s}")).collect();
        let case2 = vec![
            format!("{gains}-case2-constrained"),
            format!("{gains}-case2-unconstrained"),
            format!("{gains}-case2-smc-ndo"),
        ];
        let (n1, n1s, n2): (&'static str, &'static str, &'static str) = if gains == "paper" {
            ("paper-case1", "paper-case1-smc-ndo", "paper-case2")
        } else {
            ("tuned-case1", "tuned-case1-smc-ndo", "tuned-case2")
        };
        g.push((n1, case1));
        g.push((n1s, case1s));
        g.push((n2, case2));
    }
    g.push((
        "hardened-case1",
        CASE1_OFFSETS.iter().map(|(_, s)| format!("hardened-case1-{s}")).collect(),
    ));
    g.push((
        "hardened-case2",
        vec!["hardened-case2-constrained".into(), "hardened-case2-unconstrained".into()],
    ));
    g.push(("pid-case1", CASE1_OFFSETS.iter().map(|(_, s)| format!("pid-case1-{s}")).collect()));
    let mut all = Vec::new();
    for a in Airframe::ALL {
        let names: Vec<String> =
            FAMILY_SCENARIOS.iter().map(|s| format!("family-{}-{s}", a.id())).collect();
        all.extend(names.iter().cloned());
        let group: &'static str = match a {
            Airframe::Crazyflie => "family-crazyflie",
            Airframe::Small => "family-small",
            Airframe::Iris => "family-iris",
            Airframe::Lee => "family-lee",
        };
        g.push((group, names));
    }
    g.push(("family", all));
    g
}

/// Names of all presets and groups.
pub fn preset_names() -> Vec<String> {
    let mut n: Vec<String> = preset_groups().into_iter().map(|(g, _)| g.to_string()).collect();
    n.extend(presets().into_iter().map(|s| s.name));
    n
}

/// Resolve a preset or group name to its scenarios.
pub fn resolve_preset(name: &str) -> Result<Vec<Scenario>, ScenarioError> {
    let all = presets();
    if let Some((_, members)) = preset_groups().into_iter().find(|(g, _)| *g == name) {
        return Ok(members
            .iter()
            .filter_map(|m| all.iter().find(|s| &s.name == m).cloned())
            .collect());
    }
    all.into_iter()
        .find(|s| s.name == name)
        .map(|s| vec![s])
        .ok_or_else(|| ScenarioError::UnknownPreset { name: name.to_string() })
}
