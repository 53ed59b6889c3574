#![allow(clippy::unwrap_used, clippy::panic)]

use super::*;
use crate::{FtcParams, Measurement, PidParams, PlantParams, Reference, SmcNdoParams};

/// Values as bit patterns, in visit order.
struct Save(Vec<u64>);
/// Replays a [`Save`]; fails when it runs out.
struct Load<'a>(&'a [u64]);

impl Visitor for Save {
    type Error = ();
    fn f64(&mut self, v: &mut f64) -> Result<(), ()> {
        self.0.push(v.to_bits());
        Ok(())
    }
    fn u64(&mut self, v: &mut u64) -> Result<(), ()> {
        self.0.push(*v);
        Ok(())
    }
    fn u32(&mut self, v: &mut u32) -> Result<(), ()> {
        self.0.push(*v as u64);
        Ok(())
    }
    fn bool(&mut self, v: &mut bool) -> Result<(), ()> {
        self.0.push(*v as u64);
        Ok(())
    }
}

impl Load<'_> {
    fn next(&mut self) -> Result<u64, ()> {
        let (x, rest) = self.0.split_first().ok_or(())?;
        self.0 = rest;
        Ok(*x)
    }
}

impl Visitor for Load<'_> {
    type Error = ();
    fn f64(&mut self, v: &mut f64) -> Result<(), ()> {
        *v = f64::from_bits(self.next()?);
        Ok(())
    }
    fn u64(&mut self, v: &mut u64) -> Result<(), ()> {
        *v = self.next()?;
        Ok(())
    }
    fn u32(&mut self, v: &mut u32) -> Result<(), ()> {
        *v = self.next()? as u32;
        Ok(())
    }
    fn bool(&mut self, v: &mut bool) -> Result<(), ()> {
        *v = self.next()? != 0;
        Ok(())
    }
}

fn meas(k: usize) -> Measurement {
    let t = k as f64 * 1e-3;
    Measurement { attitude: [0.2 * (3.0 * t).sin(), -0.1, 0.05], rates: [0.3, (t).cos(), -0.2] }
}

#[test]
fn ftc_restored_state_continues_bit_identically() {
    let p = FtcParams { critic_rate: 50.0, ..FtcParams::default() };
    let mut a = Ftc::new(p).unwrap();
    let r = Reference::default();
    for k in 0..250 {
        a.update(&meas(k), &r, 1e-3).unwrap();
    }
    let mut saved = Save(Vec::new());
    a.save_state(&mut saved).unwrap();
    // 21 + 21 + 4·3 + 1 weights/vectors, 1024·(7 + 3) history, head, samples, delay, critic
    // step, 3 outputs, 13·3 + 5 status reals, 5 flags, 2 counters, the hardened law's
    // reference model (3·3), disturbance observer (2·3), motor lead (3) and the saturation
    // feedback's 3 cuts; whether an allocated moment was given, the 3 governor flags and the
    // input stage (2·3 low-pass, 2·3 notch, 3 attitude, started).
    assert_eq!(
        saved.0.len(),
        21 + 21 + 12 + 1 + 10240 + 4 + 3 + 39 + 5 + 5 + 2 + 9 + 6 + 3 + 3 + 1 + 3 + 16
    );
    let mut b = Ftc::new(p).unwrap();
    b.load_state(&mut Load(&saved.0)).unwrap();
    assert_eq!(a.status(), b.status());
    for k in 250..900 {
        let ya = a.update(&meas(k), &r, 1e-3).unwrap();
        let yb = b.update(&meas(k), &r, 1e-3).unwrap();
        assert_eq!(ya.to_array().map(f64::to_bits), yb.to_array().map(f64::to_bits), "k = {k}");
    }
    assert_eq!(a.state(), b.state());
}

#[test]
fn truncated_state_is_refused_and_leaves_the_controller_unchanged() {
    let mut a = Ftc::new(FtcParams::default()).unwrap();
    for k in 0..50 {
        a.update(&meas(k), &Reference::default(), 1e-3).unwrap();
    }
    let mut saved = Save(Vec::new());
    a.save_state(&mut saved).unwrap();
    let mut b = Ftc::new(FtcParams::default()).unwrap();
    let fresh = b.state();
    assert!(b.load_state(&mut Load(&saved.0[..saved.0.len() - 1])).is_err());
    assert_eq!(b.state(), fresh);
}

#[test]
fn smc_ndo_restored_state_continues_bit_identically() {
    let mut a = SmcNdo::new(SmcNdoParams::default()).unwrap();
    let r = Reference::default();
    for k in 0..100 {
        a.update(&meas(k), &r, 1e-3).unwrap();
    }
    let mut saved = Save(Vec::new());
    a.save_state(&mut saved).unwrap();
    // ... and the input stage's 16 values.
    assert_eq!(saved.0.len(), 3 + 3 + 1 + 3 + 9 + 2 + 16);
    let mut b = SmcNdo::new(SmcNdoParams::default()).unwrap();
    b.load_state(&mut Load(&saved.0)).unwrap();
    for k in 100..400 {
        let ya = a.update(&meas(k), &r, 1e-3).unwrap().to_array().map(f64::to_bits);
        assert_eq!(ya, b.update(&meas(k), &r, 1e-3).unwrap().to_array().map(f64::to_bits));
    }
}

#[test]
fn pid_restored_state_continues_bit_identically() {
    let mut a = Pid::new(PidParams::default()).unwrap();
    let r = Reference { attitude: [0.1, -0.05, 0.02], rate: [0.0; 3] };
    for k in 0..100 {
        a.update(&meas(k), &r, 1e-3).unwrap();
    }
    let mut saved = Save(Vec::new());
    a.save_state(&mut saved).unwrap();
    // ι, α̂, ω_prev, started, last output, 4 status vectors, 3 flags, 2 counters, the input
    // stage's 16 values.
    assert_eq!(saved.0.len(), 3 + 3 + 3 + 1 + 3 + 12 + 3 + 2 + 16);
    let mut b = Pid::new(PidParams::default()).unwrap();
    b.load_state(&mut Load(&saved.0)).unwrap();
    assert_eq!(a.state(), b.state());
    for k in 100..400 {
        let ya = a.update(&meas(k), &r, 1e-3).unwrap().to_array().map(f64::to_bits);
        assert_eq!(ya, b.update(&meas(k), &r, 1e-3).unwrap().to_array().map(f64::to_bits));
    }
}

#[test]
fn plant_restored_state_continues_bit_identically() {
    let p = PlantParams::default();
    let mut a = Plant::new(p).unwrap();
    let u = Vec3::new(0.5, -0.3, 0.1);
    for _ in 0..6000 {
        a.step(1e-3, &u).unwrap();
    }
    let mut saved = Save(Vec::new());
    a.save_state(&mut saved).unwrap();
    // clock, γ and ω, rotor speeds, 6 report vectors, J, reported rotor speeds and thrusts,
    // 3 + 1 saturation flags, 4 clipping flags, thrust, measured γ and ω; the sensor's seed
    // state, bias, lagged estimate, 33-sample delay line of 6, head and sample count.
    assert_eq!(saved.0.len(), 1 + 6 + 4 + 18 + 9 + 4 + 4 + 4 + 4 + 1 + 6 + 1 + 3 + 3 + 198 + 2);
    let mut b = Plant::new(p).unwrap();
    b.load_state(&mut Load(&saved.0)).unwrap();
    assert_eq!(a.output(), b.output());
    for _ in 0..5000 {
        let oa = a.step(1e-3, &u).unwrap().attitude.map(f64::to_bits);
        assert_eq!(oa, b.step(1e-3, &u).unwrap().attitude.map(f64::to_bits));
    }
}
