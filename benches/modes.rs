//! Criterion group `modes` (issue 6, benchmark section): linearisation plus all modes, and
//! Campbell sweeps, on named reference models.
//!
//! - `gear_pair`: linearise the benchmark gear pair about its direct steady state and
//!   compute all damped (gyroscopic) modes with energy shares.
//! - `campbell_gear_pair_100`: 100 pinion speeds from rest to twice the steady speed, MAC
//!   tracking, 1x and mesh orders.
//!
//! - `reference_hard`: linearise the hard-mounted reference gearbox (254 DOFs) about its
//!   direct steady state and compute all modes below 500 Hz with energy shares.
//! - `campbell_100`: 100 speeds of HSP_R from rest to 3600 rpm on the hard-mounted
//!   reference, modes below 100 Hz tracked, 1x and 2x orders.
//! - `synthesize`: the whole suspension synthesis of the reference (coupled 6x6 objective,
//!   full-model constraints on the direct steady state, up to 300 evaluations).

use criterion::{
    BenchmarkGroup, Criterion, criterion_group, criterion_main, measurement::WallTime,
};
use driveline::analyses::synthesis::{Objective, SynthesisOptions};
use driveline::model::{Model, State};
use driveline::reference::gearbox::{paper_synthesis_options, synthesize_reference};
use driveline::reference::{GearPair, ReferenceGearbox};
use driveline::solvers::campbell::{CampbellOptions, ExcitationOrder};
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::ModalOptions;
use driveline::solvers::steady::SteadyOptions;
use std::f64::consts::PI;
use std::hint::black_box;

/// Linearise `model` about `base` and solve its modes with `opts`, per iteration.
fn bench_modes(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    model: &Model,
    base: &State,
    opts: &ModalOptions,
) {
    g.bench_function(name, |b| {
        b.iter(|| {
            let lin = LinearizeOptions::default()
                .linearize(model, &model.params(), base)
                .expect("linearise");
            black_box(opts.modes(&lin).expect("modes").modes.len())
        })
    });
}

/// A Campbell sweep of `opts` about `base`, per iteration.
fn bench_campbell(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    model: &Model,
    base: &State,
    opts: &CampbellOptions,
) {
    g.bench_function(name, |b| {
        b.iter(|| {
            black_box(
                opts.run(model, &model.params(), base)
                    .expect("campbell")
                    .tracks
                    .len(),
            )
        })
    });
}

/// The gear pair at its steady state (pinion 4x the gear's speed pattern).
fn gear_pair_steady() -> (Model, State) {
    let model = GearPair::benchmark()
        .builder()
        .compile()
        .expect("gear pair compiles");
    let mut s = State::initial(&model);
    s.set_angular_velocity(&model, "pinion", [200.0, 0.0, 0.0])
        .unwrap();
    s.set_angular_velocity(&model, "gear", [-50.0, 0.0, 0.0])
        .unwrap();
    SteadyOptions::default()
        .solve(&model, &model.params(), &mut s)
        .expect("steady state");
    (model, s)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("modes");
    let (model, base) = gear_pair_steady();
    bench_modes(&mut g, "gear_pair", &model, &base, &ModalOptions::default());
    let n = base.v[3].abs() * 30.0 / PI;
    let mut opts = CampbellOptions::new("pinion", CampbellOptions::rpm_range(0.0, 2.0 * n, 100));
    opts.orders = vec![
        ExcitationOrder::once_per_revolution("pinion"),
        ExcitationOrder::mesh("mesh", "pinion", 20),
    ];
    g.sample_size(20);
    bench_campbell(&mut g, "campbell_gear_pair_100", &model, &base, &opts);

    let hard = ReferenceGearbox::hard()
        .build()
        .expect("reference compiles");
    let mut s = State::initial(&hard);
    SteadyOptions::default()
        .solve(&hard, &hard.params(), &mut s)
        .expect("reference steady state");
    let below = ModalOptions {
        max_frequency_hz: Some(500.0),
        ..ModalOptions::default()
    };
    bench_modes(&mut g, "reference_hard", &hard, &s, &below);
    let mut copts = CampbellOptions::new("HSP_R", CampbellOptions::rpm_range(0.0, 3600.0, 100));
    copts.modal.max_frequency_hz = Some(100.0);
    copts.orders = vec![
        ExcitationOrder::once_per_revolution("HSP_R"),
        ExcitationOrder::harmonic("HSP_R", 2.0),
    ];
    g.sample_size(10);
    bench_campbell(&mut g, "campbell_100", &hard, &s, &copts);
    let sopts = SynthesisOptions {
        objective: Objective::Coupled,
        ..paper_synthesis_options()
    };
    g.bench_function("synthesize", |b| {
        b.iter(|| {
            black_box(
                synthesize_reference(&sopts)
                    .expect("synthesis")
                    .evaluations
                    .len(),
            )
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
