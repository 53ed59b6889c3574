//! Airframe files (`examples/airframes/*.json`): the four family files give the family
//! airframes bit for bit, the figures `ftc airframe check` prints are the hand-computed ones,
//! and bad files are refused with the JSON path of the field at fault.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_core::airframe_file::{AirframeError, AirframeSpec};
use ftc_core::scenario::{
    family_airframe_json, family_disturbance, resolve_preset, Scenario, FAMILY_SCENARIOS,
};
use ftc_core::{Airframe, ControllerParams, FtcParams, PlantParams};

fn bits(p: &PlantParams) -> String {
    // Debug prints every f64 in round-trip form, so equal strings mean equal bits.
    format!("{p:?}")
}

#[test]
fn family_files_are_the_family_airframes_bit_for_bit() {
    for a in Airframe::ALL {
        let path =
            format!("{}/../../examples/airframes/{}.json", env!("CARGO_MANIFEST_DIR"), a.id());
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text, family_airframe_json(a), "{path}: the presets embed this file");
        let f = AirframeSpec::from_json(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert_eq!(f.name, a.id());
        assert_eq!(bits(&f.plant_params().unwrap()), bits(&a.plant_params()), "{}", a.id());
        assert_eq!(f.mass().unwrap().to_bits(), a.mass().to_bits());
        let auth = a.moment_authority();
        assert_eq!(f.moment_authority().unwrap(), [auth[0], auth[1], auth[2]], "{}", a.id());
    }
}

/// The family presets as they were built from the compiled-in airframes: the file-built
/// presets must equal them field for field, so their trajectories are the same bytes.
#[test]
fn family_presets_built_from_the_files_equal_the_compiled_in_ones() {
    for a in Airframe::ALL {
        let auth = a.moment_authority();
        let limit = [auth[0], auth[1], auth[2]];
        // The hardened law as the family flies it: the airframe's motor time constant and the
        // allocation limit on.
        let mut params = FtcParams::hardened(a.inertia(), limit, a.rotors().time_constant);
        params.hardened.allocation_limit = true;
        let hardened = ControllerParams::Ftc { params };
        let plant = PlantParams { disturbance: family_disturbance(a), ..a.plant_params() };
        for s in FAMILY_SCENARIOS {
            let p = resolve_preset(&format!("family-{}-{s}", a.id())).unwrap().remove(0);
            assert_eq!(p.controller, hardened, "{}", p.name);
            let want = match s {
                "roll-step" => PlantParams { initial_attitude: [0.0; 3], ..a.plant_params() },
                "nominal" => plant,
                _ => continue, // faults and the CoM shift are applied on top of `plant`
            };
            assert_eq!(bits(&p.plant), bits(&want), "{}", p.name);
        }
        let nominal = resolve_preset(&format!("family-{}-nominal", a.id())).unwrap().remove(0);
        let shifted = resolve_preset(&format!("family-{}-com-shift", a.id())).unwrap().remove(0);
        assert_eq!(
            bits(&PlantParams { com_offset: [0.0; 3], com_offset_time: 0.0, ..shifted.plant }),
            bits(&PlantParams { com_offset_time: 0.0, ..nominal.plant })
        );
    }
}

#[test]
fn figures_by_hand_for_lee() {
    let f = AirframeSpec::from_json(family_airframe_json(Airframe::Lee)).unwrap();
    let g = f.figures().unwrap();
    // k_f = m g · 2 / 4 / ϖ_max²: hover ϖ = √(m g / (4 k_f)) = ϖ_max/√2 = 707.1068 rad/s.
    assert!((g.hover_speed - 1000.0 / 2f64.sqrt()).abs() < 1e-9, "{}", g.hover_speed);
    assert!((g.thrust_to_weight - 2.0).abs() < 1e-12);
    // Room per rotor T_max − T/4 = m g/2 − m g/4 = m g/4 = 10.6405 N; Mx = 4 l sin45° room.
    let room = 4.34 * 9.80665 / 4.0;
    let l = 0.315 * std::f64::consts::FRAC_1_SQRT_2;
    assert!((g.moment_authority[0] - 4.0 * l * room).abs() < 1e-9, "{:?}", g.moment_authority);
    assert!((g.moment_authority[2] - 4.0 * 8.004e-4 * room).abs() < 1e-12);
    assert!((g.acceleration_authority[1] - 4.0 * l * room / 0.0845).abs() < 1e-9);
    // τ_m = 0.05 s: motor bandwidth 20 rad/s; 30° of lag at tan 30° · 20 = 11.547 rad/s.
    assert!((g.motor_bandwidth - 20.0).abs() < 1e-12);
    assert!((g.rate_bandwidth - 20.0 / 3f64.sqrt()).abs() < 1e-9, "{}", g.rate_bandwidth);
    // The PID's cap adds the default input stage's √2/(2π·40 Hz) and half a 1 ms sample.
    let lag = 0.05 + 2f64.sqrt() / (80.0 * std::f64::consts::PI) + 0.5e-3;
    assert!((g.pid_rate_cap - (1.0 / 3f64.sqrt()) / lag).abs() < 1e-9, "{}", g.pid_rate_cap);
}

#[test]
fn units_convert_as_published() {
    // The Hummingbird's file gives rpm, N/rpm², N·m/rpm² and a response rate in 1/s.
    let f = AirframeSpec::from_json(family_airframe_json(Airframe::Small)).unwrap();
    let r = f.rotor_params().unwrap();
    assert!((r.speed_max - 7800.0 * std::f64::consts::PI / 30.0).abs() < 1e-12);
    assert!((r.thrust_coefficient - 5.5717e-6).abs() < 1e-9);
    assert_eq!(r.time_constant, 0.05);
}

fn lee_with(edit: impl FnOnce(&mut serde_json::Value)) -> Result<AirframeSpec, AirframeError> {
    let mut v: serde_json::Value =
        serde_json::from_str(family_airframe_json(Airframe::Lee)).unwrap();
    edit(&mut v);
    AirframeSpec::from_json(&v.to_string())
}

fn refused(edit: impl FnOnce(&mut serde_json::Value), path: &str, words: &[&str]) {
    let e = lee_with(edit).expect_err(path);
    assert_eq!(e.path, path, "{e}");
    let m = e.to_string();
    for w in words {
        assert!(m.contains(w), "{m}");
    }
}

#[test]
fn bad_files_are_refused_with_the_json_path() {
    refused(|v| v["mass"]["value"] = (-1.0).into(), "mass.value", &["-1", "positive"]);
    refused(|v| v["mass"]["source"] = "".into(), "mass.source", &["source"]);
    refused(|v| v["masss"] = 1.0.into(), "masss", &["unknown field"]);
    refused(
        |v| v["rotors"]["spin"]["value"] = serde_json::json!(["cw", "cw", "cw", "cw"]),
        "rotors.spin.value",
        &["cannot produce a yaw moment"],
    );
    refused(
        |v| v["rotors"]["spin"]["value"] = serde_json::json!(["cw", "cw", "ccw", "ccw"]),
        "rotors.spin.value",
        &["mirrored"],
    );
    refused(
        |v| v["rotors"]["spin"]["value"] = serde_json::json!(["ccw", "cw", "ccw", "cw"]),
        "rotors.spin.value",
        &["diagonal"],
    );
    refused(|v| v["rotors"]["speed_max"]["unit"] = "rps".into(), "rotors.speed_max.unit", &["rpm"]);
    refused(|v| v["inertia"]["value"][1] = 0.0.into(), "inertia.value[1]", &["positive"]);
    refused(
        |v| v["inertia"]["products"] = serde_json::json!([0.5, 0.0, 0.0]),
        "inertia.products",
        &["positive definite"],
    );
    refused(
        |v| v["rotors"]["thrust_to_weight"]["value"] = 0.9.into(),
        "rotors.speed_max.value",
        &["cannot hover"],
    );
    refused(
        |v| v["rotors"]["arm_angle"]["value"] = 90.0.into(),
        "rotors.arm_angle.value",
        &["(0, π/2)"],
    );
    refused(
        |v| {
            v["rotors"]["positions"] =
                serde_json::json!({"value": [[1, 1], [-1, -1], [1, -1], [-1, 1]], "source": "x"})
        },
        "rotors.positions",
        &["not both"],
    );
    refused(
        |v| v["rotors"]["motor_time_constant"]["value"] = (-0.01).into(),
        "rotors.motor_time_constant.value",
        &["≥ 0"],
    );
}

#[test]
fn positions_must_form_a_symmetric_x() {
    let iris = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut v: serde_json::Value =
            serde_json::from_str(family_airframe_json(Airframe::Iris)).unwrap();
        edit(&mut v);
        AirframeSpec::from_json(&v.to_string())
    };
    // The published, unequal arms are refused with the rotor's path.
    let e = iris(&|v| v["rotors"]["positions"]["value"][1] = serde_json::json!([-0.13, -0.20]))
        .unwrap_err();
    assert_eq!(e.path, "rotors.positions.value[1]", "{e}");
    assert!(e.message.contains("symmetric X"), "{e}");
    let e = iris(&|v| v["rotors"]["positions"]["value"][2] = serde_json::json!([0.13, 0.0]))
        .unwrap_err();
    assert_eq!(e.path, "rotors.positions.value[2]", "{e}");
    // Listed in another order, with the spins alongside: the same plant.
    let a = iris(&|_| ()).unwrap().plant_params().unwrap();
    let b = iris(&|v| {
        v["rotors"]["positions"]["value"] =
            serde_json::json!([[-0.13, 0.21], [0.13, -0.21], [-0.13, -0.21], [0.13, 0.21]]);
        v["rotors"]["spin"]["value"] = serde_json::json!(["cw", "cw", "ccw", "ccw"]);
    })
    .unwrap()
    .plant_params()
    .unwrap();
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn a_scenario_names_an_airframe_file() {
    let dir = std::env::temp_dir().join(format!("ftc-airframe-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("iris.json"), family_airframe_json(Airframe::Iris)).unwrap();
    let scenario = dir.join("s.json");
    std::fs::write(
        &scenario,
        r#"{"name": "mine", "airframe": "iris.json", "plant": {"com_offset": [0.01, 0, 0]},
            "controller": {"type": "pid", "params": {"rate_p": [30, 30, 30]}}}"#,
    )
    .unwrap();
    let s = ftc_core::scenario::load(scenario.to_str().unwrap()).unwrap().remove(0);
    let want = Airframe::Iris.plant_params();
    assert_eq!(bits(&s.plant), bits(&PlantParams { com_offset: [0.01, 0.0, 0.0], ..want }));
    let ControllerParams::Pid { params } = s.controller else { panic!("pid") };
    assert_eq!(params.inertia, Airframe::Iris.inertia());
    assert_eq!(params.moment_limit, want.moment_limit);
    assert_eq!(params.rate_p, [30.0; 3]);
    // The round trip keeps the resolved plant, without the file.
    assert_eq!(Scenario::from_json(&s.to_json(), "mem").unwrap(), s);
    // The FTC gets what describes the vehicle: its limits, J*, the motors' time constant and
    // the rotors' shared limit, with the law the user picks.
    std::fs::write(
        &scenario,
        r#"{"name": "h", "airframe": "iris.json",
            "controller": {"type": "ftc", "params": {"law": "hardened"}}}"#,
    )
    .unwrap();
    let s = ftc_core::scenario::load(scenario.to_str().unwrap()).unwrap().remove(0);
    let ControllerParams::Ftc { params } = s.controller else { panic!("ftc") };
    assert_eq!(params.law, ftc_core::Law::Hardened);
    assert_eq!(params.moment_limit, want.moment_limit);
    assert_eq!(params.nominal_inertia, want.inertia);
    assert_eq!(params.actuator_time_constant, want.rotors.time_constant);
    assert!(params.hardened.allocation_limit, "the rotors' limit, as the family presets fly it");
    std::fs::write(&scenario, r#"{"name": "x", "airframe": "missing.json"}"#).unwrap();
    let e = ftc_core::scenario::load(scenario.to_str().unwrap()).unwrap_err().to_string();
    assert!(e.contains("field `airframe`") && e.contains("missing.json"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn ssv_names_the_fmu_variables() {
    let f = AirframeSpec::from_json(family_airframe_json(Airframe::Lee)).unwrap();
    let ssv = f.ssv().unwrap();
    let a = f.moment_authority().unwrap();
    assert!(ssv.contains(r#"<ssv:Parameter name="QuadrotorPlant.mass"><ssv:Real value="4.34"/>"#));
    assert!(ssv.contains(
        r#"<ssv:Parameter name="QuadrotorPlant.rotor_level"><ssv:Boolean value="true"/>"#
    ));
    for fmu in ["QuadrotorPlant", "FtcController", "PidController"] {
        let line =
            format!(r#"<ssv:Parameter name="{fmu}.moment_limit_z"><ssv:Real value="{:?}"/>"#, a[2]);
        assert!(ssv.contains(&line), "{fmu}: {ssv}");
    }
    assert!(ssv.contains(r#"name="SmcNdoController.inertia_yy"><ssv:Real value="0.0845"/>"#));
    assert!(ssv.contains(r#"name="FtcController.nominal_inertia_x"><ssv:Real value="0.082"/>"#));
    let tau_m = r#"name="FtcController.actuator_time_constant"><ssv:Real value="0.05"/>"#;
    assert!(ssv.contains(tau_m), "{ssv}");
    assert!(ssv.contains(r#"name="QuadrotorPlant.motor_time_constant"><ssv:Real value="0.05"/>"#));
}

/// `airframe_presets` is the family recipe for any file: on a family file it gives that
/// airframe's presets (the rotor faults aside, drawn from the name instead of the airframe's
/// seed), and on an edited file the edited plant.
#[test]
fn airframe_presets_of_a_file_follow_the_family_recipe() {
    use ftc_core::scenario::airframe_presets;
    for a in Airframe::ALL {
        let f = AirframeSpec::from_json(family_airframe_json(a)).unwrap();
        let got = airframe_presets(&f).unwrap();
        assert_eq!(got.len(), FAMILY_SCENARIOS.len());
        for (s, p) in FAMILY_SCENARIOS.iter().zip(&got) {
            let want = resolve_preset(&format!("family-{}-{s}", a.id())).unwrap().remove(0);
            assert_eq!(p.name, want.name);
            if s.starts_with("rotor") {
                let lost: Vec<_> =
                    p.plant.rotors.effectiveness.iter().filter(|e| **e < 1.0).collect();
                assert_eq!(lost.len(), 1, "{}", p.name);
                assert_eq!(p.controller, want.controller);
                continue;
            }
            assert_eq!(format!("{p:?}"), format!("{want:?}"), "{}", p.name);
        }
    }
    let text = family_airframe_json(Airframe::Iris).replace("\"iris\"", "\"my-quad\"");
    let text = text.replace("\"value\": 1.52", "\"value\": 1.7");
    let got = airframe_presets(&AirframeSpec::from_json(&text).unwrap()).unwrap();
    assert_eq!(got[0].name, "family-my-quad-nominal");
    assert_eq!(got[0].plant.mass, 1.7);
    let bad = text.replace("\"value\": 1.7", "\"value\": -1.7");
    let e = AirframeSpec::from_json(&bad).and_then(|f| airframe_presets(&f)).unwrap_err();
    assert_eq!(e.path, "mass.value", "{e}");
}
