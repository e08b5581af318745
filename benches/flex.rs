//! Flexible shaft benchmarks (criterion group `flex`):
//! - `reduce_shaftline`: Craig-Bampton of the 436-element reference line, 78 constraint +
//!   12 fixed-interface modes = 90 (the paper's count);
//! - `reduce_shaftline_cutoff`: the same line with the default 250 Hz cut-off and the
//!   acceleration correction vectors (176 coordinates);
//! - `eigen_20m`: lowest 20 modes of a 20 m solid steel shaft, d = 0.5 m, 80 elements,
//!   simply supported at 0, 10, 20 m (axial and torsion held at 0 m), sparse solver;
//! - `cb_20m_12`, `cb_20m_24`: its Craig-Bampton reduction with interfaces at the three
//!   supports and 12 / 24 fixed-interface modes.
//! - `shaftline_3s`: 3 s (30 000 steps of 1e-4 s, rho_inf 0.9) of the reduced reference line
//!   (90 modes) spinning at 140 rpm on its thrust and ten line-bearing constraints under
//!   gravity, the flange spin prescribed, from the undeformed line (the model of
//!   `reference_models::spinning_line`, as in `tests/flexible_body.rs`).

use criterion::{Criterion, criterion_group, criterion_main};
use driveline::fe;
use driveline::fe::{
    BeamModel, DofMask, EigenOptions, Material, ModeSelection, NodeRef, ReductionOptions, Segment,
    ShaftLineSpec, ShearModel,
};
use driveline::prelude::*;
use driveline::reference::shaft_line;
use driveline::reference::spinning_line::spinning_shaft_line;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::hint::black_box;

fn shaft_20m() -> BeamModel {
    ShaftLineSpec {
        x_start: 0.0,
        segments: vec![Segment {
            x_end: 20.0,
            outer: 0.5,
            inner: 0.0,
        }],
        material: Material::steel(),
        max_element_length: 0.25,
        points: vec![("S0".into(), 0.0), ("S1".into(), 10.0), ("S2".into(), 20.0)],
        shear: ShearModel::Timoshenko,
        rotary_inertia: true,
    }
    .mesh()
    .expect("constant data")
}

fn flex_benches(c: &mut Criterion) {
    let line = shaft_line::shaft_line().assemble().expect("reference line");
    let ifs = shaft_line::interface_nodes();
    let paper = shaft_line::paper_options();
    c.bench_function("reduce_shaftline", |b| {
        b.iter(|| fe::reduce(black_box(&line), &ifs, &paper).expect("reduce"))
    });
    let default = shaft_line::default_options();
    c.bench_function("reduce_shaftline_cutoff", |b| {
        b.iter(|| fe::reduce(black_box(&line), &ifs, &default).expect("reduce"))
    });

    let mut supported = shaft_20m();
    for s in ["S0", "S1", "S2"] {
        supported.fix(s, DofMask::LATERAL).expect("node");
    }
    supported
        .fix("S0", DofMask::AXIAL.union(DofMask::TORSION))
        .expect("node");
    let supported = supported.assemble().expect("20 m shaft");
    let eig = EigenOptions::default();
    c.bench_function("eigen_20m", |b| {
        b.iter(|| fe::modes(black_box(&supported), 20, &eig).expect("modes"))
    });

    let free = shaft_20m().assemble().expect("20 m shaft");
    let supports: Vec<NodeRef> = ["S0", "S1", "S2"].iter().map(|&s| s.into()).collect();
    for n in [12, 24] {
        let o = ReductionOptions {
            selection: ModeSelection::Count(n),
            ..Default::default()
        };
        c.bench_function(&format!("cb_20m_{n}"), |b| {
            b.iter(|| fe::reduce(black_box(&free), &supports, &o).expect("reduce"))
        });
    }
}

fn shaftline_3s(c: &mut Criterion) {
    let (model, _) =
        spinning_shaft_line(&shaft_line::paper_options(), 14.6608).expect("spinning line");
    let opts = TransientOptions {
        step: 1e-4,
        rho_inf: 0.9,
        ..Default::default()
    };
    let mut g = c.benchmark_group("flex");
    g.sample_size(10);
    g.bench_function("shaftline_3s", |b| {
        b.iter(|| {
            let mut s = State::initial(&model);
            let mut ga = GeneralizedAlpha::new(&model, &model.params(), opts).expect("integrator");
            ga.initialize(&mut s).expect("initial accelerations");
            black_box(ga.run(&mut s, 3.0, &mut ()).expect("run").steps)
        })
    });
    g.finish();
}

// Criterion's HTML charts need a system font this project does not assume (plots of our
// own use the shipped DejaVu font); the medians are printed either way.
criterion_group! {
    name = flex;
    config = Criterion::default().without_plots();
    targets = flex_benches, shaftline_3s
}
criterion_main!(flex);
