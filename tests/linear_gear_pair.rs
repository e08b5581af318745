//! The gear pair of `reference_models::GearPair`: linearised modes at rest against matrices
//! assembled by hand, and the frequency response about the spinning, loaded steady state
//! against time integration.
//!
//! Hand assembly at rest (nothing loaded, so no geometric stiffness): each bearing bushing
//! (translational k = diag(1e8, 1e9, 1e9), c = 1e5) at lever r from the body's centre adds
//! `T^T k T` with `T = [I, -r^]` (the journal moves `dx + dtheta x r`); the spur mesh adds
//! `k_m g g^T` with the line-of-action deflection (numerics-notes section 3)
//! `delta = r_b1 theta_1 + r_b2 theta_2 + n . (u_1 - u_2)`, `n = (0, sin a, cos a)` for the
//! centres on the y axis and the drive flank, i.e. `g = (n, r_b1 x; -n, r_b2 x)`. The mass
//! is `diag(m, m, m, J)` per body. Strain-energy fractions of a mode `phi` follow as
//! `phi^T K_e phi / phi^T K phi`.

use driveline::model::Params;
use driveline::prelude::*;
use driveline::reference::GearPair;
use driveline::solvers::frequency_response::{FrfOptions, HarmonicLoad, Response};
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalMethod, ModalOptions, ModeKind};
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{Complex, DMatrix, DVector, Matrix3, Vector3};
use std::cell::RefCell;
use std::f64::consts::PI;

struct Hand {
    m: DMatrix<f64>,
    k: DMatrix<f64>,
    c: DMatrix<f64>,
    /// (name, stiffness block in the 12 DOFs)
    parts: Vec<(String, DMatrix<f64>)>,
}

fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

fn hand_assembled(gp: &GearPair) -> Hand {
    let mut m = DMatrix::<f64>::zeros(12, 12);
    for (o, mass, j) in [(0, 50.0, [1.0, 0.6, 0.6]), (6, 400.0, [32.0, 18.0, 18.0])] {
        for i in 0..3 {
            m[(o + i, o + i)] = mass;
            m[(o + 3 + i, o + 3 + i)] = j[i];
        }
    }
    let mut k = DMatrix::<f64>::zeros(12, 12);
    let mut c = DMatrix::<f64>::zeros(12, 12);
    let mut parts = Vec::new();
    let kb = Matrix3::from_diagonal(&Vector3::new(1e8, 1e9, 1e9));
    let cb = Matrix3::identity() * 1e5;
    for (body, o) in [("pinion", 0), ("gear", 6)] {
        for (side, x) in [("fore", 0.3), ("aft", -0.3)] {
            let r = Vector3::new(x, 0.0, 0.0);
            let mut t = DMatrix::<f64>::zeros(3, 12);
            let rx = -skew(&r);
            for i in 0..3 {
                t[(i, o + i)] = 1.0;
                for jj in 0..3 {
                    t[(i, o + 3 + jj)] = rx[(i, jj)];
                }
            }
            let kd = DMatrix::from_fn(3, 3, |i, j| kb[(i, j)]);
            let cd = DMatrix::from_fn(3, 3, |i, j| cb[(i, j)]);
            let ke = t.transpose() * kd * &t;
            c += t.transpose() * cd * &t;
            k += &ke;
            parts.push((format!("{body}_{side}_bearing"), ke));
        }
    }
    let a = GearPair::pressure_angle();
    let (rb1, rb2) = (0.1 * a.cos(), 0.4 * a.cos());
    let n = Vector3::new(0.0, a.sin(), a.cos());
    let mut g = DVector::<f64>::zeros(12);
    for i in 0..3 {
        g[i] = n[i];
        g[6 + i] = -n[i];
    }
    g[3] = rb1;
    g[9] = rb2;
    let km = &g * g.transpose() * gp.k_mesh;
    c += &g * g.transpose() * gp.c_mesh;
    k += &km;
    parts.push(("mesh".into(), km));
    Hand { m, k, c, parts }
}

/// Undamped modes of the hand-written pencil: (w^2, M-normalised shapes), ascending.
fn hand_modes(h: &Hand) -> (Vec<f64>, DMatrix<f64>) {
    let l = h.m.clone().cholesky().unwrap();
    let linv = l.l().try_inverse().unwrap();
    let a = &linv * &h.k * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let e = a.symmetric_eigen();
    let mut idx: Vec<usize> = (0..12).collect();
    idx.sort_by(|&i, &j| e.eigenvalues[i].total_cmp(&e.eigenvalues[j]));
    let shapes = linv.transpose() * &e.eigenvectors;
    let lam = idx.iter().map(|&i| e.eigenvalues[i]).collect();
    let x = DMatrix::from_fn(12, 12, |r, c| shapes[(r, idx[c])]);
    (lam, x)
}

#[test]
fn modes_at_rest_match_hand_assembled_matrices() {
    let gp = GearPair::benchmark();
    let model = gp.builder().compile().unwrap();
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &State::initial(&model))
        .unwrap();
    // the assembled matrices themselves
    let h = hand_assembled(&gp);
    let (mut em, mut ek, mut ec) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..12 {
        for j in 0..12 {
            em = em.max((lin.mass()[(i, j)] - h.m[(i, j)]).abs());
            ek = ek.max((lin.stiffness()[(i, j)] - h.k[(i, j)]).abs());
            ec = ec.max((lin.damping()[(i, j)] - h.c[(i, j)]).abs());
        }
    }
    eprintln!("max |M - M_hand| {em:.2e}, |K - K_hand| {ek:.2e}, |C - C_hand| {ec:.2e}");
    // Tolerance 1e-6 absolute on entries of size 1e9 (K) and 1e5 (C): dual-number
    // Jacobians are exact; what is left is round-off of the rotation products.
    assert!(em < 1e-12 && ek < 1e-6 && ec < 1e-9);

    let set = ModalOptions {
        method: ModalMethod::Undamped,
        ..Default::default()
    }
    .modes(&lin)
    .unwrap();
    let (lam, x) = hand_modes(&h);
    assert_eq!(set.modes.len(), 12);
    assert_eq!(set.rigid_count(), 1);
    assert_eq!(set.modes[0].kind, ModeKind::Rigid);
    let (mut e_f, mut e_s) = (0.0f64, 0.0f64);
    for (i, md) in set.modes.iter().enumerate().skip(1) {
        let f = lam[i].sqrt() / (2.0 * PI);
        let e = (md.natural_frequency_hz - f).abs() / f;
        e_f = e_f.max(e);
        // strain-energy fractions of the hand mode
        let phi = x.column(i);
        let total = (phi.transpose() * &h.k * phi)[0];
        let mut line = format!("{:9.3} Hz ({e:.1e}):", md.natural_frequency_hz);
        for (name, ke) in &h.parts {
            let frac = (phi.transpose() * ke * phi)[0] / total;
            let mine = md.strain_fraction(name);
            e_s = e_s.max((frac - mine).abs());
            if frac > 0.01 {
                line += &format!(" {name} {frac:.4} (mine {mine:.4})");
            }
        }
        eprintln!("{line}");
    }
    eprintln!("worst frequency error {e_f:.2e}, worst strain-fraction difference {e_s:.2e}");
    // Tolerance 1e-10 on frequencies (two dense symmetric solves of the same pencil) and
    // 1e-8 on energy fractions: exact for a single mode; the two degenerate tilt pairs
    // (pinion and gear ry/rz, equal frequencies) may come out in any basis, but their
    // bearings share the energy equally in every combination.
    assert!(e_f < 1e-10);
    assert!(e_s < 1e-8);
    // modes by body: the gear's axial mode (112.5 Hz) is the only one with all its kinetic
    // energy in the gear and none in the pinion
    let gear_only = set.modes_of_body("gear", 0.999);
    assert!(!gear_only.is_empty());
    assert!(
        gear_only
            .iter()
            .all(|md| md.kinetic_fraction("pinion") < 1e-3)
    );
    assert!(
        gear_only.iter().any(
            |md| (md.natural_frequency_hz - (2e8f64 / 400.0).sqrt() / (2.0 * PI)).abs() < 1e-9
        )
    );
    // the rigid mode turns both gears at the ratio: r_b1 theta_1 + r_b2 theta_2 = 0
    let r = &set.modes[0].shape;
    assert!((r[3] * 0.1 + r[9] * 0.4).norm() < 1e-8 * r[3].norm());

    // damped modes vs the hand-written state space
    let damped = ModalOptions::default().modes(&lin).unwrap();
    assert_eq!(damped.method, ModalMethod::Damped);
    let linv_m = h.m.clone().try_inverse().unwrap();
    let w0 = 1e4;
    let mut a = DMatrix::<f64>::zeros(24, 24);
    let (mk, mc) = (&linv_m * &h.k, &linv_m * &h.c);
    for i in 0..12 {
        a[(i, 12 + i)] = w0;
        for j in 0..12 {
            a[(12 + i, j)] = -mk[(i, j)] / w0;
            a[(12 + i, 12 + j)] = -mc[(i, j)];
        }
    }
    let reference = a.complex_eigenvalues();
    let (mut e_d, mut e_crit) = (0.0f64, 0.0f64);
    for md in damped.modes.iter().filter(|m| m.kind != ModeKind::Rigid) {
        let best = reference
            .iter()
            .map(|r| (r - md.eigenvalue).norm() / md.eigenvalue.norm())
            .fold(f64::INFINITY, f64::min);
        eprintln!(
            "s = {:.6}: zeta {:.6}, rel. error {best:.1e}",
            md.eigenvalue, md.damping_ratio
        );
        // the pinion's axial mode is critically damped (c = 2 sqrt(k m) exactly): a double
        // real eigenvalue, defective, whose computed pair splits by sqrt(eps |A|)
        if (md.damping_ratio - 1.0).abs() < 1e-6 {
            e_crit = e_crit.max(best);
        } else {
            e_d = e_d.max(best);
        }
    }
    eprintln!(
        "damped eigenvalues: worst relative error {e_d:.2e}, critically damped pair {e_crit:.2e}"
    );
    // Tolerance 1e-10: balanced dense eigen solves of the same 24x24 system. For the
    // defective pair, 1e-6: sqrt(eps) = 1.5e-8 relative is the attainable accuracy.
    assert!(e_d < 1e-10);
    assert!(e_crit < 1e-6);
    assert_eq!(damped.rigid_count(), 1);
}

/// Gear pair with an extra harmonic load `amp sin(w t)` along `dir` at `marker` (a force
/// if `force`, else a torque), global axes.
fn pair_with_load(
    gp: &GearPair,
    marker: &str,
    force: bool,
    dir: Vector3<f64>,
    amp: f64,
    w: f64,
) -> Model {
    let mut b = gp.builder();
    b.add_element(Box::new(UserLoad::new("shaker", marker, move |t, _m| {
        let v = dir * (amp * (w * t).sin());
        if force {
            (v, Vector3::zeros())
        } else {
            (Vector3::zeros(), v)
        }
    })));
    b.compile().unwrap()
}

/// Steady state of the benchmark pair (pinion 4x the gear's speed).
fn steady_pair(gp: &GearPair) -> (Model, State) {
    let model = gp.builder().compile().unwrap();
    let mut base = State::initial(&model);
    base.set_angular_velocity(&model, "pinion", [200.0, 0.0, 0.0])
        .unwrap();
    base.set_angular_velocity(&model, "gear", [-50.0, 0.0, 0.0])
        .unwrap();
    SteadyOptions::default()
        .solve(&model, &model.params(), &mut base)
        .unwrap();
    (model, base)
}

/// FRF at `f_hz` vs the harmonic part of a time integration from the steady state, for a
/// load `amp sin(w t)` switched on at t = 0. Returns the worst error relative to tolerance.
fn compare_with_time_integration(
    marker: &str,
    force: bool,
    dir: [f64; 3],
    amp: f64,
    f_hz: f64,
) -> f64 {
    let gp = GearPair::benchmark();
    let (model, base) = steady_pair(&gp);
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &base)
        .unwrap();
    assert!(lin.is_spinning());
    // an equilibrium: the force left is Newton's (mesh force 1.06e5 N)
    eprintln!(
        "residual force at the steady state {:.2e} N",
        lin.residual_force()
    );
    assert!(lin.residual_force() < 1e-6 * 1.06e5);
    let w = 2.0 * PI * f_hz;
    let outputs = [
        ("mesh", "mesh_force_n"),
        ("pinion_fore_bearing", "force_y_n"),
        ("gear_aft_bearing", "force_z_n"),
        ("gear_fore_bearing", "force_y_n"),
    ];
    let mut responses: Vec<Response> = outputs
        .iter()
        .map(|(e, q)| Response::element(e, q))
        .collect();
    responses.push(Response::dof("gear", 2));
    let unit = if force {
        HarmonicLoad::force(marker, dir, LoadFrame::Global)
    } else {
        HarmonicLoad::torque(marker, dir, LoadFrame::Global)
    };
    // sin(w t) = cos(w t - pi/2)
    let load = unit.clone().amplitude(amp).phase(-PI / 2.0);
    let frf = FrfOptions::default()
        .response(&model, &lin, &[load], &responses, &[f_hz])
        .unwrap();
    let forced = pair_with_load(&gp, marker, force, Vector3::from(dir).normalize(), amp, w);
    let mut s = base.clone();
    s.t = 0.0;
    let h = 1e-5;
    let opts = TransientOptions {
        step: h,
        rho_inf: 1.0,
        abs_tol: 1e-14,
        rel_tol: 1e-12,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&forced, &forced.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    // transients decay with the speed mode (s = -16.7 1/s) and the least damped vibration
    // (zeta w >= 170 1/s): after 1.2 s they are below 1e-8
    let period = 1.0 / f_hz;
    let t_end = 1.2;
    let t_fit = t_end - 15.0 * period;
    let z0 = base.rigid[1].position.z;
    let samples = RefCell::new(Vec::new());
    let mut obs = |m: &Model, _: &Params, st: &State| {
        if st.t >= t_fit - 1e-12 {
            let mut row = vec![st.t];
            for (e, q) in outputs {
                row.push(m.element_output(&m.params(), e, q, st).unwrap());
            }
            row.push(st.rigid[1].position.z - z0);
            samples.borrow_mut().push(row);
        }
        true
    };
    ga.run(&mut s, t_end, &mut obs).unwrap();
    let samples = samples.into_inner();
    // least-squares fit y = c0 + a cos(w t) + b sin(w t) over 15 periods; Y = a - i b
    let fit = |col: usize| -> Complex<f64> {
        let mut ata = nalgebra::Matrix3::<f64>::zeros();
        let mut aty = Vector3::<f64>::zeros();
        for r in &samples {
            let v = Vector3::new(1.0, (w * r[0]).cos(), (w * r[0]).sin());
            ata += v * v.transpose();
            aty += v * r[col];
        }
        let x = ata.lu().solve(&aty).unwrap();
        Complex::new(x[1], -x[2])
    };
    // Time-integration error: with rho_inf = 1 the integrator's discrete harmonic solution is
    // the exact response at a frequency shifted by the period error, w (w h)^2 / 12, with
    // the load sampled to the same order; the relative error is therefore
    // (w h)^2 / 12 (1 + |d ln Y / d ln w|), the log-derivative taken from the FRF itself.
    // Tolerance: 4x that (the method's constants).
    let df = 1e-4 * f_hz;
    let side = FrfOptions::default()
        .response(&model, &lin, &[unit], &responses, &[f_hz - df, f_hz + df])
        .unwrap();
    let period_error = (w * h).powi(2) / 12.0;
    let mut worst: f64 = 0.0;
    for (i, curve) in frf.responses.iter().enumerate() {
        let y = &side.responses[i].values;
        let slope = ((y[1] - y[0]) / (y[1] + y[0]) * (f_hz / df)).norm();
        let tol = 4.0 * period_error * (1.0 + slope);
        let y_frf = curve.values[0];
        let y_ti = fit(i + 1);
        let e = (y_ti - y_frf).norm() / y_frf.norm();
        eprintln!(
            "{:32} FRF {:.6e} at {:8.3} deg; time integration {:.6e} at {:8.3} deg; rel. error {e:.2e} (tolerance {tol:.2e})",
            curve.name,
            y_frf.norm(),
            y_frf.arg().to_degrees(),
            y_ti.norm(),
            y_ti.arg().to_degrees()
        );
        worst = worst.max(e / tol);
    }
    worst
}

#[test]
fn torsional_frequency_response_about_the_steady_state_matches_time_integration() {
    // a torque on the pinion at 150 Hz, between the train's torsional modes
    let r = compare_with_time_integration("pinion", false, [1.0, 0.0, 0.0], 100.0, 150.0);
    assert!(r < 1.0, "error / tolerance = {r:.2}");
}

#[test]
fn whirl_frequency_response_about_the_steady_state_matches_time_integration() {
    // a vertical force on the gear's fore journal at 500 Hz, between the gear's backward
    // (489 Hz) and forward (518 Hz) tilt whirl modes, split by its gyroscopic moment: the
    // response depends on the kinematic coupling W of the spinning gear
    let r =
        compare_with_time_integration("gear_fore_journal", true, [0.0, 0.0, 1.0], 1000.0, 500.0);
    assert!(r < 1.0, "error / tolerance = {r:.2}");
}
