//! `driveline modes SCENARIO [--below HZ] [--undamped] [--json] [--out DIR] [--mac OTHER]`:
//! the modes of a scenario linearised about its direct steady state (see
//! [`driveline::solvers::modal`]), each with its frequency, damping, class and where its
//! energy lives, the overdamped poles apart, the stability summary, and with `--out` one
//! CSV of the physical shape per mode and charts of each flexible line's shape; for a
//! scenario with a case on the paper's eight isolators also the suspension modes beside
//! the closed form and the coupled 6x6 (the reduction-gear paper, section 6).

use super::{CliError, print_json};
use driveline::analyses::suspension_full::{SuspensionComparison, SuspensionStudy, suspension_at};
use driveline::io::scenario::Scenario;
use driveline::model::{Model, State};
use driveline::solvers::linearize::{LinearModel, LinearizeOptions};
use driveline::solvers::modal::{
    ModalMethod, ModalOptions, Mode, ModeClass, ModeSet, ModeShape, ShapeMap, StabilitySummary, mac,
};
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `modes`.
#[derive(clap::Args, Debug)]
pub struct ModesArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// Keep only modes at or below this natural frequency (Hz).
    #[arg(long, value_name = "HZ")]
    pub below: Option<f64>,
    /// Undamped modes (damping and gyroscopic terms ignored) instead of the damped ones.
    #[arg(long)]
    pub undamped: bool,
    /// Linearise about the scenario's initial state at rest instead of its direct steady
    /// state (for scenarios without nominal speeds).
    #[arg(long)]
    pub at_rest: bool,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write `modes.csv`, `mode_<k>.csv` (physical shape of each mode) and the shape charts
    /// `mode_<k>_<line>.svg/png` into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Compare with the modes of another scenario (file or built-in name; same options):
    /// MAC of each mode with its best match there, on the DOFs the two share by name.
    #[arg(long, value_name = "OTHER")]
    pub mac: Option<String>,
}

/// Compile a scenario, solve its direct steady state (or take its initial state at rest,
/// `rest`) and linearise about it.
pub(crate) fn linear_model(
    sc: &Scenario,
    rest: bool,
) -> Result<(Model, State, LinearModel), CliError> {
    let model = sc.compile()?;
    let state = if rest {
        State::initial(&model)
    } else {
        super::steady::direct(sc, &model)?.state
    };
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &state)
        .map_err(|e| CliError::Solve(format!("{}: linearisation failed: {e}", sc.file)))?;
    Ok((model, state, lin))
}

/// The suspension modes of `model` (compiled from `sc`) about its steady state `state`,
/// when it has a suspension on the paper's layout.
pub(crate) fn suspension(
    sc: &Scenario,
    model: &Model,
    state: &State,
) -> Result<Option<SuspensionComparison>, CliError> {
    suspension_at(
        &sc.spec,
        model,
        &model.params(),
        state,
        &SuspensionStudy::default(),
    )
    .map_err(|source| CliError::Suspension {
        file: sc.file.clone(),
        source: Box::new(source),
    })
}

/// Check a frequency option: finite and positive.
pub(crate) fn positive(what: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CliError::Solve(format!(
            "{what} must be a positive number, got {v}"
        )))
    }
}

fn csv(set: &ModeSet) -> String {
    let mut s = String::from(
        "index,natural_frequency_hz,frequency_hz,damping_ratio,growth_rate_per_s,unstable,kind,class,whirl,torsional_share,axial_share,lateral_share,other_share,mount_strain_share,dominant_body,dominant_element\n",
    );
    for (i, m) in set.modes.iter().enumerate() {
        s += &format!(
            "{},{},{},{},{},{},{:?},\"{}\",{:?},{},{},{},{},{},{},{}\n",
            i + 1,
            m.natural_frequency_hz,
            m.frequency_hz,
            m.damping().map(|z| z.to_string()).unwrap_or_default(),
            m.eigenvalue.re,
            m.unstable,
            m.kind,
            m.class_label(),
            m.whirl,
            m.motion.torsional,
            m.motion.axial,
            m.motion.lateral,
            m.motion.other,
            m.mount_share,
            m.dominant_body().map_or("", |b| b.name.as_str()),
            m.dominant_element().map_or("", |e| e.name.as_str()),
        );
    }
    s
}

/// One mode's physical shape as CSV: a row per rigid-body DOF and per FE node DOF.
fn shape_csv(shape: &ModeShape) -> String {
    const D: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];
    let mut s = String::from("part,body_or_line,station_m,x_m,dof,re,im\n");
    for b in &shape.bodies {
        for (d, v) in D.iter().zip(&b.dofs) {
            s += &format!("body,{},,,{d},{},{}\n", b.name, v.re, v.im);
        }
    }
    for l in &shape.lines {
        for ((st, x), dofs) in l.station_m.iter().zip(&l.x_m).zip(&l.dofs) {
            for (d, v) in D.iter().zip(dofs) {
                s += &format!("line,{},{st},{x},{d},{},{}\n", l.name, v.re, v.im);
            }
        }
    }
    s
}

/// The stability lines of the text report.
fn stability_text(st: &StabilitySummary) -> String {
    let feeders = |m: &driveline::solvers::modal::StabilityMode| -> String {
        if m.fed_by.is_empty() {
            "no element does positive work on it".into()
        } else {
            m.fed_by
                .iter()
                .map(|w| format!("{} ({}) {:.3e} J/cycle", w.name, w.kind, w.work_per_cycle_j))
                .collect::<Vec<_>>()
                .join(", ")
        }
    };
    let mut s = String::new();
    if st.stable {
        s += "stability: stable (no eigenvalue with Re s > 1e-9 |s|)";
    } else {
        s += &format!(
            "stability: UNSTABLE, {} growing mode(s) (Re s > 1e-9 |s|)",
            st.unstable_count
        );
        for m in &st.unstable {
            s += &format!(
                "\n  unstable: {:.4} Hz {}, zeta {:.5}, growth rate {:.4e} 1/s; fed by (work per cycle at unit modal mass): {}",
                m.natural_frequency_hz,
                m.class,
                m.damping_ratio,
                m.growth_rate_per_s,
                feeders(m)
            );
        }
    }
    if let Some(m) = &st.least_damped {
        s += &format!(
            "\n  least-damped mode: {:.4} Hz {}, zeta {:.5}, Re s {:.4e} 1/s",
            m.natural_frequency_hz, m.class, m.damping_ratio, m.growth_rate_per_s
        );
    }
    s
}

fn mode_json(m: &Mode, shape: Option<&ModeShape>) -> serde_json::Value {
    json!({
        "natural_frequency_hz": m.natural_frequency_hz,
        "frequency_hz": m.frequency_hz,
        "damping_ratio": m.damping(),
        "eigenvalue": [m.eigenvalue.re, m.eigenvalue.im],
        "kind": m.kind,
        "class": m.class,
        "class_label": m.class_label(),
        "motion": m.motion_kind,
        "motion_shares": m.motion,
        "mount_strain_share": m.mount_share,
        "whirl": m.whirl,
        "unstable": m.unstable,
        "growth_rate_per_s": m.growth_rate(),
        "dominant_body": m.dominant_body(),
        "dominant_element": m.dominant_element(),
        "kinetic_energy": m.kinetic_energy,
        "strain_energy": m.strain_energy,
        "energy_feed": m.energy_feed.iter().take(10).collect::<Vec<_>>(),
        "shape": shape,
    })
}

/// The modes of a scenario as `modes` computes them (options `a`): the linear model, the
/// shape map and the mode set.
fn solve(
    sc: &Scenario,
    a: &ModesArgs,
) -> Result<(Model, State, LinearModel, ShapeMap, ModeSet), CliError> {
    let (model, state, lin) = linear_model(sc, a.at_rest)?;
    let opts = ModalOptions {
        method: if a.undamped {
            ModalMethod::Undamped
        } else {
            ModalMethod::Auto
        },
        max_frequency_hz: a.below,
        ..ModalOptions::default()
    };
    let fail = |e: driveline::solvers::linearize::LinearError| {
        CliError::Solve(format!("{}: modes failed: {e}", sc.file))
    };
    let map = ShapeMap::new(&sc.spec, &lin).map_err(fail)?;
    let set = opts.modes_mapped(&lin, &map).map_err(fail)?;
    Ok((model, state, lin, map, set))
}

/// Run `modes`.
pub fn execute(a: &ModesArgs) -> Result<(), CliError> {
    let sc = Scenario::open(&a.scenario)?;
    if let Some(b) = a.below {
        positive("--below", b)?;
    }
    let t0 = std::time::Instant::now();
    let (model, state, lin, map, set) = solve(&sc, a)?;
    // the suspension side by side, when the scenario has one on the paper's layout
    let suspension = suspension(&sc, &model, &state)?;
    let shapes: Vec<ModeShape> = set.modes.iter().map(|m| map.shape(&lin, m)).collect();
    let stability = set.stability();
    // the best MAC match of every mode in the other scenario
    let matches = match &a.mac {
        Some(other) => {
            let osc = Scenario::open(other)?;
            let (_, _, _, _, oset) = solve(&osc, a)?;
            let m = mac(&set, &oset).map_err(|e| CliError::Solve(format!("--mac {other}: {e}")))?;
            Some((
                osc.spec.name.clone(),
                m.iter()
                    .map(|row| {
                        row.iter()
                            .enumerate()
                            .max_by(|x, y| x.1.total_cmp(y.1))
                            .map(|(j, v)| (j, *v, oset.modes[j].natural_frequency_hz))
                    })
                    .collect::<Vec<_>>(),
            ))
        }
        None => None,
    };
    let wall = t0.elapsed().as_secs_f64();
    let mut files = Vec::new();
    if let Some(dir) = &a.out {
        let out_err = |p: &std::path::Path, e: &dyn std::fmt::Display| {
            CliError::Output(format!("{}: {e}", p.display()))
        };
        std::fs::create_dir_all(dir).map_err(|e| out_err(dir, &e))?;
        let p = dir.join("modes.csv");
        driveline::io::atomic::write_atomic(&p, csv(&set).as_bytes())
            .map_err(|e| out_err(&p, &e))?;
        files.push(p.display().to_string());
        for (k, (m, sh)) in set.modes.iter().zip(&shapes).enumerate() {
            let p = dir.join(format!("mode_{}.csv", k + 1));
            driveline::io::atomic::write_atomic(&p, shape_csv(sh).as_bytes())
                .map_err(|e| out_err(&p, &e))?;
            files.push(p.display().to_string());
            // charts of the modes proper only (rigid motions and overdamped poles have no
            // oscillation shape worth a chart)
            if !m.class.is_mode() {
                continue;
            }
            for l in &sh.lines {
                let title = format!(
                    "mode {}: {:.4} Hz, zeta {:.4}, {} - {}",
                    k + 1,
                    m.natural_frequency_hz,
                    m.damping_ratio,
                    m.class_label(),
                    l.name
                );
                let stem = dir.join(format!("mode_{}_{}", k + 1, l.name));
                let w = driveline::io::shape_plot::write_line_shape(l, &title, &stem)
                    .map_err(|e| CliError::Output(e.to_string()))?;
                files.extend(w);
            }
        }
    }
    let overdamped: Vec<&Mode> = set.overdamped_poles().collect();
    let slowest = overdamped
        .iter()
        .map(|m| -m.eigenvalue.re)
        .fold(f64::INFINITY, f64::min);
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "n_dof": lin.n_dof(),
            "n_reduced": lin.n_reduced(),
            "method": set.method,
            "below_hz": a.below,
            "modes": set.modes.iter().zip(&shapes)
                .filter(|(m, _)| m.class != ModeClass::Overdamped)
                .map(|(m, s)| mode_json(m, Some(s))).collect::<Vec<_>>(),
            "overdamped_poles": overdamped.iter().map(|m| json!({
                "eigenvalue": [m.eigenvalue.re, m.eigenvalue.im],
                "decay_rate_per_s": -m.eigenvalue.re,
                "natural_frequency_hz": m.natural_frequency_hz,
                "dominant_body": m.dominant_body(),
            })).collect::<Vec<_>>(),
            "stability": stability,
            "mac": matches.as_ref().map(|(name, v)| json!({
                "other": name,
                "best_match": v.iter().map(|o| o.map(|(j, mac, f)| json!({
                    "other_index": j + 1, "mac": mac, "other_natural_frequency_hz": f,
                }))).collect::<Vec<_>>(),
            })),
            "suspension": suspension,
            "timing": {"wall_s": wall},
            "files": files,
        }));
    }
    let n_modes = set.modes.len() - overdamped.len();
    println!(
        "modes of {} ({}): {} DOFs, {} independent, {:?}, {} modes and {} overdamped poles{} ({:.1} ms)",
        sc.spec.name,
        sc.file,
        lin.n_dof(),
        lin.n_reduced(),
        set.method,
        n_modes,
        overdamped.len(),
        a.below
            .map(|b| format!(" below {b} Hz"))
            .unwrap_or_default(),
        wall * 1e3
    );
    println!(
        "  {:>4} {:>12} {:>12} {:>9} {:<34} {:<22} {:<22}{}",
        "#",
        "f_n Hz",
        "f_d Hz",
        "zeta",
        "class",
        "body (kinetic)",
        "element (strain)",
        if matches.is_some() {
            "  best MAC match"
        } else {
            ""
        }
    );
    for (i, m) in set.modes.iter().enumerate() {
        if m.class == ModeClass::Overdamped {
            continue;
        }
        let b = m
            .dominant_body()
            .map(|b| format!("{} {:.0} %", b.name, 100.0 * b.fraction))
            .unwrap_or_default();
        let e = m
            .dominant_element()
            .map(|e| format!("{} {:.0} %", e.name, 100.0 * e.fraction))
            .unwrap_or_default();
        let zeta = m
            .damping()
            .map(|z| format!("{z:.4}"))
            .unwrap_or_else(|| "-".into());
        let flag = if m.unstable { "  << UNSTABLE" } else { "" };
        let mm = matches
            .as_ref()
            .and_then(|(_, v)| v[i])
            .map(|(j, mac, f)| format!("  #{} {:.3} Hz MAC {:.3}", j + 1, f, mac))
            .unwrap_or_default();
        println!(
            "  {:>4} {:>12.4} {:>12.4} {:>9} {:<34} {:<22} {:<22}{mm}{flag}",
            i + 1,
            m.natural_frequency_hz,
            m.frequency_hz,
            zeta,
            m.class_label(),
            b,
            e
        );
    }
    if overdamped.is_empty() {
        println!("overdamped poles: none");
    } else {
        println!(
            "overdamped poles: {}, slowest decay rate {:.4e} 1/s (listed in --json, not as modes)",
            overdamped.len(),
            slowest
        );
    }
    println!("{}", stability_text(&stability));
    if let Some(s) = &suspension {
        println!();
        print!("{}", s.table());
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
