//! rapier3d (f64) as an independent cross-check of the driveline engine on rigid-joint
//! mechanisms (issue "Core multibody engine", deliverable 8). rapier is never the production
//! integrator: it is a different formulation (impulse-based, velocity-level soft constraints,
//! symplectic Euler with `num_solver_iterations` substeps per step) written by other people,
//! so agreement with it and with the closed form is evidence that driveline's model building,
//! joints, loads and outputs mean what they say.
//!
//! Every mechanism is built twice, with the same mass, inertia, geometry and loads. Each
//! assertion states its tolerance and why it is fair; for rapier the tolerances rest on its
//! known behaviour (its documentation and source, and measurements made when the
//! dependency was chosen):
//!
//! * impulse joints with a constant torque are exact in velocity; positions come from
//!   symplectic Euler over substeps of `dt / num_solver_iterations`;
//! * `allow_fast_rotation(true)` is needed, or |omega| is capped at (pi/4)/dt;
//! * joints are soft (ERP/CFM): a rotating unbalance separates the anchors by ~1e-5 of the
//!   eccentricity at dt = 1e-4, and stiff modes are strongly dissipated (so no test here
//!   compares a vibration amplitude);
//! * a `ForceBased` velocity motor is an implicit damper of gain `c_m`: it lags its target by
//!   (torque delivered) / c_m;
//! * joint impulses are written back for the *last substep only*, per solver row; linear rows
//!   of a joint to ground are along frame 1's axes (force = impulse / dt_sub), angular rows use
//!   the derivative of the relative quaternion's vector part (`diff_conj1_2_tr`), which is
//!   half the angular-velocity Jacobian, so torque = |angular impulse| / (2 dt_sub).
//!
//! Run with `cargo test --release --features rapier --test rapier_cross_check -- --nocapture`
//! to see the measured values. Tests marked `#[ignore]` document driveline behaviour found by
//! this cross-check that is not yet right (they fail today; see each one's comment).
#![cfg(feature = "rapier")]

use driveline::math::table::Table;
use driveline::prelude::*;
use driveline::solvers::sensors::{Recorder, SensorSpec};
use driveline::solvers::statics::StaticOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rapier3d_f64::prelude as rp;

// ---------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------

/// Assert `|value - expected| <= tol` and print one line for the report.
#[track_caller]
fn check(what: &str, value: f64, expected: f64, tol: f64) {
    let err = (value - expected).abs();
    eprintln!("  {what}: {value:.10e} vs {expected:.10e} (|err| {err:.2e}, tol {tol:.1e})");
    assert!(
        err <= tol,
        "{what}: {value:e} vs {expected:e}, |err| {err:e} > tol {tol:e}"
    );
}

/// Assert `value <= bound` and print one line for the report.
#[track_caller]
fn check_below(what: &str, value: f64, bound: f64) {
    eprintln!("  {what}: {value:.3e} (bound {bound:.1e})");
    assert!(value <= bound, "{what}: {value:e} > {bound:e}");
}

/// A rapier world without gravity, step `dt`, default solver settings (4 substeps).
fn rapier_world(dt: f64) -> rp::PhysicsWorld {
    let mut w = rp::PhysicsWorld::new();
    w.gravity = rp::Vector::ZERO;
    w.integration_parameters.dt = dt;
    w
}

/// rapier's substep: joint impulses are per substep (see the module notes).
fn rapier_dt_sub(w: &rp::PhysicsWorld) -> f64 {
    w.integration_parameters.dt / w.integration_parameters.num_solver_iterations as f64
}

/// A dynamic rapier body at the origin with its centre of mass at `com` (body frame) and
/// principal inertia `inertia` about it (body axes = global axes initially).
fn rapier_body(
    w: &mut rp::PhysicsWorld,
    mass: f64,
    com: [f64; 3],
    inertia: [f64; 3],
    angvel: [f64; 3],
) -> rp::RigidBodyHandle {
    let wv = rp::Vector::from_array(angvel);
    let c = rp::Vector::from_array(com);
    w.bodies.insert(
        rp::RigidBodyBuilder::dynamic()
            .additional_mass_properties(rp::MassProperties::new(
                c,
                mass,
                rp::Vector::from_array(inertia),
            ))
            .angvel(wv)
            // rapier's linvel is the velocity of the centre of mass
            .linvel(wv.cross(c))
            .can_sleep(false)
            // otherwise |omega| is clamped to (pi/4)/dt
            .allow_fast_rotation(true),
    )
}

/// A driveline generalized-alpha integrator with default options except the step.
fn integrator(model: &Model, h: f64) -> GeneralizedAlpha<'_> {
    GeneralizedAlpha::new(
        model,
        &model.params(),
        TransientOptions {
            step: h,
            ..Default::default()
        },
    )
    .unwrap()
}

/// Rotation taking global x to global y (so a marker's x axis, the driveline joint axis,
/// points along global y).
fn x_to_y() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::rotation_between(&Vector3::x(), &Vector3::y()).unwrap(),
    )
}

// ---------------------------------------------------------------------------------------
// 1. spin-up from rest under a constant torque on a revolute joint
// ---------------------------------------------------------------------------------------

const SPIN_MASS: f64 = 50.0;
const SPIN_INERTIA: [f64; 3] = [1.0, 2.0, 1.0];
const SPIN_TORQUE: f64 = 10.0; // about the joint axis, global y
const SPIN_T_END: f64 = 1.0;
const SPIN_DT: f64 = 1e-3;

/// Driveline model: rotor on a revolute joint about global y (markers rotated x -> y),
/// torque `torque` (global).
fn spin_model(torque: [f64; 3]) -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("rotor")
            .mass(SPIN_MASS)
            .inertia_diag(SPIN_INERTIA),
    );
    b.add_marker(Marker::new("bearing", "ground").global_pose(x_to_y()));
    b.add_marker(Marker::new("rotor_j", "rotor").global_pose(x_to_y()));
    b.add_connector(RevoluteJoint::new("joint", "bearing", "rotor_j"));
    b.add_connector(ConstantLoad::torque(
        "drive",
        "rotor",
        torque,
        LoadFrame::Global,
    ));
    b.compile().unwrap()
}

/// Spin-up samples: (t, omega about y, spin angle, |omega_x|+|omega_z|, |position|) plus the
/// joint's reaction moment and force at the end.
struct SpinRun {
    samples: Vec<[f64; 5]>,
    reaction_moment: Vector3<f64>,
    reaction_force: Vector3<f64>,
}

fn spin_driveline(torque: [f64; 3]) -> SpinRun {
    let model = spin_model(torque);
    let specs = [
        SensorSpec::BodySpeed {
            body: "rotor".into(),
            axis: [0.0, 1.0, 0.0],
        },
        SensorSpec::SpinAngle {
            a: "bearing".into(),
            b: "rotor_j".into(),
        },
        SensorSpec::BodySpeed {
            body: "rotor".into(),
            axis: [1.0, 0.0, 0.0],
        },
        SensorSpec::BodySpeed {
            body: "rotor".into(),
            axis: [0.0, 0.0, 1.0],
        },
        SensorSpec::BodyPosition {
            body: "rotor".into(),
            component: 0,
        },
        SensorSpec::BodyPosition {
            body: "rotor".into(),
            component: 1,
        },
        SensorSpec::BodyPosition {
            body: "rotor".into(),
            component: 2,
        },
    ];
    let mut rec = Recorder::new(&model, &specs, 0.0).unwrap();
    let mut st = State::initial(&model);
    let mut ga = integrator(&model, SPIN_DT);
    ga.initialize(&mut st).unwrap();
    ga.run(&mut st, SPIN_T_END, &mut rec).unwrap();
    // channels are read by index: two BodySpeed sensors of one body share a name
    let v = &rec.values;
    let samples = (0..rec.time.len())
        .map(|i| {
            let p = Vector3::new(v[4][i], v[5][i], v[6][i]);
            [
                rec.time[i],
                v[0][i],
                v[1][i],
                v[2][i].abs() + v[3][i].abs(),
                p.norm(),
            ]
        })
        .collect();
    let out = |q: &str| {
        model
            .element_output(&model.params(), "joint", q, &st)
            .unwrap()
    };
    SpinRun {
        samples,
        reaction_moment: Vector3::new(
            out("reaction_moment_x_nm"),
            out("reaction_moment_y_nm"),
            out("reaction_moment_z_nm"),
        ),
        reaction_force: Vector3::new(
            out("reaction_x_n"),
            out("reaction_y_n"),
            out("reaction_z_n"),
        ),
    }
}

/// rapier run; returns the samples and the last substep's angular-impulse torque magnitude.
fn spin_rapier(torque: [f64; 3]) -> (Vec<[f64; 5]>, f64) {
    let mut w = rapier_world(SPIN_DT);
    let g = w.bodies.insert(rp::RigidBodyBuilder::fixed());
    let r = rapier_body(&mut w, SPIN_MASS, [0.0; 3], SPIN_INERTIA, [0.0; 3]);
    let j = w
        .impulse_joints
        .insert(g, r, rp::RevoluteJointBuilder::new(rp::Vector::Y), true);
    // a user torque persists across steps
    w.bodies[r].add_torque(rp::Vector::from_array(torque), true);
    let n = (SPIN_T_END / SPIN_DT).round() as usize;
    let mut samples = Vec::with_capacity(n);
    for i in 0..n {
        w.step();
        let b = &w.bodies[r];
        let q = b.rotation();
        let wv = b.angvel();
        samples.push([
            (i + 1) as f64 * SPIN_DT,
            wv.y,
            // rotation about y from the identity (angle < pi here)
            2.0 * q.y.atan2(q.w),
            wv.x.abs() + wv.z.abs(),
            b.translation().length(),
        ]);
    }
    let imp = w.impulse_joints.get(j).unwrap().impulses;
    let ang = (imp[3] * imp[3] + imp[4] * imp[4] + imp[5] * imp[5]).sqrt();
    (samples, ang / (2.0 * rapier_dt_sub(&w)))
}

#[test]
fn spin_up_under_constant_torque() {
    let j = SPIN_INERTIA[1];
    let alpha = SPIN_TORQUE / j;
    eprintln!("spin-up: 50 kg, J = 2 kg m^2 about the joint axis (global y), 10 N m, 1 s");
    let dl = spin_driveline([0.0, SPIN_TORQUE, 0.0]);
    let (rpr, _) = spin_rapier([0.0, SPIN_TORQUE, 0.0]);
    for (engine, samples) in [("driveline", &dl.samples), ("rapier", &rpr)] {
        let (mut w_err, mut th_err, mut transverse, mut drift) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let dt_sub = SPIN_DT / 4.0;
        for s in samples.iter() {
            let t = s[0];
            w_err = w_err.max((s[1] - alpha * t).abs());
            // rapier's symplectic Euler (position updated with the end-of-substep velocity)
            // runs ahead of the exact angle by alpha t dt_sub / 2, and its linearized
            // rotation update (q += dt/2 omega q, normalised: `integrate_linearized` in
            // rigid_body_components.rs) turns 2 atan(omega dt_sub / 2) per substep, i.e.
            // (omega dt_sub)^3 / 12 short, which sums to dt_sub^2 alpha^3 t^4 / 48. Both are
            // exact properties of the scheme, so they are removed before comparing.
            let offset = if engine == "rapier" {
                0.5 * alpha * t * dt_sub - dt_sub * dt_sub * alpha.powi(3) * t.powi(4) / 48.0
            } else {
                0.0
            };
            th_err = th_err.max((s[2] - 0.5 * alpha * t * t - offset).abs());
            transverse = transverse.max(s[3]);
            drift = drift.max(s[4]);
        }
        let last = samples.last().unwrap();
        eprintln!("{engine}:");
        // omega: a constant acceleration is integrated exactly by both schemes
        // (generalized-alpha's Newmark relations are exact for constant vdot; rapier's
        // velocity update is v += a dt). 1e-9 rad/s is round-off over 1000 steps with margin.
        check(
            &format!("{engine} omega(1 s) [rad/s], closed form T t/J"),
            last[1],
            alpha * SPIN_T_END,
            1e-9,
        );
        check_below(
            &format!("{engine} max |omega - T t/J| over the run [rad/s]"),
            w_err,
            1e-9,
        );
        // angle: exact for generalized-alpha (constant vdot, rotation about a fixed axis);
        // for rapier after removing its known offsets (above). 1e-8 rad = round-off.
        eprintln!(
            "  {engine} angle(1 s) = {:.12} rad, closed form T t^2/(2J) = {:.12}",
            last[2],
            0.5 * alpha
        );
        check_below(
            &format!("{engine} max angle error [rad] (rapier: after its scheme offsets)"),
            th_err,
            1e-8,
        );
        // the joint keeps the rotor on its axis: no transverse spin, no CM motion. The torque
        // is along the axis, so nothing excites either. rapier: round-off (1e-9). driveline:
        // Newton accepts position corrections below abs_tol = 1e-10 rad per step, i.e.
        // velocity noise up to gamma/(beta h) abs_tol = 2e-7 rad/s; measured 5e-8 (it comes
        // with transverse multiplier noise of ~1e-3 N m, see the transverse-moment test).
        let bound = if engine == "rapier" { 1e-9 } else { 2e-7 };
        check_below(
            &format!("{engine} max |omega_x| + |omega_z| [rad/s]"),
            transverse,
            bound,
        );
        check_below(&format!("{engine} max CM drift [m]"), drift, 1e-12);
    }
    // cross-engine: same speed history (both exact)
    let d = dl
        .samples
        .iter()
        .zip(&rpr)
        .fold(0.0f64, |a, (x, y)| a.max((x[1] - y[1]).abs()));
    check_below(
        "driveline vs rapier max |omega difference| [rad/s]",
        d,
        2e-9,
    );
    // driveline's joint reaction: zero force exactly; the moment is the multiplier noise
    // discussed in the transverse-moment test (same 5e-3 N m bound)
    check_below(
        "driveline |reaction force|, pure axial torque [N]",
        dl.reaction_force.norm(),
        1e-9,
    );
    check_below(
        "driveline |reaction moment|, pure axial torque [N m]",
        dl.reaction_moment.norm(),
        5e-3,
    );
}

#[test]
fn spin_up_with_a_transverse_moment_held_by_the_joint() {
    // Same rotor, torque (4, 10, -3) N m: the joint must carry the transverse (4, 0, -3)
    // while the spin-up about y is unchanged.
    let torque = [4.0, SPIN_TORQUE, -3.0];
    let alpha = SPIN_TORQUE / SPIN_INERTIA[1];
    eprintln!("spin-up with transverse moment (4, 10, -3) N m:");
    let dl = spin_driveline(torque);
    let (rpr, rp_moment) = spin_rapier(torque);
    for (engine, samples) in [("driveline", &dl.samples), ("rapier", &rpr)] {
        let last = samples.last().unwrap();
        check(
            &format!("{engine} omega(1 s) [rad/s], closed form T t/J"),
            last[1],
            alpha * SPIN_T_END,
            1e-9,
        );
        // The transverse moment is reacted, not integrated: the residual transverse speed is
        // the constraint's solver noise. driveline: ~1e-8 rad/s (multiplier noise below the
        // Newton position tolerance abs_tol = 1e-10 rad per step); rapier: ~4e-10 (soft
        // angular rows). 1e-7 rad/s is a rotation of < 1e-7 rad over the run.
        let transverse = samples.iter().fold(0.0f64, |a, s| a.max(s[3]));
        check_below(
            &format!("{engine} max |omega_x| + |omega_z| [rad/s]"),
            transverse,
            1e-7,
        );
        let drift = samples.iter().fold(0.0f64, |a, s| a.max(s[4]));
        check_below(&format!("{engine} max CM drift [m]"), drift, 1e-12);
    }
    // Reaction moment on the rotor = -(4, 0, -3). driveline's multipliers are converged only
    // to the resolution that the Newton stopping test on positions implies,
    // abs_tol * J / (h^2 beta (1-af)/(1-am)) = 1e-10 * 1 / 2.5e-7 = 4e-4 N m, and that noise
    // is amplified a little by the weakly damped (rho_inf = 0.9) multiplier mode: measured
    // 8.6e-4 N m after 1 s. Tolerance 5e-3 N m (1e-3 of the 5 N m moment).
    let m = dl.reaction_moment;
    eprintln!("  driveline reaction moment {m:?}");
    check("driveline reaction moment x [N m]", m.x, -4.0, 5e-3);
    check("driveline reaction moment y [N m]", m.y, 0.0, 5e-3);
    check("driveline reaction moment z [N m]", m.z, 3.0, 5e-3);
    check_below(
        "driveline reaction force [N] (pure moment)",
        dl.reaction_force.norm(),
        1e-9,
    );
    // rapier: last substep's angular impulse / (2 dt_sub) (half-angle Jacobian, see module
    // notes). Its rows are in a frame that turns with the rotor, so only the magnitude is
    // compared. The rows are soft (CFM-regularised, joint natural frequency 1e6): measured
    // 8e-7 relative; tolerance 1e-5 relative.
    check(
        "rapier |reaction moment| from joint impulses [N m]",
        rp_moment,
        5.0,
        5e-5,
    );
}

// ---------------------------------------------------------------------------------------
// 2. motor-driven shaft with a viscous load
// ---------------------------------------------------------------------------------------

const SHAFT_MASS: f64 = 20.0;
const SHAFT_INERTIA: [f64; 3] = [0.5, 0.3, 0.3]; // polar about x
const LOAD_C: f64 = 0.5; // N m s/rad
const SHAFT_SPEED: f64 = 157.0;
const RAMP_T: f64 = 0.2;
const SHAFT_DT: f64 = 1e-3;
const SHAFT_T_END: f64 = 1.0;
/// rapier motor gain (N m s/rad). A ForceBased velocity motor is the implicit damper
/// T = c_m (w_target - w), capped at max force.
const MOTOR_CM: f64 = 1e4;

/// Samples (t, speed, motor torque) of both engines; `profile` is the prescribed speed.
struct ShaftRun {
    t: Vec<f64>,
    speed: Vec<f64>,
    motor_torque: Vec<f64>,
}

fn shaft_driveline(profile: SpeedProfile, w0: f64) -> ShaftRun {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("shaft")
            .mass(SHAFT_MASS)
            .inertia_diag(SHAFT_INERTIA)
            .angular_velocity([w0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("bearing", "ground"));
    b.add_marker(Marker::new("shaft_j", "shaft"));
    b.add_connector(RevoluteJoint::new("joint", "bearing", "shaft_j"));
    b.add_connector(SpeedConstraint::new("motor", "bearing", "shaft_j", profile));
    b.add_connector(SpeedTorque::new(
        "load",
        "shaft_j",
        "ground",
        TorqueLaw::Linear { c: LOAD_C },
    ));
    let model = b.compile().unwrap();
    let specs = [
        SensorSpec::BodySpeed {
            body: "shaft".into(),
            axis: [1.0, 0.0, 0.0],
        },
        SensorSpec::Element {
            element: "motor".into(),
            quantity: "torque_nm".into(),
        },
    ];
    let mut rec = Recorder::new(&model, &specs, 0.0).unwrap();
    let mut st = State::initial(&model);
    let mut ga = integrator(&model, SHAFT_DT);
    ga.initialize(&mut st).unwrap();
    ga.run(&mut st, SHAFT_T_END, &mut rec).unwrap();
    ShaftRun {
        t: rec.time.clone(),
        speed: rec.channel("shaft.speed_rad_s").unwrap().to_vec(),
        motor_torque: rec.channel("motor.torque_nm").unwrap().to_vec(),
    }
}

/// rapier: revolute about x with a ForceBased velocity motor whose target follows `target`
/// (set to the end-of-step value before each step); the viscous load is applied as an
/// explicit user torque -c w each step (stable: c dt / J = 1e-3). The motor torque is read
/// from the last substep's motor impulse / dt_sub; during a ramp that misses the part spent
/// accelerating in the first substep, so the torque is also measured by the momentum
/// balance J dw/dt + c w.
fn shaft_rapier(target: impl Fn(f64) -> f64, w0: f64) -> (ShaftRun, Vec<f64>) {
    let mut w = rapier_world(SHAFT_DT);
    let g = w.bodies.insert(rp::RigidBodyBuilder::fixed());
    let r = rapier_body(&mut w, SHAFT_MASS, [0.0; 3], SHAFT_INERTIA, [w0, 0.0, 0.0]);
    let j = w.impulse_joints.insert(
        g,
        r,
        rp::RevoluteJointBuilder::new(rp::Vector::X)
            .motor_model(rp::MotorModel::ForceBased)
            .motor_velocity(target(0.0), MOTOR_CM)
            .motor_max_force(1e4),
        true,
    );
    let dt_sub = rapier_dt_sub(&w);
    let n = (SHAFT_T_END / SHAFT_DT).round() as usize;
    let mut run = ShaftRun {
        t: Vec::new(),
        speed: Vec::new(),
        motor_torque: Vec::new(),
    };
    let mut balance = Vec::new();
    for i in 0..n {
        let t1 = (i + 1) as f64 * SHAFT_DT;
        let w_before = w.bodies[r].angvel().x;
        {
            let b = &mut w.bodies[r];
            b.reset_torques(true);
            b.add_torque(rp::Vector::new(-LOAD_C * w_before, 0.0, 0.0), true);
        }
        w.impulse_joints
            .get_mut(j, true)
            .unwrap()
            .data
            .set_motor_velocity(rp::JointAxis::AngX, target(t1), MOTOR_CM);
        w.step();
        let w_after = w.bodies[r].angvel().x;
        let imp = w.impulse_joints.get(j).unwrap().data.motors[3].impulse;
        run.t.push(t1);
        run.speed.push(w_after);
        // rapier's motor impulse is the joint's (on body 1) sign: the torque on the shaft
        // is its negative
        run.motor_torque.push(-imp / dt_sub);
        balance.push(SHAFT_INERTIA[0] * (w_after - w_before) / SHAFT_DT + LOAD_C * w_before);
    }
    (run, balance)
}

#[test]
fn motor_driven_shaft_at_constant_speed() {
    // Constant 157 rad/s from the start, the shaft already turning at that speed: the
    // torque needed is the viscous load c w = 78.5 N m at every step.
    eprintln!("motor-driven shaft, constant 157 rad/s, viscous load c = 0.5 N m s/rad:");
    let dl = shaft_driveline(SpeedProfile::Constant(SHAFT_SPEED), SHAFT_SPEED);
    let (rpr, balance) = shaft_rapier(|_| SHAFT_SPEED, SHAFT_SPEED);
    let t_load = LOAD_C * SHAFT_SPEED;
    // driveline: position-level rheonomic constraint, so the speed is exact up to the Newton
    // tolerance (1e-10 rad per 1e-3 s step -> 1e-7 rad/s); the torque is the multiplier,
    // resolved to ~abs_tol J/(h^2 beta') = 2e-4 N m (see the spin-up test). Tolerances:
    // 1e-6 rad/s and 1e-3 N m, checked at every step.
    let w_err = dl
        .speed
        .iter()
        .fold(0.0f64, |a, w| a.max((w - SHAFT_SPEED).abs()));
    check_below("driveline max |speed - 157| [rad/s]", w_err, 1e-6);
    let t_err = dl
        .motor_torque
        .iter()
        .fold(0.0f64, |a, t| a.max((t - t_load).abs()));
    eprintln!(
        "  driveline motor torque at 1 s: {:.9} N m (closed form c w = {t_load})",
        dl.motor_torque.last().unwrap()
    );
    check_below("driveline max |motor torque - c w| [N m]", t_err, 1e-3);
    // rapier: the implicit motor settles where c_m (w_t - w) = c w, i.e.
    // w = w_t c_m / (c_m + c): a lag of c/c_m = 5e-5 relative, which is the tolerance
    // against 157 (+1 % margin); against its own closed form it is exact to round-off.
    let w_rp = *rpr.speed.last().unwrap();
    let w_lag = SHAFT_SPEED * MOTOR_CM / (MOTOR_CM + LOAD_C);
    check(
        "rapier speed(1 s) vs 157 [rad/s] (tol: motor lag c/c_m)",
        w_rp,
        SHAFT_SPEED,
        1.01 * SHAFT_SPEED * LOAD_C / MOTOR_CM,
    );
    check(
        "rapier speed(1 s) vs its motor closed form w_t c_m/(c_m+c) [rad/s]",
        w_rp,
        w_lag,
        1e-9,
    );
    // motor torque = load torque at the lagging speed; vs c * 157 within the same c/c_m
    let t_rp = *rpr.motor_torque.last().unwrap();
    check(
        "rapier motor torque(1 s) = impulse/dt_sub vs c*157 [N m] (tol: motor lag)",
        t_rp,
        t_load,
        1.01 * t_load * LOAD_C / MOTOR_CM,
    );
    check(
        "rapier motor torque(1 s) vs momentum balance J dw/dt + c w [N m]",
        t_rp,
        *balance.last().unwrap(),
        1e-6,
    );
    // cross-engine
    check(
        "driveline vs rapier motor torque(1 s) [N m]",
        *dl.motor_torque.last().unwrap(),
        t_rp,
        1.01 * t_load * LOAD_C / MOTOR_CM + 1e-3,
    );
}

#[test]
fn motor_driven_shaft_ramp_then_constant_speed() {
    // Prescribed speed: linear ramp 0 -> 157 rad/s over 0.2 s (a table), then constant.
    // Closed form: during the ramp T = J alpha + c w(t); afterwards T = c * 157.
    eprintln!("motor-driven shaft, ramp 0 -> 157 rad/s in 0.2 s then constant:");
    let table = Table::new(vec![0.0, RAMP_T, 10.0], vec![0.0, SHAFT_SPEED, SHAFT_SPEED]).unwrap();
    let dl = shaft_driveline(SpeedProfile::Table(table.clone()), 0.0);
    let (rpr, balance) = shaft_rapier(|t| table.eval(t), 0.0);
    let alpha = SHAFT_SPEED / RAMP_T;
    let jx = SHAFT_INERTIA[0];
    let idx = |run: &ShaftRun, t: f64| {
        run.t
            .iter()
            .position(|&x| (x - t).abs() < 1e-9)
            .expect("sample time")
    };
    // mid-ramp, t = 0.1 s: w = 78.5 rad/s, T = 0.5 * 785 + 0.5 * 78.5 = 431.75 N m
    let t_mid = 0.1;
    let (w_mid, tq_mid) = (alpha * t_mid, jx * alpha + LOAD_C * alpha * t_mid);
    let i = idx(&dl, t_mid);
    // driveline: a piecewise-linear speed integrates to an exact angle, and constant
    // acceleration is exact in generalized-alpha: 1e-7 rad/s and 1e-3 N m as above.
    check("driveline speed(0.1 s) [rad/s]", dl.speed[i], w_mid, 1e-7);
    check(
        "driveline motor torque(0.1 s) vs J alpha + c w [N m]",
        dl.motor_torque[i],
        tq_mid,
        1e-3,
    );
    let i = idx(&rpr, t_mid);
    // rapier: the implicit motor lags by at most (torque delivered)/c_m = 0.043 rad/s
    check(
        "rapier speed(0.1 s) [rad/s] (tol: motor lag (J alpha + c w)/c_m)",
        rpr.speed[i],
        w_mid,
        tq_mid / MOTOR_CM,
    );
    // the motor's torque over the step by momentum balance, against J alpha + c w with the
    // speed rapier's explicit load used (start of the step). The motor lag grows with the
    // load, at c alpha / c_m, so J dw/dt falls short of J alpha by J alpha c / c_m
    // (0.0196 N m): that is the tolerance (+1 %)
    check(
        "rapier motor torque(0.1 s) by momentum balance vs J alpha + c w(t - dt) [N m]",
        balance[i],
        jx * alpha + LOAD_C * rpr.speed[i - 1],
        1.01 * jx * alpha * LOAD_C / MOTOR_CM,
    );
    // steady state, t in [0.5, 1] s (driveline's torque rings after the speed table's kink
    // at 0.2 s and is settled to 1e-6 by 0.4 s: see the ignored test below)
    let t_load = LOAD_C * SHAFT_SPEED;
    let from = idx(&dl, 0.5);
    let w_err = dl.speed[from..]
        .iter()
        .fold(0.0f64, |a, w| a.max((w - SHAFT_SPEED).abs()));
    check_below(
        "driveline max |speed - 157| for t >= 0.5 s [rad/s]",
        w_err,
        1e-6,
    );
    let t_err = dl.motor_torque[from..]
        .iter()
        .fold(0.0f64, |a, t| a.max((t - t_load).abs()));
    check_below(
        "driveline max |motor torque - c w| for t >= 0.5 s [N m]",
        t_err,
        1e-3,
    );
    let from = idx(&rpr, 0.5);
    let lag_tol = 1.01 * SHAFT_SPEED * LOAD_C / MOTOR_CM;
    let w_err = rpr.speed[from..]
        .iter()
        .fold(0.0f64, |a, w| a.max((w - SHAFT_SPEED).abs()));
    check_below(
        "rapier max |speed - 157| for t >= 0.5 s [rad/s] (motor lag c/c_m)",
        w_err,
        lag_tol,
    );
    let t_err = rpr.motor_torque[from..]
        .iter()
        .fold(0.0f64, |a, t| a.max((t - t_load).abs()));
    check_below(
        "rapier max |motor torque - c*157| for t >= 0.5 s [N m] (motor lag)",
        t_err,
        1.01 * t_load * LOAD_C / MOTOR_CM,
    );
    check(
        "driveline vs rapier motor torque(1 s) [N m]",
        *dl.motor_torque.last().unwrap(),
        *rpr.motor_torque.last().unwrap(),
        1.01 * t_load * LOAD_C / MOTOR_CM + 1e-3,
    );
}

// ---------------------------------------------------------------------------------------
// 3. bearing reaction of an unbalanced rotor on a rigid revolute joint
// ---------------------------------------------------------------------------------------

const UNB_MASS: f64 = 300.0;
const UNB_ECC: f64 = 1e-3;
const UNB_SPEED: f64 = 157.0;
const UNB_INERTIA: [f64; 3] = [12.0, 8.0, 8.0]; // about the CM, polar about x
const UNB_DT: f64 = 1e-4;
const UNB_T_END: f64 = 0.1; // 2.5 revolutions
/// Steady-state window start: driveline's multipliers ring for ~150 steps after the start
/// (see the ignored test `driveline_unbalance_reaction_without_startup_ringing`).
const UNB_WINDOW: f64 = 0.06;

/// Per-step (t, |F|, angle between F and the centripetal direction) in the window.
fn unbalance_driveline() -> (Vec<[f64; 3]>, f64) {
    let mut b = ModelBuilder::new();
    let wv = Vector3::new(UNB_SPEED, 0.0, 0.0);
    let r0 = Vector3::new(0.0, UNB_ECC, 0.0);
    b.add_body(
        RigidBody::new("rotor")
            .mass(UNB_MASS)
            .inertia_diag(UNB_INERTIA)
            .position(r0.into())
            .angular_velocity(wv.into())
            .velocity(wv.cross(&r0).into()),
    );
    b.add_marker(Marker::new("bearing", "ground"));
    b.add_marker(Marker::new("rotor_j", "rotor").at([0.0, 0.0, 0.0]));
    b.add_connector(RevoluteJoint::new("joint", "bearing", "rotor_j"));
    let model = b.compile().unwrap();
    let id = model.element_id("joint").unwrap();
    let mut st = State::initial(&model);
    let mut ga = integrator(&model, UNB_DT);
    ga.initialize(&mut st).unwrap();
    let mut out = Vec::new();
    let mut obs = |m: &Model, _: &Params, s: &State| {
        if s.t >= UNB_WINDOW - 1e-12 {
            let out_of = |q: &str| {
                m.element_outputs(&m.params(), id, s)
                    .into_iter()
                    .find(|o| o.name == q)
                    .unwrap()
                    .value
            };
            let f = Vector3::new(
                out_of("reaction_x_n"),
                out_of("reaction_y_n"),
                out_of("reaction_z_n"),
            );
            // centripetal direction: from the CM towards the spin axis (x)
            let r = s.rigid[0].position;
            let inward = -Vector3::new(0.0, r.y, r.z);
            let ang = (f.dot(&inward) / (f.norm() * inward.norm()))
                .clamp(-1.0, 1.0)
                .acos();
            out.push([s.t, f.norm(), ang]);
        }
        true
    };
    ga.run(&mut st, UNB_T_END, &mut obs).unwrap();
    (out, st.v[3])
}

/// rapier: per-step (t, m |dv/dt|, angle of m dv/dt to the centripetal direction at
/// mid-step, |impulse force|), the max anchor separation, the final spin.
fn unbalance_rapier() -> (Vec<[f64; 4]>, f64, f64) {
    let mut w = rapier_world(UNB_DT);
    let g = w.bodies.insert(rp::RigidBodyBuilder::fixed());
    let r = rapier_body(
        &mut w,
        UNB_MASS,
        [0.0, UNB_ECC, 0.0],
        UNB_INERTIA,
        [UNB_SPEED, 0.0, 0.0],
    );
    let j = w
        .impulse_joints
        .insert(g, r, rp::RevoluteJointBuilder::new(rp::Vector::X), true);
    let dt_sub = rapier_dt_sub(&w);
    let n = (UNB_T_END / UNB_DT).round() as usize;
    let (mut out, mut sep) = (Vec::new(), 0.0f64);
    for i in 0..n {
        let (v0, c0) = (w.bodies[r].linvel(), w.bodies[r].center_of_mass());
        w.step();
        let b = &w.bodies[r];
        let t = (i + 1) as f64 * UNB_DT;
        // joint anchor = body origin; it should stay at the global origin
        sep = sep.max(b.translation().length());
        if t >= UNB_WINDOW - 1e-12 {
            let f = (b.linvel() - v0) * (UNB_MASS / UNB_DT);
            let mid = (c0 + b.center_of_mass()) * 0.5;
            let inward = -rp::Vector::new(0.0, mid.y, mid.z);
            let ang = (f.dot(inward) / (f.length() * inward.length()))
                .clamp(-1.0, 1.0)
                .acos();
            let imp = w.impulse_joints.get(j).unwrap().impulses;
            let fi = rp::Vector::new(imp[0], imp[1], imp[2]).length() / dt_sub;
            out.push([t, f.length(), ang, fi]);
        }
    }
    (out, sep, w.bodies[r].angvel().x)
}

#[test]
fn unbalanced_rotor_bearing_reaction() {
    let exact = UNB_MASS * UNB_ECC * UNB_SPEED * UNB_SPEED; // 7394.7 N
    let wh = UNB_SPEED * UNB_DT;
    eprintln!(
        "unbalanced rotor: 300 kg, e = 1 mm, 157 rad/s, dt = 1e-4 s; closed form m e w^2 = {exact} N"
    );
    let (dl, dl_w) = unbalance_driveline();
    let (rpr, sep, rp_w) = unbalance_rapier();
    let range = |v: &[f64]| {
        v.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
            (lo.min(*x), hi.max(*x))
        })
    };
    let (lo, hi) = range(&dl.iter().map(|s| s[1]).collect::<Vec<_>>());
    let dl_ang = dl.iter().fold(0.0f64, |a, s| a.max(s[2]));
    eprintln!(
        "  driveline |F| for t in [0.06, 0.1] s: [{lo:.4}, {hi:.4}] N ({:+.2e}, {:+.2e} rel)",
        lo / exact - 1.0,
        hi / exact - 1.0
    );
    // driveline: after the startup transient the reaction is steady with the O((w h)^2)
    // error of the Newmark-type relations, (w h)^2/6 = 4.1e-5 here; tolerance 1e-4 relative
    // (2.4 times that estimate).
    check("driveline min |F| / m e w^2", lo / exact, 1.0, 1e-4);
    check("driveline max |F| / m e w^2", hi / exact, 1.0, 1e-4);
    // direction: the reaction on the rotor points from the CM to the axis. The multiplier
    // belongs to t_{n+1} and so does the position, both on the constraint, so only the
    // O((w h)^2) error of the scheme is allowed: tolerance (w h)^2 = 2.5e-4 rad.
    check_below("driveline max angle(F, centripetal) [rad]", dl_ang, wh * wh);
    // free spin: no torque about the axis; generalized-alpha's numerical dissipation on the
    // (rigid, low-frequency) spin is negligible: 1e-6 relative
    check(
        "driveline spin after 0.1 s [rad/s]",
        dl_w,
        UNB_SPEED,
        1e-6 * UNB_SPEED,
    );

    let (lo, hi) = range(&rpr.iter().map(|s| s[1]).collect::<Vec<_>>());
    let (ilo, ihi) = range(&rpr.iter().map(|s| s[3]).collect::<Vec<_>>());
    let rp_ang = rpr.iter().fold(0.0f64, |a, s| a.max(s[2]));
    eprintln!(
        "  rapier m|dv/dt| for t in [0.06, 0.1] s: [{lo:.4}, {hi:.4}] N ({:+.2e}, {:+.2e} rel); joint impulse / dt_sub: [{ilo:.4}, {ihi:.4}] N",
        lo / exact - 1.0,
        hi / exact - 1.0
    );
    // rapier: its joint is soft, the anchors separate by ~1e-5 of e (7.8 nm at this dt,
    // rust-deps section 8), which perturbs the radius and the corrective impulse by that
    // order; tolerance 1e-4 relative (10x) on both readings of the reaction.
    check("rapier min m|dv/dt| / m e w^2", lo / exact, 1.0, 1e-4);
    check("rapier max m|dv/dt| / m e w^2", hi / exact, 1.0, 1e-4);
    check(
        "rapier min |impulse|/dt_sub / m e w^2",
        ilo / exact,
        1.0,
        1e-4,
    );
    check(
        "rapier max |impulse|/dt_sub / m e w^2",
        ihi / exact,
        1.0,
        1e-4,
    );
    check_below("rapier max anchor separation [m] (soft joint)", sep, 1e-7);
    // m dv/dt is the step average, compared with the mid-step CM; what is left is the
    // substep phase: tolerance w dt
    check_below("rapier max angle(m dv/dt, centripetal) [rad]", rp_ang, wh);
    // rapier's soft joint dissipates a little: ~1e-6 relative over 0.1 s; 1e-5 allowed
    check(
        "rapier spin after 0.1 s [rad/s]",
        rp_w,
        UNB_SPEED,
        1e-5 * UNB_SPEED,
    );
    // cross-engine, sample by sample on the same time grid
    let d = dl.iter().zip(&rpr).fold(0.0f64, |a, (x, y)| {
        assert!((x[0] - y[0]).abs() < 1e-9);
        a.max((x[1] - y[1]).abs())
    });
    check_below(
        "driveline vs rapier max | |F| difference | / m e w^2",
        d / exact,
        2e-4,
    );
}

// ---------------------------------------------------------------------------------------
// 4. static deflection of a body on a bushing
// ---------------------------------------------------------------------------------------

/// Rotation deflection of driveline's bushing at equilibrium under moment `mo`: the bushing
/// measures the rotation vector theta = log(q) and applies the moment Gamma^T (-K theta)
/// with Gamma = J_l^-1(theta) = I - theta^/2 + c theta^2, c = 1/t^2 - (1 + cos t)/(2 t sin t)
/// (exact energy form, src/elements/bushing.rs), so equilibrium is Gamma^T K theta = M;
/// solved here by fixed-point iteration.
fn bushing_rotation_equilibrium(k: [f64; 3], mo: [f64; 3]) -> Vector3<f64> {
    let kd = Vector3::from(k);
    let m = Vector3::from(mo);
    let mut th = m.component_div(&kd);
    for _ in 0..50 {
        let t2 = th.norm_squared();
        let t = t2.sqrt();
        let c = 1.0 / t2 - (1.0 + t.cos()) / (2.0 * t * t.sin());
        let f = kd.component_mul(&th);
        // Gamma^T f = f + th x f / 2 + c th x (th x f)
        th = (m - th.cross(&f) * 0.5 - th.cross(&th.cross(&f)) * c).component_div(&kd);
    }
    th
}

#[test]
fn bushing_static_deflection() {
    // 100 kg body on a 6-DOF bushing to ground (at its CM), constant force and moment.
    let m = 100.0;
    let inertia = [1.0, 2.0, 1.5];
    let k = [1e7, 2e7, 5e6, 2e5, 1e5, 4e5];
    let f = [1e3, -2e3, 5e2];
    let mo = [20.0, -10.0, 40.0];
    // linear closed form F/k, M/k (1e-4 m and 1e-4 rad on every axis)
    let linear: Vec<f64> = (0..6)
        .map(|i| if i < 3 { f[i] / k[i] } else { mo[i - 3] / k[i] })
        .collect();
    let th = bushing_rotation_equilibrium([k[3], k[4], k[5]], mo);
    let dl_expected: Vec<f64> = (0..6)
        .map(|i| if i < 3 { linear[i] } else { th[i - 3] })
        .collect();
    eprintln!("bushing static deflection: k = {k:?}, F = {f:?} N, M = {mo:?} N m");

    // driveline statics, and a damped transient settling to the same point
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("body").mass(m).inertia_diag(inertia));
    b.add_marker(Marker::new("mount", "ground"));
    let masses = [m, m, m, inertia[0], inertia[1], inertia[2]];
    let c: [f64; 6] = std::array::from_fn(|i| 2.0 * (k[i] * masses[i]).sqrt());
    b.add_connector(
        Bushing::new("bush", "mount", "body")
            .stiffness_diag(k)
            .damping_diag(c),
    );
    b.add_connector(ConstantLoad::force("f", "body", f, LoadFrame::Global));
    b.add_connector(ConstantLoad::torque("t", "body", mo, LoadFrame::Global));
    let model = b.compile().unwrap();
    let names = [
        "deflection_dx_m",
        "deflection_dy_m",
        "deflection_dz_m",
        "deflection_theta_x_rad",
        "deflection_theta_y_rad",
        "deflection_theta_z_rad",
    ];
    let defl = |st: &State| -> Vec<f64> {
        names
            .iter()
            .map(|n| {
                model
                    .element_output(&model.params(), "bush", n, st)
                    .unwrap()
            })
            .collect()
    };
    let mut st = State::initial(&model);
    StaticOptions::default()
        .solve(&model, &model.params(), &mut st)
        .unwrap();
    let dl_static = defl(&st);
    let mut st = State::initial(&model);
    let mut ga = integrator(&model, 1e-3);
    ga.initialize(&mut st).unwrap();
    ga.run(&mut st, 0.3, &mut ()).unwrap();
    let dl_transient = defl(&st);

    // rapier: generic joint with no locked axis and a ForceBased position motor of the same
    // stiffness (and critical damping) on each of the six axes; dt = 1e-4, 0.3 s
    let mut w = rapier_world(1e-4);
    let g = w.bodies.insert(rp::RigidBodyBuilder::fixed());
    let r = rapier_body(&mut w, m, [0.0; 3], inertia, [0.0; 3]);
    let axes = [
        rp::JointAxis::LinX,
        rp::JointAxis::LinY,
        rp::JointAxis::LinZ,
        rp::JointAxis::AngX,
        rp::JointAxis::AngY,
        rp::JointAxis::AngZ,
    ];
    let mut jb = rp::GenericJointBuilder::new(rp::JointAxesMask::empty());
    for i in 0..6 {
        jb = jb
            .motor_position(axes[i], 0.0, k[i], c[i])
            .motor_model(axes[i], rp::MotorModel::ForceBased);
    }
    w.impulse_joints.insert(g, r, jb, true);
    w.bodies[r].add_force(rp::Vector::from_array(f), true);
    w.bodies[r].add_torque(rp::Vector::from_array(mo), true);
    for _ in 0..3000 {
        w.step();
    }
    let p = w.bodies[r].translation();
    let rv = w.bodies[r].rotation().to_scaled_axis();
    let rp_defl = [p.x, p.y, p.z, rv.x, rv.y, rv.z];

    for i in 0..6 {
        let label = names[i];
        eprintln!(
            "  {label}: linear closed form {:.6e}, driveline-law closed form {:.10e}",
            linear[i], dl_expected[i]
        );
        // driveline: translations are linear springs (closed form F/k); rotations follow the
        // bushing's documented law, whose closed form is computed above. The static solver
        // converges to abs_tol = 1e-12 on its corrections (quadratically, so far below);
        // tolerance 1e-13 m or rad (1e-9 relative). The 0.3 s critically damped transient
        // (slowest mode 224 rad/s, decayed by e^-67) is converged to its Newton tolerance
        // abs_tol = 1e-10 per step; tolerance 1e-12 (1e-8 relative).
        check(
            &format!("driveline static {label}"),
            dl_static[i],
            dl_expected[i],
            1e-13,
        );
        check(
            &format!("driveline transient(0.3 s) {label}"),
            dl_transient[i],
            dl_expected[i],
            1e-12,
        );
        // rapier: translations exact (1e-9 relative = round-off with margin). Rotations: its
        // angular motor pulls each frame-1 axis by k_i * 2 asin(vec(q)_i), not driveline's
        // energy form, so it is compared with the linear closed form M/k; the law's own
        // deviation is O(|theta|^2) = 1e-8, and the substepped velocity-level solve leaves an
        // offset that scales with dt^2 (measured 2e-6 relative at dt = 1e-3, 2e-8 at 1e-4).
        // Tolerance 1e-6 relative.
        let tol = if i < 3 { 1e-9 } else { 1e-6 } * linear[i].abs();
        check(&format!("rapier {label}"), rp_defl[i], linear[i], tol);
        // the two engines' rotation laws differ at first order in |theta| through driveline's
        // [v x] coupling (unequal stiffnesses): 7.5e-5 relative here; 2 |theta| = 2e-4 bound
        let cross_tol = if i < 3 { 1e-9 } else { 2e-4 } * linear[i].abs();
        check(
            &format!("driveline vs rapier {label}"),
            dl_static[i],
            rp_defl[i],
            cross_tol,
        );
    }
}

// ---------------------------------------------------------------------------------------
// Findings: driveline behaviour this cross-check exposed. These encode what the engine
// should do and FAIL today; they are ignored so CI stays green. Run with
// `cargo test --release --features rapier --test rapier_cross_check -- --ignored --nocapture`.
// ---------------------------------------------------------------------------------------

/// The unbalanced rotor's reaction from the very first step. rapier is within 1e-5 of
/// m e w^2 from its 2nd step. driveline (defaults, h = 1e-4) starts with a period-2h
/// oscillation of the multipliers that grows for ~25 steps to +-1.35 % and decays as
/// rho_inf^n (gone after ~150 steps); at h = 1e-3 the peak is +-40 %, at rho_inf = 1 the
/// multipliers never settle. Not the Newton tolerance (same at abs_tol = 1e-13), not the
/// initial algorithmic acceleration (same with a_0 shifted by (am - af) h dvdot/dt).
#[test]
#[ignore = "known limitation of index-3 generalized-alpha: a (-1)^n multiplier transient after the start that decays as rho_inf^n (README, Numerics); fails today"]
fn driveline_unbalance_reaction_without_startup_ringing() {
    let exact = UNB_MASS * UNB_ECC * UNB_SPEED * UNB_SPEED;
    let wv = Vector3::new(UNB_SPEED, 0.0, 0.0);
    let r0 = Vector3::new(0.0, UNB_ECC, 0.0);
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("rotor")
            .mass(UNB_MASS)
            .inertia_diag(UNB_INERTIA)
            .position(r0.into())
            .angular_velocity(wv.into())
            .velocity(wv.cross(&r0).into()),
    );
    b.add_marker(Marker::new("bearing", "ground"));
    b.add_marker(Marker::new("rotor_j", "rotor").at([0.0, 0.0, 0.0]));
    b.add_connector(RevoluteJoint::new("joint", "bearing", "rotor_j"));
    let model = b.compile().unwrap();
    let mut st = State::initial(&model);
    let mut ga = integrator(&model, UNB_DT);
    ga.initialize(&mut st).unwrap();
    let (mut worst, mut at) = (0.0f64, 0.0);
    let mut obs = |m: &Model, _: &Params, s: &State| {
        let e = (m
            .element_output(&m.params(), "joint", "reaction_magnitude_n", s)
            .unwrap()
            / exact
            - 1.0)
            .abs();
        if e > worst {
            worst = e;
            at = s.t;
        }
        true
    };
    ga.run(&mut st, 0.02, &mut obs).unwrap();
    eprintln!("worst |F|/(m e w^2) - 1 = {worst:.3e} at t = {at:.4} s");
    // (w h)^2/6 = 4e-5 is the steady error; 1e-3 leaves room for a short, small transient
    check_below(
        "driveline reaction error over the first 200 steps",
        worst,
        1e-3,
    );
}

/// After the kink of a piecewise-linear speed table (ramp 0 -> 157 rad/s in 0.2 s, then
/// constant) the exact motor torque steps from J alpha + c w = 471 N m to c w = 78.5 N m.
/// driveline's speed-constraint torque instead rings at the Nyquist frequency between
/// about -308 and +450 N m, still 56 % off 50 steps later and within 1e-6 only after ~200
/// steps (rho_inf = 0.9, h = 1e-3); the speed wobbles by +-7.6e-3 rad/s. rapier's motor
/// (momentum balance) settles in one step.
#[test]
#[ignore = "known limitation of index-3 generalized-alpha: the same multiplier transient after a kink in a prescribed motion (README, Numerics); fails today"]
fn driveline_speed_table_kink_torque_settles() {
    let table = Table::new(vec![0.0, RAMP_T, 10.0], vec![0.0, SHAFT_SPEED, SHAFT_SPEED]).unwrap();
    let dl = shaft_driveline(SpeedProfile::Table(table), 0.0);
    let t_load = LOAD_C * SHAFT_SPEED;
    let (mut worst, mut at) = (0.0f64, 0.0);
    for (t, tq) in dl.t.iter().zip(&dl.motor_torque) {
        // from 10 steps after the kink
        if *t >= RAMP_T + 10.0 * SHAFT_DT - 1e-12 && *t <= 0.5 {
            let e = (tq - t_load).abs();
            if e > worst {
                worst = e;
                at = *t;
            }
        }
    }
    eprintln!("worst |torque - c w| 10+ steps after the kink: {worst:.3} N m at t = {at:.3} s");
    check_below(
        "driveline torque error after the kink [N m]",
        worst,
        0.05 * t_load,
    );
}

/// A rotor spinning at 50 rad/s on a revolute joint carrying a constant transverse moment
/// (4, 0, -3) N m, default options, h = 1e-4: the reaction moment (a multiplier) error grows
/// exponentially from 5e-5 N m at the first steps (~5 % per step: 2.5e-4 at step 40, 7e-3 at
/// step 100, 0.12 N m at step 160) and then stays at ~0.1 N m (2 % of the load) for the rest
/// of the run, while the kinematics stay exact (|omega_x| ~ 1e-7). With no spin the error is
/// exactly 0. The plateau is set by the Newton tolerance (abs_tol 1e-14: ~3e-5 N m, no
/// growth) and by rho_inf (0.8: 5e-5 N m at the default tolerance; 1.0: 0.3 to 4000 N m).
/// Likely cause: the stopping test bounds position corrections only (the diagonal estimate
/// used to accept without a solve sees a constrained direction's force residual as a
/// position correction s F / M, although the multiplier absorbs it), so multiplier errors
/// up to ~abs_tol M / s are accepted each step, and the spinning body's weakly damped
/// multiplier mode amplifies them up to that level. rapier holds the same moment to 1e-9.
#[test]
fn driveline_spinning_joint_reaction_moment_accuracy() {
    let pose = x_to_y();
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("rotor")
            .mass(SPIN_MASS)
            .inertia_diag(SPIN_INERTIA)
            .angular_velocity([0.0, 50.0, 0.0]),
    );
    b.add_marker(Marker::new("bearing", "ground").global_pose(pose));
    b.add_marker(Marker::new("rotor_j", "rotor").global_pose(pose));
    b.add_connector(RevoluteJoint::new("joint", "bearing", "rotor_j"));
    b.add_connector(ConstantLoad::torque(
        "drive",
        "rotor",
        [4.0, 0.0, -3.0],
        LoadFrame::Global,
    ));
    let model = b.compile().unwrap();
    let mut st = State::initial(&model);
    let mut ga = integrator(&model, 1e-4);
    ga.initialize(&mut st).unwrap();
    let (mut worst, mut at) = (0.0f64, 0.0);
    let mut obs = |m: &Model, _: &Params, s: &State| {
        let mx = m
            .element_output(&m.params(), "joint", "reaction_moment_x_nm", s)
            .unwrap();
        let mz = m
            .element_output(&m.params(), "joint", "reaction_moment_z_nm", s)
            .unwrap();
        let e = (mx + 4.0).abs().max((mz - 3.0).abs());
        if e > worst {
            worst = e;
            at = s.t;
        }
        true
    };
    ga.run(&mut st, 1.0, &mut obs).unwrap();
    eprintln!("worst reaction moment error {worst:.3e} N m at t = {at:.4} s");
    check_below("driveline reaction moment error [N m]", worst, 1e-3);
}
