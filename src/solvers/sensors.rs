//! Sensors observe a running solve; a [`Recorder`] samples them into time histories.

use crate::model::connector::relative_twist_f64;
use crate::model::{ElementId, MarkerId, Model, NodeId, Observer, Params, State};
use nalgebra::Vector3;

/// What a sensor measures.
#[derive(Clone, Debug, PartialEq)]
pub enum SensorSpec {
    /// Angular velocity of a body about a global axis (rad/s).
    BodySpeed {
        /// Body name.
        body: String,
        /// Unit axis, global.
        axis: [f64; 3],
    },
    /// One global coordinate (0 = x, 1 = y, 2 = z) of a body's centre of mass (m).
    BodyPosition {
        /// Body name.
        body: String,
        /// Component.
        component: usize,
    },
    /// Unwrapped twist of marker `b` relative to marker `a` about `a`'s x axis (rad).
    SpinAngle {
        /// Reference marker.
        a: String,
        /// Measured marker.
        b: String,
    },
    /// A named output of an element (see each element's `outputs`).
    Element {
        /// Element name.
        element: String,
        /// Quantity name, e.g. `"force_magnitude_n"`.
        quantity: String,
    },
}

#[derive(Clone, Debug)]
enum Resolved {
    BodySpeed(NodeId, Vector3<f64>),
    BodyPosition(NodeId, usize),
    SpinAngle(MarkerId, MarkerId, f64),
    Element(ElementId, String),
}

/// A sensor that cannot be resolved in the model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("sensor {index}: {reason}")]
pub struct SensorError {
    /// Position in the list.
    pub index: usize,
    /// What is wrong.
    pub reason: String,
}

/// Samples sensors every `interval` seconds of simulated time (every accepted step if 0).
#[derive(Clone, Debug)]
pub struct Recorder {
    sensors: Vec<Resolved>,
    names: Vec<String>,
    interval: f64,
    next: f64,
    /// Keep at most this many samples (decimating by 2 when full); `None`: all.
    max_samples: Option<usize>,
    /// Sample times (s).
    pub time: Vec<f64>,
    /// One history per sensor.
    pub values: Vec<Vec<f64>>,
}

impl Recorder {
    /// A recorder of `specs` in `model`.
    pub fn new(model: &Model, specs: &[SensorSpec], interval: f64) -> Result<Self, SensorError> {
        let mut sensors = Vec::new();
        let mut names = Vec::new();
        for (index, s) in specs.iter().enumerate() {
            let err = |reason: String| SensorError { index, reason };
            let body = |b: &str| {
                model
                    .node_id(b)
                    .filter(|n| model.nodes()[n.0].is_rigid())
                    .ok_or_else(|| err(format!("no body '{b}'")))
            };
            let (r, name) = match s {
                SensorSpec::BodySpeed { body: b, axis } => {
                    let a = Vector3::from(*axis);
                    if !(a.norm() > 0.0) {
                        return Err(err("axis must be non-zero".into()));
                    }
                    (
                        Resolved::BodySpeed(body(b)?, a.normalize()),
                        format!("{b}.speed_rad_s"),
                    )
                }
                SensorSpec::BodyPosition { body: b, component } => {
                    if *component > 2 {
                        return Err(err("component must be 0, 1 or 2".into()));
                    }
                    (
                        Resolved::BodyPosition(body(b)?, *component),
                        format!("{b}.position_{}_m", ["x", "y", "z"][*component]),
                    )
                }
                SensorSpec::SpinAngle { a, b } => {
                    let ma = model
                        .marker_id(a)
                        .ok_or_else(|| err(format!("no marker '{a}'")))?;
                    let mb = model
                        .marker_id(b)
                        .ok_or_else(|| err(format!("no marker '{b}'")))?;
                    (
                        Resolved::SpinAngle(ma, mb, 0.0),
                        format!("{b}.spin_angle_rad"),
                    )
                }
                SensorSpec::Element { element, quantity } => {
                    let id = model
                        .element_id(element)
                        .ok_or_else(|| err(format!("no element '{element}'")))?;
                    let st = State::initial(model);
                    // the outputs an element has are structure, whatever its parameters
                    if !model.elements()[id.0]
                        .outputs(&model.context(id, &st))
                        .iter()
                        .any(|o| &o.name == quantity)
                    {
                        return Err(err(format!(
                            "element '{element}' has no output '{quantity}'"
                        )));
                    }
                    (
                        Resolved::Element(id, quantity.clone()),
                        format!("{element}.{quantity}"),
                    )
                }
            };
            sensors.push(r);
            names.push(name);
        }
        let n = sensors.len();
        let mut rec = Self {
            sensors,
            names,
            interval,
            next: f64::NEG_INFINITY,
            max_samples: None,
            time: Vec::new(),
            values: vec![Vec::new(); n],
        };
        // spin sensors start unwrapped at the initial configuration
        let st = State::initial(model);
        rec.measure(model, &model.params(), &st);
        Ok(rec)
    }

    /// Bound the memory of a long run: when `n` samples are stored, every other one is
    /// dropped and the sampling interval doubles, so at most `n` samples (at least 2) are
    /// kept, evenly spaced, covering the whole run.
    pub fn max_samples(mut self, n: usize) -> Self {
        self.max_samples = Some(n.max(2));
        self
    }

    /// The current sampling interval (s): the requested one, doubled at each decimation.
    pub fn interval(&self) -> f64 {
        self.interval
    }

    /// Channel names, `"<item>.<quantity>"`.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// History of the channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.values[i].as_slice())
    }

    /// The last sample of each channel (NaN before the first).
    pub fn last(&self) -> Vec<f64> {
        self.values
            .iter()
            .map(|h| h.last().copied().unwrap_or(f64::NAN))
            .collect()
    }

    /// The mean of each channel over the samples at or after `t0` (s; 0 when there are
    /// none).
    pub fn mean_since(&self, t0: f64) -> Vec<f64> {
        let first = self.time.partition_point(|t| *t < t0 - 1e-12);
        self.values
            .iter()
            .map(|h| {
                let w = &h[first.min(h.len())..];
                w.iter().sum::<f64>() / w.len().max(1) as f64
            })
            .collect()
    }

    /// Current sensor values at `state` with the parameters `params` (updates spin
    /// unwrapping).
    pub fn measure(&mut self, model: &Model, params: &Params, state: &State) -> Vec<f64> {
        self.sensors
            .iter_mut()
            .map(|s| match s {
                Resolved::BodySpeed(n, a) => {
                    let o = model.nodes()[n.0].dof_offset;
                    Vector3::new(state.v[o + 3], state.v[o + 4], state.v[o + 5]).dot(a)
                }
                Resolved::BodyPosition(n, c) => {
                    state.rigid[model.nodes()[n.0].config_offset].position[*c]
                }
                Resolved::SpinAngle(a, b, prev) => {
                    *prev = relative_twist_f64(model, state, *a, *b, *prev);
                    *prev
                }
                Resolved::Element(id, q) => model
                    .element_outputs(params, *id, state)
                    .into_iter()
                    .find(|o| &o.name == q)
                    .map(|o| o.value)
                    .unwrap_or(f64::NAN),
            })
            .collect()
    }

    /// Record a sample now.
    pub fn record(&mut self, model: &Model, params: &Params, state: &State) {
        let v = self.measure(model, params, state);
        self.time.push(state.t);
        for (h, x) in self.values.iter_mut().zip(v) {
            h.push(x);
        }
        if self.max_samples.is_some_and(|m| self.time.len() >= m) {
            self.decimate();
        }
    }

    /// Keep samples 0, 2, 4, ... and double the interval.
    fn decimate(&mut self) {
        fn halve(v: &mut Vec<f64>) {
            let mut k = 0;
            for i in (0..v.len()).step_by(2) {
                v[k] = v[i];
                k += 1;
            }
            v.truncate(k);
        }
        halve(&mut self.time);
        for h in &mut self.values {
            halve(h);
        }
        self.interval *= 2.0;
        if let Some(&last) = self.time.last() {
            self.next = last + self.interval;
        }
    }
}

impl Observer for Recorder {
    fn observe(&mut self, model: &Model, params: &Params, state: &State) -> bool {
        if state.t + 1e-12 >= self.next {
            self.record(model, params, state);
            self.next = state.t + self.interval;
        } else {
            // keep spin unwrapping current between samples
            for s in &mut self.sensors {
                if let Resolved::SpinAngle(a, b, prev) = s {
                    *prev = relative_twist_f64(model, state, *a, *b, *prev);
                }
            }
        }
        true
    }
}
