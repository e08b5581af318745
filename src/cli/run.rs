//! `driveline run SCENARIO`: generalized-alpha time integration with the scenario's
//! analysis settings, to the end time or, with settle settings, until settled and averaged
//! (the paper's 1 s + 2 s); prints the averaged steady state, final speeds and element
//! outputs, optionally writes the sampled outputs as CSV (atomically).

use super::{CliError, print_json};
use driveline::analyses::settle::with_end_time;
use driveline::io::scenario::Scenario;
use driveline::model::{ElementId, Model, Role, State};
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// Arguments of `run`.
#[derive(clap::Args, Debug)]
pub struct RunArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write time histories (time_history.csv) into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Override the scenario's end time (s). With a fixed settle schedule (the paper's
    /// 1 s settle + 2 s average) the averaging window is moved to end at this time.
    #[arg(long, value_name = "SECONDS")]
    pub end_time: Option<f64>,
}

fn final_state(model: &Model, state: &State) -> Value {
    let mut speeds = Map::new();
    let mut velocities = Map::new();
    for b in model.bodies() {
        let v = state.node_velocity(model, b.node);
        velocities.insert(b.name.clone(), json!([v[0], v[1], v[2]]));
        speeds.insert(b.name.clone(), json!([v[3], v[4], v[5]]));
    }
    let mut elements = Map::new();
    for (i, e) in model.elements().iter().enumerate() {
        if e.role() == Role::Body {
            continue;
        }
        let outs: Map<String, Value> = model
            .element_outputs(&model.params(), ElementId(i), state)
            .into_iter()
            .map(|o| (o.name, json!(o.value)))
            .collect();
        let mut entry = Map::new();
        entry.insert("kind".into(), json!(e.kind()));
        entry.insert("outputs".into(), Value::Object(outs));
        elements.insert(e.name().to_string(), Value::Object(entry));
    }
    json!({
        "time_s": state.t,
        "speeds_rad_s": speeds,
        "velocities_m_s": velocities,
        "elements": elements,
    })
}

/// Every element's outputs at `state`, by element name.
fn element_outputs(model: &Model, state: &State) -> Value {
    let mut all = Map::new();
    for (i, e) in model.elements().iter().enumerate() {
        if e.role() == Role::Body {
            continue;
        }
        let outs = model.element_outputs(&model.params(), ElementId(i), state);
        if outs.is_empty() {
            continue;
        }
        let mut m = Map::new();
        for o in outs {
            m.insert(o.name, json!(o.value));
        }
        all.insert(e.name().to_string(), Value::Object(m));
    }
    Value::Object(all)
}

/// Run `run`.
pub fn execute(a: &RunArgs) -> Result<(), CliError> {
    let mut sc = Scenario::open(&a.scenario)?;
    let model = sc.compile()?;
    let end = a.end_time.unwrap_or(sc.spec.analysis.end_time);
    if !(end.is_finite() && end > 0.0) {
        return Err(CliError::Argument {
            flag: "--end-time",
            reason: format!("must be > 0, got {end}"),
        });
    }
    if a.end_time.is_some() {
        sc.spec.analysis =
            with_end_time(&sc.spec.analysis, end).map_err(|e| CliError::Argument {
                flag: "--end-time",
                reason: e.to_string(),
            })?;
    }
    let an = &sc.spec.analysis;
    let out = super::transient::integrate(&sc, &model, a.json)?;
    let (rec, state, stats) = (&out.recorder, &out.state, out.stats);
    let wall = out.wall_s;
    let mut files = Vec::new();
    if let Some(dir) = &a.out {
        files = super::transient::write_histories(dir, &[(sc.spec.name.as_str(), rec)])?;
    }
    let outputs: Map<String, Value> = rec
        .names()
        .iter()
        .zip(rec.last())
        .map(|(n, v)| (n.clone(), json!(v)))
        .collect();
    let averages: Map<String, Value> = match an.average_window {
        Some(w) => rec
            .names()
            .iter()
            .zip(rec.mean_since(state.t - w))
            .map(|(n, v)| (n.clone(), json!(v)))
            .collect(),
        None => Map::new(),
    };
    let report = json!({
        "scenario": sc.spec.name,
        "file": sc.file,
        "analysis": {"step_s": an.step, "rho_inf": an.rho_inf, "end_time_s": end, "output_interval_s": an.output_interval, "average_window_s": an.average_window},
        "final_state": final_state(&model, state),
        "settled_at_s": out.settled_at,
        "fixed_schedule": out.fixed_schedule,
        "speed_drift": out.speed_drift,
        "element_outputs": element_outputs(&model, state),
        "steady_state": out.averaged,
        "outputs": outputs,
        "averages": averages,
        "timing": {"wall_s": wall, "steps": stats.steps, "newton_iterations": stats.iterations, "factorizations": stats.factorizations},
        "files": files,
        "warnings": sc.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
    });
    if a.json {
        return print_json(&report);
    }
    for w in &sc.warnings {
        eprintln!("warning: {w}");
    }
    println!(
        "scenario {} ({}): {} steps of {} s to t = {} s in {:.3} s",
        sc.spec.name, sc.file, stats.steps, an.step, state.t, wall
    );
    println!("final speeds (rad/s, global x y z):");
    for b in model.bodies() {
        let v = state.node_velocity(&model, b.node);
        println!(
            "  {:<24} {:>16.9e} {:>16.9e} {:>16.9e}",
            b.name, v[3], v[4], v[5]
        );
    }
    println!("outputs at t = {} s:", state.t);
    for (name, v) in &outputs {
        println!("  {name:<40} {}", v);
    }
    if !averages.is_empty() {
        println!(
            "averages over the last {} s:",
            an.average_window.unwrap_or(0.0)
        );
        for (name, v) in &averages {
            println!("  {name:<40} {}", v);
        }
    }
    match (&out.averaged, out.settled_at) {
        (Some(avg), Some(ts)) => {
            let how = if out.fixed_schedule {
                format!("settle time {ts:.2} s (fixed schedule)")
            } else {
                format!("stationary at {ts:.2} s")
            };
            println!(
                "\nsteady state averaged over {} s after the {how}:",
                an.average_window.unwrap_or(0.0)
            );
            print!("{}", avg.table());
            if let Some(d) = &out.speed_drift {
                println!(
                    "largest speed drift across the averaging window (second half vs first): {:.2e} ({})",
                    d.relative, d.body
                );
            }
        }
        _ => {
            if an.settle_window.is_some() {
                println!("\nnot settled by t = {} s; the state at the end:", state.t);
            } else {
                println!("\nstate at t = {} s:", state.t);
            }
            print!("{}", out.last.table());
        }
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
