//! Resilient suspension (the reduction-gear paper, section 6): Table 3, eq. 1 vs the assembled 6x6, the
//! decoupled limit, a single isolator in closed form, modes and damped modes.

use driveline::analyses::suspension::{
    DESIGN_BOUNDS, Isolator, REFERENCE_DAMPING_TIME, RigidBodyInertia, SuspensionDesign,
    SuspensionError, TABLE3_F_RX_HZ, damped_modes, stiffness_matrix, table3_jxx, undamped_modes,
};
use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3, Vector6};
use std::f64::consts::PI;

/// Deterministic pseudo-random numbers in [0, 1) (64-bit LCG), so failures reproduce.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn table3_f_rx_reproduced_with_one_jxx() {
    let j = table3_jxx();
    let rows = [
        SuspensionDesign::table3_iteration0(),
        SuspensionDesign::table3_iteration5(),
    ];
    for (i, (d, f_pub)) in rows.iter().zip(TABLE3_F_RX_HZ).enumerate() {
        d.check_bounds().unwrap();
        let k = d.stiffness_totals();
        let j_i = k[3] / (2.0 * PI * f_pub).powi(2);
        let f = d.uncoupled_frequencies(1.0, [j, 1.0, 1.0]).unwrap()[3];
        println!(
            "iteration {}: K_totRX = {:.6e} N m/rad, implied J_xx = {j_i:.1} kg m^2, f_RX = {f:.3} Hz (paper {f_pub})",
            [0, 5][i],
            k[3]
        );
        // 0.1 Hz: the brief's criterion; the paper prints one decimal (rounding +/- 0.05)
        assert!((f - f_pub).abs() < 0.1);
    }
    println!("consistent J_xx = {j:.1} kg m^2");
    assert!((j - 3.16e3).abs() < 10.0);
    // the paper: the objective at the optimum is governed by f_RX (Fig. 12a); with J_xx
    // this small and any J_yy, J_zz of the reference order, f_RX is the maximum
    let d5 = SuspensionDesign::table3_iteration5();
    let obj = d5.objective(86_000.0, [j, 2.0e5, 2.0e5]).unwrap();
    let f = d5
        .uncoupled_frequencies(86_000.0, [j, 2.0e5, 2.0e5])
        .unwrap();
    assert_eq!(obj, f[3]);
}

fn random_design(r: &mut Lcg) -> SuspensionDesign {
    let v: [f64; 8] = std::array::from_fn(|i| {
        let (lo, hi) = DESIGN_BOUNDS[i];
        if i < 2 {
            // stiffnesses log-uniform over their decades
            (lo.ln() + r.next() * (hi.ln() - lo.ln())).exp()
        } else {
            lo + r.next() * (hi - lo)
        }
    });
    SuspensionDesign::from_array(v).unwrap()
}

#[test]
fn paper_eq1_is_exactly_the_diagonal_of_the_assembled_matrix() {
    let mut r = Lcg(7);
    let mut designs = vec![
        SuspensionDesign::table3_iteration0(),
        SuspensionDesign::table3_iteration5(),
    ];
    designs.extend((0..200).map(|_| random_design(&mut r)));
    let mut worst: f64 = 0.0;
    for d in &designs {
        d.check_bounds().unwrap();
        let k = stiffness_matrix(&d.isolators(REFERENCE_DAMPING_TIME).unwrap());
        let t = d.stiffness_totals();
        for i in 0..6 {
            worst = worst.max((k[(i, i)] / t[i] - 1.0).abs());
        }
    }
    println!(
        "eq. 1 vs assembled diagonal over {} designs: worst relative difference {worst:e}",
        designs.len()
    );
    // round-off only (sums of ~10 products): 1e-13
    assert!(worst < 1e-13);
    // the couplings eq. 1 leaves out, at iteration 0
    let d = SuspensionDesign::table3_iteration0();
    let k = stiffness_matrix(&d.isolators(REFERENCE_DAMPING_TIME).unwrap());
    let names = ["x", "y", "z", "rx", "ry", "rz"];
    for i in 0..6 {
        for j in (i + 1)..6 {
            if k[(i, j)].abs() > 1e-6 * (k[(i, i)] * k[(j, j)]).sqrt() {
                println!(
                    "iteration 0 coupling K[{},{}] = {:.4e}",
                    names[i],
                    names[j],
                    k[(i, j)]
                );
            }
        }
    }
    // x-ry through the heights: sum over all 8 isolators of k_xx z = (6 K_r z_A + 2 K_a z_B)
    let x_ry = 6.0 * d.k_r * d.z_a + 2.0 * d.k_a * d.z_b;
    assert!((k[(0, 4)] - x_ry).abs() < 1e-9 * x_ry);
    // z-ry through x_B: -(sum k_zz x) = -2 K_r x_B (group A is symmetric in x)
    assert!((k[(2, 4)] + 2.0 * d.k_r * d.x_b).abs() < 1e-9 * d.k_r);
}

#[test]
fn decoupled_layout_modes_equal_the_closed_form_frequencies() {
    // isolators in the CM plane (z_A = z_B = 0) and group B on the yz plane (x_B = 0):
    // every coupling term vanishes, so with a diagonal inertia the coupled modes are the
    // paper's six uncoupled frequencies exactly
    let d = SuspensionDesign {
        z_a: 0.0,
        z_b: 0.0,
        x_b: 0.0,
        ..SuspensionDesign::table3_iteration0()
    };
    let iso = d.isolators(REFERENCE_DAMPING_TIME).unwrap();
    let k = stiffness_matrix(&iso);
    let kmax = k.abs().max();
    let offdiag = (0..6)
        .flat_map(|i| (0..6).filter(move |j| *j != i).map(move |j| (i, j)))
        .map(|(i, j)| k[(i, j)].abs())
        .fold(0.0, f64::max);
    assert!(offdiag < 1e-14 * kmax, "off-diagonal {offdiag}");
    let (m, jd) = (86_000.0, [3.16e3, 1.2e5, 1.5e5]);
    let body = RigidBodyInertia::diagonal(m, jd).unwrap();
    let mut closed = d.uncoupled_frequencies(m, jd).unwrap().to_vec();
    closed.sort_by(f64::total_cmp);
    let modes = undamped_modes(&iso, &body).unwrap();
    let mut worst: f64 = 0.0;
    for (md, f) in modes.iter().zip(&closed) {
        worst = worst.max((md.frequency_hz / f - 1.0).abs());
    }
    println!("decoupled: coupled modes vs closed form, worst relative difference {worst:e}");
    // tolerance 1e-10: symmetric eigensolver of a diagonal pencil, round-off only
    assert!(worst < 1e-10);
}

#[test]
fn single_isolator_matches_energy_hessian_and_hand_entries() {
    let (ka, kr) = (3.0e7, 4.0e6);
    let p = [0.8, -1.3, 0.45];
    let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
    let iso = Isolator::new(p, [axis.x, axis.y, axis.z], ka, kr, 0.0).unwrap();
    let k6 = iso.stiffness6();
    // potential energy of the isolator for CM displacement q = [u, theta]:
    // the point moves by d = u + theta x p; U = 1/2 (ka (a.d)^2 + kr (|d|^2 - (a.d)^2))
    let energy = |q: &Vector6<f64>| {
        let u = Vector3::new(q[0], q[1], q[2]);
        let th = Vector3::new(q[3], q[4], q[5]);
        let d = u + th.cross(&Vector3::from(p));
        let da = axis.dot(&d);
        0.5 * (ka * da * da + kr * (d.norm_squared() - da * da))
    };
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            let e = |si: f64, sj: f64| {
                let mut q = Vector6::zeros();
                q[i] += si * h;
                q[j] += sj * h;
                energy(&q)
            };
            // exact for a quadratic form (central second difference)
            let hij = (e(1.0, 1.0) - e(1.0, -1.0) - e(-1.0, 1.0) + e(-1.0, -1.0)) / (4.0 * h * h);
            worst = worst.max((hij - k6[(i, j)]).abs() / ka);
        }
    }
    println!("single isolator: 6x6 vs energy Hessian, worst error / K_a {worst:e}");
    // round-off of differences of energies ~ ka h^2: 1e-8 of ka
    assert!(worst < 1e-8);
    // vertical isolator at (x, y, z): hand entries
    let (x, y, z) = (1.1, -0.7, 0.4);
    let v = Isolator::new([x, y, z], [0.0, 0.0, 1.0], ka, kr, 0.0)
        .unwrap()
        .stiffness6();
    let expect = [
        ((3, 3), ka * y * y + kr * z * z),
        ((4, 4), ka * x * x + kr * z * z),
        ((5, 5), kr * (x * x + y * y)),
        ((0, 4), kr * z),
        ((0, 5), -kr * y),
        ((2, 3), ka * y),
        ((2, 4), -ka * x),
        ((3, 4), -ka * x * y),
    ];
    for ((i, j), e) in expect {
        assert!(
            (v[(i, j)] - e).abs() < 1e-12 * ka,
            "K[{i},{j}] = {} vs {e}",
            v[(i, j)]
        );
    }
}

fn random_isolators(r: &mut Lcg, n: usize) -> Vec<Isolator> {
    (0..n)
        .map(|_| {
            let p = [
                4.0 * r.next() - 2.0,
                4.0 * r.next() - 2.0,
                2.0 * r.next() - 1.0,
            ];
            let a = [r.next() - 0.5, r.next() - 0.5, r.next() - 0.5];
            Isolator::new(
                p,
                a,
                1e7 * (1.0 + 9.0 * r.next()),
                1e6 * (1.0 + 9.0 * r.next()),
                1e-3,
            )
            .unwrap()
        })
        .collect()
}

fn full_inertia() -> RigidBodyInertia {
    let j = Matrix3::new(
        9.0e3, 1.2e3, -0.8e3, 1.2e3, 2.1e4, 0.5e3, -0.8e3, 0.5e3, 2.5e4,
    );
    RigidBodyInertia::new(2.0e4, j).unwrap()
}

#[test]
fn modes_are_m_orthonormal_and_frame_invariant() {
    let mut r = Lcg(42);
    let iso = random_isolators(&mut r, 7);
    let k = stiffness_matrix(&iso);
    assert!((k - k.transpose()).abs().max() < 1e-15 * k.abs().max());
    let body = full_inertia();
    let m = body.mass_matrix();
    let modes = undamped_modes(&iso, &body).unwrap();
    let phi = Matrix6::from_fn(|i, j| modes[j].shape[i]);
    let orth = (phi.transpose() * m * phi - Matrix6::identity())
        .abs()
        .max();
    let mut res: f64 = 0.0;
    for md in &modes {
        let w2 = (2.0 * PI * md.frequency_hz).powi(2);
        res = res.max((k * md.shape - m * md.shape * w2).norm() / (k.norm() * md.shape.norm()));
    }
    // rotate the whole system (positions, axes, inertia) by R: frequencies must not change
    let rot = Rotation3::from_euler_angles(0.3, -1.1, 2.0);
    let iso_r: Vec<Isolator> = iso
        .iter()
        .map(|i| {
            let p = rot * Vector3::from(i.position);
            let a = rot * Vector3::from(i.axis);
            Isolator::new(
                [p.x, p.y, p.z],
                [a.x, a.y, a.z],
                i.k_axial,
                i.k_radial,
                1e-3,
            )
            .unwrap()
        })
        .collect();
    let rm = rot.matrix();
    let body_r = RigidBodyInertia::new(body.mass, rm * body.inertia * rm.transpose()).unwrap();
    let modes_r = undamped_modes(&iso_r, &body_r).unwrap();
    let mut inv: f64 = 0.0;
    for (a, b) in modes.iter().zip(&modes_r) {
        inv = inv.max((a.frequency_hz / b.frequency_hz - 1.0).abs());
    }
    println!("M-orthonormality {orth:e}, eigen residual {res:e}, frame invariance {inv:e}");
    // round-off of a 6x6 symmetric eigenproblem: 1e-10
    assert!(orth < 1e-10 && res < 1e-10 && inv < 1e-10);
}

#[test]
fn stiffness_proportional_damping_gives_exact_modal_damping() {
    // D = beta K (reference: beta = 1e-3 s): the undamped modes diagonalise C, so the
    // complex modes have natural frequency w_i and zeta_i = beta w_i / 2 exactly
    let d = SuspensionDesign::table3_iteration5();
    let beta = REFERENCE_DAMPING_TIME;
    let iso = d.isolators(beta).unwrap();
    let body = full_inertia();
    let und = undamped_modes(&iso, &body).unwrap();
    let dam = damped_modes(&iso, &body).unwrap();
    let under: Vec<_> = dam.iter().filter(|m| m.damped_frequency_hz > 0.0).collect();
    let mut worst: f64 = 0.0;
    for u in &und {
        let w = 2.0 * PI * u.frequency_hz;
        let zeta = beta * w / 2.0;
        if zeta >= 1.0 {
            continue;
        }
        let m = under
            .iter()
            .min_by(|a, b| {
                (a.natural_frequency_hz - u.frequency_hz)
                    .abs()
                    .total_cmp(&(b.natural_frequency_hz - u.frequency_hz).abs())
            })
            .unwrap();
        worst = worst
            .max((m.natural_frequency_hz / u.frequency_hz - 1.0).abs())
            .max((m.damping_ratio - zeta).abs())
            .max(
                (m.damped_frequency_hz / (u.frequency_hz * (1.0 - zeta * zeta).sqrt()) - 1.0).abs(),
            );
        println!(
            "f_n {:.3} Hz: damped {:.3} Hz, zeta {:.5} (expected {zeta:.5})",
            m.natural_frequency_hz, m.damped_frequency_hz, m.damping_ratio
        );
    }
    println!("proportional damping: worst error of f_n, zeta, f_d {worst:e}");
    // tolerance 1e-8: nonsymmetric 12x12 QR iteration, eigenvalues to ~1e-12 relative
    assert!(worst < 1e-8, "worst {worst:e}");
}

#[test]
fn invalid_inputs_are_typed_errors() {
    assert!(matches!(
        Isolator::new([0.0; 3], [0.0; 3], 1.0, 1.0, 0.0),
        Err(SuspensionError::InvalidIsolator { .. })
    ));
    assert!(matches!(
        Isolator::new([0.0; 3], [0.0, 0.0, 1.0], -1.0, 1.0, 0.0),
        Err(SuspensionError::InvalidIsolator { .. })
    ));
    assert!(matches!(
        RigidBodyInertia::diagonal(1.0, [1.0, -1.0, 1.0]),
        Err(SuspensionError::InvalidInertia(_))
    ));
    assert!(matches!(
        RigidBodyInertia::diagonal(f64::NAN, [1.0, 1.0, 1.0]),
        Err(SuspensionError::InvalidInertia(_))
    ));
    let mut d = SuspensionDesign::table3_iteration0();
    d.y_b = 1.0;
    assert!(matches!(
        d.check_bounds(),
        Err(SuspensionError::OutOfBounds { name: "y_B", .. })
    ));
    assert!(SuspensionDesign::from_array([f64::NAN; 8]).is_err());
    let a = SuspensionDesign::table3_iteration5().to_array();
    assert_eq!(SuspensionDesign::from_array(a).unwrap().to_array(), a);
}
