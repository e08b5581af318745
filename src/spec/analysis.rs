//! Analysis settings and the outputs (sensors) wanted.

use super::AxisSpec;
use serde::{Deserialize, Serialize};

/// Default time step of the analysis settings (s); the same as the integrator's own default
/// (`solvers::transient`, tested there).
pub const DEFAULT_STEP: f64 = 1e-4;
/// Default spectral radius at infinite frequency of the analysis settings.
pub const DEFAULT_RHO_INF: f64 = 0.9;

/// Analysis settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Time step (s).
    pub step: f64,
    /// Spectral radius at infinite frequency.
    pub rho_inf: f64,
    /// End time (s).
    pub end_time: f64,
    /// Output sampling interval (s), 0 = every step.
    pub output_interval: f64,
    /// Window over which speeds must be stationary to call the run settled (s).
    pub settle_window: Option<f64>,
    /// Relative tolerance of the settle detector.
    pub settle_tolerance: Option<f64>,
    /// Window after settling over which outputs are averaged (s).
    pub average_window: Option<f64>,
    /// Tolerance of the direct steady-state solver (relative).
    pub steady_tolerance: Option<f64>,
    /// Start time integrations from the equilibrium at rest under gravity (the shaft
    /// sagged on its bearings, as it lies before start-up) instead of the configuration as
    /// given; the initial speeds are kept.
    #[serde(default)]
    pub start_from_rest: bool,
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        Self {
            step: DEFAULT_STEP,
            rho_inf: DEFAULT_RHO_INF,
            end_time: 1.0,
            output_interval: 0.0,
            settle_window: None,
            settle_tolerance: None,
            average_window: None,
            steady_tolerance: None,
            start_from_rest: false,
        }
    }
}

/// An output (sensor) wanted in the time histories.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum OutputSpec {
    /// Angular velocity of a body about a global axis (rad/s).
    Speed {
        /// Body.
        body: String,
        /// Axis, global.
        axis: [f64; 3],
    },
    /// One global coordinate of a body's centre of mass (m).
    Position {
        /// Body.
        body: String,
        /// Component.
        component: AxisSpec,
    },
    /// Unwrapped spin angle of marker `b` relative to marker `a` about `a`'s x axis (rad);
    /// body names stand for their centre-of-mass markers.
    SpinAngle {
        /// Reference marker.
        a: String,
        /// Measured marker.
        b: String,
    },
    /// A named output of an element.
    Element {
        /// Element name.
        element: String,
        /// Quantity, e.g. `"force_magnitude_n"`.
        quantity: String,
    },
}
