//! Torsional chains of `reference_models::TorsionalChain` (full 6-DOF disks on revolute
//! joints, torsional springs between neighbours): modes vs closed form and vs a dense eigen
//! solve of the hand-written torsional matrices.
//!
//! Free-free chain of N equal inertias J and springs k (e.g. Meirovitch, Fundamentals of
//! Vibrations, sec. 7.3): `w_j = 2 sqrt(k/J) sin(j pi / (2N))`, `j = 0..N-1`; for N = 2
//! the elastic mode is `w^2 = k (1/J1 + 1/J2)` with all strain energy in the one spring and
//! the kinetic energy shared equally.

use driveline::model::State;
use driveline::reference::TorsionalChain;
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalMethod, ModalOptions, ModeKind, MotionKind};
use nalgebra::{DMatrix, SymmetricEigen};
use std::f64::consts::PI;

fn undamped() -> ModalOptions {
    ModalOptions {
        method: ModalMethod::Undamped,
        ..Default::default()
    }
}

#[test]
fn two_disk_chain_matches_closed_form() {
    let ch = TorsionalChain::benchmark(2);
    let m = ch.builder().compile().unwrap();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    // two revolute joints remove 5 DOFs each: 2 coordinates left
    assert_eq!(lin.n_dof(), 12);
    assert_eq!(lin.constraint_rank(), 10);
    assert_eq!(lin.n_reduced(), 2);
    assert!(lin.constraint_names()[0].starts_with("revolute_joint joint1 equation"));
    // N is an orthonormal basis of null(B): B N = 0, N^T N = I
    let (b, nsp) = (lin.constraint_jacobian(), lin.null_space());
    let bn = b * nsp;
    let ntn = nsp.transpose() * nsp;
    let mut e_orth = 0.0f64;
    for i in 0..2 {
        for j in 0..2 {
            e_orth = e_orth.max((ntn[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    eprintln!("|B N| {:.1e}, |N^T N - I| {e_orth:.1e}", bn.norm_max());
    assert!(bn.norm_max() < 1e-14 && e_orth < 1e-14);
    // the free coordinates are the disks' spins about x
    for c in 0..2 {
        let col: f64 = [3, 9].iter().map(|&i| nsp[(i, c)].powi(2)).sum();
        assert!((col - 1.0).abs() < 1e-14);
    }
    // at rest under the drive torque the state is not an equilibrium: reported
    assert!((lin.residual_force() - ch.drive).abs() < 1e-9 * ch.drive);
    assert_eq!(lin.residual_constraint(), 0.0);
    let set = undamped().modes(&lin).unwrap();
    assert_eq!(set.modes.len(), 2);
    assert_eq!(set.modes[0].kind, ModeKind::Rigid);
    assert_eq!(set.rigid_count(), 1);
    let elastic = &set.modes[1];
    let j = ch.inertia[0];
    let exact = (ch.k * (2.0 / j)).sqrt() / (2.0 * PI);
    let e = (elastic.natural_frequency_hz - exact).abs() / exact;
    eprintln!(
        "elastic {:.9} Hz, closed form {exact:.9} Hz ({e:.1e}); rigid {:.2e} Hz",
        elastic.natural_frequency_hz, set.modes[0].natural_frequency_hz
    );
    // Tolerance 1e-12: 2x2 reduced pencil, exact arithmetic up to round-off.
    assert!(e < 1e-12);
    assert!(set.modes[0].natural_frequency_hz < 1e-6);
    assert_eq!(elastic.motion_kind, MotionKind::Torsional);
    assert!((elastic.motion.torsional - 1.0).abs() < 1e-12);
    assert!((elastic.strain_fraction("spring1") - 1.0).abs() < 1e-12);
    for d in ["disk1", "disk2"] {
        assert!((elastic.kinetic_fraction(d) - 0.5).abs() < 1e-12);
    }
    // mode shape: the disks turn against each other about x
    let (a, b) = (elastic.shape[3], elastic.shape[9]);
    assert!((a + b).norm() < 1e-12 * a.norm());
}

#[test]
fn n_disk_chain_matches_closed_form_and_hand_written_matrices() {
    // N = 170: 1020 DOFs and 850 constraint equations, the size the linear analyses must
    // stay correct at
    for n in [5, 40, 170] {
        let ch = TorsionalChain::benchmark(n);
        let m = ch.builder().compile().unwrap();
        let t0 = std::time::Instant::now();
        let lin = LinearizeOptions::default()
            .linearize(&m, &m.params(), &State::initial(&m))
            .unwrap();
        assert_eq!(lin.n_reduced(), n);
        assert_eq!(lin.constraint_rank(), 5 * n);
        let set = undamped().modes(&lin).unwrap();
        eprintln!(
            "N = {n}: {} DOFs, linearise + modes {:?}",
            lin.n_dof(),
            t0.elapsed()
        );
        assert_eq!(set.modes.len(), n);
        // hand-written K (free-free tridiagonal) and M = J I
        let j = ch.inertia[0];
        let mut k = DMatrix::<f64>::zeros(n, n);
        for i in 0..n - 1 {
            k[(i, i)] += ch.k;
            k[(i + 1, i + 1)] += ch.k;
            k[(i, i + 1)] -= ch.k;
            k[(i + 1, i)] -= ch.k;
        }
        let eig = SymmetricEigen::new(k / j);
        let mut dense: Vec<f64> = eig
            .eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt() / (2.0 * PI))
            .collect();
        dense.sort_by(f64::total_cmp);
        let (mut e_closed, mut e_dense) = (0.0f64, 0.0f64);
        for (i, mode) in set.modes.iter().enumerate() {
            let closed =
                2.0 * (ch.k / j).sqrt() * (i as f64 * PI / (2.0 * n as f64)).sin() / (2.0 * PI);
            if i == 0 {
                assert_eq!(mode.kind, ModeKind::Rigid);
                assert!(mode.natural_frequency_hz < 1e-5);
                continue;
            }
            e_closed = e_closed.max((mode.natural_frequency_hz - closed).abs() / closed);
            e_dense = e_dense.max((mode.natural_frequency_hz - dense[i]).abs() / dense[i]);
        }
        eprintln!(
            "N = {n}: max rel. error vs closed form {e_closed:.2e}, vs dense hand-written {e_dense:.2e}"
        );
        // Tolerance 1e-10: the spectrum spans (w_max/w_1)^2 = 1.2e4 at N = 170; the
        // shift-inverted solver is relatively accurate to ~1e-14 at the bottom, and the
        // orthonormal null-space basis keeps M_r = J I exactly conditioned.
        assert!(e_closed < 1e-10 && e_dense < 1e-10);
        // a frequency limit keeps the rigid mode and the modes below it
        let limit = 0.5 * set.modes.last().unwrap().natural_frequency_hz;
        let below = ModalOptions {
            max_frequency_hz: Some(limit),
            energies: false,
            ..undamped()
        }
        .modes(&lin)
        .unwrap();
        let expect = set
            .modes
            .iter()
            .filter(|md| md.natural_frequency_hz <= limit)
            .count();
        assert_eq!(below.modes.len(), expect);
        assert!(
            below
                .modes
                .iter()
                .all(|md| md.natural_frequency_hz <= limit)
        );
        assert_eq!(below.rigid_count(), 1);
    }
}

#[test]
fn damped_chain_matches_state_space_of_hand_written_matrices() {
    let n = 4;
    let ch = TorsionalChain::benchmark(n);
    let m = ch.builder().compile().unwrap();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    let set = ModalOptions::default().modes(&lin).unwrap();
    assert_eq!(set.method, ModalMethod::Damped);
    // hand-written: K and C tridiagonal (springs), plus the viscous load c_L on disk n
    let j = ch.inertia[0];
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut c = DMatrix::<f64>::zeros(n, n);
    for i in 0..n - 1 {
        for (a, v) in [(&mut k, ch.k), (&mut c, ch.c)] {
            a[(i, i)] += v;
            a[(i + 1, i + 1)] += v;
            a[(i, i + 1)] -= v;
            a[(i + 1, i)] -= v;
        }
    }
    c[(n - 1, n - 1)] += ch.load;
    // state matrix of (x, x'/w0): time scaling by w0 ~ w_max keeps both blocks O(w_max), so
    // the Schur form of the reference is accurate to eps w_max, like the solver's
    let w0 = (4.0 * ch.k / j).sqrt();
    let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = w0;
        for jj in 0..n {
            a[(n + i, jj)] = -k[(i, jj)] / (j * w0);
            a[(n + i, n + jj)] = -c[(i, jj)] / j;
        }
    }
    let reference = a.complex_eigenvalues();
    // one rigid mode (s = 0: the phase), one overdamped (s = -c_L / (n J): the speed), and
    // n - 1 oscillatory modes
    assert_eq!(set.rigid_count(), 1);
    let over: Vec<_> = set
        .modes
        .iter()
        .filter(|md| md.kind == ModeKind::Overdamped)
        .collect();
    assert_eq!(over.len(), 1);
    let s_speed = -ch.load / (n as f64 * j);
    // the speed mode is not exactly -c_L/(nJ): the spring dampers couple it weakly
    eprintln!(
        "speed mode s = {:.6} (uniform-rotation estimate {s_speed:.6})",
        over[0].eigenvalue.re
    );
    assert!((over[0].eigenvalue.re - s_speed).abs() < 1e-3 * s_speed.abs());
    let (mut worst, mut worst_osc) = (0.0f64, 0.0f64);
    for md in set.modes.iter().filter(|md| md.kind != ModeKind::Rigid) {
        let s = md.eigenvalue;
        let best = reference
            .iter()
            .map(|r| (r - s).norm() / s.norm())
            .fold(f64::INFINITY, f64::min);
        eprintln!("s = {s:.9}: rel. error {best:.1e}");
        worst = worst.max(best);
        if md.kind == ModeKind::Oscillatory {
            worst_osc = worst_osc.max(best);
        }
    }
    eprintln!("damped eigenvalues vs hand-written state space: worst rel. error {worst:.2e}");
    // Both are dense eigen solves of balanced 8x8 systems, accurate to kappa eps w_max
    // absolute (kappa the eigenvalue condition number). Oscillatory modes: 1e-13 relative
    // (measured 4e-15). The speed mode sits next to the rigid s = 0 in a non-normal matrix
    // (kappa ~ 1e2 measured): 3.6e-11 absolute on |s| = 5, tolerance 1e-10 relative.
    assert!(worst_osc < 1e-13);
    assert!(worst < 1e-10);
    assert_eq!(set.oscillatory().count(), n - 1);
}
