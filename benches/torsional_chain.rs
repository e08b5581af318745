//! Criterion group `torsional_chain`: N full 6-DOF disks on revolute joints, 2 s at
//! h = 1e-4 (20 000 fixed steps), rho_inf = 0.9 (issue "core engine", benchmark section).

use criterion::{Criterion, criterion_group, criterion_main};
use driveline::model::State;
use driveline::reference::TorsionalChain;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::hint::black_box;

fn run(n: usize) -> f64 {
    let model = TorsionalChain::benchmark(n)
        .builder()
        .compile()
        .expect("chain compiles");
    let mut state = State::initial(&model);
    let opts = TransientOptions {
        step: 1e-4,
        rho_inf: 0.9,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&model, &model.params(), opts).expect("options");
    ga.initialize(&mut state).expect("initial state");
    ga.run(&mut state, 2.0, &mut ()).expect("run");
    state.v[state.v.len() - 3]
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("torsional_chain");
    g.sample_size(10);
    for (id, n) in [("n10", 10), ("n100", 100), ("n1000", 1000)] {
        g.bench_function(id, |b| b.iter(|| black_box(run(n))));
    }
    g.finish();
}

// Criterion's HTML charts need a system font this project does not assume (plots of our
// own use the shipped DejaVu font); the medians are printed either way.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
