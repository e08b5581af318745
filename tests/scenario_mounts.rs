//! Mounts and coupling joints: chocked isolators hold the case at its installed pose in the
//! static solution; unchocked ones let it sag by m g / K; the coupling-joint mapping
//! reproduces the paper's bushing values.

use driveline::io::scenario::Scenario;
use driveline::model::{Model, State};
use driveline::solvers::statics::StaticOptions;
use driveline::spec::build::coupling_coefficients;
use driveline::spec::*;

fn static_state(model: &Model) -> State {
    let mut s = State::initial(model);
    StaticOptions::default()
        .solve(model, &model.params(), &mut s)
        .unwrap();
    s
}

fn pose_change(model: &Model, s: &State, body: &str) -> (f64, f64) {
    let id = model.node_id(body).unwrap();
    let node = &model.nodes()[id.index()];
    let p0 = State::initial(model).rigid[node.config_offset];
    let p = s.rigid[node.config_offset];
    (
        (p.position - p0.position).norm(),
        (p0.orientation.inverse() * p.orientation).angle(),
    )
}

#[test]
fn chocked_block_stays_at_its_installed_position() {
    // 35 000 kg case on the eight isolators of the reference gearbox, gravity 9.81 m/s^2.
    let sc = Scenario::builtin("chocked_block").unwrap().unwrap();
    assert_eq!(sc.spec.mounts.len(), 8);
    let model = sc.compile().unwrap();
    let s = static_state(&model);
    let (dp, dr) = pose_change(&model, &s, "case");
    eprintln!("chocked: displacement {dp:.3e} m, rotation {dr:.3e} rad");
    assert!(dp <= 1e-9, "case moved {dp} m");
    assert!(dr <= 1e-9, "case turned {dr} rad");
    // the preloads carry the weight: sum of the isolator forces at rest = m g
    let s0 = State::initial(&model);
    let fz: f64 = sc
        .spec
        .mounts
        .iter()
        .map(|m| {
            model
                .element_output(&model.params(), &m.name, "force_z_n", &s0)
                .unwrap()
        })
        .sum();
    assert!(
        (fz - 35000.0 * 9.81).abs() <= 1e-9 * 35000.0 * 9.81,
        "sum of preloads {fz}"
    );

    // without the chocks the same case sags. The layout is not symmetric in x (the two
    // longitudinal isolators sit at x = 1.3 m), so the case also pitches; it must move.
    let mut free = sc.spec.clone();
    for m in &mut free.mounts {
        m.chocked = false;
    }
    let model = driveline::analyses::chock::builder(&free)
        .unwrap()
        .compile()
        .unwrap();
    let (dp, _) = pose_change(&model, &static_state(&model), "case");
    assert!(dp > 1e-4, "unchocked sag {dp}");
}

fn block(name: &str, mass: f64, at: [f64; 3]) -> BodySpec {
    BodySpec::new(
        name,
        MassSpec::Inertial(InertialSpec::new(mass, [2e3, 3e3, 4e3])),
    )
    .at(at)
}

fn mount(name: &str, body: &str, p: [f64; 3], axis: [f64; 3], chocked: bool) -> MountSpec {
    MountSpec {
        name: name.into(),
        body: body.into(),
        position: p,
        axis,
        axial_stiffness: 1e8,
        radial_stiffness: 1e7,
        damping: MountDampingSpec::Time(1e-3),
        chocked,
    }
}

#[test]
fn unchocked_symmetric_block_sags_by_weight_over_stiffness() {
    // Four vertical isolators at (+/-1, +/-1, 0) about the centre of mass: pure translation,
    // sag = m g / (4 K_a) exactly (linear bushings).
    let mut s = ModelSpec::new("sag");
    s.gravity = [0.0, 0.0, -9.81];
    s.bodies.push(block("case", 1000.0, [0.0, 0.0, 0.0]));
    for (i, (x, y)) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
        .iter()
        .enumerate()
    {
        s.mounts.push(mount(
            &format!("m{i}"),
            "case",
            [*x, *y, 0.0],
            [0.0, 0.0, 1.0],
            false,
        ));
    }
    let model = driveline::analyses::chock::builder(&s)
        .unwrap()
        .compile()
        .unwrap();
    let st = static_state(&model);
    let id = model.node_id("case").unwrap();
    let z = st.rigid[model.nodes()[id.index()].config_offset].position.z;
    let want = -1000.0 * 9.81 / 4e8;
    assert!((z - want).abs() <= 1e-9 * want.abs(), "sag {z} vs {want}");
}

#[test]
fn chocked_preload_carries_moments_of_an_offset_load() {
    // The case's centre of mass is off the isolators' centroid, the isolators are tilted and
    // at different heights, and a second body hangs from the case on a bushing, off-centre:
    // the static load on the isolators has moments about every axis.
    let mut s = ModelSpec::new("offset");
    s.gravity = [0.3, -0.2, -9.81];
    s.bodies.push(block("case", 5000.0, [0.4, -0.3, 0.2]));
    s.bodies.push(block("motor", 800.0, [1.5, 0.7, 0.9]));
    s.bushings.push(BushingSpec {
        name: "motor_feet".into(),
        parent: "case".into(),
        child: "motor".into(),
        origin: Pose::at([1.1, 1.0, 0.7]),
        stiffness: Matrix6Spec::Diagonal([1e7, 2e7, 3e7, 1e6, 2e6, 3e6]),
        damping: Matrix6Spec::default(),
        preload: [0.0; 6],
        free_spin: None,
        curves: vec![],
    });
    let layout = [
        ([1.0, 1.0, -0.5], [0.0, 0.1, 1.0]),
        ([1.0, -1.2, -0.4], [0.0, 0.0, 1.0]),
        ([-1.1, 1.0, -0.6], [0.1, 0.0, 1.0]),
        ([-1.0, -1.0, -0.5], [0.0, 0.0, 1.0]),
        ([0.0, 1.3, -0.2], [1.0, 0.0, 0.0]),
        ([0.2, -1.3, -0.2], [0.0, 1.0, 0.2]),
    ];
    for (i, (p, a)) in layout.iter().enumerate() {
        s.mounts
            .push(mount(&format!("iso{i}"), "case", *p, *a, true));
    }
    let model = driveline::analyses::chock::builder(&s)
        .unwrap()
        .compile()
        .unwrap();
    let st = static_state(&model);
    let (dp, dr) = pose_change(&model, &st, "case");
    eprintln!("offset chocked: displacement {dp:.3e} m, rotation {dr:.3e} rad");
    assert!(dp <= 1e-9, "case moved {dp} m");
    assert!(dr <= 1e-9, "case turned {dr} rad");
    // the motor does settle on its bushing (the problem is not trivially at rest)
    let (dm, _) = pose_change(&model, &st, "motor");
    assert!(dm > 1e-5, "motor moved {dm}");
    // the preloads add up to the total weight (force balance of the whole assembly)
    let s0 = State::initial(&model);
    for (k, q) in ["force_x_n", "force_y_n", "force_z_n"].iter().enumerate() {
        let f: f64 = s
            .mounts
            .iter()
            .map(|m| {
                model
                    .element_output(&model.params(), &m.name, q, &s0)
                    .unwrap()
            })
            .sum();
        let want = -5800.0 * s.gravity[k];
        assert!(
            (f - want).abs() <= 1e-8 * 5800.0 * 9.81,
            "{q}: {f} vs {want}"
        );
    }
}

#[test]
fn coupling_joint_reproduces_the_papers_bushing_values() {
    // The reduction-gear paper section 3.3: K_x = 8.82e5 N/m, K_y = K_z = 1554 N/m, K_rotY = K_rotZ =
    // 19 421 N m/rad. Two bending springs K_bend = 2 K_rot a distance L = sqrt(K_rot / K_y)
    // apart must give back K_y and K_rot.
    let c = CouplingJointSpec {
        name: "cj".into(),
        parent: "ground".into(),
        child: "shaft".into(),
        origin: Pose::default(),
        axial_stiffness: 8.82e5,
        bending_stiffness: 2.0 * 19421.0,
        length: (19421.0f64 / 1554.0).sqrt(),
        translational_damping: 1e3,
        rotational_damping: 10.0,
        limits: None,
    };
    let (k, d) = coupling_coefficients(&c);
    let want = [8.82e5, 1554.0, 1554.0, 0.0, 19421.0, 19421.0];
    for i in 0..6 {
        assert!(
            (k[i] - want[i]).abs() <= 1e-9 * want[i].abs().max(1.0),
            "{i}: {}",
            k[i]
        );
    }
    assert_eq!(d, [1e3, 1e3, 1e3, 0.0, 10.0, 10.0]);
}
