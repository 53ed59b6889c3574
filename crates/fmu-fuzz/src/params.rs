//! Bad parameters through the C ABI: for every parameter of every FMU (read from the
//! checked-in modelDescription), values just outside its range, on an open bound, and NaN
//! are set on a fresh instance; each must be refused with fmi2Error, at fmi2SetReal/Integer
//! or at the latest at fmi2ExitInitializationMode, with a logged message that names the
//! parameter, the value and the allowed range. Combinations that are each in range but
//! invalid together (checked at fmi2ExitInitializationMode) are tried from a short list.

use crate::ffi::{status_name, Fmu, Unit, ERROR, OK};
use crate::md::{Ty, Variable};
use fmu_support::status::Status;

/// One tried value and what happened.
#[derive(Debug, Clone)]
pub struct Probe {
    pub value: String,
    /// "set" (refused by fmi2Set*), "init" (refused at fmi2ExitInitializationMode) or "ACCEPTED".
    pub refused_at: &'static str,
    pub message: String,
    /// The message names the parameter, the value and a range.
    pub message_ok: bool,
}

#[derive(Debug, Clone)]
pub struct ParamResult {
    pub model: String,
    pub name: String,
    pub ty: &'static str,
    /// The range as the FMU states it in its messages (or the XML min/max).
    pub allowed: String,
    pub probes: Vec<Probe>,
}

impl ParamResult {
    pub fn ok(&self) -> bool {
        self.probes.iter().all(|p| p.refused_at != "ACCEPTED" && p.message_ok)
    }
}

fn short(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x == 0.0 || (x.abs() >= 1e-3 && x.abs() < 1e7) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The allowed-range text of a glue or core message (after "allowed range " or "allowed ").
fn range_in(msg: &str) -> Option<String> {
    let i = msg
        .find("allowed range ")
        .map(|i| i + "allowed range ".len())
        .or_else(|| msg.find("allowed ").map(|i| i + "allowed ".len()))?;
    let rest = &msg[i..];
    let end = rest.find([';', ':']).unwrap_or(rest.len());
    Some(rest[..end].trim().trim_end_matches(',').to_string())
}

/// Initialise at t = 0: ExitInitializationMode's status and the error messages logged.
fn init_errors(inst: &Unit) -> Result<(Status, String), String> {
    inst.enter_init(0.0, None)?;
    Ok(inst.exit_init_status())
}

/// Set one value on a fresh instance, then initialise; where was it refused?
fn try_value(
    fmu: &Fmu,
    v: &Variable,
    set: &dyn Fn(&Unit) -> Result<(), String>,
    value_text: &str,
    value_forms: &[String],
) -> Result<Probe, String> {
    let inst = fmu.instance("params")?;
    let (refused_at, message) = match set(&inst) {
        Err(m) => ("set", m),
        Ok(()) => {
            let (s, msgs) = init_errors(&inst)?;
            if s == ERROR {
                ("init", msgs)
            } else if s == OK {
                ("ACCEPTED", String::new())
            } else {
                return Err(format!(
                    "{}.{}: fmi2ExitInitializationMode returned {}",
                    fmu.md.model,
                    v.name,
                    status_name(s)
                ));
            }
        }
    };
    let names_param = message.contains(&format!("`{}`", v.name))
        || message.contains(&format!(" {}]", v.name))
        || message.contains(&format!(" {},", v.name));
    let names_value = value_forms.iter().any(|f| message.contains(f.as_str()));
    let names_range = range_in(&message).is_some() || message.contains("allowed");
    Ok(Probe {
        value: value_text.to_string(),
        refused_at,
        message_ok: names_param && names_value && names_range,
        message,
    })
}

/// Every parameter of one FMU.
pub fn check_fmu(fmu: &Fmu) -> Result<Vec<ParamResult>, String> {
    let mut out = Vec::new();
    for v in fmu.md.vars.iter().filter(|v| v.is_parameter()) {
        let vr = v.vr;
        let mut probes = Vec::new();
        let allowed;
        match v.ty {
            Ty::Real => {
                let (lo, hi) = (v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY));
                let mut values = vec![lo.next_down(), hi.next_up(), f64::NAN];
                // Learn the openness of the bounds from the message of the first refusal.
                let first = try_value(
                    fmu,
                    v,
                    &|i: &Unit| i.set_reals(&[vr], &[values[0]]),
                    &short(values[0]),
                    &[format!("{}", values[0])],
                )?;
                allowed = range_in(&first.message)
                    .unwrap_or_else(|| format!("[{}, {}]", short(lo), short(hi)));
                if allowed.starts_with('(') {
                    values.push(lo);
                }
                if allowed.ends_with(')') && hi.is_finite() {
                    values.push(hi);
                }
                probes.push(first);
                for x in values.into_iter().skip(1) {
                    let forms =
                        if x.is_nan() { vec!["NaN".to_string()] } else { vec![format!("{x}")] };
                    probes.push(try_value(
                        fmu,
                        v,
                        &|i: &Unit| i.set_reals(&[vr], &[x]),
                        &short(x),
                        &forms,
                    )?);
                }
            }
            Ty::Integer | Ty::Enumeration => {
                let (lo, hi) = if v.ty == Ty::Enumeration {
                    (1, v.items as i64)
                } else {
                    (
                        v.min.unwrap_or(i32::MIN as f64) as i64,
                        v.max.unwrap_or(i32::MAX as f64) as i64,
                    )
                };
                allowed = if v.ty == Ty::Enumeration {
                    format!("items 1..{hi}")
                } else {
                    format!("[{lo}, {hi}]")
                };
                for x in [lo - 1, hi + 1] {
                    if x < i32::MIN as i64 || x > i32::MAX as i64 {
                        continue;
                    }
                    let x = x as i32;
                    probes.push(try_value(
                        fmu,
                        v,
                        &|i: &Unit| i.set_integers(&[vr], &[x]),
                        &x.to_string(),
                        &[x.to_string()],
                    )?);
                }
            }
            Ty::Boolean => allowed = "true, false (no invalid value)".into(),
            Ty::String => {
                return Err(format!(
                    "{}: String parameter `{}` is not expected (the glue has no String variables)",
                    fmu.md.model, v.name
                ))
            }
        }
        out.push(ParamResult {
            model: fmu.md.model.clone(),
            name: v.name.clone(),
            ty: ty_name(v.ty),
            allowed,
            probes,
        });
    }
    Ok(out)
}

fn ty_name(t: Ty) -> &'static str {
    match t {
        Ty::Real => "Real",
        Ty::Integer => "Integer",
        Ty::Boolean => "Boolean",
        Ty::Enumeration => "Enumeration",
        Ty::String => "String",
    }
}

/// Parameters each in range but invalid together, refused at fmi2ExitInitializationMode:
/// (FMU, settings, text the message must hold).
pub type Combination = (&'static str, &'static [(&'static str, f64)], &'static str);
pub const COMBINATIONS: &[Combination] = &[
    ("FtcController", &[("interval", 2.0)], "`interval`"),
    ("FtcController", &[("sample_time", 0.01), ("interval", 0.004)], "`interval`"),
    ("FtcController", &[("eta", 1e6), ("h_leakage", 1e6)], "`h_leakage`"),
    ("SmcNdoController", &[("inertia_xy", 1.0)], "`inertia`"),
    ("PidController", &[("inertia_xy", 1.0)], "`inertia`"),
    ("QuadrotorPlant", &[("inertia_xy", 1.0)], "`inertia`"),
    ("AttitudeReference", &[("roll_step_time_2", 0.5)], "step times must increase"),
];

#[derive(Debug, Clone)]
pub struct ComboResult {
    pub model: String,
    pub settings: String,
    pub refused_at: &'static str,
    pub message: String,
    pub message_ok: bool,
}

pub fn check_combinations(fmus: &[Fmu]) -> Result<Vec<ComboResult>, String> {
    let mut out = Vec::new();
    for (model, settings, needle) in COMBINATIONS {
        let Some(fmu) = fmus.iter().find(|f| f.md.model == *model) else { continue };
        let inst = fmu.instance("combo")?;
        let mut set_err = None;
        for (name, x) in settings.iter() {
            if let Err(e) = inst.set_reals(&[inst.vr(name)?], &[*x]) {
                set_err = Some(e);
            }
        }
        let (refused_at, message) = match set_err {
            Some(e) => ("set", e),
            None => {
                let (s, msgs) = init_errors(&inst)?;
                (if s == ERROR { "init" } else { "ACCEPTED" }, msgs)
            }
        };
        let text: Vec<String> = settings.iter().map(|(n, x)| format!("{n} = {x}")).collect();
        let message_ok = message.contains(needle) && message.contains("allowed");
        out.push(ComboResult {
            model: model.to_string(),
            settings: text.join(", "),
            refused_at,
            message,
            message_ok,
        });
    }
    Ok(out)
}

/// The markdown table for docs/reliability.md.
pub fn markdown(results: &[ParamResult], combos: &[ComboResult]) -> String {
    let mut s = String::new();
    s.push_str(
        "| FMU | parameter | type | allowed (as the FMU states it) | values tried | refused \
        at | message names parameter, value, range |\n",
    );
    s.push_str("|---|---|---|---|---|---|---|\n");
    for r in results {
        let vals: Vec<String> = r.probes.iter().map(|p| p.value.clone()).collect();
        let mut at: Vec<&str> = r.probes.iter().map(|p| p.refused_at).collect();
        at.dedup();
        let msg = if r.probes.is_empty() {
            "—"
        } else if r.probes.iter().all(|p| p.message_ok) {
            "yes"
        } else {
            "NO"
        };
        let vals = if vals.is_empty() { "—".to_string() } else { vals.join(", ") };
        let at = if at.is_empty() { "—".to_string() } else { at.join(", ") };
        s.push_str(&format!(
            "| {} | `{}` | {} | {} | {} | {} | {} |\n",
            r.model, r.name, r.ty, r.allowed, vals, at, msg
        ));
    }
    s.push_str(
        "\nCombinations each in range but invalid together:\n\n| FMU | settings | refused \
        at | message |\n|---|---|---|---|\n",
    );
    for c in combos {
        let m: String = c.message.chars().take(160).collect();
        s.push_str(&format!(
            "| {} | {} | {} | {}{} |\n",
            c.model,
            c.settings,
            c.refused_at,
            m.replace('|', "\\|"),
            if c.message_ok { "" } else { " (NOT NAMED)" }
        ));
    }
    s
}

/// Run everything: (per-parameter results, combinations, summary line).
pub fn run_all() -> Result<(Vec<ParamResult>, Vec<ComboResult>, String), String> {
    let mut fmus = Vec::new();
    for (m, _) in crate::ffi::FMUS {
        fmus.push(Fmu::load(m)?);
    }
    let mut results = Vec::new();
    for f in &fmus {
        results.extend(check_fmu(f)?);
    }
    let combos = check_combinations(&fmus)?;
    let probes: usize = results.iter().map(|r| r.probes.len()).sum();
    let at_set = results.iter().flat_map(|r| &r.probes).filter(|p| p.refused_at == "set").count();
    let at_init = results.iter().flat_map(|r| &r.probes).filter(|p| p.refused_at == "init").count();
    let bad = results.iter().filter(|r| !r.ok()).count()
        + combos.iter().filter(|c| c.refused_at == "ACCEPTED" || !c.message_ok).count();
    let summary = format!(
        "parameters: {} parameters in {} FMUs, {} out-of-range values tried: {} refused at \
            set time, {} at fmi2ExitInitializationMode, {} accepted; {} combinations refused at \
            init: {}; parameters failing the check: {}",
        results.len(),
        fmus.len(),
        probes,
        at_set,
        at_init,
        probes - at_set - at_init,
        combos.len(),
        combos.iter().filter(|c| c.refused_at == "init" && c.message_ok).count(),
        bad
    );
    Ok((results, combos, summary))
}
