//! Signal metrics of the UUV shaft paper ("A Multi-Body Dynamic Study on the Torsional
//! Vibrations of a Propulsion Shaft System", Figs. 6-11): RMS, peak-to-peak value (PPV), fundamental
//! frequency amplitude (FFA), single-sided amplitude spectra (rustfft), spectral peak
//! picking with interpolation, and the natural frequencies of an impulse response.
//!
//! Definitions (`docs/reference-uuv.md`, forced-response section): `RMS = sqrt(mean(x^2))`,
//! `PPV = max - min`, `FFA = 2 |X_m| / N` for the DFT of an integer number `m` of periods
//! of the excitation. For a steady sinusoid of amplitude A: RMS = A/sqrt 2, PPV = 2A, FFA = A.
//!
//! ```
//! use driveline::analyses::signals::{rms, peak_to_peak, fundamental_amplitude};
//! let (dt, f, a) = (1e-4, 50.0, 0.7);
//! let x: Vec<f64> = (0..2000).map(|n| a * (2.0 * std::f64::consts::PI * f * n as f64 * dt).cos()).collect();
//! assert!((rms(&x).unwrap() - a / 2f64.sqrt()).abs() < 1e-12);
//! assert!((peak_to_peak(&x).unwrap() - 2.0 * a).abs() < 1e-12);
//! assert!((fundamental_amplitude(&x, dt, f, 1e-6).unwrap() - a).abs() < 1e-12);
//! ```

use nalgebra::Complex;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// Errors of the signal metrics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SignalError {
    /// The signal has no samples (or too few for the requested operation).
    #[error("signal too short: {0}")]
    TooShort(Shortfall),
    /// A sample is NaN or infinite.
    #[error("signal sample {index} is not finite")]
    NonFinite {
        /// index of the first bad sample
        index: usize,
    },
    /// The time step is not finite and positive.
    #[error("time step must be finite and positive, got {0}")]
    InvalidTimeStep(f64),
    /// The analysis window does not hold an integer number of periods.
    #[error(
        "the window holds {periods} periods of {frequency} Hz, not an integer within {tolerance}"
    )]
    NotIntegerPeriods {
        /// periods in the window, `f N dt`
        periods: f64,
        /// the frequency asked for, Hz
        frequency: f64,
        /// the tolerance, periods
        tolerance: f64,
    },
    /// The frequency is not in `(0, Nyquist]`.
    #[error("frequency {frequency} Hz is outside (0, {nyquist}] Hz")]
    InvalidFrequency {
        /// the frequency asked for
        frequency: f64,
        /// the Nyquist frequency `1/(2 dt)`
        nyquist: f64,
    },
    /// An option is out of range.
    #[error("invalid option: {0}")]
    InvalidOption(OptionProblem),
}

/// How short a signal or spectrum is.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Shortfall {
    /// Too few samples.
    #[error("{samples} samples, at least {needed} needed")]
    Samples {
        /// samples given
        samples: usize,
        /// samples needed
        needed: usize,
    },
    /// Too few spectral bins.
    #[error("spectrum has fewer than {needed} bins")]
    Bins {
        /// bins given
        bins: usize,
        /// bins needed
        needed: usize,
    },
}

/// Which option of a signal metric is out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OptionProblem {
    /// The integer-period tolerance of [`fundamental_amplitude`].
    #[error("tolerance must be finite and >= 0, got {tolerance}")]
    Tolerance {
        /// the tolerance, periods
        tolerance: f64,
    },
    /// The time constant of an exponential window.
    #[error("exponential window decay time must be positive, got {decay_time}")]
    DecayTime {
        /// the time constant, s
        decay_time: f64,
    },
    /// The zero padding of a spectrum.
    #[error("zero-pad factor must be 1 to 1024, got {zero_pad_factor}")]
    ZeroPad {
        /// the factor
        zero_pad_factor: usize,
    },
    /// Peak options out of range (negative height, prominence below 1, empty band).
    #[error("{0:?}")]
    Peaks(PeakOptions),
}

fn check(x: &[f64], min_len: usize) -> Result<(), SignalError> {
    if x.len() < min_len {
        return Err(SignalError::TooShort(Shortfall::Samples {
            samples: x.len(),
            needed: min_len,
        }));
    }
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SignalError::NonFinite { index }),
        None => Ok(()),
    }
}

fn check_dt(dt: f64) -> Result<(), SignalError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(SignalError::InvalidTimeStep(dt))
    }
}

/// Root mean square `sqrt(sum x^2 / N)`.
pub fn rms(x: &[f64]) -> Result<f64, SignalError> {
    check(x, 1)?;
    Ok((x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt())
}

/// Peak-to-peak value `max - min` of the samples.
pub fn peak_to_peak(x: &[f64]) -> Result<f64, SignalError> {
    check(x, 1)?;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    Ok(hi - lo)
}

/// DFT of the samples at an arbitrary frequency `f` (Hz), scaled to a single-sided
/// amplitude: `(2/N) sum_n x_n exp(-i 2 pi f n dt)`. Its modulus is the amplitude of a
/// sinusoid at `f` when the window holds an integer number of its periods.
pub fn single_bin_dft(x: &[f64], dt: f64, f: f64) -> Result<Complex<f64>, SignalError> {
    check(x, 1)?;
    check_dt(dt)?;
    if !f.is_finite() {
        return Err(SignalError::InvalidFrequency {
            frequency: f,
            nyquist: 0.5 / dt,
        });
    }
    let w = 2.0 * PI * f * dt;
    let mut s = Complex::new(0.0, 0.0);
    for (n, &v) in x.iter().enumerate() {
        // angle of each term computed directly, not by recurrence, so errors do not grow
        let (sn, cn) = (w * n as f64).sin_cos();
        s += Complex::new(v * cn, -v * sn);
    }
    Ok(s * (2.0 / x.len() as f64))
}

/// Fundamental frequency amplitude (the UUV shaft paper): `2 |X_m| / N`, with `m = f N dt` the number
/// of periods of `f` in the window, which must be an integer within `tolerance` periods
/// (else [`SignalError::NotIntegerPeriods`]). The bin is evaluated as an exact single-bin
/// DFT with twiddle angles `2 pi ((m n) mod N) / N` reduced in integers, so the result is
/// exact to round-off. At the Nyquist bin (`2m = N`) the amplitude is `|X_m| / N`.
pub fn fundamental_amplitude(
    x: &[f64],
    dt: f64,
    frequency: f64,
    tolerance: f64,
) -> Result<f64, SignalError> {
    check(x, 2)?;
    check_dt(dt)?;
    let n = x.len();
    let nyquist = 0.5 / dt;
    if !(frequency.is_finite() && frequency > 0.0 && frequency <= nyquist * (1.0 + 1e-12)) {
        return Err(SignalError::InvalidFrequency { frequency, nyquist });
    }
    if !(tolerance.is_finite() && tolerance >= 0.0) {
        return Err(SignalError::InvalidOption(OptionProblem::Tolerance {
            tolerance,
        }));
    }
    let periods = frequency * n as f64 * dt;
    let m = periods.round();
    if (periods - m).abs() > tolerance || m < 1.0 {
        return Err(SignalError::NotIntegerPeriods {
            periods,
            frequency,
            tolerance,
        });
    }
    let m = m as usize;
    let mut s = Complex::new(0.0, 0.0);
    for (k, &v) in x.iter().enumerate() {
        let idx = ((m as u128 * k as u128) % n as u128) as f64;
        let (sn, cn) = (2.0 * PI * idx / n as f64).sin_cos();
        s += Complex::new(v * cn, -v * sn);
    }
    let scale = if 2 * m == n { 1.0 } else { 2.0 };
    Ok(scale * s.norm() / n as f64)
}

/// Analysis window.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Window {
    /// no weighting (right for a response that has decayed within the record)
    Rectangular,
    /// periodic Hann `0.5 (1 - cos(2 pi n / N))` (steady or non-decaying signals)
    Hann,
    /// exponential `exp(-t / decay_time)`: forces a slowly decaying impulse response to
    /// die out in the record (adds `1/decay_time` to every mode's decay rate)
    Exponential {
        /// time constant of the window, s
        decay_time: f64,
    },
}

impl Window {
    fn weights(&self, n: usize, dt: f64) -> Result<Vec<f64>, SignalError> {
        match *self {
            Window::Rectangular => Ok(vec![1.0; n]),
            Window::Hann => Ok((0..n)
                .map(|k| 0.5 * (1.0 - (2.0 * PI * k as f64 / n as f64).cos()))
                .collect()),
            Window::Exponential { decay_time } => {
                if !(decay_time.is_finite() && decay_time > 0.0) {
                    return Err(SignalError::InvalidOption(OptionProblem::DecayTime {
                        decay_time,
                    }));
                }
                Ok((0..n)
                    .map(|k| (-(k as f64) * dt / decay_time).exp())
                    .collect())
            }
        }
    }
}

/// Single-sided amplitude spectrum.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Spectrum {
    /// bin frequencies `k df`, Hz, `k = 0 ..= N_fft/2`
    pub frequencies: Vec<f64>,
    /// amplitudes, in the signal's unit: a sinusoid of amplitude A centred on a bin reads A
    pub amplitudes: Vec<f64>,
    /// bin spacing `1 / (N_fft dt)`, Hz
    pub df: f64,
    /// the window used
    pub window: Window,
    /// the zero padding used
    pub zero_pad_factor: usize,
}

/// Single-sided amplitude spectrum by rustfft: the windowed record, zero-padded to
/// `zero_pad_factor * N` samples, amplitudes `2 |X_k| / sum(w)` (DC and Nyquist `|X_k| /
/// sum(w)`), so a bin-centred sinusoid of amplitude A reads A for any window. Zero padding
/// interpolates the spectrum; it adds no resolution.
pub fn amplitude_spectrum(
    x: &[f64],
    dt: f64,
    window: Window,
    zero_pad_factor: usize,
) -> Result<Spectrum, SignalError> {
    check(x, 2)?;
    check_dt(dt)?;
    if zero_pad_factor == 0 || zero_pad_factor > 1024 {
        return Err(SignalError::InvalidOption(OptionProblem::ZeroPad {
            zero_pad_factor,
        }));
    }
    let n = x.len();
    let w = window.weights(n, dt)?;
    let gain: f64 = w.iter().sum();
    let nfft = n * zero_pad_factor;
    let mut buf: Vec<rustfft::num_complex::Complex<f64>> = (0..nfft)
        .map(|k| rustfft::num_complex::Complex::new(if k < n { x[k] * w[k] } else { 0.0 }, 0.0))
        .collect();
    FftPlanner::<f64>::new()
        .plan_fft_forward(nfft)
        .process(&mut buf);
    let half = nfft / 2;
    let df = 1.0 / (nfft as f64 * dt);
    let amplitudes = (0..=half)
        .map(|k| {
            let s = if k == 0 || (2 * k == nfft) { 1.0 } else { 2.0 };
            s * buf[k].norm() / gain
        })
        .collect();
    Ok(Spectrum {
        frequencies: (0..=half).map(|k| k as f64 * df).collect(),
        amplitudes,
        df,
        window,
        zero_pad_factor,
    })
}

/// A spectral peak.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Peak {
    /// interpolated frequency, Hz
    pub frequency: f64,
    /// interpolated amplitude
    pub amplitude: f64,
    /// the local-maximum bin
    pub bin: usize,
}

/// Options of [`find_peaks`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakOptions {
    /// ignore peaks below this fraction of the highest amplitude in the band. For steady
    /// tones it must sit above the window's first side lobe (Hann -31.5 dB = 0.027,
    /// rectangular -13.3 dB = 0.22), which zero padding resolves as separate peaks; the
    /// default 0.01 suits impulse responses that decay within the record (smooth spectra).
    pub min_relative_height: f64,
    /// ignore peaks whose prominence ratio (peak over the higher of the two minima that
    /// separate it from higher ground) is below this; 2 = 6 dB. Rejects window side lobes
    /// and ripples of a truncated record.
    pub min_prominence_ratio: f64,
    /// band searched, Hz
    pub f_min: f64,
    /// band searched, Hz
    pub f_max: f64,
    /// at most this many peaks, highest first
    pub max_peaks: usize,
}

impl Default for PeakOptions {
    fn default() -> Self {
        Self {
            min_relative_height: 0.01,
            min_prominence_ratio: 2.0,
            f_min: 0.0,
            f_max: f64::INFINITY,
            max_peaks: 10,
        }
    }
}

/// Peaks of a spectrum, highest first, each refined from the three bins around the maximum:
/// - Hann window without zero padding: the exact two-bin interpolation of the Hann kernel
///   (Grandke, IEEE Trans. Instrum. Meas. 32 (1983)): with `r = |X_{k+1}| / |X_k|` the
///   offset is `d = (2r - 1)/(1 + r)` bins and the amplitude `|X_k| / |sinc(d) / (1 - d^2)|`
///   (exact for an isolated tone; the other tones' and the negative frequency's leakage remain);
/// - otherwise a parabola through the logarithms of the three bins (Gaussian
///   interpolation), which is accurate when zero padding makes the peak span many bins.
pub fn find_peaks(spectrum: &Spectrum, options: &PeakOptions) -> Result<Vec<Peak>, SignalError> {
    let o = options;
    if !(o.min_relative_height >= 0.0 && o.min_prominence_ratio >= 1.0 && o.f_min <= o.f_max) {
        return Err(SignalError::InvalidOption(OptionProblem::Peaks(*o)));
    }
    let a = &spectrum.amplitudes;
    let n = a.len();
    if n < 3 {
        return Err(SignalError::TooShort(Shortfall::Bins {
            bins: n,
            needed: 3,
        }));
    }
    let in_band = |k: usize| {
        let f = spectrum.frequencies[k];
        f >= o.f_min && f <= o.f_max
    };
    let top = (0..n)
        .filter(|&k| in_band(k))
        .map(|k| a[k])
        .fold(0.0, f64::max);
    if top <= 0.0 {
        return Ok(Vec::new());
    }
    let mut peaks = Vec::new();
    for k in 1..n - 1 {
        if !(in_band(k) && a[k] > a[k - 1] && a[k] >= a[k + 1]) {
            continue;
        }
        if a[k] < o.min_relative_height * top {
            continue;
        }
        // prominence: lowest point on each side before reaching higher ground
        let mut left_min = a[k];
        let mut i = k;
        while i > 0 {
            i -= 1;
            if a[i] > a[k] {
                break;
            }
            left_min = left_min.min(a[i]);
        }
        let mut right_min = a[k];
        let mut i = k;
        while i + 1 < n {
            i += 1;
            if a[i] > a[k] {
                break;
            }
            right_min = right_min.min(a[i]);
        }
        let base = left_min.max(right_min);
        if base > 0.0 && a[k] / base < o.min_prominence_ratio {
            continue;
        }
        let (frequency, amplitude) =
            if spectrum.window == Window::Hann && spectrum.zero_pad_factor == 1 {
                // neighbour on the side of the true frequency
                let (side, nb) = if a[k + 1] >= a[k - 1] {
                    (1.0, a[k + 1])
                } else {
                    (-1.0, a[k - 1])
                };
                let r = nb / a[k];
                let d = ((2.0 * r - 1.0) / (1.0 + r)).clamp(0.0, 0.5);
                let kernel = if d > 1e-12 {
                    ((PI * d).sin() / (PI * d) / (1.0 - d * d)).abs()
                } else {
                    1.0
                };
                ((k as f64 + side * d) * spectrum.df, a[k] / kernel)
            } else {
                let (l, c, r) = (a[k - 1].ln(), a[k].ln(), a[k + 1].ln());
                let den = l - 2.0 * c + r;
                let p = if den < 0.0 && l.is_finite() && r.is_finite() {
                    (0.5 * (l - r) / den).clamp(-0.5, 0.5)
                } else {
                    0.0
                };
                ((k as f64 + p) * spectrum.df, (c - 0.25 * (l - r) * p).exp())
            };
        peaks.push(Peak {
            frequency,
            amplitude,
            bin: k,
        });
    }
    peaks.sort_by(|x, y| y.amplitude.total_cmp(&x.amplitude));
    peaks.truncate(o.max_peaks);
    Ok(peaks)
}

/// Options of [`impulse_natural_frequencies`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpulseOptions {
    /// window (rectangular when the response decays within the record)
    pub window: Window,
    /// zero padding of the FFT (interpolates the spectrum for the peak search)
    pub zero_pad_factor: usize,
    /// subtract the mean first (for responses riding on an offset; off by default, since
    /// for a decaying response it only adds a DC leak)
    pub remove_mean: bool,
    /// peak selection
    pub peaks: PeakOptions,
}

impl Default for ImpulseOptions {
    fn default() -> Self {
        Self {
            window: Window::Rectangular,
            zero_pad_factor: 16,
            remove_mean: false,
            peaks: PeakOptions::default(),
        }
    }
}

/// Natural frequencies read from an impulse (impact-test) response, as in the UUV shaft
/// paper's free vibration analysis: amplitude spectrum (window, zero padding) and its interpolated peaks,
/// sorted by frequency. For a mode of damping ratio zeta the spectral peak lies at
/// `f_n sqrt(1 - 2 zeta^2)` (the magnitude maximum of the displacement response), i.e. within
/// `zeta^2 f_n` of the natural frequency.
pub fn impulse_natural_frequencies(
    x: &[f64],
    dt: f64,
    options: &ImpulseOptions,
) -> Result<Vec<Peak>, SignalError> {
    check(x, 4)?;
    let mut y = x.to_vec();
    if options.remove_mean {
        let m = y.iter().sum::<f64>() / y.len() as f64;
        y.iter_mut().for_each(|v| *v -= m);
    }
    let s = amplitude_spectrum(&y, dt, options.window, options.zero_pad_factor)?;
    let mut p = find_peaks(&s, &options.peaks)?;
    p.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok(p)
}
