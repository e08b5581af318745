//! Criterion group `reference` on the two reference scenarios of
//! `docs/reference-gearbox.md` (12 bodies and the case, 26 bearings, 8 meshes,
//! 4 quill shafts, 2 coupling joints, the 90-mode shaft line; 254 DOFs):
//!
//! - `compile_resilient`: scenario text (embedded) to a compiled `Model`: parse, validate,
//!   mesh and reduce the 110 m shaft line (Craig-Bampton, 90 modes), assemble.
//! - `steady_hard`, `steady_resilient`: the direct steady state from the nominal speed
//!   pattern (what `driveline compare` runs first).
//! - `run_hard_3s`: the paper's schedule, 30 000 generalized-alpha steps (h = 1e-4 s,
//!   rho_inf = 0.9) of the hard-mounted train from its steady state (real time is 3 s).
//!
//! The model is compiled once per benchmark; each iteration starts from a fresh state.

use criterion::{Criterion, criterion_group, criterion_main};
use driveline::io::scenario::Scenario;
use driveline::model::{Model, State};
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::hint::black_box;

fn reference(name: &str) -> (Scenario, Model) {
    let sc = Scenario::open(name).expect("built-in reference scenario");
    let model = sc.compile().expect("reference scenario compiles");
    (sc, model)
}

fn steady(model: &Model) -> State {
    let mut s = State::initial(model);
    SteadyOptions::default()
        .solve(model, &model.params(), &mut s)
        .expect("steady state");
    s
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("reference");
    g.sample_size(10);
    g.bench_function("compile_resilient", |b| {
        b.iter(|| black_box(reference("resilient").1.n_dof()))
    });
    for name in ["hard_mounted", "resilient"] {
        let (_, model) = reference(name);
        let label = if name == "hard_mounted" {
            "steady_hard"
        } else {
            "steady_resilient"
        };
        g.bench_function(label, |b| b.iter(|| black_box(steady(&model).v[3])));
    }
    let (sc, model) = reference("hard_mounted");
    let base = steady(&model);
    let opts = TransientOptions {
        step: sc.spec.analysis.step,
        rho_inf: sc.spec.analysis.rho_inf,
        ..Default::default()
    };
    g.bench_function("run_hard_3s", |b| {
        b.iter(|| {
            let mut s = base.clone();
            let mut ga = GeneralizedAlpha::new(&model, &model.params(), opts).expect("integrator");
            ga.initialize(&mut s).expect("initial accelerations");
            black_box(ga.run(&mut s, base.t + 3.0, &mut ()).expect("run").steps)
        })
    });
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
