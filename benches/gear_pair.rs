//! Criterion group `gear_pair` (issue 3, benchmark section) on the `GearPair::benchmark()`
//! model:
//!
//! - `spur_3d`: from rest, 2 s at h = 1e-4, rho_inf = 0.9 (20 000 fixed steps); Exudyn 1.13
//!   takes 0.28 s for this run with a generic constant-matrix object.
//! - `steady_direct`: the direct stationary steady state from the nominal speed pattern.
//! - `periodic`: the periodic steady state with a 10 % first-harmonic mesh-stiffness
//!   variation over the mesh cycle of a 25-tooth pinion (64 steps per mesh period), with
//!   one period of mesh force and transmission error recorded.
//!
//! The model is compiled once; each iteration starts from a fresh state.

use criterion::{Criterion, criterion_group, criterion_main};
use driveline::elements::gear_mesh::MeshHarmonic;
use driveline::model::{Model, State};
use driveline::reference::GearPair;
use driveline::solvers::periodic::{Cycle, PeriodicOptions};
use driveline::solvers::sensors::SensorSpec;
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::hint::black_box;

/// The nominal speed pattern (ratio 4), undeformed: the steady solvers' starting guess.
fn nominal(model: &Model) -> State {
    let mut s = State::initial(model);
    for (body, w) in [("pinion", 200.0), ("gear", -50.0)] {
        let id = model.node_id(body).expect("body");
        s.v[model.nodes()[id.index()].dof_offset + 3] = w;
    }
    s
}

fn bench(c: &mut Criterion) {
    let gp = GearPair::benchmark();
    let model = gp.builder().compile().expect("gear pair compiles");
    let ripple = MeshHarmonic {
        order: 1,
        amplitude: 0.1,
        phase: 0.0,
    };
    let varying = gp
        .builder_with_mesh(|m| m.stiffness_variation(25, vec![ripple]))
        .compile()
        .expect("gear pair with stiffness variation compiles");
    let channels = [
        SensorSpec::Element {
            element: "mesh".into(),
            quantity: "mesh_force_n".into(),
        },
        SensorSpec::Element {
            element: "mesh".into(),
            quantity: "transmission_error_rad".into(),
        },
    ];

    let mut g = c.benchmark_group("gear_pair");
    g.sample_size(20);
    g.bench_function("spur_3d", |b| {
        b.iter(|| {
            let mut state = State::initial(&model);
            let opts = TransientOptions {
                step: 1e-4,
                rho_inf: 0.9,
                ..Default::default()
            };
            let mut ga = GeneralizedAlpha::new(&model, &model.params(), opts).expect("options");
            ga.initialize(&mut state).expect("initial state");
            ga.run(&mut state, 2.0, &mut ()).expect("run");
            black_box(state.v[9])
        })
    });
    g.bench_function("steady_direct", |b| {
        b.iter(|| {
            let mut state = nominal(&model);
            SteadyOptions::default()
                .solve(&model, &model.params(), &mut state)
                .expect("steady");
            black_box(state.v[9])
        })
    });
    g.bench_function("periodic", |b| {
        b.iter(|| {
            let mut state = nominal(&varying);
            let sol = PeriodicOptions::default()
                .solve(
                    &varying,
                    &varying.params(),
                    &mut state,
                    &Cycle::mesh("pinion", 25),
                    &channels,
                )
                .expect("periodic");
            black_box(sol.channels[0].peak_to_peak)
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
