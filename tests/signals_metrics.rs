//! Signal metrics on synthetic signals with known values.

use driveline::analyses::signals::{
    ImpulseOptions, PeakOptions, SignalError, Window, amplitude_spectrum, find_peaks,
    fundamental_amplitude, impulse_natural_frequencies, peak_to_peak, rms, single_bin_dft,
};
use std::f64::consts::PI;

fn sampled(n: usize, dt: f64, f: impl Fn(f64) -> f64) -> Vec<f64> {
    (0..n).map(|k| f(k as f64 * dt)).collect()
}

#[test]
fn sinusoid_rms_ppv_ffa_exact() {
    // 12 000 rpm -> 200 Hz; dt = 1e-5 s gives 500 samples per period, 25 periods
    let (a, f, dt, n) = (0.00329, 200.0, 1e-5, 12_500);
    let x = sampled(n, dt, |t| a * (2.0 * PI * f * t).cos());
    let e_rms = (rms(&x).unwrap() - a / 2f64.sqrt()).abs() / a;
    // samples land on both extremes (t = 0 and half periods), so PPV = 2A exactly
    let e_ppv = (peak_to_peak(&x).unwrap() - 2.0 * a).abs() / a;
    let e_ffa = (fundamental_amplitude(&x, dt, f, 1e-6).unwrap() - a).abs() / a;
    println!("sinusoid: relative errors RMS {e_rms:e}, PPV {e_ppv:e}, FFA {e_ffa:e}");
    // 1e-12: the brief's criterion; the sums are exact up to round-off (~1e-15)
    assert!(e_rms < 1e-12 && e_ppv < 1e-12 && e_ffa < 1e-12);
    // a phase that misses the extremes: 2A cos(pi/S) <= PPV <= 2A with S samples/period
    let y = sampled(n, dt, |t| a * (2.0 * PI * f * t + 0.1234).sin());
    let ppv = peak_to_peak(&y).unwrap();
    assert!(ppv <= 2.0 * a * (1.0 + 1e-15) && ppv >= 2.0 * a * (PI / 500.0).cos());
    let e = (fundamental_amplitude(&y, dt, f, 1e-6).unwrap() - a).abs() / a;
    assert!(e < 1e-12, "phase-shifted FFA error {e:e}");
}

#[test]
fn two_tone_signal() {
    // 1x and 2x of 24 000 rpm: 400 Hz and 800 Hz, with an offset
    let (a1, a2, c, dt, n) = (2.0e-3, 0.7e-3, 0.3e-3, 2.5e-5, 8_000); // 0.2 s
    let x = sampled(n, dt, |t| {
        c + a1 * (2.0 * PI * 400.0 * t + 0.3).cos() + a2 * (2.0 * PI * 800.0 * t - 1.1).sin()
    });
    let e1 = (fundamental_amplitude(&x, dt, 400.0, 1e-6).unwrap() - a1).abs() / a1;
    let e2 = (fundamental_amplitude(&x, dt, 800.0, 1e-6).unwrap() - a2).abs() / a2;
    let rms_exact = (c * c + 0.5 * (a1 * a1 + a2 * a2)).sqrt();
    let er = (rms(&x).unwrap() - rms_exact).abs() / rms_exact;
    let single = single_bin_dft(&x, dt, 400.0).unwrap().norm();
    let es = (single - a1).abs() / a1;
    println!("two-tone: FFA errors {e1:e}, {e2:e}; RMS {er:e}; single-bin DFT {es:e}");
    // 1e-12 each: integer periods of both tones and of their difference, exact sums
    assert!(e1 < 1e-12 && e2 < 1e-12 && er < 1e-12 && es < 1e-12);
}

#[test]
fn non_integer_periods_and_bad_input_are_errors() {
    let dt = 1e-4;
    let x = sampled(1000, dt, |t| (2.0 * PI * 50.0 * t).cos());
    assert!(matches!(
        fundamental_amplitude(&x, dt, 52.0, 1e-6),
        Err(SignalError::NotIntegerPeriods { .. })
    ));
    assert!(matches!(
        fundamental_amplitude(&x, dt, 6000.0, 1e-6),
        Err(SignalError::InvalidFrequency { .. })
    ));
    assert!(matches!(rms(&[]), Err(SignalError::TooShort(_))));
    assert!(matches!(
        peak_to_peak(&[1.0, f64::NAN]),
        Err(SignalError::NonFinite { index: 1 })
    ));
    assert!(matches!(
        amplitude_spectrum(&x, -1.0, Window::Hann, 1),
        Err(SignalError::InvalidTimeStep(_))
    ));
    assert!(amplitude_spectrum(&x, dt, Window::Exponential { decay_time: 0.0 }, 1).is_err());
    assert!(amplitude_spectrum(&x, dt, Window::Rectangular, 0).is_err());
}

#[test]
fn fft_spectrum_equals_direct_dft() {
    // pseudo-random signal; every rustfft bin against a direct single-bin DFT
    let mut s = 12345u64;
    let x: Vec<f64> = (0..1000)
        .map(|_| {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let dt = 1e-3;
    let sp = amplitude_spectrum(&x, dt, Window::Rectangular, 1).unwrap();
    let mut worst: f64 = 0.0;
    for k in 1..500 {
        let direct = single_bin_dft(&x, dt, sp.frequencies[k]).unwrap().norm();
        worst = worst.max((sp.amplitudes[k] - direct).abs());
    }
    println!("FFT vs direct DFT: worst absolute difference {worst:e} (amplitudes ~1e-2)");
    // round-off of 1000-term sums: 1e-13
    assert!(worst < 1e-13);
    // a bin-centred sinusoid reads its amplitude with the Hann window too
    let y = sampled(1000, dt, |t| 0.5 * (2.0 * PI * 100.0 * t).cos());
    let sh = amplitude_spectrum(&y, dt, Window::Hann, 1).unwrap();
    assert!((sh.amplitudes[100] - 0.5).abs() < 1e-12);
}

#[test]
fn peak_interpolation_off_bin() {
    // two off-bin tones, Hann window, no zero padding: Grandke's Hann interpolation
    let (dt, n) = (1e-4, 4096); // df = 2.441 Hz
    let (f1, f2) = (335.37, 1211.9);
    let x = sampled(n, dt, |t| {
        (2.0 * PI * f1 * t).sin() + 0.3 * (2.0 * PI * f2 * t).cos()
    });
    let sp = amplitude_spectrum(&x, dt, Window::Hann, 1).unwrap();
    let p = find_peaks(&sp, &PeakOptions::default()).unwrap();
    assert_eq!(p.len(), 2, "{p:?}");
    let e1 = (p[0].frequency - f1).abs() / sp.df;
    let e2 = (p[1].frequency - f2).abs() / sp.df;
    let ea = (p[0].amplitude - 1.0)
        .abs()
        .max((p[1].amplitude - 0.3).abs() / 0.3);
    println!(
        "off-bin tones: frequency errors {e1:.2e} and {e2:.2e} bins, worst amplitude error {ea:.2e}"
    );
    // exact for an isolated tone; what remains is the leakage of the other tone and of the
    // negative-frequency image through Hann side lobes (falling 18 dB/octave), measured
    // ~2e-8: tolerance 1e-6 bin and 1e-6 in amplitude. Without interpolation: up to 0.5
    // bin and 15 %.
    assert!(e1 < 1e-6 && e2 < 1e-6);
    assert!(ea < 1e-6);
    // the Gaussian (log-parabola) fallback with 8x zero padding: the peak spans 32 padded
    // bins, so the parabola is near exact (measured 2e-5 bin, 1e-6 amplitude): tolerance
    // 1e-4 bin of the unpadded spacing and 1e-5 in amplitude. With padding the Hann side
    // lobes (-31.5 dB = 2.7 %) are resolved as separate local peaks, so the height
    // threshold goes above them.
    let sz = amplitude_spectrum(&x, dt, Window::Hann, 8).unwrap();
    let opts = PeakOptions {
        min_relative_height: 0.05,
        ..PeakOptions::default()
    };
    let q = find_peaks(&sz, &opts).unwrap();
    assert_eq!(q.len(), 2, "{q:?}");
    let g1 = (q[0].frequency - f1).abs() / sp.df;
    let g2 = (q[1].frequency - f2).abs() / sp.df;
    let ga = (q[0].amplitude - 1.0)
        .abs()
        .max((q[1].amplitude - 0.3).abs() / 0.3);
    println!(
        "8x padded, log-parabola: frequency errors {g1:.2e} and {g2:.2e} bins, amplitude {ga:.2e}"
    );
    assert!(g1 < 1e-4 && g2 < 1e-4 && ga < 1e-5);
}

/// Exact argmax of the DTFT magnitude of the record near `f0` (golden-section search on the
/// direct sum), the value an infinitely zero-padded spectrum would peak at.
fn dtft_peak(x: &[f64], dt: f64, f0: f64, half_width: f64) -> f64 {
    let g = |f: f64| -single_bin_dft(x, dt, f).unwrap().norm();
    let (mut a, mut b) = (f0 - half_width, f0 + half_width);
    let r = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..100 {
        let c = b - r * (b - a);
        let d = a + r * (b - a);
        if g(c) < g(d) { b = d } else { a = c }
    }
    0.5 * (a + b)
}

#[test]
fn impulse_response_natural_frequencies() {
    // the UUV shaft paper's impact test: dt = 1e-4 s, 0.2 s record; two modes
    let (dt, n) = (1e-4, 2000);
    let modes = [(335.0, 0.02, 1.0), (1210.0, 0.01, 0.4)];
    let x = sampled(n, dt, |t| {
        modes
            .iter()
            .map(|&(f, z, a)| {
                let w = 2.0 * PI * f;
                a * (-z * w * t).exp() * (w * (1.0 - z * z).sqrt() * t).sin()
            })
            .sum()
    });
    let p = impulse_natural_frequencies(&x, dt, &ImpulseOptions::default()).unwrap();
    assert_eq!(p.len(), 2, "{p:?}");
    for (pk, &(f, z, _)) in p.iter().zip(&modes) {
        let exact_peak = dtft_peak(&x, dt, f, 5.0);
        let continuous_peak = f * (1.0 - 2.0 * z * z).sqrt();
        println!(
            "mode {f} Hz (zeta {z}): estimate {:.4} Hz, DTFT peak {exact_peak:.4} Hz, f_n sqrt(1-2 zeta^2) = {continuous_peak:.4} Hz, estimate - f_n = {:.4} Hz",
            pk.frequency,
            pk.frequency - f
        );
        // estimator vs the exact spectral maximum: 0.01 Hz (bin 0.3125 Hz with 16x
        // padding; log-parabola error on a Lorentzian peak 2 zeta f = 13 Hz wide is ~1e-3 Hz)
        assert!((pk.frequency - exact_peak).abs() < 0.01);
        // vs the natural frequency: within zeta^2 f_n (physics of the peak) + sampling and
        // the other mode's tail: 0.1 %
        assert!((pk.frequency / f - 1.0).abs() < 1e-3);
    }
}
