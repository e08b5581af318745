//! A scenario's time integration with its analysis settings: to the end time, or, with
//! settle settings, until settled and averaged (the reduction-gear paper, section 5: the paper settles 1 s
//! and averages the next 2 s), with the steady-state report averaged over the averaging
//! window. The run itself is [`crate::solvers::settle::run_monitored`]; this adds what a
//! scenario asks for: its output channels, the start at rest, and the sampled reports.

use crate::analyses::report::{SpeedDrift, SteadyStateReport};
use crate::error::SolveError;
use crate::model::{Model, Observer, Params, State};
use crate::solvers::sensors::{Recorder, SensorError, SensorSpec};
use crate::solvers::settle::{SettleMonitor, SettleOptions, run_monitored};
use crate::solvers::transient::{GeneralizedAlpha, TransientOptions, TransientStats};
use crate::spec::{AnalysisSpec, ModelSpec, OutputSpec, SpecError};

/// Why a scenario's time integration failed; each names what is at fault.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SettleError {
    /// An output of the scenario cannot be measured in the model (`index`: 0-based
    /// position in the scenario's outputs).
    #[error("output {}: {}", .0.index + 1, .0.reason)]
    Output(SensorError),
    /// The equilibrium at rest (the start of a run with `start_from_rest`) failed.
    #[error("rest equilibrium: {0}")]
    Rest(SpecError),
    /// The integrator failed.
    #[error("run failed: {0}")]
    Solve(#[from] SolveError),
    /// An end time the schedule cannot keep.
    #[error("end time {end} s must exceed the averaging window of {average} s")]
    EndBeforeAverage {
        /// The end time asked for (s).
        end: f64,
        /// The averaging window (s).
        average: f64,
    },
}

/// The channels of a scenario: its outputs, or without any, each body's speed about its
/// link x axis.
pub fn sensors(spec: &ModelSpec) -> Vec<SensorSpec> {
    if spec.outputs.is_empty() {
        return spec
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
    spec.outputs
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

/// The settings `analysis` with the run ending at `end`: with a fixed settle schedule the
/// settle time moves to `end - average_window`, so the averaging window ends at `end` (a
/// longer settle for a slow speed mode without editing the file).
pub fn with_end_time(analysis: &AnalysisSpec, end: f64) -> Result<AnalysisSpec, SettleError> {
    let mut an = analysis.clone();
    an.end_time = end;
    if an.settle_tolerance.is_some() || an.settle_window.is_none() {
        return Ok(an);
    }
    let average = an.average_window.unwrap_or(0.0);
    if end <= average {
        return Err(SettleError::EndBeforeAverage { end, average });
    }
    an.settle_window = Some(end - average);
    Ok(an)
}

/// What a scenario's time integration produced.
#[derive(Clone, Debug)]
pub struct TransientRun {
    /// Sampled output histories (every `output_interval`, from the initial state).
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
    /// The largest body-speed drift across the averaging window (see [`SpeedDrift`]).
    pub speed_drift: Option<SpeedDrift>,
    /// True when the scenario settles by a fixed time (the paper's schedule), false when by
    /// detected stationarity.
    pub fixed_schedule: bool,
    /// Wall time (s).
    pub wall_s: f64,
}

/// Integrate `model` (compiled from `spec`) with `spec.analysis` to its end time, or until
/// settled and averaged when it has settle settings. `progress` is told the number of
/// accepted steps after each one.
pub fn integrate(
    spec: &ModelSpec,
    model: &Model,
    progress: &mut dyn FnMut(u64),
) -> Result<TransientRun, SettleError> {
    let an = &spec.analysis;
    let end = an.end_time;
    let opts = TransientOptions {
        step: an.step,
        rho_inf: an.rho_inf,
        ..Default::default()
    };
    let channels = sensors(spec);
    let mut rec =
        Recorder::new(model, &channels, an.output_interval).map_err(SettleError::Output)?;
    let mut monitor = match an.settle_window {
        Some(w) => Some(
            SettleMonitor::new(
                model,
                &channels,
                SettleOptions {
                    rule: SettleMonitor::rule_from(w, an.settle_tolerance),
                    average: an.average_window.unwrap_or(0.0),
                    sample: an.output_interval,
                    max_time: end,
                },
            )
            .map_err(SettleError::Output)?,
        ),
        None => None,
    };
    let t0 = std::time::Instant::now();
    let mut state = if an.start_from_rest {
        crate::analyses::chock::rest_state(spec, model).map_err(SettleError::Rest)?
    } else {
        State::initial(model)
    };
    let params = model.params();
    let mut ga = GeneralizedAlpha::new(model, &params, opts)?;
    ga.initialize(&mut state)?;
    rec.record(model, &params, &state);
    // a report every output interval once settled: their mean is the averaged steady state
    let report_every = ((an.output_interval / an.step).round() as u64).max(1);
    let mut count = 0u64;
    let mut samples: Vec<SteadyStateReport> = Vec::new();
    let stats = run_monitored(
        &mut ga,
        &mut state,
        end,
        monitor.as_mut(),
        &mut |m: &Model, p: &Params, s: &State, settled: bool| {
            rec.observe(m, p, s);
            count += 1;
            progress(count);
            if settled && count.is_multiple_of(report_every) {
                samples.push(SteadyStateReport::measure(m, p, s, Some(spec)));
            }
        },
    )?;
    if rec.time.last().is_none_or(|t| *t < state.t) {
        rec.record(model, &params, &state);
    }
    Ok(TransientRun {
        speed_drift: SpeedDrift::largest(&samples),
        fixed_schedule: an.settle_tolerance.is_none(),
        recorder: rec,
        settled_at: monitor.as_ref().and_then(|m| m.settled_at()),
        averaged: SteadyStateReport::mean(&samples, Some(spec)),
        last: SteadyStateReport::measure(model, &params, &state, Some(spec)),
        state,
        stats,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}
