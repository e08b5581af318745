//! `driveline campbell SCENARIO --rpm FROM:TO:N [--body NAME] [--below HZ] [--json]
//! [--out DIR]`: the Campbell diagram about the direct steady state, the whole train's
//! speeds scaled with the reference body's (see [`driveline::solvers::campbell`]): tracked
//! modes (MAC), whirl and motion labels, excitation orders (`--orders`: multiples of any
//! body's speed, gear-mesh tooth-passing orders; default 1x and 2x of the reference body),
//! the critical speeds and the onset speed of instability; `--out` draws it (SVG and PNG).

use super::modes::{linear_model, positive};
use super::{CliError, print_json};
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use driveline::solvers::campbell::{CampbellOptions, ExcitationOrder};
use driveline::solvers::modal::Whirl;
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
    /// Excitation orders, comma-separated: `N` (N times the reference body's speed),
    /// `N*BODY` (N times BODY's speed), `blades*BODY` (the `blades` count of the
    /// `<load type="propeller">` on BODY times BODY's speed), `mesh:NAME` (tooth-passing
    /// order of gear mesh NAME: pinion teeth times the pinion's speed). Default: `1,2`.
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub orders: Vec<String>,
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

/// One `--orders` item (see [`CampbellArgs::orders`]).
fn parse_order(
    sc: &Scenario,
    model: &driveline::model::Model,
    reference: &str,
    item: &str,
) -> Result<ExcitationOrder, CliError> {
    let item = item.trim();
    let bad = |why: String| CliError::Solve(format!("{}: --orders '{item}': {why}", sc.file));
    let body = |name: &str| -> Result<String, CliError> {
        if model.node_id(name).is_some() {
            Ok(name.to_string())
        } else {
            Err(bad(format!("no body '{name}' in the scenario")))
        }
    };
    let multiple = |n: &str| -> Result<f64, CliError> {
        match n.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
            _ => Err(bad(format!("'{n}' is not a positive number"))),
        }
    };
    if let Some(name) = item.strip_prefix("mesh:") {
        let g = sc
            .spec
            .gear_meshes
            .iter()
            .find(|g| g.name == name)
            .ok_or_else(|| {
                let names: Vec<&str> = sc
                    .spec
                    .gear_meshes
                    .iter()
                    .map(|g| g.name.as_str())
                    .collect();
                bad(format!(
                    "no gear mesh '{name}' (meshes: {})",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ))
            })?;
        let z = g.pinion_tooth_count().ok_or_else(|| {
            bad(format!(
                "gear mesh '{name}' has no tooth count (give pinion_teeth or an ISO 6336 geometry)"
            ))
        })?;
        let pinion = body(&g.pinion)?;
        return Ok(ExcitationOrder::mesh(
            &format!("mesh {name} ({z}x {pinion})"),
            &pinion,
            z,
        ));
    }
    match item.split_once('*') {
        Some((n, b)) if n.trim() == "blades" => {
            let b = body(b.trim())?;
            let z = blade_count(sc, &b).map_err(bad)?;
            Ok(ExcitationOrder {
                label: format!("blades {z}x {b}"),
                ..ExcitationOrder::harmonic(&b, f64::from(z))
            })
        }
        Some((n, b)) => Ok(ExcitationOrder::harmonic(&body(b.trim())?, multiple(n)?)),
        None => Ok(ExcitationOrder::harmonic(reference, multiple(item)?)),
    }
}

/// The blade count of the `<load type="propeller">` acting on `body` (`Err`: why there
/// is none, for a `blades*BODY` order).
fn blade_count(sc: &Scenario, body: &str) -> Result<u32, String> {
    use driveline::spec::{LoadKind, TorqueLawSpec};
    let propellers: Vec<(&str, Option<u32>)> = sc
        .spec
        .loads
        .iter()
        .filter(|l| l.body == body)
        .filter_map(|l| match &l.kind {
            LoadKind::SpeedTorque {
                law: TorqueLawSpec::Propeller { blades, .. },
                ..
            } => Some((l.name.as_str(), *blades)),
            _ => None,
        })
        .collect();
    let counts: Vec<u32> = propellers.iter().filter_map(|p| p.1).collect();
    match (propellers.as_slice(), counts.as_slice()) {
        ([], _) => Err(format!(
            "no <load type=\"propeller\"> acts on '{body}' (blades*{body} is the blades=\"N\" of the <load type=\"propeller\"> of {body}): add blades=\"N\" to the propeller load of {body}, or write the count, e.g. 4*{body}"
        )),
        (_, []) => Err(format!(
            "the <load type=\"propeller\"> of '{body}' ('{}') has no blade count: add blades=\"N\" to it, or write the count, e.g. 4*{body}",
            propellers
                .iter()
                .map(|p| p.0)
                .collect::<Vec<_>>()
                .join("', '")
        )),
        (_, [z, rest @ ..]) if rest.iter().all(|r| r == z) => Ok(*z),
        _ => Err(format!(
            "the propeller loads of '{body}' give different blade counts ({}): write the count, e.g. {}*{body}",
            counts
                .iter()
                .map(|z| z.to_string())
                .collect::<Vec<_>>()
                .join(", "),
            counts[0]
        )),
    }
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
    let items: Vec<String> = if a.orders.is_empty() {
        vec!["1".into(), "2".into()]
    } else {
        a.orders.clone()
    };
    opts.orders = items
        .iter()
        .map(|o| parse_order(&sc, &model, &body, o))
        .collect::<Result<_, _>>()?;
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
        // one colour and one legend entry per class: 150 tracks stay readable
        let mut unstable = (Vec::new(), Vec::new());
        for t in &d.tracks {
            let (x, y): (Vec<f64>, Vec<f64>) = d
                .speeds_rpm
                .iter()
                .zip(&t.points)
                .filter_map(|(s, p)| p.map(|p| (*s, p.frequency_hz)))
                .unzip();
            for (s, p) in d.speeds_rpm.iter().zip(&t.points) {
                if let Some(p) = p.filter(|p| p.unstable) {
                    unstable.0.push(*s);
                    unstable.1.push(p.frequency_hz);
                }
            }
            if x.len() >= 2 {
                let class = match t.whirl {
                    Whirl::None => format!("{:?} modes", t.motion_kind),
                    w => format!("{:?} modes, {w:?} whirl", t.motion_kind),
                };
                chart = chart.series(Series::new(class, x, y));
            }
        }
        for o in &d.orders {
            chart = chart.series(
                Series::new(
                    format!("order {}", o.order.label),
                    d.speeds_rpm.clone(),
                    o.frequencies_hz.clone(),
                )
                .labelled_at_end()
                .colour((0, 0, 0)),
            );
        }
        if !d.critical_speeds.is_empty() {
            chart = chart.series(
                Series::new(
                    "critical speeds",
                    d.critical_speeds.iter().map(|c| c.speed_rpm).collect(),
                    d.critical_speeds.iter().map(|c| c.frequency_hz).collect(),
                )
                .as_points()
                .colour((255, 127, 14)),
            );
        }
        if !unstable.0.is_empty() {
            chart = chart.series(
                Series::new("unstable (growing)", unstable.0, unstable.1)
                    .as_points()
                    .colour((214, 39, 40)),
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
    for o in &d.orders {
        let role = if o.order.body == body {
            "the reference body"
        } else {
            "its own speed, in the train's ratio to the reference"
        };
        println!(
            "order {}: {} x the speed of {} ({role})",
            o.order.label, o.order.multiple, o.order.body
        );
    }
    match &d.stability.onset {
        None => println!("stability: every tracked mode decays at every speed"),
        Some(u) => println!(
            "stability: UNSTABLE from {:.2} rpm{}: track {} ({:?}, {:?} whirl) at {:.4} Hz; {} track(s) grow somewhere in the sweep",
            u.speed_rpm,
            if u.at_sweep_start {
                " (already at the start of its track)"
            } else {
                ""
            },
            u.track,
            u.motion_kind,
            u.whirl,
            u.frequency_hz,
            d.stability.unstable_tracks.len()
        ),
    }
    println!("critical speeds ({} found):", d.critical_speeds.len());
    println!(
        "  {:<24} {:>6} {:>12} {:>12} {:>10} {:<10} {:<9}",
        "order", "track", "rpm", "Hz", "zeta", "motion", "whirl"
    );
    for c in &d.critical_speeds {
        println!(
            "  {:<24} {:>6} {:>12.2} {:>12.4} {:>10.4} {:<10} {:<9}",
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
