//! Criterion group `sweep`: the UUV shaft paper's stiffness x speed grid (8 x 9 points, orders 1x and
//! 2x) of the UUV shaft, closed form (modal models included) serial and parallel, and with
//! a time-domain run in every point (rayon, 2 cores on the reference machine).

use criterion::{Criterion, criterion_group, criterion_main};
use driveline::analyses::torsional::TimeDomainOptions;
use driveline::reference::uuv_sweep;
use driveline::reference::uuv_sweep::SweepSpec;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let spec = SweepSpec::seed001();
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10);
    g.bench_function("seed001_8x9_closed_form_serial", |b| {
        b.iter(|| black_box(uuv_sweep::run(&spec, false).expect("sweep")))
    });
    g.bench_function("seed001_8x9_closed_form_parallel", |b| {
        b.iter(|| black_box(uuv_sweep::run(&spec, true).expect("sweep")))
    });
    let mut td = spec.clone();
    td.time_domain = Some(TimeDomainOptions::default());
    g.bench_function("seed001_8x9_time_domain_parallel", |b| {
        b.iter(|| black_box(uuv_sweep::run(&td, true).expect("sweep")))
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
