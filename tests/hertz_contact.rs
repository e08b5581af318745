//! Hertz contact constants of the ball bearings, checked against an independent
//! computation written here in a different way: Johnson's form of the elliptical Hertz
//! solution (*Contact Mechanics*, 1985, sec. 3.4: `B/A = (kappa^2 E - K)/(K - E)`,
//! `p0 = (A+B) E* b / E`, `P = 2/3 pi a b p0`, `delta = p0 b K / E*`), with the elliptic
//! integrals by quadrature and the ellipticity by plain bisection in kappa; and against the
//! Hamrock & Brewe (1983) curve fits within their published accuracy.

use driveline::elements::bearing::hertz_ball::{
    BallBearing, HertzContact, complete_elliptic_integrals, ellipticity_from_curvature_difference,
};
use std::f64::consts::PI;

/// K(e), E(e) by the trapezoidal rule on [0, pi/2]: the integrands are smooth, even and
/// pi-periodic in phi, so the rule converges geometrically (20 000 points: far below 1e-14
/// for the moduli here, e < 0.999).
fn elliptic_quadrature(e: f64) -> (f64, f64) {
    let n = 20_000;
    let h = 0.5 * PI / n as f64;
    let (mut k, mut ee) = (0.0, 0.0);
    for i in 0..=n {
        let phi = i as f64 * h;
        let w = if i == 0 || i == n { 0.5 } else { 1.0 };
        let s = 1.0 - e * e * phi.sin().powi(2);
        k += w / s.sqrt();
        ee += w * s.sqrt();
    }
    (k * h, ee * h)
}

/// Johnson: solve B/A = (kappa^2 E - K)/(K - E) for kappa by bisection on [1, 200].
fn kappa_johnson(b_over_a: f64) -> f64 {
    let g = |kappa: f64| {
        let e = (1.0 - 1.0 / (kappa * kappa)).sqrt();
        let (k, ee) = elliptic_quadrature(e);
        (kappa * kappa * ee - k) / (k - ee) - b_over_a
    };
    let (mut lo, mut hi) = (1.0 + 1e-6, 200.0);
    for _ in 0..70 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Independent contact: principal curvatures of the ball-raceway pair from the raw
/// geometry (rolling plane and groove plane), then Johnson's equations.
struct Johnson {
    kappa: f64,
    sum_ab: f64,
    k: f64,
    e: f64,
    e_star: f64,
}

impl Johnson {
    fn new(curv_rolling: f64, curv_groove: f64, e_star: f64) -> Self {
        let (big, small) = if curv_rolling > curv_groove {
            (curv_rolling, curv_groove)
        } else {
            (curv_groove, curv_rolling)
        };
        let kappa = kappa_johnson(big / small);
        let e = (1.0 - 1.0 / (kappa * kappa)).sqrt();
        let (k, ee) = elliptic_quadrature(e);
        Johnson {
            kappa,
            sum_ab: 0.5 * (curv_rolling + curv_groove),
            k,
            e: ee,
            e_star,
        }
    }
    /// (b, delta) under the load p
    fn solve(&self, p: f64) -> (f64, f64) {
        let b = (3.0 * p * self.e / (2.0 * PI * self.kappa * self.sum_ab * self.e_star)).cbrt();
        let p0 = self.sum_ab * self.e_star * b / self.e;
        (b, p0 * b * self.k / self.e_star)
    }
}

fn table1_geometry(n: usize) -> (f64, f64, f64, f64) {
    // (dm, D, r_i, r_o) in m, the UUV shaft paper, Table 1, typed again here
    match n {
        1 => (102.500e-3, 10.319e-3, 5.260e-3, 5.370e-3),
        2 => (69.014e-3, 5.820e-3, 3.026e-3, 3.085e-3),
        3 => (51.510e-3, 4.236e-3, 2.203e-3, 2.245e-3),
        _ => (57.511e-3, 4.253e-3, 2.211e-3, 2.254e-3),
    }
}

#[test]
fn agm_elliptic_integrals_match_quadrature() {
    // tolerance 1e-13: both are converged to round-off (~1e-15); margin for the sum of
    // 20 000 terms in the quadrature
    let mut worst: f64 = 0.0;
    for &e in &[0.0, 0.1, 0.5, 0.9, 0.99, 0.995, 0.999] {
        let (k, ee) = complete_elliptic_integrals(e).unwrap();
        let (kq, eq) = elliptic_quadrature(e);
        worst = worst.max(((k - kq) / kq).abs()).max(((ee - eq) / eq).abs());
    }
    println!("AGM vs quadrature: worst relative difference {worst:e}");
    assert!(worst < 1e-13);
    assert!(complete_elliptic_integrals(1.0).is_none());
    assert!(complete_elliptic_integrals(f64::NAN).is_none());
    assert!(ellipticity_from_curvature_difference(1.0).is_err());
    assert!(ellipticity_from_curvature_difference(-0.1).is_err());
}

#[test]
fn table1_contacts_match_johnson_form_with_quadrature() {
    let e_star = 1.0 / (2.0 * (1.0 - 0.3f64.powi(2)) / 210e9);
    let mut worst_kappa: f64 = 0.0;
    let mut worst_delta: f64 = 0.0;
    let mut worst_b: f64 = 0.0;
    let mut worst_kn: f64 = 0.0;
    for n in 1..=4 {
        let b = BallBearing::uuv_table1(n).unwrap();
        let (dm, d, ri, ro) = table1_geometry(n);
        // inner: ball 2/D, race 2/(dm - D) in the rolling plane; ball 2/D, groove -1/r_i
        let ji = Johnson::new(2.0 / d + 2.0 / (dm - d), 2.0 / d - 1.0 / ri, e_star);
        // outer: race concave -2/(dm + D) in the rolling plane
        let jo = Johnson::new(2.0 / d - 2.0 / (dm + d), 2.0 / d - 1.0 / ro, e_star);
        for (c, j) in [(b.inner_contact(), &ji), (b.outer_contact(), &jo)] {
            worst_kappa = worst_kappa.max((c.ellipticity / j.kappa - 1.0).abs());
            for &p in &[10.0, 300.0, 5000.0] {
                let (bj, dj) = j.solve(p);
                worst_delta = worst_delta.max((c.deflection(p) / dj - 1.0).abs());
                let (_, bb) = c.semi_axes(p);
                worst_b = worst_b.max((bb / bj - 1.0).abs());
            }
        }
        // series: delta_i(Q) + delta_o(Q) = (Q/K_n)^(2/3)
        for &q in &[50.0, 2000.0] {
            let dsum = ji.solve(q).1 + jo.solve(q).1;
            worst_kn = worst_kn.max(((q / b.k_n()).powf(2.0 / 3.0) / dsum - 1.0).abs());
        }
        println!(
            "#{n}: kappa_i {:.6} kappa_o {:.6} F_i {:.6} F_o {:.6} sum_i {:.3} 1/m sum_o {:.3} 1/m K_i {:.6e} K_o {:.6e} K_n {:.6e} N/m^1.5",
            b.inner_contact().ellipticity,
            b.outer_contact().ellipticity,
            b.inner_contact().curvature_difference,
            b.outer_contact().curvature_difference,
            b.inner_contact().curvature_sum,
            b.outer_contact().curvature_sum,
            b.inner_contact().stiffness_constant,
            b.outer_contact().stiffness_constant,
            b.k_n()
        );
    }
    println!(
        "worst relative differences: kappa {worst_kappa:e}, delta {worst_delta:e}, b {worst_b:e}, K_n {worst_kn:e}"
    );
    // tolerance 1e-9: the bisection in kappa here stops at ~1e-14 in kappa on [1, 200]
    // (70 halvings of 200), the rest is round-off; any formula error would be >= 1e-3
    assert!(worst_kappa < 1e-9);
    assert!(worst_delta < 1e-9);
    assert!(worst_b < 1e-9);
    assert!(worst_kn < 1e-9);
}

#[test]
fn hamrock_brewe_fits_within_their_accuracy() {
    // Hamrock & Brewe, J. Lubr. Technol. 105 (1983) 171-177: kappa ~ 1.0339 (Ry/Rx)^0.6360,
    // E ~ 1.0003 + 0.5968 Rx/Ry, K ~ 1.5277 + 0.6023 ln(Ry/Rx). The fits were made for
    // moderate curvature ratios; the kappa fit drifts to ~4 % at Ry/Rx ~ 60 (bearing #1's
    // inner contact; an independent evaluation gives 3.9 % at 60, 1.3 % at 30), so the
    // tolerances are 4 % on kappa and 1 % on E and K: a check of the order, the exact
    // check is the Johnson-form test above.
    let mut worst = [0.0f64; 3];
    for n in 1..=4 {
        let b = BallBearing::uuv_table1(n).unwrap();
        let (dm, d, ri, ro) = table1_geometry(n);
        for (c, cx, cy) in [
            (
                b.inner_contact(),
                2.0 / d + 2.0 / (dm - d),
                2.0 / d - 1.0 / ri,
            ),
            (
                b.outer_contact(),
                2.0 / d - 2.0 / (dm + d),
                2.0 / d - 1.0 / ro,
            ),
        ] {
            let ratio = cx / cy; // Ry / Rx
            let kf = 1.0339 * ratio.powf(0.6360);
            let ef = 1.0003 + 0.5968 / ratio;
            let ff = 1.5277 + 0.6023 * ratio.ln();
            worst[0] = worst[0].max((c.ellipticity / kf - 1.0).abs());
            worst[1] = worst[1].max((c.elliptic_e / ef - 1.0).abs());
            worst[2] = worst[2].max((c.elliptic_k / ff - 1.0).abs());
        }
    }
    println!(
        "Hamrock-Brewe fits: worst relative differences kappa {:.4}, E {:.4}, K {:.4}",
        worst[0], worst[1], worst[2]
    );
    assert!(worst[0] < 0.04);
    assert!(worst[1] < 0.01);
    assert!(worst[2] < 0.01);
}

#[test]
fn circular_contact_is_classical_hertz() {
    // two equal steel spheres R = 10 mm: delta = (9 P^2 / (16 R_e E*^2))^(1/3), R_e = R/2
    let r = 0.01;
    let ep = 210e9 / (1.0 - 0.09);
    let c = HertzContact::from_curvatures(1.0 / r, 1.0 / r, 1.0 / r, 1.0 / r, ep).unwrap();
    let e_star = ep / 2.0;
    let p = 100.0;
    let exact = (9.0 * p * p / (16.0 * (r / 2.0) * e_star * e_star)).cbrt();
    let err = (c.deflection(p) / exact - 1.0).abs();
    println!("sphere-sphere deflection relative error {err:e}");
    // tolerance 1e-13: closed form, round-off only
    assert!(err < 1e-13);
    assert_eq!(c.ellipticity, 1.0);
}

#[test]
fn series_constant_of_angle_dependence_is_small() {
    // Quantifies the documented approximation: K_n held at the reference angle.
    for n in 1..=4 {
        let b = BallBearing::uuv_table1(n).unwrap();
        let (_, _, k20) = b.contact_constants_at(20f64.to_radians()).unwrap();
        let rel = k20 / b.k_n() - 1.0;
        println!("#{n}: K_n(20 deg)/K_n(0) - 1 = {rel:e}");
        // tolerance 1e-3: ten times below the "well under 1 %" of BallBearing::new's docs
        assert!(rel.abs() < 1e-3);
    }
}
