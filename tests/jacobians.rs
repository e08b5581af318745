//! Every built-in element's analytic Jacobian against central finite differences of its
//! residual, at a generic (perturbed, moving, loaded) state.

use driveline::assembly::{JacobianRequest, Workspace, assemble};
use driveline::elements::beam::QuillShaft;
use driveline::elements::gear_mesh::{GearMesh, Helix, MeshHarmonic};
use driveline::fe::{Material, Section, ShearModel};
use driveline::math::table::Table;
use driveline::model::Coefficients;
use driveline::model::retract::retract;
use driveline::prelude::*;
use nalgebra::{Matrix6, UnitQuaternion, Vector3};

fn model() -> Model {
    let mut b = ModelBuilder::new();
    b.gravity([0.0, -3.0, -9.81]);
    b.add_body(
        RigidBody::new("b1")
            .mass(12.0)
            .inertia(nalgebra::Matrix3::new(
                2.0, 0.1, 0.05, 0.1, 3.0, -0.2, 0.05, -0.2, 4.0,
            ))
            .position([0.1, 0.2, -0.1])
            .orientation(UnitQuaternion::from_euler_angles(0.3, -0.2, 0.7)),
    );
    b.add_body(
        RigidBody::new("b2")
            .mass(5.0)
            .inertia_diag([1.0, 0.7, 0.6])
            .position([0.8, -0.1, 0.3])
            .orientation(UnitQuaternion::from_euler_angles(-0.4, 0.1, 0.2)),
    );
    let rot = UnitQuaternion::from_euler_angles(0.2, 0.5, -0.3);
    b.add_marker(
        Marker::new("g1", "ground").global_pose(nalgebra::Isometry3::from_parts(
            Vector3::new(0.1, 0.25, -0.1).into(),
            rot,
        )),
    );
    b.add_marker(
        Marker::new("b1a", "b1").global_pose(nalgebra::Isometry3::from_parts(
            Vector3::new(0.1, 0.25, -0.1).into(),
            rot,
        )),
    );
    b.add_marker(Marker::new("b1b", "b1").at([0.5, 0.0, 0.1]));
    b.add_marker(Marker::new("b2a", "b2").at([0.5, 0.0, 0.1]));
    b.add_marker(Marker::new("b2c", "b2").at([0.9, 0.1, 0.2]));
    b.add_marker(Marker::new("g2", "ground").at([0.9, 0.1, 0.2]));
    // a symmetric positive definite full stiffness with coupling terms
    let mut k = Matrix6::from_diagonal(&nalgebra::Vector6::new(1e6, 2e6, 3e6, 1e4, 2e4, 3e4));
    k[(0, 4)] = 2e4;
    k[(4, 0)] = 2e4;
    k[(1, 5)] = -1e4;
    k[(5, 1)] = -1e4;
    let c = k * 1e-3;
    b.add_connector(
        Bushing::new("bush", "b1b", "b2a")
            .stiffness(k)
            .damping(c)
            .preload([10.0, 20.0, -5.0, 1.0, 2.0, 3.0]),
    );
    b.add_connector(
        Bushing::new("bearing", "g1", "b1a")
            .stiffness_diag([1e7, 2e7, 3e7, 0.0, 4e5, 5e5])
            .damping_diag([1e3, 2e3, 3e3, 0.0, 40.0, 50.0])
            .free_spin(0),
    );
    b.add_connector(
        Bushing::new("table_bush", "g2", "b2c")
            .stiffness_diag([0.0, 1e5, 1e5, 1e3, 1e3, 1e3])
            .table(
                0,
                Table::new(vec![-1e-3, 0.0, 1e-3, 2e-3], vec![-5.0, 0.0, 20.0, 80.0]).unwrap(),
            ),
    );
    b.add_connector(TorsionalSpring::new("tspring", "b1b", "b2a", 1e4, 5.0));
    b.add_connector(RevoluteJoint::new("rev", "g1", "b1a"));
    b.add_connector(FixedJoint::new("fix", "b1b", "b2a"));
    b.add_connector(SpeedConstraint::new(
        "speed",
        "g2",
        "b2c",
        SpeedProfile::Constant(3.0),
    ));
    b.add_connector(ConstantLoad::force(
        "fload",
        "b2c",
        [10.0, -20.0, 30.0],
        LoadFrame::Marker,
    ));
    b.add_connector(ConstantLoad::torque(
        "tload",
        "b1b",
        [1.0, 2.0, 3.0],
        LoadFrame::Marker,
    ));
    b.add_connector(SpeedTorque::new(
        "prop",
        "b2a",
        "b1b",
        TorqueLaw::Propeller {
            p_max: 1e3,
            w_max: 10.0,
        },
    ));
    // a single-helical gear mesh carried by b1 (pinion on ground-attached frame g3, gear on
    // b2): every coupling term (twists, centre motion, tilts, axial force) is exercised
    let mrot = UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3);
    let e = mrot * Vector3::y();
    let pose = |p: Vector3<f64>| nalgebra::Isometry3::from_parts(p.into(), mrot);
    let cp = Vector3::new(0.3, -0.2, 0.4);
    b.add_marker(Marker::new("mesh_p", "b1").global_pose(pose(cp)));
    b.add_marker(Marker::new("mesh_g", "b2").global_pose(pose(cp + e * 0.5)));
    b.add_marker(Marker::new("mesh_c", "ground").global_pose(pose(cp)));
    b.add_connector(
        GearMesh::new("mesh", "mesh_p", "mesh_g", "mesh_c", 0.1, 0.4)
            .normal_pressure_angle(
                0.35,
                Helix::Single {
                    helix_angle: 0.4,
                    hand: 1.0,
                },
            )
            .line_of_action_stiffness(1e8)
            .line_of_action_damping(1e3)
            .stiffness_variation(
                23,
                vec![MeshHarmonic {
                    order: 1,
                    amplitude: 0.1,
                    phase: 0.3,
                }],
            )
            .static_transmission_error(
                23,
                vec![MeshHarmonic {
                    order: 1,
                    amplitude: 1e-6,
                    phase: 0.1,
                }],
            ),
    );
    // a quill shaft from b1 to b2 along the rotated x axis
    let ax = mrot * Vector3::x();
    b.add_marker(Marker::new("quill_a", "b1").global_pose(pose(cp)));
    b.add_marker(Marker::new("quill_b", "b2").global_pose(pose(cp + ax * 0.7)));
    b.add_connector(QuillShaft::new(
        "quill",
        "quill_a",
        "quill_b",
        0.7,
        Section::solid_circle(0.05).unwrap(),
        Material::steel(),
        ShearModel::Timoshenko,
        1e-4,
    ));
    b.compile().unwrap()
}

fn perturbed_state(model: &Model) -> State {
    let mut s = State::initial(model);
    s.t = 0.37;
    // move away from the assembled configuration: every element then has non-zero
    // deflections, constraint residuals and reactions
    let dq: Vec<f64> = (0..model.n_dof())
        .map(|i| 0.02 * ((i as f64 * 1.7).sin()))
        .collect();
    let s0 = s.clone();
    retract(model, &s0, &dq, &mut s);
    for i in 0..model.n_dof() {
        s.v[i] = 2.0 * ((i as f64 * 0.9 + 0.3).cos());
        s.vdot[i] = 5.0 * ((i as f64 * 1.3 + 0.1).sin());
    }
    for m in 0..model.n_multipliers() {
        s.lambda[m] = 100.0 * ((m as f64 * 2.1 + 0.5).cos());
    }
    s
}

fn residual(model: &Model, s: &State, ws: &mut Workspace) -> Vec<f64> {
    let mut f = vec![0.0; model.n_dof()];
    let mut p = vec![0.0; model.n_multipliers()];
    assemble(model, &model.params(), s, ws, &mut f, &mut p, None);
    f.extend(p);
    f
}

fn dense(model: &Model, s: &State, ws: &mut Workspace, c: Coefficients) -> Vec<Vec<f64>> {
    let n = model.n_unknowns();
    let mut values = vec![0.0; model.pattern().nnz()];
    let mut f = vec![0.0; model.n_dof()];
    let mut p = vec![0.0; model.n_multipliers()];
    assemble(
        model,
        &model.params(),
        s,
        ws,
        &mut f,
        &mut p,
        Some(JacobianRequest {
            coeffs: c,
            values: &mut values,
        }),
    );
    let mut a = vec![vec![0.0; n]; n];
    let pat = model.pattern();
    for col in 0..n {
        for k in pat.col_ptr()[col]..pat.col_ptr()[col + 1] {
            a[pat.row_indices()[k]][col] = values[k];
        }
    }
    a
}

fn coeffs(m: f64, d: f64, k: f64, l: f64, c: f64) -> Coefficients {
    Coefficients {
        mass: m,
        damping: d,
        stiffness: k,
        multiplier: l,
        constraint: c,
    }
}

/// Compare column j of the analytic matrix (DOF columns only) with -dR/dx by central
/// differences, where R = [forces; -phi] sign-adjusted: rows of forces get -dF, rows of
/// phi get +dphi.
fn check(
    model: &Model,
    name: &str,
    analytic: &[Vec<f64>],
    perturb: &dyn Fn(&State, usize, f64) -> State,
    cols: std::ops::Range<usize>,
    eps: f64,
) {
    let mut ws = Workspace::new(model);
    let s = perturbed_state(model);
    let n_dof = model.n_dof();
    let mut worst: f64 = 0.0;
    // per-row scale: a missing term must be detected even when other rows are 1e6 larger
    let row_scale: Vec<f64> = analytic
        .iter()
        .map(|r| r.iter().fold(0.0f64, |a, v| a.max(v.abs())))
        .collect();
    for j in cols {
        let rp = residual(model, &perturb(&s, j, eps), &mut ws);
        let rm = residual(model, &perturb(&s, j, -eps), &mut ws);
        for i in 0..model.n_unknowns() {
            let d = (rp[i] - rm[i]) / (2.0 * eps);
            let fd = if i < n_dof { -d } else { d };
            let err = (fd - analytic[i][j]).abs();
            // + the cancellation error of the difference: ~1e-16 |F_i| / eps (x 100)
            let cancel = 1e-14 * rp[i].abs().max(rm[i].abs()) / eps;
            let tol = 1e-7 * row_scale[i] + 1e-6 * fd.abs() + 1e-9 + cancel;
            assert!(
                err <= tol,
                "{name}: row {} ({}) col {} ({}): analytic {:.9e} vs finite difference {:.9e}",
                i,
                model.describe_unknown(i),
                j,
                model.describe_unknown(j),
                analytic[i][j],
                fd
            );
            worst = worst.max(err / row_scale[i].max(1e-300));
        }
    }
    eprintln!("{name}: largest error / largest entry of its row = {worst:.2e}");
}

// Tolerance: central differences (eps = 1e-6 for q and v) have truncation ~eps^2 f'''
// and cancellation ~1e-16 |F| / eps; the first is below 1e-7 of the largest entry of the
// same row, the second is allowed for explicitly (the stiff quill and mesh make |F| ~ 1e6 N
// at the perturbed state).
// A missing geometric or inertial term is at least 1e-4 of its row here, so it fails.

#[test]
fn stiffness_matches_finite_differences() {
    let m = model();
    let s = perturbed_state(&m);
    let a = dense(
        &m,
        &s,
        &mut Workspace::new(&m),
        coeffs(0.0, 0.0, 1.0, 0.0, 1.0),
    );
    let perturb = |s: &State, j: usize, e: f64| {
        let mut dq = vec![0.0; m.n_dof()];
        dq[j] = e;
        let mut out = s.clone();
        retract(&m, s, &dq, &mut out);
        out
    };
    check(
        &m,
        "stiffness (dF/dq, dphi/dq)",
        &a,
        &perturb,
        0..m.n_dof(),
        1e-6,
    );
}

#[test]
fn damping_matches_finite_differences() {
    let m = model();
    let s = perturbed_state(&m);
    let a = dense(
        &m,
        &s,
        &mut Workspace::new(&m),
        coeffs(0.0, 1.0, 0.0, 0.0, 0.0),
    );
    let perturb = |s: &State, j: usize, e: f64| {
        let mut out = s.clone();
        out.v[j] += e;
        out
    };
    check(&m, "damping (dF/dv)", &a, &perturb, 0..m.n_dof(), 1e-3);
}

#[test]
fn mass_matches_finite_differences() {
    let m = model();
    let s = perturbed_state(&m);
    let a = dense(
        &m,
        &s,
        &mut Workspace::new(&m),
        coeffs(1.0, 0.0, 0.0, 0.0, 0.0),
    );
    let perturb = |s: &State, j: usize, e: f64| {
        let mut out = s.clone();
        out.vdot[j] += e;
        out
    };
    check(&m, "mass (dF/dvdot)", &a, &perturb, 0..m.n_dof(), 1.0);
}

#[test]
fn multiplier_columns_match_finite_differences() {
    let m = model();
    let s = perturbed_state(&m);
    let a = dense(
        &m,
        &s,
        &mut Workspace::new(&m),
        coeffs(0.0, 0.0, 0.0, 1.0, 0.0),
    );
    let n_dof = m.n_dof();
    let perturb = |s: &State, j: usize, e: f64| {
        let mut out = s.clone();
        out.lambda[j - n_dof] += e;
        out
    };
    check(
        &m,
        "multipliers (dF/dlambda)",
        &a,
        &perturb,
        n_dof..m.n_unknowns(),
        1.0,
    );
}
