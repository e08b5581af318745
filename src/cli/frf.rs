//! `driveline frf SCENARIO --input MARKER:DIR --output BODY:DOF [--output ...] --hz
//! FROM:TO:N [--json] [--out DIR]`: frequency response about the direct steady state to a
//! unit harmonic force (`fx`, `fy`, `fz`, N) or torque (`mx`, `my`, `mz`, N m) in global
//! axes at a marker, of body DOFs (`x`, `y`, `z` in m, `rx`, `ry`, `rz` in rad) or element
//! outputs (`ELEMENT:QUANTITY`, e.g. a bearing force), by a direct
//! solution per frequency (see [`driveline::solvers::frequency_response`]); `--out` draws
//! magnitude and phase (SVG and PNG) and writes `frf.csv`.

use super::campbell::parse_range;
use super::modes::linear_model;
use super::{CliError, print_json};
use driveline::elements::loads::LoadFrame;
use driveline::io::plot::{Chart, Series, log10_or_gap};
use driveline::io::scenario::Scenario;
use driveline::solvers::frequency_response::{FrfOptions, HarmonicLoad, Response, linear_grid};
use driveline::solvers::linearize::LinearModel;
use driveline::solvers::modal::{ModalMethod, ModalOptions};
use serde::Serialize;
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `frf`.
#[derive(clap::Args, Debug)]
pub struct FrfArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// The load: MARKER:fx|fy|fz (unit force, N) or MARKER:mx|my|mz (unit torque, N m),
    /// global axes.
    #[arg(long, value_name = "MARKER:DIR")]
    pub input: String,
    /// A response: BODY:x|y|z|rx|ry|rz (m or rad), or ELEMENT:QUANTITY for an element
    /// output (e.g. GB1:force_z_n, N). Repeat for several.
    #[arg(long, value_name = "BODY:DOF", required = true)]
    pub output: Vec<String>,
    /// Frequencies (Hz): FROM:TO:N equally spaced, both ends included.
    #[arg(long, value_name = "FROM:TO:N")]
    pub hz: String,
    /// Linearise about the scenario's initial state at rest instead of its direct steady
    /// state (for scenarios without nominal speeds).
    #[arg(long)]
    pub at_rest: bool,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write `frf.csv`, `frf_magnitude.svg/png` and `frf_phase.svg/png` into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

fn split<'a>(what: &str, s: &'a str) -> Result<(&'a str, &'a str), CliError> {
    s.rsplit_once(':')
        .filter(|(a, b)| !a.is_empty() && !b.is_empty())
        .ok_or_else(|| CliError::Solve(format!("{what} '{s}': expected NAME:COMPONENT")))
}

fn load(s: &str) -> Result<HarmonicLoad, CliError> {
    let (m, d) = split("--input", s)?;
    let axis = |c: &str| match c {
        "x" => Some([1.0, 0.0, 0.0]),
        "y" => Some([0.0, 1.0, 0.0]),
        "z" => Some([0.0, 0.0, 1.0]),
        _ => None,
    };
    let bad = || {
        CliError::Solve(format!(
            "--input '{s}': component '{d}' is not one of fx fy fz mx my mz"
        ))
    };
    match d.split_at_checked(1) {
        Some(("f", c)) => Ok(HarmonicLoad::force(
            m,
            axis(c).ok_or_else(bad)?,
            LoadFrame::Global,
        )),
        Some(("m", c)) => Ok(HarmonicLoad::torque(
            m,
            axis(c).ok_or_else(bad)?,
            LoadFrame::Global,
        )),
        _ => Err(bad()),
    }
}

fn response(s: &str) -> Result<Response, CliError> {
    let (b, d) = split("--output", s)?;
    // a body DOF, or else an element output (e.g. `GB1:force_z_n`, `M1_UR:mesh_force_n`);
    // unknown names are reported by the solver with the available ones
    Ok(
        match ["x", "y", "z", "rx", "ry", "rz"]
            .iter()
            .position(|x| *x == d)
        {
            Some(i) => Response::dof(b, i),
            None => Response::element(b, d),
        },
    )
}

/// An unstable mode of the operating point.
#[derive(Serialize, Debug)]
struct UnstableMode {
    /// Damped frequency (Hz).
    frequency_hz: f64,
    /// Damping ratio (negative).
    damping_ratio: f64,
    /// Growth rate `Re s` (1/s).
    growth_rate_per_s: f64,
    /// Dominant motion.
    motion_kind: String,
}

/// Whether the response is a steady response: every mode of the operating point decays.
#[derive(Serialize, Debug)]
struct Stability {
    /// `true` when no mode grows: the harmonic response is what the train settles to.
    steady: bool,
    /// The growing modes, least stable first.
    unstable_modes: Vec<UnstableMode>,
    /// The warning printed (absent when steady).
    warning: Option<String>,
}

/// The damped modes of `lin`: an unstable one makes the harmonic solution a particular
/// solution only (the free motion grows on top of it), not the steady response.
fn operating_point_stability(file: &str, lin: &LinearModel) -> Result<Stability, CliError> {
    let set = ModalOptions {
        method: ModalMethod::Damped,
        energies: false,
        ..ModalOptions::default()
    }
    .modes(lin)
    .map_err(|e| CliError::Solve(format!("{file}: modes of the operating point: {e}")))?;
    let mut unstable: Vec<UnstableMode> = set
        .modes
        .iter()
        .filter(|m| m.unstable)
        .map(|m| UnstableMode {
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            growth_rate_per_s: m.eigenvalue.re,
            motion_kind: format!("{:?}", m.motion_kind),
        })
        .collect();
    unstable.sort_by(|a, b| b.growth_rate_per_s.total_cmp(&a.growth_rate_per_s));
    let warning = unstable.first().map(|m| {
        format!(
            "the operating point is unstable ({} growing mode{}; the fastest: {:.4} Hz, {}, zeta {:.4}, growth rate {:.4e} 1/s): this is the forced solution about an unstable state, not a steady response",
            unstable.len(),
            if unstable.len() == 1 { "" } else { "s" },
            m.frequency_hz,
            m.motion_kind,
            m.damping_ratio,
            m.growth_rate_per_s
        )
    });
    Ok(Stability {
        steady: unstable.is_empty(),
        unstable_modes: unstable,
        warning,
    })
}

/// Run `frf`.
pub fn execute(a: &FrfArgs) -> Result<(), CliError> {
    let (from, to, n) = parse_range("--hz", &a.hz)?;
    if from < 0.0 {
        return Err(CliError::Solve(format!(
            "--hz '{}': frequencies must be >= 0",
            a.hz
        )));
    }
    let l = load(&a.input)?;
    let rs = a
        .output
        .iter()
        .map(|s| response(s))
        .collect::<Result<Vec<_>, _>>()?;
    let sc = Scenario::open(&a.scenario)?;
    let (model, _, lin) = linear_model(&sc, a.at_rest)?;
    if model.marker_id(&l.marker).is_none() {
        let names: Vec<&str> = model
            .markers()
            .iter()
            .filter(|m| m.node.is_some())
            .map(|m| m.name.as_str())
            .take(12)
            .collect();
        return Err(CliError::Solve(format!(
            "{}: --input: no marker '{}' (markers on bodies include: {})",
            sc.file,
            l.marker,
            names.join(", ")
        )));
    }
    let stability = operating_point_stability(&sc.file, &lin)?;
    let freqs = linear_grid(from, to, n);
    let t0 = std::time::Instant::now();
    let r = FrfOptions::default()
        .response(&model, &lin, &[l], &rs, &freqs)
        .map_err(|e| CliError::Solve(format!("{}: frequency response failed: {e}", sc.file)))?;
    let wall = t0.elapsed().as_secs_f64();
    let mut files = Vec::new();
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Output(format!("{}: {e}", dir.display())))?;
        let mut csv = String::from("frequency_hz");
        for c in &r.responses {
            csv += &format!(",{0} magnitude,{0} phase_deg", c.name);
        }
        csv += "\n";
        for (i, f) in r.frequencies_hz.iter().enumerate() {
            csv += &format!("{f}");
            for c in &r.responses {
                csv += &format!(",{},{}", c.magnitude[i], c.phase_deg[i]);
            }
            csv += "\n";
        }
        let p = dir.join("frf.csv");
        driveline::io::atomic::write_atomic(&p, csv.as_bytes())
            .map_err(|e| CliError::Output(format!("{}: {e}", p.display())))?;
        files.push(p.display().to_string());
        for (stem, ylabel, phase) in [
            ("frf_magnitude", "log10 |response| per unit load", false),
            ("frf_phase", "phase (deg)", true),
        ] {
            let mut chart = Chart::new(
                format!(
                    "{} response to {} ({})",
                    if phase { "phase of" } else { "magnitude of" },
                    a.input,
                    sc.spec.name
                ),
                "frequency (Hz)",
                ylabel,
            );
            for c in &r.responses {
                // an exactly zero curve has no logarithm and no phase: it is named in the
                // legend, not drawn at a floor value
                let label = match c.zero {
                    Some(_) => format!("{} (zero, not drawn)", c.name),
                    None => c.name.clone(),
                };
                let y = if c.zero.is_some() {
                    vec![f64::NAN; c.values.len()]
                } else if phase {
                    c.values
                        .iter()
                        .zip(&c.phase_deg)
                        .map(|(v, p)| if v.norm() > 0.0 { *p } else { f64::NAN })
                        .collect()
                } else {
                    // a log scale: resonances span decades; zeros are gaps
                    log10_or_gap(&c.magnitude)
                };
                chart = chart.series(Series::new(label, r.frequencies_hz.clone(), y));
            }
            let stem = dir.join(stem);
            files.extend(
                chart
                    .write(&stem)
                    .map_err(|e| CliError::Output(e.to_string()))?,
            );
        }
    }
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "input": a.input,
            "frequency_response": r,
            "stability": stability,
            "timing": {"wall_s": wall},
            "files": files,
        }));
    }
    println!(
        "frequency response of {} ({}) to a unit {} at {} Hz points from {from} to {to} ({:.1} ms)",
        sc.spec.name,
        sc.file,
        a.input,
        n,
        wall * 1e3
    );
    if let Some(u) = &stability.warning {
        println!("warning: {u}");
    }
    for c in &r.responses {
        if let Some(z) = c.zero {
            println!("  {:<30} {}", c.name, z.describe());
            continue;
        }
        let (i, m) = c
            .magnitude
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, m)| (i, *m))
            .unwrap_or((0, f64::NAN));
        println!(
            "  {:<30} peak |Y| {:.4e} at {:.3} Hz (phase {:.1} deg)",
            c.name, m, r.frequencies_hz[i], c.phase_deg[i]
        );
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
