//! What `check` reports about a scenario and its compiled model.

use driveline::io::scenario::Scenario;
use driveline::model::Model;
use driveline::spec::{JointKind, ModelSpec};
use serde_json::{Value, json};

/// Item counts by scenario kind (stable keys).
pub fn element_counts(spec: &ModelSpec) -> Vec<(&'static str, usize)> {
    let joints = |k: JointKind| spec.joints.iter().filter(|j| j.kind == k).count();
    vec![
        ("fixed_joints", joints(JointKind::Fixed)),
        ("revolute_joints", joints(JointKind::Revolute)),
        ("bushings", spec.bushings.len()),
        ("bearings", spec.bearings.len()),
        ("torsional_springs", spec.torsional_springs.len()),
        ("prescribed_speeds", spec.prescribed_speeds.len()),
        ("loads", spec.loads.len()),
        ("mounts", spec.mounts.len()),
        ("coupling_joints", spec.coupling_joints.len()),
        ("couplings", spec.couplings.len()),
        ("ball_bearings", spec.ball_bearings.len()),
        ("gear_meshes", spec.gear_meshes.len()),
        ("quill_shafts", spec.quill_shafts.len()),
        ("flexible_bodies", spec.flexible_bodies.len()),
        ("markers", spec.markers.len()),
        ("outputs", spec.outputs.len()),
    ]
}

/// Mass of each flexible body (empty when the scenario has none; the model compiled, so
/// its FE systems assemble).
fn flexible_masses(sc: &Scenario) -> Vec<(String, f64)> {
    driveline::spec::flexible_body_masses(&sc.spec).unwrap_or_default()
}

/// The `check` report as JSON.
pub fn check_json(sc: &Scenario, model: &Model) -> Value {
    let flexible = flexible_masses(sc);
    let bodies: Vec<Value> = model
        .bodies()
        .iter()
        .map(|b| {
            let node = &model.nodes()[b.node.index()];
            let com = match &node.init {
                driveline::model::nodes::NodeInit::Rigid { position, .. } => vec![position.x, position.y, position.z],
                _ => vec![],
            };
            let j = b.inertia;
            json!({
                "name": b.name,
                "mass_kg": b.mass,
                "com_m": com,
                "inertia_kg_m2": [[j[(0,0)], j[(0,1)], j[(0,2)]], [j[(1,0)], j[(1,1)], j[(1,2)]], [j[(2,0)], j[(2,1)], j[(2,2)]]],
            })
        })
        .collect();
    let counts: serde_json::Map<String, Value> = element_counts(&sc.spec)
        .into_iter()
        .map(|(k, n)| (k.to_string(), json!(n)))
        .collect();
    json!({
        "scenario": sc.spec.name,
        "file": sc.file,
        "bodies": bodies,
        "elements": counts,
        "dof": model.n_dof(),
        "constraints": model.n_multipliers(),
        "mass_rigid_bodies_kg": model.total_mass(),
        "mass_flexible_bodies_kg": flexible.iter().map(|(n, m)| (n.clone(), json!(m))).collect::<serde_json::Map<_, _>>(),
        "mass_total_kg": model.total_mass() + flexible.iter().map(|(_, m)| m).sum::<f64>(),
        "gravity_m_s2": sc.spec.gravity,
        "warnings": sc.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
    })
}

/// The `check` report as a table.
pub fn check_text(sc: &Scenario, model: &Model) -> String {
    let mut s = format!("scenario {} ({})\n", sc.spec.name, sc.file);
    let flexible = flexible_masses(sc);
    let flex_total: f64 = flexible.iter().map(|(_, m)| m).sum();
    s += &format!(
        "  {} bodies, {} DOF, {} constraint equations, total mass {:.6e} kg\n",
        model.bodies().len(),
        model.n_dof(),
        model.n_multipliers(),
        model.total_mass() + flex_total
    );
    if !flexible.is_empty() {
        s += &format!(
            "  (rigid bodies {:.6e} kg; flexible bodies{})\n",
            model.total_mass(),
            flexible
                .iter()
                .map(|(n, m)| format!(" {n} {m:.6e} kg"))
                .collect::<String>()
        );
    }
    s += "  bodies:\n";
    for b in model.bodies() {
        let j = b.inertia;
        s += &format!(
            "    {:<20} {:>14.6e} kg   Ixx Iyy Izz {:.6e} {:.6e} {:.6e} kg m^2\n",
            b.name,
            b.mass,
            j[(0, 0)],
            j[(1, 1)],
            j[(2, 2)]
        );
    }
    s += "  elements:\n";
    for (k, n) in element_counts(&sc.spec) {
        if n > 0 {
            s += &format!("    {k:<20} {n}\n");
        }
    }
    if sc.warnings.is_empty() {
        s += "  no warnings\n";
    } else {
        s += &format!("  {} warning(s):\n", sc.warnings.len());
        for w in &sc.warnings {
            s += &format!("    warning: {w}\n");
        }
    }
    s
}
