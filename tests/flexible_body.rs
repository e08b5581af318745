//! The reduced shaft line as a flexible body inside the multibody system: spinning at
//! 140 rpm on its bearing constraints under gravity, it has the static FE reactions.

use driveline::fe;
use driveline::model::Params;
use driveline::prelude::*;
use driveline::reference::shaft_line;
use driveline::reference::spinning_line::spinning_shaft_line;
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

const W: f64 = 14.6608; // 140 rpm

fn model(options: fe::ReductionOptions) -> (Model, fe::ReducedModel) {
    spinning_shaft_line(&options, W).unwrap()
}

fn fe_reactions() -> Vec<f64> {
    let sys = shaft_line::supported_line().assemble().unwrap();
    let sol = fe::solve_static(&sys, &sys.gravity_load(), &[]).unwrap();
    shaft_line::BEARINGS
        .iter()
        .map(|name| sol.reaction[6 * sys.node_index(&(*name).into()).unwrap() + 2])
        .collect()
}

#[test]
fn spinning_shaft_line_has_static_fe_reactions() {
    let exact = fe_reactions();
    let (m, _) = model(shaft_line::default_options());
    // direct steady state at 140 rpm
    let mut s = State::initial(&m);
    let rep = SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let mut worst: f64 = 0.0;
    for (i, name) in shaft_line::BEARINGS.iter().enumerate() {
        let r = m
            .element_output(&m.params(), name, "force_z_n", &s)
            .unwrap();
        worst = worst.max(((r - exact[i]) / exact[i]).abs());
    }
    eprintln!(
        "direct steady state ({} it., speed scale {:.9}): worst bearing reaction error {worst:.2e}",
        rep.iterations, rep.speed_scale
    );
    // Tolerance 1e-8 relative: the basis reproduces the static boundary response exactly
    // (constraint modes), the spin adds no load on an axisymmetric line, and the hub adds
    // 1e-6 kg (1e-5 N of weight).
    assert!(worst < 1e-8);

    // time integration: 10 s at 140 rpm (23 revolutions), released from the undeformed
    // line; Rayleigh damping (alpha = 2/s: zeta = 3 % at the first lateral modes, ~5 Hz)
    // lets the sag vibration decay; the reaction is averaged over the last second
    let mut opts = shaft_line::default_options();
    opts.damping = fe::Damping::Rayleigh {
        alpha: 2.0,
        beta: 1e-4,
    };
    let (m, _) = model(opts);
    let mut s = State::initial(&m);
    let opts = TransientOptions {
        step: 1e-3,
        rho_inf: 0.6,
        ..Default::default()
    };
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let tb = m.element_id("TB").unwrap();
    let mut sum = 0.0;
    let mut cnt = 0.0;
    let mut obs = |model: &Model, _: &Params, st: &State| {
        if st.t > 9.0 {
            sum += model
                .element_outputs(&model.params(), tb, st)
                .iter()
                .find(|o| o.name == "force_z_n")
                .unwrap()
                .value;
            cnt += 1.0;
        }
        true
    };
    ga.run(&mut s, 10.0, &mut obs).unwrap();
    let tb_mean = sum / cnt;
    let e = (tb_mean - exact[0]) / exact[0];
    eprintln!(
        "time integration: thrust-bearing reaction {tb_mean:.3} N (FE {:.3} N), rel. error {e:.2e}",
        exact[0]
    );
    // Tolerance 1e-5: the vibration has decayed by e^-9 at 9 s; what is left is its
    // remainder and the averaging over a non-integer number of residual periods.
    assert!(e.abs() < 1e-5);
}
