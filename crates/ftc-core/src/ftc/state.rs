//! A snapshot of every adaptive and filter state, for FMU get/set/serialise (the order of
//! its serialisation is the visitor of `crate::state`).

use super::status::FtcStatus;
use super::CRITIC_DELAY_CAPACITY;
use crate::types::{Features, Vec3, Weights};

/// Snapshot of every adaptive and filter state of [`super::Ftc`].
#[derive(Debug, Clone, PartialEq)]
pub struct FtcState {
    pub critic_weights: Weights,
    pub actor_weights: Weights,
    pub kappa_hat: Vec3,
    pub chi: Vec3,
    pub h_hat: f64,
    pub filtered_omega_c: Vec3,
    pub interval_cost: Vec3,
    pub history_features: [Features; CRITIC_DELAY_CAPACITY],
    pub history_reward: [[f64; 3]; CRITIC_DELAY_CAPACITY],
    pub head: usize,
    pub samples: u64,
    /// Samples in one interval T of the delay line.
    pub delay: usize,
    /// The step the delay line was built for (s).
    pub critic_dt: f64,
    pub last_output: Vec3,
    /// The hardened law's reference model.
    pub shaping: super::shaping::ReferenceModel,
    /// The hardened law's disturbance observer.
    pub observer: super::observer::DisturbanceObserver,
    /// The low-pass of the hardened law's motor lead.
    pub lead: Vec3,
    /// The saturation feedback's per-axis cut, [`super::Ftc::set_allocated`].
    pub allocator_short: [bool; 3],
    /// Whether the saturation feedback was given a moment.
    pub allocated_given: bool,
    /// The hardened law's input stage.
    pub stage: crate::input_stage::InputStageState,
    pub status: FtcStatus,
}
