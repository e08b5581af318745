//! The direct steady state from a poor starting guess: the reference train at its
//! gravity-sagged rest equilibrium (the transient's start), where several gear meshes sit
//! inside their backlash with no stiffness. Undamped Newton took a 1.4e7 rad step there and
//! diverged; the damped step closes the gaps and converges.

use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::solvers::steady::SteadyOptions;

#[test]
fn steady_state_from_the_rest_equilibrium_converges() {
    let sc = Scenario::open("hard_mounted").unwrap();
    let model = sc.compile().unwrap();
    let mut nominal = State::initial(&model);
    let a = SteadyOptions::default()
        .solve(&model, &model.params(), &mut nominal)
        .unwrap();
    let mut rest = driveline::analyses::chock::rest_state(&sc.spec, &model).unwrap();
    let open_meshes = ["M1_LL", "M2_UR"]
        .iter()
        .filter(|m| {
            model
                .element_output(&model.params(), m, "contact_state", &rest)
                .unwrap()
                == 0.0
        })
        .count();
    assert_eq!(open_meshes, 2, "the start must have meshes out of contact");
    let b = SteadyOptions::default()
        .solve(&model, &model.params(), &mut rest)
        .unwrap();
    eprintln!(
        "from the undeformed guess: {} iterations, speed x {:.10}; from rest: {} iterations, speed x {:.10}",
        a.iterations, a.speed_scale, b.iterations, b.speed_scale
    );
    // Both are equilibria of the same train; they differ only by how the four locked
    // load paths were assembled (tooth positions inside the backlash at the start), which
    // shifts the torque split by ~5e-4 and the speed by ~3e-6. Tolerance 1e-4 on the speed
    // and 2e-3 on every mesh moment: well above that assembly effect, far below the
    // 25 % share of one path that a wrong flank would move.
    assert!(((b.speed_scale - a.speed_scale) / a.speed_scale).abs() < 1e-4);
    for m in [
        "M1_UR", "M1_LR", "M1_UL", "M1_LL", "M2_UR", "M2_LR", "M2_UL", "M2_LL",
    ] {
        let x = model
            .element_output(&model.params(), m, "moment_nm", &nominal)
            .unwrap();
        let y = model
            .element_output(&model.params(), m, "moment_nm", &rest)
            .unwrap();
        assert!(((y - x) / x).abs() < 2e-3, "{m}: {y} vs {x}");
    }
    assert!(b.residual_force < 1e-3 && b.residual_constraint < 1e-9);
}
