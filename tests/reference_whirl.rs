//! The hard-mounted reference train has one weakly unstable mode: the forward whirl of the
//! propeller on the aft line span, destabilised by the propeller torque acting about the
//! tilting propeller axis (a follower torque). Two methods must agree on it: the damped
//! modes of the linearisation about the direct steady state, and the growth of that
//! whirl in a time integration from the same state.

use driveline::io::scenario::Scenario;
use driveline::model::Params;
use driveline::model::{Model, State};
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalOptions, Whirl};
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::f64::consts::PI;

#[test]
fn propeller_whirl_growth_rate_linear_vs_time_integration() {
    let sc = Scenario::open("hard_mounted").unwrap();
    let model = sc.compile().unwrap();
    let mut steady = State::initial(&model);
    SteadyOptions::default()
        .solve(&model, &model.params(), &mut steady)
        .unwrap();

    // Linear: the modes below 20 Hz, exactly one with negative damping.
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &steady)
        .unwrap();
    let opts = ModalOptions {
        max_frequency_hz: Some(20.0),
        ..Default::default()
    };
    let set = opts.modes(&lin).unwrap();
    let unstable: Vec<_> = set
        .modes
        .iter()
        .filter(|m| m.frequency_hz > 0.1 && m.damping_ratio < 0.0)
        .collect();
    assert_eq!(
        unstable.len(),
        1,
        "{:?}",
        unstable.iter().map(|m| m.frequency_hz).collect::<Vec<_>>()
    );
    let mode = unstable[0];
    assert_eq!(mode.whirl, Whirl::Forward);
    assert!(mode.kinetic_fraction("propeller") > 0.5);
    let f = mode.frequency_hz;
    let sigma_linear = mode.eigenvalue.re;
    eprintln!(
        "linear: {f:.4} Hz, zeta {:.3e}, growth {sigma_linear:.4} 1/s",
        mode.damping_ratio
    );

    // Time integration from the steady state with the propeller given a 10 mm/s lateral
    // velocity. The complex signal w = v_y + i v_z separates forward whirl (positive
    // frequencies) from backward whirl; its +f component is demodulated over 1 s windows.
    let prop = model.node_id("propeller").unwrap();
    let mut s = steady.clone();
    let dof = model.nodes()[prop.index()].dof_offset;
    s.v[dof + 1] += 0.01;
    let an = &sc.spec.analysis;
    let topts = TransientOptions {
        step: an.step,
        rho_inf: an.rho_inf,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&model, &model.params(), topts).unwrap();
    ga.initialize(&mut s).unwrap();
    let t0 = s.t;
    let mut samples: Vec<(f64, f64, f64)> = Vec::new();
    let mut obs = |m: &Model, _: &Params, st: &State| {
        let v = st.node_velocity(m, prop);
        samples.push((st.t - t0, v[1], v[2]));
        true
    };
    ga.run(&mut s, t0 + 4.0, &mut obs).unwrap();
    let amplitude = |a: f64, b: f64| {
        let (mut re, mut im, mut n) = (0.0, 0.0, 0.0);
        for &(t, vy, vz) in samples.iter().filter(|x| x.0 > a && x.0 <= b) {
            // (vy + i vz) e^{-i 2 pi f t}
            let (c, sn) = ((2.0 * PI * f * t).cos(), (2.0 * PI * f * t).sin());
            re += vy * c + vz * sn;
            im += vz * c - vy * sn;
            n += 1.0;
        }
        (re * re + im * im).sqrt() / n
    };
    // Windows of 1 s from 1 s on (the better damped modes excited by the kick have decayed
    // by then: the lowest other lateral modes carry zeta >= 3e-4 but lie >= 1 Hz away,
    // which a 1 s window resolves).
    let pts: Vec<(f64, f64)> = (1..4)
        .map(|k| (k as f64 + 0.5, amplitude(k as f64, k as f64 + 1.0).ln()))
        .collect();
    let n = pts.len() as f64;
    let (mt, ml) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sigma_transient = pts.iter().map(|p| (p.0 - mt) * (p.1 - ml)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mt).powi(2)).sum::<f64>();
    eprintln!(
        "time integration: growth {sigma_transient:.4} 1/s (log amplitudes {:?})",
        pts.iter().map(|p| p.1).collect::<Vec<_>>()
    );
    // Tolerance 5 % (measured: 0.8 %): over the 3 s fitted the amplitude grows by only 30 %,
    // and the leakage of the neighbouring modes into a 1 s window (a few % of amplitude)
    // moves single-window slopes by ~2 %; the generalized-alpha's algorithmic damping at
    // omega h = 0.004 is ~1e-8 and negligible. A wrong sign or scale of the propeller
    // torque's follower terms changes the growth by 100 %.
    assert!(
        (sigma_transient - sigma_linear).abs() <= 0.05 * sigma_linear,
        "linear {sigma_linear} vs transient {sigma_transient}"
    );
}
