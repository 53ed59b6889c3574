//! The SSP parameter-value file (`.ssv`) of an airframe: its plant parameters and each
//! controller FMU's vehicle values, named as in the FMUs' modelDescription.xml.

use super::{AirframeError, AirframeSpec};

/// The plant parameters an airframe sets (registry names, `registry::PLANT`).
pub const PLANT_FIELDS: [&str; 12] = [
    "inertia",
    "inertia_products",
    "mass",
    "moment_limit",
    "rotor_level",
    "rotors.arm_length",
    "rotors.arm_angle",
    "rotors.thrust_coefficient",
    "rotors.drag_coefficient",
    "rotors.speed_min",
    "rotors.speed_max",
    "rotors.time_constant",
];

/// `name="<fmu>.<variable>"` entries of one registry table for the listed fields.
fn ssv_entries<P>(
    out: &mut Vec<(String, String)>,
    fmu: &str,
    table: &[crate::registry::Param<P>],
    fields: &[&str],
    p: &P,
) {
    use crate::registry::Access;
    for e in table.iter().filter(|e| fields.contains(&e.spec.name)) {
        match e.access {
            Access::Real { get, .. } => {
                // Shortest round-trip form; no unit attribute (it would need an ssv:Units
                // entry; the FMU's own unit applies).
                for (i, flat) in e.spec.flat.iter().enumerate() {
                    let v = get(p, i);
                    out.push((format!("{fmu}.{flat}"), format!("<ssv:Real value=\"{v:?}\"/>")));
                }
            }
            Access::Flag { get, .. } => {
                let v = get(p);
                out.push((
                    format!("{fmu}.{}", e.spec.flat[0]),
                    format!("<ssv:Boolean value=\"{v}\"/>"),
                ));
            }
            Access::Count { get, .. } => {
                let v = get(p);
                out.push((
                    format!("{fmu}.{}", e.spec.flat[0]),
                    format!("<ssv:Integer value=\"{v}\"/>"),
                ));
            }
            Access::Choice { .. } => {}
        }
    }
}

impl AirframeSpec {
    /// An SSP 1.0 parameter-value file (`.ssv`): the airframe's plant parameters for
    /// `QuadrotorPlant` and the limits and nominal inertia of each controller FMU
    /// (`FtcController` moment_limit, nominal_inertia and actuator_time_constant,
    /// `SmcNdoController` inertia and actuator_time_constant, `PidController` inertia,
    /// moment_limit and actuator_time_constant), every variable named as in its
    /// modelDescription.xml.
    pub fn ssv(&self) -> Result<String, AirframeError> {
        use crate::registry::{FTC, PID, PLANT, SMC_NDO};
        let plant = self.plant_params()?;
        let mut v = Vec::new();
        ssv_entries(&mut v, "QuadrotorPlant", &PLANT, &PLANT_FIELDS, &plant);
        let ftc = crate::FtcParams {
            moment_limit: plant.moment_limit,
            nominal_inertia: plant.inertia,
            actuator_time_constant: plant.rotors.time_constant,
            ..crate::FtcParams::default()
        };
        let ftc_fields = ["moment_limit", "nominal_inertia", "actuator_time_constant"];
        ssv_entries(&mut v, "FtcController", &FTC, &ftc_fields, &ftc);
        let smc = crate::SmcNdoParams {
            inertia: plant.inertia,
            inertia_products: plant.inertia_products,
            actuator_time_constant: plant.rotors.time_constant,
            ..crate::SmcNdoParams::default()
        };
        let fields = ["inertia", "inertia_products", "actuator_time_constant"];
        ssv_entries(&mut v, "SmcNdoController", &SMC_NDO, &fields, &smc);
        let pid = crate::PidParams {
            inertia: plant.inertia,
            inertia_products: plant.inertia_products,
            moment_limit: plant.moment_limit,
            actuator_time_constant: plant.rotors.time_constant,
            ..crate::PidParams::default()
        };
        let fields = ["inertia", "inertia_products", "moment_limit", "actuator_time_constant"];
        ssv_entries(&mut v, "PidController", &PID, &fields, &pid);
        let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        const NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
        s.push_str(&format!(
            "<ssv:ParameterSet xmlns:ssv=\"{NS}\" version=\"1.0\" name=\"{}\">\n  \
             <ssv:Parameters>\n",
            xml_escape(&self.name)
        ));
        for (name, value) in v {
            s.push_str(&format!("    <ssv:Parameter name=\"{name}\">{value}</ssv:Parameter>\n"));
        }
        s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
        Ok(s)
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}
