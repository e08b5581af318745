//! `driveline align SCENARIO [--line NAME] [--hot] [--json] [--out DIR]`: shaft alignment
//! of a scenario's beam line (the couplings paper, "Shafting system calculations"): bearing reactions
//! under self-weight, the reaction influence-coefficient matrix, and the deflection, slope,
//! moment and shear lines, solved exactly by transfer matrices at 0 Hz
//! ([`driveline::analyses::alignment`]).
//!
//! The line is a flexible body's beam line ([`from_spec::alignment_line`]): its segments,
//! its supports as rigid bearings, point masses and bodies hung only on it (the propeller)
//! as weights; `--line` picks the flexible body when the scenario has several. A scenario
//! without flexible bodies is aligned as its line of links and quill shafts
//! ([`from_spec::quill_alignment_line`]: the UUV shaft; couplings as moment releases with
//! their bending spring, ball bearings as rigid bearings; x reported in scenario X).

use super::tmm::chain_error;
use super::{CliError, print_json};
use driveline::analyses::alignment::{AlignmentReport, Condition, LinePoint, PlaneSolution};
use driveline::analyses::tmm::from_spec;
use driveline::analyses::tmm::from_spec::SpecChainError;
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use serde_json::json;
use std::path::{Path, PathBuf};

/// Arguments of `align`.
#[derive(clap::Args, Debug)]
pub struct AlignArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// The flexible body whose beam line is aligned (default: the only one).
    #[arg(long)]
    pub line: Option<String>,
    /// Operating (hot) offsets instead of the installation (cold) ones.
    #[arg(long)]
    pub hot: bool,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write line.csv, influence.csv and deflection/moment charts (SVG and PNG) here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The alignment of a scenario's line: `(line name, report in scenario X, gravity)`.
/// A flexible body's beam line (`--line`, or the only flexible body), else the line of
/// links and quill shafts ([`from_spec::quill_alignment_line`]).
pub fn align(
    sc: &Scenario,
    line: Option<&str>,
    hot: bool,
) -> Result<(String, AlignmentReport, f64), CliError> {
    let cond = if hot { Condition::Hot } else { Condition::Cold };
    let name = match line {
        Some(n) => Some(n.to_string()),
        None => match sc.spec.flexible_bodies.as_slice() {
            [f] => Some(f.name.clone()),
            [] => None,
            many => {
                return Err(CliError::Solve(format!(
                    "{}: several flexible bodies ({}): choose one with --line",
                    sc.file,
                    many.iter()
                        .map(|f| f.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
        },
    };
    let solve = |l: &driveline::analyses::alignment::ShaftLine, what: &str| {
        l.solve(cond)
            .map_err(|e| CliError::Solve(format!("{}: alignment of {what}: {e}", sc.file)))
    };
    match name {
        Some(name) => {
            let l = from_spec::alignment_line(&sc.spec, &name).map_err(|e| chain_error(sc, e))?;
            let r = solve(&l, &format!("'{name}'"))?;
            Ok((name, r, l.gravity))
        }
        None => {
            let q = from_spec::quill_alignment_line(&sc.spec).map_err(|e| {
                chain_error(
                    sc,
                    match e {
                        SpecChainError::NotAChain(m) => SpecChainError::NotAChain(format!(
                            "align needs a beam line (no flexible body) or links joined by quill shafts: {m}"
                        )),
                        e => e,
                    },
                )
            })?;
            let mut r = solve(&q.line, "the quill-shaft line")?;
            for p in [&mut r.vertical, &mut r.horizontal] {
                for b in &mut p.reactions {
                    b.x = q.scenario_x(b.x);
                }
                for pt in &mut p.line {
                    pt.x = q.scenario_x(pt.x);
                }
            }
            Ok(("quill_shafts".into(), r, q.line.gravity))
        }
    }
}

fn plane_json(p: &PlaneSolution) -> serde_json::Value {
    json!({
        "reactions": p.reactions.iter().map(|r| json!({
            "name": r.name, "x_m": r.x, "offset_m": r.offset, "reaction_n": r.reaction,
        })).collect::<Vec<_>>(),
        "couplings": p.couplings.iter().map(|c| json!({
            "name": c.name, "slope_jump_rad": c.slope_jump, "moment_nm": c.moment,
        })).collect::<Vec<_>>(),
        "line": p.line.iter().map(|q| json!({
            "x_m": q.x, "deflection_m": q.deflection, "slope_rad": q.slope,
            "moment_nm": q.moment, "shear_n": q.shear,
        })).collect::<Vec<_>>(),
    })
}

/// Run `align`.
pub fn execute(a: &AlignArgs) -> Result<(), CliError> {
    let sc = Scenario::open(&a.scenario)?;
    let (name, r, g) = align(&sc, a.line.as_deref(), a.hot)?;
    if let Some(dir) = &a.out {
        write_out(dir, &r)?;
    }
    let names: Vec<&str> = r
        .vertical
        .reactions
        .iter()
        .map(|b| b.name.as_str())
        .collect();
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "line": name,
            "condition": if a.hot { "hot" } else { "cold" },
            "gravity_m_s2": g,
            "bearings": names,
            "vertical": plane_json(&r.vertical),
            "horizontal": plane_json(&r.horizontal),
            "influence_n_per_m": r.influence,
            "iterations": r.iterations,
        }));
    }
    println!(
        "scenario {} ({}): alignment of line '{name}' ({}, g = {g} m/s^2)",
        sc.spec.name,
        sc.file,
        if a.hot { "hot" } else { "cold" }
    );
    let total: f64 = r.vertical.reactions.iter().map(|b| b.reaction).sum();
    println!(
        "{:<10} {:>12} {:>14} {:>16}",
        "bearing", "x m", "offset mm", "reaction kN"
    );
    for b in &r.vertical.reactions {
        println!(
            "{:<10} {:>12.4} {:>14.4} {:>16.4}",
            b.name,
            b.x,
            b.offset * 1e3,
            b.reaction * 1e-3
        );
    }
    println!(
        "{:<10} {:>12} {:>14} {:>16.4}",
        "total",
        "",
        "",
        total * 1e-3
    );
    // over the deflection line, which has a point at every FE node of a beam line
    let largest = |f: fn(&LinePoint) -> f64| {
        r.vertical
            .line
            .iter()
            .fold((0.0f64, f64::NAN), |(v, x), p| {
                if f(p).abs() > v {
                    (f(p).abs(), p.x)
                } else {
                    (v, x)
                }
            })
    };
    let ((wmax, wx), (mmax, mx)) = (largest(|p| p.deflection), largest(|p| p.moment));
    println!(
        "largest deflection {:.4} mm at X = {:.3} m, largest bending moment {:.4} kN m at X = {:.3} m",
        wmax * 1e3,
        wx,
        mmax * 1e-3,
        mx
    );
    println!(
        "influence coefficients dR_i/d offset_j (kN/mm), rows and columns {}",
        names.join(" ")
    );
    for row in &r.influence {
        let cells: Vec<String> = row.iter().map(|v| format!("{:>10.3}", v * 1e-6)).collect();
        println!("  {}", cells.join(" "));
    }
    Ok(())
}

fn write_out(dir: &Path, r: &AlignmentReport) -> Result<(), CliError> {
    let err = |e: std::io::Error| CliError::Output(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(err)?;
    let mut csv = String::from("x_m,deflection_m,slope_rad,moment_nm,shear_n\n");
    for p in &r.vertical.line {
        csv += &format!(
            "{:e},{:e},{:e},{:e},{:e}\n",
            p.x, p.deflection, p.slope, p.moment, p.shear
        );
    }
    driveline::io::atomic::write_atomic(&dir.join("line.csv"), csv.as_bytes()).map_err(err)?;
    let mut inf = String::new();
    for row in &r.influence {
        inf += &row
            .iter()
            .map(|v| format!("{v:e}"))
            .collect::<Vec<_>>()
            .join(",");
        inf.push('\n');
    }
    driveline::io::atomic::write_atomic(&dir.join("influence.csv"), inf.as_bytes()).map_err(err)?;
    let x: Vec<f64> = r.vertical.line.iter().map(|p| p.x).collect();
    let pl = |e: driveline::io::plot::PlotError| CliError::Output(e.to_string());
    Chart::new("deflection (vertical plane)", "x (m)", "deflection (mm)")
        .series(Series::new(
            "deflection",
            x.clone(),
            r.vertical.line.iter().map(|p| p.deflection * 1e3).collect(),
        ))
        .write(&dir.join("deflection"))
        .map_err(pl)?;
    Chart::new("bending moment (vertical plane)", "x (m)", "moment (kN m)")
        .series(Series::new(
            "moment",
            x,
            r.vertical.line.iter().map(|p| p.moment * 1e-3).collect(),
        ))
        .write(&dir.join("moment"))
        .map_err(pl)?;
    Ok(())
}
