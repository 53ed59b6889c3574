//! terminalsAndIcons/terminalsAndIcons.xml of the FMI 3.0 FMUs: the attitude measurement,
//! the attitude reference and the moment command, each on every FMU that has all of its
//! members.

use super::common::escape;
use crate::table::{Causality, Var};
use crate::Model;
use std::fmt::Write;

/// A group of variables an importer can connect as one (FMI 3.0, 2.4.9.2).
pub struct Terminal {
    pub name: &'static str,
    pub kind: &'static str,
    pub description: &'static str,
    /// Member names, space-separated; each is also the variable's name in every FMU of the
    /// project.
    pub members: &'static str,
}

impl Terminal {
    pub fn members(&self) -> impl Iterator<Item = &'static str> {
        self.members.split(' ')
    }
}

/// The project's terminals. Matching rule `plug`: an importer connects two terminals only
/// if every member is present on both sides. The standard defines no terminal kind for
/// these signals, so the kinds are vendor-specific (`_quad-ftc_...`, as the standard
/// recommends for vendor kinds).
pub const TERMINALS: [Terminal; 3] = [
    Terminal {
        name: "attitude_measurement",
        kind: "_quad-ftc_AttitudeMeasurement",
        description: "Euler angles [rad] and body rates [rad/s]: plant output, controller input",
        members: "roll pitch yaw p q r",
    },
    Terminal {
        name: "attitude_reference",
        kind: "_quad-ftc_AttitudeReference",
        description: "Commanded Euler angles [rad] and their rates [rad/s]: reference output, \
                      controller input",
        members: "roll_ref pitch_ref yaw_ref roll_ref_rate pitch_ref_rate yaw_ref_rate",
    },
    Terminal {
        name: "moment_command",
        kind: "_quad-ftc_MomentCommand",
        description: "Commanded body moments [N.m]: controller output, plant input",
        members: "Mx My Mz",
    },
];

/// The terminals whose members are all input or output variables of `vars`.
pub fn terminals_of<M>(vars: &[Var<M>]) -> Vec<&'static Terminal> {
    TERMINALS
        .iter()
        .filter(|t| {
            t.members().all(|m| {
                vars.iter().any(|v| {
                    v.name == m && matches!(v.causality, Causality::Input | Causality::Output)
                })
            })
        })
        .collect()
}

/// terminalsAndIcons/terminalsAndIcons.xml, or None for a model without terminals.
pub fn terminals_and_icons<M: Model>() -> Option<String> {
    let vars = M::variables();
    let terms = terminals_of(&vars);
    if terms.is_empty() {
        return None;
    }
    let mut o = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  \
         <Terminals>\n",
    );
    for t in terms {
        let _ = writeln!(
            o,
            "    <Terminal name=\"{}\" matchingRule=\"plug\" terminalKind=\"{}\" \
             description=\"{}\">",
            t.name,
            t.kind,
            escape(t.description)
        );
        for m in t.members() {
            let _ = writeln!(
                o,
                "      <TerminalMemberVariable variableName=\"{m}\" memberName=\"{m}\" \
                 variableKind=\"signal\"/>"
            );
        }
        o.push_str("    </Terminal>\n");
    }
    o.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    Some(o)
}
