//! The parameter path of every element kind: a parameter set through `Params` gives,
//! bit for bit, the forces, Jacobian and outputs (and steady or static solutions) of the
//! element built from scratch with that value; each kind reports its role; rules are
//! checked; a spec attribute set with `ModelSpec::set_attribute` reads back through the
//! scenario writer and reader.

use driveline::elements::beam::QuillShaft;
use driveline::elements::bearing::ball_element::BallBearingElement;
use driveline::elements::bearing::hertz_ball::BallBearing;
use driveline::elements::coupling::MancusoParams;
use driveline::elements::coupling::flexible::FlexibleCoupling;
use driveline::elements::coupling::gear::GearCoupling;
use driveline::elements::gear_mesh::{GearMesh, Helix};
use driveline::fe::{Material, Section, ShearModel};
use driveline::model::{Coefficients, ElementContext, ElementOutput, Params, Role};
use driveline::prelude::*;
use driveline::solvers::statics::StaticOptions;
use driveline::solvers::steady::SteadyOptions;

/// Forces, constraint residuals, Jacobian and outputs of element `name` at `state`.
fn evaluate(m: &Model, p: &Params, name: &str, s: &State) -> Vec<u64> {
    let id = m.element_id(name).unwrap();
    let l = m.layout(id);
    let ctx = ElementContext::new(m, l, s);
    let n = l.n_local();
    let (mut f, mut phi, mut j) = (vec![0.0; l.n_dof], vec![0.0; l.n_mult], vec![0.0; n * n]);
    let mut out = ElementOutput {
        force: &mut f,
        phi: &mut phi,
        jacobian: Some(&mut j),
        coeffs: Coefficients {
            mass: 1.0,
            damping: 0.7,
            stiffness: 1.3,
            multiplier: 1.0,
            constraint: 1.0,
        },
        n,
    };
    p.element(id).evaluate(&ctx, &mut out);
    let outputs = m.element_outputs(p, id, s).into_iter().map(|o| o.value);
    f.iter()
        .chain(&phi)
        .chain(&j)
        .copied()
        .chain(outputs)
        .map(f64::to_bits)
        .collect()
}

/// A state away from the initial one: every rigid node moved and turned a little and
/// moving (the same for two models of the same structure).
fn perturbed(m: &Model) -> State {
    let mut s = State::initial(m);
    for (i, r) in s.rigid.iter_mut().enumerate() {
        let k = i as f64 + 1.0;
        r.position += nalgebra::Vector3::new(1e-4 * k, -2e-4 * k, 3e-4);
        r.orientation =
            nalgebra::UnitQuaternion::from_euler_angles(0.03 * k, 2e-3, -1e-3 * k) * r.orientation;
    }
    for (i, v) in s.v.iter_mut().enumerate() {
        *v += 0.01 * (i as f64 + 1.0);
    }
    s
}

/// Set `param` of element `name` of `build(v0)` to `v1` through `Params` and compare the
/// element with the one of `build(v1)`, bit for bit, at a perturbed state.
fn same_as_rebuilt(build: impl Fn(f64) -> Model, name: &str, param: &str, v0: f64, v1: f64) {
    let m0 = build(v0);
    let mut p = m0.params();
    let id = m0.param(name, param).unwrap();
    assert_eq!(p.get(id), v0, "{name}.{param} before");
    p.set(id, v1).unwrap();
    assert_eq!(p.get(id).to_bits(), v1.to_bits(), "{name}.{param} after");
    let m1 = build(v1);
    let s = perturbed(&m0);
    assert_eq!(
        evaluate(&m0, &p, name, &s),
        evaluate(&m1, &m1.params(), name, &s),
        "{name}.{param}: set through Params differs from the element built with {v1}"
    );
}

fn two_disks(b: &mut ModelBuilder) {
    b.add_body(
        RigidBody::new("a")
            .mass(5.0)
            .inertia_diag([0.2, 0.1, 0.1])
            .angular_velocity([10.0, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("b")
            .mass(3.0)
            .inertia_diag([0.1, 0.06, 0.06])
            .position([0.5, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("g", "ground"));
    b.add_marker(Marker::new("a_end", "a").at([0.5, 0.0, 0.0]));
    b.add_marker(Marker::new("b_start", "b"));
}

#[test]
fn torsional_spring_static_twist_matches_the_rebuilt_spring() {
    let build = |k: f64| {
        let mut b = ModelBuilder::new();
        b.add_body(
            RigidBody::new("disk")
                .mass(2.0)
                .inertia_diag([0.1, 0.05, 0.05]),
        );
        b.add_marker(Marker::new("g", "ground"));
        b.add_connector(RevoluteJoint::new("bearing", "g", "disk"));
        b.add_connector(TorsionalSpring::new("k", "g", "disk", k, 3.0));
        b.add_connector(ConstantLoad::torque(
            "t",
            "disk",
            [250.0, 0.0, 0.0],
            LoadFrame::Global,
        ));
        b.compile().unwrap()
    };
    let m0 = build(1e4);
    assert_eq!(
        m0.elements()[m0.element_id("k").unwrap().0].role(),
        Role::Shaft
    );
    let mut p = m0.params();
    p.set(m0.param("k", "stiffness").unwrap(), 4e4).unwrap();
    let mut s0 = State::initial(&m0);
    StaticOptions::default().solve(&m0, &p, &mut s0).unwrap();
    let m1 = build(4e4);
    let mut s1 = State::initial(&m1);
    StaticOptions::default()
        .solve(&m1, &m1.params(), &mut s1)
        .unwrap();
    let twist =
        |m: &Model, p: &Params, s: &State| m.element_output(p, "k", "twist_rad", s).unwrap();
    assert_eq!(
        twist(&m0, &p, &s0).to_bits(),
        twist(&m1, &m1.params(), &s1).to_bits()
    );
    assert!((twist(&m1, &m1.params(), &s1) - 250.0 / 4e4).abs() < 1e-12);
    let build_c = |c: f64| {
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_connector(TorsionalSpring::new("k", "a_end", "b_start", 1e4, c));
        b.compile().unwrap()
    };
    same_as_rebuilt(build_c, "k", "damping", 3.0, 7.5);
}

/// A gear pair on revolute joints, driven by a constant torque against a quadratic load.
fn gear_pair(k_theta: f64, backlash: f64) -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("pinion")
            .mass(500.0)
            .inertia_diag([60.0, 40.0, 40.0])
            .angular_velocity([300.0, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("gear")
            .mass(3500.0)
            .inertia_diag([1750.0, 950.0, 950.0])
            .position([0.0, 1.2, 0.0])
            .angular_velocity([-60.0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("p_seat", "ground"));
    b.add_marker(Marker::new("g_seat", "ground").at([0.0, 1.2, 0.0]));
    b.add_connector(RevoluteJoint::new("p_bearing", "p_seat", "pinion"));
    b.add_connector(RevoluteJoint::new("g_bearing", "g_seat", "gear"));
    b.add_connector(
        GearMesh::new("mesh", "pinion", "gear", "ground", 0.2, 1.0)
            .normal_pressure_angle(
                20f64.to_radians(),
                Helix::Double {
                    helix_angle: 30f64.to_radians(),
                },
            )
            .torsional_stiffness(k_theta)
            .torsional_damping(2e4)
            .backlash(backlash),
    );
    b.add_connector(ConstantLoad::torque(
        "drive",
        "pinion",
        [29_179.0, 0.0, 0.0],
        LoadFrame::Global,
    ));
    b.add_connector(SpeedTorque::new(
        "load",
        "gear",
        "ground",
        TorqueLaw::Quadratic {
            t0: 5.0 * 29_179.0,
            w0: 72.0,
        },
    ));
    b.compile().unwrap()
}

#[test]
fn gear_mesh_steady_state_with_a_new_stiffness_matches_the_rebuilt_mesh() {
    let m0 = gear_pair(3.96e8, 0.0);
    let mesh = m0.element_id("mesh").unwrap();
    assert_eq!(m0.elements()[mesh.0].role(), Role::Mesh);
    let mut p = m0.params();
    p.set(m0.param("mesh", "torsional_stiffness").unwrap(), 2.5e8)
        .unwrap();
    let mut s0 = State::initial(&m0);
    SteadyOptions::default().solve(&m0, &p, &mut s0).unwrap();
    let m1 = gear_pair(2.5e8, 0.0);
    let mut s1 = State::initial(&m1);
    SteadyOptions::default()
        .solve(&m1, &m1.params(), &mut s1)
        .unwrap();
    for q in ["transmission_error_rad", "moment_nm", "mesh_force_n"] {
        let a = m0.element_output(&p, "mesh", q, &s0).unwrap();
        let b = m1.element_output(&m1.params(), "mesh", q, &s1).unwrap();
        assert_eq!(a.to_bits(), b.to_bits(), "{q}: {a} vs {b}");
    }
    same_as_rebuilt(|b| gear_pair(3.96e8, b), "mesh", "backlash", 0.0, 1e-4);
    // the load's law and the drive torque are parameters too
    same_as_rebuilt(
        |k| gear_pair(k, 0.0),
        "mesh",
        "torsional_stiffness",
        3.96e8,
        1.1e8,
    );
    let p = m0.param("load", "w0").unwrap();
    assert_eq!(m0.params().get(p), 72.0);
    let p = m0.param("drive", "torque_x").unwrap();
    assert_eq!(m0.params().get(p), 29_179.0);
}

#[test]
fn couplings_and_shafts_with_a_new_parameter_match_the_rebuilt_element() {
    let elastomeric = |k: f64, c: f64| {
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_connector(
            FlexibleCoupling::new("c", "a_end", "b_start")
                .torsion(k, 2.0)
                .radial(1e6, c)
                .axial(2e5, 0.0)
                .bending(2e3, 0.0),
        );
        b.compile().unwrap()
    };
    same_as_rebuilt(
        |k| elastomeric(k, 5.0),
        "c",
        "torsional_stiffness",
        1.7e4,
        3e4,
    );
    same_as_rebuilt(|c| elastomeric(1.7e4, c), "c", "radial_damping", 5.0, 50.0);
    let m = elastomeric(1.7e4, 5.0);
    assert_eq!(
        m.elements()[m.element_id("c").unwrap().0].role(),
        Role::Coupling
    );

    let gear = |k: f64, mu: f64| {
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_connector(
            GearCoupling::new("g", "a_end", "b_start")
                .radial(1e9, 0.0)
                .bending(2e4, 0.0)
                .torsion(5e6, 0.0, 1e-3, 1e-5)
                .axial_friction(k, 0.1, 0.1, 20f64.to_radians(), 0.0)
                .mancuso(
                    MancusoParams {
                        mu,
                        pitch_radius: 0.1,
                        contact_angle: 0.5,
                        crown_radius: 0.5,
                    },
                    1e-4,
                ),
        );
        b.compile().unwrap()
    };
    same_as_rebuilt(|k| gear(k, 0.1), "g", "axial_friction.stiffness", 5e7, 8e7);
    same_as_rebuilt(|mu| gear(5e7, mu), "g", "mancuso.friction", 0.1, 0.15);

    // a quill between the two disks, its ends 0.5 m apart
    let quill = |e: f64, beta: f64| {
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_marker(Marker::new("a_start", "a"));
        b.add_connector(QuillShaft::new(
            "q",
            "a_start",
            "b_start",
            0.5,
            Section::solid_circle(0.05).unwrap(),
            Material::new(e, 80e9, 7850.0).unwrap(),
            ShearModel::Timoshenko,
            beta,
        ));
        b.compile().unwrap()
    };
    same_as_rebuilt(|e| quill(e, 1e-4), "q", "youngs_modulus", 210e9, 190e9);
    same_as_rebuilt(|beta| quill(210e9, beta), "q", "damping_time", 1e-4, 3e-4);
    let m = quill(210e9, 1e-4);
    assert_eq!(
        m.elements()[m.element_id("q").unwrap().0].role(),
        Role::Shaft
    );
}

#[test]
fn bearings_loads_and_speeds_with_a_new_parameter_match_the_rebuilt_element() {
    let ball = |c: f64| {
        let mut b = ModelBuilder::new();
        b.add_body(
            RigidBody::new("shaft")
                .mass(2.0)
                .inertia_diag([1e-3, 5e-3, 5e-3]),
        );
        b.add_marker(Marker::new("housing", "ground"));
        b.add_connector(
            BallBearingElement::new(
                "b1",
                "housing",
                "shaft",
                BallBearing::uuv_table1(1).unwrap(),
            )
            .damping(c),
        );
        b.compile().unwrap()
    };
    same_as_rebuilt(ball, "b1", "damping", 0.0, 150.0);
    let m = ball(0.0);
    assert_eq!(
        m.elements()[m.element_id("b1").unwrap().0].role(),
        Role::Bearing
    );

    let propeller = |p_max: f64| {
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_connector(SpeedTorque::new(
            "prop",
            "a",
            "ground",
            TorqueLaw::Propeller {
                p_max,
                w_max: 14.66,
            },
        ));
        b.compile().unwrap()
    };
    same_as_rebuilt(propeller, "prop", "p_max", 44e6, 30e6);
    let m = propeller(44e6);
    assert_eq!(
        m.elements()[m.element_id("prop").unwrap().0].role(),
        Role::Load
    );

    let speed = |w: f64| {
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_connector(SpeedConstraint::new(
            "w",
            "g",
            "a",
            SpeedProfile::Constant(w),
        ));
        b.compile().unwrap()
    };
    same_as_rebuilt(speed, "w", "speed", 10.0, 12.5);
    let m = speed(10.0);
    assert_eq!(
        m.elements()[m.element_id("w").unwrap().0].role(),
        Role::Prescribed
    );

    let bearing = |k: f64| {
        use driveline::elements::bushing::BearingParams;
        let mut b = ModelBuilder::new();
        two_disks(&mut b);
        b.add_connector(Bushing::bearing(
            "gb",
            "g",
            "a",
            BearingParams {
                radial_stiffness: k,
                axial_stiffness: 1e8,
                ..Default::default()
            },
        ));
        b.compile().unwrap()
    };
    same_as_rebuilt(bearing, "gb", "radial_stiffness", 1e9, 2e9);

    let body = |mass: f64| {
        let mut b = ModelBuilder::new();
        b.add_body(RigidBody::new("a").mass(mass).inertia_diag([0.2, 0.1, 0.1]));
        b.compile().unwrap()
    };
    same_as_rebuilt(body, "a", "mass", 5.0, 7.0);
    let m = body(5.0);
    assert_eq!(
        m.elements()[m.element_id("a").unwrap().0].role(),
        Role::Body
    );
}

#[test]
fn rules_are_checked_and_structure_cannot_change() {
    let m = gear_pair(3.96e8, 0.0);
    let mut p = m.params();
    let k = m.param("mesh", "line_of_action_stiffness").unwrap();
    let e = p.set(k, 0.0).unwrap_err().to_string();
    assert!(e.contains("gear_mesh 'mesh'") && e.contains("> 0"), "{e}");
    let e = m.param("mesh", "pinion_radius").unwrap_err().to_string();
    assert!(e.contains("it has: line_of_action_stiffness"), "{e}");
    // the body's inertia tensor as a whole is the element's rule across its parameters
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("a").mass(5.0).inertia_diag([0.2, 0.1, 0.1]));
    let m = b.compile().unwrap();
    let mut p = m.params();
    let e = p
        .set(m.param("a", "ixx").unwrap(), 1.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("triangle inequality"), "{e}");
}

#[test]
fn every_element_of_the_reference_scenarios_has_a_role() {
    use driveline::io::scenario::Scenario;
    for name in [
        "hard_mounted",
        "resilient",
        "uuv_shaft",
        "torsional_chain",
        "gear_pair",
    ] {
        let m = Scenario::open(name).unwrap().compile().unwrap();
        for e in m.elements() {
            // a general 6x6 bushing does not say what it is in the train
            if e.kind() != "bushing" {
                assert_ne!(e.role(), Role::Other, "{name}: {} ({})", e.name(), e.kind());
            }
            // every parameter reads back finite and passes its own rule
            for (i, info) in e.params().iter().enumerate() {
                let v = e.param(i);
                assert!(
                    info.rule.accepts(v),
                    "{name}: {}.{} = {v}",
                    e.name(),
                    info.name
                );
            }
        }
    }
}

#[test]
fn spec_attributes_set_by_name_round_trip_through_the_scenario_file() {
    use driveline::io::scenario::Scenario;
    let mut spec = Scenario::open("hard_mounted").unwrap().spec;
    let bearing = spec.bearings[0].name.clone();
    spec.set_attribute(&bearing, "radial_stiffness", 3.5e9)
        .unwrap();
    let mesh = spec.gear_meshes[0].name.clone();
    spec.set_attribute(&mesh, "backlash", 2e-4).unwrap();
    spec.set_attribute("analysis", "step", 2e-4).unwrap();
    let e = spec
        .set_attribute(&bearing, "radial_stiffness", -1.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("radial_stiffness must be > 0, got -1 N/m"),
        "{e}"
    );
    let e = spec
        .set_attribute(&bearing, "stiffness", 1.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("it has: radial_stiffness, axial_stiffness"),
        "{e}"
    );
    assert!(spec.set_attribute("no_such_item", "x", 1.0).is_err());
    let back = Scenario::from_xml(&spec.to_xml(), "set", None)
        .unwrap()
        .spec;
    assert_eq!(back.bearings[0].radial_stiffness, 3.5e9);
    assert_eq!(back.gear_meshes[0].backlash, 2e-4);
    assert_eq!(back, spec);
}
