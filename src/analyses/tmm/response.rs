//! Solutions of a chain: the states along it (a forced response, a static solution, a mode
//! shape), the support reactions, and the boundary determinant whose zeros are the natural
//! frequencies.

use super::error::{OptionProblem, TmmError};
use super::{C64, Chain, Motion, propagate};
use serde::{Deserialize, Serialize};

/// Where a reported state sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StationKind {
    /// the start of the chain or branch
    Start,
    /// just before a point element
    BeforePoint,
    /// just after a point element
    AfterPoint,
    /// inside a field (sampled)
    InField,
    /// at the end of a field
    FieldEnd,
    /// a named station
    Named,
}

/// The state at one station of a solved chain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StationState {
    /// branch path (indices of the branch items, outermost first); empty on the main chain
    pub branch: Vec<usize>,
    /// index of the item in its chain (or branch) the station belongs to
    pub item: usize,
    /// station kind
    pub kind: StationKind,
    /// name of a named station
    pub name: Option<String>,
    /// whether the point element is a rigid support (its reaction is the jump across it)
    pub support: bool,
    /// position along the chain from its start (a branch: from its junction), m
    pub x: f64,
    /// real parts of the state components ([`Motion::state_names`])
    pub re: Vec<f64>,
    /// imaginary parts
    pub im: Vec<f64>,
}

/// A solved chain: states along it (a forced response, a static solution, a mode shape).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Response {
    /// the motion
    pub motion: Motion,
    /// forcing frequency (Hz); 0 for statics
    pub frequency_hz: f64,
    /// states in chain order (branches after their junction)
    pub stations: Vec<StationState>,
}

impl Response {
    /// The state at the named station, as complex numbers.
    pub fn at(&self, name: &str) -> Option<Vec<C64>> {
        self.stations
            .iter()
            .find(|s| s.name.as_deref() == Some(name))
            .map(|s| {
                s.re.iter()
                    .zip(&s.im)
                    .map(|(r, i)| C64::new(*r, *i))
                    .collect()
            })
    }
    /// The reactions of the supports of the main chain, in order: `(x, reaction)`, the
    /// force (moment) the support exerts on the chain (+ displacement direction).
    pub fn reactions(&self) -> Vec<(f64, C64)> {
        self.support_jumps(&[])
    }
    fn support_jumps(&self, branch: &[usize]) -> Vec<(f64, C64)> {
        let f = self.motion.dim() - 1;
        let mut out = Vec::new();
        let sts: Vec<&StationState> = self
            .stations
            .iter()
            .filter(|s| s.branch == branch)
            .collect();
        for w in sts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a.kind == StationKind::BeforePoint
                && b.kind == StationKind::AfterPoint
                && a.item == b.item
                && a.support
            {
                let ja = C64::new(a.re[f], a.im[f]);
                let jb = C64::new(b.re[f], b.im[f]);
                // bending: V+ = V- + R; axial/torsion: N+ = N- - R
                let r = if self.motion == Motion::Bending {
                    jb - ja
                } else {
                    ja - jb
                };
                out.push((a.x, r));
            }
        }
        out
    }
}

/// Evaluate the boundary determinant at `frequency_hz` (undamped or damped; real for an
/// undamped chain). Its zeros are the natural frequencies; its sign is that of the true
/// determinant of the conditions (see the module docs).
pub fn determinant(chain: &Chain, frequency_hz: f64) -> Result<C64, TmmError> {
    chain.validate()?;
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    Ok(propagate::determinant(chain, omega, false))
}

/// Options of [`forced_response`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct ResponseOptions {
    /// largest spacing of the reported states inside fields (m): a field of length `L` is
    /// stepped in a multiple of `ceil(L / h)` equal steps (more only where a bending field
    /// needs finer steps), so every point `L k / ceil(L / h)` is reported; `None`: field
    /// ends only
    pub sample_spacing: Option<f64>,
}

/// Steady harmonic response at `frequency_hz` to the chain's loads (point forces and
/// moments, distributed loads, support offsets): complex amplitudes along the chain.
/// At 0 Hz this is the static solution (shaft alignment).
pub fn forced_response(
    chain: &Chain,
    frequency_hz: f64,
    options: &ResponseOptions,
) -> Result<Response, TmmError> {
    chain.validate()?;
    if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
        return Err(TmmError::InvalidOptions(OptionProblem::Frequency {
            frequency_hz,
        }));
    }
    if let Some(h) = options.sample_spacing
        && !(h.is_finite() && h > 0.0)
    {
        return Err(TmmError::InvalidOptions(OptionProblem::SampleSpacing {
            spacing: h,
        }));
    }
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    propagate::solve(
        chain,
        omega,
        propagate::Solve::Forced,
        options.sample_spacing,
    )
    .map(|(mut r, _)| {
        r.frequency_hz = frequency_hz;
        r
    })
    .map_err(|_| TmmError::Singular { frequency_hz })
}

/// The undamped mode shape at a natural frequency `frequency_hz` (a root of
/// [`determinant`]), normalised so that its largest displacement component is 1.
pub fn mode_shape(
    chain: &Chain,
    frequency_hz: f64,
    options: &ResponseOptions,
) -> Result<Response, TmmError> {
    chain.validate()?;
    let omega = 2.0 * std::f64::consts::PI * frequency_hz;
    let (mut r, _) = propagate::solve(chain, omega, propagate::Solve::Mode, options.sample_spacing)
        .map_err(|_| TmmError::Singular { frequency_hz })?;
    r.frequency_hz = frequency_hz;
    Ok(r)
}
