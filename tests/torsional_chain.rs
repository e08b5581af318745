//! The torsional chain (N = 10) at t = 2 s against the exact solution of its linear ODE.

use driveline::model::{ModelBuilder, State};
use driveline::reference::TorsionalChain;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

fn run(n: usize, h: f64) -> (f64, f64) {
    let chain = TorsionalChain::benchmark(n);
    let model = ModelBuilder::compile(chain.builder()).unwrap();
    let mut state = State::initial(&model);
    let opts = TransientOptions {
        step: h,
        rho_inf: 0.9,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&model, &model.params(), opts).unwrap();
    ga.initialize(&mut state).unwrap();
    let stats = ga.run(&mut state, 2.0, &mut ()).unwrap();
    eprintln!("{stats:?}");
    let last = model.node_id(&TorsionalChain::disk(n)).unwrap();
    let w = state.node_velocity(&model, last)[3];
    let twist = model
        .element_output(
            &model.params(),
            &TorsionalChain::spring(1),
            "twist_rad",
            &state,
        )
        .unwrap();
    (w, twist)
}

#[test]
fn chain_n10_matches_matrix_exponential() {
    // Exact: omega_N = 98.170962 rad/s, twist of spring 1 (disk1 - disk2 sense: disk 2
    // relative to disk 1) = -9.978787e-4 rad (scipy expm of the 20-state ODE).
    let (w, twist) = run(10, 1e-4);
    eprintln!("omega_N = {w:.9}, twist = {twist:.9e}");
    // Tolerance: the error of a generalized-alpha code of the same order at the same h
    // (Exudyn 1.13: 98.171132 and 9.979486e-4), plus 1 % of that error for the rounding of
    // the published 7-digit values.
    let exudyn_w_err = (98.171132f64 - 98.170962).abs() * 1.01;
    let exudyn_t_err = (9.979486e-4f64 - 9.978787e-4).abs() * 1.01;
    assert!(
        (w - 98.170962).abs() <= exudyn_w_err,
        "omega error {}",
        (w - 98.170962).abs()
    );
    assert!(
        (twist.abs() - 9.978787e-4).abs() <= exudyn_t_err,
        "twist error"
    );
}
