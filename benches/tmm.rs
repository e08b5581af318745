//! Criterion group `tmm`: the first 10 torsional and first 10 bending frequencies of the
//! reference shaft line (`fe::reference`), by the transfer-matrix method (with and without
//! its FE Sturm-count check) and by the finite elements of `src/fe` (assembly included,
//! only the DOFs of the motion free).

use criterion::{Criterion, criterion_group, criterion_main};
use driveline::analyses::tmm;
use driveline::analyses::tmm::{FreeVibrationOptions, free_vibration};
use driveline::fe;
use driveline::fe::{DofMask, EigenOptions};
use std::hint::black_box;

fn fe_first_ten(keep: &[usize]) -> Vec<f64> {
    let mut model = driveline::reference::shaft_line::supported_line();
    let mask = DofMask(std::array::from_fn(|i| !keep.contains(&i)));
    for n in 0..model.nodes.len() {
        model.fix(n, mask).expect("node exists");
    }
    let sys = model.assemble().expect("reference line assembles");
    fe::modes(&sys, 10, &EigenOptions::default())
        .expect("modes")
        .frequencies_hz()
}

fn tmm_first_ten(chain: &tmm::Chain, f_max: f64, check: bool) -> Vec<f64> {
    let mut o = FreeVibrationOptions::up_to(f_max);
    o.fe_check = check;
    let f = free_vibration(chain, &o).expect("roots").frequencies_hz();
    assert!(f.len() >= 10);
    f[..10].to_vec()
}

fn bench(c: &mut Criterion) {
    let tors = driveline::reference::tmm_line::torsional_chain().expect("chain");
    let bend = driveline::reference::tmm_line::bending_chain().expect("chain");
    let mut g = c.benchmark_group("tmm");
    g.sample_size(20);
    g.bench_function("torsion_tmm_checked", |b| {
        b.iter(|| black_box(tmm_first_ten(&tors, 140.0, true)))
    });
    g.bench_function("torsion_tmm", |b| {
        b.iter(|| black_box(tmm_first_ten(&tors, 140.0, false)))
    });
    g.bench_function("torsion_fe", |b| b.iter(|| black_box(fe_first_ten(&[3]))));
    g.bench_function("bending_tmm_checked", |b| {
        b.iter(|| black_box(tmm_first_ten(&bend, 26.0, true)))
    });
    g.bench_function("bending_tmm", |b| {
        b.iter(|| black_box(tmm_first_ten(&bend, 26.0, false)))
    });
    g.bench_function("bending_fe", |b| {
        b.iter(|| black_box(fe_first_ten(&[1, 5])))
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
