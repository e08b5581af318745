//! Spinning rotors: forward/backward whirl splitting of the linearised model against closed
//! forms, which is where the kinematic term `dv = dq' - W dq` and its sign show.
//!
//! 1. Jeffcott rotor: a disk (mass m, polar Jp, transverse Jt) at mid-span of a massless
//!    flexible shaft, modelled by one bearing bushing with lateral stiffness k and tilt
//!    stiffness k_t and a free spin axis. Translation does not feel the spin,
//!    `w = sqrt(k/m)`; the tilt modes split (Lalanne & Ferraris, Rotordynamics Prediction
//!    in Engineering, 2nd ed., ch. 2; Genta, Dynamics of Rotating Systems, sec. 4.3):
//!    `Jt w^2 -+ Jp Omega w - k_t = 0`, forward `w_F = (Jp Omega + sqrt((Jp Omega)^2 + 4 Jt k_t)) / (2 Jt)`,
//!    backward `w_B = (-Jp Omega + sqrt(...)) / (2 Jt)`.
//!    With Jp / Jt = 1.5 a wrong kinematic sign gives the coefficient 2 Jt - Jp = 0.5 Jt
//!    instead of Jp: an O(1) error. The same rotor turned to an arbitrary spin axis must give
//!    the same frequencies.
//! 2. A disk overhung at the tip of a massless cantilever (EI, L): tip stiffness
//!    `EI [[12/L^3, -6/L^2], [-6/L^2, 4/L]]` on (y, theta_z) and with `+6/L^2` on
//!    (z, theta_y), against the fixed-frame equations written by hand,
//!    `M q'' + Omega G q' + K q = 0`, `G[ty, tz] = Jp`, `G[tz, ty] = -Jp` (from
//!    `dH/dt = M` with `H = Jp Omega a + Jt theta'`), solved as a state-space eigenproblem;
//!    forward modes must be those whose frequency rises with speed.

use driveline::prelude::*;
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalOptions, ModeKind, MotionKind, Whirl};
use nalgebra::{DMatrix, Isometry3, Matrix6, UnitQuaternion, Vector3};
use std::f64::consts::PI;

const MASS: f64 = 20.0;
const JP: f64 = 0.6;
const JT: f64 = 0.4;

/// A disk on one bearing bushing, spin axis `R x`, spinning at `omega`.
fn rotor(k: Matrix6<f64>, omega: f64, rot: UnitQuaternion<f64>) -> Model {
    let mut b = ModelBuilder::new();
    let axis = rot * Vector3::x();
    b.add_body(
        RigidBody::new("disk")
            .mass(MASS)
            .inertia_diag([JP, JT, JT])
            .orientation(rot)
            .position([0.3, -0.2, 0.1])
            .angular_velocity((axis * omega).into()),
    );
    let pose = Isometry3::from_parts(Vector3::new(0.3, -0.2, 0.1).into(), rot);
    b.add_marker(Marker::new("seat", "ground").global_pose(pose));
    b.add_marker(Marker::new("hub", "disk").global_pose(pose));
    b.add_connector(
        Bushing::new("shaft", "seat", "hub")
            .stiffness(k)
            .free_spin(0),
    );
    b.compile().unwrap()
}

fn jeffcott_stiffness(k: f64, kt: f64, kax: f64) -> Matrix6<f64> {
    Matrix6::from_diagonal(&nalgebra::Vector6::new(kax, k, k, 0.0, kt, kt))
}

#[test]
fn jeffcott_whirl_split_matches_closed_form() {
    let (k, kt, kax) = (4e6, 2e5, 9e6);
    let rot = UnitQuaternion::from_euler_angles(0.4, -0.7, 1.1);
    let mut worst = 0.0f64;
    for (frame, r) in [("x axis", UnitQuaternion::identity()), ("tilted axis", rot)] {
        for omega in [0.0, 100.0, 400.0, 1500.0] {
            let m = rotor(jeffcott_stiffness(k, kt, kax), omega, r);
            let lin = LinearizeOptions::default()
                .linearize(&m, &m.params(), &State::initial(&m))
                .unwrap();
            assert_eq!(lin.is_spinning(), omega != 0.0);
            // at rest the classification axis is the option's (the rotor's axis here)
            let opts = ModalOptions {
                axis: (r * Vector3::x()).into(),
                ..Default::default()
            };
            let set = opts.modes(&lin).unwrap();
            // spin about the free axis: one rigid motion
            assert_eq!(set.rigid_count(), 1);
            let osc: Vec<_> = set.oscillatory().collect();
            assert_eq!(osc.len(), 5);
            let root = ((JP * omega).powi(2) + 4.0 * JT * kt).sqrt();
            let wf = (JP * omega + root) / (2.0 * JT);
            let wb = (-JP * omega + root) / (2.0 * JT);
            let wl = (k / MASS).sqrt();
            let wa = (kax / MASS).sqrt();
            let hz = |w: f64| w / (2.0 * PI);
            // classify by motion and whirl, compare each with its closed form
            let mut lateral_t = Vec::new();
            for md in &osc {
                // undamped: purely imaginary eigenvalues
                assert!(md.damping_ratio.abs() < 1e-10);
                let tilt: f64 = (3..6).map(|i| md.shape[i].norm_sqr()).sum::<f64>() * JT;
                let trans: f64 = (0..3).map(|i| md.shape[i].norm_sqr()).sum::<f64>() * MASS;
                let (f, expect, what) = if md.motion_kind == MotionKind::Axial {
                    assert_eq!(md.whirl, Whirl::None);
                    (md.frequency_hz, hz(wa), "axial")
                } else if trans > tilt {
                    lateral_t.push(md.frequency_hz);
                    (md.frequency_hz, hz(wl), "translation")
                } else if omega == 0.0 {
                    (md.frequency_hz, hz(wf), "tilt (at rest)")
                } else if md.whirl == Whirl::Forward {
                    (md.frequency_hz, hz(wf), "forward tilt")
                } else {
                    assert_eq!(
                        md.whirl,
                        Whirl::Backward,
                        "tilt mode without whirl at speed"
                    );
                    (md.frequency_hz, hz(wb), "backward tilt")
                };
                let e = (f - expect).abs() / expect;
                eprintln!(
                    "{frame}, Omega {omega:6.0}: {what:15} {f:10.5} Hz (closed form {expect:10.5}) {e:.1e}, whirl ratio {:+.3}",
                    md.whirl_ratio
                );
                worst = worst.max(e);
            }
            assert_eq!(lateral_t.len(), 2);
            if omega > 0.0 {
                let fw = osc.iter().filter(|m| m.whirl == Whirl::Forward).count();
                let bw = osc.iter().filter(|m| m.whirl == Whirl::Backward).count();
                // at least the two tilt modes carry a whirl sense (the degenerate
                // translation pair may come out in any combination)
                assert!(fw >= 1 && bw >= 1);
            }
        }
    }
    eprintln!("worst relative frequency error {worst:.2e}");
    // Tolerance 1e-10: 12x12 balanced state-space eigenproblem (measured ~1e-15); a sign
    // error in the kinematic coupling changes the split by O(1).
    assert!(worst < 1e-10);
}

#[test]
fn overhung_disk_on_cantilever_matches_hand_written_gyroscopic_equations() {
    // steel shaft d = 40 mm, L = 0.5 m
    let (e, d, l): (f64, f64, f64) = (210e9, 0.04, 0.5);
    let ei = e * PI * d.powi(4) / 64.0;
    let mut k = Matrix6::zeros();
    k[(0, 0)] = e * PI * d * d / 4.0 / l;
    k[(1, 1)] = 12.0 * ei / l.powi(3);
    k[(2, 2)] = 12.0 * ei / l.powi(3);
    k[(4, 4)] = 4.0 * ei / l;
    k[(5, 5)] = 4.0 * ei / l;
    k[(1, 5)] = -6.0 * ei / l.powi(2);
    k[(5, 1)] = -6.0 * ei / l.powi(2);
    k[(2, 4)] = 6.0 * ei / l.powi(2);
    k[(4, 2)] = 6.0 * ei / l.powi(2);
    // hand-written fixed-frame model in q = (y, z, ty, tz)
    let kq = DMatrix::from_row_slice(
        4,
        4,
        &[
            k[(1, 1)],
            0.0,
            0.0,
            k[(1, 5)],
            0.0,
            k[(2, 2)],
            k[(2, 4)],
            0.0,
            0.0,
            k[(4, 2)],
            k[(4, 4)],
            0.0,
            k[(5, 1)],
            0.0,
            0.0,
            k[(5, 5)],
        ],
    );
    let mq = [MASS, MASS, JT, JT];
    let reference = |omega: f64| -> Vec<f64> {
        let mut g = DMatrix::<f64>::zeros(4, 4);
        g[(2, 3)] = JP;
        g[(3, 2)] = -JP;
        // state (q, q'/w0), time-scaled for a balanced Schur form
        let w0 = (kq[(1, 1)] / MASS).sqrt();
        let mut a = DMatrix::<f64>::zeros(8, 8);
        for i in 0..4 {
            a[(i, 4 + i)] = w0;
            for j in 0..4 {
                a[(4 + i, j)] = -kq[(i, j)] / (mq[i] * w0);
                a[(4 + i, 4 + j)] = -omega * g[(i, j)] / mq[i];
            }
        }
        let mut f: Vec<f64> = a
            .complex_eigenvalues()
            .iter()
            .filter(|s| s.im > 0.0)
            .map(|s| s.im / (2.0 * PI))
            .collect();
        f.sort_by(f64::total_cmp);
        f
    };
    let mut worst = 0.0f64;
    for omega in [0.0, 200.0, 800.0, 2500.0] {
        let m = rotor(k, omega, UnitQuaternion::identity());
        let lin = LinearizeOptions::default()
            .linearize(&m, &m.params(), &State::initial(&m))
            .unwrap();
        let set = ModalOptions::default().modes(&lin).unwrap();
        let lateral: Vec<_> = set
            .oscillatory()
            .filter(|md| md.motion_kind == MotionKind::Lateral)
            .collect();
        assert_eq!(lateral.len(), 4);
        let f_ref = reference(omega);
        let f_up = reference(omega + 1.0);
        for (md, (fr, fu)) in lateral.iter().zip(f_ref.iter().zip(&f_up)) {
            let e = (md.frequency_hz - fr).abs() / fr;
            worst = worst.max(e);
            eprintln!(
                "Omega {omega:6.0}: {:10.5} Hz (hand-written {fr:10.5}) {e:.1e}, {:?} (ratio {:+.3}), d f/d Omega {:+.2e}",
                md.frequency_hz,
                md.whirl,
                md.whirl_ratio,
                fu - fr
            );
            if omega > 0.0 {
                // forward whirl stiffens with speed, backward softens
                let expect = if fu > fr {
                    Whirl::Forward
                } else {
                    Whirl::Backward
                };
                assert_eq!(md.whirl, expect);
            }
        }
        // the axial mode is untouched by spin
        let ax = set
            .oscillatory()
            .find(|md| md.motion_kind == MotionKind::Axial)
            .unwrap();
        let fa = (k[(0, 0)] / MASS).sqrt() / (2.0 * PI);
        worst = worst.max((ax.frequency_hz - fa).abs() / fa);
        assert!(set.modes.iter().all(|m| m.kind != ModeKind::Overdamped));
    }
    eprintln!("worst relative frequency error {worst:.2e}");
    // Tolerance 1e-10: both sides are balanced dense eigen solves (8x8 and 12x12), accurate
    // to ~1e-14 for these well-separated modes.
    assert!(worst < 1e-10);
}
