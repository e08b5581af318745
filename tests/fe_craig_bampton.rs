//! Craig-Bampton reduction against the full FE model (the independent value here is the
//! unreduced model: Rayleigh-Ritz on a subspace can only raise eigenvalues, and a basis that
//! contains the exact static solution must reproduce it to round-off).

use driveline::fe;
use driveline::fe::{
    Basis, BeamModel, Damping, DofMask, EigenOptions, FeError, Material, ModeSelection, NodeRef,
    ReductionOptions, ReductionWarning, Section, Segment, ShaftLineSpec, ShearModel,
};

const SUPPORTS: [&str; 3] = ["S0", "S1", "S2"];

/// 20 m solid steel shaft, d = 0.5 m, 80 Timoshenko elements, supports at 0, 10, 20 m.
fn shaft(shear: ShearModel, gravity: bool) -> BeamModel {
    let mut m = ShaftLineSpec {
        x_start: 0.0,
        segments: vec![Segment {
            x_end: 20.0,
            outer: 0.5,
            inner: 0.0,
        }],
        material: Material::steel(),
        max_element_length: 0.25,
        points: vec![("S0".into(), 0.0), ("S1".into(), 10.0), ("S2".into(), 20.0)],
        shear,
        rotary_inertia: shear == ShearModel::Timoshenko,
    }
    .mesh()
    .unwrap();
    if gravity {
        m.gravity = [0.0, 0.0, -9.81];
    }
    m
}

fn interfaces() -> Vec<NodeRef> {
    SUPPORTS.iter().map(|&s| s.into()).collect()
}

/// Supports: lateral at S0, S1, S2; axial and torsion at S0 (no rigid modes left).
fn supported(mut m: BeamModel) -> BeamModel {
    for s in SUPPORTS {
        m.fix(s, DofMask::LATERAL).unwrap();
    }
    m.fix("S0", DofMask::AXIAL.union(DofMask::TORSION)).unwrap();
    m
}

fn support_coords(r: &fe::ReducedModel) -> Vec<usize> {
    let mut out = Vec::new();
    for s in SUPPORTS {
        let c = r.interface_coordinates(s).unwrap();
        out.extend_from_slice(&c[1..3]);
    }
    let c0 = r.interface_coordinates("S0").unwrap();
    out.push(c0[0]);
    out.push(c0[3]);
    out
}

fn hz(l: &[f64]) -> Vec<f64> {
    l.iter().map(|&x| fe::lambda_to_hz(x)).collect()
}

/// Share of a mode's squared amplitude in the lateral DOFs (uy, uz, ry, rz).
fn lateral_share(x: faer::ColRef<'_, f64>) -> f64 {
    let (mut lat, mut all) = (0.0, 0.0);
    for d in 0..x.nrows() {
        let v = x[d] * x[d];
        all += v;
        if !matches!(d % 6, 0 | 3) {
            lat += v;
        }
    }
    lat / all
}

#[test]
fn frequencies_below_a_third_of_the_cutoff_within_0_1_percent() {
    let free = shaft(ShearModel::Timoshenko, false).assemble().unwrap();
    let sup = supported(shaft(ShearModel::Timoshenko, false))
        .assemble()
        .unwrap();
    let full_modes = fe::modes(&sup, 40, &EigenOptions::default()).unwrap();
    let full = full_modes.frequencies_hz();
    let lateral: Vec<bool> = (0..full.len())
        .map(|i| lateral_share(full_modes.shapes.col(i)) > 0.99)
        .collect();
    let mut previous: Option<Vec<f64>> = None;
    for fc in [100.0, 200.0, 300.0, 600.0] {
        let opts = ReductionOptions {
            selection: ModeSelection::CutoffHz(fc),
            ..Default::default()
        };
        let r = fe::reduce(&free, &interfaces(), &opts).unwrap();
        assert!(r.warnings().is_empty(), "{:?}", r.warnings());
        let f = hz(&r.modes(&support_coords(&r), 40).unwrap().0);
        // Rayleigh-Ritz: never below the full model
        for (a, b) in f.iter().zip(&full) {
            assert!(*a >= b * (1.0 - 1e-10), "reduced {a} below full {b}");
        }
        // nested bases (more fixed-interface modes): eigenvalues never rise
        if let Some(p) = &previous {
            for (a, b) in f.iter().zip(p) {
                assert!(*a <= b * (1.0 + 1e-10));
            }
        }
        let worst = |want_lateral: bool| {
            (0..full.len())
                .filter(|&i| full[i] < fc / 3.0 && lateral[i] == want_lateral)
                .map(|i| f[i] / full[i] - 1.0)
                .fold(0.0f64, f64::max)
        };
        let (bend, other) = (worst(true), worst(false));
        println!(
            "cut-off {fc:5.0} Hz: {} coordinates, worst error below fc/3: bending {bend:.2e}, axial/torsion {other:.2e}",
            r.n()
        );
        // bending: many fixed-interface modes below the cut-off, the 3x rule holds
        assert!(bend < 1e-3, "fc {fc}: bending {bend:e}");
        // axial/torsion: only once the span modes of the family are kept (first axial span
        // mode 259 Hz); at 600 Hz the torsional line modes near 120-200 Hz sit close to the
        // span torsion modes (160, 321 Hz) and converge more slowly (printed, not asserted)
        if fc == 300.0 {
            assert!(other < 1e-3, "fc {fc}: axial/torsion {other:e}");
        }
        previous = Some(f);
    }
}

#[test]
fn static_gravity_deflection_is_exact_with_the_correction_vectors() {
    let free = shaft(ShearModel::Timoshenko, true).assemble().unwrap();
    let sup = supported(shaft(ShearModel::Timoshenko, true))
        .assemble()
        .unwrap();
    let exact = fe::solve_static(&sup, &sup.gravity_load(), &[])
        .unwrap()
        .displacement;
    let umax = exact.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let err_of = |correction: bool| {
        let opts = ReductionOptions {
            selection: ModeSelection::Count(12),
            gravity_correction: correction,
            ..Default::default()
        };
        let r = fe::reduce(&free, &interfaces(), &opts).unwrap();
        let q = r
            .solve_static(r.gravity_load(), &support_coords(&r))
            .unwrap();
        let u = r.recover(&q).unwrap();
        let err = exact
            .iter()
            .zip(&u)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        (err / umax, r.n())
    };
    let (with, n_with) = err_of(true);
    let (without, n_without) = err_of(false);
    println!(
        "gravity sag, max |u| = {umax:.4e} m: relative error {with:.2e} with correction ({n_with} coords), {without:.2e} without ({n_without})"
    );
    // round-off: the exact solution lies in the basis
    assert!(with < 1e-10, "{with:e}");
    // without the correction the interior sag is only approximated by the 12 modes
    assert!(without > 1e-6, "{without:e}");
}

#[test]
fn cluster_handling() {
    let free = shaft(ShearModel::Timoshenko, false).assemble().unwrap();
    // fixed-interface modes come in groups of 4 (2 spans x 2 planes): a count of 6 splits one
    let split = ReductionOptions {
        selection: ModeSelection::Count(6),
        ..Default::default()
    };
    let r = fe::reduce(&free, &interfaces(), &split).unwrap();
    assert_eq!(r.n_modes(), 6);
    match r.warnings() {
        [
            ReductionWarning::ClusterSplit {
                kept: 6,
                count_to_close: 8,
                last_kept_hz,
                first_dropped_hz,
            },
        ] => {
            assert!((first_dropped_hz / last_kept_hz - 1.0).abs() < 1e-3);
        }
        w => panic!("expected one ClusterSplit warning, got {w:?}"),
    }
    let close = ReductionOptions {
        close_clusters: true,
        ..split
    };
    let r = fe::reduce(&free, &interfaces(), &close).unwrap();
    assert_eq!(r.n_modes(), 8);
    assert_eq!(
        r.warnings(),
        &[ReductionWarning::ClusterClosed {
            requested: 6,
            kept: 8
        }]
    );
    // a cut-off selection ends on a cluster boundary, without any warning
    for fc in [50.0, 61.7, 130.0] {
        let o = ReductionOptions {
            selection: ModeSelection::CutoffHz(fc),
            ..Default::default()
        };
        let r = fe::reduce(&free, &interfaces(), &o).unwrap();
        let f = r.fixed_interface_frequencies_hz();
        let next = r.first_dropped_frequency_hz().unwrap();
        assert!(
            next - f[f.len() - 1] > 1e-3 * f[f.len() - 1],
            "fc {fc}: {f:?} next {next}"
        );
        assert!(f.len().is_multiple_of(2), "axisymmetric: pairs");
    }
}

#[test]
fn reduced_matrices_structure_orthonormal_basis_and_damping() {
    let free = shaft(ShearModel::Timoshenko, true).assemble().unwrap();
    let base = ReductionOptions {
        selection: ModeSelection::Count(12),
        ..Default::default()
    };
    let r = fe::reduce(&free, &interfaces(), &base).unwrap();
    let (nb, n) = (r.n_boundary(), r.n());
    assert_eq!((nb, n), (18, 30));
    let (k, m, g) = (r.stiffness(), r.mass(), r.gyroscopic());
    let kmax = k.norm_max();
    // K_r = diag(K_bb condensed, omega_j^2): no boundary-mode coupling; M_nn = I
    for i in 0..nb {
        for j in nb..n {
            assert!(k[(i, j)].abs() < 1e-9 * kmax);
        }
    }
    for i in nb..n {
        for j in nb..n {
            let want = if i == j { 1.0 } else { 0.0 };
            assert!(
                (m[(i, j)] - want).abs() < 1e-10,
                "M_nn[{i},{j}] = {}",
                m[(i, j)]
            );
            if i != j {
                assert!(k[(i, j)].abs() < 1e-9 * kmax);
            }
        }
        let w = 2.0 * std::f64::consts::PI * r.fixed_interface_frequencies_hz()[i - nb];
        assert!((k[(i, i)] / (w * w) - 1.0).abs() < 1e-9);
    }
    for i in 0..n {
        for j in 0..n {
            assert!((m[(i, j)] - m[(j, i)]).abs() < 1e-14 * m.norm_max());
            assert!((g[(i, j)] + g[(j, i)]).abs() < 1e-14 * g.norm_max());
        }
    }
    // reduced gravity load keeps the total weight in the boundary translations
    let weight = shaft(ShearModel::Timoshenko, false).total_mass() * 9.81;
    let fz: f64 = SUPPORTS
        .iter()
        .map(|s| r.gravity_load()[r.interface_coordinates(*s).unwrap()[2]])
        .sum();
    assert!((fz / -weight - 1.0).abs() < 1e-12, "{fz} vs {weight}");
    // orthonormalised basis: same free-free spectrum, M = I, K diagonal
    let o = fe::reduce(
        &free,
        &interfaces(),
        &ReductionOptions {
            orthonormalize: true,
            ..base
        },
    )
    .unwrap();
    assert_eq!(o.basis(), Basis::Orthonormal);
    let lam_cb = r.modes(&[], n).unwrap().0;
    for i in 0..n {
        assert!((o.mass()[(i, i)] - 1.0).abs() < 1e-10);
        let scale = o.stiffness().norm_max();
        assert!((o.stiffness()[(i, i)] - lam_cb[i]).abs() < 1e-9 * scale);
        for j in 0..n {
            if i != j {
                assert!(o.mass()[(i, j)].abs() < 1e-10);
                assert!(o.stiffness()[(i, j)].abs() < 1e-9 * scale);
            }
        }
    }
    assert!(matches!(
        o.interface_coordinates("S1"),
        Err(FeError::NotAvailable(_))
    ));
    // the interface stays addressable: u_S1 = B eta, B = rows of Psi
    let b = o.interface_matrix("S1").unwrap();
    let psi = o.psi().unwrap();
    let dofs = &o.interface("S1").unwrap().full_dofs;
    for (row, &d) in dofs.iter().enumerate() {
        for c in 0..n {
            assert_eq!(b[(row, c)], psi[(d, c)]);
        }
    }
    // damping
    let zeta = 0.02;
    let md = fe::reduce(
        &free,
        &interfaces(),
        &ReductionOptions {
            damping: Damping::Modal(zeta),
            ..base
        },
    )
    .unwrap();
    for i in 0..n {
        for j in 0..n {
            let want = if i == j && i >= nb {
                2.0 * zeta * k[(i, i)].sqrt()
            } else {
                0.0
            };
            assert!((md.damping()[(i, j)] - want).abs() < 1e-12 * (1.0 + want));
        }
    }
    let (alpha, beta) = (0.5, 1e-4);
    let rd = fe::reduce(
        &free,
        &interfaces(),
        &ReductionOptions {
            damping: Damping::Rayleigh { alpha, beta },
            ..base
        },
    )
    .unwrap();
    for i in 0..n {
        for j in 0..n {
            let want = alpha * m[(i, j)] + beta * k[(i, j)];
            assert!((rd.damping()[(i, j)] - want).abs() <= 1e-12 * want.abs().max(1.0));
        }
    }
}

#[test]
fn section_forces_of_a_two_span_beam_under_gravity() {
    // Euler-Bernoulli two equal spans L under uniform load q: support moment q L^2 / 8,
    // reactions 3/8 q L, 10/8 q L, 3/8 q L (e.g. Roark's Formulas, continuous beams). With
    // cubic elements and consistent loads the nodal results are exact to round-off.
    let model = supported(shaft(ShearModel::EulerBernoulli, true));
    let sys = model.assemble().unwrap();
    let sol = fe::solve_static(&sys, &sys.gravity_load(), &[]).unwrap();
    let sec = Section::solid_circle(0.5).unwrap();
    let q = 7850.0 * sec.area() * 9.81;
    let l = 10.0;
    let mid = sys.node_index(&"S1".into()).unwrap();
    let reaction = |node: usize| sol.reaction[6 * node + 2];
    assert!((reaction(mid) / (1.25 * q * l) - 1.0).abs() < 1e-10);
    assert!((reaction(0) / (0.375 * q * l) - 1.0).abs() < 1e-10);
    let forces = fe::section_forces(&sys, &sol.displacement, None, true).unwrap();
    let at_mid: Vec<_> = forces.iter().filter(|r| r.node == mid).collect();
    assert_eq!(at_mid.len(), 2);
    for r in &at_mid {
        // hogging moment over the support: bending about local y (uz-ry plane)
        assert!(
            (r.forces.my.abs() / (q * l * l / 8.0) - 1.0).abs() < 1e-9,
            "{:?}",
            r.forces
        );
        let s = r.forces.my.abs() * 0.25 / sec.iy();
        assert!((r.stresses.bending / s - 1.0).abs() < 1e-12);
        assert!(r.forces.n.abs() < 1e-6 * q * l && r.forces.t.abs() < 1e-6 * q * l);
    }
    // shear jump across the support equals its reaction
    let jump = (at_mid[1].forces.vz - at_mid[0].forces.vz).abs();
    assert!(
        (jump / reaction(mid) - 1.0).abs() < 1e-9,
        "jump {jump} vs {}",
        reaction(mid)
    );
    // the same through a Craig-Bampton model with the correction vectors
    let free = shaft(ShearModel::EulerBernoulli, true).assemble().unwrap();
    let opts = ReductionOptions {
        gravity_correction: true,
        ..Default::default()
    };
    let r = fe::reduce(&free, &interfaces(), &opts).unwrap();
    let qr = r
        .solve_static(r.gravity_load(), &support_coords(&r))
        .unwrap();
    let fr = r.section_forces(&qr, None, true).unwrap();
    for (a, b) in fr.iter().zip(&forces) {
        assert_eq!((a.node, a.element, a.end), (b.node, b.element, b.end));
        assert!((a.forces.my - b.forces.my).abs() < 1e-6 * q * l * l / 8.0);
    }
}

#[test]
fn invalid_reductions_are_errors() {
    let free = shaft(ShearModel::Timoshenko, false).assemble().unwrap();
    let o = ReductionOptions::default();
    assert!(matches!(
        fe::reduce(&free, &["nope".into()], &o),
        Err(FeError::UnknownNode(_))
    ));
    assert!(matches!(
        fe::reduce(&free, &["S0".into(), "S0".into()], &o),
        Err(FeError::DofConflict(_))
    ));
    assert!(matches!(
        fe::reduce(&free, &[], &o),
        Err(FeError::InvalidInput(_))
    ));
    let sup = supported(shaft(ShearModel::Timoshenko, false))
        .assemble()
        .unwrap();
    assert!(matches!(
        fe::reduce(&sup, &interfaces(), &o),
        Err(FeError::DofConflict(_))
    ));
    // two disconnected shafts, interfaces on one only: the other keeps its rigid modes
    let mut two = shaft(ShearModel::Timoshenko, false);
    let a = two.add_node([0.0, 5.0, 0.0], Some("lone_a")).unwrap();
    let b = two.add_node([1.0, 5.0, 0.0], Some("lone_b")).unwrap();
    two.add_beam(a, b, Section::solid_circle(0.1).unwrap(), Material::steel())
        .unwrap();
    let sys = two.assemble().unwrap();
    assert!(matches!(
        fe::reduce(&sys, &interfaces(), &o),
        Err(FeError::SingularInterior { .. })
    ));
    let bad_fc = ReductionOptions {
        selection: ModeSelection::CutoffHz(-1.0),
        ..Default::default()
    };
    assert!(matches!(
        fe::reduce(&free, &interfaces(), &bad_fc),
        Err(FeError::InvalidInput(_))
    ));
}
