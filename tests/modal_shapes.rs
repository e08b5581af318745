//! Mode shapes in physical coordinates, classes and stability (issue 15, items 1-3), against
//! independent values: closed-form Euler-Bernoulli shapes of clamped-free and simply
//! supported beams, the continuum torsional and axial frequencies of a clamped shaft line,
//! rigid-body modes of a beam its supports do not hold, energy shares summing to one, and
//! the unstable forward whirl of the hard-mounted reference.

use driveline::analyses::report::direct_steady_state;
use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::solvers::linearize::{LinearModel, LinearizeOptions};
use driveline::solvers::modal::{
    LineShape, ModalMethod, ModalOptions, ModeClass, ModeSet, ShapeMap, mac, mac_vectors,
};
use nalgebra::Complex;
use std::f64::consts::PI;

// steel beam, 2 m, 50 mm solid; 40 Timoshenko elements of 0.05 m
const L: f64 = 2.0;
const D: f64 = 0.05;
const E: f64 = 210e9;
const G: f64 = 80.8e9;
const RHO: f64 = 7850.0;

fn beam_xml(ends: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<robot name="beam">
  <flexible_body name="beam" cutoff_frequency="20000">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <segment x_start="0" x_end="{L}" outer_diameter="{D}" inner_diameter="0" youngs_modulus="{E}" shear_modulus="{G}" density="{RHO}" max_element_length="0.05"/>
    {ends}
  </flexible_body>
</robot>"#
    )
}

fn at_rest(sc: &Scenario) -> (LinearModel, ShapeMap, ModeSet) {
    let model = sc.compile().unwrap();
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &State::initial(&model))
        .unwrap();
    let map = ShapeMap::new(&sc.spec, &lin).unwrap();
    let set = ModalOptions {
        method: ModalMethod::Undamped,
        ..ModalOptions::default()
    }
    .modes_mapped(&lin, &map)
    .unwrap();
    (lin, map, set)
}

/// The bending modes (in y or z) of the line, lowest first, one per degenerate pair: the
/// transverse component (uy or uz, whichever is larger) along the line.
fn bending(
    lin: &LinearModel,
    map: &ShapeMap,
    set: &ModeSet,
    n: usize,
) -> Vec<(f64, Vec<f64>, LineShape)> {
    let mut out: Vec<(f64, Vec<f64>, LineShape)> = Vec::new();
    for m in set.proper() {
        if m.class != ModeClass::Lateral {
            continue;
        }
        // a degenerate y/z pair: both members have the same shape function
        if out
            .last()
            .is_some_and(|p| (p.0 / m.natural_frequency_hz - 1.0).abs() < 1e-6)
        {
            continue;
        }
        let sh = map.shape(lin, m);
        let l = sh.lines[0].clone();
        let ny: f64 = l.dofs.iter().map(|d| d[1].norm_sqr()).sum();
        let nz: f64 = l.dofs.iter().map(|d| d[2].norm_sqr()).sum();
        let c = if ny >= nz { 1 } else { 2 };
        // the largest DOF is real: take the real part, sign-corrected against the mode's phase
        let k = l
            .dofs
            .iter()
            .map(|d| d[c])
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap();
        let phase = k.conj() / k.norm();
        let y: Vec<f64> = l.dofs.iter().map(|d| (d[c] * phase).re).collect();
        out.push((m.natural_frequency_hz, y, l));
        if out.len() == n {
            break;
        }
    }
    out
}

fn mac_real(a: &[f64], b: &[f64]) -> f64 {
    let c = |v: &[f64]| v.iter().map(|x| Complex::new(*x, 0.0)).collect::<Vec<_>>();
    mac_vectors(&c(a), &c(b))
}

/// `EI / (rho A)` of the beam and `sqrt` of it over `L^2`.
fn beam_scale() -> f64 {
    let i = PI * D.powi(4) / 64.0;
    let a = PI * D * D / 4.0;
    (E * i / (RHO * a)).sqrt() / (L * L)
}

/// Euler-Bernoulli frequency `f_eb` of wavenumber `beta L` = `bl` with the first-order
/// rotary-inertia and shear correction `1 - (beta r)^2 (1 + E / (kappa G)) / 2`, `r = D / 4`
/// the radius of gyration, `kappa = 6 (1 + nu) / (7 + 6 nu)` for a solid circle
/// (Timoshenko, Vibration Problems in Engineering, 3rd ed., 1955, sec. 62; Cowper 1966):
/// its neglected terms are O((beta r)^4) ~ 1e-5 here, plus the boundary effects at a free
/// end (a few 1e-3 at the fourth mode).
fn timoshenko(f_eb: f64, bl: f64) -> f64 {
    let nu = E / (2.0 * G) - 1.0;
    let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
    let br = bl / L * D / 4.0;
    f_eb * (1.0 - 0.5 * br * br * (1.0 + E / (kappa * G)))
}

#[test]
fn clamped_free_beam_shapes_match_euler_bernoulli() {
    let sc = Scenario::from_xml(
        &beam_xml(r#"<interface name="clamp" station="0" link="ground" connection="fixed"/>"#),
        "clamped_free.urdf",
        None,
    )
    .unwrap();
    let (lin, map, set) = at_rest(&sc);
    // beta_n L of the clamped-free beam: 1 + cos b cosh b = 0 (Blevins, Formulas for natural
    // frequency and mode shape, table 8-1)
    let betas: [f64; 4] = [
        1.875_104_068_7,
        4.694_091_132_9,
        7.854_757_438_2,
        10.995_540_734_9,
    ];
    let modes = bending(&lin, &map, &set, 4);
    assert_eq!(modes.len(), 4);
    for (n, (&b, (f, y, l))) in betas.iter().zip(&modes).enumerate() {
        let sigma = (b.sinh() - b.sin()) / (b.cosh() + b.cos());
        let exact: Vec<f64> = l
            .station_m
            .iter()
            .map(|x| {
                let z = b * x / L;
                z.cosh() - z.cos() - sigma * (z.sinh() - z.sin())
            })
            .collect();
        let m = mac_real(y, &exact);
        let f_eb = b * b / (2.0 * PI) * beam_scale();
        println!(
            "clamped-free mode {}: {f:.4} Hz (Euler-Bernoulli {f_eb:.4} Hz, {:+.2e}; corrected {:+.2e}), 1 - MAC {:.2e}",
            n + 1,
            f / f_eb - 1.0,
            f / timoshenko(f_eb, b) - 1.0,
            1.0 - m
        );
        assert!(m >= 0.999, "mode {}: MAC {m}", n + 1);
        // the mesh is Timoshenko with rotary inertia: below Euler-Bernoulli by the
        // first-order shear and rotary-inertia correction
        assert!((f / timoshenko(f_eb, b) - 1.0).abs() < 3e-3);
    }
    // the clamp holds everything: no rigid-body mode; nodes 0.05 m apart, 41 of them
    assert_eq!(set.rigid_count(), 0);
    assert_eq!(modes[0].2.station_m.len(), 41);
    assert!((modes[0].2.station_m[40] - L).abs() < 1e-12);
    // torsion and axial modes of the clamped-free rod: f = (2n - 1) c / (4 L)
    for (class, c) in [
        (ModeClass::Torsional, (G / RHO).sqrt()),
        (ModeClass::Axial, (E / RHO).sqrt()),
    ] {
        let f = set
            .proper()
            .find(|m| m.class == class)
            .unwrap()
            .natural_frequency_hz;
        let exact = c / (4.0 * L);
        println!(
            "clamped-free {class:?}: {f:.4} Hz vs {exact:.4} Hz ({:+.2e})",
            f / exact - 1.0
        );
        assert!((f / exact - 1.0).abs() < 1e-3);
    }
}

#[test]
fn simply_supported_beam_shapes_match_sines_and_its_free_motions_are_rigid_body_modes() {
    let sc = Scenario::from_xml(
        &beam_xml(
            r#"<support name="left" station="0" type="lateral"/>
    <support name="right" station="2" type="lateral"/>"#,
        ),
        "simply_supported.urdf",
        None,
    )
    .unwrap();
    let (lin, map, set) = at_rest(&sc);
    let modes = bending(&lin, &map, &set, 4);
    assert_eq!(modes.len(), 4);
    for (n, (f, y, l)) in modes.iter().enumerate() {
        let k = (n + 1) as f64 * PI / L;
        let exact: Vec<f64> = l.station_m.iter().map(|x| (k * x).sin()).collect();
        let m = mac_real(y, &exact);
        let f_eb = ((n + 1) as f64 * PI).powi(2) / (2.0 * PI) * beam_scale();
        println!(
            "simply supported mode {}: {f:.4} Hz (Euler-Bernoulli {f_eb:.4} Hz, {:+.2e}; corrected {:+.2e}), 1 - MAC {:.2e}",
            n + 1,
            f / f_eb - 1.0,
            f / timoshenko(f_eb, (n + 1) as f64 * PI) - 1.0,
            1.0 - m
        );
        assert!(m >= 0.999, "mode {}: MAC {m}", n + 1);
        assert!((f / timoshenko(f_eb, (n + 1) as f64 * PI) - 1.0).abs() < 3e-3);
    }
    // lateral supports hold neither the axial translation nor the spin: two rigid-body
    // modes, classed and reported as such (no damping ratio)
    let rigid: Vec<_> = set
        .modes
        .iter()
        .filter(|m| m.class == ModeClass::RigidBody)
        .collect();
    assert_eq!(rigid.len(), 2);
    assert_eq!(set.rigid_count(), 2);
    for m in &rigid {
        assert!(m.damping().is_none());
        assert_eq!(m.class_label(), "rigid-body");
        assert!(m.strain_energy.is_empty());
    }
    // one is the axial translation, the other the spin
    let ax = rigid.iter().filter(|m| m.motion.axial > 0.999).count();
    let tor = rigid.iter().filter(|m| m.motion.torsional > 0.999).count();
    assert_eq!((ax, tor), (1, 1));
}

/// The reference shaft line (109 m, 0.6 / 0.25 m, thrust bearing TB at 2 m, ten journal
/// bearings) with its flange clamped to ground and the propeller end free.
fn clamped_reference_line() -> Scenario {
    let sc = Scenario::open("hard_mounted").unwrap();
    let line = &sc.spec.flexible_bodies[0];
    let flange = &line.interfaces[0];
    let xml_supports: String = line
        .supports
        .iter()
        .map(|s| {
            format!(
                r#"<support name="{}" station="{}" type="{}"/>"#,
                s.name,
                s.station,
                match s.kind {
                    driveline::spec::SupportKind::Lateral => "lateral",
                    driveline::spec::SupportKind::LateralAxial => "lateral_axial",
                }
            )
        })
        .collect();
    let xml = format!(
        r#"<?xml version="1.0"?>
<robot name="clamped_line">
  <flexible_body name="shaft_line" cutoff_frequency="250">
    <origin xyz="-1 0 0" rpy="0 0 3.141592653589793"/>
    <segment x_start="0" x_end="109" outer_diameter="0.6" inner_diameter="0.25" youngs_modulus="210000000000" shear_modulus="80800000000" density="7850" max_element_length="0.25"/>
    <interface name="{}" station="{}" link="ground" connection="fixed"/>
    {xml_supports}
  </flexible_body>
</robot>"#,
        flange.name, flange.station
    );
    Scenario::from_xml(&xml, "clamped_line.urdf", None).unwrap()
}

#[test]
fn clamped_reference_line_classes_and_continuum_frequencies() {
    let sc = clamped_reference_line();
    let (lin, map, set) = at_rest(&sc);
    // torsion: clamped at the flange, free at the propeller end (the bearings do not hold
    // the spin): f_n = (2n - 1) c / (4 L), c = sqrt(G / rho), L = 109 m
    let ct = (80.8e9f64 / 7850.0).sqrt();
    // axial: held at the clamp and at the thrust bearing (2 m), free at 109 m:
    // f_n = (2n - 1) c / (4 L'), c = sqrt(E / rho), L' = 107 m
    let ca = (210e9f64 / 7850.0).sqrt();
    for (class, c, len) in [
        (ModeClass::Torsional, ct, 109.0),
        (ModeClass::Axial, ca, 107.0),
    ] {
        let found: Vec<f64> = set
            .proper()
            .filter(|m| m.class == class)
            .map(|m| m.natural_frequency_hz)
            .take(2)
            .collect();
        assert_eq!(found.len(), 2, "{class:?}");
        for (n, f) in found.iter().enumerate() {
            let exact = (2 * n + 1) as f64 * c / (4.0 * len);
            println!(
                "{class:?} {}: {f:.5} Hz vs continuum {exact:.5} Hz ({:+.2e})",
                n + 1,
                f / exact - 1.0
            );
            // FE (0.25 m elements) and Craig-Bampton (250 Hz cut-off) errors are far below
            // 1e-3 at these wavelengths (over 100 m)
            assert!((f / exact - 1.0).abs() < 1e-3, "{class:?} {n}");
        }
    }
    // the first lateral mode: the lowest mode whose kinetic energy is mostly transverse
    let first = set.proper().find(|m| m.motion.lateral > 0.5).unwrap();
    println!(
        "first lateral: {:.4} Hz, {} (lateral share {:.4})",
        first.natural_frequency_hz,
        first.class_label(),
        first.motion.lateral
    );
    assert_eq!(first.class, ModeClass::Lateral);
    // its shape is zero at the bearings (rigid supports) and at the clamp
    let sh = map.shape(&lin, first);
    let l = &sh.lines[0];
    let big = l
        .dofs
        .iter()
        .map(|d| d[1].norm().max(d[2].norm()))
        .fold(0.0, f64::max);
    for st in &l.stations {
        let i = l
            .station_m
            .iter()
            .position(|x| (x - st.station_m).abs() < 1e-9)
            .unwrap();
        assert!(
            l.dofs[i][1].norm() < 1e-9 * big && l.dofs[i][2].norm() < 1e-9 * big,
            "{}",
            st.name
        );
    }
}

fn reference_modes(name: &str) -> ModeSet {
    let sc = Scenario::open(name).unwrap();
    let model = sc.compile().unwrap();
    let st = direct_steady_state(&sc.spec, &model).unwrap().state;
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &st)
        .unwrap();
    let map = ShapeMap::new(&sc.spec, &lin).unwrap();
    ModalOptions::default().modes_mapped(&lin, &map).unwrap()
}

#[test]
fn energy_shares_sum_to_one_and_the_reference_whirl_is_unstable() {
    let hard = reference_modes("hard_mounted");
    let resilient = reference_modes("resilient");
    for (name, set) in [("hard_mounted", &hard), ("resilient", &resilient)] {
        let mut worst: f64 = 0.0;
        for m in &set.modes {
            let sm = &m.motion;
            worst = worst.max((sm.torsional + sm.axial + sm.lateral + sm.other - 1.0).abs());
            let k: f64 = m.kinetic_energy.iter().map(|e| e.fraction).sum();
            worst = worst.max((k - 1.0).abs());
            if m.class != ModeClass::RigidBody {
                let s: f64 = m.strain_energy.iter().map(|e| e.fraction).sum();
                worst = worst.max((s - 1.0).abs());
            }
            // the flexible line's coordinates are resolved into directions
            assert!(sm.other.abs() < 1e-12);
        }
        println!(
            "{name}: {} eigenvalues, worst |sum of shares - 1| {worst:.2e}",
            set.modes.len()
        );
        assert!(worst < 1e-9, "{name}");
        // the forward whirl at 5.97 Hz grows; the follower (propeller) torque feeds it
        let st = set.stability();
        assert!(!st.stable);
        let u = &st.unstable[0];
        println!(
            "{name}: unstable {:.4} Hz, growth {:.4e} 1/s, fed by {:?}",
            u.natural_frequency_hz, u.growth_rate_per_s, u.fed_by
        );
        assert!((u.natural_frequency_hz - 5.97).abs() < 0.01);
        assert!(u.growth_rate_per_s > 0.0);
        assert_eq!(u.fed_by[0].kind, "speed_torque");
        assert_eq!(
            st.least_damped.as_ref().unwrap().natural_frequency_hz,
            u.natural_frequency_hz
        );
        assert!(
            set.modes
                .iter()
                .filter(|m| m.unstable)
                .all(|m| m.class.is_mode())
        );
    }
    // MAC between the two variants: the line's forward whirl is the same mode in both
    let m = mac(&hard, &resilient).unwrap();
    let ih = hard.modes.iter().position(|x| x.unstable).unwrap();
    let ir = resilient.modes.iter().position(|x| x.unstable).unwrap();
    println!(
        "MAC hard vs resilient of the unstable whirl: {:.6}",
        m[ih][ir]
    );
    assert!(m[ih][ir] > 0.99);
}
