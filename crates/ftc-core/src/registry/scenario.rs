//! Scenario-level fields ([`Scenario`]): horizon, step and the metrics' transient.

use super::Param;
use super::{flat, registry_path, scalar, tuning_opt};
use crate::error::Range;
use crate::scenario::Scenario;

/// The numeric fields of [`Scenario`].
pub static SCENARIO: [Param<Scenario>; 3] = [
    scalar!(duration, flat!("duration"), "t_f", "", "s", Range::left_open(0.0, 1e7), "Horizon."),
    scalar!(
        step,
        flat!("step"),
        "h",
        "",
        "s",
        Range::left_open(0.0, 1.0),
        "Controller sample time = communication step."
    ),
    scalar!(
        transient,
        flat!("transient"),
        "",
        "",
        "s",
        Range::closed(0.0, 1e7),
        "Metrics ignore t < transient."
    ),
];
