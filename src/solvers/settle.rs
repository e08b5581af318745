//! Settle detection and averaging for time integration (the reduction-gear paper, section 5: the paper
//! integrates 1 s to settle and averages the next 2 s). A [`SettleMonitor`] observes the
//! run, declares steady state when every chosen channel is stationary within a tolerance
//! over a window (or at a fixed time), then averages each channel over the averaging
//! window and stops the run.

use crate::error::SolveError;
use crate::model::{Model, Observer, Params, State};
use crate::solvers::sensors::{Recorder, SensorError, SensorSpec};
use crate::solvers::transient::{GeneralizedAlpha, TransientOptions, TransientStats};

/// When the run counts as settled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SettleRule {
    /// At a fixed time (s), like the paper's 1 s.
    Fixed(f64),
    /// When every channel's range over the last `window` seconds is within
    /// `rel_tol |mean| + abs_tol`.
    Detect {
        /// Window length (s).
        window: f64,
        /// Relative tolerance.
        rel_tol: f64,
        /// Absolute tolerance (channel units), a floor for channels near zero.
        abs_tol: f64,
    },
}

/// Settle-and-average options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleOptions {
    /// Settle rule.
    pub rule: SettleRule,
    /// Averaging window after settling (s).
    pub average: f64,
    /// Sampling interval of the monitored channels (s).
    pub sample: f64,
    /// Give up if not settled by this time (s).
    pub max_time: f64,
}

impl SettleOptions {
    /// The paper's schedule: settled at 1 s, averaged over the next 2 s.
    pub fn paper() -> Self {
        Self {
            rule: SettleRule::Fixed(1.0),
            average: 2.0,
            sample: 1e-3,
            max_time: 3.0,
        }
    }
}

/// The averaged steady state of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct SettledResult {
    /// Time the run was declared settled (s).
    pub settle_time: f64,
    /// Channel names.
    pub names: Vec<String>,
    /// Mean of each channel over the averaging window.
    pub mean: Vec<f64>,
    /// Minimum over the averaging window.
    pub min: Vec<f64>,
    /// Maximum over the averaging window.
    pub max: Vec<f64>,
    /// Integrator counters.
    pub stats: TransientStats,
}

impl SettledResult {
    /// Mean of channel `name`.
    pub fn mean_of(&self, name: &str) -> Option<f64> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.mean[i])
    }
}

/// Observer implementing the settle rule and the averaging.
pub struct SettleMonitor {
    rec: Recorder,
    opts: SettleOptions,
    settled_at: Option<f64>,
    stop_at: f64,
}

impl SettleMonitor {
    /// Monitor `channels` of `model`.
    pub fn new(
        model: &Model,
        channels: &[SensorSpec],
        opts: SettleOptions,
    ) -> Result<Self, SensorError> {
        Ok(Self {
            rec: Recorder::new(model, channels, opts.sample)?,
            opts,
            settled_at: None,
            stop_at: f64::INFINITY,
        })
    }

    /// The recorded histories.
    pub fn recorder(&self) -> &Recorder {
        &self.rec
    }

    /// When the run was declared settled, if it was.
    pub fn settled_at(&self) -> Option<f64> {
        self.settled_at
    }

    /// The settle rule from scenario-style settings: with a tolerance, detect stationarity
    /// over `window`; without, the paper's fixed schedule (settled at `window`).
    pub fn rule_from(window: f64, tolerance: Option<f64>) -> SettleRule {
        match tolerance {
            Some(rel_tol) => SettleRule::Detect {
                window,
                rel_tol,
                abs_tol: 1e-12,
            },
            None => SettleRule::Fixed(window),
        }
    }

    /// Channels still moving at `t` under the detect rule: `(name, spread over the last
    /// window, allowed spread)`, most out of tolerance first.
    pub fn unsettled(&self, t: f64) -> Vec<(String, f64, f64)> {
        let SettleRule::Detect {
            window,
            rel_tol,
            abs_tol,
        } = self.opts.rule
        else {
            return Vec::new();
        };
        let times = &self.rec.time;
        let first = times.partition_point(|&x| x < t - window);
        let mut out: Vec<(String, f64, f64)> = self
            .rec
            .values
            .iter()
            .zip(self.rec.names())
            .filter_map(|(h, name)| {
                let w = &h[first.min(h.len())..];
                if w.is_empty() {
                    return None;
                }
                let (lo, hi) = w
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                        (a.min(x), b.max(x))
                    });
                let mean = w.iter().sum::<f64>() / w.len() as f64;
                let allowed = rel_tol * mean.abs() + abs_tol;
                (!(hi - lo <= allowed)).then(|| (name.clone(), hi - lo, allowed))
            })
            .collect();
        out.sort_by(|a, b| (b.1 / b.2).total_cmp(&(a.1 / a.2)));
        out
    }

    fn is_stationary(&self, t: f64) -> bool {
        match self.opts.rule {
            SettleRule::Fixed(ts) => t + 1e-12 >= ts,
            SettleRule::Detect {
                window,
                rel_tol,
                abs_tol,
            } => {
                let times = &self.rec.time;
                if times.is_empty() || t - times[0] < window {
                    return false;
                }
                let first = times.partition_point(|&x| x < t - window);
                self.rec.values.iter().all(|h| {
                    let w = &h[first..];
                    let (lo, hi) = w
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                            (a.min(x), b.max(x))
                        });
                    let mean = w.iter().sum::<f64>() / w.len() as f64;
                    hi - lo <= rel_tol * mean.abs() + abs_tol
                })
            }
        }
    }

    /// Averages over the window after settling.
    pub fn result(&self, stats: TransientStats) -> Option<SettledResult> {
        let ts = self.settled_at?;
        let first = self.rec.time.partition_point(|&x| x < ts - 1e-12);
        let mut mean = Vec::new();
        let mut min = Vec::new();
        let mut max = Vec::new();
        for h in &self.rec.values {
            let w = &h[first..];
            if w.is_empty() {
                return None;
            }
            mean.push(w.iter().sum::<f64>() / w.len() as f64);
            min.push(w.iter().copied().fold(f64::INFINITY, f64::min));
            max.push(w.iter().copied().fold(f64::NEG_INFINITY, f64::max));
        }
        Some(SettledResult {
            settle_time: ts,
            names: self.rec.names().to_vec(),
            mean,
            min,
            max,
            stats,
        })
    }
}

impl Observer for SettleMonitor {
    fn observe(&mut self, model: &Model, params: &Params, state: &State) -> bool {
        self.rec.observe(model, params, state);
        let t = state.t;
        if self.settled_at.is_none() && self.is_stationary(t) {
            self.settled_at = Some(t);
            self.stop_at = t + self.opts.average;
        }
        t + 1e-12 < self.stop_at
    }
}

/// Run the initialised integrator `ga` from `state` to `end`, or, with a `monitor`, until
/// the monitor has the run settled and averaged. Every accepted step goes to the monitor
/// first, then to `also` with whether the run counts as settled yet (a recorder, a
/// progress bar, a sampler of reports ride along there). The one driver of every
/// settle-then-average run.
pub fn run_monitored(
    ga: &mut GeneralizedAlpha<'_>,
    state: &mut State,
    end: f64,
    mut monitor: Option<&mut SettleMonitor>,
    also: &mut dyn FnMut(&Model, &Params, &State, bool),
) -> Result<TransientStats, SolveError> {
    let mut observer = |m: &Model, p: &Params, s: &State| {
        let go_on = monitor.as_mut().is_none_or(|mon| mon.observe(m, p, s));
        let settled = monitor
            .as_ref()
            .is_some_and(|mon| mon.settled_at().is_some());
        also(m, p, s, settled);
        go_on
    };
    ga.run(state, end, &mut observer)
}

/// Integrate until settled, average, and return the averaged channels.
pub fn run_to_steady_state(
    model: &Model,
    params: &Params,
    state: &mut State,
    transient: TransientOptions,
    settle: SettleOptions,
    channels: &[SensorSpec],
) -> Result<SettledResult, SolveError> {
    let mut mon = SettleMonitor::new(model, channels, settle)
        .map_err(|e| SolveError::InvalidOptions(e.to_string()))?;
    let mut ga = GeneralizedAlpha::new(model, params, transient)?;
    ga.initialize(state)?;
    let stats = run_monitored(
        &mut ga,
        state,
        settle.max_time,
        Some(&mut mon),
        &mut |_, _, _, _| {},
    )?;
    let t_end = state.t;
    let steps = stats.steps;
    mon.result(stats).ok_or_else(|| {
        let moving: Vec<String> = mon
            .unsettled(t_end)
            .iter()
            .take(3)
            .map(|(n, spread, allowed)| {
                format!("{n} varies by {spread:.3e} over the window (allowed {allowed:.3e})")
            })
            .collect();
        let why = match settle.rule {
            SettleRule::Fixed(ts) => format!("the fixed settle time {ts} s is beyond it"),
            SettleRule::Detect { window, .. } if t_end < window => {
                format!("the run is shorter than the settle window {window} s")
            }
            SettleRule::Detect { .. } if moving.is_empty() => {
                "settled too late to average".to_string()
            }
            SettleRule::Detect { .. } => moving.join("; "),
        };
        SolveError::SteadyStateNotFound {
            reason: format!(
                "not settled by t = {t_end:.3} s after {steps} steps (rule {:?}): {why}; hint: lengthen max_time ({:.3} s) or loosen the tolerance",
                settle.rule, settle.max_time
            ),
        }
    })
}
