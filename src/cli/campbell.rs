//! `driveline campbell SCENARIO --rpm FROM:TO:N [--body NAME] [--below HZ] [--json]
//! [--out DIR]`: the Campbell diagram about the direct steady state, the whole train's
//! speeds scaled with the reference body's (see [`driveline::solvers::campbell`]): tracked
//! modes (MAC), whirl and motion labels, 1x and 2x orders of the reference body and the
//! critical speeds; `--out` draws it (SVG and PNG).

use super::modes::{linear_model, positive};
use super::{CliError, print_json};
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use driveline::solvers::campbell::{CampbellOptions, ExcitationOrder};
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `campbell`.
#[derive(clap::Args, Debug)]
pub struct CampbellArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// Speeds of the reference body (rpm): FROM:TO:N, N >= 2 points, both ends included.
    #[arg(long, value_name = "FROM:TO:N")]
    pub rpm: String,
    /// Reference body (default: the first body that turns in the steady state).
    #[arg(long)]
    pub body: Option<String>,
    /// Track modes up to this frequency (Hz).
    #[arg(long, value_name = "HZ", default_value_t = 500.0)]
    pub below: f64,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write `campbell.svg` and `campbell.png` into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Parse `FROM:TO:N` (N >= 2, finite ends).
pub(crate) fn parse_range(what: &str, s: &str) -> Result<(f64, f64, usize), CliError> {
    let bad = || {
        CliError::Solve(format!(
            "{what} '{s}': expected FROM:TO:N with numbers FROM < TO and an integer N >= 2"
        ))
    };
    let p: Vec<&str> = s.split(':').collect();
    if p.len() != 3 {
        return Err(bad());
    }
    let from: f64 = p[0].trim().parse().map_err(|_| bad())?;
    let to: f64 = p[1].trim().parse().map_err(|_| bad())?;
    let n: usize = p[2].trim().parse().map_err(|_| bad())?;
    if !(from.is_finite() && to.is_finite() && from < to && n >= 2) {
        return Err(bad());
    }
    Ok((from, to, n))
}

/// Run `campbell`.
pub fn execute(a: &CampbellArgs) -> Result<(), CliError> {
    let (from, to, n) = parse_range("--rpm", &a.rpm)?;
    if from < 0.0 {
        return Err(CliError::Solve(format!(
            "--rpm '{}': speeds must be >= 0",
            a.rpm
        )));
    }
    positive("--below", a.below)?;
    let sc = Scenario::open(&a.scenario)?;
    let (model, state, _) = linear_model(&sc, false)?;
    let body = match &a.body {
        Some(b) => b.clone(),
        None => model
            .bodies()
            .iter()
            .find(|b| {
                let o = model.nodes()[b.node.index()].dof_offset + 3;
                (state.v[o].powi(2) + state.v[o + 1].powi(2) + state.v[o + 2].powi(2)) > 0.0
            })
            .map(|b| b.name.clone())
            .ok_or_else(|| {
                CliError::Solve(format!(
                    "{}: no body turns in the steady state; give --body",
                    sc.file
                ))
            })?,
    };
    let mut opts = CampbellOptions::new(&body, CampbellOptions::rpm_range(from, to, n));
    opts.modal.max_frequency_hz = Some(a.below);
    opts.orders = vec![
        ExcitationOrder::once_per_revolution(&body),
        ExcitationOrder::harmonic(&body, 2.0),
    ];
    let t0 = std::time::Instant::now();
    let d = opts
        .run(&model, &model.params(), &state)
        .map_err(|e| CliError::Solve(format!("{}: Campbell diagram failed: {e}", sc.file)))?;
    let wall = t0.elapsed().as_secs_f64();
    let mut files = Vec::new();
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Output(format!("{}: {e}", dir.display())))?;
        let mut chart = Chart::new(
            format!("Campbell diagram of {} (reference {body})", sc.spec.name),
            format!("{body} speed (rpm)"),
            "frequency (Hz)",
        );
        for t in &d.tracks {
            let (x, y): (Vec<f64>, Vec<f64>) = d
                .speeds_rpm
                .iter()
                .zip(&t.points)
                .filter_map(|(s, p)| p.map(|p| (*s, p.frequency_hz)))
                .unzip();
            if x.len() >= 2 {
                chart = chart.series(Series::new(
                    format!("mode {} ({:?}, {:?})", t.id, t.motion_kind, t.whirl),
                    x,
                    y,
                ));
            }
        }
        for o in &d.orders {
            chart = chart.series(Series::new(
                o.order.label.clone(),
                d.speeds_rpm.clone(),
                o.frequencies_hz.clone(),
            ));
        }
        if !d.critical_speeds.is_empty() {
            chart = chart.series(
                Series::new(
                    "critical speeds",
                    d.critical_speeds.iter().map(|c| c.speed_rpm).collect(),
                    d.critical_speeds.iter().map(|c| c.frequency_hz).collect(),
                )
                .as_points(),
            );
        }
        let stem = dir.join("campbell");
        files.extend(
            chart
                .write(&stem)
                .map_err(|e| CliError::Output(e.to_string()))?,
        );
    }
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "campbell": d,
            "timing": {"wall_s": wall},
            "files": files,
        }));
    }
    println!(
        "Campbell diagram of {} ({}): {} speeds of {body} from {from} to {to} rpm, {} tracks below {} Hz ({:.2} s)",
        sc.spec.name,
        sc.file,
        n,
        d.tracks.len(),
        a.below,
        wall
    );
    println!("critical speeds ({} found):", d.critical_speeds.len());
    println!(
        "  {:<10} {:>6} {:>12} {:>12} {:>10} {:<10} {:<9}",
        "order", "track", "rpm", "Hz", "zeta", "motion", "whirl"
    );
    for c in &d.critical_speeds {
        println!(
            "  {:<10} {:>6} {:>12.2} {:>12.4} {:>10.4} {:<10} {:<9}",
            c.order,
            c.track,
            c.speed_rpm,
            c.frequency_hz,
            c.damping_ratio,
            format!("{:?}", c.motion_kind),
            format!("{:?}", c.whirl)
        );
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
