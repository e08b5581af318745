//! Eigensolvers: sparse block shift-invert Lanczos against the dense solver, mass
//! normalisation, rigid modes of a free model, Sturm counts, and exactly repeated
//! eigenvalues of higher multiplicity than the block size.

use driveline::fe;
use driveline::fe::{
    DofMask, EigenMethod, EigenOptions, Material, Segment, ShaftLineSpec, ShearModel,
};
use driveline::reference::shaft_line;

fn shaft_20m() -> fe::FeSystem {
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
        shear: ShearModel::Timoshenko,
        rotary_inertia: true,
    }
    .mesh()
    .unwrap();
    for s in ["S0", "S1", "S2"] {
        m.fix(s, DofMask::LATERAL).unwrap();
    }
    m.fix("S0", DofMask::AXIAL.union(DofMask::TORSION)).unwrap();
    m.assemble().unwrap()
}

#[test]
fn sparse_matches_dense_and_is_mass_normalised() {
    let sys = shaft_20m();
    let dense = fe::modes(
        &sys,
        30,
        &EigenOptions {
            method: EigenMethod::Dense,
            ..Default::default()
        },
    )
    .unwrap();
    let sparse = fe::modes(
        &sys,
        30,
        &EigenOptions {
            method: EigenMethod::Sparse,
            ..Default::default()
        },
    )
    .unwrap();
    let mut worst = 0.0f64;
    for (a, b) in dense.eigenvalues.iter().zip(&sparse.eigenvalues) {
        worst = worst.max((a / b - 1.0).abs());
    }
    // both solve the same pencil; tolerance 1e-10 on the Ritz residual gives ~1e-12 on lambda
    assert!(worst < 1e-9, "{worst:e}");
    let k = fe::sparse::Sparse::to_dense(sys.k());
    let m = fe::sparse::Sparse::to_dense(sys.m());
    let x = &sparse.shapes;
    let xtmx = x.transpose() * &m * x;
    let xtkx = x.transpose() * &k * x;
    for i in 0..30 {
        for j in 0..30 {
            let want = if i == j { 1.0 } else { 0.0 };
            assert!(
                (xtmx[(i, j)] - want).abs() < 1e-9,
                "X^T M X [{i},{j}] = {}",
                xtmx[(i, j)]
            );
        }
        assert!((xtkx[(i, i)] / sparse.eigenvalues[i] - 1.0).abs() < 1e-9);
    }
    // Sturm count agrees with the computed spectrum
    let f = sparse.frequencies_hz();
    let probe = 0.5 * (f[19] + f[20]);
    assert_eq!(fe::count_below(&sys, probe).unwrap(), 20);
    println!("20 m shaft: sparse vs dense worst relative eigenvalue difference {worst:.1e}");
}

#[test]
fn free_model_has_six_rigid_modes() {
    let sys = shaft_line::shaft_line().assemble().unwrap();
    let m = fe::modes(&sys, 10, &EigenOptions::default()).unwrap();
    let f = m.frequencies_hz();
    assert!(f[..6].iter().all(|x| x.abs() < 1e-4), "{f:?}");
    assert!(f[6] > 0.1, "{f:?}");
    println!(
        "free-free reference line: rigid |f| <= {:.1e} Hz, first elastic {:.4} Hz",
        f[..6].iter().fold(0.0f64, |a, b| a.max(b.abs())),
        f[6]
    );
}

#[test]
fn multiplicity_larger_than_the_block_is_recovered() {
    // all interface nodes of the reference line clamped: the 13 spans decouple and the four
    // 11 m spans give an 8-fold eigenvalue (2 planes), the three 10.5 m spans a 6-fold one.
    // A block of 4 cannot see all 8 in exact arithmetic; the Sturm check must catch it.
    let mut model = shaft_line::shaft_line();
    for name in shaft_line::INTERFACE_NODES {
        model.fix(name, DofMask::ALL).unwrap();
    }
    let sys = model.assemble().unwrap();
    let opts = EigenOptions {
        method: EigenMethod::Sparse,
        block_size: Some(4),
        ..Default::default()
    };
    let f = fe::modes(&sys, 14, &opts).unwrap().frequencies_hz();
    // the same spectrum from the per-span dense solution inside Craig-Bampton
    let free = shaft_line::shaft_line().assemble().unwrap();
    let r = fe::reduce(
        &free,
        &shaft_line::interface_nodes(),
        &fe::ReductionOptions {
            selection: fe::ModeSelection::Count(14),
            ..Default::default()
        },
    )
    .unwrap();
    let g = r.fixed_interface_frequencies_hz();
    for i in 0..14 {
        assert!(
            (f[i] / g[i] - 1.0).abs() < 1e-9,
            "mode {i}: {} vs {}",
            f[i],
            g[i]
        );
    }
    assert!((f[7] / f[0] - 1.0).abs() < 1e-9 && (f[8] / f[7] - 1.0) > 0.05);
    println!(
        "clamped spans: 8-fold {:.6} Hz, 6-fold {:.6} Hz",
        f[0], f[8]
    );
}

#[test]
fn oblique_beam_with_reference_vector_matches_the_axis_aligned_one() {
    // a general section (Iy != Iz) along x, and the same beam rotated so that x -> a, with the
    // reference vector rotated likewise (z -> R z): identical physics, identical spectrum
    use driveline::fe::{BeamModel, GeneralSection, Section};
    use nalgebra::{Rotation3, Vector3};
    let sec = Section::general(GeneralSection {
        area: 0.02,
        iy: 4e-5,
        iz: 1e-5,
        j: 2e-5,
        ky: 0.85,
        kz: 0.85,
        max_y: 0.1,
        max_z: 0.05,
        torsion_modulus: 2e-4,
    })
    .unwrap();
    let rot = Rotation3::from_scaled_axis(Vector3::new(0.3, -0.7, 0.5));
    let build = |r: &Rotation3<f64>| {
        let mut m = BeamModel::new();
        let n = 12;
        for i in 0..=n {
            let p = r * Vector3::new(3.0 * i as f64 / n as f64, 0.0, 0.0);
            m.add_node([p.x, p.y, p.z], None).unwrap();
        }
        let z = r * Vector3::z();
        for i in 0..n {
            let e = m.add_beam(i, i + 1, sec, Material::steel()).unwrap();
            m.elements[e].reference = Some([z.x, z.y, z.z]);
        }
        m.fix(0usize, DofMask::ALL).unwrap();
        // the point mass's polar axis is the model's spin axis: rotate it with the beam
        let a = r * Vector3::x();
        m.spin_axis = [a.x, a.y, a.z];
        m.add_point_mass(n, 50.0, 2.0, 1.0).unwrap();
        let sys = m.assemble().unwrap();
        fe::modes(&sys, 12, &EigenOptions::default())
            .unwrap()
            .frequencies_hz()
    };
    let (a, b) = (build(&Rotation3::identity()), build(&rot));
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-10, "{a:?} vs {b:?}");
    // and the planes are distinct (Iy != Iz), so the reference vector mattered
    assert!((a[1] / a[0] - 1.0).abs() > 0.1, "{a:?}");
    println!("oblique beam: worst relative frequency difference {worst:.1e}");
}
