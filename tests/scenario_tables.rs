//! The reader, the writer and the attribute tables against each other, for every element
//! kind: with every number the writer may omit set (not zero), every attribute the reader
//! accepts on an element is written (but for alternatives to what is written), every
//! attribute written is accepted, reading what the writer wrote gives the same spec, and
//! every table attribute is written under its table name.

use driveline::io::scenario::Scenario;
use driveline::spec::attributes::{Item, Write};
use driveline::spec::{ElementKind, ModelSpec};
use std::collections::BTreeSet;
use std::path::Path;

/// Couplings of every type and both ball-bearing forms (the scenarios folder has only the
/// elastomeric coupling and library bearings).
const COUPLINGS: &str = r#"<?xml version="1.0"?>
<robot name="coupling_tour">
  <link name="a"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="b"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="c"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="d"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="e"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="f"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="g"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="h"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <joint name="a_pose" type="floating"><parent link="ground"/><child link="a"/><origin xyz="0 0 0"/></joint>
  <joint name="b_pose" type="floating"><parent link="ground"/><child link="b"/><origin xyz="0.1 0 0"/></joint>
  <joint name="c_pose" type="floating"><parent link="ground"/><child link="c"/><origin xyz="0.2 0 0"/></joint>
  <joint name="d_pose" type="floating"><parent link="ground"/><child link="d"/><origin xyz="0.3 0 0"/></joint>
  <joint name="e_pose" type="floating"><parent link="ground"/><child link="e"/><origin xyz="0.4 0 0"/></joint>
  <joint name="f_pose" type="floating"><parent link="ground"/><child link="f"/><origin xyz="0.5 0 0"/></joint>
  <joint name="g_pose" type="floating"><parent link="ground"/><child link="g"/><origin xyz="0.6 0 0"/></joint>
  <joint name="h_pose" type="floating"><parent link="ground"/><child link="h"/><origin xyz="0.7 0 0"/></joint>
  <coupling name="elastic" type="elastomeric" parent="ground" child="a" axial_stiffness="2e5"
            radial_stiffness="1e6" bending_stiffness="2e3" torsional_stiffness="300 N m/deg"/>
  <coupling name="teeth" type="gear" parent="a" child="b" radial_stiffness="1 kN/mm"
            bending_stiffness="2e4" torsional_stiffness="5 MN m/rad" backlash="0.05 deg" smoothing="1e-5 rad">
    <origin xyz="0.05 0 0"/>
    <axial_friction stiffness="5e7 N/m" friction="0.1" pitch_radius="100 mm" pressure_angle="20 deg"/>
    <mancuso friction="0.1" pitch_radius="0.1 m" contact_angle="0.5 rad" crown_radius="0.5 m" sharpness="1e-4 rad"/>
  </coupling>
  <coupling name="discs" type="disc" parent="b" child="c" torsional_stiffness="1e6">
    <origin xyz="0.05 0 0"/>
    <point deflection="-2 mm" force="-5 kN"/> <point deflection="0 mm" force="0 kN"/> <point deflection="2 mm" force="5 kN"/>
  </coupling>
  <coupling name="plate" type="diaphragm" parent="c" child="d" outer_radius="150 mm" hub_radius="50 mm"
            thickness="2 mm" youngs_modulus="200 GPa" torsional_stiffness="1e6" radial_stiffness="1e8">
    <origin xyz="0.05 0 0"/>
    <point speed="0 rpm" axial_stiffness="1e6 N/m"/> <point speed="3000 rpm" axial_stiffness="1.5e6 N/m"/>
  </coupling>
  <coupling name="hydraulic" type="fluid" parent="d" child="e">
    <origin xyz="0.05 0 0"/>
    <point speed="0" stiffness="2e4" damping="40"/> <point speed="100" stiffness="5e4" damping="25"/>
  </coupling>
  <coupling name="bolted" type="flange" parent="e" child="f"><origin xyz="0.05 0 0"/></coupling>
  <ball_bearing name="B1" parent="ground" child="f" library="uuv1"><origin xyz="0.5 0 0"/></ball_bearing>
  <ball_bearing name="B2" parent="ground" child="g" pitch_diameter="69.014 mm" ball_count="20"
                ball_diameter="5.82 mm" inner_groove_radius="3.026 mm" outer_groove_radius="3.085 mm"
                radial_clearance="-0.005 mm"><origin xyz="0.6 0 0"/></ball_bearing>
  <ball_bearing name="B3" parent="ground" child="h" pitch_diameter="69.014 mm" ball_count="20"
                ball_diameter="5.82 mm" inner_groove_radius="3.026 mm" outer_groove_radius="3.085 mm"
                contact_angle="15 deg"><origin xyz="0.7 0 0"/></ball_bearing>
</robot>
"#;

/// Every scenario of the folder, and the coupling tour.
fn scenarios() -> Vec<(String, Scenario)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    v.sort();
    let mut out: Vec<(String, Scenario)> = v
        .iter()
        .map(|p| (p.display().to_string(), Scenario::from_file(p).unwrap()))
        .collect();
    out.push((
        "coupling tour".into(),
        Scenario::from_xml(COUPLINGS, "couplings", None).unwrap_or_else(|e| panic!("{e}")),
    ));
    out
}

/// Give every attribute the writer omits when zero a small value, so that it is written.
fn fill<T: Item>(items: &mut [T]) {
    for item in items {
        for a in item.attributes() {
            if a.write == Write::NonZero && (a.get)(item) == 0.0 {
                (a.set)(item, 1e-3);
            }
        }
    }
}

fn fill_all(s: &mut ModelSpec) {
    for kind in ElementKind::ALL {
        match kind {
            ElementKind::Bushing => fill(&mut s.bushings),
            ElementKind::Bearing => fill(&mut s.bearings),
            ElementKind::TorsionalSpring => fill(&mut s.torsional_springs),
            ElementKind::PrescribedSpeed => fill(&mut s.prescribed_speeds),
            ElementKind::Load => fill(&mut s.loads),
            ElementKind::Mount => fill(&mut s.mounts),
            ElementKind::CouplingJoint => fill(&mut s.coupling_joints),
            ElementKind::Coupling => fill(&mut s.couplings),
            ElementKind::BallBearing => fill(&mut s.ball_bearings),
            ElementKind::GearMesh => fill(&mut s.gear_meshes),
            ElementKind::QuillShaft => fill(&mut s.quill_shafts),
            ElementKind::FlexibleBody => fill(&mut s.flexible_bodies),
        }
    }
}

/// Attributes the reader accepts on `tag` that the writer leaves out when they are an
/// alternative to what it writes (or a default it does not repeat).
fn alternatives(tag: &str) -> &'static [&'static str] {
    match tag {
        "mount" => &["damping_time", "axial_damping", "radial_damping"],
        "gear_mesh" => &[
            "transverse_pressure_angle",
            "normal_pressure_angle",
            "helix_angle",
            "hand",
            "torsional_stiffness",
            "line_of_action_stiffness",
            "damping",
            "line_of_action_damping",
            "damping_ratio",
            "loaded_flank",
            "pinion_teeth",
        ],
        "ball_bearing" => &[
            "library",
            "pitch_diameter",
            "ball_count",
            "ball_diameter",
            "inner_groove_radius",
            "outer_groove_radius",
            "radial_clearance",
            "contact_angle",
            "ball_modulus",
            "ball_poisson",
            "ring_modulus",
            "ring_poisson",
        ],
        "flexible_body" => &["modes", "cutoff_frequency"],
        "load" => &["blades"],
        "prescribed_speed" => &["speed"],
        "analysis" => &[
            "settle_window",
            "settle_tolerance",
            "average_window",
            "steady_tolerance",
            "start",
        ],
        "origin" => &["rpy"],
        _ => &[],
    }
}

/// The attributes the reader accepts on the element starting at byte `start` of `xml`: read
/// with an unknown attribute added there, from the error's list.
fn accepted(xml: &str, start: usize, tag: &str) -> BTreeSet<String> {
    let at = start + 1 + tag.len();
    let probe = format!("{} zz_probe=\"1\"{}", &xml[..at], &xml[at..]);
    let err = match Scenario::from_xml(&probe, "probe", None) {
        Ok(_) => panic!("<{tag}> accepted an unknown attribute"),
        Err(e) => e.to_string(),
    };
    assert!(
        err.contains("unknown attribute 'zz_probe'"),
        "<{tag}>: the probe did not reach the attribute check: {err}"
    );
    if err.contains("this element takes no attributes") {
        return BTreeSet::new();
    }
    let list = err
        .split("(allowed: ")
        .nth(1)
        .and_then(|s| s.strip_suffix(')'))
        .unwrap_or_else(|| panic!("<{tag}>: no list of attributes in: {err}"));
    list.split(", ").map(String::from).collect()
}

#[test]
fn reader_writer_and_tables_agree_for_every_kind() {
    let kinds: BTreeSet<&str> = ElementKind::ALL.iter().map(|k| k.tag()).collect();
    let mut seen = BTreeSet::new();
    for (file, sc) in scenarios() {
        let mut spec = sc.spec.clone();
        fill_all(&mut spec);
        let xml = spec.to_xml();
        let back = Scenario::from_xml(
            &xml,
            "written",
            Some(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")),
        )
        .unwrap_or_else(|e| panic!("{file}: the written file does not read back: {e}\n{xml}"));
        assert_eq!(
            back.spec, spec,
            "{file}: reading what was written changed the spec"
        );
        assert_eq!(
            back.spec.to_xml(),
            xml,
            "{file}: the writer is not a function of the spec"
        );
        let doc = roxmltree::Document::parse(&xml).unwrap();
        for top in doc.root_element().children().filter(|n| n.is_element()) {
            let tag = top.tag_name().name();
            if !kinds.contains(tag) && tag != "analysis" {
                continue;
            }
            seen.insert(tag.to_string());
            for el in top.descendants().filter(|n| n.is_element()) {
                let t = el.tag_name().name();
                let written: BTreeSet<String> =
                    el.attributes().map(|a| a.name().to_string()).collect();
                let acc = accepted(&xml, el.range().start, t);
                let extra: Vec<&String> = written.difference(&acc).collect();
                assert!(
                    extra.is_empty(),
                    "{file}: <{t}> written with {extra:?}, which the reader does not accept ({acc:?})"
                );
                let missing: Vec<&String> = acc
                    .difference(&written)
                    .filter(|a| !alternatives(t).contains(&a.as_str()))
                    .collect();
                assert!(
                    missing.is_empty(),
                    "{file}: <{t}> accepts {missing:?}, which the writer did not write"
                );
            }
        }
    }
    let missing: Vec<&&str> = kinds.iter().filter(|k| !seen.contains(**k)).collect();
    assert!(missing.is_empty(), "kinds without an example: {missing:?}");
}

/// Every table attribute of every item is the attribute of that name in the written file,
/// and reads back to the table's value.
#[test]
fn every_table_attribute_is_written_under_its_name() {
    fn check<T: Item>(file: &str, tag: &str, items: &[T], doc: &roxmltree::Document<'_>) {
        for item in items {
            let el = doc
                .root_element()
                .children()
                .find(|n| {
                    n.tag_name().name() == tag && n.attribute("name") == Some(item.item_name())
                })
                .unwrap_or_else(|| {
                    panic!("{file}: <{tag} name=\"{}\"> not written", item.item_name())
                });
            for a in item.attributes() {
                if !a.written(item) {
                    continue;
                }
                let text = el
                    .attribute(a.name)
                    .unwrap_or_else(|| panic!("{file}: <{tag}> lacks '{}'", a.name));
                let v: f64 = text.parse().unwrap();
                assert_eq!(
                    v.to_bits(),
                    (a.get)(item).to_bits(),
                    "{file}: {tag}.{}",
                    a.name
                );
            }
        }
    }
    for (file, sc) in scenarios() {
        let s = &sc.spec;
        let xml = s.to_xml();
        let doc = roxmltree::Document::parse(&xml).unwrap();
        for kind in ElementKind::ALL {
            let t = kind.tag();
            match kind {
                ElementKind::Bushing => check(&file, t, &s.bushings, &doc),
                ElementKind::Bearing => check(&file, t, &s.bearings, &doc),
                ElementKind::TorsionalSpring => check(&file, t, &s.torsional_springs, &doc),
                ElementKind::PrescribedSpeed => check(&file, t, &s.prescribed_speeds, &doc),
                ElementKind::Load => check(&file, t, &s.loads, &doc),
                ElementKind::Mount => check(&file, t, &s.mounts, &doc),
                ElementKind::CouplingJoint => check(&file, t, &s.coupling_joints, &doc),
                ElementKind::Coupling => check(&file, t, &s.couplings, &doc),
                ElementKind::BallBearing => check(&file, t, &s.ball_bearings, &doc),
                ElementKind::GearMesh => check(&file, t, &s.gear_meshes, &doc),
                ElementKind::QuillShaft => check(&file, t, &s.quill_shafts, &doc),
                ElementKind::FlexibleBody => check(&file, t, &s.flexible_bodies, &doc),
            }
        }
    }
}

/// The rule of every attribute that is an element parameter is the element's: the unit of
/// the attribute's dimension is the parameter's SI unit.
#[test]
fn table_dimensions_match_the_units_of_their_rules() {
    for (file, sc) in scenarios() {
        fn units<T: Item>(file: &str, items: &[T]) {
            for item in items {
                let mut all = item.attributes();
                all.extend(item.components());
                for a in all {
                    let si = a.dim.units().first().map_or("", |u| u.0);
                    assert_eq!(
                        si,
                        a.info.unit,
                        "{file}: {} '{}': {}",
                        T::KIND,
                        item.item_name(),
                        a.name
                    );
                }
            }
        }
        let s = &sc.spec;
        units(&file, &s.bushings);
        units(&file, &s.bearings);
        units(&file, &s.torsional_springs);
        units(&file, &s.prescribed_speeds);
        units(&file, &s.loads);
        units(&file, &s.mounts);
        units(&file, &s.coupling_joints);
        units(&file, &s.couplings);
        units(&file, &s.ball_bearings);
        units(&file, &s.gear_meshes);
        units(&file, &s.quill_shafts);
        units(&file, &s.flexible_bodies);
        units(&file, &s.bodies);
    }
}
