//! Time integration to a settled, averaged steady state, shared by `run` and `compare`.

use super::CliError;
use driveline::analyses::report::SteadyStateReport;
use driveline::io::atomic::write_atomic;
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use driveline::model::{Model, Observer, Params, State};
use driveline::solvers::sensors::{Recorder, SensorSpec};
use driveline::solvers::settle::{SettleMonitor, SettleOptions};
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions, TransientStats};
use driveline::spec::OutputSpec;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::Path;

/// The sensors of the scenario's outputs, or each body's speed about its link x axis.
pub fn sensors(sc: &Scenario) -> Vec<SensorSpec> {
    if sc.spec.outputs.is_empty() {
        return sc
            .spec
            .bodies
            .iter()
            .map(|b| {
                let a = b.pose.rotation() * nalgebra::Vector3::x();
                SensorSpec::BodySpeed {
                    body: b.name.clone(),
                    axis: [a.x, a.y, a.z],
                }
            })
            .collect();
    }
    sc.spec
        .outputs
        .iter()
        .map(|o| match o {
            OutputSpec::Speed { body, axis } => SensorSpec::BodySpeed {
                body: body.clone(),
                axis: *axis,
            },
            OutputSpec::Position { body, component } => SensorSpec::BodyPosition {
                body: body.clone(),
                component: component.index(),
            },
            OutputSpec::SpinAngle { a, b } => SensorSpec::SpinAngle {
                a: a.clone(),
                b: b.clone(),
            },
            OutputSpec::Element { element, quantity } => SensorSpec::Element {
                element: element.clone(),
                quantity: quantity.clone(),
            },
        })
        .collect()
}

/// What a transient run produced.
pub struct TransientOutcome {
    /// Sampled output histories.
    pub recorder: Recorder,
    /// When the run counted as settled (None: no settle settings, or not settled).
    pub settled_at: Option<f64>,
    /// The steady-state report averaged over the averaging window (None if not settled).
    pub averaged: Option<SteadyStateReport>,
    /// The report at the final state.
    pub last: SteadyStateReport,
    /// Final state.
    pub state: State,
    /// Integrator counters.
    pub stats: TransientStats,
    /// The largest drift of a body speed across the averaging window: `(body,
    /// |mean of second half - mean of first half| / |mean|)`. A settled run has round-off
    /// here; a run still winding up shows it, so an average is never passed off as steady.
    pub speed_drift: Option<(String, f64)>,
    /// True when the scenario settles by a fixed time (the paper's schedule), false when by
    /// detected stationarity.
    pub fixed_schedule: bool,
    /// Wall time (s).
    pub wall_s: f64,
}

/// Integrate `model` (from `sc`) to `end` s, or until settled and averaged when the
/// scenario has settle settings; a progress bar on stderr unless `quiet`.
pub fn integrate(
    sc: &Scenario,
    model: &Model,
    end: f64,
    quiet: bool,
) -> Result<TransientOutcome, CliError> {
    let an = &sc.spec.analysis;
    let opts = TransientOptions {
        step: an.step,
        rho_inf: an.rho_inf,
        ..Default::default()
    };
    let channels = sensors(sc);
    let settle = an.settle_window.map(|w| SettleOptions {
        rule: SettleMonitor::rule_from(w, an.settle_tolerance),
        average: an.average_window.unwrap_or(0.0),
        sample: an.output_interval,
        max_time: end,
    });
    let item_err = |e: driveline::solvers::sensors::SensorError| {
        CliError::Scenario(sc.error_at(&format!("output {}", e.index + 1), e.reason))
    };
    let mut rec = Recorder::new(model, &channels, an.output_interval).map_err(item_err)?;
    let mut monitor = match settle {
        Some(o) => Some(SettleMonitor::new(model, &channels, o).map_err(item_err)?),
        None => None,
    };
    let solve =
        |e: driveline::error::SolveError| CliError::Solve(format!("{}: run failed: {e}", sc.file));
    let t0 = std::time::Instant::now();
    let mut state = if an.start_from_rest {
        driveline::analyses::chock::rest_state(&sc.spec, model)
            .map_err(|e| CliError::Solve(format!("{}: rest equilibrium: {e}", sc.file)))?
    } else {
        State::initial(model)
    };
    let params = model.params();
    let mut ga = GeneralizedAlpha::new(model, &params, opts).map_err(solve)?;
    ga.initialize(&mut state).map_err(solve)?;
    rec.record(model, &params, &state);
    let n_steps = (end / an.step).ceil() as u64;
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::with_draw_target(Some(n_steps), ProgressDrawTarget::stderr())
    };
    if let Ok(style) = ProgressStyle::with_template(&format!(
        "{} {{bar:40}} {{pos}}/{{len}} steps, {{elapsed}} elapsed, ETA {{eta}}",
        sc.spec.name
    )) {
        bar.set_style(style);
    }
    let stride = (n_steps / 200).max(1);
    let report_every = ((an.output_interval / an.step).round() as u64).max(1);
    let mut count = 0u64;
    let mut samples: Vec<SteadyStateReport> = Vec::new();
    let spec = &sc.spec;
    let mut observer = |m: &Model, p: &Params, s: &State| {
        rec.observe(m, p, s);
        count += 1;
        if count.is_multiple_of(stride) {
            bar.set_position(count);
        }
        match monitor.as_mut() {
            None => true,
            Some(mon) => {
                let go_on = mon.observe(m, p, s);
                if mon.settled_at().is_some() && count.is_multiple_of(report_every) {
                    samples.push(SteadyStateReport::measure(m, p, s, Some(spec)));
                }
                go_on
            }
        }
    };
    let stats = ga.run(&mut state, end, &mut observer).map_err(solve)?;
    bar.finish_and_clear();
    if rec.time.last().is_none_or(|t| *t < state.t) {
        rec.record(model, &params, &state);
    }
    let settled_at = monitor.as_ref().and_then(|m| m.settled_at());
    let speed_drift = speed_drift(&samples);
    Ok(TransientOutcome {
        speed_drift,
        fixed_schedule: an.settle_tolerance.is_none(),
        recorder: rec,
        settled_at,
        averaged: SteadyStateReport::mean(&samples, Some(&sc.spec)),
        last: SteadyStateReport::measure(model, &model.params(), &state, Some(&sc.spec)),
        state,
        stats,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}

/// The body speed that changes most between the first and second half of `samples`
/// (relative to its mean). Only spinning bodies count: a body whose mean speed is below
/// 1e-3 of the fastest body's (a case rocking on its mounts, a body at rest) has no
/// meaningful relative drift.
fn speed_drift(samples: &[SteadyStateReport]) -> Option<(String, f64)> {
    if samples.len() < 4 {
        return None;
    }
    let half = samples.len() / 2;
    let mean = |s: &[SteadyStateReport], k: &str| {
        s.iter().map(|r| r.speeds_rad_s[k]).sum::<f64>() / s.len() as f64
    };
    let halves: Vec<(&String, f64, f64)> = samples[0]
        .speeds_rad_s
        .keys()
        .map(|k| (k, mean(&samples[..half], k), mean(&samples[half..], k)))
        .collect();
    let fastest = halves
        .iter()
        .map(|(_, a, b)| (0.5 * (a + b)).abs())
        .fold(0.0, f64::max);
    let mut worst: Option<(String, f64)> = None;
    for (k, a, b) in halves {
        let m = 0.5 * (a + b);
        if !(m.abs() > 1e-3 * fastest) || m.abs() < 1e-9 {
            continue;
        }
        let d = (b - a).abs() / m.abs();
        if worst.as_ref().is_none_or(|w| d > w.1) {
            worst = Some((k.clone(), d));
        }
    }
    worst
}

/// Write `--out DIR` results of one or more runs: `<scenario>_time_history.csv` per run,
/// and for every output channel an SVG and a PNG chart with one curve per run (for
/// `compare` the Fig. 9 histories of both scenarios on one chart). Returns the files.
pub fn write_histories(dir: &Path, runs: &[(&str, &Recorder)]) -> Result<Vec<String>, CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::Output(format!("cannot create {}: {e}", dir.display())))?;
    let mut files = Vec::new();
    for (name, rec) in runs {
        let path = dir.join(format!("{}_time_history.csv", file_stem(name)));
        write_atomic(&path, csv(rec).as_bytes())
            .map_err(|e| CliError::Output(format!("cannot write {}: {e}", path.display())))?;
        files.push(path.display().to_string());
    }
    let Some((_, first)) = runs.first() else {
        return Ok(files);
    };
    for channel in first.names() {
        let mut chart = Chart::new(channel.clone(), "time (s)", channel_unit(channel));
        for (name, rec) in runs {
            if let Some(v) = rec.channel(channel) {
                chart = chart.series(Series::new(*name, rec.time.clone(), v.to_vec()));
            }
        }
        let stem = dir.join(file_stem(channel));
        match chart.write(&stem) {
            Ok(paths) => files.extend(paths),
            // a channel that is NaN throughout has nothing to draw; its CSV column says so
            Err(driveline::io::plot::PlotError::Empty(_)) => {}
            Err(e) => return Err(CliError::Output(e.to_string())),
        }
    }
    Ok(files)
}

/// A file-name-safe version of a channel or scenario name.
pub(crate) fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The axis label of a channel, from the unit suffix of its quantity name.
fn channel_unit(channel: &str) -> String {
    let unit = if channel.ends_with("_rad_s") || channel.contains("speed") {
        "rad/s"
    } else if channel.ends_with("_rad") {
        "rad"
    } else if channel.ends_with("_nm") {
        "N m"
    } else if channel.ends_with("_n") {
        "N"
    } else if channel.ends_with("_m") || channel.contains("position") {
        "m"
    } else {
        ""
    };
    if unit.is_empty() {
        channel.to_string()
    } else {
        format!("{channel} ({unit})")
    }
}

/// CSV of a recorder (`time_s`, then one column per channel).
pub fn csv(rec: &Recorder) -> String {
    let mut s = String::from("time_s");
    for n in rec.names() {
        s.push(',');
        s.push_str(n);
    }
    s.push('\n');
    for (i, t) in rec.time.iter().enumerate() {
        s += &t.to_string();
        for ch in &rec.values {
            s.push(',');
            s += &ch[i].to_string();
        }
        s.push('\n');
    }
    s
}
