//! One period of a recorded channel: its samples, summary and harmonics (exact DFT bins),
//! and trigonometric interpolation between the samples.

use nalgebra::Complex;
use std::f64::consts::PI;

/// One harmonic of a channel: `amplitude cos(2 pi order t / T + phase)`, `t` from the
/// period's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// Multiple of the cycle frequency (1 = the mesh frequency).
    pub order: usize,
    /// Amplitude (channel units).
    pub amplitude: f64,
    /// Phase (rad).
    pub phase: f64,
}

/// One period of a channel and its summary.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelPeriod {
    /// Channel name, `"<item>.<quantity>"` as the
    /// [`Recorder`](crate::solvers::sensors::Recorder) names it.
    pub name: String,
    /// `N + 1` samples at the steps of the period, both ends included.
    pub values: Vec<f64>,
    /// Change over the period, `values[N] - values[0]` (zero to tolerance for a periodic
    /// quantity; the spin angle advance for an angle).
    pub drift: f64,
    /// Time average over the period.
    pub mean: f64,
    /// Smallest of the `N` samples of the period.
    pub min: f64,
    /// Largest of the `N` samples of the period.
    pub max: f64,
    /// `max - min` of the samples (a sampled peak: the continuous one can lie higher by
    /// up to about `(pi / N)^2 / 2` of the amplitude).
    pub peak_to_peak: f64,
    /// Harmonics 1, 2, ... of the cycle frequency (exact DFT bins of the `N` samples).
    pub harmonics: Vec<Harmonic>,
    /// DFT bins `0..=N/2` of the drift-free samples.
    coefficients: Vec<Complex<f64>>,
}

impl ChannelPeriod {
    pub(super) fn new(name: String, values: Vec<f64>, harmonics: usize) -> Self {
        let n = values.len() - 1;
        let drift = values[n] - values[0];
        let p: Vec<f64> = (0..n)
            .map(|k| values[k] - drift * k as f64 / n as f64)
            .collect();
        let coefficients: Vec<Complex<f64>> = (0..=n / 2)
            .map(|m| {
                let mut s = Complex::new(0.0, 0.0);
                for (k, &x) in p.iter().enumerate() {
                    // twiddle angle reduced in integers: exact to round-off for any N
                    let th = -2.0 * PI * ((m * k) % n) as f64 / n as f64;
                    s += Complex::new(x * th.cos(), x * th.sin());
                }
                s
            })
            .collect();
        let harm = (1..=harmonics.min(n / 2))
            .map(|m| {
                let c = coefficients[m];
                let f = if 2 * m == n { 1.0 } else { 2.0 };
                Harmonic {
                    order: m,
                    amplitude: f * c.norm() / n as f64,
                    phase: c.im.atan2(c.re),
                }
            })
            .collect();
        let (min, max) = values[..n]
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        Self {
            name,
            drift,
            mean: coefficients[0].re / n as f64 + 0.5 * drift,
            min,
            max,
            peak_to_peak: max - min,
            harmonics: harm,
            coefficients,
            values,
        }
    }

    /// Harmonic of order `order` (1-based), if reported.
    pub fn harmonic(&self, order: usize) -> Option<&Harmonic> {
        self.harmonics.iter().find(|h| h.order == order)
    }

    /// The channel at `fraction` of the period (0 = start, 1 = end; any real number),
    /// by trigonometric interpolation of the samples plus the linear drift.
    pub fn value_at(&self, fraction: f64) -> f64 {
        let n = self.values.len() - 1;
        let mut x = self.coefficients[0].re;
        for (m, c) in self.coefficients.iter().enumerate().skip(1) {
            let (s, co) = (2.0 * PI * m as f64 * fraction).sin_cos();
            let re = c.re * co - c.im * s;
            x += if 2 * m == n { re } else { 2.0 * re };
        }
        x / n as f64 + self.drift * fraction
    }
}
