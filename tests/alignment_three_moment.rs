//! Continuous beams on three and four supports against Clapeyron's three-moment equation
//! (Euler-Bernoulli, uniform weight, overhangs, support elevations):
//! `M_{i-1} L_i + 2 M_i (L_i + L_{i+1}) + M_{i+1} L_{i+1} =
//!  -w (L_i^3 + L_{i+1}^3) / 4 + 6 EI ((h_{i-1} - h_i)/L_i + (h_{i+1} - h_i)/L_{i+1})`
//! (sagging moments positive, w the weight per length, h the support elevation), and
//! `R_i = w (L_i + L_{i+1})/2 + (M_{i-1} - M_i)/L_i + (M_{i+1} - M_i)/L_{i+1}`.

use driveline::analyses::alignment::{Bearing, Condition, ShaftLine};
use driveline::fe::Material;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

const D: f64 = 0.12;

/// Line over `stations` (support positions) with overhangs `a0`, `a1`; elevations `h`.
fn line(stations: &[f64], a0: f64, a1: f64, h: &[f64]) -> ShaftLine {
    let x0 = stations[0] - a0;
    let mut l = ShaftLine::new(x0, Material::steel());
    l.timoshenko = false;
    l.segment(stations[stations.len() - 1] + a1, D, 0.0);
    for (i, &x) in stations.iter().enumerate() {
        let mut b = Bearing::rigid(&format!("S{i}"), x);
        b.cold_offset[0] = h[i];
        l.bearings.push(b);
    }
    l
}

/// Reactions by the three-moment equation.
fn clapeyron(stations: &[f64], a0: f64, a1: f64, h: &[f64]) -> Vec<f64> {
    let n = stations.len();
    let mat = Material::steel();
    let w = mat.density() * PI * D * D / 4.0 * 9.81;
    let ei = mat.e() * PI * D.powi(4) / 64.0;
    let l: Vec<f64> = (1..n).map(|i| stations[i] - stations[i - 1]).collect(); // l[i-1] = L_i
    let mut m = vec![0.0; n];
    m[0] = -w * a0 * a0 / 2.0; // the overhangs' cantilever moments
    m[n - 1] = -w * a1 * a1 / 2.0;
    let k = n - 2; // interior supports
    let mut a = DMatrix::zeros(k, k);
    let mut b = DVector::zeros(k);
    for r in 0..k {
        let i = r + 1;
        let (li, lj) = (l[i - 1], l[i]);
        a[(r, r)] = 2.0 * (li + lj);
        if r > 0 {
            a[(r, r - 1)] = li;
        }
        if r + 1 < k {
            a[(r, r + 1)] = lj;
        }
        b[r] = -w * (li.powi(3) + lj.powi(3)) / 4.0
            + 6.0 * ei * ((h[i - 1] - h[i]) / li + (h[i + 1] - h[i]) / lj);
        if r == 0 {
            b[r] -= m[0] * li;
        }
        if r + 1 == k {
            b[r] -= m[n - 1] * lj;
        }
    }
    let x = a.lu().solve(&b).unwrap();
    for r in 0..k {
        m[r + 1] = x[r];
    }
    (0..n)
        .map(|i| {
            let mut r = 0.0;
            if i > 0 {
                r += w * l[i - 1] / 2.0 + (m[i - 1] - m[i]) / l[i - 1];
            } else {
                r += w * a0;
            }
            if i + 1 < n {
                r += w * l[i] / 2.0 + (m[i + 1] - m[i]) / l[i];
            } else {
                r += w * a1;
            }
            r
        })
        .collect()
}

fn compare(stations: &[f64], a0: f64, a1: f64, h: &[f64]) {
    let got: Vec<f64> = line(stations, a0, a1, h)
        .solve(Condition::Cold)
        .unwrap()
        .vertical
        .reactions
        .iter()
        .map(|r| r.reaction)
        .collect();
    let want = clapeyron(stations, a0, a1, h);
    let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = got
        .iter()
        .zip(&want)
        .map(|(g, w)| (g - w).abs())
        .fold(0.0, f64::max)
        / scale;
    eprintln!(
        "supports {stations:?}, overhangs {a0}/{a1}, elevations {h:?}:\n  TMM {got:?}\n  three-moment {want:?}\n  rel {err:.2e}"
    );
    // both exact for Euler-Bernoulli beams: round-off
    assert!(err < 1e-9);
}

#[test]
fn three_supports_equal_and_unequal_spans() {
    compare(&[0.0, 2.0, 4.0], 0.0, 0.0, &[0.0; 3]);
    // the classical 3wL/8, 5wL/4, 3wL/8 for equal spans
    let w = 7850.0 * PI * D * D / 4.0 * 9.81;
    let r = clapeyron(&[0.0, 2.0, 4.0], 0.0, 0.0, &[0.0; 3]);
    assert!(
        (r[1] / (1.25 * w * 2.0) - 1.0).abs() < 1e-12
            && (r[0] / (0.375 * w * 2.0) - 1.0).abs() < 1e-12
    );
    compare(&[0.0, 2.0, 5.0], 0.3, 0.5, &[0.0; 3]);
}

#[test]
fn four_supports_with_overhangs_and_elevations() {
    compare(&[0.0, 1.5, 4.0, 6.0], 0.4, 0.3, &[0.0; 4]);
    // raise the second support 0.2 mm and lower the third 0.1 mm
    compare(&[0.0, 1.5, 4.0, 6.0], 0.4, 0.3, &[0.0, 2e-4, -1e-4, 0.0]);
}
