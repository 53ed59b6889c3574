//! Scenario-level fields ([`Scenario`]): horizon, step and the metrics' transient.

use super::Param;
use super::{flat, ours, paper, registry_path, scalar, spec, tuning_opt};
use crate::error::Range;
use crate::scenario::Scenario;

/// The numeric fields of [`Scenario`].
pub static SCENARIO: [Param<Scenario>; 3] = [
    scalar! { duration, flat!("duration"), "t_f", "", "s", Range::left_open(0.0, 1e7),
    paper("Section 6: horizon of Figures 3–10"),
    "Horizon." },
    scalar! { step, flat!("step"), "h", "", "s", Range::left_open(0.0, 1.0),
    ours("sample time never given"),
    "Controller sample time = communication step." },
    scalar! { transient, flat!("transient"), "", "", "s", Range::closed(0.0, 1e7),
    ours("metrics ignore the initial transient"),
    "Metrics ignore t < transient." },
];
