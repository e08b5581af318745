//! Two steady states side by side (`driveline compare`): the quantities of two reports of
//! two scenarios, matched by the scenarios' names, with their differences.
//!
//! Which quantities, in order:
//! 1. the headline: the quantities a scenario declares as its outputs
//!    ([`headline_of`]), where they are report quantities: a body's speed; a mesh's
//!    transmission error or deflection (either brings both: the error the paper plots
//!    and the deflection that loads the teeth) or its moment; a bearing's load magnitude
//!    or one component of its reaction; a coupling's deflection (misalignment);
//! 2. every report section, by role: each bearing's load (bearings in the headline are
//!    not repeated), each mesh's moment, each coupling's misalignment components, the
//!    case's displacement and rotation.
//!
//! A quantity is compared when both reports have it.

use crate::analyses::report::{CouplingReport, Misalignment, SteadyStateReport};
use crate::analyses::report::{allowed_ranges, in_range};
use crate::spec::{ModelSpec, OutputSpec};
use serde::Serialize;

/// A quantity of a [`SteadyStateReport`]: what it is and which element or body it is of.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Quantity {
    /// A body's spin speed (rad/s).
    Speed {
        /// The body.
        body: String,
    },
    /// A mesh's transmission error (rad).
    TransmissionError {
        /// The mesh.
        mesh: String,
    },
    /// A mesh's deflection (rad).
    MeshDeflection {
        /// The mesh.
        mesh: String,
    },
    /// A mesh's moment on the pinion (N m).
    MeshMoment {
        /// The mesh.
        mesh: String,
    },
    /// The magnitude of a bearing's load (N).
    BearingLoad {
        /// The bearing (or shaft-line support).
        bearing: String,
    },
    /// One global component of a bearing's load (N); z is vertical.
    BearingReaction {
        /// The bearing.
        bearing: String,
        /// 0, 1, 2 for x, y, z.
        axis: usize,
    },
    /// One misalignment component of a coupling (m or rad).
    Misalignment {
        /// The coupling.
        coupling: String,
        /// Index into [`Misalignment::COMPONENTS`].
        component: usize,
    },
    /// One global component of the case's displacement (m).
    CaseDisplacement {
        /// 0, 1, 2 for x, y, z.
        axis: usize,
    },
    /// One global component of the case's rotation vector (rad).
    CaseRotation {
        /// 0, 1, 2 for x, y, z.
        axis: usize,
    },
}

const AXES: [&str; 3] = ["x", "y", "z"];

impl Quantity {
    /// The row label, e.g. `2RG speed`, `TB vertical reaction`, `case rotation y`.
    pub fn label(&self) -> String {
        match self {
            Quantity::Speed { body } => format!("{body} speed"),
            Quantity::TransmissionError { mesh } => format!("{mesh} transmission error"),
            Quantity::MeshDeflection { mesh } => format!("{mesh} mesh deflection"),
            Quantity::MeshMoment { mesh } => format!("{mesh} moment"),
            Quantity::BearingLoad { bearing } => format!("{bearing} load"),
            Quantity::BearingReaction { bearing, axis: 2 } => {
                format!("{bearing} vertical reaction")
            }
            Quantity::BearingReaction { bearing, axis } => {
                format!("{bearing} reaction {}", AXES[*axis])
            }
            Quantity::Misalignment {
                coupling,
                component,
            } => format!(
                "{coupling} misalignment {}",
                Misalignment::COMPONENTS[*component].0
            ),
            Quantity::CaseDisplacement { axis } => format!("case displacement {}", AXES[*axis]),
            Quantity::CaseRotation { axis } => format!("case rotation {}", AXES[*axis]),
        }
    }

    /// Its SI unit.
    pub fn unit(&self) -> &'static str {
        match self {
            Quantity::Speed { .. } => "rad/s",
            Quantity::TransmissionError { .. } | Quantity::MeshDeflection { .. } => "rad",
            Quantity::MeshMoment { .. } => "N m",
            Quantity::BearingLoad { .. } | Quantity::BearingReaction { .. } => "N",
            Quantity::Misalignment { component, .. } => Misalignment::COMPONENTS[*component].1,
            Quantity::CaseDisplacement { .. } => "m",
            Quantity::CaseRotation { .. } => "rad",
        }
    }

    /// Its value in report `r` (`None` when `r` has no such element or body).
    pub fn value(&self, r: &SteadyStateReport) -> Option<f64> {
        match self {
            Quantity::Speed { body } => r.speeds_rad_s.get(body).copied(),
            Quantity::TransmissionError { mesh } => r.mesh(mesh).map(|m| m.transmission_error_rad),
            Quantity::MeshDeflection { mesh } => r.mesh(mesh).map(|m| m.mesh_deflection_rad),
            Quantity::MeshMoment { mesh } => r.mesh(mesh).map(|m| m.moment_nm),
            Quantity::BearingLoad { bearing } => r.bearing(bearing).map(|b| b.magnitude_n),
            Quantity::BearingReaction { bearing, axis } => {
                r.bearing(bearing).map(|b| b.force_n[*axis])
            }
            Quantity::Misalignment {
                coupling,
                component,
            } => r
                .coupling(coupling)
                .map(|c| c.misalignment.values()[*component]),
            Quantity::CaseDisplacement { axis } => r.case.as_ref().map(|c| c.displacement_m[*axis]),
            Quantity::CaseRotation { axis } => r.case.as_ref().map(|c| c.rotation_rad[*axis]),
        }
    }

    /// The bearing it is of, if any.
    fn bearing(&self) -> Option<&str> {
        match self {
            Quantity::BearingLoad { bearing } | Quantity::BearingReaction { bearing, .. } => {
                Some(bearing)
            }
            _ => None,
        }
    }
}

/// The report quantities among the outputs `spec` declares, in their order (see the
/// module documentation): the headline of a comparison.
pub fn headline_of(spec: &ModelSpec) -> Vec<Quantity> {
    let mut out: Vec<Quantity> = Vec::new();
    for o in &spec.outputs {
        let found: Vec<Quantity> = match o {
            OutputSpec::Speed { body, .. } => vec![Quantity::Speed { body: body.clone() }],
            OutputSpec::Element { element, quantity } => of_output(element, quantity),
            _ => Vec::new(),
        };
        for q in found {
            if !out.contains(&q) {
                out.push(q);
            }
        }
    }
    out
}

/// The report quantities an element output `quantity` of `element` stands for.
fn of_output(element: &str, quantity: &str) -> Vec<Quantity> {
    let e = element.to_string();
    let reaction = |axis: usize| {
        vec![Quantity::BearingReaction {
            bearing: e.clone(),
            axis,
        }]
    };
    match quantity {
        "transmission_error_rad" | "mesh_deflection_rad" => vec![
            Quantity::TransmissionError { mesh: e.clone() },
            Quantity::MeshDeflection { mesh: e.clone() },
        ],
        "moment_nm" => vec![Quantity::MeshMoment { mesh: e.clone() }],
        "force_magnitude_n" => vec![Quantity::BearingLoad { bearing: e.clone() }],
        "force_x_n" => reaction(0),
        "force_y_n" => reaction(1),
        "force_z_n" => reaction(2),
        _ => Misalignment::COMPONENTS
            .iter()
            .position(|(c, unit)| quantity == format!("deflection_{c}_{unit}"))
            .map(|component| Quantity::Misalignment {
                coupling: e.clone(),
                component,
            })
            .into_iter()
            .collect(),
    }
}

/// One compared quantity.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// What it is.
    pub quantity: String,
    /// Unit.
    pub unit: &'static str,
    /// Value in scenario A.
    pub a: f64,
    /// Value in scenario B.
    pub b: f64,
    /// `b - a`.
    pub difference: f64,
    /// `(b - a) / |a|` in percent (NaN when it means nothing, see [`percent`]).
    pub difference_percent: f64,
}

/// `(b - a) / |a|` in percent, or NaN where it means nothing: when `a` is below a
/// hundredth of `|b|` (e.g. the motion of a case fixed to ground, which is round-off),
/// a percentage only restates the ratio of a small number to a tiny one.
pub fn percent(a: f64, b: f64) -> f64 {
    if a != 0.0 && a.abs() >= 0.01 * b.abs() {
        100.0 * (b - a) / a.abs()
    } else {
        f64::NAN
    }
}

/// The compared rows of two reports.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The rows: the headline's first, then the sections'.
    pub rows: Vec<Row>,
    /// How many of the rows are headline rows.
    pub headline_rows: usize,
}

impl Comparison {
    /// The headline rows (every row when there is no headline).
    pub fn headline(&self) -> &[Row] {
        if self.headline_rows == 0 {
            &self.rows
        } else {
            &self.rows[..self.headline_rows]
        }
    }
}

/// Every quantity of the report sections of `a` (see the module documentation), bearings
/// named in `headline` left out.
fn section_quantities(a: &SteadyStateReport, headline: &[Quantity]) -> Vec<Quantity> {
    let in_headline = |b: &str| headline.iter().any(|q| q.bearing() == Some(b));
    let mut q: Vec<Quantity> = a
        .bearings
        .iter()
        .filter(|x| !in_headline(&x.name))
        .map(|x| Quantity::BearingLoad {
            bearing: x.name.clone(),
        })
        .collect();
    q.extend(a.meshes.iter().map(|x| Quantity::MeshMoment {
        mesh: x.name.clone(),
    }));
    for c in &a.couplings {
        q.extend(
            (0..Misalignment::COMPONENTS.len()).map(|component| Quantity::Misalignment {
                coupling: c.name.clone(),
                component,
            }),
        );
    }
    q.extend((0..3).map(|axis| Quantity::CaseDisplacement { axis }));
    q.extend((0..3).map(|axis| Quantity::CaseRotation { axis }));
    q
}

/// Compare reports `a` and `b`: `headline` first, then every section of `a` (module
/// documentation); each quantity both reports have.
pub fn compare(a: &SteadyStateReport, b: &SteadyStateReport, headline: &[Quantity]) -> Comparison {
    let row = |q: &Quantity| {
        let (x, y) = (q.value(a)?, q.value(b)?);
        Some(Row {
            quantity: q.label(),
            unit: q.unit(),
            a: x,
            b: y,
            difference: y - x,
            difference_percent: percent(x, y),
        })
    };
    let rows: Vec<Row> = headline.iter().filter_map(row).collect();
    let headline_rows = rows.len();
    let mut rows = rows;
    rows.extend(section_quantities(a, headline).iter().filter_map(row));
    Comparison {
        rows,
        headline_rows,
    }
}

/// `(quantity, (t.a - d.a) / |d.a|, (t.b - d.b) / |d.b|)` for each row of `direct` that
/// `transient` has too: how far a time-integrated steady state is from the direct one
/// (NaN where the direct value is 0).
pub fn relative_differences(direct: &[Row], transient: &[Row]) -> Vec<(String, f64, f64)> {
    let rel = |x: f64, y: f64| {
        if x != 0.0 {
            (y - x) / x.abs()
        } else {
            f64::NAN
        }
    };
    direct
        .iter()
        .filter_map(|d| {
            let t = transient.iter().find(|t| t.quantity == d.quantity)?;
            Some((d.quantity.clone(), rel(d.a, t.a), rel(d.b, t.b)))
        })
        .collect()
}

/// One misalignment component of a coupling in both scenarios against its allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitRow {
    /// Component name (`dx`, ..., `theta_z`).
    pub component: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Value in scenario A.
    pub a: f64,
    /// Value in scenario B.
    pub b: f64,
    /// Allowed range (`None` without limits).
    pub range: Option<(f64, f64)>,
}

impl LimitRow {
    /// Whether `x` is within the range (`None` without limits).
    pub fn within(&self, x: f64) -> Option<bool> {
        self.range.map(|r| in_range(x, r))
    }
}

/// A coupling of both scenarios against the limits scenario A gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct CouplingLimits {
    /// The coupling.
    pub name: String,
    /// Its components.
    pub rows: Vec<LimitRow>,
    /// Whether it is within its limits in A and in B (`None` without limits).
    pub within: (Option<bool>, Option<bool>),
}

/// Every coupling in both reports against the limits of `spec_a` (the reduction-gear paper, Table 2).
pub fn coupling_limits(
    spec_a: &ModelSpec,
    a: &SteadyStateReport,
    b: &SteadyStateReport,
) -> Vec<CouplingLimits> {
    a.couplings
        .iter()
        .filter_map(|ca: &CouplingReport| {
            let cb = b.coupling(&ca.name)?;
            let limits = spec_a
                .coupling_joints
                .iter()
                .find(|c| c.name == ca.name)
                .and_then(|c| c.limits);
            let ranges = limits.as_ref().map(allowed_ranges);
            let (p, q) = (ca.misalignment.values(), cb.misalignment.values());
            let rows = Misalignment::COMPONENTS
                .iter()
                .enumerate()
                .map(|(i, (component, unit))| LimitRow {
                    component,
                    unit,
                    a: p[i],
                    b: q[i],
                    range: ranges.map(|r| r[i]),
                })
                .collect();
            Some(CouplingLimits {
                name: ca.name.clone(),
                rows,
                within: (ca.within_limits, cb.within_limits),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn element(element: &str, quantity: &str) -> OutputSpec {
        OutputSpec::Element {
            element: element.into(),
            quantity: quantity.into(),
        }
    }

    #[test]
    fn declared_outputs_become_the_headline_in_order() {
        let mut s = ModelSpec::new("t");
        s.outputs = vec![
            OutputSpec::Speed {
                body: "out".into(),
                axis: [1.0, 0.0, 0.0],
            },
            element("m", "transmission_error_rad"),
            // the mesh's pair is already there
            element("m", "mesh_deflection_rad"),
            element("b", "force_z_n"),
            element("b", "force_magnitude_n"),
            element("c", "deflection_theta_y_rad"),
            // not a report quantity
            element("b", "power_w"),
        ];
        let labels: Vec<String> = headline_of(&s).iter().map(Quantity::label).collect();
        assert_eq!(
            labels,
            [
                "out speed",
                "m transmission error",
                "m mesh deflection",
                "b vertical reaction",
                "b load",
                "c misalignment theta_y"
            ]
        );
    }
}
