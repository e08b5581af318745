//! `<coupling>` (every type) and `<ball_bearing>` (library and explicit geometry) in a
//! scenario: read with units, round trip through XML and JSON to an equal spec, compile to
//! the element types, and behave like the elements built directly (static stiffness
//! against Hooke's law, the Hertz bearing against `BallBearing::solve_static`).

use driveline::elements::bearing::hertz_ball::{Arrangement, BallBearing};
use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::solvers::statics::StaticOptions;
use driveline::spec::*;

const TOUR: &str = r#"<?xml version="1.0"?>
<robot name="coupling_tour">
  <link name="a"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="b"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="c"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="d"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="e"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="f"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="g"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <joint name="a_pose" type="floating"><parent link="ground"/><child link="a"/><origin xyz="0 0 0"/></joint>
  <joint name="b_pose" type="floating"><parent link="ground"/><child link="b"/><origin xyz="0.1 0 0"/></joint>
  <joint name="c_pose" type="floating"><parent link="ground"/><child link="c"/><origin xyz="0.2 0 0"/></joint>
  <joint name="d_pose" type="floating"><parent link="ground"/><child link="d"/><origin xyz="0.3 0 0"/></joint>
  <joint name="e_pose" type="floating"><parent link="ground"/><child link="e"/><origin xyz="0.4 0 0"/></joint>
  <joint name="f_pose" type="floating"><parent link="ground"/><child link="f"/><origin xyz="0.5 0 0"/></joint>
  <joint name="g_pose" type="floating"><parent link="ground"/><child link="g"/><origin xyz="0.6 0 0"/></joint>
  <coupling name="elastic" type="elastomeric" parent="ground" child="a"
            axial_stiffness="2e5 N/m" radial_stiffness="1e6 N/m" bending_stiffness="2e3 N m/rad"
            torsional_stiffness="300 N m/deg" torsional_damping="0.5 N m s/rad"/>
  <coupling name="teeth" type="gear" parent="a" child="b" radial_stiffness="1 kN/mm"
            bending_stiffness="2e4" torsional_stiffness="5 MN m/rad" backlash="0.05 deg" smoothing="1e-5 rad">
    <origin xyz="0.05 0 0"/>
    <axial_friction stiffness="5e7 N/m" friction="0.1" pitch_radius="100 mm" pressure_angle="20 deg"/>
    <mancuso friction="0.1" pitch_radius="0.1 m" contact_angle="0.5 rad" crown_radius="0.5 m" sharpness="1e-4 rad"/>
  </coupling>
  <coupling name="discs" type="disc" parent="b" child="c" torsional_stiffness="1e6" bending_stiffness="5e4" radial_stiffness="1e8" axial_damping="10">
    <origin xyz="0.05 0 0"/>
    <point deflection="-2 mm" force="-5 kN"/>
    <point deflection="-1 mm" force="-1 kN"/>
    <point deflection="0 mm" force="0 kN"/>
    <point deflection="1 mm" force="1 kN"/>
    <point deflection="2 mm" force="5 kN"/>
  </coupling>
  <coupling name="plate" type="diaphragm" parent="c" child="d" outer_radius="150 mm" hub_radius="50 mm"
            thickness="2 mm" youngs_modulus="200 GPa" poisson="0.3" torsional_stiffness="1e6" radial_stiffness="1e8">
    <origin xyz="0.05 0 0"/>
    <point speed="0 rpm" axial_stiffness="1e6 N/m"/>
    <point speed="3000 rpm" axial_stiffness="1.5e6 N/m"/>
  </coupling>
  <coupling name="hydraulic" type="fluid" parent="d" child="e" speed_source="input" slip="2 rad/s">
    <origin xyz="0.05 0 0"/>
    <point speed="0 rad/s" stiffness="2e4 N m/rad" damping="40 N m s/rad"/>
    <point speed="100 rad/s" stiffness="5e4 N m/rad" damping="25 N m s/rad"/>
  </coupling>
  <coupling name="bolted" type="flange" parent="e" child="f"><origin xyz="0.05 0 0"/></coupling>
  <ball_bearing name="B1" parent="ground" child="f" library="uuv1" damping="100 N s/m">
    <origin xyz="0.5 0 0"/>
  </ball_bearing>
  <ball_bearing name="B2" parent="ground" child="g" pitch_diameter="69.014 mm" ball_count="20"
                ball_diameter="5.82 mm" inner_groove_radius="3.026 mm" outer_groove_radius="3.085 mm"
                radial_clearance="-5 um_not_a_unit" cage_angle="9 deg">
    <origin xyz="0.6 0 0"/>
  </ball_bearing>
</robot>
"#;

fn tour() -> String {
    // a negative clearance (preload) so the explicit bearing carries load at rest
    TOUR.replace("-5 um_not_a_unit", "-0.005 mm")
}

#[test]
fn every_coupling_type_and_both_bearing_forms_read_with_units() {
    let sc = Scenario::from_xml(&tour(), "tour", None).unwrap_or_else(|e| panic!("{e}"));
    let s = &sc.spec;
    assert_eq!(s.couplings.len(), 6);
    assert_eq!(s.ball_bearings.len(), 2);
    let types: Vec<&str> = s.couplings.iter().map(|c| c.kind.type_name()).collect();
    assert_eq!(
        types,
        [
            "elastomeric",
            "gear",
            "disc",
            "diaphragm",
            "fluid",
            "flange"
        ]
    );
    // 300 N m/deg -> N m/rad exactly as the seed's conversion k * 180 / pi
    let CouplingKindSpec::Elastomeric { torsion, axial, .. } = &s.couplings[0].kind else {
        panic!()
    };
    assert_eq!(torsion.stiffness, 300.0 * 180.0 / std::f64::consts::PI);
    assert_eq!((axial.stiffness, torsion.damping), (2e5, 0.5));
    let CouplingKindSpec::Gear {
        radial,
        backlash,
        axial,
        mancuso,
        ..
    } = &s.couplings[1].kind
    else {
        panic!()
    };
    assert_eq!(radial.stiffness, 1e6);
    assert_eq!(*backlash, 0.05f64.to_radians());
    assert_eq!(axial.unwrap().pitch_radius, 0.1);
    assert_eq!(mancuso.unwrap().sharpness, 1e-4);
    let CouplingKindSpec::Disc {
        deflection, force, ..
    } = &s.couplings[2].kind
    else {
        panic!()
    };
    assert_eq!(deflection[4], 2e-3);
    assert_eq!(force[4], 5e3);
    let CouplingKindSpec::Diaphragm { speed, plate, .. } = &s.couplings[3].kind else {
        panic!()
    };
    assert_eq!(speed[1], 3000.0 * 2.0 * std::f64::consts::PI / 60.0);
    assert_eq!(plate.youngs_modulus, 200e9);
    assert_eq!(s.ball_bearings[0].source, BallBearingSource::Table1(1));
    let BallBearingSource::Geometry(g) = &s.ball_bearings[1].source else {
        panic!()
    };
    assert_eq!(g.ball_count, 20);
    assert_eq!(
        g.arrangement,
        Arrangement::DeepGroove {
            radial_clearance: -5e-6
        }
    );
    // the geometry equals Table 1 bearing #2 apart from the clearance
    let t1 = BallBearing::uuv_table1(2).unwrap();
    assert_eq!(g.pitch_diameter, t1.geometry().pitch_diameter);
    let model = sc.compile().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(model.n_dof(), 7 * 6);
}

#[test]
fn couplings_and_bearings_round_trip_through_xml_and_json() {
    let a = Scenario::from_xml(&tour(), "tour", None).unwrap();
    let xml = a.spec.to_xml();
    let b = Scenario::from_xml(&xml, "written", None)
        .unwrap_or_else(|e| panic!("written file does not read back: {e}\n{xml}"));
    assert_eq!(a.spec, b.spec, "XML round trip changed the spec\n{xml}");
    assert_eq!(xml, b.spec.to_xml());
    let json = serde_json::to_string(&a.spec).unwrap();
    let c: ModelSpec = serde_json::from_str(&json).unwrap();
    assert_eq!(a.spec, c);
    eprintln!(
        "coupling tour: {} bytes written, round trip equal",
        xml.len()
    );
}

/// A static twist of the elastomeric coupling under a torque: the coupling's torsional
/// spring is the only torsional restraint of link `a`, so the twist is `T / k` (small
/// rotations; independent of the element code: Hooke's law with the scenario's k).
#[test]
fn elastomeric_coupling_twists_by_torque_over_stiffness() {
    let xml = r#"<robot name="twist">
  <link name="hub"><inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="6e-4" iyz="0" izz="6e-4"/></inertial></link>
  <joint name="hub_pose" type="floating"><parent link="ground"/><child link="hub"/><origin xyz="0 0 0"/></joint>
  <coupling name="C" type="elastomeric" parent="ground" child="hub" axial_stiffness="2e5 N/m"
            radial_stiffness="1e6 N/m" bending_stiffness="2e3 N m/rad" torsional_stiffness="300 N m/deg"/>
  <load name="T" type="constant" link="hub" torque="0.01 0 0"/>
</robot>"#;
    let sc = Scenario::from_xml(xml, "twist", None).unwrap();
    let model = sc.compile().unwrap();
    let mut st = State::initial(&model);
    StaticOptions::default()
        .solve(&model, &model.params(), &mut st)
        .unwrap();
    let twist = model
        .element_output(&model.params(), "C", "twist_rad", &st)
        .unwrap();
    let k = 300.0 * 180.0 / std::f64::consts::PI;
    let exact = 0.01 / k;
    let e = (twist / exact - 1.0).abs();
    eprintln!("elastomeric coupling: twist {twist:.6e} rad vs T/k {exact:.6e}, rel. error {e:.1e}");
    // the twist is 1e-6 rad: the geometric nonlinearity is O(phi^2) ~ 1e-12
    assert!(e < 1e-8, "{e}");
}

/// A shaft on a `<ball_bearing>` with explicit geometry (Table 1 bearing #2 with a 5 um
/// preload, so the radial stiffness is finite at the centre and Newton starts there)
/// under a 1 kN radial load: the multibody static deflection equals the bearing model's own
/// static solution (`BallBearing::solve_radial_axial`, an independent Newton on the per-ball
/// equilibrium). A bushing holds the axial, spin and tilt directions, which carry no load
/// by symmetry (the preloaded deep-groove bearing is stiffless there to first order).
#[test]
fn ball_bearing_from_the_scenario_deflects_like_the_bearing_model() {
    let xml = r#"<robot name="journal">
  <link name="shaft"><inertial><mass value="2"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="5e-3" iyz="0" izz="5e-3"/></inertial></link>
  <joint name="shaft_pose" type="floating"><parent link="ground"/><child link="shaft"/><origin xyz="0 0 0"/></joint>
  <ball_bearing name="B" parent="ground" child="shaft" pitch_diameter="69.014 mm" ball_count="20"
                ball_diameter="5.82 mm" inner_groove_radius="3.026 mm" outer_groove_radius="3.085 mm"
                radial_clearance="-0.005 mm"/>
  <bushing name="hold" parent="ground" child="shaft"><stiffness x="1e7" rx="1e4" ry="1e4" rz="1e4"/></bushing>
  <load name="F" type="constant" link="shaft" force="0 1000 0"/>
</robot>"#;
    let sc = Scenario::from_xml(xml, "journal", None).unwrap_or_else(|e| panic!("{e}"));
    let model = sc.compile().unwrap();
    let mut st = State::initial(&model);
    StaticOptions {
        max_iterations: 100,
        abs_tol: 1e-15,
    }
    .solve(&model, &model.params(), &mut st)
    .unwrap();
    let dy = model
        .element_output(&model.params(), "B", "dy_m", &st)
        .unwrap();
    let BallBearingSource::Geometry(g) = &sc.spec.ball_bearings[0].source else {
        panic!()
    };
    let want = BallBearing::new(*g)
        .unwrap()
        .solve_radial_axial(1000.0, 0.0)
        .unwrap()
        .displacement[1];
    let e = (dy / want - 1.0).abs();
    eprintln!(
        "ball bearing from the scenario, 1 kN radial: dy {dy:.9e} m vs solve_static {want:.9e} m, rel {e:.1e}"
    );
    // both Newton solutions converge to round-off; the element reads the deflection in
    // the housing frame exactly (no tilt, no axial motion under this load)
    assert!(e < 1e-9, "{e}");
}
