//! `driveline tmm SCENARIO [--line NAME] [--motion torsional|bending] [--modes N] [--json]
//! [--out DIR]`: free vibration of a scenario's shaft line by the transfer-matrix method
//! (the couplings paper, Figs. 15-20), with the root search checked against an FE Sturm count.
//!
//! Which chain: by default the scenario's torsional chain
//! ([`from_spec::torsional_chain`]: bodies as lumped inertias, quill shafts, torsional
//! springs and couplings as in-line springs, prescribed speeds holding the angle; the UUV
//! shaft, the torsional-chain benchmark). With `--line NAME` the beam line of flexible body
//! `NAME` alone ([`from_spec::line_chain`], the reference shaft line in `hard_mounted`),
//! torsional or bending: its mode shapes are sampled at every node of the body's FE mesh,
//! charted against axial position X (m) with the supports marked, and the place of each
//! mode's largest amplitude is named (a station, or the span between two supports).
//! Anything else (gear meshes, branches) fails with a message naming the element.

use super::{CliError, print_json};
use driveline::analyses::chain_sweep::first_modes;
use driveline::analyses::tmm::from_spec::{LineAxis, SpecChain, SpecChainError, StationRole};
use driveline::analyses::tmm::{Motion, StationKind, TmmMode, from_spec};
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
    let shapes: Vec<Shape> = elastic.iter().map(|m| Shape::of(&c, m)).collect();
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
    let stations_json: Vec<serde_json::Value> = c
        .stations
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let mut v = json!({
                "name": s,
                "bodies": c.bodies.get(i),
                "inertia_kg_m2": c.inertias.get(i),
            });
            if let Some(m) = c.masses.get(i) {
                v["mass_kg"] = json!(m);
            }
            if let Some(x) = c.axis.as_ref().and_then(|ax| ax.station_x.get(i)) {
                v["x_m"] = json!(x);
            }
            v
        })
        .collect();
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "line": a.line,
            "motion": motion_name,
            "stations": stations_json,
            "held": c.held,
            "springs": c.springs.iter().map(|(n, k, d)| json!({
                "elements": n, "stiffness_nm_per_rad": k, "damping_nms_per_rad": d,
            })).collect::<Vec<_>>(),
            "rigid_modes": rigid,
            "modes": elastic.iter().zip(&shapes).enumerate().map(|(i, (m, s))| json!({
                "index": i + 1,
                "frequency_hz": m.frequency_hz,
                "multiplicity": m.multiplicity,
                "shape": s.at_stations,
                "largest_at": s.largest_at,
                "line_shape": s.line.as_ref().map(|(x, w)| json!({"x_m": x, "displacement": w})),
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
        println!("{:>4}  {:>16.6}  {}", i + 1, m.frequency_hz, s.largest_at);
    }
    Ok(())
}

/// A mode's shape: the displacement (angle or deflection) at every named station and,
/// for a flexible body's line, along it at every FE node (global X, m), normalised so
/// that the largest displacement is 1, and where that largest displacement is.
struct Shape {
    at_stations: Vec<f64>,
    /// `(global X m, displacement)` along a line
    line: Option<(Vec<f64>, Vec<f64>)>,
    largest_at: String,
}

impl Shape {
    fn of(c: &SpecChain, m: &TmmMode) -> Self {
        let Some(r) = m.shape.as_ref() else {
            return Self {
                at_stations: Vec::new(),
                line: None,
                largest_at: "no shape computed".into(),
            };
        };
        let stations: Vec<f64> = c
            .stations
            .iter()
            .map(|s| r.at(s).map_or(0.0, |st| st[0].re))
            .collect();
        // the samples along the main chain: its start and every field step
        let samples: Vec<(f64, f64)> = r
            .stations
            .iter()
            .filter(|st| {
                st.branch.is_empty()
                    && matches!(
                        st.kind,
                        StationKind::Start | StationKind::InField | StationKind::FieldEnd
                    )
            })
            .map(|st| (st.x, st.re[0]))
            .collect();
        let signed_max = |v: &mut dyn Iterator<Item = f64>| {
            v.fold(0.0f64, |b, x| if x.abs() > b.abs() { x } else { b })
        };
        let Some(axis) = c.axis.as_ref() else {
            let big = signed_max(&mut stations.iter().copied());
            let at = stations
                .iter()
                .position(|v| *v == big && big != 0.0)
                .map_or("-".to_string(), |j| format!("station {}", c.stations[j]));
            return Self {
                at_stations: stations.iter().map(|v| scale(*v, big)).collect(),
                line: None,
                largest_at: at,
            };
        };
        let big = signed_max(&mut samples.iter().map(|p| p.1));
        let largest_at = samples
            .iter()
            .find(|p| p.1 == big && big != 0.0)
            .map_or("-".to_string(), |p| {
                locate(axis, &c.stations, axis.global_x(p.0))
            });
        Self {
            at_stations: stations.iter().map(|v| scale(*v, big)).collect(),
            line: Some((
                samples.iter().map(|p| axis.global_x(p.0)).collect(),
                samples.iter().map(|p| scale(p.1, big)).collect(),
            )),
            largest_at,
        }
    }
}

fn scale(v: f64, big: f64) -> f64 {
    if big != 0.0 { v / big } else { 0.0 }
}

/// Where global X `x` lies on a line: at a station (within 1 mm), or in the span between
/// the supports (bearings, clamps) on either side, or on an overhang beyond the last one.
fn locate(axis: &LineAxis, stations: &[String], x: f64) -> String {
    let near = axis.station_x.iter().position(|sx| (sx - x).abs() <= 1e-3);
    if let Some(j) = near {
        return format!("{} (X = {:.3} m)", stations[j], axis.station_x[j]);
    }
    // order along the line
    let along = |gx: f64| (gx - axis.x_start) * axis.direction;
    let s = along(x);
    let supports = (0..stations.len()).filter(|&j| {
        matches!(
            axis.station_kinds[j],
            StationRole::Support | StationRole::Grounded
        )
    });
    let (mut before, mut after): (Option<usize>, Option<usize>) = (None, None);
    for j in supports {
        let sj = along(axis.station_x[j]);
        if sj < s && before.is_none_or(|b| along(axis.station_x[b]) < sj) {
            before = Some(j);
        }
        if sj > s && after.is_none_or(|a| along(axis.station_x[a]) > sj) {
            after = Some(j);
        }
    }
    let place = match (before, after) {
        (Some(b), Some(a)) => format!("span {}-{}", stations[b], stations[a]),
        (Some(b), None) => format!("overhang beyond {}", stations[b]),
        (None, Some(a)) => format!("overhang before {}", stations[a]),
        (None, None) => "the unsupported line".to_string(),
    };
    format!("{place} (X = {x:.3} m)")
}

fn write_out(dir: &PathBuf, c: &SpecChain, f: &[f64], shapes: &[Shape]) -> Result<(), CliError> {
    let err = |e: std::io::Error| CliError::Output(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(err)?;
    let mut csv = String::from("mode,frequency_hz");
    for s in &c.stations {
        csv += &format!(",{s}");
    }
    csv.push('\n');
    for (i, (fi, s)) in f.iter().zip(shapes).enumerate() {
        csv += &format!("{},{fi:e}", i + 1);
        for v in &s.at_stations {
            csv += &format!(",{v:e}");
        }
        csv.push('\n');
    }
    driveline::io::atomic::write_atomic(&dir.join("modes.csv"), csv.as_bytes()).map_err(err)?;
    let pl = |e: driveline::io::plot::PlotError| CliError::Output(e.to_string());
    let Some(axis) = c.axis.as_ref() else {
        // the rigid bodies' torsional chain: one value per station
        let x: Vec<f64> = (0..c.stations.len()).map(|i| i as f64).collect();
        let mut chart = Chart::new(
            "mode shapes (transfer matrices)",
            "station index (chain order)",
            "normalised displacement",
        );
        for (i, (fi, s)) in f.iter().zip(shapes).enumerate() {
            chart = chart.series(Series::new(
                format!("mode {} {fi:.2} Hz", i + 1),
                x.clone(),
                s.at_stations.clone(),
            ));
        }
        chart.write(&dir.join("mode_shapes")).map_err(pl)?;
        return Ok(());
    };
    // a line: every FE node, one column per mode
    let mut csv = String::from("x_m");
    for i in 0..shapes.len() {
        csv += &format!(",mode_{}", i + 1);
    }
    csv.push('\n');
    if let Some((x0, _)) = shapes.first().and_then(|s| s.line.as_ref()) {
        for (k, x) in x0.iter().enumerate() {
            csv += &format!("{x:e}");
            for s in shapes {
                let v = s.line.as_ref().and_then(|(_, w)| w.get(k)).copied();
                csv += &v.map_or(",".to_string(), |v| format!(",{v:e}"));
            }
            csv.push('\n');
        }
    }
    driveline::io::atomic::write_atomic(&dir.join("mode_lines.csv"), csv.as_bytes())
        .map_err(err)?;
    let mut chart = Chart::new(
        "mode shapes along the line (transfer matrices)",
        "axial position X (m)",
        "normalised displacement",
    );
    for (i, (fi, s)) in f.iter().zip(shapes).enumerate() {
        if let Some((x, w)) = &s.line {
            chart = chart.series(Series::new(
                format!("mode {} {fi:.2} Hz", i + 1),
                x.clone(),
                w.clone(),
            ));
        }
    }
    let (sx, sy): (Vec<f64>, Vec<f64>) = axis
        .station_kinds
        .iter()
        .zip(&axis.station_x)
        .filter(|(k, _)| matches!(k, StationRole::Support | StationRole::Grounded))
        .map(|(_, x)| (*x, 0.0))
        .unzip();
    if !sx.is_empty() {
        chart = chart.series(Series::new("supports", sx, sy).as_points());
    }
    chart.write(&dir.join("mode_shapes")).map_err(pl)?;
    Ok(())
}
