//! Mass properties from geometry against closed forms: cylinder, box, sphere, hollow
//! cylinder (vs solid minus bore, computed by parry), closed meshes read from OBJ and STL,
//! and the same shapes placed in a link through a scenario.

use driveline::io::assets::FileAssets;
use driveline::io::scenario::Scenario;
use driveline::spec::AssetSource;
use driveline::spec::mass_properties::{MassProperties, TriangleMesh};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;
use std::path::Path;

/// A mesh of the test assets, read through the scenario reader's asset source.
fn read_mesh(file: &str) -> TriangleMesh {
    FileAssets::new(Some(assets().to_path_buf()))
        .mesh(file)
        .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn assert_inertia(j: &Matrix3<f64>, diag: [f64; 3], tol: f64) {
    let scale = diag.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    for r in 0..3 {
        for c in 0..3 {
            let want = if r == c { diag[r] } else { 0.0 };
            assert!(
                (j[(r, c)] - want).abs() <= tol * scale,
                "I[{r}{c}] = {} want {want}",
                j[(r, c)]
            );
        }
    }
}

const RHO: f64 = 7850.0;

#[test]
fn solid_cylinder_along_z_matches_closed_form() {
    let (r, l) = (0.3, 1.7);
    let c = MassProperties::cylinder(RHO, r, 0.0, l).unwrap();
    let m = RHO * PI * r * r * l;
    assert!(rel(c.mass, m) < 1e-12);
    let d = m * (3.0 * r * r + l * l) / 12.0;
    assert_inertia(&c.inertia, [d, d, m * r * r / 2.0], 1e-12);
    assert_eq!(c.com, Vector3::zeros());
}

#[test]
fn box_and_sphere_match_closed_form() {
    let (a, b, c) = (0.4, 1.1, 2.3);
    let p = MassProperties::cuboid(RHO, [a, b, c]).unwrap();
    let m = RHO * a * b * c;
    assert!(rel(p.mass, m) < 1e-12);
    assert_inertia(
        &p.inertia,
        [
            m * (b * b + c * c) / 12.0,
            m * (a * a + c * c) / 12.0,
            m * (a * a + b * b) / 12.0,
        ],
        1e-12,
    );
    let r = 0.25;
    let s = MassProperties::sphere(RHO, r).unwrap();
    let ms = RHO * 4.0 / 3.0 * PI * r * r * r;
    assert!(rel(s.mass, ms) < 1e-12);
    let i = 0.4 * ms * r * r;
    assert_inertia(&s.inertia, [i, i, i], 1e-12);
}

#[test]
fn hollow_cylinder_equals_solid_minus_bore() {
    // Independent: the tube's closed form against parry's solid cylinders, outer minus bore.
    let (ro, ri, l) = (0.3, 0.125, 2.0);
    let tube = MassProperties::cylinder(RHO, ro, ri, l).unwrap();
    let outer = MassProperties::cylinder(RHO, ro, 0.0, l).unwrap();
    let bore = MassProperties::cylinder(RHO, ri, 0.0, l).unwrap();
    assert!(rel(tube.mass, outer.mass - bore.mass) < 1e-12);
    for k in 0..3 {
        let want = outer.inertia[(k, k)] - bore.inertia[(k, k)];
        assert!(rel(tube.inertia[(k, k)], want) < 1e-12, "axis {k}");
    }
    assert!(MassProperties::cylinder(RHO, 0.1, 0.1, 1.0).is_err());
}

fn assets() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/assets"))
}

#[test]
fn closed_box_mesh_from_obj_and_stl_matches_closed_form() {
    let (a, b, c) = (1.0, 2.0, 3.0);
    let m = RHO * a * b * c;
    for f in ["box_1x2x3.obj", "box_1x2x3.stl"] {
        let (v, t) = read_mesh(f);
        assert_eq!((v.len(), t.len()), (8, 12), "{f}");
        let p = MassProperties::mesh(RHO, f, &v, &t).unwrap();
        // vertices are exact in f32, so only the integration's round-off remains
        assert!(rel(p.mass, m) < 1e-9, "{f}: mass {}", p.mass);
        assert!(
            (p.com - Vector3::new(0.5, 1.0, 1.5)).norm() < 1e-9,
            "{f}: com {}",
            p.com
        );
        assert_inertia(
            &p.inertia,
            [
                m * (b * b + c * c) / 12.0,
                m * (a * a + c * c) / 12.0,
                m * (a * a + b * b) / 12.0,
            ],
            1e-9,
        );
    }
}

#[test]
fn open_or_inward_meshes_are_rejected() {
    let (v, t) = read_mesh("box_inward.obj");
    let e = MassProperties::mesh(RHO, "box_inward.obj", &v, &t)
        .unwrap_err()
        .to_string();
    assert!(e.contains("wound inward"), "{e}");
    let (v, t) = read_mesh("box_open.obj");
    let e = MassProperties::mesh(RHO, "box_open.obj", &v, &t)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not closed"), "{e}");
}

#[test]
fn link_geometry_in_a_scenario_is_placed_and_summed() {
    // A tube along x (the cylinder's z turned by pitch 90 deg), plus a mesh box shifted so its
    // centre is at the link origin, plus a box at x = 1: totals by hand.
    let xml = format!(
        r#"<robot name="geo">
  <link name="shaft">
    <density value="{RHO} kg/m^3"/>
    <collision>
      <origin rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.3" length="2" inner_radius="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.5 -1 -1.5"/>
      <geometry><mesh filename="box_1x2x3.stl"/></geometry>
    </collision>
    <collision>
      <origin xyz="1 0 0"/>
      <geometry><box size="1 2 3"/></geometry>
    </collision>
  </link>
  <joint name="place" type="floating"><parent link="ground"/><child link="shaft"/></joint>
</robot>"#
    );
    let sc = Scenario::from_xml(&xml, "geo", Some(assets().to_path_buf())).unwrap();
    let body = &sc.spec.bodies[0];
    let p = sc.spec.mass_properties(body).unwrap();
    let mt = RHO * PI * (0.09 - 0.01) * 2.0;
    let mb = RHO * 6.0;
    let m = mt + 2.0 * mb;
    assert!(rel(p.mass, m) < 1e-9);
    // the two boxes at x = 0 and x = 1, the tube at 0: com x = mb / m
    assert!(
        (p.com - Vector3::new(mb / m, 0.0, 0.0)).norm() < 1e-9,
        "{}",
        p.com
    );
    let ixx = mt * (0.09 + 0.01) / 2.0 + 2.0 * mb * (4.0 + 9.0) / 12.0;
    let iyy_t = mt * (3.0 * 0.1 + 4.0) / 12.0;
    let iyy_b = mb * (1.0 + 9.0) / 12.0;
    let izz_b = mb * (1.0 + 4.0) / 12.0;
    // parallel axis: boxes at x = 0 and 1, tube at 0, about com x = mb/m
    let cx = mb / m;
    let shift = mt * cx * cx + mb * cx * cx + mb * (1.0 - cx) * (1.0 - cx);
    assert_inertia(
        &p.inertia,
        [
            ixx,
            iyy_t + 2.0 * iyy_b + shift,
            iyy_t + 2.0 * izz_b + shift,
        ],
        1e-9,
    );
    // and the compiled body has exactly these mass properties
    let model = sc.compile().unwrap();
    assert!(rel(model.bodies()[0].mass, m) < 1e-12);
}
