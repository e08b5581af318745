//! `driveline tmm SCENARIO [--line NAME] [--motion torsional|bending] [--modes N] [--json]
//! [--out DIR]`: free vibration of a scenario's shaft line by the transfer-matrix method
//! (the couplings paper, Figs. 15-20), with the root search checked against an FE Sturm count.
//!
//! Which chain: by default the scenario's torsional chain
//! ([`from_spec::torsional_chain`]: bodies as lumped inertias, quill shafts, torsional
//! springs and couplings as in-line springs, prescribed speeds holding the angle; the UUV
//! shaft, the torsional-chain benchmark). With `--line NAME` the beam line of flexible body
//! `NAME` alone ([`from_spec::line_chain`], the reference shaft line in `hard_mounted`),
//! torsional or bending. Anything else (gear meshes, branches) fails with a message naming
//! the element.

use super::{CliError, print_json};
use driveline::analyses::chain_sweep::first_modes;
use driveline::analyses::tmm::from_spec::{SpecChain, SpecChainError};
use driveline::analyses::tmm::{Motion, from_spec};
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `tmm`.
#[derive(clap::Args, Debug)]
pub struct TmmArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// Analyse the beam line of this flexible body alone (default: the torsional chain of
    /// the bodies).
    #[arg(long)]
    pub line: Option<String>,
    /// Motion of a `--line` chain.
    #[arg(long, value_parser = ["torsional", "bending"], default_value = "torsional")]
    pub motion: String,
    /// Number of natural frequencies (rigid-body modes excluded).
    #[arg(long, default_value_t = 5)]
    pub modes: usize,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write modes.csv and a mode-shape chart (SVG and PNG) here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// A mapping error, located at the element it names when the scenario defines it.
pub(super) fn chain_error(sc: &Scenario, e: SpecChainError) -> CliError {
    match &e {
        SpecChainError::Unsupported { name, .. } => {
            CliError::Scenario(sc.error_at(name, e.to_string()))
        }
        SpecChainError::Spec(s) => CliError::Scenario(sc.spec_error(s)),
        _ => CliError::Solve(format!("{}: {e}", sc.file)),
    }
}

/// The chain of a scenario for `tmm` (see the module documentation).
pub fn chain_of(sc: &Scenario, line: Option<&str>, motion: Motion) -> Result<SpecChain, CliError> {
    match line {
        None => from_spec::torsional_chain(&sc.spec),
        Some(n) => from_spec::line_chain(&sc.spec, n, motion),
    }
    .map_err(|e| chain_error(sc, e))
}

/// Run `tmm`.
pub fn execute(a: &TmmArgs) -> Result<(), CliError> {
    if a.modes == 0 {
        return Err(CliError::Solve("--modes must be at least 1".into()));
    }
    let sc = Scenario::open(&a.scenario)?;
    let motion = if a.motion == "bending" {
        Motion::Bending
    } else {
        Motion::Torsional
    };
    if a.line.is_none() && motion == Motion::Bending {
        return Err(CliError::Solve(
            "--motion bending needs --line NAME (a flexible body's beam line)".into(),
        ));
    }
    let c = chain_of(&sc, a.line.as_deref(), motion)?;
    let fv = first_modes(&c, a.modes).map_err(|e| {
        CliError::Solve(format!("{}: transfer-matrix free vibration: {e}", sc.file))
    })?;
    let rigid = fv.modes.iter().filter(|m| m.frequency_hz == 0.0).count();
    let elastic: Vec<_> = fv
        .modes
        .iter()
        .filter(|m| m.frequency_hz > 0.0)
        .take(a.modes)
        .collect();
    // shapes: the displacement (angle or deflection) at every named station, largest 1
    let shapes: Vec<Vec<f64>> = elastic
        .iter()
        .map(|m| {
            let v: Vec<f64> = c
                .stations
                .iter()
                .map(|s| {
                    m.shape
                        .as_ref()
                        .and_then(|r| r.at(s))
                        .map_or(0.0, |st| st[0].re)
                })
                .collect();
            let big = v
                .iter()
                .fold(0.0f64, |b, x| if x.abs() > b.abs() { *x } else { b });
            v.iter()
                .map(|x| if big != 0.0 { x / big } else { 0.0 })
                .collect()
        })
        .collect();
    let motion_name = if motion == Motion::Bending {
        "bending"
    } else {
        "torsional"
    };
    let check = fv.check.map(|k| {
        json!({"fe_dofs": k.fe_dofs, "fe_count": k.fe_count, "tmm_count": k.tmm_count,
               "rigid_modes": k.rigid_modes, "passed": k.passed})
    });
    if let Some(dir) = &a.out {
        write_out(
            dir,
            &c,
            &elastic.iter().map(|m| m.frequency_hz).collect::<Vec<_>>(),
            &shapes,
        )?;
    }
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "line": a.line,
            "motion": motion_name,
            "stations": c.stations.iter().enumerate().map(|(i, s)| json!({
                "name": s,
                "bodies": c.bodies.get(i),
                "inertia_kg_m2": c.inertias.get(i),
            })).collect::<Vec<_>>(),
            "held": c.held,
            "springs": c.springs.iter().map(|(n, k, d)| json!({
                "elements": n, "stiffness_nm_per_rad": k, "damping_nms_per_rad": d,
            })).collect::<Vec<_>>(),
            "rigid_modes": rigid,
            "modes": elastic.iter().zip(&shapes).enumerate().map(|(i, (m, s))| json!({
                "index": i + 1,
                "frequency_hz": m.frequency_hz,
                "multiplicity": m.multiplicity,
                "shape": s,
            })).collect::<Vec<_>>(),
            "check": check,
            "evaluations": fv.evaluations,
        }));
    }
    println!(
        "scenario {} ({}): {} transfer-matrix chain{} of {} stations, {} held",
        sc.spec.name,
        sc.file,
        motion_name,
        a.line
            .as_ref()
            .map(|l| format!(" of line '{l}'"))
            .unwrap_or_default(),
        c.stations.len(),
        if c.held.is_empty() {
            "none".to_string()
        } else {
            c.held.join(", ")
        }
    );
    if let Some(k) = fv.check {
        println!(
            "root check: {} FE eigenvalues, {} roots in the band ({}), {} rigid-body modes",
            k.fe_count,
            k.tmm_count,
            if k.passed { "passed" } else { "FAILED" },
            rigid
        );
    }
    println!("{:>4}  {:>16}  largest at", "mode", "frequency Hz");
    for (i, (m, s)) in elastic.iter().zip(&shapes).enumerate() {
        let at = s
            .iter()
            .position(|v| *v == 1.0)
            .map_or("-", |j| c.stations[j].as_str());
        println!("{:>4}  {:>16.6}  {at}", i + 1, m.frequency_hz);
    }
    Ok(())
}

fn write_out(dir: &PathBuf, c: &SpecChain, f: &[f64], shapes: &[Vec<f64>]) -> Result<(), CliError> {
    let err = |e: std::io::Error| CliError::Output(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(err)?;
    let mut csv = String::from("mode,frequency_hz");
    for s in &c.stations {
        csv += &format!(",{s}");
    }
    csv.push('\n');
    for (i, (fi, s)) in f.iter().zip(shapes).enumerate() {
        csv += &format!("{},{fi:e}", i + 1);
        for v in s {
            csv += &format!(",{v:e}");
        }
        csv.push('\n');
    }
    driveline::io::atomic::write_atomic(&dir.join("modes.csv"), csv.as_bytes()).map_err(err)?;
    let x: Vec<f64> = (0..c.stations.len()).map(|i| i as f64).collect();
    let mut chart = Chart::new(
        "mode shapes (transfer matrices)",
        "station index",
        "normalised displacement",
    );
    for (i, (fi, s)) in f.iter().zip(shapes).enumerate() {
        chart = chart.series(Series::new(
            format!("mode {} {fi:.2} Hz", i + 1),
            x.clone(),
            s.clone(),
        ));
    }
    chart
        .write(&dir.join("mode_shapes"))
        .map_err(|e| CliError::Output(e.to_string()))?;
    Ok(())
}
