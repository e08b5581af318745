//! Bad input gives typed errors, never a panic.

use driveline::fe;
use driveline::fe::{
    BeamModel, DofMask, EigenOptions, FeError, GeneralSection, Material, Section, Segment,
    ShaftLineSpec, ShearModel,
};

fn simple() -> BeamModel {
    let mut m = BeamModel::new();
    let a = m.add_node([0.0; 3], Some("a")).unwrap();
    let b = m.add_node([1.0, 0.0, 0.0], Some("b")).unwrap();
    m.add_beam(a, b, Section::solid_circle(0.1).unwrap(), Material::steel())
        .unwrap();
    m
}

#[test]
fn materials_and_sections() {
    assert!(matches!(
        Material::new(0.0, 80e9, 7850.0),
        Err(FeError::InvalidMaterial { what: "E", .. })
    ));
    assert!(matches!(
        Material::new(210e9, -1.0, 7850.0),
        Err(FeError::InvalidMaterial { what: "G", .. })
    ));
    assert!(matches!(
        Material::new(210e9, 80e9, -1.0),
        Err(FeError::InvalidMaterial { .. })
    ));
    assert!(matches!(
        Material::new(f64::NAN, 80e9, 1.0),
        Err(FeError::InvalidMaterial { .. })
    ));
    assert!(matches!(
        Material::from_poisson(210e9, 0.7, 1.0),
        Err(FeError::InvalidMaterial { .. })
    ));
    assert!(matches!(
        Section::hollow_circle(0.2, 0.2),
        Err(FeError::InvalidSection(_))
    ));
    assert!(matches!(
        Section::hollow_circle(-0.2, 0.0),
        Err(FeError::InvalidSection(_))
    ));
    assert!(matches!(
        Section::solid_circle(f64::INFINITY),
        Err(FeError::InvalidSection(_))
    ));
    let g = GeneralSection {
        area: 0.0,
        iy: 1.0,
        iz: 1.0,
        j: 1.0,
        ky: 0.8,
        kz: 0.8,
        max_y: 0.1,
        max_z: 0.1,
        torsion_modulus: 1.0,
    };
    assert!(matches!(
        Section::general(g),
        Err(FeError::InvalidSection(_))
    ));
    // the contract function cannot fail by signature: a zero length gives non-finite
    // entries, the checked variant an error
    let s = Section::solid_circle(0.1).unwrap();
    let k = fe::beam_local_stiffness(0.0, &s, &Material::steel(), ShearModel::Timoshenko);
    assert!(k.iter().any(|v| !v.is_finite()));
    assert!(
        fe::beam::try_beam_local_stiffness(0.0, &s, &Material::steel(), ShearModel::Timoshenko)
            .is_err()
    );
    assert!(
        fe::beam_local_mass(-1.0, &s, &Material::steel(), ShearModel::Timoshenko, true).is_err()
    );
}

#[test]
fn model_building_and_assembly() {
    let mut m = simple();
    assert!(matches!(
        m.add_node([0.0; 3], Some("a")),
        Err(FeError::DuplicateName(_))
    ));
    assert!(matches!(
        m.add_node([f64::NAN, 0.0, 0.0], None),
        Err(FeError::InvalidInput(_))
    ));
    let s = Section::solid_circle(0.1).unwrap();
    assert!(matches!(
        m.add_beam("a", "zz", s, Material::steel()),
        Err(FeError::UnknownNode(_))
    ));
    assert!(matches!(
        m.add_beam(0usize, 99usize, s, Material::steel()),
        Err(FeError::UnknownNode(_))
    ));
    assert!(matches!(
        m.add_point_mass("b", -1.0, 0.0, 0.0),
        Err(FeError::InvalidInput(_))
    ));
    assert!(matches!(
        m.fix("nowhere", DofMask::ALL),
        Err(FeError::UnknownNode(_))
    ));
    let mut asym = [[0.0; 6]; 6];
    asym[0][1] = 1.0;
    assert!(matches!(
        m.add_spring_matrix("b", asym),
        Err(FeError::InvalidInput(_))
    ));
    let mut neg = [[0.0; 6]; 6];
    neg[0][0] = -1.0;
    assert!(matches!(
        m.add_spring_matrix("b", neg),
        Err(FeError::InvalidInput(_))
    ));
    // zero-length element
    let mut z = simple();
    let c = z.add_node([1.0, 0.0, 0.0], None).unwrap();
    z.add_beam("b", c, s, Material::steel()).unwrap();
    assert!(matches!(
        z.assemble(),
        Err(FeError::InvalidElement { element: 1, .. })
    ));
    // same node at both ends
    let mut same = simple();
    same.add_beam("a", "a", s, Material::steel()).unwrap();
    assert!(matches!(
        same.assemble(),
        Err(FeError::InvalidElement { .. })
    ));
    // reference vector along the axis
    let mut rv = simple();
    rv.elements[0].reference = Some([1.0, 0.0, 0.0]);
    assert!(matches!(rv.assemble(), Err(FeError::InvalidElement { .. })));
    let mut axis = simple();
    axis.spin_axis = [2.0, 0.0, 0.0];
    assert!(matches!(axis.assemble(), Err(FeError::InvalidInput(_))));
    assert!(matches!(
        BeamModel::new().assemble(),
        Err(FeError::InvalidInput(_))
    ));
}

#[test]
fn solves_on_bad_input() {
    // a free beam has rigid-body modes: static solve names a DOF of the mechanism
    let sys = simple().assemble().unwrap();
    let f = vec![0.0; sys.n_dofs()];
    assert!(matches!(
        fe::solve_static(&sys, &f, &[]),
        Err(FeError::Mechanism { .. })
    ));
    assert!(matches!(
        fe::solve_static(&sys, &[1.0], &[]),
        Err(FeError::InvalidInput(_))
    ));
    assert!(matches!(
        fe::solve_static(&sys, &f, &[(0, 1.0)]),
        Err(FeError::DofConflict(_))
    ));
    let mut hinged = simple();
    hinged.fix("a", DofMask::TRANSLATIONS).unwrap();
    let sys = hinged.assemble().unwrap();
    assert!(matches!(
        fe::solve_static(&sys, &f, &[]),
        Err(FeError::Mechanism { node: _, .. })
    ));
    let mut all = simple();
    all.fix("a", DofMask::ALL).unwrap();
    all.fix("b", DofMask::ALL).unwrap();
    let sys = all.assemble().unwrap();
    assert!(matches!(
        fe::modes(&sys, 3, &EigenOptions::default()),
        Err(FeError::InvalidInput(_))
    ));
    // the free beam still has modes: six rigid ones near zero, found by the shifted solver
    let free = simple().assemble().unwrap();
    let m = fe::modes(
        &free,
        8,
        &EigenOptions {
            method: fe::EigenMethod::Sparse,
            ..Default::default()
        },
    );
    let f = m.unwrap().frequencies_hz();
    assert!(f[..6].iter().all(|x| x.abs() < 1e-3 * f[6]), "{f:?}");
}

#[test]
fn line_descriptions() {
    let base = ShaftLineSpec {
        x_start: 0.0,
        segments: vec![Segment {
            x_end: 4.0,
            outer: 0.3,
            inner: 0.1,
        }],
        material: Material::steel(),
        max_element_length: 0.5,
        points: vec![],
        shear: ShearModel::Timoshenko,
        rotary_inertia: true,
    };
    assert_eq!(base.mesh().unwrap().elements.len(), 8);
    let mut s = base.clone();
    s.segments.push(Segment {
        x_end: 3.0,
        outer: 0.3,
        inner: 0.0,
    });
    assert!(matches!(s.mesh(), Err(FeError::InvalidLine(_))));
    let mut s = base.clone();
    s.points = vec![("p".into(), 5.0)];
    assert!(matches!(s.mesh(), Err(FeError::InvalidLine(_))));
    let mut s = base.clone();
    s.points = vec![("p".into(), 1.0), ("q".into(), 1.0)];
    assert!(matches!(s.mesh(), Err(FeError::InvalidLine(_))));
    let mut s = base.clone();
    s.max_element_length = 0.0;
    assert!(matches!(s.mesh(), Err(FeError::InvalidLine(_))));
    let mut s = base.clone();
    s.segments[0].inner = 0.5;
    assert!(matches!(s.mesh(), Err(FeError::InvalidLine(_))));
    let mut s = base;
    s.segments = vec![];
    assert!(matches!(s.mesh(), Err(FeError::InvalidLine(_))));
}
