//! The bad-input corpus through the library: every file in tests/bad_scenarios/ fails with
//! one message naming the file and the line marked `<!-- error -->`, containing the
//! fragment in its `.expected` sidecar. Also: unit warnings carry their line.

#[path = "bad_scenarios/corpus.rs"]
mod corpus;

use corpus::corpus;
use driveline::io::scenario::{Scenario, ScenarioError};
use std::path::Path;

fn load_and_compile(p: &Path) -> Result<(), ScenarioError> {
    Scenario::from_file(p)?.compile().map(|_| ())
}

#[test]
fn every_bad_scenario_fails_with_its_message_at_its_line() {
    let cases = corpus();
    assert!(cases.len() >= 55, "{} corpus files", cases.len());
    let mut failures = Vec::new();
    for (p, line, fragment) in &cases {
        let err = match load_and_compile(p) {
            Ok(()) => {
                failures.push(format!(
                    "{}: loaded and compiled without error",
                    p.display()
                ));
                continue;
            }
            Err(e) => e,
        };
        let msg = err.to_string();
        let at = format!("{}:{line}:", p.display());
        if !msg.starts_with(&at) || !msg.contains(fragment.as_str()) || msg.contains('\n') {
            failures.push(format!(
                "{}:\n  got      {msg}\n  expected {at}... {fragment}",
                p.display()
            ));
        }
        assert_eq!(err.loc.map(|l| l.line), Some(*line));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn values_in_the_wrong_unit_are_warnings_with_their_line() {
    let xml = r#"<robot name="warn">
  <link name="shaft">
    <density value="7.85"/>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
  <joint name="p" type="floating"><parent link="ground"/><child link="shaft"/></joint>
  <bearing name="GB1" parent="ground" child="shaft" radial_stiffness="0.5"/>
</robot>"#;
    let sc = Scenario::from_xml(xml, "warn.urdf", None).unwrap();
    let w: Vec<String> = sc.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(
        w.iter()
            .any(|m| m.starts_with("warn.urdf:7:3:") && m.contains("below 1 N/m")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|m| m.starts_with("warn.urdf:2:3:") && m.contains("density 7.85")),
        "{w:?}"
    );
    // a warning, not an error: the model still compiles
    sc.compile().unwrap();
}
