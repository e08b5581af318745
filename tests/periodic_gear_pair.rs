//! Periodic steady state of the gear-pair benchmark (issue 3 part 4) against long time
//! integration and the closed form.
//!
//! The long runs start from rest and use the same integrator at the step `T / N` of the
//! periodic solution, with a fresh Newton matrix every step (`reuse_jacobian: false`): the
//! default modified Newton keeps the factorisation of the start (at rest, where the
//! quadratic load has no damping) for the whole run, and its residual-based acceptance then
//! leaves a small systematic torque that settles the speed 1.7e-8 low (measured: 399.9999895
//! instead of 399.9999964 rad/s at abs_tol 1e-12). With fresh matrices the long run settles
//! onto the shooting solution to 4e-12.

use driveline::analyses::signals::{fundamental_amplitude, peak_to_peak};
use driveline::elements::gear_mesh::MeshHarmonic;
use driveline::error::SolveError;
use driveline::model::{Model, State};
use driveline::reference::GearPair;
use driveline::solvers::periodic::{Cycle, PeriodicOptions, PeriodicSolution};
use driveline::solvers::sensors::{Recorder, SensorSpec};
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::f64::consts::PI;

const TEETH: u32 = 25;

/// The nominal speed pattern (ratio 4) at half the operating speed, undeformed.
fn nominal(m: &Model) -> State {
    let mut s = State::initial(m);
    let p = m.node_id("pinion").unwrap().index();
    let g = m.node_id("gear").unwrap().index();
    s.v[m.nodes()[p].dof_offset + 3] = 200.0;
    s.v[m.nodes()[g].dof_offset + 3] = -50.0;
    s
}

const FORCE: usize = 0;
const TE: usize = 1;
const ANGLE: usize = 9;

fn channels() -> Vec<SensorSpec> {
    let el = |e: &str, q: &str| SensorSpec::Element {
        element: e.into(),
        quantity: q.into(),
    };
    let pos = |b: &str, c: usize| SensorSpec::BodyPosition {
        body: b.into(),
        component: c,
    };
    vec![
        el("mesh", "mesh_force_n"),
        el("mesh", "transmission_error_rad"),
        el("mesh", "deflection_m"),
        SensorSpec::BodySpeed {
            body: "pinion".into(),
            axis: [1.0, 0.0, 0.0],
        },
        SensorSpec::BodySpeed {
            body: "gear".into(),
            axis: [1.0, 0.0, 0.0],
        },
        el("gear_fore_bearing", "force_magnitude_n"),
        pos("pinion", 1),
        pos("pinion", 2),
        pos("gear", 2),
        SensorSpec::SpinAngle {
            a: "mesh_ref".into(),
            b: "pinion".into(),
        },
    ]
}

fn solve(m: &Model, n: usize) -> PeriodicSolution {
    let opts = PeriodicOptions {
        steps_per_period: n,
        ..PeriodicOptions::default()
    };
    solve_with(m, opts)
}

fn solve_with(m: &Model, opts: PeriodicOptions) -> PeriodicSolution {
    let n = opts.steps_per_period;
    let mut s = nominal(m);
    let t = std::time::Instant::now();
    let sol = opts
        .solve(
            m,
            &m.params(),
            &mut s,
            &Cycle::mesh("pinion", TEETH),
            &channels(),
        )
        .unwrap();
    eprintln!(
        "N = {n}: T = {:.12e} s, pinion {:.10} rad/s, {:?} in {:?}",
        sol.period,
        sol.reference_speed,
        sol.report,
        t.elapsed()
    );
    assert!(*sol.report.history.last().unwrap() <= 1.0);
    sol
}

/// Samples of `channels()` over one period of a long run from rest at step `h`, after
/// `settle` seconds: `n + 1` samples per channel.
fn long_run(m: &Model, h: f64, settle: f64, n: usize) -> Vec<Vec<f64>> {
    let opts = TransientOptions {
        step: h,
        abs_tol: 1e-12,
        rel_tol: 1e-10,
        reuse_jacobian: false,
        ..TransientOptions::default()
    };
    let mut s = State::initial(m);
    let mut ga = GeneralizedAlpha::new(m, &m.params(), opts).unwrap();
    ga.initialize(&mut s).unwrap();
    let k_settle = (settle / h).round() as usize;
    for k in 0..k_settle {
        ga.step(&mut s, h).unwrap();
        s.t = (k + 1) as f64 * h;
    }
    let mut rec = Recorder::new(m, &channels(), 0.0).unwrap();
    rec.record(m, &m.params(), &s);
    for k in 0..n {
        ga.step(&mut s, h).unwrap();
        s.t = (k_settle + k + 1) as f64 * h;
        rec.record(m, &m.params(), &s);
    }
    rec.values
}

/// Tolerances of a comparison with the long run: pointwise error relative to the ripple
/// (peak-to-peak), and relative error of the mean speed.
struct Tolerances {
    pointwise: f64,
    speed: f64,
}

/// Compare the periodic solution with a settled long run from rest at the same step.
fn compare_with_long_run(m: &Model, label: &str, opts: PeriodicOptions, tol: Tolerances) {
    let n = opts.steps_per_period;
    let sol = solve_with(m, opts);
    let h = sol.period / n as f64;
    // 2 s: the speed transient (time constant 0.06 s) has decayed to e^-33, the long run
    // advances by delta per period to 1e-12 rad (measured).
    let lr = long_run(m, h, 2.0, n);
    let delta = 2.0 * PI / TEETH as f64;

    // mean speed from the long run's angle advance over the period
    let w_long = (lr[ANGLE][n] - lr[ANGLE][0]) / sol.period;
    let e_w = (w_long - sol.reference_speed) / sol.reference_speed;
    eprintln!(
        "{label}: mean pinion speed long {w_long:.10} vs periodic {:.10} ({e_w:.2e})",
        sol.reference_speed
    );
    assert!(e_w.abs() < tol.speed);

    // pointwise at equal mesh angle: find the fraction of the period where the periodic
    // solution's pinion angle equals the long run's (mod delta), interpolate, compare
    let ang = sol.channel("pinion.spin_angle_rad").unwrap();
    for (ci, c) in sol.channels.iter().enumerate().take(ANGLE) {
        let mut worst: f64 = 0.0;
        for (k, th) in lr[ANGLE].iter().enumerate() {
            let d = (th - ang.values[0]).rem_euclid(delta);
            let d = if d > 0.5 * delta { d - delta } else { d };
            let mut f = d / delta;
            for _ in 0..10 {
                f -= (ang.value_at(f) - ang.values[0] - d) / delta;
            }
            worst = worst.max((c.value_at(f) - lr[ci][k]).abs());
        }
        let x = &lr[ci][..n];
        let mean = x.iter().sum::<f64>() / n as f64;
        let p2p = peak_to_peak(x).unwrap();
        let scale = c.peak_to_peak.max(1e-12 * c.mean.abs());
        eprintln!(
            "{label}: {}: pointwise {worst:.3e} ({:.2e} of p2p {:.6e}), mean {:.10e} vs {mean:.10e}, sampled p2p {p2p:.6e}",
            c.name,
            worst / scale,
            c.peak_to_peak,
            c.mean
        );
        assert!(worst <= tol.pointwise * scale, "{}", c.name);
        // mean within 1e-9 relative (plus 1e-6 of the ripple for near-zero means)
        assert!(
            (mean - c.mean).abs() <= 1e-9 * c.mean.abs() + 1e-6 * c.peak_to_peak,
            "{}",
            c.name
        );
        // sampled peak-to-peak: the long run samples other angles; the sampled extreme of
        // a harmonic A cos lies within A (1 - cos(pi / N)) of the true one, per side
        let a: f64 = c.harmonics.iter().map(|h| h.amplitude).sum();
        let bound = 2.0 * a * (1.0 - (PI / n as f64).cos()) + 1e-6 * scale;
        assert!((p2p - c.peak_to_peak).abs() <= bound, "{}", c.name);
    }
    // harmonic amplitudes of mesh force and TE, the long run's by the independent
    // single-bin DFT of `signals`
    for ci in [FORCE, TE] {
        let c = &sol.channels[ci];
        for k in 1..=3 {
            let a_long =
                fundamental_amplitude(&lr[ci][..n], h, k as f64 / sol.period, 1e-6).unwrap();
            let a = c.harmonic(k).unwrap().amplitude;
            eprintln!(
                "{label}: {} harmonic {k}: {a:.9e} vs long {a_long:.9e}",
                c.name
            );
            // 1e-6 of the first harmonic: phase-independent, same orbit
            assert!((a - a_long).abs() <= 1e-6 * c.harmonics[0].amplitude);
        }
    }
}

fn with_stiffness_variation() -> Model {
    let h = MeshHarmonic {
        order: 1,
        amplitude: 0.1,
        phase: 0.0,
    };
    GearPair::benchmark()
        .builder_with_mesh(|m| m.stiffness_variation(TEETH, vec![h]))
        .compile()
        .unwrap()
}

fn with_static_te() -> Model {
    let te = vec![
        MeshHarmonic {
            order: 1,
            amplitude: 5e-6,
            phase: 0.0,
        },
        MeshHarmonic {
            order: 2,
            amplitude: 1e-6,
            phase: 0.5,
        },
    ];
    GearPair::benchmark()
        .builder_with_mesh(|m| m.static_transmission_error(TEETH, te))
        .compile()
        .unwrap()
}

/// Default options: each shot keeps its first factorisation for its 64 steps (modified
/// Newton), whose stopping rule leaves errors of order the step tolerance (1e-12 m) with a
/// systematic sign: deflections off by ~1e-12 m, 1e-7 of the TE ripple (measured 2e-7), and
/// the mean speed by ~1e-11 (measured 4e-12 and 2e-11).
const DEFAULT_TOL: Tolerances = Tolerances {
    pointwise: 1e-6,
    speed: 1e-9,
};

#[test]
fn stiffness_variation_agrees_with_long_time_integration() {
    let m = with_stiffness_variation();
    compare_with_long_run(
        &m,
        "10 % stiffness",
        PeriodicOptions::default(),
        DEFAULT_TOL,
    );
    // With a fresh Newton matrix every step the shots and the long run are the same map
    // solved to 1e-12: measured 1.5e-9 of the ripple pointwise and 5e-14 on the speed.
    let mut sharp = PeriodicOptions::default();
    sharp.transient.reuse_jacobian = false;
    let tol = Tolerances {
        pointwise: 2e-8,
        speed: 1e-12,
    };
    compare_with_long_run(&m, "10 % stiffness, fresh matrices", sharp, tol);
}

#[test]
fn static_transmission_error_agrees_with_long_time_integration() {
    let m = with_static_te();
    compare_with_long_run(&m, "static TE", PeriodicOptions::default(), DEFAULT_TOL);
}

#[test]
fn static_te_response_is_linear_above_resonance() {
    // With constant stiffness the mesh is linear: the force ripple is the static TE seen
    // through the dynamic stiffness of the train, so doubling the TE doubles every
    // harmonic of the force and leaves its mean (T_p / r_bp, momentum balance) unchanged.
    let build = |s: f64| {
        let te = vec![MeshHarmonic {
            order: 1,
            amplitude: s * 5e-6,
            phase: 0.0,
        }];
        GearPair::benchmark()
            .builder_with_mesh(|m| m.static_transmission_error(TEETH, te))
            .compile()
            .unwrap()
    };
    let a = solve(&build(1.0), 64);
    let b = solve(&build(2.0), 64);
    let (fa, fb) = (&a.channels[FORCE], &b.channels[FORCE]);
    let r = fb.harmonics[0].amplitude / fa.harmonics[0].amplitude;
    let (_, f_cf, _, _) = GearPair::benchmark().closed_form();
    eprintln!(
        "amplitude ratio {r:.12}, means {:.9} {:.9} (closed form {f_cf:.9})",
        fa.mean, fb.mean
    );
    // 1e-6: geometric nonlinearity (tilts, the speed ripple) is second order in the TE
    assert!((r - 2.0).abs() < 1e-6);
    // the mean force is T_p / r_bp whatever the ripple: the pinion's angular momentum
    // returns after a period (1e-8 relative: the velocity residual 1e-10 rad/s over T)
    assert!(((fa.mean - f_cf) / f_cf).abs() < 1e-8);
    assert!(((fb.mean - f_cf) / f_cf).abs() < 1e-8);
}

#[test]
fn zero_variation_reduces_to_the_stationary_closed_form() {
    let gp = GearPair::benchmark();
    let m = gp.builder().compile().unwrap();
    let (wg, f, d, fb) = gp.closed_form();
    // from the nominal pattern at half speed, undeformed, without the stationary start:
    // Newton on the shooting equations must find speed and deflections itself
    let mut s = nominal(&m);
    let opts = PeriodicOptions {
        steady_start: false,
        warmup_periods: 0,
        ..PeriodicOptions::default()
    };
    let sol = opts
        .solve(
            &m,
            &m.params(),
            &mut s,
            &Cycle::mesh("pinion", TEETH),
            &channels(),
        )
        .unwrap();
    eprintln!("{:?}", sol.report);
    let t_cf = 2.0 * PI / TEETH as f64 / (4.0 * wg.abs());
    let checks = [
        ("period", sol.period, t_cf),
        ("gear speed", sol.channels[4].mean, wg),
        ("mesh force", sol.channels[FORCE].mean, f),
        ("deflection", sol.channels[2].mean, d),
        ("bearing", sol.channels[5].mean, fb),
    ];
    for (what, got, want) in checks {
        let e = (got - want) / want;
        eprintln!("{what}: {got:.12e} vs closed form {want:.12e} ({e:.2e})");
        // 1e-9: the periodicity tolerance 1e-10 m on deflections of 1e-4 m
        assert!(e.abs() < 1e-9, "{what}");
    }
    for c in &sol.channels[..ANGLE] {
        // stationary: no ripple beyond the periodicity tolerance
        assert!(
            c.peak_to_peak <= 1e-8 * c.mean.abs().max(1e-4),
            "{}",
            c.name
        );
    }

    // from the direct stationary steady state the shooting residual is already within
    // tolerance: no Newton iteration, and the values are the direct solver's
    let mut s = nominal(&m);
    let sol = PeriodicOptions::default()
        .solve(
            &m,
            &m.params(),
            &mut s,
            &Cycle::mesh("pinion", TEETH),
            &channels(),
        )
        .unwrap();
    let mut sd = nominal(&m);
    SteadyOptions::default()
        .solve(&m, &m.params(), &mut sd)
        .unwrap();
    let mut rec = Recorder::new(&m, &channels(), 0.0).unwrap();
    let direct = rec.measure(&m, &m.params(), &sd);
    eprintln!("{:?}", sol.report);
    assert_eq!(sol.report.iterations, 0);
    for (c, want) in sol.channels.iter().zip(&direct).take(ANGLE) {
        let e = (c.mean - want) / want.abs().max(1e-300);
        eprintln!(
            "{}: {:.12e} vs direct {want:.12e} ({e:.1e})",
            c.name, c.mean
        );
        // 1e-10: one period of integration of the exact stationary state (Newton 1e-12)
        assert!(e.abs() < 1e-10, "{}", c.name);
    }
}

#[test]
fn discretisation_error_is_second_order_in_the_step() {
    // The periodic orbit is that of the integrator at h = T / N. Halving h must shrink the
    // change of the ripple amplitude by 4 (generalized-alpha is second order), which gives
    // the integration error at N = 64 by Richardson extrapolation: about 2.2e-3 of the TE
    // ripple (the tolerance scale of any comparison with a run at another step).
    let m = with_stiffness_variation();
    let sols: Vec<PeriodicSolution> = [64, 128, 256].iter().map(|&n| solve(&m, n)).collect();
    for ci in [FORCE, TE] {
        let a: Vec<f64> = sols
            .iter()
            .map(|s| s.channels[ci].harmonics[0].amplitude)
            .collect();
        let ratio = (a[0] - a[1]) / (a[1] - a[2]);
        let extrapolated = a[2] + (a[2] - a[1]) / 3.0;
        let err64 = (a[0] - extrapolated) / extrapolated;
        eprintln!(
            "{}: first harmonic {a:?}, difference ratio {ratio:.4}, error at N = 64 {err64:.3e}",
            sols[0].channels[ci].name
        );
        assert!((ratio - 4.0).abs() < 0.2);
        assert!(err64.abs() < 5e-3);
    }
    // the mean speed does not depend on the step beyond 1e-10 (momentum balance)
    for s in &sols[1..] {
        assert!(((s.reference_speed - sols[0].reference_speed) / 400.0).abs() < 1e-10);
    }
}

#[test]
fn errors_are_typed_and_name_the_cause() {
    let m = with_stiffness_variation();
    let run = |cycle: Cycle, opts: PeriodicOptions, ch: &[SensorSpec]| {
        let mut s = nominal(&m);
        opts.solve(&m, &m.params(), &mut s, &cycle, ch)
    };
    let def = PeriodicOptions::default();
    // unknown reference body
    match run(Cycle::mesh("shaft", TEETH), def, &[]) {
        Err(SolveError::InvalidOptions(r)) => assert!(r.contains("shaft"), "{r}"),
        other => panic!("{other:?}"),
    }
    // zero teeth: infinite cycle angle
    assert!(matches!(
        run(Cycle::mesh("pinion", 0), def, &[]),
        Err(SolveError::InvalidOptions(_))
    ));
    // too few steps
    let few = PeriodicOptions {
        steps_per_period: 4,
        ..def
    };
    assert!(matches!(
        run(Cycle::mesh("pinion", TEETH), few, &[]),
        Err(SolveError::InvalidOptions(_))
    ));
    // a channel that does not exist
    let bad = [SensorSpec::Element {
        element: "mesh".into(),
        quantity: "nonsense".into(),
    }];
    match run(Cycle::mesh("pinion", TEETH), def, &bad) {
        Err(SolveError::InvalidOptions(r)) => assert!(r.contains("nonsense"), "{r}"),
        other => panic!("{other:?}"),
    }
    // not converged in one iteration from the half-speed start: names the mismatch
    let one = PeriodicOptions {
        max_iterations: 1,
        steady_start: false,
        warmup_periods: 0,
        ..def
    };
    match run(Cycle::mesh("pinion", TEETH), one, &[]) {
        Err(SolveError::SteadyStateNotFound { reason }) => {
            eprintln!("{reason}");
            assert!(
                reason.contains("did not converge in 1 iterations"),
                "{reason}"
            );
            assert!(reason.contains("body "), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    // a reference body that does not spin: nothing turns at all
    let mut s = State::initial(&m);
    match def.solve(&m, &m.params(), &mut s, &Cycle::mesh("pinion", TEETH), &[]) {
        Err(SolveError::SteadyStateNotFound { reason }) => {
            assert!(reason.contains("pinion"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
}
