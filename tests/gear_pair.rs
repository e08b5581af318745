//! The gear-pair benchmark model: time integration to steady state against the closed form.

use driveline::model::State;
use driveline::reference::GearPair;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

#[test]
fn gear_pair_settles_to_closed_form() {
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    let mut s = State::initial(&m);
    let mut ga = GeneralizedAlpha::new(&m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    let stats = ga.run(&mut s, 2.0, &mut ()).unwrap();
    let (wg, f, d, fb) = gp.closed_form();
    let gear = m.node_id("gear").unwrap();
    let w = s.node_velocity(&m, gear)[3];
    let mf = m
        .element_output(&m.params(), "mesh", "mesh_force_n", &s)
        .unwrap();
    let md = m
        .element_output(&m.params(), "mesh", "deflection_m", &s)
        .unwrap();
    let b = m
        .element_output(&m.params(), "gear_fore_bearing", "force_magnitude_n", &s)
        .unwrap();
    eprintln!("{stats:?}");
    eprintln!(
        "gear speed {w:.6} ({wg}), mesh force {mf:.3} ({f:.3}), deflection {md:.7e} ({d:.7e}), bearing {b:.3} ({fb:.3})"
    );
    // Tolerance 1e-5 relative: after 2 s the speed transient (time constant 0.06 s) has
    // decayed to ~1e-14; the mesh and bearing vibration (damped, 2-10 % of critical) too.
    assert!(((w - wg) / wg).abs() < 1e-5);
    assert!(((mf - f) / f).abs() < 1e-5);
    assert!(((md - d) / d).abs() < 1e-5);
    assert!(((b - fb) / fb).abs() < 1e-5);
}

#[test]
fn gear_pair_direct_steady_state_matches_closed_form_and_settled_run() {
    use driveline::solvers::steady::SteadyOptions;
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    // initial guess: the nominal speed pattern (ratio 4), not the answer
    let mut s = State::initial(&m);
    let p = m.node_id("pinion").unwrap().index();
    let g = m.node_id("gear").unwrap().index();
    s.v[m.nodes()[p].dof_offset + 3] = 200.0;
    s.v[m.nodes()[g].dof_offset + 3] = -50.0;
    let t0 = std::time::Instant::now();
    let rep = SteadyOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let wall = t0.elapsed();
    let (wg, f, d, fb) = gp.closed_form();
    let w = s.node_velocity(&m, m.node_id("gear").unwrap())[3];
    let mf = m
        .element_output(&m.params(), "mesh", "mesh_force_n", &s)
        .unwrap();
    let md = m
        .element_output(&m.params(), "mesh", "deflection_m", &s)
        .unwrap();
    let b = m
        .element_output(&m.params(), "gear_fore_bearing", "force_magnitude_n", &s)
        .unwrap();
    eprintln!("{rep:?} in {wall:?}");
    eprintln!(
        "direct: gear speed {w:.9} ({wg}), mesh force {mf:.6} ({f:.6}), deflection {md:.9e} ({d:.9e}), bearing {b:.6} ({fb:.6})"
    );
    // Tolerance 1e-9 relative: the direct solution is exact up to Newton's tolerance.
    assert!(((w - wg) / wg).abs() < 1e-9);
    assert!(((mf - f) / f).abs() < 1e-9);
    assert!(((md - d) / d).abs() < 1e-9);
    assert!(((b - fb) / fb).abs() < 1e-9);
    // power balance: drive power = load power (no relative motion, nothing dissipated)
    let pin = 10e3 * s.node_velocity(&m, m.node_id("pinion").unwrap())[3];
    let pload = m
        .element_output(&m.params(), "load", "power_w", &s)
        .unwrap();
    eprintln!("power in {pin:.6} W, load {pload:.6} W");
    assert!(((pin + pload) / pin).abs() < 1e-6);
}

#[test]
fn direct_steady_state_equals_settled_time_integration() {
    use driveline::solvers::sensors::SensorSpec;
    use driveline::solvers::settle::{SettleOptions, SettleRule, run_to_steady_state};
    use driveline::solvers::steady::SteadyOptions;
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    let el = |e: &str, q: &str| SensorSpec::Element {
        element: e.into(),
        quantity: q.into(),
    };
    let channels = vec![
        SensorSpec::BodySpeed {
            body: "gear".into(),
            axis: [1.0, 0.0, 0.0],
        },
        SensorSpec::BodySpeed {
            body: "pinion".into(),
            axis: [1.0, 0.0, 0.0],
        },
        el("mesh", "mesh_force_n"),
        el("mesh", "deflection_m"),
        el("mesh", "transmission_error_rad"),
        el("gear_fore_bearing", "force_magnitude_n"),
        el("pinion_aft_bearing", "force_magnitude_n"),
    ];
    let settle = SettleOptions {
        rule: SettleRule::Detect {
            window: 0.2,
            rel_tol: 1e-7,
            abs_tol: 1e-12,
        },
        average: 0.2,
        sample: 1e-3,
        max_time: 5.0,
    };
    let mut st = State::initial(&m);
    let settled = run_to_steady_state(
        &m,
        &m.params(),
        &mut st,
        TransientOptions::default(),
        settle,
        &channels,
    )
    .unwrap();
    let mut sd = State::initial(&m);
    sd.set_angular_velocity(&m, "pinion", [400.0, 0.0, 0.0])
        .unwrap();
    sd.set_angular_velocity(&m, "gear", [-100.0, 0.0, 0.0])
        .unwrap();
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut sd)
        .unwrap();
    let mut direct = driveline::solvers::sensors::Recorder::new(&m, &channels, 0.0).unwrap();
    let dv = direct.measure(&m, &m.params(), &sd);
    eprintln!("settled at {:.3} s", settled.settle_time);
    for (i, name) in settled.names.iter().enumerate() {
        let rel = (settled.mean[i] - dv[i]) / dv[i];
        eprintln!(
            "{name}: settled {:.9e}, direct {:.9e}, rel. diff {rel:.2e}",
            settled.mean[i], dv[i]
        );
        // Tolerance 1e-5 (issue): both are the same equilibrium; the settled value carries
        // the Newton tolerance of 1e4 steps and the last 1e-7 of the transient.
        assert!(rel.abs() < 1e-5, "{name}");
    }
}
