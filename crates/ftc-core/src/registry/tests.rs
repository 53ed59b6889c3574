#![allow(clippy::unwrap_used, clippy::panic)]

use super::*;
use crate::{FtcParams, PidParams, PlantParams, SmcNdoParams};

fn every_table_is_consistent<P: Default>(table: &[Param<P>]) {
    let d = P::default();
    for (k, e) in table.iter().enumerate() {
        let s = &e.spec;
        assert_eq!(s.elements.len(), s.flat.len(), "{}", s.name);
        assert!(!s.elements.is_empty(), "{}", s.name);
        assert!(!s.description.is_empty(), "{}", s.name);
        assert!(table[..k].iter().all(|o| o.spec.name != s.name), "duplicate {}", s.name);
        // The default value lies inside the range, and the first element outside it is
        // refused with that element's name.
        e.check(&d).unwrap();
        if let Access::Real { set, .. } = e.access {
            for (i, name) in s.elements.iter().enumerate() {
                let mut p = P::default();
                set(&mut p, i, f64::NAN);
                let err = e.check(&p).unwrap_err();
                assert_eq!((err.name, err.allowed), (*name, s.range));
            }
        }
        if let Some(t) = s.tuning {
            assert!(s.range.contains(t.min.max(1e-300)) && s.range.contains(t.max), "{}", s.name);
        }
    }
}

#[test]
fn tables_are_consistent_and_defaults_valid() {
    every_table_is_consistent(&FTC);
    every_table_is_consistent(&PLANT);
    every_table_is_consistent(&SMC_NDO);
    every_table_is_consistent(&PID);
}

#[test]
fn element_names_are_generated_per_axis() {
    let (e, i) = find_element(&FTC, "kb[1]").unwrap();
    assert_eq!((e.spec.name, i, e.spec.flat[i]), ("kb", 1, "kb_y"));
    let (e, i) = find_element(&PLANT, "disturbance.phase[2]").unwrap();
    assert_eq!((e.spec.flat[i], e.spec.unit), ("disturbance_phase_z", "rad"));
    let e = find(&FTC, "critic_rbf.widths").unwrap();
    assert_eq!(
        (e.spec.elements[6], e.spec.flat[6]),
        ("critic_rbf.widths[6]", "critic_rbf_width_7")
    );
    assert_eq!(find(&PLANT, "initial_attitude").unwrap().spec.flat[0], "initial_roll");
}

#[test]
fn accessors_read_and_write_the_named_field() {
    let mut p = FtcParams::default();
    let (e, i) = find_element(&FTC, "c_kappa[2]").unwrap();
    let Access::Real { get, set } = e.access else { panic!("c_kappa is real") };
    set(&mut p, i, 0.5);
    assert_eq!((p.c_kappa, get(&p, i)), ([0.23, 0.23, 0.5], 0.5));
    let mut q = PlantParams::default();
    let Access::Count { set, .. } = find(&PLANT, "substeps").unwrap().access else {
        panic!("substeps is a count")
    };
    set(&mut q, 0);
    assert_eq!(q.validate().unwrap_err().name, "substeps");
    let mut s = SmcNdoParams::default();
    let Access::Real { set, .. } = find(&SMC_NDO, "observer_gain").unwrap().access else {
        panic!("observer_gain is real")
    };
    set(&mut s, 0, -1.0);
    let m = s.validate().unwrap_err().to_string();
    assert!(m.contains("`observer_gain` = -1") && m.contains("[0, 100000]"), "{m}");
}

#[test]
fn choices_map_both_ways() {
    let mut p = FtcParams::default();
    let Access::Choice { ty, get, set } = find(&FTC, "penalty").unwrap().access else {
        panic!("penalty is a choice")
    };
    assert_eq!(ty.items[get(&p)].0, "as_printed");
    set(&mut p, 1);
    assert_eq!(p.penalty, crate::PenaltyMode::Signed);
    assert!(ty.contains(2) && !ty.contains(3) && !ty.contains(0));
}

#[test]
fn chi_initial_is_checked_against_chi_max() {
    // Inside the registry's static ±30 but outside ±χ_max = 4.
    let p = FtcParams { chi_max: 4.0, chi_initial: [0.0, 5.0, 0.0], ..FtcParams::default() };
    let e = p.validate().unwrap_err();
    assert_eq!((e.name, e.allowed), ("chi_initial[1]", Range::closed(-4.0, 4.0)));
    let ok = FtcParams { chi_max: 20.0, chi_initial: [10.0; 3], ..FtcParams::default() };
    ok.validate().unwrap();
}

#[test]
fn disturbance_validate_walks_its_plant_entries() {
    let d = crate::disturbance::Disturbance { scale: 101.0, ..Default::default() };
    let e = d.validate().unwrap_err();
    assert_eq!((e.name, e.allowed), ("disturbance.scale", Range::closed(0.0, 100.0)));
}

#[test]
fn pid_entries_name_their_fields() {
    let mut p = PidParams::default();
    let (e, i) = find_element(&PID, "rate_p[1]").unwrap();
    let Access::Real { get, set } = e.access else { panic!("rate_p is real") };
    set(&mut p, i, 55.0);
    assert_eq!((p.rate_p, get(&p, i), e.spec.flat[i]), ([40.0, 55.0, 40.0], 55.0, "rate_p_y"));
    let (e, i) = find_element(&PID, "inertia_products[2]").unwrap();
    assert_eq!(e.spec.flat[i], "inertia_yz");
    let err = PidParams { derivative_cutoff: 0.0, ..p }.validate().unwrap_err();
    assert_eq!((err.name, err.allowed), ("derivative_cutoff", Range::left_open(0.0, 1e5)));
}

/// A citation names a section, an equation or a lemma: `Section 6`, `Eq. (43)`,
/// `Eqs. (5)-(6)`, `Lemma 1`, the number right after the word.
fn cites_the_paper(cite: &str) -> bool {
    let number_after = |word: &str| {
        cite.match_indices(word).any(|(at, _)| {
            let rest = cite[at + word.len()..].trim_start_matches('(');
            rest.starts_with(|c: char| c.is_ascii_digit())
        })
    };
    ["Section ", "Eq. ", "Eqs. ", "Lemma "].iter().any(|w| number_after(w))
}

fn origins() -> Vec<(&'static str, Origin)> {
    let mut v: Vec<(&str, Origin)> = Vec::new();
    v.extend(FTC.iter().map(|e| (e.spec.name, e.spec.origin)));
    v.extend(SMC_NDO.iter().map(|e| (e.spec.name, e.spec.origin)));
    v.extend(PID.iter().map(|e| (e.spec.name, e.spec.origin)));
    v.extend(PLANT.iter().map(|e| (e.spec.name, e.spec.origin)));
    v.extend(SCENARIO.iter().map(|e| (e.spec.name, e.spec.origin)));
    v.extend(signal::ALL.iter().map(|s| (s.name, s.origin)));
    v.push((SMC_SAMPLE_TIME.name, SMC_SAMPLE_TIME.origin));
    for i in ports::INTERFACES {
        v.extend(i.ports.iter().map(|p| (p.name, p.origin)));
    }
    v
}

#[test]
fn every_paper_entry_cites_a_section_or_equation_and_every_ours_says_why() {
    assert!(cites_the_paper("Eq. (43): k_a reused") && cites_the_paper("Section 6 (Λc)"));
    assert!(!cites_the_paper("Section six") && !cites_the_paper("eq. 6") && !cites_the_paper(""));
    let all = origins();
    assert!(all.len() > 100, "{}", all.len());
    for (name, o) in all {
        match o.source {
            Source::Paper => {
                assert!(cites_the_paper(o.cite), "{name}: `{}` cites no section", o.cite)
            }
            Source::Ours => assert!(!o.cite.trim().is_empty(), "{name}: ours without a reason"),
        }
    }
}

#[test]
fn mass_is_ours() {
    // The paper uses m in eq. (6) and gives no value (Section 6 lists none).
    assert_eq!(find(&PLANT, "mass").unwrap().spec.origin.source, Source::Ours);
}

#[test]
fn ports_are_unique_and_the_controllers_share_their_inputs() {
    for i in ports::INTERFACES {
        let names: Vec<&str> = i.ports.iter().flat_map(|p| p.elements.iter().copied()).collect();
        for (k, n) in names.iter().enumerate() {
            assert!(!names[..k].contains(n), "{}: {n} twice", i.model);
        }
        for p in i.ports {
            assert!(!p.elements.is_empty() && !p.description.is_empty(), "{}", p.name);
            assert!(p.kind == ports::Kind::Real || p.unit.is_empty(), "{}", p.name);
        }
    }
    for i in [&ports::FTC, &ports::SMC_NDO, &ports::PID] {
        let inputs: Vec<&str> = i.inputs().flat_map(|p| p.elements.iter().copied()).collect();
        assert_eq!(inputs[..12], ports::CONTROLLER_INPUTS, "{}", i.model);
        // The FTC alone has the saturation feedback, after the shared inputs.
        let rest: &[&str] = if i.model == "FtcController" { &ports::ALLOCATED } else { &[] };
        assert_eq!(inputs[12..], *rest, "{}", i.model);
        assert!(i.outputs().all(|p| p.diagnostic != (p.name == "moment")), "{}", i.model);
    }
    let j = ports::interface("QuadrotorPlant").unwrap().port("inertia").unwrap();
    assert_eq!(j.describe(4), "Effective inertia (J* + ΔJ)[1,3] in force, eqs. (3), (5)-(6)");
}
