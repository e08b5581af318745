//! Couplings against closed forms: static stiffness of the flexible coupling, its torsional
//! mode between two spinning disks, Mancuso's moments (the couplings paper, Fig. 24), backlash, axial
//! friction lock-up and sliding, the disc coupling's nonlinear axial curve, the diaphragm
//! plate formulas (limits and energy vs equilibrium) and speed table, the fluid coupling's
//! damped torsional mode and absent bending transfer, equivalent linearisation, and the
//! flange equivalent.

use driveline::analyses::signals::{ImpulseOptions, impulse_natural_frequencies};
use driveline::analyses::tmm;
use driveline::analyses::tmm::{
    Boundary, C64, Chain, FreeVibrationOptions, Motion, Point, ResponseOptions, Spring,
};
use driveline::elements::coupling::diaphragm::{DiaphragmCoupling, DiaphragmPlate};
use driveline::elements::coupling::disc::DiscCoupling;
use driveline::elements::coupling::flexible::FlexibleCoupling;
use driveline::elements::coupling::fluid::{FluidCoupling, SpeedSource};
use driveline::elements::coupling::gear::GearCoupling;
use driveline::elements::coupling::linearization::{IterateOptions, equivalent_stiffness, iterate};
use driveline::elements::coupling::{FlangeEquivalent, MancusoParams, mancuso_moments};
use driveline::math::table::Table;
use driveline::model::Params;
use driveline::prelude::*;
use driveline::solvers::statics::StaticOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{UnitQuaternion, Vector3};
use std::f64::consts::PI;

/// A hub body on a coupling to ground, loaded by a force and a torque at its centre.
fn hub_on_ground<C: Connector>(
    c: C,
    force: [f64; 3],
    torque: [f64; 3],
    spin: f64,
) -> (Model, State) {
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("hub")
            .mass(2.0)
            .inertia_diag([3e-3, 2e-3, 2e-3])
            .angular_velocity([spin, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("g", "ground"));
    b.add_connector(c);
    b.add_connector(ConstantLoad::force("f", "hub", force, LoadFrame::Global));
    b.add_connector(ConstantLoad::torque("t", "hub", torque, LoadFrame::Global));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    StaticOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    (m, s)
}

fn pose(m: &Model, s: &State, body: &str) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let n = &m.nodes()[m.node_id(body).unwrap().0];
    let p = &s.rigid[n.config_offset];
    (p.position, p.orientation)
}

#[test]
fn flexible_coupling_static_stiffness() {
    let (ka, kr, kb, kt) = (2e5, 1e6, 2e3, 1.7e4);
    let c = FlexibleCoupling::new("c", "g", "hub")
        .axial(ka, 0.0)
        .radial(kr, 0.0)
        .bending(kb, 0.0)
        .torsion(kt, 0.0);
    let (f, t) = ([3.0, -5.0, 2.0], [0.4, 0.2, -0.3]);
    let (m, s) = hub_on_ground(c, f, t, 0.0);
    let (p, q) = pose(&m, &s, "hub");
    let (roll, pitch, yaw) = q.euler_angles();
    // translations are exactly linear in A's (ground) frame; the rotations are small
    // (2e-5 to 1.5e-4 rad): the geometric coupling of tilt and twist is their product, 1e-8
    let expect = [f[0] / ka, f[1] / kr, f[2] / kr];
    for i in 0..3 {
        eprintln!(
            "flexible static translation {i}: rel {:.2e}",
            (p[i] / expect[i] - 1.0).abs()
        );
        assert!(
            (p[i] / expect[i] - 1.0).abs() < 1e-12,
            "translation {i}: {} vs {}",
            p[i],
            expect[i]
        );
    }
    for (got, want) in [(roll, t[0] / kt), (pitch, t[1] / kb), (yaw, t[2] / kb)] {
        eprintln!(
            "flexible static rotation: rel {:.2e}",
            (got / want - 1.0).abs()
        );
        assert!((got / want - 1.0).abs() < 1e-3, "{got} vs {want}");
    }
    let twist = m.element_output(&m.params(), "c", "twist_rad", &s).unwrap();
    assert!((twist / (t[0] / kt) - 1.0).abs() < 1e-6);
}

#[test]
fn flexible_coupling_torsional_mode_between_spinning_disks() {
    // two disks spinning at 400 rad/s, joined by the coupling; an initial relative spin
    // rate starts the torsional mode w^2 = k (1/J1 + 1/J2)
    let (j1, j2, kt) = (2e-3, 3e-3, 3e3);
    let (w0, dw) = (400.0, 2.0);
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("d1")
            .mass(1.0)
            .inertia_diag([j1, 1e-3, 1e-3])
            .angular_velocity([w0 + dw * j2 / (j1 + j2), 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("d2")
            .mass(1.5)
            .inertia_diag([j2, 2e-3, 2e-3])
            .position([0.05, 0.0, 0.0])
            .angular_velocity([w0 - dw * j1 / (j1 + j2), 0.0, 0.0]),
    );
    b.add_marker(Marker::new("m1", "d1").at([0.025, 0.0, 0.0]));
    b.add_marker(Marker::new("m2", "d2").at([0.025, 0.0, 0.0]));
    b.add_connector(
        FlexibleCoupling::new("c", "m1", "m2")
            .torsion(kt, 0.0)
            .radial(1e7, 0.0)
            .axial(1e6, 0.0)
            .bending(5e3, 0.0),
    );
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let h = 2e-5;
    let mut ga = GeneralizedAlpha::new(
        &m,
        &m.params(),
        TransientOptions {
            step: h,
            rho_inf: 1.0,
            ..Default::default()
        },
    )
    .unwrap();
    ga.initialize(&mut s).unwrap();
    let mut twist = Vec::new();
    let mut obs = |mm: &Model, _: &Params, st: &State| {
        twist.push(
            mm.element_output(&mm.params(), "c", "twist_rad", st)
                .unwrap(),
        );
        true
    };
    ga.run(&mut s, 0.2, &mut obs).unwrap();
    // 400 rad/s over 0.2 s = 12.7 turns: the twist stays small and unwrapped
    let maxabs = twist.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let jeff = j1 * j2 / (j1 + j2);
    let wn = (kt / jeff).sqrt();
    assert!(
        (maxabs / (dw / wn) - 1.0).abs() < 1e-3,
        "amplitude {maxabs} vs {}",
        dw / wn
    );
    let mean = twist.iter().sum::<f64>() / twist.len() as f64;
    let x: Vec<f64> = twist.iter().map(|v| v - mean).collect();
    let peaks = impulse_natural_frequencies(
        &x,
        h,
        &ImpulseOptions {
            zero_pad_factor: 16,
            ..Default::default()
        },
    )
    .unwrap();
    let f = wn / (2.0 * PI);
    let top = peaks
        .iter()
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .unwrap();
    eprintln!("torsional mode: {} Hz vs {f} Hz", top.frequency);
    // undamped record of 0.2 s (~30 cycles): the rectangular-window peak interpolation
    // is good to ~1e-3 of the bin (5 Hz) and generalized-alpha's period error is 1e-6
    assert!((top.frequency / f - 1.0).abs() < 2e-3);
}

#[test]
fn mancuso_moments_fig24() {
    // independent values of the Fig. 24 formulas (evaluated separately in Python)
    let (my, mz) = mancuso_moments(5000.0, 0.0025, 0.12, 0.11, 0.8, 0.6);
    assert!((my - 146.06517223450604).abs() < 1e-9 && (mz - 607.5001559647609).abs() < 1e-9);
    let (my, mz) = mancuso_moments(20000.0, 0.01, 0.08, 0.2, 0.4, 1.2);
    assert!((my - 1305.9316787193598).abs() < 1e-8 && (mz - 1797.4934078070035).abs() < 1e-8);
    // the connector at a tilted and twisted state: K_b tilt plus Mancuso's moments with
    // the transmitted torque, switched on by psi / sqrt(psi^2 + psi_s^2)
    let p = MancusoParams {
        mu: 0.12,
        pitch_radius: 0.11,
        contact_angle: 0.8,
        crown_radius: 0.6,
    };
    let (kb, kt, psi_s) = (4e3, 2e6, 1e-4);
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("hub").mass(1.0));
    b.add_marker(Marker::new("g", "ground"));
    b.add_connector(
        GearCoupling::new("gc", "g", "hub")
            .bending(kb, 0.0)
            .torsion(kt, 0.0, 0.0, 0.0)
            .mancuso(p, psi_s),
    );
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let (psi, phi) = (0.0025, -2.5e-3); // torque 5000 N m on the hub's teeth
    let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), psi)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), phi);
    let off = m.nodes()[m.node_id("hub").unwrap().0].config_offset;
    s.rigid[off].orientation = q;
    let torque = m
        .element_output(&m.params(), "gc", "torque_nm", &s)
        .unwrap();
    let (my_out, mz_out) = (
        m.element_output(&m.params(), "gc", "bending_moment_y_nm", &s)
            .unwrap(),
        m.element_output(&m.params(), "gc", "bending_moment_z_nm", &s)
            .unwrap(),
    );
    // tilt of B's axis: e_x x (cos psi, sin psi, 0) = (0, 0, sin psi) (a tilt about z)
    let sp = psi.sin();
    let reg = (sp * sp + psi_s * psi_s).sqrt();
    let (fy, fz) = mancuso_moments(torque.abs(), psi, 0.12, 0.11, 0.8, 0.6);
    let fz = fz * torque.signum();
    // in-plane (about z, restoring) and normal-plane (about y) components
    let want_z = -kb * sp - fy * sp / reg;
    let want_y = fz * sp / reg;
    eprintln!("torque {torque}: moments y {my_out} (want {want_y}), z {mz_out} (want {want_z})");
    assert!((torque / 5000.0 - 1.0).abs() < 1e-5, "{torque}");
    assert!((mz_out / want_z - 1.0).abs() < 1e-9);
    assert!((my_out / want_y - 1.0).abs() < 1e-9);
}

#[test]
fn gear_coupling_moment_release_and_backlash() {
    // tilt under a moment: psi = M / K_b (a moment release with a lumped spring), no
    // torque (a transmitted torque adds the secondary couple T psi of a misaligned joint)
    let (kb, kt, b_total) = (3e3, 1e6, 4e-3);
    let g = GearCoupling::new("gc", "g", "hub")
        .radial(1e9, 0.0)
        .bending(kb, 0.0)
        .torsion(kt, 0.0, 0.0, 0.0)
        .axial_friction(1e8, 0.1, 0.1, 0.35, 1e9);
    let (m, s) = hub_on_ground(g, [0.0; 3], [0.0, 1.5, 0.0], 0.0);
    let (_, q) = pose(&m, &s, "hub");
    let (_, pitch, _) = q.euler_angles();
    // the spring acts on sin(psi) and its moment maps through cos(psi):
    // psi = asin(M / (K_b cos psi)), i.e. psi/(M/K_b) - 1 = psi^2/6 + psi^2/2 = 1.7e-7
    let psi0 = 1.5 / kb;
    let e = pitch / psi0 - 1.0;
    eprintln!(
        "gear tilt: psi/(M/K_b) - 1 = {e:.6e} vs 2 psi^2/3 = {:.6e}",
        2.0 / 3.0 * psi0 * psi0
    );
    assert!((e - 2.0 / 3.0 * psi0 * psi0).abs() < 1e-9, "{pitch}: {e}");
    let g = GearCoupling::new("gc", "g", "hub")
        .radial(1e9, 0.0)
        .bending(kb, 0.0)
        .torsion(kt, 0.0, b_total, 1e-6)
        .axial_friction(1e8, 0.1, 0.1, 0.35, 1e9);
    let torque = 800.0;
    // start the static solve outside the backlash (zero stiffness inside it)
    let mut bld = ModelBuilder::new();
    bld.add_body(
        RigidBody::new("hub")
            .mass(2.0)
            .inertia_diag([3e-3, 2e-3, 2e-3]),
    );
    bld.add_marker(Marker::new("g", "ground"));
    bld.add_connector(g);
    bld.add_connector(ConstantLoad::torque(
        "t",
        "hub",
        [torque, 0.0, 0.0],
        LoadFrame::Global,
    ));
    let m = bld.compile().unwrap();
    let mut s = State::initial(&m);
    let off = m.nodes()[m.node_id("hub").unwrap().0].config_offset;
    s.rigid[off].orientation = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.6 * b_total);
    StaticOptions::default()
        .solve(&m, &m.params(), &mut s)
        .unwrap();
    let (_, q) = pose(&m, &s, "hub");
    let (roll, _, _) = q.euler_angles();
    // twist = b/2 + T/k outside the backlash (smoothing 1e-6 rad: its error ~eps^2/phi)
    let want = 0.5 * b_total + torque / kt;
    eprintln!("backlash twist: rel {:.2e}", (roll / want - 1.0).abs());
    assert!((roll / want - 1.0).abs() < 1e-6, "twist {roll} vs {want}");
    // inside the gap the teeth transmit nothing
    let mut b = ModelBuilder::new();
    b.add_body(RigidBody::new("hub").mass(1.0));
    b.add_marker(Marker::new("g", "ground"));
    b.add_connector(GearCoupling::new("gc", "g", "hub").torsion(kt, 0.0, b_total, 1e-6));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let off = m.nodes()[m.node_id("hub").unwrap().0].config_offset;
    s.rigid[off].orientation = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.3 * b_total);
    let t_gap = m
        .element_output(&m.params(), "gc", "torque_nm", &s)
        .unwrap();
    eprintln!("torque inside the gap {t_gap:.2e} N m");
    // smoothed dead zone at phi = 0.3 b: kt eps^2 / (2 (h - phi)) ~ 1e6 * 1e-12 / 1.6e-3
    assert!(t_gap.abs() < 1e-3, "{t_gap}");
}

#[test]
fn gear_coupling_axial_lock_up_and_sliding() {
    // 1 kg hub, lock-up spring 1e6 N/m, friction capacity f0 = 100 N (no torque):
    // 50 N stays locked (oscillates about 5e-5 m), 150 N slides with a = 50 m/s^2
    let run = |force: f64| -> (f64, f64, f64) {
        let mut b = ModelBuilder::new();
        b.add_body(
            RigidBody::new("hub")
                .mass(1.0)
                .inertia_diag([1e-3, 1e-3, 1e-3]),
        );
        b.add_marker(Marker::new("g", "ground"));
        b.add_connector(
            GearCoupling::new("gc", "g", "hub")
                .radial(1e7, 0.0)
                .bending(1e4, 0.0)
                .torsion(1e5, 0.0, 0.0, 0.0)
                .axial_friction(1e6, 0.0, 0.1, 0.35, 100.0),
        );
        b.add_connector(ConstantLoad::force(
            "f",
            "hub",
            [force, 0.0, 0.0],
            LoadFrame::Global,
        ));
        let m = b.compile().unwrap();
        let mut s = State::initial(&m);
        let mut ga = GeneralizedAlpha::new(
            &m,
            &m.params(),
            TransientOptions {
                step: 1e-5,
                rho_inf: 0.8,
                ..Default::default()
            },
        )
        .unwrap();
        ga.initialize(&mut s).unwrap();
        let mut xmax: f64 = 0.0;
        let mut obs = |mm: &Model, _: &Params, st: &State| {
            xmax = xmax.max(pose(mm, st, "hub").0.x);
            true
        };
        ga.run(&mut s, 0.1, &mut obs).unwrap();
        let x = pose(&m, &s, "hub").0.x;
        let v = s.v[0];
        (x, v, xmax)
    };
    let (_, _, xmax) = run(50.0);
    // a step load on a locked spring peaks at twice the static deflection
    assert!((xmax / 1e-4 - 1.0).abs() < 2e-3, "locked: peak {xmax}");
    let (x, v, _) = run(150.0);
    // locked until the spring carries the capacity: x = (F/k)(1 - cos w t) reaches
    // F_f/k at cos(w t1) = 1 - F_f/F; then sliding at a = (F - F_f)/m
    let (k, f, ff, w) = (1e6, 150.0, 100.0, 1000.0);
    let t1 = (1.0f64 - ff / f).acos() / w;
    let v1 = f / k * w * (w * t1).sin();
    let a = f - ff;
    let (v_exact, x_exact) = (
        v1 + a * (0.1 - t1),
        ff / k + v1 * (0.1 - t1) + 0.5 * a * (0.1 - t1).powi(2),
    );
    eprintln!("sliding: v {v} vs {v_exact}, x {x} vs {x_exact}");
    // the switch is resolved to a step (1e-5 s of a 1.2 ms phase): 1e-4 of the velocity
    assert!((v / v_exact - 1.0).abs() < 2e-4, "sliding velocity {v}");
    assert!((x / x_exact - 1.0).abs() < 2e-4, "sliding displacement {x}");
    // the capacity follows the transmitted torque: mu T / (R cos alpha) + f0
    let g =
        GearCoupling::new("gc", "a", "b").axial_friction(1e6, 0.1, 0.1, 20f64.to_radians(), 10.0);
    assert!(
        (g.friction_capacity(100.0) - (10.0 + 0.1 * 100.0 / (0.1 * 20f64.to_radians().cos())))
            .abs()
            < 1e-9
    );
}

#[test]
fn disc_coupling_nonlinear_axial_curve() {
    let curve = Table::new(
        vec![-2e-3, -1e-3, 0.0, 1e-3, 2e-3],
        vec![-5e3, -1e3, 0.0, 1e3, 5e3],
    )
    .unwrap();
    for (f, d) in [
        (500.0, 0.5e-3),
        (3000.0, 1.5e-3),
        (-3000.0, -1.5e-3),
        (7000.0, 2.5e-3),
    ] {
        let c = DiscCoupling::new("c", "g", "hub", curve.clone())
            .radial(1e8, 0.0)
            .bending(1e4, 0.0)
            .torsion(1e5, 0.0);
        let (m, s) = hub_on_ground(c, [f, 0.0, 0.0], [0.0; 3], 0.0);
        let x = pose(&m, &s, "hub").0.x;
        eprintln!("disc {f} N: rel {:.2e}", (x / d - 1.0).abs());
        // the inverse of the piecewise-linear curve (extrapolated beyond 2 mm)
        assert!((x / d - 1.0).abs() < 1e-10, "{f} N: {x} vs {d}");
    }
}

/// The hub moment of the tilted plate from the stress resultants at r = b (equilibrium),
/// independent of the energy integral: `pi b [M_r(b) + b V_r(b)]` with
/// `M_r = -D (R'' + nu (R'/r - R/r^2))`, `V_r = -D (R'' + R'/r - R/r^2)' + (1 - nu) D (R'/r - R/r^2) / r`.
fn hub_moment_by_equilibrium(p: &DiaphragmPlate) -> f64 {
    let [a, bb, c, e] = p.tilt_solution().unwrap();
    let (b, nu, d) = (p.hub_radius, p.poisson, p.flexural_rigidity());
    let r1 = |r: f64| a + 3.0 * bb * r * r - c / (r * r) + e * (r.ln() + 1.0);
    let r0 = |r: f64| a * r + bb * r.powi(3) + c / r + e * r * r.ln();
    let r2 = |r: f64| 6.0 * bb * r + 2.0 * c / r.powi(3) + e / r;
    let r3 = |r: f64| 6.0 * bb - 6.0 * c / r.powi(4) - e / (r * r);
    let k1 = r1(b) / b - r0(b) / (b * b);
    let dk1 = r2(b) / b - 2.0 * r1(b) / (b * b) + 2.0 * r0(b) / b.powi(3);
    let mr = -d * (r2(b) + nu * k1);
    let vr = -d * (r3(b) + dk1) + (1.0 - nu) * d * k1 / b;
    (PI * b * (mr - b * vr)).abs()
}

#[test]
fn diaphragm_plate_formulas() {
    let base = DiaphragmPlate {
        outer_radius: 0.1,
        hub_radius: 0.03,
        thickness: 2e-3,
        youngs_modulus: 200e9,
        poisson: 0.3,
    };
    let d = base.flexural_rigidity();
    // axial, tiny hub: the clamped plate under a central load, 16 pi D / a^2
    let tiny = DiaphragmPlate {
        hub_radius: 1e-7,
        ..base
    };
    let e = tiny.axial_stiffness().unwrap() / (16.0 * PI * d / 0.01) - 1.0;
    eprintln!("axial, b/a = 1e-6: vs 16 pi D / a^2: {e:.2e}");
    // the correction is O((b/a)^2 ln(a/b)) ~ 1e-11
    assert!(e.abs() < 1e-8);
    // thin annuli: strips clamped and guided, errors O((a - b)/a); the first-order trend
    // removed by Richardson on (a - b)/a = 2e-3 and 1e-3 leaves O(((a - b)/a)^2)
    let errs = |frac: f64| {
        let thin = DiaphragmPlate {
            hub_radius: 0.1 * (1.0 - frac),
            ..base
        };
        let l = 0.1 - thin.hub_radius;
        (
            thin.axial_stiffness().unwrap() / (2.0 * PI * 0.1 * 12.0 * d / l.powi(3)) - 1.0,
            thin.bending_stiffness().unwrap()
                / (12.0 * PI * d * thin.hub_radius.powi(3) / l.powi(3))
                - 1.0,
        )
    };
    let (a1, b1) = errs(2e-3);
    let (a2, b2) = errs(1e-3);
    eprintln!("thin annulus errors: axial {a1:.2e}, {a2:.2e}; bending {b1:.2e}, {b2:.2e}");
    assert!(a2.abs() < 5e-3 && b2.abs() < 5e-3);
    assert!((2.0 * a2 - a1).abs() < 2e-5 && (2.0 * b2 - b1).abs() < 2e-5);
    // bending: energy integral vs equilibrium of the hub, for several hub ratios
    for ratio in [0.05, 0.3, 0.6, 0.9] {
        let p = DiaphragmPlate {
            hub_radius: ratio * 0.1,
            ..base
        };
        let k = p.bending_stiffness().unwrap();
        let m = hub_moment_by_equilibrium(&p);
        eprintln!("b/a = {ratio}: bending {k:.6e} N m/rad (energy) vs {m:.6e} (equilibrium)");
        // 64-point Gauss-Legendre in ln r on smooth integrands: round-off
        assert!((k / m - 1.0).abs() < 1e-9);
    }
}

#[test]
fn diaphragm_axial_stiffness_follows_the_speed_table() {
    let plate = DiaphragmPlate {
        outer_radius: 0.1,
        hub_radius: 0.03,
        thickness: 2e-3,
        youngs_modulus: 200e9,
        poisson: 0.3,
    };
    let table = Table::new(vec![0.0, 500.0, 1000.0], vec![2e6, 3e6, 6e6]).unwrap();
    // the coupling spins at the mean of its sides: the ground side is at rest here
    for (spin, k) in [(0.0, 2e6), (500.0, 2.5e6), (1600.0, 4.8e6)] {
        let c = DiaphragmCoupling::from_plate("c", "g", "hub", &plate)
            .unwrap()
            .axial_speed_table(table.clone(), 0.0)
            .radial(1e8, 0.0)
            .torsion(1e5, 0.0);
        // statics with the spin held: the hub's free spin about x is a mechanism, so
        // hold it with the coupling's torsion; the speed enters through the velocity
        let (m, s) = hub_on_ground(c, [100.0, 0.0, 0.0], [0.0; 3], spin);
        let x = pose(&m, &s, "hub").0.x;
        eprintln!(
            "diaphragm speed table {spin} rad/s: rel {:.2e}",
            (x / (100.0 / k) - 1.0).abs()
        );
        assert!((x / (100.0 / k) - 1.0).abs() < 1e-10, "{spin} rad/s: {x}");
    }
}

#[test]
fn fluid_coupling_damped_mode_and_no_bending_transfer() {
    let (j1, j2, k, c) = (0.02, 0.03, 4e3, 2.0);
    let flat = |v: f64| Table::new(vec![0.0, 1e4], vec![v, v]).unwrap();
    let mut b = ModelBuilder::new();
    b.add_body(
        RigidBody::new("imp")
            .mass(1.0)
            .inertia_diag([j1, 2e-2, 2e-2])
            .angular_velocity([100.0, 0.0, 0.0]),
    );
    b.add_body(
        RigidBody::new("run")
            .mass(1.0)
            .inertia_diag([j2, 2e-2, 2e-2])
            .position([0.1, 0.0, 0.0])
            .angular_velocity([100.0 + 3.0, 0.0, 0.0]),
    );
    b.add_marker(Marker::new("a", "imp"));
    b.add_marker(Marker::new("r", "run"));
    b.add_connector(FluidCoupling::new(
        "fc",
        "a",
        "r",
        flat(k),
        flat(c),
        SpeedSource::Input,
        0.0,
    ));
    let m = b.compile().unwrap();
    let mut s = State::initial(&m);
    let h = 1e-5;
    let mut ga = GeneralizedAlpha::new(
        &m,
        &m.params(),
        TransientOptions {
            step: h,
            rho_inf: 1.0,
            ..Default::default()
        },
    )
    .unwrap();
    ga.initialize(&mut s).unwrap();
    let mut hist = Vec::new();
    let mut obs = |mm: &Model, _: &Params, st: &State| {
        hist.push((
            st.t,
            mm.element_output(&mm.params(), "fc", "twist_rad", st)
                .unwrap(),
        ));
        true
    };
    ga.run(&mut s, 0.05, &mut obs).unwrap();
    // relative coordinate: J_eff phi'' + c_eff phi' + k phi = 0, with J_eff = J1 J2/(J1+J2)
    // and the damper acting on both bodies, phi(0) = 0, phi'(0) = 3 rad/s
    let je = j1 * j2 / (j1 + j2);
    let wn = (k / je).sqrt();
    let z = c / (2.0 * (k * je).sqrt());
    let wd = wn * (1.0 - z * z).sqrt();
    let exact = |t: f64| 3.0 / wd * (-z * wn * t).exp() * (wd * t).sin();
    let amp = 3.0 / wd;
    let worst = hist
        .iter()
        .map(|(t, v)| (v - exact(*t)).abs())
        .fold(0.0, f64::max)
        / amp;
    eprintln!("fluid coupling: zeta = {z:.4}, worst error / amplitude = {worst:.2e}");
    // trapezoidal phase error (w h)^2 / 12 per radian over ~25 cycles: 2e-4
    assert!(worst < 1e-3);
    // no bending, shear or axial transfer: with the runner displaced and tilted and no
    // twist, the coupling's forces vanish
    let mut s2 = State::initial(&m);
    let off = m.nodes()[m.node_id("run").unwrap().0].config_offset;
    s2.rigid[off].position += Vector3::new(1e-3, 2e-3, -1e-3);
    // a pure tilt (a swing, no twist about the axis)
    s2.rigid[off].orientation = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.02);
    s2.v.iter_mut().for_each(|v| *v = 0.0);
    let mut ws = driveline::assembly::Workspace::new(&m);
    let mut f = vec![0.0; m.n_dof()];
    let mut p = vec![];
    driveline::assembly::assemble(&m, &m.params(), &s2, &mut ws, &mut f, &mut p, None);
    assert!(f.iter().all(|v| v.abs() < 1e-12), "{f:?}");
    // the transfer-matrix points give the same undamped mode
    let fc = FluidCoupling::new("fc", "a", "r", flat(k), flat(c), SpeedSource::Input, 0.0);
    let mut chain = Chain::new(Motion::Torsional, Boundary::Free);
    for pt in tmm::couplings::fluid_torsion_points(&fc, j1, j2, 100.0) {
        chain = chain.point(pt);
    }
    let fv = tmm::free_vibration(
        &chain.end(Boundary::Free),
        &FreeVibrationOptions::up_to(200.0),
    )
    .unwrap();
    assert!((fv.frequencies_hz()[0] / (wn / (2.0 * PI)) - 1.0).abs() < 1e-10);
}

#[test]
fn equivalent_linearisation_closed_forms_and_iteration() {
    // cubic: k1 + 3/4 k3 A^2 (exact for the trapezoidal rule)
    let (k1, k3) = (1e4, 4e9);
    let cubic = |x: f64| k1 * x + k3 * x.powi(3);
    for a in [1e-4, 1e-3, 5e-3] {
        let k = equivalent_stiffness(&cubic, a, 64).unwrap();
        assert!((k / (k1 + 0.75 * k3 * a * a) - 1.0).abs() < 1e-13);
    }
    // dead zone (backlash half-width h): k (1 - (2/pi)(asin(h/A) + (h/A) sqrt(1 - (h/A)^2)))
    let (kk, h) = (2e5, 1e-3);
    let dz = |x: f64| {
        if x > h {
            kk * (x - h)
        } else if x < -h {
            kk * (x + h)
        } else {
            0.0
        }
    };
    for a in [1.5e-3, 4e-3] {
        let r = h / a;
        let exact = kk * (1.0 - 2.0 / PI * (r.asin() + r * (1.0 - r * r).sqrt()));
        let k = equivalent_stiffness(&dz, a, 20_000).unwrap();
        eprintln!("dead zone k_eq at {a}: rel {:.2e}", (k / exact - 1.0).abs());
        // kinks: trapezoidal error ~ 1/n^2
        assert!((k / exact - 1.0).abs() < 1e-6, "{k} vs {exact}");
    }
    // iteration: a Duffing oscillator (m, c, cubic spring) driven by F0 cos(w t) below
    // resonance, the linear analysis a transfer-matrix forced response with the spring k;
    // harmonic balance: A^2 ((k_eq(A) - m w^2)^2 + (c w)^2) = F0^2
    let (mass, damp, f0, f) = (1.0, 5.0, 2.0, 12.0);
    let w = 2.0 * PI * f;
    let analysis = |k: f64| -> Result<f64, tmm::TmmError> {
        let chain = Chain::new(Motion::Axial, Boundary::Fixed)
            .point(Point::Series(Spring::damped(k, damp)))
            .point(Point::Mass(mass))
            .point(Point::Force(C64::new(f0, 0.0)))
            .station("m")
            .end(Boundary::Free);
        Ok(
            tmm::forced_response(&chain, f, &ResponseOptions::default())?
                .at("m")
                .unwrap()[0]
                .norm(),
        )
    };
    let sol = iterate(&cubic, analysis, k1, &IterateOptions::default()).unwrap();
    let g = |a: f64| {
        a * ((k1 + 0.75 * k3 * a * a - mass * w * w).powi(2) + (damp * w).powi(2)).sqrt() - f0
    };
    let (mut lo, mut hi) = (1e-9, 1e-2);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 { hi = mid } else { lo = mid }
    }
    let a_hb = 0.5 * (lo + hi);
    eprintln!(
        "Duffing: iterated A = {:.9e} in {} iterations, harmonic balance {a_hb:.9e}",
        sol.amplitude, sol.iterations
    );
    assert!((sol.amplitude / a_hb - 1.0).abs() < 1e-8);
}

#[test]
fn flange_equivalent_keeps_mass_and_inertia() {
    let (ds, df, l, ratio, rho) = (0.3, 0.55, 0.2, 1.25, 7850.0);
    let f = FlangeEquivalent::new(ds, df, l, ratio, rho).unwrap();
    let seg_mass = rho * PI * (ratio * ds).powi(2) / 4.0 * l;
    let flange_mass = rho * PI * df * df / 4.0 * l;
    assert!((seg_mass + 2.0 * f.end_mass - flange_mass).abs() < 1e-9);
    let seg_polar = rho * PI * (ratio * ds).powi(4) / 32.0 * l;
    let flange_polar = rho * PI * df.powi(4) / 32.0 * l;
    assert!((seg_polar + 2.0 * f.end_polar_inertia - flange_polar).abs() < 1e-9);
    assert!(
        FlangeEquivalent::new(ds, df, l, 2.0, rho).is_err(),
        "wider than the flange"
    );
    // in a chain: torsion of a shaft with the flange, the equivalent segment's stiffness
    let mat = driveline::fe::Material::steel();
    let items = tmm::couplings::flange_items(&f, Motion::Torsional, &mat).unwrap();
    let mut chain = Chain::new(Motion::Torsional, Boundary::Fixed);
    chain.items = items;
    let chain = chain
        .point(Point::Force(C64::new(1e5, 0.0)))
        .station("end")
        .end(Boundary::Free);
    let phi = tmm::forced_response(&chain, 0.0, &ResponseOptions::default())
        .unwrap()
        .at("end")
        .unwrap()[0]
        .re;
    let gj = mat.g() * PI * (ratio * ds).powi(4) / 32.0;
    assert!((phi / (1e5 * l / gj) - 1.0).abs() < 1e-12);
}

#[test]
fn couplings_as_transfer_matrix_points_and_equivalent_stiffness() {
    // the flexible coupling's torsional point between two disks: w^2 = k (1/J1 + 1/J2)
    let (j1, j2, kt) = (2e-3, 3e-3, 3e3);
    let fc = FlexibleCoupling::new("c", "a", "b")
        .torsion(kt, 0.0)
        .bending(2e3, 0.0);
    let chain = Chain::new(Motion::Torsional, Boundary::Free)
        .point(Point::Inertia(j1))
        .point(tmm::couplings::elastic_core_point(
            fc.elastic_core(),
            Motion::Torsional,
            0.0,
        ))
        .point(Point::Inertia(j2))
        .end(Boundary::Free);
    let f = tmm::free_vibration(&chain, &FreeVibrationOptions::up_to(1000.0))
        .unwrap()
        .frequencies_hz();
    assert!((f[0] / ((kt * (1.0 / j1 + 1.0 / j2)).sqrt() / (2.0 * PI)) - 1.0).abs() < 1e-10);
    // bending: a moment release with the lumped spring (Fig. 20)
    assert_eq!(
        tmm::couplings::elastic_core_point(fc.elastic_core(), Motion::Bending, 0.0),
        Point::Hinge(Some(Spring::new(2e3)))
    );
    // the gear coupling's backlash as an equivalent torsional stiffness: the dead-zone
    // describing function k (1 - (2/pi)(asin(h/A) + (h/A) sqrt(1 - (h/A)^2)))
    let (k, b) = (1e6, 2e-3);
    let g = GearCoupling::new("g", "a", "b").torsion(k, 0.0, b, 1e-7);
    for amp in [1.5e-3, 5e-3] {
        let r = 0.5 * b / amp;
        let exact = k * (1.0 - 2.0 / PI * (r.asin() + r * (1.0 - r * r).sqrt()));
        let keq = g.equivalent_torsional_stiffness(amp).unwrap();
        eprintln!(
            "gear backlash k_eq at {amp}: rel {:.2e}",
            (keq / exact - 1.0).abs()
        );
        // smoothing 1e-7 rad and 4096 quadrature points: 1e-4
        assert!((keq / exact - 1.0).abs() < 1e-4, "{keq} vs {exact}");
    }
    // the disc coupling's curve: linear inside the first segment
    let curve = Table::new(
        vec![-2e-3, -1e-3, 0.0, 1e-3, 2e-3],
        vec![-5e3, -1e3, 0.0, 1e3, 5e3],
    )
    .unwrap();
    let d = DiscCoupling::new("d", "a", "b", curve);
    assert!((d.equivalent_axial_stiffness(0.5e-3).unwrap() / 1e6 - 1.0).abs() < 1e-12);
    assert!(d.equivalent_axial_stiffness(1.8e-3).unwrap() > 1e6);
}
