//! Scenario tests: presets validate and round-trip, files and airframes load, errors name
//! their JSON path.

#![allow(clippy::unwrap_used, clippy::panic)]
use super::*;

#[test]
fn presets_validate_and_round_trip() {
    for s in presets() {
        s.validate().unwrap();
        let back = Scenario::from_json(&s.to_json(), "mem").unwrap();
        assert_eq!(back, s);
    }
    assert_eq!(resolve_preset("paper-case1").unwrap().len(), 4);
    assert_eq!(resolve_preset("paper-case2").unwrap().len(), 3);
}

#[test]
fn unknown_field_is_named_with_its_path() {
    let e = Scenario::from_json(r#"{"name":"x","plant":{"mass":1.0,"masss":2.0}}"#, "bad.json")
        .unwrap_err();
    let m = e.to_string();
    assert!(m.contains("bad.json") && m.contains("plant") && m.contains("masss"), "{m}");
}

#[test]
fn out_of_range_value_is_named() {
    let e = Scenario::from_json(
        r#"{"name":"x","controller":{"type":"ftc","params":{"discount":1.5}}}"#,
        "f.json",
    )
    .unwrap_err();
    let m = e.to_string();
    assert!(m.contains("discount") && m.contains("1.5") && m.contains("(0, 1)"), "{m}");
}

#[test]
fn out_of_range_error_names_the_json_path_and_the_registry_range() {
    let e = Scenario::from_json(
        r#"{"name":"x","plant":{"disturbance":{"amplitude":[1,-2,1]}}}"#,
        "d.json",
    )
    .unwrap_err();
    let want =
        crate::registry::find(&crate::registry::PLANT, "disturbance.amplitude").unwrap().spec.range;
    let m = e.to_string();
    assert!(m.starts_with("d.json: field `plant.disturbance.amplitude[1]`: "), "{m}");
    assert!(m.contains(&format!("= -2 is not allowed: allowed range {want}")), "{m}");
    let e = Scenario::from_json(
        r#"{"name":"x","controller":{"type":"smc_ndo","params":{"surface_slope":[1,1,0]}}}"#,
        "s.json",
    )
    .unwrap_err();
    assert!(e.to_string().contains("field `controller.params.surface_slope[2]`"), "{e}");
    let e = Scenario::from_json(r#"{"name":"x","transient":-1}"#, "t.json").unwrap_err();
    assert!(e.to_string().contains("field `transient`"), "{e}");
}

#[test]
fn sample_time_different_from_step_is_refused_naming_both() {
    let text = r#"{"name":"x","step":0.002,"controller":{"type":"ftc","params":{}}}"#;
    let m = Scenario::from_json(text, "st.json").unwrap_err().to_string();
    assert!(m.contains("sample_time") && m.contains("`step`") && m.contains("0.002"), "{m}");
    let text = r#"{"name":"x","step":0.002,"controller":{"type":"ftc",
        "params":{"sample_time":0.002}}}"#;
    assert!(Scenario::from_json(text, "st.json").is_ok());
    // The baseline has no sample time of its own.
    let text = r#"{"name":"x","step":0.002,"controller":{"type":"smc_ndo"}}"#;
    assert!(Scenario::from_json(text, "st.json").is_ok());
}

#[test]
fn ablation_switches_parse_from_json() {
    let text = r#"{"name":"x","controller":{"type":"ftc","params":{"ablation":
        {"no_actor":true,"fixed_gain":2.5}}}}"#;
    let s = Scenario::from_json(text, "a.json").unwrap();
    let ControllerParams::Ftc { params } = s.controller else { panic!("not ftc") };
    assert!(params.ablation.no_actor && !params.ablation.no_gamma_in_actor);
    assert_eq!(params.ablation.fixed_gain, 2.5);
    let text = r#"{"name":"x","controller":{"type":"ftc","params":{"ablation":
        {"no_actorr":true}}}}"#;
    let m = Scenario::from_json(text, "a.json").unwrap_err().to_string();
    assert!(m.contains("no_actorr") && m.contains("no_gamma_in_actor"), "{m}");
}

#[test]
fn the_law_for_a_plant_is_the_presets_law() {
    let paper = PlantParams::default();
    assert_eq!(pid_for(&paper), PidParams::default());
    assert_eq!(hardened_for(&paper), FtcParams::hardened(paper.inertia, paper.moment_limit, 0.0));
    let iris = Airframe::Iris.plant_params();
    let h = hardened_for(&iris);
    assert_eq!(h.actuator_time_constant, iris.rotors.time_constant);
    assert!(h.actuator_time_constant > 0.0 && h.hardened.allocation_limit);
    assert_eq!((h.nominal_inertia, h.moment_limit), (iris.inertia, iris.moment_limit));
    let p = pid_for(&iris);
    assert_eq!((p.inertia, p.moment_limit), (iris.inertia, iris.moment_limit));
    assert_eq!(p.rate_p, PidParams::default().rate_p);
}

#[test]
fn pid_controller_parses_with_defaults_and_names_bad_fields() {
    let s = Scenario::from_json(r#"{"name":"p","controller":{"type":"pid"}}"#, "p.json").unwrap();
    assert_eq!(s.controller, ControllerParams::Pid { params: crate::PidParams::default() });
    assert_eq!(s.controller.name(), "pid");
    let text = r#"{"name":"p","controller":{"type":"pid","params":{"rate_p":[40,-1,40]}}}"#;
    let m = Scenario::from_json(text, "p.json").unwrap_err().to_string();
    assert!(m.contains("field `controller.params.rate_p[1]`") && m.contains("(0, 100000]"), "{m}");
    let text = r#"{"name":"p","controller":{"type":"pid","params":{"rate_pp":1}}}"#;
    let m = Scenario::from_json(text, "p.json").unwrap_err().to_string();
    assert!(m.contains("rate_pp") && m.contains("controller"), "{m}");
}

#[test]
fn minimal_file_gets_paper_defaults() {
    let s = Scenario::from_json(r#"{"name":"min"}"#, "m.json").unwrap();
    assert_eq!(s.plant, PlantParams::default());
    assert_eq!(s.duration, 30.0);
}
