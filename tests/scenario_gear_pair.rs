//! The gear-pair scenario file compiles to the benchmark model and reaches its closed-form
//! steady state.

use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::reference::GearPair;
use driveline::solvers::steady::SteadyOptions;
use std::path::Path;

#[test]
fn gear_pair_scenario_matches_the_closed_form() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/gear_pair.urdf");
    let m = Scenario::from_file(&p).unwrap().compile().unwrap();
    let code = GearPair::benchmark().builder().compile().unwrap();
    assert_eq!(
        (m.n_dof(), m.n_multipliers()),
        (code.n_dof(), code.n_multipliers())
    );
    let mut s = State::initial(&m);
    // nominal speed pattern (ratio 4) as the starting guess
    let (pi, gi) = (
        m.node_id("pinion").unwrap().index(),
        m.node_id("gear").unwrap().index(),
    );
    s.v[m.nodes()[pi].dof_offset + 3] = 200.0;
    s.v[m.nodes()[gi].dof_offset + 3] = -50.0;
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let (wg, f, d, fb) = GearPair::benchmark().closed_form();
    let w = s.node_velocity(&m, m.node_id("gear").unwrap())[3];
    let mf = m
        .element_output(&m.params(), "mesh", "mesh_force_n", &s)
        .unwrap();
    let md = m
        .element_output(&m.params(), "mesh", "deflection_m", &s)
        .unwrap();
    let b = m
        .element_output(&m.params(), "gear_fore", "force_magnitude_n", &s)
        .unwrap();
    // Tolerance 1e-9 relative: the direct steady state is exact up to Newton's tolerance.
    for (got, want) in [(w, wg), (mf, f), (md, d), (b, fb)] {
        assert!(((got - want) / want).abs() < 1e-9, "{got} vs {want}");
    }
}
