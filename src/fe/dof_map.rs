//! Node/DOF map text format of the Matrix Market exchange (see [`super::matrix_market`]):
//! `node <id> <x> <y> <z> [name]` lines, then one `<id> <dof>` (or `modal`) line per matrix row.

use super::error::{FeError, FeResult, InputProblem};
use super::matrix_market::perr;
use super::system::{DofId, FeNode, FeSystem};
use std::fmt::Write as _;
use std::path::Path;

/// A parsed DOF map: nodes and, per matrix row, its DOF (`None` for a modal coordinate).
#[derive(Debug, Clone, PartialEq)]
pub struct DofMap {
    /// Nodes (ids, optional positions and names), in order of first appearance.
    pub nodes: Vec<FeNode>,
    /// Per row: node index into `nodes` and local DOF, or `None` for a modal coordinate.
    pub rows: Vec<Option<DofId>>,
}

/// Parses DOF-map text; `path` only labels errors.
pub fn parse_dof_map(text: &str, path: &Path) -> FeResult<DofMap> {
    let mut nodes: Vec<FeNode> = Vec::new();
    let mut declared: Vec<bool> = Vec::new();
    let mut rows = Vec::new();
    let find = |nodes: &[FeNode], id: i64| nodes.iter().position(|n| n.id == id);
    for (i, raw) in text.lines().enumerate() {
        let ln = i + 1;
        let l = raw.split(['%', '#']).next().unwrap_or("").trim();
        if l.is_empty() {
            continue;
        }
        let t: Vec<&str> = l.split_whitespace().collect();
        let id_of = |s: &str| {
            s.parse::<i64>()
                .map_err(|_| perr(path, ln, format!("node id '{s}' is not an integer")))
        };
        match t[0] {
            "node" => {
                if !(t.len() == 5 || t.len() == 6) {
                    return Err(perr(path, ln, "expected 'node <id> <x> <y> <z> [name]'"));
                }
                let id = id_of(t[1])?;
                let mut p = [0.0; 3];
                for k in 0..3 {
                    p[k] = t[2 + k]
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| {
                            perr(
                                path,
                                ln,
                                format!("coordinate '{}' is not a finite number", t[2 + k]),
                            )
                        })?;
                }
                let name = t.get(5).map(|s| s.to_string());
                if let Some(n) = &name
                    && nodes.iter().any(|x| x.name.as_ref() == Some(n))
                {
                    return Err(perr(path, ln, format!("duplicate node name '{n}'")));
                }
                match find(&nodes, id) {
                    Some(k) if declared[k] => {
                        return Err(perr(path, ln, format!("node {id} declared twice")));
                    }
                    Some(k) => {
                        nodes[k].position = Some(p);
                        nodes[k].name = name;
                        declared[k] = true;
                    }
                    None => {
                        nodes.push(FeNode {
                            id,
                            name,
                            position: Some(p),
                        });
                        declared.push(true);
                    }
                }
            }
            "modal" => {
                if t.len() != 1 {
                    return Err(perr(path, ln, "expected 'modal' alone"));
                }
                rows.push(None);
            }
            _ => {
                if t.len() != 2 {
                    return Err(perr(path, ln, "expected '<node id> <dof 0..5>'"));
                }
                let id = id_of(t[0])?;
                let dof = t[1]
                    .parse::<u8>()
                    .ok()
                    .filter(|&d| d <= 5)
                    .ok_or_else(|| perr(path, ln, format!("dof '{}' is not in 0..5", t[1])))?;
                let k = match find(&nodes, id) {
                    Some(k) => k,
                    None => {
                        nodes.push(FeNode {
                            id,
                            name: None,
                            position: None,
                        });
                        declared.push(false);
                        nodes.len() - 1
                    }
                };
                let d = DofId { node: k, dof };
                if rows.contains(&Some(d)) {
                    return Err(perr(path, ln, format!("node {id} dof {dof} listed twice")));
                }
                rows.push(Some(d));
            }
        }
    }
    if rows.is_empty() {
        // compact form: 6 DOFs per declared node, in node order
        rows = (0..nodes.len())
            .flat_map(|k| (0..6u8).map(move |dof| Some(DofId { node: k, dof })))
            .collect();
    }
    if rows.is_empty() {
        return Err(perr(path, 0, "DOF map declares no DOFs"));
    }
    Ok(DofMap { nodes, rows })
}

/// The DOF map of a system as text (node lines with positions and names, then one line per
/// DOF). Names with white space are rejected.
pub fn format_dof_map(system: &FeSystem) -> FeResult<String> {
    let rows: Vec<Option<DofId>> = system.dofs().iter().map(|&d| Some(d)).collect();
    format_map(system.nodes(), &rows)
}

pub(crate) fn format_map(nodes: &[FeNode], rows: &[Option<DofId>]) -> FeResult<String> {
    let mut t = String::from(
        "% driveline DOF map: 'node <id> <x> <y> <z> [name]', then one '<id> <dof>' (or 'modal') per matrix row\n",
    );
    for n in nodes {
        if let Some(name) = &n.name
            && (name.chars().any(char::is_whitespace) || name.contains(['%', '#']))
        {
            return Err(FeError::InvalidInput(InputProblem::NodeName {
                name: name.clone(),
            }));
        }
        if let Some(p) = n.position {
            let _ = write!(t, "node {} {:e} {:e} {:e}", n.id, p[0], p[1], p[2]);
            if let Some(name) = &n.name {
                let _ = write!(t, " {name}");
            }
            t.push('\n');
        }
    }
    for r in rows {
        match r {
            Some(d) => {
                let _ = writeln!(t, "{} {}", nodes[d.node].id, d.dof);
            }
            None => t.push_str("modal\n"),
        }
    }
    Ok(t)
}
