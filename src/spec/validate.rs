//! Checks of a spec that the engine cannot make: names and references (here), the numeric
//! attributes of every element kind against their rules and the rules across attributes
//! (`validate_elements`; flexible bodies: `validate_flexible`), analysis settings and
//! outputs (here; unit warnings: `warnings`). A rule is the element's own where the element
//! has the number as a parameter ([`super::attributes`]), checked by the same function.
//! Mass, inertia and the bushing matrices the engine validates itself when the model
//! compiles (its errors name the item too).

use super::attributes::{ANALYSIS_ATTRIBUTES, ANALYSIS_OPTIONAL, check_all};
use super::*;
use crate::math::table::Table;
use nalgebra::Vector3;
use std::collections::HashMap;

pub(super) type R = Result<(), SpecError>;

pub(super) fn invalid(kind: &'static str, item: &str, reason: String) -> SpecError {
    SpecError::Invalid {
        kind,
        item: item.into(),
        reason,
    }
}

pub(super) fn nonzero_axis(kind: &'static str, item: &str, what: &str, a: &[f64; 3]) -> R {
    let v = Vector3::from(*a);
    if v.iter().all(|x| x.is_finite()) && v.norm() > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            kind,
            item,
            format!("{what} must be a non-zero vector, got {a:?}"),
        ))
    }
}

/// A piecewise-linear table, or an error naming the item and which table.
pub(super) fn table(
    kind: &'static str,
    item: &str,
    what: &str,
    x: &[f64],
    y: &[f64],
) -> Result<Table, SpecError> {
    Table::new(x.to_vec(), y.to_vec()).map_err(|e| invalid(kind, item, format!("{what}: {e}")))
}

pub(super) struct Names<'a> {
    pub kinds: HashMap<&'a str, &'static str>,
    pub bodies: HashMap<&'a str, &'a BodySpec>,
}

impl<'a> Names<'a> {
    fn add(&mut self, kind: &'static str, name: &'a str) -> R {
        if name.trim().is_empty() {
            return Err(invalid(kind, name, "the name is empty".into()));
        }
        if name == GROUND {
            return Err(SpecError::DuplicateName {
                kind,
                name: name.into(),
                first: "reserved name (the fixed frame)",
            });
        }
        if name.contains('@') {
            return Err(invalid(
                kind,
                name,
                "names may not contain '@' (reserved for generated markers)".into(),
            ));
        }
        if let Some(first) = self.kinds.insert(name, kind) {
            return Err(SpecError::DuplicateName {
                kind,
                name: name.into(),
                first,
            });
        }
        Ok(())
    }

    /// `name` must be a body, or ground when `ground_ok`.
    pub fn body(&self, kind: &'static str, item: &str, name: &str, ground_ok: bool) -> R {
        if (ground_ok && name == GROUND) || self.bodies.contains_key(name) {
            Ok(())
        } else if name == GROUND {
            Err(invalid(
                kind,
                item,
                "this end cannot be ground (it must be a body)".into(),
            ))
        } else {
            Err(SpecError::UnknownReference {
                kind,
                item: item.into(),
                what: "body",
                name: name.into(),
            })
        }
    }

    pub(super) fn pair(&self, kind: &'static str, item: &str, parent: &str, child: &str) -> R {
        self.body(kind, item, parent, true)?;
        self.body(kind, item, child, true)?;
        if parent == child {
            return Err(invalid(
                kind,
                item,
                format!("parent and child are the same body '{parent}'"),
            ));
        }
        Ok(())
    }

    /// A marker name: a user marker, a body (its centre of mass) or ground.
    pub(super) fn marker(&self, kind: &'static str, item: &str, name: &str) -> R {
        match self.kinds.get(name) {
            Some(&"marker") | Some(&"body") => Ok(()),
            _ if name == GROUND => Ok(()),
            _ => Err(SpecError::UnknownReference {
                kind,
                item: item.into(),
                what: "marker",
                name: name.into(),
            }),
        }
    }
}

impl ModelSpec {
    /// Check names, references and the values the engine does not check (see the module
    /// documentation of [`super`]).
    pub fn validate(&self) -> Result<(), SpecError> {
        let mut n = Names {
            kinds: HashMap::new(),
            bodies: HashMap::new(),
        };
        for b in &self.bodies {
            n.add("body", &b.name)?;
            n.bodies.insert(&b.name, b);
        }
        for m in &self.markers {
            n.add("marker", &m.name)?;
        }
        self.register_elements(&mut n)?;
        self.check_bodies()?;
        for m in &self.markers {
            n.body("marker", &m.name, &m.body, true)?;
        }
        for j in &self.joints {
            n.pair("joint", &j.name, &j.parent, &j.child)?;
            n.body("joint", &j.name, &j.child, false)?;
            if j.kind == JointKind::Revolute {
                nonzero_axis("joint", &j.name, "axis", &j.axis)?;
            }
        }
        for kind in ElementKind::ALL {
            self.check_kind(&n, kind)?;
        }
        self.check_analysis()?;
        self.check_outputs(&n)
    }

    fn check_outputs(&self, n: &Names<'_>) -> R {
        for (i, o) in self.outputs.iter().enumerate() {
            let item = format!("output {}", i + 1);
            match o {
                OutputSpec::Speed { body, axis } => {
                    n.body("output", &item, body, false)?;
                    nonzero_axis("output", &item, "axis", axis)?;
                }
                OutputSpec::Position { body, .. } => n.body("output", &item, body, false)?,
                OutputSpec::SpinAngle { a, b } => {
                    n.marker("output", &item, a)?;
                    n.marker("output", &item, b)?;
                }
                OutputSpec::Element { element, .. } => match n.kinds.get(element.as_str()) {
                    Some(k) if *k != "marker" => {}
                    _ => {
                        return Err(SpecError::UnknownReference {
                            kind: "output",
                            item,
                            what: "element",
                            name: element.clone(),
                        });
                    }
                },
            }
        }
        Ok(())
    }

    fn register_elements<'a>(&'a self, n: &mut Names<'a>) -> R {
        // couplings and ball bearings first, then the joints and the other kinds (the order
        // decides which of two items sharing a name is reported as the first)
        let first = [ElementKind::Coupling, ElementKind::BallBearing];
        for kind in first {
            for name in self.names_of(kind) {
                n.add(kind.tag(), name)?;
            }
        }
        for j in &self.joints {
            n.add("joint", &j.name)?;
        }
        for kind in ElementKind::ALL.into_iter().filter(|k| !first.contains(k)) {
            for name in self.names_of(kind) {
                n.add(kind.tag(), name)?;
            }
        }
        for f in &self.flexible_bodies {
            for i in &f.interfaces {
                n.add("interface", &i.name)?;
            }
            for s in &f.supports {
                n.add("support", &s.name)?;
            }
            if let FlexModelSpec::BeamLine { point_masses, .. } = &f.model {
                for p in point_masses {
                    n.add("point_mass", &p.name)?;
                }
            }
        }
        Ok(())
    }

    fn check_bodies(&self) -> R {
        for b in &self.bodies {
            if let MassSpec::Geometry { .. } = b.mass {
                super::attributes::check_item(b)?;
                if b.collisions.is_empty() {
                    return Err(invalid(
                        "body",
                        &b.name,
                        "mass from geometry needs at least one collision shape".into(),
                    ));
                }
            }
        }
        Ok(())
    }

    fn check_analysis(&self) -> R {
        let a = &self.analysis;
        let table: Vec<_> = ANALYSIS_ATTRIBUTES.iter().collect();
        check_all("analysis", "analysis", &table, a)?;
        for o in &ANALYSIS_OPTIONAL {
            if let Some(v) = (o.get)(a) {
                o.info.check(v).map_err(|error| SpecError::Element {
                    kind: "analysis",
                    item: "analysis".into(),
                    error,
                })?;
            }
        }
        Ok(())
    }
}

pub(super) fn bore(kind: &'static str, item: &str, inner: f64, outer: f64) -> R {
    if inner.is_finite() && inner >= 0.0 && inner < outer {
        Ok(())
    } else {
        Err(invalid(
            kind,
            item,
            format!("inner_diameter must be in [0, outer_diameter = {outer}), got {inner}"),
        ))
    }
}
