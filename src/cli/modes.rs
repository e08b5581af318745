//! `driveline modes SCENARIO [--below HZ] [--undamped] [--json] [--out DIR]`: the modes of
//! a scenario linearised about its direct steady state (see [`driveline::solvers::modal`]),
//! each with its frequency, damping, motion class and where its energy lives; for a
//! scenario with a case on the paper's eight isolators also the suspension modes beside
//! the closed form and the coupled 6x6 (the reduction-gear paper, section 6).

use super::{CliError, print_json};
use driveline::analyses::suspension_full::{SuspensionComparison, SuspensionStudy, suspension_at};
use driveline::io::scenario::Scenario;
use driveline::model::{Model, State};
use driveline::solvers::linearize::{LinearModel, LinearizeOptions};
use driveline::solvers::modal::{ModalMethod, ModalOptions, ModeSet};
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
    /// Write `modes.csv` into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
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
        "index,natural_frequency_hz,frequency_hz,damping_ratio,kind,motion,whirl,dominant_body,dominant_element\n",
    );
    for (i, m) in set.modes.iter().enumerate() {
        s += &format!(
            "{},{},{},{},{:?},{:?},{:?},{},{}\n",
            i + 1,
            m.natural_frequency_hz,
            m.frequency_hz,
            m.damping_ratio,
            m.kind,
            m.motion_kind,
            m.whirl,
            m.dominant_body().map_or("", |b| b.name.as_str()),
            m.dominant_element().map_or("", |e| e.name.as_str()),
        );
    }
    s
}

/// Run `modes`.
pub fn execute(a: &ModesArgs) -> Result<(), CliError> {
    let sc = Scenario::open(&a.scenario)?;
    if let Some(b) = a.below {
        positive("--below", b)?;
    }
    let t0 = std::time::Instant::now();
    let (model, state, lin) = linear_model(&sc, a.at_rest)?;
    let opts = ModalOptions {
        method: if a.undamped {
            ModalMethod::Undamped
        } else {
            ModalMethod::Auto
        },
        max_frequency_hz: a.below,
        ..ModalOptions::default()
    };
    let set = opts
        .modes(&lin)
        .map_err(|e| CliError::Solve(format!("{}: modes failed: {e}", sc.file)))?;
    // the suspension side by side, when the scenario has one on the paper's layout
    let suspension = suspension(&sc, &model, &state)?;
    let wall = t0.elapsed().as_secs_f64();
    let mut files = Vec::new();
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Output(format!("{}: {e}", dir.display())))?;
        let p = dir.join("modes.csv");
        driveline::io::atomic::write_atomic(&p, csv(&set).as_bytes())
            .map_err(|e| CliError::Output(format!("{}: {e}", p.display())))?;
        files.push(p.display().to_string());
    }
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "n_dof": lin.n_dof(),
            "n_reduced": lin.n_reduced(),
            "method": set.method,
            "below_hz": a.below,
            "modes": set.modes.iter().map(|m| json!({
                "natural_frequency_hz": m.natural_frequency_hz,
                "frequency_hz": m.frequency_hz,
                "damping_ratio": m.damping_ratio,
                "kind": m.kind,
                "motion": m.motion_kind,
                "whirl": m.whirl,
                "unstable": m.unstable,
                "dominant_body": m.dominant_body(),
                "dominant_element": m.dominant_element(),
                "kinetic_energy": m.kinetic_energy,
                "strain_energy": m.strain_energy,
            })).collect::<Vec<_>>(),
            "suspension": suspension,
            "timing": {"wall_s": wall},
            "files": files,
        }));
    }
    println!(
        "modes of {} ({}): {} DOFs, {} independent, {:?}, {} modes{} ({:.1} ms)",
        sc.spec.name,
        sc.file,
        lin.n_dof(),
        lin.n_reduced(),
        set.method,
        set.modes.len(),
        a.below
            .map(|b| format!(" below {b} Hz"))
            .unwrap_or_default(),
        wall * 1e3
    );
    println!(
        "  {:>4} {:>12} {:>12} {:>9} {:<12} {:<10} {:<9} {:<22} {:<22}",
        "#",
        "f_n Hz",
        "f_d Hz",
        "zeta",
        "kind",
        "motion",
        "whirl",
        "body (kinetic)",
        "element (strain)"
    );
    for (i, m) in set.modes.iter().enumerate() {
        let b = m
            .dominant_body()
            .map(|b| format!("{} {:.0} %", b.name, 100.0 * b.fraction))
            .unwrap_or_default();
        let e = m
            .dominant_element()
            .map(|e| format!("{} {:.0} %", e.name, 100.0 * e.fraction))
            .unwrap_or_default();
        println!(
            "  {:>4} {:>12.4} {:>12.4} {:>9.4} {:<12} {:<10} {:<9} {:<22} {:<22}",
            i + 1,
            m.natural_frequency_hz,
            m.frequency_hz,
            m.damping_ratio,
            format!("{:?}", m.kind),
            format!("{:?}", m.motion_kind),
            format!("{:?}", m.whirl),
            b,
            e
        );
    }
    if let Some(s) = &suspension {
        println!();
        print!("{}", s.table());
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
