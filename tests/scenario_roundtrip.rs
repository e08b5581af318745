//! Every scenario in scenarios/ reads, writes and reads back to an equal ModelSpec (and an
//! equal spec through JSON), and the written file is itself valid.

use driveline::io::scenario::Scenario;
use driveline::spec::ModelSpec;
use std::path::{Path, PathBuf};

fn scenarios() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_scenario_round_trips_through_xml_and_json() {
    let files = scenarios();
    assert!(files.len() >= 4, "scenarios found: {files:?}");
    for f in files {
        let a = Scenario::from_file(&f).unwrap_or_else(|e| panic!("{e}"));
        let xml = a.spec.to_xml();
        // read back from text with the same asset root, as if saved beside the original
        let root = f.parent().map(Path::to_path_buf);
        let b = Scenario::from_xml(&xml, "written", root.clone()).unwrap_or_else(|e| {
            panic!(
                "{}: written file does not read back: {e}\n{xml}",
                f.display()
            )
        });
        assert_eq!(
            a.spec,
            b.spec,
            "{}: XML round trip changed the spec",
            f.display()
        );
        // a second write is byte-identical (the writer is a function of the spec)
        assert_eq!(xml, b.spec.to_xml(), "{}", f.display());
        let json = serde_json::to_string(&a.spec).unwrap();
        let c: ModelSpec = serde_json::from_str(&json).unwrap();
        assert_eq!(
            a.spec,
            c,
            "{}: JSON round trip changed the spec",
            f.display()
        );
        eprintln!(
            "{}: {} bytes written, round trip equal",
            f.display(),
            xml.len()
        );
    }
}

#[test]
fn save_writes_atomically_and_reads_back() {
    let f = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/torsional_chain.urdf");
    let spec = ModelSpec::from_file(&f).unwrap();
    let dir = std::env::temp_dir().join(format!("driveline_save_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("chain.urdf");
    spec.save(&out).unwrap();
    let back = ModelSpec::from_file(&out).unwrap();
    assert_eq!(spec, back);
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        vec!["chain.urdf".to_string()],
        "no temporary file may remain"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_spec_built_in_code_with_unplaced_joints_round_trips() {
    use driveline::spec::*;
    let mut s = ModelSpec::new("code");
    s.bodies.push(
        BodySpec::new(
            "a",
            MassSpec::Inertial(InertialSpec::new(1.0, [1.0, 1.0, 1.0])),
        )
        .at([0.5, 0.0, 0.0]),
    );
    s.bodies.push(BodySpec::new(
        "b",
        MassSpec::Inertial(InertialSpec::new(2.0, [1.0, 1.0, 1.0])),
    ));
    // j1 does not reproduce a's pose, j2 and j3 both have child b: one places, one loops
    s.joints
        .push(JointSpec::revolute("j1", "ground", "a", [0.0, 0.0, 1.0]));
    s.joints.push(JointSpec::fixed("j2", "ground", "b"));
    s.joints.push(JointSpec::fixed("j3", "a", "b"));
    let xml = s.to_xml();
    assert!(xml.contains("type=\"floating\""), "{xml}");
    assert!(xml.contains("<loop_joint"), "{xml}");
    let back = Scenario::from_xml(&xml, "code", None).unwrap().spec;
    assert_eq!(s, back, "{xml}");
}

#[test]
fn a_propeller_blade_count_round_trips_and_is_left_out_when_absent() {
    use driveline::spec::{LoadKind, TorqueLawSpec};
    let f = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/feature_tour.urdf");
    let src = std::fs::read_to_string(&f).unwrap();
    let plain =
        r#"<load name="propeller" type="propeller" link="shaft" p_max="44 MW" w_max="140 rpm"/>"#;
    assert!(src.contains(plain));
    let blades = |s: &ModelSpec| {
        s.loads
            .iter()
            .find_map(|l| match &l.kind {
                LoadKind::SpeedTorque {
                    law: TorqueLawSpec::Propeller { blades, .. },
                    ..
                } => Some(*blades),
                _ => None,
            })
            .unwrap()
    };
    let root = f.parent().map(Path::to_path_buf);
    // absent: none, and none written
    let a = Scenario::from_xml(&src, "tour", root.clone()).unwrap();
    assert_eq!(blades(&a.spec), None);
    assert!(!a.spec.to_xml().contains("blades"));
    assert!(!serde_json::to_string(&a.spec).unwrap().contains("blades"));
    // given: kept through XML and JSON
    let with = src.replace(plain, &plain.replace("/>", r#" blades="5"/>"#));
    let a = Scenario::from_xml(&with, "tour", root.clone()).unwrap();
    assert_eq!(blades(&a.spec), Some(5));
    let xml = a.spec.to_xml();
    assert!(xml.contains(r#"blades="5""#), "{xml}");
    let b = Scenario::from_xml(&xml, "written", root).unwrap();
    assert_eq!(a.spec, b.spec);
    assert_eq!(xml, b.spec.to_xml());
    let c: ModelSpec = serde_json::from_str(&serde_json::to_string(&a.spec).unwrap()).unwrap();
    assert_eq!(a.spec, c);
    // a spec built in code with blades 0 fails validation
    let mut bad = a.spec.clone();
    for l in &mut bad.loads {
        if let LoadKind::SpeedTorque {
            law: TorqueLawSpec::Propeller { blades, .. },
            ..
        } = &mut l.kind
        {
            *blades = Some(0);
        }
    }
    let err = bad.validate().unwrap_err().to_string();
    assert!(err.contains("blades must be an integer >= 1"), "{err}");
}
