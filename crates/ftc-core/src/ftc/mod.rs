//! The adaptive fault-tolerant controller of Section 4, eqs. (17)–(43).
//!
//! Outer loop: backstepping on the Euler kinematics with the critic's state-constraint
//! penalty (28). Inner loop: the rate law (41) with the adaptive bound ĥ, the tanh robust
//! term, the actor network (42)–(43) and one Nussbaum gain per axis (15).
//!
//! [`Ftc::update`] runs one private step per equation group, in this order: coordinates,
//! critic (18)–(25) in [`critic`], virtual control (28) and the command filter in
//! [`outer`], the rate law (34)–(41) and the adaptive laws (41), (43) in [`rate`], then
//! the commit of every new state that is finite.

mod critic;
mod observer;
mod outer;
mod params;
mod rate;
mod shaping;
mod state;
mod status;
#[cfg(test)]
mod tests;

pub use critic::{constraint_boundary, full_interval_cost};
pub use observer::{observer_bandwidth, observer_bandwidths, DisturbanceObserver};
pub use params::{
    FtcAblation, FtcParams, HardenedRepairs, Law, PenaltyMode, ALLOCATION_TOLERANCE,
    DEFAULT_GYRO_NOISE, DEFAULT_NOISE_VARIATION, MOMENT_LIMIT_MAX, NOMINAL_GAIN_MAX,
};
pub use shaping::{shaping_bandwidths, wrap_angle, ReferenceModel};
pub use state::FtcState;
pub use status::FtcStatus;

use crate::error::{ParamError, UpdateError, UpdateResult};
use crate::input_stage::InputStage;
use crate::kinematics::euler_rate_matrices;
use crate::math::pow;
use crate::nussbaum::{clamp_chi, nussbaum};
use crate::rbf::RbfEval;
use crate::types::{
    check_update_inputs, Features, Mat3, Measurement, Moments, Reference, UpdateInputs, Vec3,
    Weights,
};

/// Capacity of the critic's delay line: T / dt may not exceed it.
pub const CRITIC_DELAY_CAPACITY: usize = 1024;

/// The controller. Fixed-size, no heap; construct once, `update` every sample.
#[derive(Debug, Clone)]
pub struct Ftc {
    /// The parameters as given (what [`Ftc::params`] returns).
    given: FtcParams,
    /// The values the law runs with, [`FtcParams::effective`].
    params: FtcParams,
    /// k_a per axis, [`FtcParams::rate_gains`].
    rate_gain: Vec3,
    /// L per axis of the disturbance observer, [`observer_bandwidths`] (a pure function of
    /// the parameters, so computed when they are set rather than at every update).
    observer_gain: Vec3,
    /// ω_r per axis of the reference model, [`shaping_bandwidths`].
    shaping_bandwidth: [f64; 3],
    critic: RbfEval,
    actor: RbfEval,
    /// Samples in one interval T: round(T / critic_dt), in [1, CRITIC_DELAY_CAPACITY].
    delay: usize,
    /// The step the delay line was built for: the last `dt` (initially `sample_time`).
    critic_dt: f64,
    cost_weights: [f64; CRITIC_DELAY_CAPACITY],
    cost_shift: f64,
    /// χ₀ and the χ interval [χ_lo, χ_hi] of the hardened law's lobe (unused by the paper's).
    chi_start: f64,
    chi_lo: f64,
    chi_hi: Vec3,
    /// Cache of the command filter's 1 − e^{−dt/τ_f} for the last (dt, τ_f): a pure function
    /// of its key, not state (the sample time rarely changes between updates).
    filter_gain_cache: (f64, f64, f64),
    // --- state ---
    critic_weights: Weights,
    actor_weights: Weights,
    kappa_hat: Vec3,
    chi: Vec3,
    h_hat: f64,
    filtered_omega_c: Vec3,
    interval_cost: Vec3,
    history_features: [Features; CRITIC_DELAY_CAPACITY],
    history_reward: [[f64; 3]; CRITIC_DELAY_CAPACITY],
    head: usize,
    samples: u64,
    last_output: Vec3,
    /// The hardened law's reference model (unused by the paper's).
    shaping: ReferenceModel,
    /// The hardened law's disturbance observer (unused by the paper's).
    observer: DisturbanceObserver,
    /// The low-pass of ω_a in the hardened law's motor lead (unused by the paper's).
    lead: Vec3,
    /// Per axis: the allocator's realised moment fell short of the last command
    /// ([`Ftc::set_allocated`]); read by anti-windup with `saturation_feedback`.
    allocator_short: [bool; 3],
    /// Whether [`Ftc::set_allocated`] was last given a moment (`Some`).
    allocated_given: bool,
    /// The flight stack's input stage the hardened law reads its sensors through (unused by
    /// the paper's).
    stage: InputStage,
    status: FtcStatus,
}

/// z₁ = γ/k_b, z₂ = γ − γc, γc and the Euler-rate matrices ℜ(γ), ℜ⁻¹(γ) of (2).
struct Coordinates {
    z1: Vec3,
    z2: Vec3,
    /// The reference the law tracks (shaped under the hardened law).
    gamma_c: Vec3,
    rm: Mat3,
    rm_inv: Mat3,
    guard: bool,
}

impl Ftc {
    pub fn new(params: FtcParams) -> Result<Self, ParamError> {
        params.validate()?;
        let given = params;
        let params = given.effective();
        let mut c = Ftc {
            given,
            params,
            rate_gain: Vec3::from(given.rate_gains()),
            observer_gain: observer_bandwidths(&params),
            shaping_bandwidth: shaping_bandwidths(&params),
            shaping: ReferenceModel::default(),
            observer: DisturbanceObserver::default(),
            lead: Vec3::zeros(),
            allocator_short: [false; 3],
            allocated_given: false,
            stage: InputStage::new(params.hardened.input_stage),
            critic: RbfEval::new(&params.critic_rbf),
            actor: RbfEval::new(&params.actor_rbf),
            delay: 1,
            critic_dt: params.sample_time,
            cost_weights: [0.0; CRITIC_DELAY_CAPACITY],
            cost_shift: 1.0,
            chi_start: 0.0,
            chi_lo: 0.0,
            chi_hi: Vec3::zeros(),
            filter_gain_cache: (f64::NAN, f64::NAN, f64::NAN),
            critic_weights: Weights::zeros(),
            actor_weights: Weights::zeros(),
            kappa_hat: Vec3::zeros(),
            chi: Vec3::zeros(),
            h_hat: 0.0,
            filtered_omega_c: Vec3::zeros(),
            interval_cost: Vec3::zeros(),
            history_features: [Features::zeros(); CRITIC_DELAY_CAPACITY],
            history_reward: [[0.0; 3]; CRITIC_DELAY_CAPACITY],
            head: 0,
            samples: 0,
            last_output: Vec3::zeros(),
            status: FtcStatus::default(),
        };
        c.build_delay(params.delay_samples().max(1));
        c.build_lobe();
        c.reset();
        Ok(c)
    }

    /// Back to the initial adaptive states (χ(0), ĥ(0), zero weights, empty history).
    pub fn reset(&mut self) {
        self.critic_weights = Weights::zeros();
        self.actor_weights = Weights::zeros();
        self.kappa_hat = Vec3::zeros();
        self.chi = if self.hardened().is_some_and(|h| h.nussbaum_start) {
            Vec3::repeat(self.chi_start)
        } else {
            Vec3::from(self.params.chi_initial)
        };
        self.h_hat = self.params.h_initial;
        self.filtered_omega_c = Vec3::zeros();
        self.interval_cost = Vec3::zeros();
        self.head = 0;
        self.samples = 0;
        self.last_output = Vec3::zeros();
        self.shaping = ReferenceModel::default();
        self.observer = DisturbanceObserver::default();
        self.lead = Vec3::zeros();
        self.allocator_short = [false; 3];
        self.allocated_given = false;
        self.stage.reset();
        self.status = FtcStatus {
            nussbaum_state: self.chi.into(),
            bound_estimate: self.h_hat,
            critic_interval: self.delay as f64 * self.critic_dt,
            ..FtcStatus::default()
        };
        for i in 0..3 {
            self.status.nussbaum_gain[i] = self.gain(i);
        }
    }

    /// The parameters as given (the law runs [`FtcParams::effective`] of them).
    #[allow(clippy::misnamed_getters)]
    pub fn params(&self) -> &FtcParams {
        &self.given
    }

    /// Replace the gains live (browser sliders). Adaptive states are kept; changing
    /// `interval`, the step or the critic layer restarts the critic history.
    pub fn set_params(&mut self, params: FtcParams) -> Result<(), ParamError> {
        params.validate()?;
        let given = params;
        let params = given.effective();
        let delay = critic::delay_for(params.interval, self.critic_dt);
        let restart_history = delay != self.delay
            || params.critic_rbf != self.params.critic_rbf
            || params.discount != self.params.discount;
        self.given = given;
        self.params = params;
        self.rate_gain = Vec3::from(given.rate_gains());
        self.observer_gain = observer_bandwidths(&params);
        self.shaping_bandwidth = shaping_bandwidths(&params);
        self.stage.set_params(params.hardened.input_stage);
        self.critic = RbfEval::new(&params.critic_rbf);
        self.actor = RbfEval::new(&params.actor_rbf);
        self.build_delay(delay);
        self.build_lobe();
        if restart_history {
            self.restart_history();
        }
        for i in 0..3 {
            self.chi[i] = clamp_chi(self.chi[i], params.chi_max);
        }
        Ok(())
    }

    pub fn status(&self) -> &FtcStatus {
        &self.status
    }

    /// Ŵc, critic weights, eq. (22).
    pub fn critic_weights(&self) -> &Weights {
        &self.critic_weights
    }
    /// Ŵa, actor weights, eq. (39).
    pub fn actor_weights(&self) -> &Weights {
        &self.actor_weights
    }

    /// The saturation feedback: the moment the vehicle's allocator realised from the last
    /// command this controller returned (N·m), before faults and motor lag (PX4's allocator
    /// reports it to its rate controller for anti-windup). Axis i counts as cut while
    /// sgn(τᵢ)(τᵢ − aᵢ) > [`ALLOCATION_TOLERANCE`]·uᵢ; held until the next call. Read by
    /// anti-windup only with `hardened.saturation_feedback`; `None` = not connected. A
    /// non-finite value is refused and the last feedback kept. With the feedback on, an
    /// update before any `Some` is refused ([`UpdateError::MissingInput`]).
    pub fn set_allocated(&mut self, allocated: Option<[f64; 3]>) -> Result<(), UpdateError> {
        let Some(a) = allocated else {
            self.allocator_short = [false; 3];
            self.allocated_given = false;
            return Ok(());
        };
        const NAMES: [&str; 3] = crate::registry::ports::ALLOCATED;
        if let Some(i) = (0..3).find(|&i| !a[i].is_finite()) {
            self.status.rejected_inputs = self.status.rejected_inputs.saturating_add(1);
            return Err(UpdateError::NonFiniteInput { field: NAMES[i], value: a[i] });
        }
        let tau = self.last_output;
        let lim = self.params.moment_limit;
        self.allocator_short = core::array::from_fn(|i| {
            let shortfall = if tau[i] > 0.0 {
                tau[i] - a[i]
            } else if tau[i] < 0.0 {
                a[i] - tau[i]
            } else {
                0.0
            };
            shortfall > ALLOCATION_TOLERANCE * lim[i]
        });
        self.allocated_given = true;
        Ok(())
    }

    /// Whether the last feedback ([`Ftc::set_allocated`]) found each axis cut.
    pub fn allocator_short(&self) -> [bool; 3] {
        self.allocator_short
    }

    /// One control update: measurement and reference at the sample instant, `dt` the time
    /// since the last update (s). Returns the commanded moments τ of (41). A non-finite input
    /// is refused and leaves the state untouched.
    pub fn update(&mut self, meas: &Measurement, reference: &Reference, dt: f64) -> UpdateResult {
        let UpdateInputs { gamma, omega, gamma_c, gamma_c_dot } =
            check_update_inputs(meas, reference, dt, &mut self.status.rejected_inputs)?;
        let (gamma, omega) = match self.hardened() {
            Some(h) => {
                if h.saturation_feedback && h.anti_windup && !self.allocated_given {
                    // Unconnected inputs read 0: every axis would count as cut and the
                    // adaptation would freeze without a word.
                    self.status.rejected_inputs = self.status.rejected_inputs.saturating_add(1);
                    return Err(UpdateError::MissingInput {
                        names: crate::registry::ports::ALLOCATED_LIST,
                        reason: "hardened_saturation_feedback = true but no allocated moment \
                                 was given",
                    });
                }
                self.stage.apply(&gamma, &omega, dt)?
            }
            None => (gamma, omega),
        };
        let sh = self.shape_reference(&gamma, &gamma_c, &gamma_c_dot, dt);
        let co = self.coordinates(&gamma, &sh.gamma_c);
        let cr = self.critic_step(&co, dt);
        let vc = self.virtual_control(&co, &sh.gamma_c_dot, &cr.penalty, dt);
        let rl = self.rate_law(&co, &omega, &vc, &sh.accel, dt);
        let ad = self.adaptive_laws(&rl, &cr.gamma_hat, dt);
        let out = self.commit(&co, &cr, &vc, &rl, &ad);
        if self.hardened().is_some_and(|h| h.disturbance_observer) {
            let mut next = self.observer;
            next.advance(&self.params, &self.observer_gain, &omega, &out, dt);
            if next.z.iter().chain(next.applied.iter()).all(|v| v.is_finite()) {
                self.observer = next;
            }
        }
        Ok(Moments::from_vec(&out))
    }

    /// z₁ = γ/k_b (constraint coordinates), z₂ = γ − γc (tracking error), ℜ and ℜ⁻¹.
    fn coordinates(&self, gamma: &Vec3, gamma_c: &Vec3) -> Coordinates {
        let z1 = gamma.component_div(&Vec3::from(self.params.kb));
        let mut z2 = gamma - gamma_c;
        if self.hardened().is_some_and(|h| h.reference_shaping) {
            // Yaw is an angle: the error is the short way round.
            z2[2] = wrap_angle(z2[2]);
        }
        let (rm, guard, rm_inv) = euler_rate_matrices(gamma);
        Coordinates { z1, z2, gamma_c: *gamma_c, rm, rm_inv, guard }
    }

    /// The repairs in force: `Some` only under the hardened law.
    fn hardened(&self) -> Option<&HardenedRepairs> {
        (self.params.law == Law::Hardened).then_some(&self.params.hardened)
    }

    /// χ₀ = N⁻¹(nominal gain) and χ_hi,i = N⁻¹(ceiling of axis i) on the rising part of the
    /// first lobe ([`FtcParams::gain_ceilings`]).
    fn build_lobe(&mut self) {
        let h = self.params.hardened;
        self.chi_start = crate::nussbaum::inverse_on_first_lobe(h.nominal_gain);
        let top = self.given.gain_ceilings();
        self.chi_hi = Vec3::from_fn(|i, _| crate::nussbaum::inverse_on_first_lobe(top[i]));
        self.chi_lo = if h.nussbaum_start { self.chi_start } else { 0.0 };
    }

    /// N(χᵢ) of (15), or the ablation's fixed gain.
    fn gain(&self, i: usize) -> f64 {
        let fixed = self.params.ablation.fixed_gain;
        if fixed > 0.0 {
            fixed
        } else {
            nussbaum(self.chi[i])
        }
    }

    /// Store every new state that is finite (keep the last good one otherwise), advance the
    /// delay line and fill the status. Returns the output τ.
    fn commit(
        &mut self,
        co: &Coordinates,
        cr: &critic::CriticStep,
        vc: &outer::VirtualControl,
        rl: &rate::RateLaw,
        ad: &rate::AdaptiveStep,
    ) -> Vec3 {
        let mut rejected = 0u32;
        commit_vec(&mut self.chi, ad.chi, &mut rejected);
        if ad.h.is_finite() {
            self.h_hat = ad.h.max(0.0);
        } else {
            rejected += 1;
        }
        commit_mat(&mut self.actor_weights, ad.actor, &mut rejected);
        commit_mat(&mut self.critic_weights, cr.critic, &mut rejected);
        commit_vec(&mut self.kappa_hat, cr.kappa, &mut rejected);
        commit_vec(&mut self.interval_cost, cr.cost, &mut rejected);
        commit_vec(&mut self.filtered_omega_c, vc.filtered, &mut rejected);
        commit_vec(&mut self.lead, rl.lead, &mut rejected);
        let out = if rl.tau.iter().all(|v| v.is_finite()) {
            rl.tau
        } else {
            rejected += 1;
            self.last_output
        };
        self.last_output = out;
        if self.params.constraint_enabled {
            self.advance_history();
        } else {
            self.samples += 1;
        }

        let st = &mut self.status;
        st.nussbaum_state = self.chi.into();
        st.nussbaum_gain = rl.n_gain.into();
        st.bound_estimate = self.h_hat;
        st.gamma_hat = cr.gamma_hat.into();
        st.kappa_hat = self.kappa_hat.into();
        st.interval_cost = self.interval_cost.into();
        st.critic_interval = self.delay as f64 * self.critic_dt;
        st.td_error = cr.td.into();
        st.violation = [cr.violation[0] > 0.0, cr.violation[1] > 0.0, cr.violation[2] > 0.0];
        st.constraint_measure = co.z1.dot(&co.z1);
        st.z2 = co.z2.into();
        st.z3 = rl.z3.into();
        st.omega_c = vc.omega_c.into();
        st.omega_c_dot = vc.omega_c_dot.into();
        st.penalty = cr.penalty.into();
        st.psi = rl.psi;
        st.vartheta = rl.vartheta;
        st.actor_output = rl.f_hat.into();
        st.omega_a = rl.omega_a.into();
        st.kinematics_guard = co.guard;
        st.chi_clamped = ad.chi_clamped;
        st.rejected_updates = st.rejected_updates.saturating_add(rejected);
        out
    }

    /// The full internal state, for FMU get/set/serialize. Order is documented in
    /// [`FtcState`].
    pub fn state(&self) -> FtcState {
        FtcState {
            critic_weights: self.critic_weights,
            actor_weights: self.actor_weights,
            kappa_hat: self.kappa_hat,
            chi: self.chi,
            h_hat: self.h_hat,
            filtered_omega_c: self.filtered_omega_c,
            interval_cost: self.interval_cost,
            history_features: self.history_features,
            history_reward: self.history_reward,
            head: self.head,
            samples: self.samples,
            delay: self.delay,
            critic_dt: self.critic_dt,
            last_output: self.last_output,
            shaping: self.shaping,
            observer: self.observer,
            lead: self.lead,
            allocator_short: self.allocator_short,
            allocated_given: self.allocated_given,
            stage: self.stage.state,
            status: self.status,
        }
    }

    /// Restore a state taken by [`Ftc::state`] from a controller with the same parameters.
    /// A delay outside [1, CRITIC_DELAY_CAPACITY] or a non-positive step keeps this
    /// controller's delay line.
    pub fn set_state(&mut self, s: &FtcState) {
        if (1..=CRITIC_DELAY_CAPACITY).contains(&s.delay)
            && s.critic_dt.is_finite()
            && s.critic_dt > 0.0
        {
            self.critic_dt = s.critic_dt;
            if s.delay != self.delay {
                self.build_delay(s.delay);
            }
        }
        self.critic_weights = s.critic_weights;
        self.actor_weights = s.actor_weights;
        self.kappa_hat = s.kappa_hat;
        self.chi = s.chi;
        self.h_hat = s.h_hat;
        self.filtered_omega_c = s.filtered_omega_c;
        self.interval_cost = s.interval_cost;
        self.history_features = s.history_features;
        self.history_reward = s.history_reward;
        self.head = s.head % self.delay;
        self.samples = s.samples;
        self.last_output = s.last_output;
        self.shaping = s.shaping;
        self.observer = s.observer;
        self.lead = s.lead;
        self.allocator_short = s.allocator_short;
        self.allocated_given = s.allocated_given;
        self.stage.state = s.stage;
        self.status = s.status;
    }

    /// The delay line for `n` samples per interval: wᵢ = λ^{1 − i/N}, the weight of the
    /// sample i steps old in c(t) of (19), and the one-sample shift λ^{−1/N}.
    fn build_delay(&mut self, n: usize) {
        let n = n.clamp(1, CRITIC_DELAY_CAPACITY);
        let discount = self.params.discount;
        for (i, w) in self.cost_weights.iter_mut().enumerate() {
            *w = if i < n { pow(discount, 1.0 - i as f64 / n as f64) } else { 0.0 };
        }
        self.cost_shift = pow(discount, -1.0 / n as f64);
        self.delay = n;
    }

    /// Forget the critic's history (it no longer spans one interval T).
    fn restart_history(&mut self) {
        self.samples = 0;
        self.head = 0;
        self.interval_cost = Vec3::zeros();
    }
}

fn commit_vec(dst: &mut Vec3, new: Vec3, rejected: &mut u32) {
    if new.iter().all(|v| v.is_finite()) {
        *dst = new;
    } else {
        *rejected += 1;
    }
}

fn commit_mat(dst: &mut Weights, new: Weights, rejected: &mut u32) {
    if new.iter().all(|v| v.is_finite()) {
        *dst = new;
    } else {
        *rejected += 1;
    }
}
