//! Transfer-matrix method against closed forms: rods, shafts, Euler-Bernoulli and
//! Timoshenko beams, intermediate supports, geared branches (including a double root),
//! damped forced response and statics.

use driveline::analyses::tmm::{
    BeamField, Boundary, Branch, C64, Chain, Field, FreeVibrationOptions, Motion, Point,
    ResponseOptions, Spring, determinant, forced_response, free_vibration, mode_shape,
};
use std::f64::consts::PI;

const E: f64 = 210e9;
const G: f64 = 80.8e9;
const RHO: f64 = 7850.0;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

fn solid(d: f64) -> (f64, f64, f64) {
    // area, second moment, polar moment
    let a = PI * d * d / 4.0;
    let i = PI * d.powi(4) / 64.0;
    (a, i, 2.0 * i)
}

fn rod(l: f64, d: f64) -> Field {
    let (a, _, _) = solid(d);
    Field::Rod {
        length: l,
        ea: E * a,
        mass_per_length: RHO * a,
    }
}

fn eb(l: f64, d: f64) -> Field {
    let (a, i, _) = solid(d);
    Field::Beam(BeamField {
        length: l,
        ei: E * i,
        mass_per_length: RHO * a,
        shear_stiffness: None,
        rotary_inertia_per_length: 0.0,
        load_per_length: 0.0,
    })
}

fn freqs(chain: &Chain, fmax: f64) -> Vec<f64> {
    let fv = free_vibration(chain, &FreeVibrationOptions::up_to(fmax)).unwrap();
    let c = fv.check.unwrap();
    assert!(c.passed, "FE check failed: {c:?}");
    fv.frequencies_hz()
}

// Tolerance of the exact (closed-form) cases: bisection to 1e-13 relative; the field
// matrices are exact, so only round-off remains: 1e-10.
const EXACT: f64 = 1e-10;

#[test]
fn rod_fixed_free_and_free_free() {
    let (l, d) = (2.0, 0.05);
    let c = (E / RHO).sqrt();
    let ff = Chain::new(Motion::Axial, Boundary::Fixed)
        .field(rod(l, d))
        .end(Boundary::Free);
    let f = freqs(&ff, 6.0 * c / (4.0 * l) * 2.0);
    let mut worst: f64 = 0.0;
    for (n, fi) in f.iter().enumerate().take(5) {
        let exact = (2 * n + 1) as f64 * c / (4.0 * l);
        worst = worst.max(rel(*fi, exact));
    }
    eprintln!("rod fixed-free: worst rel error {worst:.2e}");
    assert!(worst < EXACT);
    // free-free: one rigid mode, then n c / 2L
    let free = Chain::new(Motion::Axial, Boundary::Free)
        .field(rod(l / 2.0, d))
        .field(rod(l / 2.0, d))
        .end(Boundary::Free);
    let fv = free_vibration(&free, &FreeVibrationOptions::up_to(3.5 * c / (2.0 * l))).unwrap();
    assert_eq!(fv.modes[0].frequency_hz, 0.0);
    assert_eq!(fv.modes[0].multiplicity, 1, "one rigid axial mode");
    let f = fv.frequencies_hz();
    assert_eq!(f.len(), 3);
    for (n, fi) in f.iter().enumerate() {
        let e = (n + 1) as f64 * c / (2.0 * l);
        assert!(rel(*fi, e) < EXACT, "mode {n}: {fi} vs {e}");
    }
}

#[test]
fn shaft_with_end_disk_transcendental() {
    // fixed shaft, disk J_d at the free end: (beta L) tan(beta L) = J_shaft / J_d
    let (l, d, jd) = (1.5, 0.04, 0.02);
    let (_, _, ip) = solid(d);
    let js = RHO * ip * l;
    let chain = Chain::new(Motion::Torsional, Boundary::Fixed)
        .field(Field::Shaft {
            length: l,
            gj: G * ip,
            inertia_per_length: RHO * ip,
        })
        .point(Point::Inertia(jd))
        .end(Boundary::Free);
    let c = (G / RHO).sqrt();
    let f = freqs(&chain, 4000.0);
    // independent roots of x tan x = js/jd in (n pi, n pi + pi/2)
    let g = |x: f64| x * x.tan() - js / jd;
    for (n, fi) in f.iter().enumerate().take(4) {
        let (mut a, mut b) = (n as f64 * PI + 1e-12, n as f64 * PI + PI / 2.0 - 1e-12);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if g(m) > 0.0 { b = m } else { a = m }
        }
        let exact = 0.5 * (a + b) * c / l / (2.0 * PI);
        eprintln!("shaft+disk mode {n}: {fi:.9} Hz vs {exact:.9} Hz");
        assert!(rel(*fi, exact) < EXACT);
    }
}

#[test]
fn euler_bernoulli_classical_boundaries() {
    let (l, d) = (1.2, 0.03);
    let (a, i, _) = solid(d);
    let scale = (E * i / (RHO * a)).sqrt() / (2.0 * PI * l * l);
    let cases: [(&str, Boundary, Boundary, [f64; 4], usize); 4] = [
        (
            "cantilever",
            Boundary::Clamped,
            Boundary::Free,
            [
                1.875104068711961,
                4.694091132974175,
                7.854757438237613,
                10.995540734875467,
            ],
            0,
        ),
        (
            "pinned-pinned",
            Boundary::Pinned,
            Boundary::Pinned,
            [PI, 2.0 * PI, 3.0 * PI, 4.0 * PI],
            0,
        ),
        (
            "free-free",
            Boundary::Free,
            Boundary::Free,
            [
                4.730040744862704,
                7.853204624095838,
                10.995607838001671,
                14.137165491257464,
            ],
            2,
        ),
        (
            "clamped-pinned",
            Boundary::Clamped,
            Boundary::Pinned,
            [
                3.926602312047919,
                7.068582745628732,
                10.210176122813031,
                13.351768777756622,
            ],
            0,
        ),
    ];
    for (name, s, e, bl, rigid) in cases {
        let chain = Chain::new(Motion::Bending, s)
            .field(eb(0.4 * l, d))
            .field(eb(0.6 * l, d))
            .end(e);
        let fv = free_vibration(
            &chain,
            &FreeVibrationOptions::up_to(bl[3] * bl[3] * scale * 1.1),
        )
        .unwrap();
        assert_eq!(fv.check.unwrap().rigid_modes, rigid, "{name}: rigid modes");
        let f = fv.frequencies_hz();
        assert_eq!(f.len(), 4, "{name}: {f:?}");
        let worst = f
            .iter()
            .zip(bl)
            .map(|(fi, b)| rel(*fi, b * b * scale))
            .fold(0.0, f64::max);
        eprintln!("{name}: worst rel error {worst:.2e}");
        assert!(worst < EXACT, "{name}");
    }
}

#[test]
fn timoshenko_simply_supported_exact() {
    // thick beam L/d = 4: SS modes solve
    // (rho A w^2 - kGA k^2)(rho I w^2 - EI k^2 - kGA) + (kGA k)^2 = 0, k = n pi / L
    let (l, d) = (0.4, 0.1);
    let (a, i, _) = solid(d);
    let nu = E / (2.0 * G) - 1.0;
    let kap = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
    let kga = kap * G * a;
    let f = Field::Beam(BeamField {
        length: l,
        ei: E * i,
        mass_per_length: RHO * a,
        shear_stiffness: Some(kga),
        rotary_inertia_per_length: RHO * i,
        load_per_length: 0.0,
    });
    let chain = Chain::new(Motion::Bending, Boundary::Pinned)
        .field(f)
        .end(Boundary::Pinned);
    let got = freqs(&chain, 9000.0);
    let mut checked = 0;
    for n in 1..=4 {
        let k = n as f64 * PI / l;
        // quadratic a x^2 + b x + c = 0 in x = w^2
        let (p, q) = (RHO * a, RHO * i);
        let qa = p * q;
        let qb = -(p * (E * i * k * k + kga) + q * kga * k * k);
        let qc = kga * k * k * (E * i * k * k + kga) - (kga * k).powi(2);
        let x = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        let exact = x.sqrt() / (2.0 * PI);
        if exact < 9000.0 {
            let r = rel(got[n - 1], exact);
            eprintln!(
                "Timoshenko SS mode {n}: {:.6} vs {exact:.6} Hz, rel {r:.2e}",
                got[n - 1]
            );
            // expm of the 4x4 system: round-off of the Pade approximant only
            assert!(r < 1e-9);
            checked += 1;
        }
    }
    assert!(checked >= 2);
    // Euler-Bernoulli would be far off for L/d = 4: the test can tell the two apart
    let eb1 = PI * PI / (2.0 * PI * l * l) * (E * i / (RHO * a)).sqrt();
    assert!(got[0] < 0.95 * eb1, "{} vs EB {eb1}", got[0]);
}

#[test]
fn two_span_continuous_beam_intermediate_support() {
    // pinned - span - support - span - pinned, equal spans: antisymmetric modes are the
    // pinned-pinned span modes, symmetric ones the clamped-pinned span modes
    let (l, d) = (1.0, 0.03);
    let (a, i, _) = solid(d);
    let scale = (E * i / (RHO * a)).sqrt() / (2.0 * PI * l * l);
    let chain = Chain::new(Motion::Bending, Boundary::Pinned)
        .field(eb(l, d))
        .point(Point::Support { offset: 0.0 })
        .field(eb(l, d))
        .end(Boundary::Pinned);
    let got = freqs(&chain, 14.5f64.powi(2) * scale);
    let mut exact: Vec<f64> = [PI, 2.0 * PI, 3.0 * PI, 4.0 * PI]
        .iter()
        .chain(
            [
                3.926602312047919,
                7.068582745628732,
                10.210176122813031,
                13.351768777756622,
            ]
            .iter(),
        )
        .map(|b| b * b * scale)
        .collect();
    exact.sort_by(f64::total_cmp);
    assert_eq!(got.len(), exact.len(), "{got:?}");
    let worst = got
        .iter()
        .zip(&exact)
        .map(|(g, e)| rel(*g, *e))
        .fold(0.0, f64::max);
    eprintln!("two-span beam: worst rel error {worst:.2e}");
    for (g, e) in got.iter().zip(&exact) {
        assert!(rel(*g, *e) < EXACT, "{g} vs {e}");
    }
}

#[test]
fn long_multi_span_beam_stays_accurate() {
    // 12 equal spans of 10 m: the cosh growth over 120 m (e^40 at the top frequency)
    // would swamp a plain transfer-matrix product; the band of the first span mode
    // must hold exactly 12 roots between the pinned-pinned and clamped-clamped span
    // frequencies (band edges of the periodic beam)
    let (l, d) = (10.0, 0.6);
    let (a, i, _) = solid(d);
    let scale = (E * i / (RHO * a)).sqrt() / (2.0 * PI * l * l);
    let mut chain = Chain::new(Motion::Bending, Boundary::Pinned);
    for s in 0..12 {
        if s > 0 {
            chain = chain.point(Point::Support { offset: 0.0 });
        }
        chain = chain.field(eb(l, d));
    }
    let chain = chain.end(Boundary::Pinned);
    let lo = PI * PI * scale;
    let hi = 4.730040744862704f64.powi(2) * scale;
    let got = freqs(&chain, hi * 1.02);
    let band: Vec<f64> = got
        .iter()
        .copied()
        .filter(|f| *f <= hi * 1.0000001)
        .collect();
    assert_eq!(band.len(), 12, "{got:?}");
    eprintln!(
        "12-span beam: 12 roots in the first band, lowest rel error {:.2e}",
        rel(band[0], lo)
    );
    assert!(rel(band[0], lo) < EXACT, "lowest = pinned-pinned span mode");
    assert!(band[11] < hi && band[11] > 0.95 * hi);
}

#[test]
fn geared_branch_three_inertias() {
    // J1 -k1- Jg1 ~gear r~ Jg2 -k2- J3, massless shafts: referred to shaft 1,
    // M = diag(J1, Jg1 + r^2 Jg2, J3), K from k1 (phi_g - phi_1) and k2 (phi_3 - r phi_g)
    let (j1, jg1, jg2, j3, k1, k2, r) = (2.0, 0.3, 0.1, 1.5, 4e4, 9e3, -2.5);
    let chain = Chain::new(Motion::Torsional, Boundary::Free)
        .point(Point::Inertia(j1))
        .point(Point::Series(Spring::new(k1)))
        .point(Point::Inertia(jg1))
        .branch(
            Branch::new(r)
                .point(Point::Inertia(jg2))
                .point(Point::Series(Spring::new(k2)))
                .point(Point::Inertia(j3))
                .end(Boundary::Free),
        )
        .end(Boundary::Free);
    let m = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(j1, jg1 + r * r * jg2, j3));
    let k = nalgebra::Matrix3::new(
        k1,
        -k1,
        0.0,
        -k1,
        k1 + r * r * k2,
        -r * k2,
        0.0,
        -r * k2,
        k2,
    );
    let mi = m.map(|v| if v > 0.0 { 1.0 / v.sqrt() } else { 0.0 });
    let a = mi * k * mi;
    let mut ev: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
    ev.sort_by(f64::total_cmp);
    let exact: Vec<f64> = ev[1..].iter().map(|l| l.sqrt() / (2.0 * PI)).collect();
    let fv = free_vibration(&chain, &FreeVibrationOptions::up_to(exact[1] * 1.5)).unwrap();
    assert_eq!(fv.check.unwrap().rigid_modes, 1);
    let got = fv.frequencies_hz();
    assert_eq!(got.len(), 2);
    for (g, e) in got.iter().zip(&exact) {
        eprintln!("geared: {g:.9} vs {e:.9}");
        // closed form through a 3x3 symmetric eigensolver: 1e-12 relative
        assert!(rel(*g, *e) < 1e-9);
    }
}

#[test]
fn three_identical_branches_double_root_is_found() {
    // hub Jh with three identical geared branches (k, J): opposition modes at k/J with
    // multiplicity 2 (the hub stands still), the collective mode at k (1/J + 3 r^2/Jh)
    let (jh, j, k, r) = (0.5, 0.2, 1e4, 1.5);
    let mut chain = Chain::new(Motion::Torsional, Boundary::Free).point(Point::Inertia(jh));
    for _ in 0..3 {
        chain = chain.branch(
            Branch::new(r)
                .point(Point::Series(Spring::new(k)))
                .point(Point::Inertia(j))
                .end(Boundary::Free),
        );
    }
    let chain = chain.end(Boundary::Free);
    let f_opp = (k / j).sqrt() / (2.0 * PI);
    let f_col = (k * (1.0 / j + 3.0 * r * r / jh)).sqrt() / (2.0 * PI);
    let fv = free_vibration(&chain, &FreeVibrationOptions::up_to(f_col * 1.3)).unwrap();
    let c = fv.check.unwrap();
    eprintln!(
        "{:?} {c:?}",
        fv.modes
            .iter()
            .map(|m| (m.frequency_hz, m.multiplicity))
            .collect::<Vec<_>>()
    );
    assert!(c.passed);
    let got = fv.frequencies_hz();
    assert_eq!(got.len(), 3, "{got:?}");
    eprintln!(
        "three branches: double root rel {:.2e} / {:.2e}, collective {:.2e}",
        rel(got[0], f_opp),
        rel(got[1], f_opp),
        rel(got[2], f_col)
    );
    // the touching root is refined by golden section on a scale-free indicator:
    // 1e-7 relative (the indicator is quadratic in the frequency error)
    assert!(rel(got[0], f_opp) < 1e-6 && rel(got[1], f_opp) < 1e-6);
    assert!(rel(got[2], f_col) < EXACT);
}

#[test]
fn two_disks_on_a_series_spring() {
    let (j1, j2, k) = (0.7, 1.9, 2.5e5);
    let chain = Chain::new(Motion::Torsional, Boundary::Free)
        .point(Point::Inertia(j1))
        .point(Point::Series(Spring::new(k)))
        .point(Point::Inertia(j2))
        .end(Boundary::Free);
    let exact = (k * (1.0 / j1 + 1.0 / j2)).sqrt() / (2.0 * PI);
    let got = freqs(&chain, 2.0 * exact);
    assert_eq!(got.len(), 1);
    eprintln!("two disks: rel {:.2e}", rel(got[0], exact));
    assert!(rel(got[0], exact) < EXACT);
}

#[test]
fn damped_single_degree_of_freedom_response() {
    // u = F / (k - m w^2 + i w c)
    let (k, c, m, f0) = (1e6, 300.0, 2.0, 10.0);
    let chain = Chain::new(Motion::Axial, Boundary::Fixed)
        .point(Point::Series(Spring::damped(k, c)))
        .point(Point::Mass(m))
        .point(Point::Force(C64::new(f0, 0.0)))
        .station("tip")
        .end(Boundary::Free);
    for f in [0.0, 50.0, 112.5, 300.0] {
        let w = 2.0 * PI * f;
        let exact = C64::new(f0, 0.0) / C64::new(k - m * w * w, w * c);
        let r = forced_response(&chain, f, &ResponseOptions::default()).unwrap();
        let u = r.at("tip").unwrap()[0];
        let e = (u - exact).norm() / exact.norm();
        eprintln!("SDOF {f} Hz: {u} vs {exact}, rel {e:.2e}");
        assert!(e < 1e-12);
    }
}

#[test]
fn rod_tip_force_response() {
    // fixed rod, harmonic tip force: u(L) = F tan(bL) / (EA b)
    let (l, d, f0) = (1.0, 0.02, 100.0);
    let (a, _, _) = solid(d);
    let chain = Chain::new(Motion::Axial, Boundary::Fixed)
        .field(rod(l, d))
        .point(Point::Force(C64::new(f0, 0.0)))
        .station("tip")
        .end(Boundary::Free);
    for f in [10.0, 900.0, 1800.0] {
        let b = 2.0 * PI * f * (RHO / E).sqrt();
        let exact = f0 * (b * l).tan() / (E * a * b);
        let u = forced_response(&chain, f, &ResponseOptions::default())
            .unwrap()
            .at("tip")
            .unwrap()[0];
        eprintln!("rod tip {f} Hz: rel {:.2e}", rel(u.re, exact));
        assert!(
            rel(u.re, exact) < 1e-12 && u.im.abs() < 1e-20,
            "{u} vs {exact}"
        );
    }
}

#[test]
fn statics_hinge_spring_and_distributed_load() {
    let (l, d) = (2.0, 0.05);
    let (_, i, _) = solid(d);
    let ei = E * i;
    // cantilever, hinge spring K at s, tip load P: w_tip = P L^3/(3EI) + P (L - s)^2 / K
    let (s, kh, p) = (0.7, 4e4, 150.0);
    let chain = Chain::new(Motion::Bending, Boundary::Clamped)
        .field(eb(s, d))
        .point(Point::Hinge(Some(Spring::new(kh))))
        .field(eb(l - s, d))
        .point(Point::Force(C64::new(p, 0.0)))
        .station("tip")
        .end(Boundary::Free);
    let w = forced_response(&chain, 0.0, &ResponseOptions::default())
        .unwrap()
        .at("tip")
        .unwrap()[0]
        .re;
    let exact = p * l.powi(3) / (3.0 * ei) + p * (l - s).powi(2) / kh;
    eprintln!("hinge-spring cantilever tip: rel {:.2e}", rel(w, exact));
    assert!(rel(w, exact) < 1e-12, "{w} vs {exact}");
    // simply supported, uniform load q: midspan 5 q L^4 / (384 EI), reactions -qL/2
    let q = -800.0;
    let half = eb(l / 2.0, d).with_load(q);
    let chain = Chain::new(Motion::Bending, Boundary::Pinned)
        .field(half)
        .station("mid")
        .field(half)
        .end(Boundary::Pinned);
    let r = forced_response(&chain, 0.0, &ResponseOptions::default()).unwrap();
    let wm = r.at("mid").unwrap()[0].re;
    eprintln!(
        "SS uniform load midspan: rel {:.2e}",
        rel(wm, 5.0 * q * l.powi(4) / (384.0 * ei))
    );
    assert!(rel(wm, 5.0 * q * l.powi(4) / (384.0 * ei)) < 1e-12);
    let m_mid = r.at("mid").unwrap()[2].re;
    // M' = V, V' = q, M(0) = M(L) = 0: M(L/2) = -q L^2 / 8
    assert!(rel(m_mid, -q * l * l / 8.0) < 1e-12);
    let reac = r.reactions();
    assert!(
        reac.is_empty(),
        "end supports are boundaries, not support items"
    );
}

#[test]
fn cantilever_mode_shape() {
    // first mode: (cosh bx - cos bx) - s (sinh bx - sin bx), s = (cosh bL + cos bL)/(sinh bL + sin bL)
    let (l, d) = (1.0, 0.02);
    let chain = Chain::new(Motion::Bending, Boundary::Clamped)
        .field(eb(l, d))
        .end(Boundary::Free);
    let f1 = freqs(&chain, 60.0)[0];
    let r = mode_shape(
        &chain,
        f1,
        &ResponseOptions {
            sample_spacing: Some(0.05),
        },
    )
    .unwrap();
    let b = 1.875104068711961 / l;
    let sg = ((b * l).cosh() + (b * l).cos()) / ((b * l).sinh() + (b * l).sin());
    let phi = |x: f64| ((b * x).cosh() - (b * x).cos()) - sg * ((b * x).sinh() - (b * x).sin());
    let tip = phi(l);
    let mut worst: f64 = 0.0;
    for s in &r.stations {
        worst = worst.max((s.re[0] - phi(s.x) / tip).abs());
        assert!(s.im[0].abs() < 1e-9);
    }
    eprintln!("cantilever mode shape: worst abs error {worst:.2e}");
    // the frequency is exact to 1e-13, the shape error is of that order times the
    // shape's sensitivity: 1e-8
    assert!(worst < 1e-8);
}

#[test]
fn determinant_changes_sign_at_roots_and_errors_are_typed() {
    let chain = Chain::new(Motion::Bending, Boundary::Clamped)
        .field(eb(1.0, 0.02))
        .end(Boundary::Free);
    let f1 = freqs(&chain, 60.0)[0];
    let a = determinant(&chain, f1 * 0.999).unwrap().re;
    let b = determinant(&chain, f1 * 1.001).unwrap().re;
    assert!(a * b < 0.0);
    // a torsional field in a bending chain, a bad boundary, a bad band
    let bad = Chain::new(Motion::Bending, Boundary::Clamped)
        .field(Field::Shaft {
            length: 1.0,
            gj: 1.0,
            inertia_per_length: 1.0,
        })
        .end(Boundary::Free);
    assert!(free_vibration(&bad, &FreeVibrationOptions::up_to(10.0)).is_err());
    let bad = Chain::new(Motion::Torsional, Boundary::Clamped);
    assert!(determinant(&bad, 1.0).is_err());
    assert!(free_vibration(&chain, &FreeVibrationOptions::up_to(-1.0)).is_err());
    let neg = Chain::new(Motion::Axial, Boundary::Fixed).field(Field::Rod {
        length: -1.0,
        ea: 1.0,
        mass_per_length: 1.0,
    });
    assert!(forced_response(&neg, 1.0, &ResponseOptions::default()).is_err());
}

#[test]
fn separation_splits_the_chain_into_two_cantilevers() {
    // clamped - 0.8 m - tip load - separation - 1.1 m - clamped: two independent
    // cantilevers (the second clamped at its far end); statics: tip deflection P L^3/3EI,
    // slope P L^2 / 2EI; free vibration: the union of both cantilevers' frequencies
    let (l1, l2, d, p) = (0.8, 1.1, 0.03, -250.0);
    let (a, i, _) = solid(d);
    let ei = E * i;
    let chain = Chain::new(Motion::Bending, Boundary::Clamped)
        .field(eb(l1, d))
        .point(Point::Force(C64::new(p, 0.0)))
        .station("tip")
        .point(Point::Separation)
        .field(eb(l2, d))
        .end(Boundary::Clamped);
    let r = forced_response(&chain, 0.0, &ResponseOptions::default()).unwrap();
    let tip = r.at("tip").unwrap();
    assert!(rel(tip[0].re, p * l1.powi(3) / (3.0 * ei)) < 1e-12);
    assert!(rel(tip[1].re, p * l1 * l1 / (2.0 * ei)) < 1e-12);
    let scale = |l: f64| (E * i / (RHO * a)).sqrt() / (2.0 * PI * l * l);
    let bl = [1.875104068711961, 4.694091132974175, 7.854757438237613];
    let mut exact: Vec<f64> = bl
        .iter()
        .flat_map(|b| [b * b * scale(l1), b * b * scale(l2)])
        .collect();
    exact.sort_by(f64::total_cmp);
    let got = freqs(&chain, exact[3] * 1.01);
    assert_eq!(got.len(), 4, "{got:?}");
    for (g, e) in got.iter().zip(&exact) {
        assert!(rel(*g, *e) < EXACT, "{g} vs {e}");
    }
    // equal lengths: every frequency is double (two identical, decoupled cantilevers)
    let twin = Chain::new(Motion::Bending, Boundary::Clamped)
        .field(eb(l1, d))
        .point(Point::Separation)
        .field(eb(l1, d))
        .end(Boundary::Clamped);
    let fv = free_vibration(
        &twin,
        &FreeVibrationOptions::up_to(bl[1].powi(2) * scale(l1) * 1.05),
    )
    .unwrap();
    let c = fv.check.unwrap();
    eprintln!(
        "twin cantilevers: {:?}, {c:?}",
        fv.modes
            .iter()
            .map(|m| (m.frequency_hz, m.multiplicity))
            .collect::<Vec<_>>()
    );
    let f = fv.frequencies_hz();
    assert_eq!(f.len(), 4, "{f:?}");
    eprintln!(
        "separation: tip rel {:.1e}; twin double roots rel {:.2e}",
        rel(tip[0].re, p * l1.powi(3) / (3.0 * ei)),
        rel(f[0], bl[0] * bl[0] * scale(l1)).max(rel(f[2], bl[1] * bl[1] * scale(l1)))
    );
    for (k, b) in [bl[0], bl[0], bl[1], bl[1]].iter().enumerate() {
        // a double root found as a touching zero (golden section): 1e-6
        assert!(
            rel(f[k], b * b * scale(l1)) < 1e-6,
            "{} vs {}",
            f[k],
            b * b * scale(l1)
        );
    }
}
