//! Failure diagnostics: each solver failure is provoked and its message must name the
//! time, the iteration, the residual, the bodies or elements responsible and a hint.

use driveline::elements::loads::{SpeedTorque, TorqueLaw};
use driveline::math::table::Table;
use driveline::prelude::*;
use driveline::reference::GearPair;
use driveline::solvers::sensors::SensorSpec;
use driveline::solvers::settle::{SettleOptions, SettleRule, run_to_steady_state};
use driveline::solvers::statics::StaticOptions;
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{AdaptiveStep, GeneralizedAlpha, TransientOptions};
use nalgebra::Vector3;

fn has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "'{p}' missing from: {msg}");
    }
}

/// A shaft on two bearings (free spin about x), driven by `drive` N m, braked by `law`.
fn shaft(drive: f64, law: Option<TorqueLaw>) -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("shaft")
            .mass(100.0)
            .inertia_diag([2.0, 10.0, 10.0]),
    );
    for (n, x) in [("aft", -0.5), ("fore", 0.5)] {
        b.add_marker(Marker::new(&format!("{n}_seat"), "ground").at([x, 0.0, 0.0]));
        b.add_marker(Marker::new(&format!("{n}_journal"), "shaft").at([x, 0.0, 0.0]));
        b.add_connector(
            Bushing::new(
                &format!("{n}_bearing"),
                &format!("{n}_seat"),
                &format!("{n}_journal"),
            )
            .stiffness_diag([1e8, 1e8, 1e8, 0.0, 0.0, 0.0])
            .damping_diag([1e4, 1e4, 1e4, 0.0, 0.0, 0.0])
            .free_spin(0),
        );
    }
    b.add_marker(Marker::new("hub", "shaft"));
    b.add_marker(Marker::new("hub_ref", "ground"));
    b.add_connector(ConstantLoad::torque(
        "drive",
        "hub",
        [drive, 0.0, 0.0],
        LoadFrame::Global,
    ));
    if let Some(law) = law {
        b.add_connector(SpeedTorque::new("brake", "hub", "hub_ref", law));
    }
    b.compile().unwrap()
}

#[test]
fn statics_of_an_unsupported_body_is_singular_and_names_it() {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("loose")
            .mass(5.0)
            .inertia_diag([1.0, 1.0, 1.0]),
    );
    b.add_marker(Marker::new("p", "loose"));
    b.add_connector(ConstantLoad::force(
        "push",
        "p",
        [1.0, 0.0, 0.0],
        LoadFrame::Global,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let e = StaticOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    assert!(
        matches!(e, SolveError::Singular { iteration: 0, .. }),
        "{e:?}"
    );
    has(
        &msg,
        &[
            "singular system at t = 0.000000 s (iteration 0)",
            "body loose dof",
            "hint:",
            "acting on body loose dof",
            "constant_load push",
        ],
    );
}

#[test]
fn redundant_constraints_are_singular_and_name_the_equation() {
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("b").mass(5.0).inertia_diag([1.0, 1.0, 1.0]));
    b.add_marker(Marker::new("g", "ground"));
    b.add_marker(Marker::new("m", "b"));
    b.add_connector(FixedJoint::new("weld", "g", "m"));
    b.add_connector(FixedJoint::new("weld_again", "g", "m"));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    let e = ga.initialize(&mut s).unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    assert!(matches!(e, SolveError::Singular { .. }), "{e:?}");
    has(
        &msg,
        &[
            "singular system at t = 0.000000 s (iteration 0)",
            "redundant constraints",
        ],
    );
    assert!(msg.contains("weld"), "{msg}");
}

#[test]
fn nan_from_a_user_load_names_the_load_and_the_time() {
    let mut b = GearPair::benchmark().builder();
    b.add_marker(Marker::new("probe", "pinion"));
    b.add_element(Box::new(UserLoad::new("sensor_fault", "probe", |t, _| {
        let f = if t > 0.0105 { f64::NAN } else { 0.0 };
        (Vector3::new(f, 0.0, 0.0), Vector3::zeros())
    })));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    let e = ga.run(&mut s, 0.05, &mut ()).unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    let SolveError::NotFinite { t, iteration, .. } = &e else {
        panic!("{e:?}")
    };
    // the first step whose end time is past 0.0105 s: t = 0.0106 s
    assert!((t - 0.0106).abs() < 1e-9, "{t}");
    assert_eq!(*iteration, 0);
    has(
        &msg,
        &[
            "non-finite value at t = 0.010600 s (iteration 0) in user_load sensor_fault",
            "hint: user_load sensor_fault returned a NaN",
            "closure",
        ],
    );
    // the failed step left the last good state
    assert!((s.t - 0.0105).abs() < 1e-12 && s.v.iter().all(|v| v.is_finite()));
}

#[test]
fn huge_step_on_a_stiff_mesh_diverges_with_a_resolution_hint() {
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        step: 0.05,
        max_iterations: 4,
        reuse_jacobian: false,
        ..TransientOptions::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let e = ga.run(&mut s, 1.0, &mut ()).unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    let SolveError::NewtonDiverged {
        t,
        iterations,
        residual,
        worst,
        hint,
    } = &e
    else {
        panic!("{e:?}")
    };
    assert!(*t > 0.0 && *iterations == 4 && *residual > 1.0, "{e:?}");
    assert!(!worst.is_empty());
    has(
        &msg,
        &[
            "Newton did not converge at t =",
            "after 4 iterations",
            "largest: body",
        ],
    );
    has(
        hint,
        &[
            "stiffness",
            "with h = 5.000e-2 s is under-resolved",
            "try h <=",
        ],
    );
}

#[test]
fn adaptive_step_underflow_names_the_stiff_element() {
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        step: 1e-3,
        adaptive: Some(AdaptiveStep {
            abs_tol: 1e-14,
            rel_tol: 0.0,
            h_min: 5e-4,
            h_max: 1e-3,
        }),
        ..TransientOptions::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let e = ga.run(&mut s, 0.1, &mut ()).unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    assert!(matches!(e, SolveError::StepSizeUnderflow { .. }), "{e:?}");
    has(
        &msg,
        &[
            "fell below the minimum 5.000e-4 s at t =",
            "Newton iterations",
            "largest: body",
            "hint:",
            "stiffness",
            "try h <=",
        ],
    );
}

#[test]
fn steady_state_without_a_speed_dependent_load_is_not_found() {
    let m = shaft(1e3, None);
    let mut s = State::initial(&m);
    let o = m.nodes()[m.node_id("shaft").unwrap().index()].dof_offset;
    s.v[o + 3] = 100.0;
    let e = SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    assert!(matches!(e, SolveError::SteadyStateNotFound { .. }), "{e:?}");
    has(
        &msg,
        &[
            "steady state not found",
            "speed is not determined",
            "propeller law",
        ],
    );
}

#[test]
fn steady_state_of_a_train_with_no_equilibrium_diverges() {
    // the brake saturates at 100 N m: no speed absorbs the 1 kN m drive
    let law = TorqueLaw::Table(
        Table::new(
            vec![-1e4, -10.0, 10.0, 1e4],
            vec![100.0, 100.0, -100.0, -100.0],
        )
        .unwrap(),
    );
    let m = shaft(1e3, Some(law));
    let mut s = State::initial(&m);
    let o = m.nodes()[m.node_id("shaft").unwrap().index()].dof_offset;
    s.v[o + 3] = 5.0;
    let e = SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    assert!(matches!(e, SolveError::SteadyStateNotFound { .. }), "{e:?}");
    has(
        &msg,
        &[
            "steady state not found: no equilibrium: at iteration",
            "no longer change with speed, with residual",
            "on body shaft dof rx",
            "speed_torque brake",
            "hint: the drive exceeds",
        ],
    );
}

#[test]
fn settle_not_reached_names_the_moving_channel() {
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    let mut s = State::initial(&m);
    let settle = SettleOptions {
        rule: SettleRule::Detect {
            window: 0.02,
            rel_tol: 1e-6,
            abs_tol: 1e-12,
        },
        average: 0.01,
        sample: 1e-3,
        max_time: 0.05,
    };
    let ch = [SensorSpec::BodySpeed {
        body: "gear".into(),
        axis: [1.0, 0.0, 0.0],
    }];
    let e = run_to_steady_state(
        &m,
        &m.params(),
        &mut s,
        TransientOptions::default(),
        settle,
        &ch,
    )
    .unwrap_err();
    let msg = e.to_string();
    eprintln!("{msg}");
    has(
        &msg,
        &[
            "not settled by t = 0.050 s after 500 steps",
            "gear",
            "varies by",
            "allowed",
            "hint: lengthen max_time",
        ],
    );
}
