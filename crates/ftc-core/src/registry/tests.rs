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
