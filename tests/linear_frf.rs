//! Frequency response of a constrained model (the torsional chain on revolute joints)
//! against the receptance of the hand-written torsional matrices,
//! `H = (K - w^2 J + i w C)^-1`, both solvers (sparse bordered system with multipliers,
//! dense null-space coordinates); peaks at the damped modes; singular cases as errors.

use driveline::elements::loads::LoadFrame;
use driveline::model::State;
use driveline::reference::TorsionalChain;
use driveline::solvers::frequency_response::{
    FrfMethod, FrfOptions, HarmonicLoad, Response, log_grid,
};
use driveline::solvers::linearize::{LinearError, LinearModel, LinearizeOptions};
use driveline::solvers::modal::{ModalOptions, ModeKind};
use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::PI;

const N: usize = 3;

fn chain() -> (driveline::model::Model, LinearModel, TorsionalChain) {
    let ch = TorsionalChain::benchmark(N);
    let m = ch.builder().compile().unwrap();
    let lin = LinearizeOptions::default()
        .linearize(&m, &m.params(), &State::initial(&m))
        .unwrap();
    (m, lin, ch)
}

/// Hand-written receptance column of disk 1 at `w` (rad/s): rotations of all disks.
fn receptance(ch: &TorsionalChain, w: f64) -> DVector<Complex<f64>> {
    let j = ch.inertia[0];
    let mut d = DMatrix::<Complex<f64>>::zeros(N, N);
    for i in 0..N - 1 {
        let e = Complex::new(ch.k, w * ch.c);
        d[(i, i)] += e;
        d[(i + 1, i + 1)] += e;
        d[(i, i + 1)] -= e;
        d[(i + 1, i)] -= e;
    }
    for i in 0..N {
        d[(i, i)] -= Complex::new(w * w * j, 0.0);
    }
    d[(N - 1, N - 1)] += Complex::new(0.0, w * ch.load);
    let mut rhs = DVector::<Complex<f64>>::zeros(N);
    rhs[0] = Complex::new(1.0, 0.0);
    d.lu().solve(&rhs).unwrap()
}

#[test]
fn constrained_chain_receptance_matches_hand_written_matrices() {
    let (m, lin, ch) = chain();
    let load = HarmonicLoad::torque("disk1", [1.0, 0.0, 0.0], LoadFrame::Global);
    let resp = [
        Response::dof("disk1", 3),
        Response::dof("disk3", 3),
        Response::element("spring2", "torque_nm"),
        // a joint-constrained direction: must stay at rest
        Response::dof("disk2", 1),
    ];
    let freqs = log_grid(1.0, 2000.0, 40);
    for method in [FrfMethod::Sparse, FrfMethod::Dense] {
        let frf = FrfOptions {
            method,
            ..Default::default()
        }
        .response(&m, &lin, std::slice::from_ref(&load), &resp, &freqs)
        .unwrap();
        let (mut e_rot, mut e_t, mut leak) = (0.0f64, 0.0f64, 0.0f64);
        for (k, f) in freqs.iter().enumerate() {
            let w = 2.0 * PI * f;
            let h = receptance(&ch, w);
            e_rot = e_rot.max((frf.responses[0].values[k] - h[0]).norm() / h[0].norm());
            e_rot = e_rot.max((frf.responses[1].values[k] - h[2]).norm() / h[2].norm());
            // torque of spring 2 (disk2 -> disk3) on disk3: -(k + i w c)(theta3 - theta2)
            let t = -(h[2] - h[1]) * Complex::new(ch.k, w * ch.c);
            e_t = e_t.max((frf.responses[2].values[k] - t).norm() / t.norm());
            leak = leak.max(frf.responses[3].values[k].norm() / h[1].norm());
        }
        eprintln!(
            "{method:?}: rotations {e_rot:.2e}, spring torque {e_t:.2e}, constrained DOF / free DOF {leak:.2e}"
        );
        // Tolerance 1e-9: the direct solves are exact up to the conditioning of the
        // dynamic stiffness near resonances (zeta ~ 1 %: amplification 50, measured
        // ~1e-13); the spring torque adds the central difference (exact for a linear
        // spring up to round-off eps |T| / h).
        assert!(e_rot < 1e-9 && e_t < 1e-7);
        assert!(leak < 1e-12);
    }
}

/// Undamped modes of the hand-written chain: (w^2, shapes with phi^T J phi = 1), ascending.
fn hand_modes(ch: &TorsionalChain) -> (Vec<f64>, DMatrix<f64>) {
    let j = ch.inertia[0];
    let mut k = DMatrix::<f64>::zeros(N, N);
    for i in 0..N - 1 {
        k[(i, i)] += ch.k;
        k[(i + 1, i + 1)] += ch.k;
        k[(i, i + 1)] -= ch.k;
        k[(i + 1, i)] -= ch.k;
    }
    let e = nalgebra::SymmetricEigen::new(k / j);
    let mut idx: Vec<usize> = (0..N).collect();
    idx.sort_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b]));
    let lam = idx.iter().map(|&i| e.eigenvalues[i].max(0.0)).collect();
    let x = DMatrix::from_fn(N, N, |r, c| e.eigenvectors[(r, idx[c])] / j.sqrt());
    (lam, x)
}

#[test]
fn receptance_peaks_sit_at_the_damped_modes() {
    // Near mode r the point receptance is A / (w_r^2 - w^2 + 2 i zeta w_r w) + B with the
    // residue A = phi_r(1)^2 and the (real, slowly varying) background of the other modes
    // B = sum_j phi_j(1)^2 / (w_j^2 - w_r^2) (rigid mode included). A lone mode peaks at
    // w_r sqrt(1 - 2 zeta^2); the background moves the peak by eps = -2 zeta^2 b, with
    // b = B w_r^2 / A (expand |A + B (w_r^2 - w^2 + 2 i zeta w_r w)|^2 / |...|^2 about w_r).
    // Here b = -0.5 (mode 1) and -6.5 (mode 2): shifts of 1.1e-4 and 2.2e-3.
    let (m, lin, ch) = chain();
    let set = ModalOptions::default().modes(&lin).unwrap();
    let elastic: Vec<_> = set
        .modes
        .iter()
        .filter(|md| md.kind == ModeKind::Oscillatory)
        .collect();
    assert_eq!(elastic.len(), N - 1);
    let (lam, phi) = hand_modes(&ch);
    let load = HarmonicLoad::torque("disk1", [1.0, 0.0, 0.0], LoadFrame::Global);
    let mag = |f: f64| {
        FrfOptions::default()
            .response(
                &m,
                &lin,
                std::slice::from_ref(&load),
                &[Response::dof("disk1", 3)],
                &[f],
            )
            .unwrap()
            .responses[0]
            .magnitude[0]
    };
    for (r, md) in elastic.iter().enumerate().map(|(i, md)| (i + 1, md)) {
        let fn_hz = md.natural_frequency_hz;
        let zeta = md.damping_ratio;
        let (mut a, mut b) = (0.97 * fn_hz, 1.03 * fn_hz);
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..80 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if mag(c) > mag(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let peak = 0.5 * (a + b);
        let residue = phi[(0, r)].powi(2);
        let background: f64 = (0..N)
            .filter(|&j| j != r)
            .map(|j| phi[(0, j)].powi(2) / (lam[j] - lam[r]))
            .sum();
        let shift = -2.0 * zeta * zeta * background * lam[r] / residue;
        let lone = fn_hz * (1.0 - 2.0 * zeta * zeta).sqrt();
        let expect = lone * (1.0 + shift);
        let e = (peak - expect).abs() / expect;
        let hand = receptance(&ch, 2.0 * PI * peak)[0].norm();
        eprintln!(
            "mode {fn_hz:.5} Hz, zeta {zeta:.5}: peak at {peak:.5} Hz; lone-mode {lone:.5} Hz, with background shift {shift:.2e}: {expect:.5} Hz ({e:.1e}); |H| {:.6e} (hand-written {hand:.6e})",
            mag(peak)
        );
        // Tolerance 10 % of the predicted shift: the expansion neglects O(zeta^2 shift) and
        // the variation of B across the peak (zeta relative), and the damping is not
        // proportional (the load damper on the last disk), so the background is not exactly
        // real. A peak not at the damped mode would miss by O(zeta) = 1e-2.
        assert!(e < 0.1 * shift.abs(), "{e:.2e}");
        assert!((mag(peak) - hand).abs() < 1e-9 * hand);
    }
}

#[test]
fn singular_dynamic_stiffness_is_an_error() {
    // at 0 Hz nothing holds the chain's rotation: singular for both solvers
    let (m, lin, _) = chain();
    let load = HarmonicLoad::torque("disk1", [1.0, 0.0, 0.0], LoadFrame::Global);
    for method in [FrfMethod::Sparse, FrfMethod::Dense] {
        let err = FrfOptions {
            method,
            ..Default::default()
        }
        .response(
            &m,
            &lin,
            std::slice::from_ref(&load),
            &[Response::dof("disk1", 3)],
            &[0.0],
        )
        .unwrap_err();
        eprintln!("{method:?}: {err}");
        assert!(matches!(err, LinearError::Singular { frequency_hz, .. } if frequency_hz == 0.0));
    }
    // a load on ground is rejected
    let err = FrfOptions::default()
        .response(
            &m,
            &lin,
            &[HarmonicLoad::force(
                "bearing1",
                [1.0, 0.0, 0.0],
                LoadFrame::Global,
            )],
            &[Response::dof("disk1", 3)],
            &[1.0],
        )
        .unwrap_err();
    assert!(err.to_string().contains("ground"), "{err}");
}
