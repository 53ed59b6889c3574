//! FMU variables of the core registry's ports ([`ftc_core::registry::ports`]): name, unit
//! and description come from the port, the accessor from the model.

use crate::table::{Getter, Setter, Var};
use ftc_core::registry::ports::Port;

/// How an output element is read.
pub enum Value<M> {
    Real(Getter<M, f64>),
    Boolean(Getter<M, bool>),
    Integer(Getter<M, i32>),
}

/// Element `i` of the input `port`.
pub fn input<M>(port: &Port, i: usize, acc: (Getter<M, f64>, Setter<M, f64>)) -> Var<M> {
    Var::input(port.elements[i], port.unit, &port.describe(i), acc)
}

/// Element `i` of the output `port`, its initial value depending on the parameters `deps`.
/// The FMI type is the getter's; the model's tests compare it with the port's.
pub fn output<M, S: AsRef<str>>(port: &Port, i: usize, value: Value<M>, deps: &[S]) -> Var<M> {
    let (name, desc) = (port.elements[i], port.describe(i));
    match value {
        Value::Real(get) => Var::output(name, port.unit, &desc, get),
        Value::Boolean(get) => Var::output_bool(name, &desc, get),
        Value::Integer(get) => Var::output_int(name, &desc, get),
    }
    .depends_on(deps)
}
