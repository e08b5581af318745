//! `driveline synthesize [SCENARIO] [--objective closed|coupled|full] [--max-evals N]
//! [--body NAME] [--load BEARING[:z]]... [--json] [--out DIR]`: the suspension synthesis
//! of the reduction-gear paper, section 6 (see [`driveline::analyses::synthesis`]) on a resilient scenario
//! (default: the embedded reference, with the embedded hard-mounted scenario as the load
//! reference; for another scenario its suspended body is fixed to ground for that). The
//! suspended body and the constrained bearing loads are the paper's
//! ([`driveline::reference::gearbox::paper_synthesis_options`]) unless `--body` and
//! `--load` say otherwise. Prints the Table 3-like history and the active constraints;
//! `--out` writes the optimal design as a ready-to-run scenario, the history as CSV and
//! Fig. 12-like charts (frequencies, stiffnesses, positions vs iteration).

use super::{CliError, print_json};
use driveline::analyses::suspension::DESIGN_VARIABLES;
use driveline::analyses::synthesis::{
    LoadConstraint, Objective, Synthesis, SynthesisOptions, SynthesisResult,
};
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use driveline::reference::gearbox::paper_synthesis_options;
use serde_json::json;
use std::path::{Path, PathBuf};

/// The objective on the command line.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ObjectiveArg {
    /// The reduction-gear paper eq. 1 (uncoupled closed form).
    Closed,
    /// Coupled 6x6 rigid-body modes.
    #[default]
    Coupled,
    /// The full model's suspension modes.
    Full,
}

/// Arguments of `synthesize`.
#[derive(clap::Args, Debug)]
pub struct SynthesizeArgs {
    /// Resilient scenario file or built-in name (default: the built-in `resilient`).
    pub scenario: Option<String>,
    /// Which suspension frequencies to minimise the highest of.
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Coupled)]
    pub objective: ObjectiveArg,
    /// Largest number of full-model evaluations.
    #[arg(long, value_name = "N", default_value_t = 300)]
    pub max_evals: usize,
    /// The suspended body (default: the paper's gearbox case).
    #[arg(long, value_name = "NAME")]
    pub body: Option<String>,
    /// A bearing whose load stays within 85-115 % of the hard-mounted state: `NAME` for
    /// its magnitude, `NAME:z` for its vertical reaction; repeat for several (default: the
    /// paper's thrust bearing and bull-gear bearings).
    #[arg(long = "load", value_name = "BEARING[:z]", value_parser = parse_load)]
    pub loads: Vec<LoadConstraint>,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write the optimal scenario, `synthesis.csv` and the charts into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// A `--load` value that is neither `NAME` nor `NAME:z`.
#[derive(Debug, thiserror::Error)]
#[error("expected BEARING or BEARING:z, got '{0}'")]
pub struct LoadArgError(String);

/// `NAME` (load magnitude) or `NAME:z` (vertical reaction).
fn parse_load(s: &str) -> Result<LoadConstraint, LoadArgError> {
    match s.split_once(':') {
        None if !s.is_empty() => Ok(LoadConstraint::magnitude(s)),
        Some((name, "z")) if !name.is_empty() => Ok(LoadConstraint::vertical(name)),
        _ => Err(LoadArgError(s.into())),
    }
}

fn write_outputs(dir: &Path, r: &SynthesisResult) -> Result<Vec<String>, CliError> {
    let io =
        |p: &Path, e: &dyn std::fmt::Display| CliError::Output(format!("{}: {e}", p.display()));
    std::fs::create_dir_all(dir).map_err(|e| io(dir, &e))?;
    let mut files = Vec::new();
    let p = dir.join(format!("{}_optimal.urdf", r.scenario));
    r.optimal_spec.save(&p).map_err(|e| io(&p, &e))?;
    files.push(p.display().to_string());
    let mut csv = String::from("iteration,evaluation");
    for v in DESIGN_VARIABLES {
        csv += &format!(",{v}");
    }
    csv += ",f1_hz,f2_hz,f3_hz,f4_hz,f5_hz,f6_hz,objective_hz,worst_constraint,worst_value\n";
    for h in &r.history {
        let e = &h.evaluation;
        csv += &format!("{},{}", h.iteration, e.number);
        for v in e.design.to_array() {
            csv += &format!(",{v}");
        }
        for i in 0..6 {
            csv += &format!(",{}", e.frequencies_hz.get(i).copied().unwrap_or(f64::NAN));
        }
        let w = e.worst();
        csv += &format!(
            ",{},{},{}\n",
            e.objective_hz,
            w.map_or("", |w| w.name.as_str()),
            w.map_or(f64::NAN, |w| w.value)
        );
    }
    let p = dir.join("synthesis.csv");
    driveline::io::atomic::write_atomic(&p, csv.as_bytes()).map_err(|e| io(&p, &e))?;
    files.push(p.display().to_string());
    // Fig. 12-like charts against the iteration
    let it: Vec<f64> = r.history.iter().map(|h| h.iteration as f64).collect();
    let col = |f: &dyn Fn(&driveline::analyses::synthesis::Evaluation) -> f64| -> Vec<f64> {
        r.history.iter().map(|h| f(&h.evaluation)).collect()
    };
    let mut freq = Chart::new(
        format!(
            "suspension frequencies of {} ({} objective)",
            r.scenario,
            r.objective.label()
        ),
        "iteration",
        "frequency (Hz)",
    );
    for k in 0..6 {
        freq = freq.series(Series::new(
            format!("f{}", k + 1),
            it.clone(),
            col(&|e| e.frequencies_hz.get(k).copied().unwrap_or(f64::NAN)),
        ));
    }
    let stiff = Chart::new(
        format!("isolator stiffnesses of {}", r.scenario),
        "iteration",
        "log10 stiffness (N/m)",
    )
    .series(Series::new(
        "K_a",
        it.clone(),
        col(&|e| e.design.k_a.log10()),
    ))
    .series(Series::new(
        "K_r",
        it.clone(),
        col(&|e| e.design.k_r.log10()),
    ));
    let mut pos = Chart::new(
        format!("isolator positions of {}", r.scenario),
        "iteration",
        "position (m)",
    );
    for (k, v) in DESIGN_VARIABLES.iter().enumerate().skip(2) {
        pos = pos.series(Series::new(
            *v,
            it.clone(),
            col(&|e| e.design.to_array()[k]),
        ));
    }
    for (stem, chart) in [
        ("frequencies", freq),
        ("stiffnesses", stiff),
        ("positions", pos),
    ] {
        let s = dir.join(format!("synthesis_{stem}"));
        files.extend(
            chart
                .write(&s)
                .map_err(|e| CliError::Output(e.to_string()))?,
        );
    }
    Ok(files)
}

/// Run `synthesize`.
pub fn execute(a: &SynthesizeArgs) -> Result<(), CliError> {
    let name = a.scenario.clone().unwrap_or_else(|| "resilient".into());
    let sc = Scenario::open(&name)?;
    let paper = paper_synthesis_options();
    let opts = SynthesisOptions {
        objective: match a.objective {
            ObjectiveArg::Closed => Objective::ClosedForm,
            ObjectiveArg::Coupled => Objective::Coupled,
            ObjectiveArg::Full => Objective::Full,
        },
        max_evaluations: a.max_evals,
        body: a.body.clone().or(paper.body.clone()),
        loads: if a.loads.is_empty() {
            paper.loads.clone()
        } else {
            a.loads.clone()
        },
        ..paper
    };
    let t0 = std::time::Instant::now();
    // the embedded reference: its own hard-mounted scenario is the load reference
    let problem = if a.scenario.is_none() || (name == "resilient" && !Path::new(&name).exists()) {
        let hard = Scenario::open("hard_mounted")?;
        Synthesis::with_reference(&sc.spec, &hard.spec, opts)
    } else {
        Synthesis::new(&sc.spec, opts)
    }
    .map_err(|source| CliError::Synthesis {
        file: sc.file.clone(),
        source: Box::new(source),
    })?;
    let r = problem.run().map_err(|source| CliError::Synthesis {
        file: sc.file.clone(),
        source: Box::new(source),
    })?;
    let wall = t0.elapsed().as_secs_f64();
    let files = match &a.out {
        Some(dir) => write_outputs(dir, &r)?,
        None => Vec::new(),
    };
    if a.json {
        return print_json(&json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "synthesis": r,
            "timing": {"wall_s": wall, "evaluations": r.evaluations.len()},
            "files": files,
        }));
    }
    print!("{}", r.table());
    for f in &files {
        println!("wrote {f}");
    }
    println!("total {wall:.2} s");
    Ok(())
}
