//! The periodic solver on a 1-DOF oscillator whose periodic response is known in closed
//! form: a mass on a spring-damper, forced (and in one test parametrically excited) through
//! the spin angle of a rotor turning at constant speed, like a mesh excitation.
//!
//! References, all computed here independently of the solver:
//! - continuous: the forced response `X = F / (k - m W^2 + i c W)`, and for the parametric
//!   case Hill's harmonic balance with 41 harmonics (converged to round-off);
//! - discrete: the periodic orbit of the generalized-alpha recurrences at `h = T / N`
//!   (Chung & Hulbert 1993, with the equation of motion at `t_{n+1}` as in Arnold & Bruls
//!   2007), by its transfer function for harmonic forcing and by a direct solve of the
//!   `4 N` periodic recurrences for the parametric case. The shooting solution must equal
//!   the discrete one to Newton tolerance, and approach the continuous one at second order.

use driveline::elements::loads::UserLoad;
use driveline::error::SolveError;
use driveline::model::connector::relative_twist;
use driveline::prelude::*;
use driveline::solvers::periodic::{Cycle, PeriodicOptions, PeriodicSolution};
use driveline::solvers::sensors::SensorSpec;
use nalgebra::{Complex, DMatrix, DVector, Vector3};
use std::f64::consts::PI;

const M: f64 = 2.0;
const K: f64 = 2e5;
/// 5 % of critical: `2 zeta sqrt(k m)`.
const C: f64 = 2.0 * 0.05 * 632.455_532_033_675_9;
const Y0: f64 = 1.0;
/// Rotor speed `T_d / c_load` (rad/s) and orders per revolution.
const DRIVE: f64 = 100.0;
const LOAD: f64 = 1.0;
const Z: u32 = 2;
const RHO: f64 = 0.9;

/// Force on the mass along y, `F1 cos(z theta) + F2 cos(2 z theta)`, and a stiffness
/// modulation `-eps k cos(z theta) (y - y0)`, with `theta` the rotor's spin angle. It does
/// not act back on the rotor, so the rotor turns at exactly `DRIVE / LOAD`.
#[derive(Debug)]
struct AngleExcitation {
    f1: f64,
    f2: f64,
    eps: f64,
}

impl Connector for AngleExcitation {
    fn name(&self) -> &str {
        "excitation"
    }
    fn kind(&self) -> &'static str {
        "angle_excitation"
    }
    fn markers(&self) -> Vec<String> {
        vec!["ground".into(), "rotor".into(), "mass".into()]
    }
    fn memory_len(&self) -> usize {
        1
    }
    fn init_memory(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        mem[0] = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), 0.0);
    }
    fn commit(&self, k: &Kinematics<'_, f64>, mem: &mut [f64]) {
        mem[0] = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), mem[0]);
    }
    fn eval<T: Real>(&self, k: &Kinematics<'_, T>, out: &mut ConnectorOut<'_, T>) {
        let th = relative_twist(k.marker(0), k.marker(1), &Vector3::x(), k.memory[0]);
        let z = Z as f64;
        let y = k.marker(2).position.y - T::cst(Y0);
        let f = th.scale(z).cos().scale(self.f1) + th.scale(2.0 * z).cos().scale(self.f2)
            - th.scale(z).cos() * y.scale(self.eps * K);
        k.apply_force(out, 2, &Vector3::new(T::zero(), f, T::zero()));
    }
}

fn mass_and_mount(b: &mut ModelBuilder) {
    b.add_body(
        RigidBody::new("mass")
            .mass(M)
            .inertia_diag([0.1, 0.1, 0.1])
            .position([0.0, Y0, 0.0]),
    );
    b.add_marker(Marker::new("mass_seat", "ground").at([0.0, Y0, 0.0]));
    b.add_connector(
        Bushing::new("mount", "mass_seat", "mass")
            .stiffness_diag([K, K, K, 1e3, 1e3, 1e3])
            .damping_diag([C, C, C, 1.0, 1.0, 1.0]),
    );
}

fn rotor_model(excitation: AngleExcitation, inertia: [f64; 3]) -> Model {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("rotor")
            .mass(10.0)
            .inertia_diag(inertia)
            .angular_velocity([50.0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("rotor_seat", "ground"));
    b.add_connector(RevoluteJoint::new("bearing", "rotor_seat", "rotor"));
    b.add_connector(ConstantLoad::torque(
        "drive",
        "rotor",
        [DRIVE, 0.0, 0.0],
        LoadFrame::Global,
    ));
    b.add_connector(SpeedTorque::new(
        "load",
        "rotor",
        "ground",
        TorqueLaw::Linear { c: LOAD },
    ));
    mass_and_mount(&mut b);
    b.add_connector(excitation);
    b.compile().unwrap()
}

fn channels() -> Vec<SensorSpec> {
    vec![
        SensorSpec::BodyPosition {
            body: "mass".into(),
            component: 1,
        },
        SensorSpec::SpinAngle {
            a: "rotor_seat".into(),
            b: "rotor".into(),
        },
        SensorSpec::BodySpeed {
            body: "rotor".into(),
            axis: [1.0, 0.0, 0.0],
        },
    ]
}

fn solve(m: &Model, n: usize) -> PeriodicSolution {
    solve_with(m, n, true)
}

/// `fresh`: a fresh Newton matrix every step, so that every step is solved to its
/// tolerance (1e-12 m) and the shooting solution is the discrete orbit to round-off. With
/// the default modified Newton the engine's stopping rule trusts a contraction rate measured
/// up to 5 steps earlier, and here (stiffness changing along the period) leaves step errors
/// of ~1e-10 m: measured 1.2e-6 of the amplitude on the parametric orbit.
fn solve_with(m: &Model, n: usize, fresh: bool) -> PeriodicSolution {
    let mut s = State::initial(m);
    let mut opts = PeriodicOptions {
        steps_per_period: n,
        ..PeriodicOptions::default()
    };
    opts.transient.reuse_jacobian = !fresh;
    let sol = opts
        .solve(
            m,
            &m.params(),
            &mut s,
            &Cycle::mesh("rotor", Z),
            &channels(),
        )
        .unwrap();
    eprintln!("N = {n}: T = {:.12e} s, {:?}", sol.period, sol.report);
    sol
}

/// Generalized-alpha parameters from rho_inf (Chung & Hulbert 1993).
fn alpha(rho: f64) -> (f64, f64, f64, f64) {
    let am = (2.0 * rho - 1.0) / (rho + 1.0);
    let af = rho / (rho + 1.0);
    let g = 0.5 + af - am;
    (am, af, g, 0.25 * (g + 0.5) * (g + 0.5))
}

/// Discrete receptance `X / F` of the generalized-alpha recurrences for forcing
/// `F e^{i w t_n}`: with every sequence `~ zeta^n`, `zeta = e^{i w h}`,
/// `(zeta - 1) X = h V + h^2 ((1/2 - beta) + beta zeta) A'`,
/// `(zeta - 1) V = h ((1 - gamma) + gamma zeta) A'`,
/// `((1 - am) zeta + am) A' = ((1 - af) zeta + af) A`, `m A + c V + k X = F`.
fn discrete_receptance(w: f64, h: f64) -> Complex<f64> {
    let (am, af, g, b) = alpha(RHO);
    let zeta = Complex::from_polar(1.0, w * h);
    let one = Complex::new(1.0, 0.0);
    let ratio = ((one - af) * zeta + af) / ((one - am) * zeta + am); // A' / A
    let q = h * ((one - g) + g * zeta) / (zeta - one); // V / A'
    let p = (h * q + h * h * ((0.5 - b) + b * zeta)) / (zeta - one); // X / A'
    p / (M / ratio + C * q + K * p)
}

fn continuous_receptance(w: f64) -> Complex<f64> {
    Complex::new(1.0, 0.0) / Complex::new(K - M * w * w, C * w)
}

#[test]
fn harmonic_forcing_matches_discrete_and_continuous_closed_forms() {
    let (f1, f2) = (100.0, 40.0);
    let m = rotor_model(AngleExcitation { f1, f2, eps: 0.0 }, [0.5, 0.3, 0.3]);
    let w_rotor = DRIVE / LOAD;
    let big_w = Z as f64 * w_rotor;
    let mut errors = Vec::new();
    for n in [64, 256] {
        let sol = solve(&m, n);
        let h = sol.period / n as f64;
        let y = sol.channel("mass.position_y_m").unwrap();
        // the rotor turns at exactly T_d / c: no excitation acts on it
        let e_speed = (sol.reference_speed - w_rotor) / w_rotor;
        let e_period = sol.period * big_w / (2.0 * PI) - 1.0;
        eprintln!("speed error {e_speed:.2e}, period error {e_period:.2e}");
        // 1e-12: the speed is steady, the period condition exact to the tolerance 1e-10 rad
        assert!(e_speed.abs() < 1e-12 && e_period.abs() < 1e-12);
        // mean: no mean force, the mass stays at y0 (1e-12 m, the periodicity tolerance)
        assert!((y.mean - Y0).abs() < 1e-12, "{}", y.mean - Y0);
        for (order, f) in [(1usize, f1), (2, f2)] {
            let w = order as f64 * big_w;
            let a = y.harmonic(order).unwrap().amplitude;
            let a_d = f * discrete_receptance(w, h).norm();
            let a_c = f * continuous_receptance(w).norm();
            let (ed, ec) = ((a - a_d) / a_d, (a - a_c) / a_c);
            eprintln!(
                "N = {n}, harmonic {order}: {a:.12e}, discrete {a_d:.12e} ({ed:.2e}), continuous {a_c:.12e} ({ec:.2e})"
            );
            // 1e-8: Newton's periodicity tolerance 1e-10 m against amplitudes of 1e-3 m,
            // with the integrator's step tolerance 1e-12 m
            assert!(ed.abs() < 1e-8, "discrete, order {order}");
            errors.push(ec);
        }
        // no other harmonics: the system is linear
        assert!(y.harmonic(3).unwrap().amplitude < 1e-9 * y.harmonic(1).unwrap().amplitude);
    }
    // continuous: a second-order method, so 4x the steps shrink the error 16x
    for order in 0..2 {
        let ratio = errors[order] / errors[order + 2];
        eprintln!(
            "harmonic {}: error ratio N = 64 / 256: {ratio:.3}",
            order + 1
        );
        assert!((ratio - 16.0).abs() < 1.0);
        // at N = 64 the second harmonic has 32 steps per its period: (2 pi / 32)^2 / 2.4
        assert!(errors[order].abs() < 2e-2);
    }
}

/// The periodic orbit of the discrete recurrences with stiffness `k (1 + eps cos(z theta_n))`
/// and the forcing, `theta_n = theta0 + n 2 pi / (z N)`: `4 N` linear equations in
/// `(x_n, v_n, a_n, A_n)`, indices modulo `N`. Returns `x_n - y0`.
fn discrete_periodic(eps: f64, f1: f64, f2: f64, theta0: f64, h: f64, n: usize) -> Vec<f64> {
    let (am, af, g, b) = alpha(RHO);
    let mut a = DMatrix::<f64>::zeros(4 * n, 4 * n);
    let mut rhs = DVector::<f64>::zeros(4 * n);
    let (x, v, al, ac) = (0, n, 2 * n, 3 * n);
    for i in 0..n {
        let j = (i + 1) % n;
        let th = theta0 + i as f64 * 2.0 * PI / (Z as f64 * n as f64);
        let zt = Z as f64 * th;
        let r = 4 * i;
        a[(r, x + j)] = 1.0;
        a[(r, x + i)] = -1.0;
        a[(r, v + i)] = -h;
        a[(r, al + i)] = -h * h * (0.5 - b);
        a[(r, al + j)] = -h * h * b;
        a[(r + 1, v + j)] = 1.0;
        a[(r + 1, v + i)] = -1.0;
        a[(r + 1, al + i)] = -h * (1.0 - g);
        a[(r + 1, al + j)] = -h * g;
        a[(r + 2, al + j)] = 1.0 - am;
        a[(r + 2, al + i)] = am;
        a[(r + 2, ac + j)] = -(1.0 - af);
        a[(r + 2, ac + i)] = -af;
        a[(r + 3, ac + i)] = M;
        a[(r + 3, v + i)] = C;
        a[(r + 3, x + i)] = K * (1.0 + eps * zt.cos());
        rhs[r + 3] = f1 * zt.cos() + f2 * (2.0 * zt).cos();
    }
    let sol = a.lu().solve(&rhs).unwrap();
    (0..n).map(|i| sol[x + i]).collect()
}

/// Hill's method for the continuous periodic solution of
/// `m x'' + c x' + k (1 + eps cos(W t + p)) x = f1 cos(W t + p) + f2 cos(2 W t + 2 p)`:
/// harmonics `-K..K` of `x = sum X_j e^{i j W t}`. Returns `X_0..X_K`.
fn hill(eps: f64, f1: f64, f2: f64, w: f64, p: f64, kmax: usize) -> Vec<Complex<f64>> {
    let nn = 2 * kmax + 1;
    let mut a = DMatrix::<Complex<f64>>::zeros(nn, nn);
    let mut rhs = DVector::<Complex<f64>>::zeros(nn);
    for r in 0..nn {
        let j = r as f64 - kmax as f64;
        a[(r, r)] = Complex::new(K - M * j * j * w * w, C * j * w);
        if r > 0 {
            a[(r, r - 1)] = Complex::from_polar(0.5 * eps * K, p);
        }
        if r + 1 < nn {
            a[(r, r + 1)] = Complex::from_polar(0.5 * eps * K, -p);
        }
        let jj = r as i64 - kmax as i64;
        match jj.abs() {
            1 => rhs[r] = Complex::from_polar(0.5 * f1, jj as f64 * p),
            2 => rhs[r] = Complex::from_polar(0.5 * f2, jj as f64 * p),
            _ => {}
        }
    }
    let x = a.lu().solve(&rhs).unwrap();
    x.iter().skip(kmax).copied().collect()
}

#[test]
fn parametric_excitation_matches_discrete_periodic_orbit_and_hill() {
    let (eps, f1, f2) = (0.2, 100.0, 40.0);
    let m = rotor_model(AngleExcitation { f1, f2, eps }, [0.5, 0.3, 0.3]);
    let big_w = Z as f64 * DRIVE / LOAD;
    let mut errs = Vec::new();
    for n in [64, 256] {
        let sol = solve(&m, n);
        let h = sol.period / n as f64;
        let y = sol.channel("mass.position_y_m").unwrap();
        let theta0 = sol.channel("rotor.spin_angle_rad").unwrap().values[0];
        // discrete: pointwise over the period
        let xd = discrete_periodic(eps, f1, f2, theta0, h, n);
        let amp = y.peak_to_peak / 2.0;
        let worst = (0..n)
            .map(|i| (y.values[i] - Y0 - xd[i]).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "N = {n}: pointwise vs discrete orbit {worst:.3e} m ({:.2e} of the amplitude)",
            worst / amp
        );
        // 1e-8 of the amplitude (1e-3 m): Newton's periodicity tolerance 1e-10 m
        assert!(worst < 1e-8 * amp);
        // continuous (Hill, 41 harmonics): mean offset from the parametric mixing and the
        // first three harmonics
        let xc = hill(eps, f1, f2, big_w, Z as f64 * theta0, 20);
        let mut e = vec![(y.mean - Y0 - xc[0].re) / xc[0].re];
        for (k, x) in xc.iter().enumerate().take(4).skip(1) {
            let a = y.harmonic(k).unwrap().amplitude;
            let ac = 2.0 * x.norm();
            e.push((a - ac) / ac);
        }
        eprintln!(
            "N = {n}: mean {:.6e} vs Hill {:.6e}; relative errors (mean, h1, h2, h3) {e:?}",
            y.mean - Y0,
            xc[0].re
        );
        errs.push(e);
    }
    // the default modified Newton: within 1e-5 of the amplitude (measured 1.2e-6, see
    // `solve_with`)
    let sol = solve_with(&m, 64, false);
    let y = sol.channel("mass.position_y_m").unwrap();
    let theta0 = sol.channel("rotor.spin_angle_rad").unwrap().values[0];
    let xd = discrete_periodic(eps, f1, f2, theta0, sol.period / 64.0, 64);
    let worst = (0..64)
        .map(|i| (y.values[i] - Y0 - xd[i]).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "default options: pointwise vs discrete orbit {:.2e} of the amplitude",
        worst / (y.peak_to_peak / 2.0)
    );
    assert!(worst < 1e-5 * y.peak_to_peak / 2.0);
    for (k, (e64, e256)) in errs[0].iter().zip(&errs[1]).enumerate() {
        let ratio = e64 / e256;
        eprintln!("term {k}: error ratio N = 64 / 256: {ratio:.3}");
        // second order: 16x for 4x the steps; at N = 64 harmonic k has N / k steps per its
        // period and an error below (2 pi k / N)^2 / 2 (the mean counts as k = 1)
        assert!((ratio - 16.0).abs() < 1.5, "term {k}");
        let bound = 0.5 * (2.0 * PI * k.max(1) as f64 / 64.0).powi(2);
        assert!(e64.abs() < bound, "term {k}");
    }
}

#[test]
fn time_periodic_forcing_matches_discrete_closed_form() {
    // no rotor: a force F cos(W t) in time, the period given, nothing spins
    let big_w = 300.0;
    let f = 100.0;
    let mut b = ModelBuilder::new();
    mass_and_mount(&mut b);
    b.add_element(Box::new(UserLoad::new("force", "mass", move |t, _| {
        (
            Vector3::new(0.0, f * (big_w * t).cos(), 0.0),
            Vector3::zeros(),
        )
    })));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let n = 64;
    let opts = PeriodicOptions {
        steps_per_period: n,
        ..PeriodicOptions::default()
    };
    let period = 2.0 * PI / big_w;
    let sol = opts
        .solve(
            &m,
            &m.params(),
            &mut s,
            &Cycle::Time { period },
            &channels()[..1],
        )
        .unwrap();
    eprintln!("{:?}", sol.report);
    assert_eq!(sol.period, period);
    assert_eq!(sol.reference_speed, 0.0);
    let h = period / n as f64;
    let x = discrete_receptance(big_w, h) * f;
    let y = &sol.channels[0];
    let mut worst: f64 = 0.0;
    for (k, t) in sol.time.iter().enumerate() {
        let want = Y0 + (x * Complex::from_polar(1.0, big_w * t)).re;
        worst = worst.max((y.values[k] - want).abs());
    }
    eprintln!(
        "pointwise vs discrete closed form {worst:.3e} m of {:.3e}",
        x.norm()
    );
    // 1e-8 of the amplitude: the time phase is fixed by the forcing, so this checks the
    // phase as well as the amplitude
    assert!(worst < 1e-8 * x.norm());
}

#[test]
fn spinning_body_must_be_axisymmetric_unless_whole_revolutions() {
    let exc = || AngleExcitation {
        f1: 100.0,
        f2: 0.0,
        eps: 0.0,
    };
    // transverse inertias 0.3 and 0.4: a half-revolution shift is not a symmetry
    let m = rotor_model(exc(), [0.5, 0.3, 0.4]);
    let mut s = State::initial(&m);
    match PeriodicOptions::default().solve(&m, &m.params(), &mut s, &Cycle::mesh("rotor", Z), &[]) {
        Err(SolveError::SteadyStateNotFound { reason }) => {
            eprintln!("{reason}");
            assert!(reason.contains("'rotor'") && reason.contains("axisymmetric"));
        }
        other => panic!("{other:?}"),
    }
    // over a whole revolution it is: the response to the once-per-half-revolution force
    // repeats twice, so its odd harmonics of the revolution vanish
    let mut s = State::initial(&m);
    let cycle = Cycle::Spin {
        body: "rotor".into(),
        angle: 2.0 * PI,
    };
    let sol = PeriodicOptions::default()
        .solve(&m, &m.params(), &mut s, &cycle, &channels())
        .unwrap();
    let y = sol.channel("mass.position_y_m").unwrap();
    let (a1, a2) = (
        y.harmonic(1).unwrap().amplitude,
        y.harmonic(2).unwrap().amplitude,
    );
    eprintln!("whole revolution: harmonics 1 {a1:.3e}, 2 {a2:.3e}");
    assert!(a1 < 1e-9 * a2);
    // the forcing, sampled 32 times per its period: the discrete closed form at that step
    let w = Z as f64 * DRIVE / LOAD;
    let a_d = 100.0 * discrete_receptance(w, sol.period / 64.0).norm();
    eprintln!("harmonic 2 {a2:.12e} vs discrete {a_d:.12e}");
    assert!(((a2 - a_d) / a_d).abs() < 1e-8);
}
