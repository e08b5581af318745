//! `scenarios/uuv_shaft.urdf`, the reference UUV shaft of `reference-uuv.md` as a
//! multibody scenario (rigid slices joined by quill-shaft beams, the elastomeric coupling,
//! four Table 1 ball bearings, the speed condition at bearing #1), against the exact
//! continuum model of `src/analyses/uuv.rs`:
//! - its geometry is the reference's (every beam's diameter, every breakpoint a node, the
//!   total mass and polar inertia);
//! - its first torsional natural frequency from the multibody linearisation
//!   (`solvers::linearize` + `solvers::modal`) agrees with the exact transfer-matrix
//!   solution of the continuous shafts (`uuv::torsional_chain`) within the lumping error
//!   of 10 mm slices, and with the scenario's own lumped TMM chain to round-off (the same
//!   discrete model solved two independent ways).

use driveline::analyses::tmm::{FreeVibrationOptions, free_vibration, from_spec};
use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::reference::uuv;
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalMethod, ModalOptions, ModeKind, MotionKind};

fn scenario() -> Scenario {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/uuv_shaft.urdf");
    Scenario::from_file(p).unwrap_or_else(|e| panic!("{e}"))
}

fn k300() -> f64 {
    uuv::stiffness_from_nm_per_deg(300.0)
}

#[test]
fn geometry_is_the_reference_documents() {
    let sc = scenario();
    let s = &sc.spec;
    assert!(sc.warnings.is_empty(), "{:?}", sc.warnings);
    assert_eq!(s.ball_bearings.len(), 4);
    assert_eq!(s.couplings.len(), 1);
    assert_eq!(s.prescribed_speeds.len(), 1);
    let x_of = |name: &str| s.bodies.iter().find(|b| b.name == name).unwrap().pose.xyz[0];
    // every beam: diameter of the reference segment at its middle, ends at its bodies
    for q in &s.quill_shafts {
        let (x0, x1) = (x_of(&q.parent), x_of(&q.child));
        assert!((x1 - x0 - q.length).abs() < 1e-12, "{}", q.name);
        assert!(q.length <= 0.010 + 1e-12);
        let mid = 0.5 * (x0 + x1);
        let seg = uuv::segments()
            .into_iter()
            .find(|g| mid > g.x_from && mid < g.x_to)
            .unwrap();
        assert_eq!(q.outer_diameter, seg.diameter, "{}", q.name);
        assert_eq!(q.shear_modulus, uuv::SHEAR_MODULUS);
    }
    // every breakpoint of both shafts is a node
    for sh in [uuv::Shaft::Drive, uuv::Shaft::Stern] {
        for x in uuv::breakpoints(sh) {
            assert!(
                s.bodies.iter().any(|b| (b.pose.xyz[0] - x).abs() < 1e-12),
                "no node at X = {x}"
            );
        }
    }
    for (i, b) in s.ball_bearings.iter().enumerate() {
        assert_eq!(b.origin.xyz[0], uuv::BEARING_X[i]);
        assert_eq!(x_of(&b.child), uuv::BEARING_X[i]);
    }
    // masses: the slices add up to the shafts and hubs of the reference
    let reference = uuv::mass_properties();
    let line = from_spec::torsional_chain(s).unwrap();
    let j: f64 = line.inertias.iter().sum();
    let m: f64 = s
        .bodies
        .iter()
        .map(|b| s.mass_properties(b).unwrap().mass)
        .sum();
    let (em, ej) = (
        (m / reference.total_mass - 1.0).abs(),
        (j / reference.total_polar_inertia - 1.0).abs(),
    );
    eprintln!(
        "uuv_shaft.urdf: mass {m:.6} kg (reference {:.6}, rel {em:.1e}), polar inertia {j:.6e} kg m^2 (reference {:.6e}, rel {ej:.1e})",
        reference.total_mass, reference.total_polar_inertia
    );
    // the same cylinders summed in another order: round-off only
    assert!(em < 1e-12 && ej < 1e-12);
    assert_eq!(line.held, vec!["journal1".to_string()]);
}

/// The first torsional natural frequency of the exact continuum model (`uuv.rs`).
fn exact_first_hz() -> f64 {
    let fv = free_vibration(
        &uuv::torsional_chain(k300(), None),
        &FreeVibrationOptions::up_to(1000.0),
    )
    .unwrap();
    fv.frequencies_hz()[0]
}

#[test]
fn first_torsional_frequency_of_the_multibody_linearisation() {
    let sc = scenario();
    let model = sc.compile().unwrap();
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &State::initial(&model))
        .unwrap();
    let set = ModalOptions {
        method: ModalMethod::Undamped,
        energies: false,
        ..Default::default()
    }
    .modes(&lin)
    .unwrap();
    let torsional: Vec<f64> = set
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Oscillatory && m.motion_kind == MotionKind::Torsional)
        .map(|m| m.natural_frequency_hz)
        .collect();
    let f_mb = torsional[0];
    // the lumped chain of the same scenario by transfer matrices (no multibody code)
    let line = from_spec::torsional_chain(&sc.spec).unwrap();
    let fv = free_vibration(&line.chain, &FreeVibrationOptions::up_to(1000.0)).unwrap();
    assert!(fv.check.unwrap().passed);
    let f_lumped = fv.frequencies_hz()[0];
    let f_exact = exact_first_hz();
    let e_same = (f_mb / f_lumped - 1.0).abs();
    let e_exact = (f_mb / f_exact - 1.0).abs();
    let e_paper = f_mb / 335.0 - 1.0;
    eprintln!(
        "uuv_shaft.urdf, k = 300 N m/deg: multibody {f_mb:.6} Hz, scenario TMM chain {f_lumped:.6} Hz (rel {e_same:.1e}), exact continuum TMM {f_exact:.6} Hz (rel {e_exact:.1e}), paper Table 2 335 Hz (rel {e_paper:+.2e}); {} rigid and {} lateral/axial modes below it",
        set.rigid_count(),
        set.modes
            .iter()
            .filter(|m| m.kind == ModeKind::Oscillatory
                && m.motion_kind != MotionKind::Torsional
                && m.natural_frequency_hz < f_mb)
            .count()
    );
    // Same discrete model (slice inertias, G Ip / L springs): the multibody linearisation
    // differs only by the beam element's torsion, which is exactly G Ip / L, and the dense
    // eigen solve (round-off ~ 1e-12 relative on this conditioning).
    assert!(e_same < 1e-8, "{e_same}");
    // Lumping the continuous shafts into slices of h <= 10 mm: each slice keeps its mass
    // and polar inertia, so the error is second order in h (like a lumped-mass FE),
    // ~ (omega h / c)^2 / 24 with omega h / c ~ 7e-3 for c = sqrt(G / rho) = 3208 m/s, i.e.
    // a few 1e-6; measured 1e-6. 1e-5 leaves a margin of 10.
    assert!(e_exact < 1e-5, "{e_exact}");
    // reference-uuv.md: the model reproduces Table 2 within 1 %
    assert!(e_paper.abs() < 0.01);
}
