//! Reference results inside every FMU, as the layered standard fmi-ls-ref describes them
//! (FMI Layered Standard References, tag v1.0.0-beta.1; docs/fmu.md "Reference results"
//! lists every reading taken here).
//!
//! Per FMU, under `extra/org.fmi-standard.fmi-ls-ref/`:
//! - `fmi-ls-manifest.xml`: root `fmiReferences` with the three required `fmi-ls:*`
//!   attributes, one `<Related>` per file (MIME type, relative source, role, description)
//!   and a shared `<Label>`;
//! - `<Model>_ref.csv` (role `result`): what the FMU's own binary computes in the reference
//!   experiment, recorded by `fmu-harness run` (crates/fmu-harness) from the staged
//!   modelDescription.xml and host binary — never typed or simulated natively;
//! - `<Model>_in.csv` (role `other`, only for FMUs with inputs): the input signals, every
//!   continuous floating-point input of the FMU, from the native closed loop of the FMU's
//!   preset (`ftc_core::sim::simulate`);
//! - `<Model>_ref.opt` (role `experiment`): start, stop, step, tolerance and output interval
//!   in the FMI cross-check's `_ref.opt` form.
//!
//! Experiments (`Spec`): 4 s for the FMUs with inputs, 30 s for AttitudeReference.
//! The three files are byte for byte those of the cross-check tree (`cargo xtask
//! cross-check`, crate::cross_check), whose rules give their form: CSV with quoted names,
//! the first column `time`, at most 10 result variables, every file under 1 MB.
//! `documentation/fmi-ls-ref.txt` describes the experiment and `documentation/index.html`
//! links to it (both recommended by the layered standard).

use ftc_core::registry::ports::{self, Interface, Kind, Port};
use ftc_core::scenario::resolve_preset;
use ftc_core::sim::{channel, simulate};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The layered standard's directory inside the FMU.
pub const LS_DIR: &str = "extra/org.fmi-standard.fmi-ls-ref";
const LS_NAME: &str = "org.fmi-standard.fmi-ls-ref";
/// The tag of the specification followed (its table still prints the alpha's number; see
/// docs/fmu.md).
const LS_VERSION: &str = "1.0.0-beta.1";
/// Fixed by the layered standard's schema (fmi3LayeredStandardReferenceManifest.xsd).
const LS_DESCRIPTION: &str =
    "Layered Standard providing information on related files included in an FMU.";

/// Every reference experiment starts at 0 and steps with the paper's 1 ms communication
/// step. The inputs are written for every communication point (no interpolation anywhere,
/// so each FMU alone sees exactly the values of the native closed loop and reproduces it);
/// that, and the cross-check's 1 MB per file, bound the experiments with inputs to about
/// 5 s (the controllers' 12 inputs take ~170 bytes a row). They run 2 s: the input file is
/// the biggest part of an FMU after the binaries, and 2 s keep every three-platform FMU
/// under 1 MB. See `Spec::stop`.
pub const START: f64 = 0.0;
pub const STEP: f64 = 1e-3;
/// Required by `_ref.opt`; the FMUs integrate with fixed steps and ignore it.
pub const REL_TOL: f64 = 1e-4;
/// Cross-check rules: at most 10 variables in a reference file, every file under 1 MB.
pub const MAX_VARIABLES: usize = 10;
pub const MAX_BYTES: usize = 1_000_000;

/// Where an input column of `<Model>_in.csv` comes from in the native closed loop.
#[derive(Clone)]
enum Source {
    /// A logged channel of `ftc_core::sim::CHANNELS`.
    Channel(String),
    /// Component i of γ̇c(t) of the scenario's reference profile (not a logged channel).
    ReferenceRate(usize),
    /// The FMU's start value (an input the native loop does not drive).
    Start,
}

impl Source {
    /// The native loop's value for element `i` of the input `port`: a controller's inputs
    /// are the channels of the same name but γ̇c, which is not logged; the plant's moments
    /// are the controller's command held over the step (`Mx_cmd`), and its collective
    /// thrust stays at its start value (hover), as in the native loop. The FTC's saturation
    /// feedback keeps its start value: the reference presets' law does not read it.
    fn of(port: &Port, i: usize) -> Source {
        match port.name {
            "reference_rate" => Source::ReferenceRate(i),
            "thrust" | "allocated" => Source::Start,
            "moment" => Source::Channel(format!("{}_cmd", port.elements[i])),
            _ => Source::Channel(port.elements[i].to_string()),
        }
    }
}

struct Spec {
    model: &'static str,
    /// Stop time (s) and interval (s) of the recorded rows (≤ 1000 rows after t = 0, the
    /// size above which fmpy's cross-check report warns).
    stop: f64,
    interval: f64,
    /// The recorded outputs (≤ 10 variables): ports of the model's registry interface.
    outputs: &'static [&'static str],
}

impl Spec {
    fn interface(&self) -> Result<&'static Interface, String> {
        ports::interface(self.model)
            .ok_or_else(|| format!("no registry interface `{}`", self.model))
    }

    /// The FMU's continuous floating-point inputs, in modelDescription order, and their source.
    fn inputs(&self) -> Result<Vec<(&'static str, Source)>, String> {
        let inputs = self.interface()?.inputs();
        let real = inputs.filter(|p| p.kind == Kind::Real);
        Ok(real
            .flat_map(|p| p.elements.iter().enumerate().map(move |(i, e)| (*e, Source::of(p, i))))
            .collect())
    }

    /// The recorded output variables.
    fn outputs(&self) -> Result<Vec<String>, String> {
        let i = self.interface()?;
        let mut v = Vec::new();
        for name in self.outputs {
            let p = i.port(name).ok_or_else(|| format!("{}: no port `{name}`", self.model))?;
            v.extend(p.elements.iter().map(|e| e.to_string()));
        }
        Ok(v)
    }
}

const SPECS: [Spec; 5] = [
    // N(χ) is a function of χ, so the FTC's record leaves it out.
    Spec {
        model: "FtcController",
        stop: 2.0,
        interval: 0.01,
        outputs: &["moment", "chi", "h_hat", "gamma_hat"],
    },
    Spec {
        model: "SmcNdoController",
        stop: 2.0,
        interval: 0.01,
        outputs: &["moment", "disturbance_estimate", "sliding_variable"],
    },
    Spec {
        model: "PidController",
        stop: 2.0,
        interval: 0.01,
        outputs: &["moment", "rate_setpoint", "integrator"],
    },
    Spec {
        model: "QuadrotorPlant",
        stop: 2.0,
        interval: 0.01,
        outputs: &["attitude", "rates", "applied"],
    },
    // No inputs, so the whole default experiment (the commanded steps up to 30 s).
    Spec {
        model: "AttitudeReference",
        stop: 30.0,
        interval: 0.05,
        outputs: &["reference", "reference_rate"],
    },
];

fn spec(model: &str) -> Result<&'static Spec, String> {
    SPECS
        .iter()
        .find(|s| s.model == model)
        .ok_or_else(|| format!("no reference experiment for `{model}`"))
}

/// The recorded outputs of `model`'s reference experiment.
pub fn outputs(model: &str) -> Result<Vec<String>, String> {
    spec(model)?.outputs()
}

/// The reference files of one FMU (text as written into the FMU and the cross-check tree).
pub struct Reference {
    pub input: Option<String>,
    pub result: String,
    pub options: String,
}

/// A continuous floating-point input of an FMU: name and start value.
struct Input {
    name: String,
    start: Option<f64>,
}

/// The continuous floating-point inputs of an FMI 2.0 or 3.0 model description.
fn inputs_of(xml: &str) -> Result<Vec<Input>, String> {
    let version = fmu_support::md3::fmi_version(xml)?;
    if version == "2.0" {
        let md = fmu_support::md::parse(xml)?;
        Ok(md
            .vars
            .iter()
            .filter(|v| v.is_input() && v.ty == fmu_support::md::Ty::Real)
            .filter(|v| v.variability == "continuous")
            .map(|v| Input { name: v.name.clone(), start: v.start_f64() })
            .collect())
    } else {
        let md = fmu_support::md3::parse(xml)?;
        Ok(md
            .vars
            .iter()
            .filter(|v| v.causality == "input" && v.ty == "Float64")
            .filter(|v| v.variability == "continuous")
            .map(|v| Input {
                name: v.name.clone(),
                start: v.start.as_deref().and_then(|s| s.parse().ok()),
            })
            .collect())
    }
}

/// Every this many communication steps one row is recorded.
fn decimation(s: &Spec) -> usize {
    (s.interval / STEP).round() as usize
}

/// (stop time, output interval) of `model`'s reference experiment.
pub fn experiment(model: &str) -> Result<(f64, f64), String> {
    let s = spec(model)?;
    Ok((s.stop, s.interval))
}

/// `<Model>_in.csv` from the native closed loop of `preset`: the FMU's inputs (checked
/// against the spec, so a new input fails here instead of silently keeping its start
/// value), one row per communication point t_k = k·STEP from START to the stop time (the
/// native loop's own t_k, so an importer's communication points fall on the rows); None for
/// an FMU without inputs.
fn input_csv(model: &str, preset: &str, xml: &str) -> Result<Option<String>, String> {
    let s = spec(model)?;
    let fmu_inputs = inputs_of(xml).map_err(|e| format!("{model}: modelDescription: {e}"))?;
    let names: Vec<&str> = fmu_inputs.iter().map(|i| i.name.as_str()).collect();
    let inputs = s.inputs()?;
    let expected: Vec<&str> = inputs.iter().map(|(n, _)| *n).collect();
    if names != expected {
        return Err(format!(
            "{model}: the FMU's continuous inputs {names:?} differ from the reference \
             registry's {expected:?} (ftc_core::registry::ports)"
        ));
    }
    if inputs.is_empty() {
        return Ok(None);
    }
    let sc = resolve_preset(preset).map_err(|e| format!("preset {preset}: {e}"))?;
    let sc = sc.first().ok_or_else(|| format!("preset {preset} is empty"))?;
    if sc.step != STEP || sc.duration < s.stop {
        return Err(format!(
            "preset {preset}: step {} s, duration {} s; the reference experiment needs step \
             {STEP} s and at least {} s",
            sc.step, sc.duration, s.stop
        ));
    }
    let run = simulate(sc).map_err(|e| format!("preset {preset}: {e}"))?;
    if let Some(why) = &run.stopped_early {
        return Err(format!("preset {preset}: the native run stopped early: {why}"));
    }
    let last = (s.stop / STEP).round() as usize;
    if run.len() <= last {
        return Err(format!(
            "preset {preset}: {} rows, the experiment needs {}",
            run.len(),
            last + 1
        ));
    }
    let time = channel("time").ok_or("no channel `time`")?;
    let mut rows = Vec::new();
    for k in 0..=last {
        let t = run.data[time][k];
        let mut row = vec![t];
        for ((name, src), inp) in inputs.iter().zip(&fmu_inputs) {
            row.push(match src {
                Source::Channel(c) => {
                    let i = channel(c).ok_or_else(|| format!("no channel `{c}`"))?;
                    run.data[i][k]
                }
                Source::ReferenceRate(i) => sc.reference.at(t).rate[*i],
                Source::Start => inp
                    .start
                    .ok_or_else(|| format!("{model}: input `{name}` has no numeric start"))?,
            });
        }
        rows.push(row);
    }
    Ok(Some(csv(&expected, &rows)))
}

/// The cross-check CSV form (the same as fmu-harness writes): quoted names, `time` first,
/// shortest round-trip numbers.
fn csv(names: &[&str], rows: &[Vec<f64>]) -> String {
    let header: Vec<String> =
        std::iter::once("time").chain(names.iter().copied()).map(|n| format!("\"{n}\"")).collect();
    let mut s = header.join(",");
    s.push('\n');
    for r in rows {
        let cells: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// `<Model>_ref.opt` (cross-check rules 9.1.4): `Name, value` lines, no comments, numeric
/// values only (fmpy's reader converts every value with float()).
pub fn options_text(model: &str) -> Result<String, String> {
    let s = spec(model)?;
    Ok(format!(
        "StartTime, {START:?}\nStopTime, {:?}\nStepSize, {STEP:?}\nRelTol, {REL_TOL:?}\n\
         OutputIntervalLength, {:?}\n",
        s.stop, s.interval
    ))
}

/// The host build of crates/fmu-harness, which records the reference results.
pub struct Runner {
    exe: PathBuf,
    /// Scratch directory for staged FMUs (modelDescription.xml and the host binary).
    stage: PathBuf,
}

impl Runner {
    /// `cargo build --release -p fmu-harness` for the host.
    pub fn build(root: &Path, target_dir: &Path) -> Result<Runner, String> {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let st = Command::new(cargo)
            .current_dir(root)
            .args(["build", "--release", "--quiet", "-p", "fmu-harness"])
            .status()
            .map_err(|e| format!("cargo build -p fmu-harness: {e}"))?;
        if !st.success() {
            return Err("cargo build --release -p fmu-harness failed".into());
        }
        let exe = target_dir.join("release").join("fmu-harness");
        if !exe.is_file() {
            return Err(format!("{} not found after the build", exe.display()));
        }
        Ok(Runner { exe, stage: target_dir.join("fmu-stage") })
    }

    /// Run `<dir>` (an extracted or staged FMU) with `input` (CSV text or None) through the
    /// reference experiment on `platform`'s binary; returns `<Model>_ref.csv`.
    pub fn record(
        &self,
        dir: &Path,
        platform: &str,
        model: &str,
        input: Option<&str>,
    ) -> Result<String, String> {
        let s = spec(model)?;
        let mut cmd = Command::new(&self.exe);
        cmd.arg("run").arg(dir).arg(platform);
        cmd.args(["--stop", &format!("{:e}", s.stop), "--step", &format!("{STEP:e}")]);
        let outputs = s.outputs()?.join(",");
        cmd.args(["--interval", &format!("{:e}", s.interval), "--outputs", &outputs]);
        if let Some(text) = input {
            let path = dir.join(format!("{model}_in.csv"));
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            cmd.arg("--input").arg(&path);
        }
        let out = cmd.output().map_err(|e| format!("{}: {e}", self.exe.display()))?;
        if !out.status.success() {
            return Err(format!(
                "fmu-harness run {} {platform}: {}",
                dir.display(),
                String::from_utf8_lossy(&out.stderr).trim()
            ));
        }
        String::from_utf8(out.stdout).map_err(|e| format!("fmu-harness output: {e}"))
    }

    /// Stage `xml` and the host `binary` as an FMU directory (`tag` keeps FMI versions
    /// apart), record the reference experiment and return the files.
    pub fn reference(
        &self,
        tag: &str,
        model: &str,
        preset: &str,
        xml: &str,
        platform: &str,
        binary: &(String, Vec<u8>),
    ) -> Result<Reference, String> {
        let dir = self.stage.join(tag).join(model);
        if dir.exists() {
            std::fs::remove_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let lib = dir.join(&binary.0);
        let parent = lib.parent().ok_or("binary entry without a folder")?;
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        std::fs::write(&lib, &binary.1).map_err(|e| format!("{}: {e}", lib.display()))?;
        let md = dir.join("modelDescription.xml");
        std::fs::write(&md, xml).map_err(|e| format!("{}: {e}", md.display()))?;
        let input = input_csv(model, preset, xml)?;
        let result = self.record(&dir, platform, model, input.as_deref())?;
        let r = Reference { input, result, options: options_text(model)? };
        check_limits(model, &r)?;
        Ok(r)
    }
}

/// The cross-check limits, checked where the files are made.
pub fn check_limits(model: &str, r: &Reference) -> Result<(), String> {
    let header = r.result.lines().next().unwrap_or_default();
    let variables = header.split(',').count().saturating_sub(1);
    if variables > MAX_VARIABLES {
        return Err(format!("{model}_ref.csv has {variables} variables (at most {MAX_VARIABLES})"));
    }
    for (name, text) in files(model, r) {
        if text.len() >= MAX_BYTES {
            return Err(format!("{name} has {} bytes (must be under {MAX_BYTES})", text.len()));
        }
    }
    Ok(())
}

/// (file name, text) of the reference files: `_in.csv` (if any), `_ref.csv`, `_ref.opt`.
pub fn files<'a>(model: &str, r: &'a Reference) -> Vec<(String, &'a str)> {
    let mut v = Vec::new();
    if let Some(i) = &r.input {
        v.push((format!("{model}_in.csv"), i.as_str()));
    }
    v.push((format!("{model}_ref.csv"), r.result.as_str()));
    v.push((format!("{model}_ref.opt"), r.options.as_str()));
    v
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// `fmi-ls-manifest.xml` for `model`.
pub fn manifest(model: &str, r: &Reference) -> Result<String, String> {
    let sp = spec(model)?;
    let outputs = sp.outputs()?.join(", ");
    let mut related = vec![(
        format!("{model}_ref.csv"),
        "result",
        format!(
            "Reference result: the outputs {outputs} of this FMU in the experiment of \
             {model}_ref.opt, every {} s",
            sp.interval
        ),
    )];
    if r.input.is_some() {
        related.push((
            format!("{model}_in.csv"),
            "other",
            "Input signals of the reference experiment: every continuous input at every \
             communication point, from the native closed loop"
                .to_string(),
        ));
    }
    related.push((
        format!("{model}_ref.opt"),
        "experiment",
        format!(
            "Reference experiment in the FMI cross-check _ref.opt form: {START} to {} s, \
             communication step {STEP} s, output every {} s",
            sp.stop, sp.interval
        ),
    ));
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiReferences\n");
    s.push_str("    xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\"\n");
    s.push_str(&format!("    fmi-ls:fmi-ls-name=\"{LS_NAME}\"\n"));
    s.push_str(&format!("    fmi-ls:fmi-ls-version=\"{LS_VERSION}\"\n"));
    s.push_str(&format!("    fmi-ls:fmi-ls-description=\"{}\">\n", xml_escape(LS_DESCRIPTION)));
    for (source, role, description) in related {
        s.push_str(&format!(
            "  <Related type=\"text/csv\" source=\"{}\" role=\"{role}\" description=\"{}\">\n",
            xml_escape(&source),
            xml_escape(&description)
        ));
        s.push_str(
            "    <Label name=\"experiment:reference\" description=\"The reference experiment: \
             settings (_ref.opt), inputs (_in.csv) and result (_ref.csv)\"/>\n",
        );
        s.push_str("  </Related>\n");
    }
    s.push_str("</fmiReferences>\n");
    Ok(s)
}

/// `documentation/fmi-ls-ref.txt`: what the reference files are and how to reproduce them.
pub fn documentation(model: &str, fmi_version: &str, r: &Reference) -> Result<String, String> {
    let sp = spec(model)?;
    let outputs = sp.outputs()?.join(", ");
    let inputs = match &r.input {
        Some(_) => format!(
            "{model}_in.csv holds every continuous input of the FMU at every communication \
             point, taken from the native closed loop of the project's simulator (the paper's \
             Case 1 scenario). The FMU samples its inputs at the start of each step; with a \
             row at every communication point no interpolation is needed (between rows an \
             importer interpolates linearly, FMI cross-check rules).\n"
        ),
        None => "The FMU has no inputs.\n".to_string(),
    };
    let input_arg = if r.input.is_some() {
        format!(", input=read_csv(\"{model}_in.csv\")")
    } else {
        String::new()
    };
    Ok(format!(
        "Reference results of {model} (FMI {fmi_version} Co-Simulation)\n\
         ============================================================\n\n\
         Layered standard: {LS_NAME} {LS_VERSION}; manifest\n\
         {LS_DIR}/fmi-ls-manifest.xml.\n\n\
         Experiment ({model}_ref.opt): start {START} s, stop {} s, fixed communication \
         step {STEP} s, every parameter at its start value.\n{inputs}\
         {model}_ref.csv records {outputs} at t = 0 and every {} s. It was recorded by \
         running this FMU's own binary (the project's test importer fmu-harness), not by a \
         separate simulation; an importer that applies {model}_in.csv as above reproduces \
         it exactly (fmpy: simulate_fmu(fmu, stop_time={}, output_interval={STEP}{input_arg}), \
         every {}th row).\n",
        sp.stop,
        sp.interval,
        sp.stop,
        decimation(sp)
    ))
}

/// The zip entries for `model`: the manifest and the reference files under LS_DIR, and
/// documentation/fmi-ls-ref.txt.
pub fn entries(
    model: &str,
    fmi_version: &str,
    r: &Reference,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut v = vec![(format!("{LS_DIR}/fmi-ls-manifest.xml"), manifest(model, r)?.into_bytes())];
    for (name, text) in files(model, r) {
        v.push((format!("{LS_DIR}/{name}"), text.as_bytes().to_vec()));
    }
    v.push((
        "documentation/fmi-ls-ref.txt".to_string(),
        documentation(model, fmi_version, r)?.into_bytes(),
    ));
    Ok(v)
}

/// documentation/index.html with a link to documentation/fmi-ls-ref.txt before `</body>`.
pub fn link_documentation(html: &str) -> Result<String, String> {
    let at = html.rfind("</body>").ok_or("documentation/index.html has no </body>")?;
    Ok(format!(
        "{}<h2>Reference results</h2>\n<p>The reference experiment and its results \
         (layered standard fmi-ls-ref): <a href=\"fmi-ls-ref.txt\">fmi-ls-ref.txt</a>.</p>\n{}",
        &html[..at],
        &html[at..]
    ))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn at_most_ten_outputs_and_whole_intervals() {
        for s in &SPECS {
            assert!(s.outputs().unwrap().len() <= MAX_VARIABLES, "{}", s.model);
            assert_eq!(decimation(s) as f64 * STEP, s.interval, "{}", s.model);
            assert!((s.stop / s.interval).round() <= 1000.0, "{}", s.model);
        }
    }

    #[test]
    fn options_file_is_what_fmpy_reads() {
        assert_eq!(
            options_text("FtcController").unwrap(),
            "StartTime, 0.0\nStopTime, 2.0\nStepSize, 0.001\nRelTol, 0.0001\n\
             OutputIntervalLength, 0.01\n"
        );
    }

    #[test]
    fn manifest_has_the_required_attributes() {
        let r =
            Reference { input: Some(String::new()), result: String::new(), options: String::new() };
        let m = manifest("FtcController", &r).unwrap();
        assert!(m.contains("fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\""));
        assert!(m.contains("fmi-ls:fmi-ls-version=\"1.0.0-beta.1\""));
        assert!(m.contains(&format!("fmi-ls:fmi-ls-description=\"{LS_DESCRIPTION}\"")));
        for f in ["FtcController_ref.csv", "FtcController_in.csv", "FtcController_ref.opt"] {
            assert!(m.contains(&format!("source=\"{f}\"")), "{f}");
        }
    }

    #[test]
    fn csv_form() {
        assert_eq!(csv(&["a"], &[vec![0.0, 0.5]]), "\"time\",\"a\"\n0e0,5e-1\n");
    }
}
