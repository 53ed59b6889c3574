//! The core's state serialization: every value of a controller or plant state visited in
//! one fixed order, by one function per state, for both saving and restoring.
//!
//! A shell supplies a [`Visitor`] (the FMUs: fmu-glue's little-endian writer and its
//! bounds-checked reader inside a versioned, checksummed, GUID-sealed envelope); the order
//! lives here only, so save and restore cannot disagree. Changing any visit order or adding
//! a value bumps [`LAYOUT_VERSION`].

use crate::ftc::{Ftc, FtcState};
use crate::input_stage::InputStageState;
use crate::pid::{Pid, PidState};
use crate::plant::{Plant, PlantOutput};
use crate::sensor::SensorState;
use crate::smc_ndo::{SmcNdo, SmcNdoState};
use crate::types::Vec3;

/// Version of the value order of every `visit` below.
/// 2: the plant's rotor speeds; the critic's delay length and step.
/// 3: the plant's allocated moment; the FTC's saturation feedback.
/// 4: the plant's sensors and measured signals; every law's input stage.
pub const LAYOUT_VERSION: u32 = 4;

/// Reads (save) or overwrites (restore) each value it is shown.
pub trait Visitor {
    type Error;
    fn f64(&mut self, v: &mut f64) -> Result<(), Self::Error>;
    fn u64(&mut self, v: &mut u64) -> Result<(), Self::Error>;
    fn u32(&mut self, v: &mut u32) -> Result<(), Self::Error>;
    fn bool(&mut self, v: &mut bool) -> Result<(), Self::Error>;

    fn f64s<'a>(&mut self, vs: impl IntoIterator<Item = &'a mut f64>) -> Result<(), Self::Error> {
        vs.into_iter().try_for_each(|v| self.f64(v))
    }
    fn bools(&mut self, vs: &mut [bool]) -> Result<(), Self::Error> {
        vs.iter_mut().try_for_each(|v| self.bool(v))
    }
}

/// A state whose values a [`Visitor`] walks in a fixed order.
pub trait Visit {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error>;
}

impl Visit for FtcState {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        v.f64s(self.critic_weights.iter_mut())?;
        v.f64s(self.actor_weights.iter_mut())?;
        v.f64s(self.kappa_hat.iter_mut())?;
        v.f64s(self.chi.iter_mut())?;
        v.f64(&mut self.h_hat)?;
        v.f64s(self.filtered_omega_c.iter_mut())?;
        v.f64s(self.interval_cost.iter_mut())?;
        for f in self.history_features.iter_mut() {
            v.f64s(f.iter_mut())?;
        }
        for r in self.history_reward.iter_mut() {
            v.f64s(r.iter_mut())?;
        }
        let mut head = self.head as u64;
        v.u64(&mut head)?;
        // `Ftc::set_state` reduces the head modulo the delay; saturate rather than wrap here.
        self.head = usize::try_from(head).unwrap_or(usize::MAX);
        v.u64(&mut self.samples)?;
        let mut delay = self.delay as u64;
        v.u64(&mut delay)?;
        self.delay = usize::try_from(delay).unwrap_or(usize::MAX);
        v.f64(&mut self.critic_dt)?;
        v.f64s(self.last_output.iter_mut())?;
        let st = &mut self.status;
        for a in [
            &mut st.nussbaum_state,
            &mut st.nussbaum_gain,
            &mut st.gamma_hat,
            &mut st.kappa_hat,
            &mut st.interval_cost,
            &mut st.td_error,
            &mut st.z2,
            &mut st.z3,
            &mut st.omega_c,
            &mut st.omega_c_dot,
            &mut st.penalty,
            &mut st.actor_output,
            &mut st.omega_a,
        ] {
            v.f64s(a.iter_mut())?;
        }
        v.f64(&mut st.bound_estimate)?;
        v.f64(&mut st.critic_interval)?;
        v.f64(&mut st.constraint_measure)?;
        v.f64(&mut st.psi)?;
        v.f64(&mut st.vartheta)?;
        v.bools(&mut st.violation)?;
        v.bool(&mut st.kinematics_guard)?;
        v.bool(&mut st.chi_clamped)?;
        v.u32(&mut st.rejected_updates)?;
        v.u32(&mut st.rejected_inputs)?;
        let m = &mut self.shaping;
        let o = &mut self.observer;
        for a in [&mut m.r, &mut m.v, &mut m.a, &mut o.z, &mut o.applied, &mut self.lead] {
            v.f64s(a.iter_mut())?;
        }
        v.bools(&mut self.allocator_short)?;
        v.bool(&mut self.allocated_given)?;
        v.bools(&mut self.status.reference_limited)?;
        self.stage.visit(v)
    }
}

impl Visit for SmcNdoState {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        v.f64s(self.observer_state.iter_mut())?;
        v.f64s(self.filtered_omega_r.iter_mut())?;
        v.bool(&mut self.started)?;
        v.f64s(self.last_output.iter_mut())?;
        v.f64s(self.status.disturbance_estimate.iter_mut())?;
        v.f64s(self.status.sliding_variable.iter_mut())?;
        v.f64s(self.status.z2.iter_mut())?;
        v.u32(&mut self.status.rejected_inputs)?;
        v.u32(&mut self.status.rejected_updates)?;
        self.stage.visit(v)
    }
}

impl Visit for PidState {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        v.f64s(self.integrator.iter_mut())?;
        v.f64s(self.acceleration.iter_mut())?;
        v.f64s(self.previous_rates.iter_mut())?;
        v.bool(&mut self.started)?;
        v.f64s(self.last_output.iter_mut())?;
        let st = &mut self.status;
        for a in
            [&mut st.rate_setpoint, &mut st.rate_error, &mut st.integrator, &mut st.acceleration]
        {
            v.f64s(a.iter_mut())?;
        }
        v.bools(&mut st.saturated)?;
        v.u32(&mut st.rejected_inputs)?;
        v.u32(&mut st.rejected_updates)?;
        self.stage.visit(v)
    }
}

/// The plant's dynamic state: clock, attitude, rates and the report of the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantState {
    pub time: f64,
    pub attitude: Vec3,
    pub rates: Vec3,
    /// Rotor speeds ϖᵢ (rad/s) of the rotor-level actuators (zero in the per-axis model).
    pub rotor_speed: [f64; 4],
    pub last: PlantOutput,
    pub sensor: SensorState,
}

impl Visit for PlantState {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        v.f64(&mut self.time)?;
        v.f64s(self.attitude.iter_mut())?;
        v.f64s(self.rates.iter_mut())?;
        v.f64s(self.rotor_speed.iter_mut())?;
        let o = &mut self.last;
        for x in [
            &mut o.attitude,
            &mut o.rates,
            &mut o.applied,
            &mut o.eccentric,
            &mut o.disturbance,
            &mut o.allocated,
        ] {
            v.f64s(x.iter_mut())?;
        }
        v.f64s(o.inertia.iter_mut())?;
        v.f64s(o.rotor_speed.iter_mut())?;
        v.f64s(o.rotor_thrust.iter_mut())?;
        v.bools(&mut o.rotor_clipped)?;
        v.f64(&mut o.thrust)?;
        v.bools(&mut o.saturated)?;
        v.bool(&mut o.kinematics_guard)?;
        v.f64s(o.measured_attitude.iter_mut())?;
        v.f64s(o.measured_rates.iter_mut())?;
        self.sensor.visit(v)
    }
}

impl Visit for SensorState {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        v.u64(&mut self.rng)?;
        v.f64s(self.bias.iter_mut())?;
        v.f64s(self.lagged.iter_mut())?;
        for row in self.line.iter_mut() {
            v.f64s(row.iter_mut())?;
        }
        v.u32(&mut self.head)?;
        v.u64(&mut self.samples)
    }
}

impl Visit for InputStageState {
    fn visit<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        for d in self.lowpass.iter_mut().chain(self.notch.iter_mut()) {
            v.f64s(d.iter_mut())?;
        }
        v.f64s(self.attitude.iter_mut())?;
        v.bool(&mut self.started)
    }
}

/// `save_state` and `load_state` of a controller from its `state()` / `set_state()` pair.
macro_rules! state_through_visitor {
    ($($law:ty),+) => {$(
        impl $law {
            /// Show every state value to `v` (save).
            pub fn save_state<V: Visitor>(&self, v: &mut V) -> Result<(), V::Error> {
                self.state().visit(v)
            }
            /// Overwrite the state with what `v` supplies (restore, after `new` with the same
            /// parameters). On error the controller is unchanged.
            pub fn load_state<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
                let mut s = self.state();
                s.visit(v)?;
                self.set_state(&s);
                Ok(())
            }
        }
    )+};
}

state_through_visitor!(Ftc, SmcNdo, Pid);

impl Plant {
    /// The dynamic state (everything `new` does not rebuild from the parameters).
    pub fn dynamic_state(&self) -> PlantState {
        let m = self.measurement();
        PlantState {
            time: self.time(),
            attitude: Vec3::from(m.attitude),
            rates: Vec3::from(m.rates),
            rotor_speed: self.rotor_speeds(),
            last: *self.output(),
            sensor: *self.sensor().state(),
        }
    }
    /// Show every state value to `v` (save).
    pub fn save_state<V: Visitor>(&self, v: &mut V) -> Result<(), V::Error> {
        self.dynamic_state().visit(v)
    }
    /// Overwrite the state with what `v` supplies; on error the plant is unchanged.
    pub fn load_state<V: Visitor>(&mut self, v: &mut V) -> Result<(), V::Error> {
        let mut s = self.dynamic_state();
        s.visit(v)?;
        self.set_state(s.time, s.attitude, s.rates);
        self.set_rotor_speeds(s.rotor_speed);
        self.set_last_output(s.last);
        self.set_sensor_state(&s.sensor);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
