//! One controller FMU over any [`AttitudeLaw`]: the registry's ports and parameters become
//! the variable table, a communication step is split into sample-time updates with the inputs
//! held, the state is the law's. A controller crate names its law, registry tables and
//! diagnostics ([`ControllerFmu`]) and exports `Controller<ItsShell>`.
//!
//! Timing: the inputs are sampled at the start of each `fmi2DoStep(t, h)` and the outputs
//! after the step are the moments computed from those samples (sample and hold); a step h is
//! split into n = max(1, ceil(h / sample_time)) updates of h/n ([`crate::substeps`]).

use crate::ports::{self, Value};
use crate::table::{params_from, Var};
use crate::{Model, ModelError, StateReader, StateWriter};
use ftc_core::registry::ports::{Interface, Port, ALLOCATED, CONTROLLER_INPUTS};
use ftc_core::registry::{Param, Spec};
use ftc_core::{AttitudeLaw, Measurement, Reference};

/// A law's dynamic state through the glue's state visitors (each law's own `save_state` and
/// `load_state`).
pub trait LawState {
    fn save_state(&self, w: &mut StateWriter) -> Result<(), std::convert::Infallible>;
    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String>;
}

macro_rules! law_state {
    ($($law:ty),+) => {$(
        impl LawState for $law {
            fn save_state(&self, w: &mut StateWriter) -> Result<(), std::convert::Infallible> {
                <$law>::save_state(self, w)
            }
            fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
                <$law>::load_state(self, r)
            }
        }
    )+};
}
law_state!(ftc_core::Ftc, ftc_core::SmcNdo, ftc_core::Pid);

/// The law's parameters.
pub type ParamsOf<C> = <<C as ControllerFmu>::Law as AttitudeLaw>::Params;
/// The law's status (its diagnostics).
pub type StatusOf<C> = <<C as ControllerFmu>::Law as AttitudeLaw>::Status;

/// What one controller FMU adds to the shared shell.
pub trait ControllerFmu: Sized + 'static {
    type Law: AttitudeLaw + LawState;
    /// `modelIdentifier` and `modelName`.
    const MODEL_NAME: &'static str;
    /// One line for modelDescription.xml.
    const DESCRIPTION: &'static str;
    /// The registry's ports of this FMU.
    const INTERFACE: &'static Interface;
    /// The registry's parameter table of the law.
    const PARAMS: &'static [Param<ParamsOf<Self>>];
    /// Pairs of entries of [`Self::PARAMS`] whose elements alternate in the FMU
    /// (`ftc_core::registry::FTC_INTERLEAVED`).
    const INTERLEAVED: &'static [(&'static str, &'static str)] = &[];
    /// The shell's sample-time parameter, for a law that has none of its own.
    const SHELL_SAMPLE_TIME: Option<&'static Spec> = None;
    /// The law's own sample time, if its parameters hold one.
    fn law_sample_time(_params: &ParamsOf<Self>) -> Option<f64> {
        None
    }
    /// Element `i` of the diagnostic port `port`.
    fn diagnostic(port: &str, i: usize) -> Option<Value<Controller<Self>>>;
    /// The parameters the initial value of element `i` of the output `port` depends on.
    fn depends(_port: &str, _i: usize) -> Vec<String> {
        Vec::new()
    }
    /// The HTML fragment of documentation/index.html.
    fn documentation() -> String;
}

/// A controller FMU: the law, its parameters, the held inputs and the last command.
pub struct Controller<C: ControllerFmu> {
    pub params: ParamsOf<C>,
    /// The shell's sample time (s), used when the law has none
    /// ([`ControllerFmu::SHELL_SAMPLE_TIME`]).
    pub sample_time: f64,
    /// roll, pitch, yaw, p, q, r
    pub meas: [f64; 6],
    /// roll_ref, pitch_ref, yaw_ref, roll_ref_rate, pitch_ref_rate, yaw_ref_rate
    pub reference: [f64; 6],
    /// Mx_allocated, My_allocated, Mz_allocated: the saturation feedback, if the interface
    /// has it ([`ftc_core::AttitudeLaw::set_allocated`]).
    pub allocated: [f64; 3],
    /// Whether the importer ever set one of them: until then the law gets no feedback, and
    /// one that needs it refuses the step naming these inputs.
    pub allocated_set: bool,
    /// Boxed: the FTC's critic history is large.
    pub ctrl: Box<C::Law>,
    pub out: [f64; 3],
}

/// Outputs added after the parameters and the saturation feedback were published, listed
/// after them so their value references stay.
const LATE_OUTPUTS: [&str; 1] = ["reference_limited"];

impl<C: ControllerFmu> Controller<C> {
    /// The update period in force.
    pub fn period(&self) -> f64 {
        C::law_sample_time(&self.params).unwrap_or(self.sample_time)
    }
    /// The law's diagnostics.
    pub fn status(&self) -> &StatusOf<C> {
        self.ctrl.status()
    }
    /// Input `k` of [`CONTROLLER_INPUTS`].
    fn input_slot(&mut self, k: usize) -> &mut f64 {
        if k < 6 {
            &mut self.meas[k]
        } else {
            &mut self.reference[k - 6]
        }
    }
}

/// A real diagnostic read from the law's status.
pub fn real<C: ControllerFmu>(
    f: impl Fn(&StatusOf<C>) -> f64 + Send + Sync + 'static,
) -> Option<Value<Controller<C>>> {
    Some(Value::Real(Box::new(move |m: &Controller<C>| f(m.status()))))
}

/// A boolean diagnostic read from the law's status.
pub fn boolean<C: ControllerFmu>(
    f: impl Fn(&StatusOf<C>) -> bool + Send + Sync + 'static,
) -> Option<Value<Controller<C>>> {
    Some(Value::Boolean(Box::new(move |m: &Controller<C>| f(m.status()))))
}

/// The cumulative count of refused state updates, saturated to the FMI Integer.
pub fn rejected_updates<C: ControllerFmu>() -> Option<Value<Controller<C>>> {
    Some(Value::Integer(Box::new(|m: &Controller<C>| {
        m.ctrl.rejections().0.min(i32::MAX as u32) as i32
    })))
}

/// `vars` with the elements of each pair's two entries alternating (a₁, b₁, a₂, b₂, …), the
/// entries found by the elements' core names (`critic_rbf.centres[0]`).
fn interleave<M>(vars: Vec<Var<M>>, pairs: &[(&str, &str)]) -> Vec<Var<M>> {
    let mut vars: Vec<Option<Var<M>>> = vars.into_iter().map(Some).collect();
    let of = |vars: &[Option<Var<M>>], entry: &str| -> Vec<usize> {
        let prefix = format!("{entry}[");
        let at = |v: &Option<Var<M>>| {
            v.as_ref().and_then(|v| v.core_name.as_deref()).is_some_and(|n| n.starts_with(&prefix))
        };
        (0..vars.len()).filter(|&k| at(&vars[k])).collect()
    };
    let mut order: Vec<usize> = (0..vars.len()).collect();
    for (a, b) in pairs {
        let (ia, ib) = (of(&vars, a), of(&vars, b));
        if let (Some(&first), true) = (ia.first(), ia.len() == ib.len()) {
            let alternating = ia.iter().zip(&ib).flat_map(|(x, y)| [*x, *y]);
            let rest = order.iter().copied().filter(|k| !ia.contains(k) && !ib.contains(k));
            let (before, after): (Vec<usize>, Vec<usize>) = rest.partition(|k| *k < first);
            order = before.into_iter().chain(alternating).chain(after).collect();
        }
    }
    order.into_iter().filter_map(|k| vars[k].take()).collect()
}

impl<C: ControllerFmu> Model for Controller<C>
where
    ParamsOf<C>: Default,
{
    const MODEL_NAME: &'static str = C::MODEL_NAME;
    const DESCRIPTION: &'static str = C::DESCRIPTION;
    const CLOCKED: bool = true;

    fn new() -> Result<Self, String> {
        let params = ParamsOf::<C>::default();
        let ctrl = Box::new(C::Law::new(params).map_err(|e| e.to_string())?);
        Ok(Controller {
            params,
            sample_time: 0.001,
            meas: [0.0; 6],
            reference: [0.0; 6],
            allocated: [0.0; 3],
            allocated_set: false,
            ctrl,
            out: [0.0; 3],
        })
    }

    fn variables() -> Vec<Var<Self>> {
        let mut v: Vec<Var<Self>> = Vec::new();
        let (measured, feedback): (Vec<&Port>, Vec<&Port>) = C::INTERFACE
            .inputs()
            .partition(|p| p.elements.iter().all(|e| CONTROLLER_INPUTS.contains(e)));
        for p in measured {
            for (i, name) in p.elements.iter().enumerate() {
                let Some(k) = CONTROLLER_INPUTS.iter().position(|n| n == name) else { continue };
                let get =
                    Box::new(move |m: &Self| if k < 6 { m.meas[k] } else { m.reference[k - 6] });
                let set = Box::new(move |m: &mut Self, x| *m.input_slot(k) = x);
                v.push(ports::input(p, i, (get, set)));
            }
        }
        let (late, early): (Vec<&Port>, Vec<&Port>) =
            C::INTERFACE.outputs().partition(|p| LATE_OUTPUTS.contains(&p.name));
        let outputs = |v: &mut Vec<Var<Self>>, list: &[&Port]| {
            for p in list {
                for i in 0..p.elements.len() {
                    let value = if p.name == "moment" {
                        Some(Value::Real(Box::new(move |m: &Self| m.out[i])))
                    } else {
                        C::diagnostic(p.name, i)
                    };
                    if let Some(value) = value {
                        v.push(ports::output(p, i, value, &C::depends(p.name, i)));
                    }
                }
            }
        };
        outputs(&mut v, &early);
        let params = params_from(C::PARAMS, |m: &Self| &m.params, |m: &mut Self| &mut m.params);
        v.extend(interleave(params, C::INTERLEAVED));
        if let Some(st) = C::SHELL_SAMPLE_TIME {
            let acc = (
                Box::new(|m: &Self| m.sample_time) as crate::table::Getter<Self, f64>,
                Box::new(|m: &mut Self, x| m.sample_time = x) as crate::table::Setter<Self, f64>,
            );
            v.push(
                Var::param(st.flat[0], st.unit, st.description, acc)
                    .range(Some(st.range), st.elements[0]),
            );
        }
        // The saturation feedback was added after the parameters: their value references stay.
        for p in feedback {
            for (i, name) in p.elements.iter().enumerate() {
                let Some(k) = ALLOCATED.iter().position(|n| n == name) else { continue };
                let get = Box::new(move |m: &Self| m.allocated[k]);
                let set = Box::new(move |m: &mut Self, x| {
                    m.allocated[k] = x;
                    m.allocated_set = true;
                });
                v.push(ports::input(p, i, (get, set)));
            }
        }
        outputs(&mut v, &late);
        v
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        if let Some(st) = C::SHELL_SAMPLE_TIME {
            st.check_value(st.elements[0], self.sample_time)?;
        }
        *self.ctrl = C::Law::new(self.params)?;
        self.out = [0.0; 3];
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        let (n, dt) = crate::substeps(h, self.period())?;
        let meas = Measurement {
            attitude: [self.meas[0], self.meas[1], self.meas[2]],
            rates: [self.meas[3], self.meas[4], self.meas[5]],
        };
        let r = Reference {
            attitude: [self.reference[0], self.reference[1], self.reference[2]],
            rate: [self.reference[3], self.reference[4], self.reference[5]],
        };
        // The allocated moment of the command sent at the last step, held over this one.
        self.ctrl.set_allocated(self.allocated_set.then_some(self.allocated))?;
        for _ in 0..n {
            self.out = self.ctrl.update(&meas, &r, dt)?.to_array();
        }
        Ok(())
    }

    fn clock_interval(&self) -> Option<f64> {
        Some(self.period())
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.save(|w| self.ctrl.save_state(w));
        w.f64s(self.out.iter());
        w.bool(self.allocated_set);
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        LawState::load_state(&mut *self.ctrl, r)?;
        r.f64s(self.out.iter_mut())?;
        self.allocated_set = r.bool()?;
        Ok(())
    }

    fn documentation() -> String {
        C::documentation()
    }
}
