//! Beam element verification against closed-form frequencies (independent values): axial
//! rod, torsional shaft with an end disk, Euler-Bernoulli cantilever, simply supported and
//! two-span continuous beams, and a thick simply supported Timoshenko beam.
//!
//! Tolerances: consistent-mass FE frequencies converge from above as h^2 (rod, torsion) or
//! h^4 (bending); each test states the mesh at which the error is below 0.1 % and checks
//! the error falls with refinement, so a wrong matrix coefficient (which stops
//! convergence) fails.

use driveline::fe;
use driveline::fe::{
    BeamModel, DofMask, EigenMethod, EigenOptions, Material, Segment, ShaftLineSpec, ShearModel,
};
use std::f64::consts::PI;

/// Straight solid beam along +x from 0 to `len`, `n` elements, with named points.
fn beam(
    len: f64,
    d: f64,
    n: usize,
    shear: ShearModel,
    rotary: bool,
    points: &[(&str, f64)],
) -> BeamModel {
    ShaftLineSpec {
        x_start: 0.0,
        segments: vec![Segment {
            x_end: len,
            outer: d,
            inner: 0.0,
        }],
        material: Material::steel(),
        max_element_length: len / n as f64,
        points: points.iter().map(|(s, x)| (s.to_string(), *x)).collect(),
        shear,
        rotary_inertia: rotary,
    }
    .mesh()
    .unwrap()
}

/// Keep only the listed local DOFs free at every node.
fn only(model: &mut BeamModel, free: &[usize]) {
    let mask = DofMask(std::array::from_fn(|i| !free.contains(&i)));
    for i in 0..model.nodes.len() {
        model.fix(i, mask).unwrap();
    }
}

fn freqs(model: &BeamModel, n: usize) -> Vec<f64> {
    let sys = model.assemble().unwrap();
    let opts = EigenOptions {
        method: EigenMethod::Dense,
        ..Default::default()
    };
    fe::modes(&sys, n, &opts).unwrap().frequencies_hz()
}

/// Bisection of f on [a, b] with a sign change.
fn bisect(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m
        } else {
            b = m
        }
    }
    0.5 * (a + b)
}

/// First `n` roots of f on (0, max) found by scanning with step `h`.
fn roots(f: &dyn Fn(f64) -> f64, n: usize, h: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut x = h;
    while out.len() < n {
        if f(x).signum() != f(x + h).signum() && (f(x) - f(x + h)).abs() < 1e6 {
            out.push(bisect(f, x, x + h));
        }
        x += h;
    }
    out
}

fn es(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.2e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn axial_rod_clamped_free() {
    // f_n = (2n - 1) c / (4 L), c = sqrt(E / rho)
    let (len, d) = (2.0, 0.1);
    let c = (210e9f64 / 7850.0).sqrt();
    let exact: Vec<f64> = (1..=3)
        .map(|k| (2 * k - 1) as f64 * c / (4.0 * len))
        .collect();
    let mut last = [f64::INFINITY; 3];
    for n in [10, 20, 40, 80] {
        let mut m = beam(len, d, n, ShearModel::Timoshenko, true, &[]);
        only(&mut m, &[0]);
        m.fix(0, DofMask::ALL).unwrap();
        let f = freqs(&m, 3);
        for k in 0..3 {
            let e = rel(f[k], exact[k]);
            assert!(f[k] > exact[k], "consistent mass converges from above");
            assert!(
                e < last[k] / 3.5,
                "h^2 convergence, mode {k}: {e:e} after {:e}",
                last[k]
            );
            last[k] = e;
            if n == 80 {
                assert!(e < 1e-3, "mode {k} at 80 elements: {e:e}");
            }
        }
    }
    println!("axial rod, 80 elements: errors [{}]", es(&last));
}

#[test]
fn torsion_shaft_with_end_disk() {
    // beta L tan(beta L) = J_shaft / J_disk, beta = omega sqrt(rho / G), clamped at x = 0
    let (len, d): (f64, f64) = (1.0, 0.1);
    let mat = Material::steel();
    let ip = PI * d.powi(4) / 32.0;
    let j_shaft = mat.density() * ip * len;
    let j_disk = 2.0 * j_shaft;
    let ratio = j_shaft / j_disk;
    let bl = roots(&|x: f64| x * x.sin() - ratio * x.cos(), 3, 1e-4);
    let c = (mat.g() / mat.density()).sqrt();
    let exact: Vec<f64> = bl.iter().map(|b| b * c / len / (2.0 * PI)).collect();
    let mut last = [f64::INFINITY; 3];
    for n in [10, 20, 40, 80] {
        let mut m = beam(len, d, n, ShearModel::Timoshenko, true, &[]);
        only(&mut m, &[3]);
        m.fix(0, DofMask::ALL).unwrap();
        m.add_point_mass(n, 0.0, j_disk, 0.0).unwrap();
        let f = freqs(&m, 3);
        for k in 0..3 {
            let e = rel(f[k], exact[k]);
            assert!(e < last[k] / 3.5, "mode {k}: {e:e} after {:e}", last[k]);
            last[k] = e;
        }
    }
    assert!(last.iter().all(|&e| e < 1e-3), "{last:?}");
    println!(
        "torsion + disk, 80 elements: errors [{}] (beta L = {bl:.6?})",
        es(&last)
    );
}

fn eb_factor(d: f64) -> f64 {
    // sqrt(E I / (rho A)) for a solid circle
    let (i, a) = (PI * d.powi(4) / 64.0, PI * d * d / 4.0);
    (210e9 * i / (7850.0 * a)).sqrt()
}

#[test]
fn euler_bernoulli_cantilever() {
    // cos(bL) cosh(bL) = -1; f = (bL)^2 / (2 pi L^2) sqrt(EI / rho A)
    let (len, d) = (2.0, 0.05);
    let bl = roots(&|x: f64| x.cos() * x.cosh() + 1.0, 3, 1e-3);
    assert!((bl[0] - 1.875_104_07).abs() < 1e-7);
    let exact: Vec<f64> = bl
        .iter()
        .map(|b| b * b / (2.0 * PI * len * len) * eb_factor(d))
        .collect();
    let mut last = [f64::INFINITY; 3];
    for n in [4, 8, 16, 32] {
        let mut m = beam(len, d, n, ShearModel::EulerBernoulli, false, &[]);
        only(&mut m, &[1, 5]);
        m.fix(0, DofMask::ALL).unwrap();
        let f = freqs(&m, 3);
        for k in 0..3 {
            let e = rel(f[k], exact[k]);
            assert!(f[k] >= exact[k] * (1.0 - 1e-12));
            // h^4: each halving divides the error by ~16 (asymptotically); 8 is safe
            assert!(
                e < last[k] / 8.0 || e < 1e-9,
                "mode {k} n={n}: {e:e} after {:e}",
                last[k]
            );
            last[k] = e;
            if n >= 16 {
                assert!(e < 1e-3, "mode {k} at {n} elements: {e:e}");
            }
        }
    }
    println!("EB cantilever, 32 elements: errors [{}]", es(&last));
}

#[test]
fn euler_bernoulli_simply_supported() {
    // f_n = (n pi)^2 / (2 pi L^2) sqrt(EI / rho A)
    let (len, d) = (3.0, 0.05);
    let exact: Vec<f64> = (1..=3)
        .map(|k| (k as f64 * PI).powi(2) / (2.0 * PI * len * len) * eb_factor(d))
        .collect();
    let mut last = [f64::INFINITY; 3];
    for n in [4, 8, 16, 32] {
        let mut m = beam(len, d, n, ShearModel::EulerBernoulli, false, &[]);
        only(&mut m, &[1, 5]);
        m.fix(0, DofMask::LATERAL).unwrap();
        m.fix(n, DofMask::LATERAL).unwrap();
        let f = freqs(&m, 3);
        for k in 0..3 {
            let e = rel(f[k], exact[k]);
            assert!(e < last[k] / 8.0 || e < 1e-9, "mode {k} n={n}: {e:e}");
            last[k] = e;
            if n >= 16 {
                assert!(e < 1e-3, "mode {k} at {n} elements: {e:e}");
            }
        }
    }
    println!("EB simply supported, 32 elements: errors [{}]", es(&last));
}

#[test]
fn euler_bernoulli_two_span_continuous() {
    // Pinned at 0, L1, L1 + L2. Each span pinned at its far end has rotational dynamic
    // stiffness 2 EI b / (coth bL - cot bL) at the middle support; moment equilibrium
    // there gives (coth bL1 - cot bL1) + (coth bL2 - cot bL2) = 0, multiplied by
    // sin bL1 sin bL2 to remove the poles:
    // F(b) = (coth bL1 sin bL1 - cos bL1) sin bL2 + (coth bL2 sin bL2 - cos bL2) sin bL1.
    let (l1, l2, d) = (4.0, 6.0, 0.1);
    let f = move |b: f64| {
        let t = |l: f64| (b * l).sin() / (b * l).tanh() - (b * l).cos();
        t(l1) * (b * l2).sin() + t(l2) * (b * l1).sin()
    };
    let betas = roots(&f, 4, 1e-4);
    let exact: Vec<f64> = betas
        .iter()
        .map(|b| b * b / (2.0 * PI) * eb_factor(d))
        .collect();
    let mut last = [f64::INFINITY; 4];
    for el in [1.0, 0.5, 0.25] {
        let n = ((l1 + l2) / el).round() as usize;
        let mut m = beam(
            l1 + l2,
            d,
            n,
            ShearModel::EulerBernoulli,
            false,
            &[("mid", l1)],
        );
        only(&mut m, &[1, 5]);
        for node in [0usize, n] {
            m.fix(node, DofMask::LATERAL).unwrap();
        }
        m.fix("mid", DofMask::LATERAL).unwrap();
        let fr = freqs(&m, 4);
        for k in 0..4 {
            let e = rel(fr[k], exact[k]);
            assert!(e < last[k] / 8.0 || e < 1e-9, "mode {k} h={el}: {e:e}");
            last[k] = e;
        }
    }
    assert!(last.iter().all(|&e| e < 1e-3), "{last:?}");
    println!(
        "two-span beam (4 m + 6 m), 0.25 m elements: f = {exact:.4?} Hz, errors [{}]",
        es(&last)
    );
}

#[test]
fn timoshenko_thick_simply_supported() {
    // Timoshenko (1921) simply supported: w = W sin(a x), psi = Psi cos(a x), a = n pi / L:
    // (rho^2 I A) w^4 - (rho I kGA a^2 + rho A E I a^2 + rho A kGA) w^2 + E I kGA a^4 = 0,
    // lower root = bending branch (rotary inertia and shear included).
    let (len, d) = (2.5, 0.5); // L / d = 5: shear matters
    let mat = Material::steel();
    let sec = fe::Section::solid_circle(d).unwrap();
    let (k, _) = sec.shear_coefficients(&mat).unwrap();
    let (rho, e, g, a, i) = (mat.density(), mat.e(), mat.g(), sec.area(), sec.iz());
    let kga = k * g * a;
    let exact: Vec<f64> = (1..=3)
        .map(|n| {
            let al = n as f64 * PI / len;
            let qa = rho * rho * i * a;
            let qb = -(rho * i * kga * al * al + rho * a * e * i * al * al + rho * a * kga);
            let qc = e * i * kga * al.powi(4);
            let w2 = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
            w2.sqrt() / (2.0 * PI)
        })
        .collect();
    let eb: Vec<f64> = (1..=3)
        .map(|n| (n as f64 * PI).powi(2) / (2.0 * PI * len * len) * eb_factor(d))
        .collect();
    assert!(
        eb[0] / exact[0] - 1.0 > 0.02,
        "the test beam must be thick enough for shear to matter"
    );
    let mut last = [f64::INFINITY; 3];
    for n in [5, 10, 20, 40] {
        let mut m = beam(len, d, n, ShearModel::Timoshenko, true, &[]);
        only(&mut m, &[1, 5]);
        m.fix(0, DofMask::LATERAL).unwrap();
        m.fix(n, DofMask::LATERAL).unwrap();
        let f = freqs(&m, 3);
        for k in 0..3 {
            let err = rel(f[k], exact[k]);
            assert!(err < last[k] / 3.0 || err < 1e-9, "mode {k} n={n}: {err:e}");
            last[k] = err;
        }
    }
    assert!(last.iter().all(|&e| e < 1e-3), "{last:?}");
    println!(
        "Timoshenko SS L/d = 5, 40 elements: f = {exact:.3?} Hz (EB would give {eb:.3?}), errors [{}]",
        es(&last)
    );
}
