//! Analytic (dual-number) Jacobians of every coupling and of the ball-bearing element
//! against central finite differences of the residual, at generic perturbed, moving
//! states (the method of `tests/jacobians.rs`).

use driveline::assembly::{JacobianRequest, Workspace, assemble};
use driveline::elements::bearing::ball_element::BallBearingElement;
use driveline::elements::bearing::hertz_ball::BallBearing;
use driveline::elements::coupling::MancusoParams;
use driveline::elements::coupling::diaphragm::{DiaphragmCoupling, DiaphragmPlate};
use driveline::elements::coupling::disc::DiscCoupling;
use driveline::elements::coupling::flexible::FlexibleCoupling;
use driveline::elements::coupling::fluid::{FluidCoupling, SpeedSource};
use driveline::elements::coupling::gear::GearCoupling;
use driveline::math::table::Table;
use driveline::model::Coefficients;
use driveline::model::retract::retract;
use driveline::prelude::*;
use nalgebra::{UnitQuaternion, Vector3};

fn bodies(b: &mut ModelBuilder) {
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
    let at = |n: &str, body: &str, p: [f64; 3]| {
        Marker::new(n, body).global_pose(nalgebra::Isometry3::from_parts(
            Vector3::from(p).into(),
            rot,
        ))
    };
    b.add_marker(at("g1", "ground", [0.1, 0.25, -0.1]));
    b.add_marker(at("b1a", "b1", [0.1, 0.25, -0.1]));
    b.add_marker(at("b1b", "b1", [0.5, 0.0, 0.1]));
    b.add_marker(at("b2a", "b2", [0.5, 0.0, 0.1]));
}

const COUPLINGS: [&str; 7] = [
    "flex",
    "gear_sliding",
    "gear_locked",
    "disc",
    "diaphragm",
    "fluid_in",
    "fluid_slip",
];

/// The model with every coupling, or only the one named.
fn coupling_model(only: Option<&str>) -> Model {
    let mut all = ModelBuilder::new();
    bodies(&mut all);
    let mut b = Filter { b: all, only };
    b.add_connector(
        FlexibleCoupling::new("flex", "b1b", "b2a")
            .axial(2e5, 30.0)
            .radial(1e6, 50.0)
            .bending(2e3, 2.0)
            .torsion(1.7e4, 3.0),
    );
    let mp = MancusoParams {
        mu: 0.12,
        pitch_radius: 0.08,
        contact_angle: 0.6,
        crown_radius: 0.4,
    };
    // sliding teeth (capacity far below the spring force of the perturbed state)
    b.add_connector(
        GearCoupling::new("gear_sliding", "b1b", "b2a")
            .radial(1e7, 20.0)
            .bending(3e3, 1.0)
            .torsion(4e5, 10.0, 0.03, 2e-3)
            .axial_friction(1e8, 0.1, 0.08, 0.35, 5.0)
            .mancuso(mp, 0.01),
    );
    // locked teeth (capacity far above)
    b.add_connector(
        GearCoupling::new("gear_locked", "g1", "b1a")
            .radial(1e7, 20.0)
            .bending(3e3, 1.0)
            .torsion(4e5, 10.0, 0.0, 0.0)
            .axial_friction(1e6, 0.1, 0.08, 0.35, 1e9)
            .axial_damping(40.0)
            .mancuso(mp, 0.01),
    );
    let curve = Table::new(
        vec![-0.04, -0.01, 0.0, 0.01, 0.04],
        vec![-9e3, -1e3, 0.0, 1e3, 9e3],
    )
    .unwrap();
    b.add_connector(
        DiscCoupling::new("disc", "b1b", "b2a", curve)
            .axial_damping(20.0)
            .radial(5e5, 1.0)
            .bending(1e3, 0.5)
            .torsion(2e4, 1.0),
    );
    let plate = DiaphragmPlate {
        outer_radius: 0.12,
        hub_radius: 0.04,
        thickness: 1.5e-3,
        youngs_modulus: 200e9,
        poisson: 0.3,
    };
    let ks = Table::new(vec![0.0, 1.0, 3.0, 10.0], vec![1e5, 1.2e5, 2e5, 6e5]).unwrap();
    b.add_connector(
        DiaphragmCoupling::from_plate("diaphragm", "g1", "b1a", &plate)
            .unwrap()
            .axial_speed_table(ks, 15.0)
            .radial(4e5, 2.0)
            .bending_damping(0.3)
            .torsion(3e4, 2.0),
    );
    let kt = Table::new(vec![0.0, 2.0, 5.0], vec![1e4, 2e4, 3e4]).unwrap();
    let ct = Table::new(vec![0.0, 2.0, 5.0], vec![30.0, 20.0, 12.0]).unwrap();
    b.add_connector(FluidCoupling::new(
        "fluid_in",
        "b1b",
        "b2a",
        kt.clone(),
        ct.clone(),
        SpeedSource::Input,
        1.5,
    ));
    b.add_connector(FluidCoupling::new(
        "fluid_slip",
        "g1",
        "b1a",
        kt,
        ct,
        SpeedSource::Slip,
        0.0,
    ));
    b.b.compile().unwrap()
}

struct Filter<'a> {
    b: ModelBuilder,
    only: Option<&'a str>,
}

impl Filter<'_> {
    fn add_connector<C: Connector>(&mut self, c: C) {
        if self.only.is_none_or(|o| o == c.name()) {
            self.b.add_connector(c);
        }
    }
}

fn bearing_model() -> Model {
    let mut b = ModelBuilder::new();
    bodies(&mut b);
    b.add_connector(
        BallBearingElement::new("bb1", "g1", "b1a", BallBearing::uuv_table1(1).unwrap())
            .damping(300.0),
    );
    b.add_connector(
        BallBearingElement::new("bb3", "b1b", "b2a", BallBearing::uuv_table1(3).unwrap())
            .cage_angle(0.1),
    );
    b.compile().unwrap()
}

/// Perturb from the assembled configuration by `scale` (m and rad), move and load it.
fn perturbed_state(model: &Model, scale: f64, shift: &[f64]) -> State {
    let mut s = State::initial(model);
    s.t = 0.37;
    let dq: Vec<f64> = (0..model.n_dof())
        .map(|i| scale * ((i as f64 * 1.7).sin()) + shift.get(i).copied().unwrap_or(0.0))
        .collect();
    let s0 = s.clone();
    retract(model, &s0, &dq, &mut s);
    for i in 0..model.n_dof() {
        s.v[i] = 2.0 * ((i as f64 * 0.9 + 0.3).cos());
        s.vdot[i] = 5.0 * ((i as f64 * 1.3 + 0.1).sin());
    }
    s
}

fn residual(model: &Model, s: &State, ws: &mut Workspace) -> Vec<f64> {
    let mut f = vec![0.0; model.n_dof()];
    let mut p = vec![0.0; model.n_multipliers()];
    assemble(model, &model.params(), s, ws, &mut f, &mut p, None);
    f
}

fn dense(model: &Model, s: &State, c: Coefficients) -> Vec<Vec<f64>> {
    let mut ws = Workspace::new(model);
    let n = model.n_unknowns();
    let mut values = vec![0.0; model.pattern().nnz()];
    let mut f = vec![0.0; model.n_dof()];
    let mut p = vec![0.0; model.n_multipliers()];
    assemble(
        model,
        &model.params(),
        s,
        &mut ws,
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

/// Central differences of -F against the analytic block; tolerance 1e-7 of the row's
/// largest entry plus 1e-6 relative (truncation eps^2 f''' and cancellation 1e-16 |F|/eps
/// both lie below; a missing geometric term is >= 1e-4 of its row).
fn check(
    model: &Model,
    s: &State,
    name: &str,
    a: &[Vec<f64>],
    perturb: &dyn Fn(&State, usize, f64) -> State,
    eps: f64,
) {
    let mut ws = Workspace::new(model);
    let n = model.n_dof();
    let row_scale: Vec<f64> = a
        .iter()
        .map(|r| r[..n].iter().fold(0.0f64, |m, v| m.max(v.abs())))
        .collect();
    let mut worst: f64 = 0.0;
    for j in 0..n {
        let rp = residual(model, &perturb(s, j, eps), &mut ws);
        let rm = residual(model, &perturb(s, j, -eps), &mut ws);
        for i in 0..n {
            let fd = -(rp[i] - rm[i]) / (2.0 * eps);
            let err = (fd - a[i][j]).abs();
            let tol = 1e-7 * row_scale[i] + 1e-6 * fd.abs() + 1e-9;
            assert!(
                err <= tol,
                "{name}: row {i} ({}) col {j} ({}): analytic {:.9e} vs finite difference {fd:.9e}",
                model.describe_unknown(i),
                model.describe_unknown(j),
                a[i][j]
            );
            worst = worst.max(err / row_scale[i].max(1e-300));
        }
    }
    eprintln!("{name}: largest error / largest entry of its row = {worst:.2e}");
}

fn run_all(model: &Model, s: &State, label: &str, eps_q: f64) {
    let k = dense(
        model,
        s,
        Coefficients {
            mass: 0.0,
            damping: 0.0,
            stiffness: 1.0,
            multiplier: 0.0,
            constraint: 0.0,
        },
    );
    let pq = |st: &State, j: usize, e: f64| {
        let mut dq = vec![0.0; model.n_dof()];
        dq[j] = e;
        let mut out = st.clone();
        retract(model, st, &dq, &mut out);
        out
    };
    check(model, s, &format!("{label} stiffness"), &k, &pq, eps_q);
    let c = dense(
        model,
        s,
        Coefficients {
            mass: 0.0,
            damping: 1.0,
            stiffness: 0.0,
            multiplier: 0.0,
            constraint: 0.0,
        },
    );
    let pv = |st: &State, j: usize, e: f64| {
        let mut out = st.clone();
        out.v[j] += e;
        out
    };
    // forces are nearly linear in the velocities, and the residual holds elastic forces
    // 1e4 times the damping ones: a larger step keeps the cancellation (|F| 1e-16 / eps)
    // below the tolerance while truncation (eps^2 f''') stays negligible
    check(model, s, &format!("{label} damping"), &c, &pv, 1e-4);
}

#[test]
fn couplings_match_finite_differences() {
    let m = coupling_model(None);
    let s = perturbed_state(&m, 0.02, &[]);
    // the two gear couplings must be in the intended friction states
    let slide = m
        .element_output(&m.params(), "gear_sliding", "sliding", &s)
        .unwrap();
    let lock = m
        .element_output(&m.params(), "gear_locked", "sliding", &s)
        .unwrap();
    assert_eq!((slide, lock), (1.0, 0.0));
    // one element at a time, so a failure names it
    for name in COUPLINGS {
        let m = coupling_model(Some(name));
        run_all(&m, &s, name, 1e-6);
    }
}

#[test]
fn ball_bearings_match_finite_differences() {
    let m = bearing_model();
    // micrometre displacements (a few balls in contact) and milliradian tilts: shift b1
    // 40 um radially so that bearing #1 is loaded, b2 relative to b1 likewise
    let mut shift = vec![0.0; m.n_dof()];
    shift[1] = 40e-6;
    shift[8] = -35e-6;
    let s = perturbed_state(&m, 4e-6, &shift);
    for name in ["bb1", "bb3"] {
        let n = m
            .element_output(&m.params(), name, "loaded_balls", &s)
            .unwrap();
        eprintln!("{name}: {n} balls loaded");
        assert!(n >= 3.0, "{name} must carry load on several balls");
    }
    // eps 1e-9 m: the displacements are ~1e-5 m; Hertz curvature scales as delta^-0.5
    run_all(&m, &s, "ball bearings", 1e-8);
}
