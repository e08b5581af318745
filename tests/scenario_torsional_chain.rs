//! The torsional-chain scenario file gives the same model as the chain built in code
//! (`reference_models::TorsionalChain::benchmark(10)`): same DOF and constraint counts, and
//! the same final speeds after 0.2 s of generalized-alpha integration.

use driveline::io::scenario::Scenario;
use driveline::model::{Model, State};
use driveline::reference::TorsionalChain;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

fn run(model: &Model, opts: TransientOptions, t_end: f64) -> Vec<f64> {
    let mut state = State::initial(model);
    let mut ga = GeneralizedAlpha::new(model, &model.params(), opts).unwrap();
    ga.initialize(&mut state).unwrap();
    ga.run(&mut state, t_end, &mut ()).unwrap();
    (1..=10)
        .map(|i| {
            let id = model.node_id(&TorsionalChain::disk(i)).unwrap();
            state.node_velocity(model, id)[3]
        })
        .collect()
}

#[test]
fn scenario_file_matches_the_chain_built_in_code() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/torsional_chain.urdf"
    );
    let sc = Scenario::from_file(path).unwrap();
    assert!(sc.warnings.is_empty(), "{:?}", sc.warnings);
    let from_file = sc.compile().unwrap();
    let in_code = TorsionalChain::benchmark(10).builder().compile().unwrap();
    assert_eq!(from_file.n_dof(), in_code.n_dof());
    assert_eq!(from_file.n_multipliers(), in_code.n_multipliers());
    assert_eq!(from_file.total_mass(), in_code.total_mass());
    // the file's analysis settings are the benchmark's: h = 1e-4 s, rho_inf = 0.9
    let a = &sc.spec.analysis;
    assert_eq!((a.step, a.rho_inf, a.end_time), (1e-4, 0.9, 0.2));
    let opts = TransientOptions {
        step: a.step,
        rho_inf: a.rho_inf,
        ..Default::default()
    };
    let w_file = run(&from_file, opts, a.end_time);
    let w_code = run(&in_code, opts, 0.2);
    for (i, (a, b)) in w_file.iter().zip(&w_code).enumerate() {
        let rel = (a - b).abs() / b.abs();
        eprintln!("disk{}: file {a:.15e} code {b:.15e} rel {rel:.2e}", i + 1);
        // Same equations, same order of unknowns; only the markers' frames (the springs'
        // child markers sit at the parent's position) differ, which changes round-off only.
        assert!(rel <= 1e-12, "disk{}: {a} vs {b}", i + 1);
    }
    // and the chain is really spinning up (not a trivially equal zero state)
    assert!(w_code[9] > 30.0, "{w_code:?}");
}
