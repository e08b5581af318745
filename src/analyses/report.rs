//! The steady-state report: what a run or a direct solve tells an engineer about a train,
//! by the scenario's names, in SI units. Serialises to the stable JSON keys of the
//! command-line contract (`steady_state.speeds_rad_s`, `bearings[]`, `meshes[]`,
//! `couplings[]`, `case`, `isolators[]`).
//!
//! Each section takes its elements by [`Role`] (see [`crate::analyses::roles`]):
//! - `bearings`: every Bearing-role element (gearbox bearings, shaft-line supports), its
//!   force outputs;
//! - `isolators`: every Mount-role element, its force outputs;
//! - `meshes`: every Mesh-role element;
//! - `couplings`: every Coupling-role element that measures a misalignment (reports its
//!   deflection);
//! - `case`: the motion of the case ([`roles::case_body`]: the body on the mounts, or the
//!   housing of the bearings of a hard-mounted train).

use crate::analyses::roles;
use crate::error::SolveError;
use crate::model::nodes::NodeInit;
use crate::model::{BodyInfo, ElementId, Model, Params, Role, State};
use crate::solvers::steady::{SteadyOptions, SteadyReport};
use crate::spec::{CouplingJointSpec, MisalignmentLimits, ModelSpec};
use serde::Serialize;
use std::collections::BTreeMap;

/// A bearing or support load: the force on the shaft, global axes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BearingLoad {
    /// Element name.
    pub name: String,
    /// Force on the shaft (N), global x y z.
    pub force_n: [f64; 3],
    /// Its magnitude (N).
    pub magnitude_n: f64,
}

/// A gear mesh at the state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeshReport {
    /// Element name.
    pub name: String,
    /// The paper's E_theta: spin angles only, relative to the carrier (rad, pinion).
    pub transmission_error_rad: f64,
    /// Mesh deflection referred to the pinion (rad): what loads the teeth (= M/K at rest).
    pub mesh_deflection_rad: f64,
    /// Mesh moment on the pinion (N m).
    pub moment_nm: f64,
    /// Force along the line of action (N).
    pub force_n: f64,
}

/// Coupling-joint misalignment (deflection of the coupling bushing, global axes).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Misalignment {
    /// Axial (m).
    pub dx_m: f64,
    /// Lateral y (m).
    pub dy_m: f64,
    /// Lateral z (m).
    pub dz_m: f64,
    /// Angular about y (rad).
    pub theta_y_rad: f64,
    /// Angular about z (rad).
    pub theta_z_rad: f64,
}

impl Misalignment {
    /// Names and units of the components, in the order of [`Misalignment::values`].
    pub const COMPONENTS: [(&'static str, &'static str); 5] = [
        ("dx", "m"),
        ("dy", "m"),
        ("dz", "m"),
        ("theta_y", "rad"),
        ("theta_z", "rad"),
    ];

    /// The components `[dx, dy, dz, theta_y, theta_z]`.
    pub fn values(&self) -> [f64; 5] {
        [
            self.dx_m,
            self.dy_m,
            self.dz_m,
            self.theta_y_rad,
            self.theta_z_rad,
        ]
    }
}

/// The allowed range `(min, max)` of each misalignment component, in the order of
/// [`Misalignment::values`] (the reduction-gear paper, Table 2: the axial one is one-sided, the others
/// symmetric).
pub fn allowed_ranges(l: &MisalignmentLimits) -> [(f64, f64); 5] {
    [
        (l.dx_min, l.dx_max),
        (-l.dy, l.dy),
        (-l.dz, l.dz),
        (-l.theta_y, l.theta_y),
        (-l.theta_z, l.theta_z),
    ]
}

/// Whether `x` is within `range` (a NaN is not).
pub fn in_range(x: f64, range: (f64, f64)) -> bool {
    x >= range.0 && x <= range.1
}

/// A coupling joint and its limits (paper Table 2).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CouplingReport {
    /// Element name.
    pub name: String,
    /// Misalignment.
    pub misalignment: Misalignment,
    /// Whether every component is within its allowed range (`None` without limits).
    pub within_limits: Option<bool>,
}

/// Rigid-body motion of the case from its installed pose.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseMotion {
    /// Displacement of the centre of mass (m), global.
    pub displacement_m: [f64; 3],
    /// Rotation vector (rad), global.
    pub rotation_rad: [f64; 3],
}

/// The steady-state report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SteadyStateReport {
    /// Spin speed of every rigid body about its own x axis (rad/s).
    pub speeds_rad_s: BTreeMap<String, f64>,
    /// Bearings (gearbox bearings, shaft-line supports) and their loads.
    pub bearings: Vec<BearingLoad>,
    /// Gear meshes.
    pub meshes: Vec<MeshReport>,
    /// Coupling joints.
    pub couplings: Vec<CouplingReport>,
    /// The case ([`roles::case_body`]), if the model has one.
    pub case: Option<CaseMotion>,
    /// Isolators and their loads.
    pub isolators: Vec<BearingLoad>,
}

fn output(model: &Model, params: &Params, id: ElementId, state: &State) -> BTreeMap<String, f64> {
    model
        .element_outputs(params, id, state)
        .into_iter()
        .map(|o| (o.name, o.value))
        .collect()
}

fn get(o: &BTreeMap<String, f64>, k: &str) -> f64 {
    o.get(k).copied().unwrap_or(0.0)
}

fn within(limits: &CouplingJointSpec, m: &Misalignment) -> Option<bool> {
    limits.limits.as_ref().map(|l| {
        m.values()
            .iter()
            .zip(allowed_ranges(l))
            .all(|(x, r)| in_range(*x, r))
    })
}

/// The motion of `body` from its installed pose at `state`.
fn motion_of(model: &Model, state: &State, body: &BodyInfo) -> Option<CaseMotion> {
    let node = &model.nodes()[body.node.index()];
    let NodeInit::Rigid {
        position,
        orientation,
        ..
    } = &node.init
    else {
        return None;
    };
    let p = &state.rigid[node.config_offset];
    let d = p.position - position;
    let rot = (p.orientation * orientation.inverse()).scaled_axis();
    Some(CaseMotion {
        displacement_m: [d.x, d.y, d.z],
        rotation_rad: [rot.x, rot.y, rot.z],
    })
}

impl SteadyStateReport {
    /// The report of `model` at `state`; `spec` supplies coupling limits (optional).
    pub fn measure(
        model: &Model,
        params: &Params,
        state: &State,
        spec: Option<&ModelSpec>,
    ) -> Self {
        let mut r = SteadyStateReport {
            speeds_rad_s: BTreeMap::new(),
            bearings: Vec::new(),
            meshes: Vec::new(),
            couplings: Vec::new(),
            case: None,
            isolators: Vec::new(),
        };
        for b in model.bodies() {
            let node = &model.nodes()[b.node.index()];
            let p = &state.rigid[node.config_offset];
            let w = state.node_velocity(model, b.node);
            let axis = p.orientation * nalgebra::Vector3::x();
            r.speeds_rad_s.insert(
                b.name.clone(),
                axis.dot(&nalgebra::Vector3::new(w[3], w[4], w[5])),
            );
        }
        r.case = roles::case_body(model).and_then(|b| motion_of(model, state, b));
        for (i, e) in model.elements().iter().enumerate() {
            let id = ElementId(i);
            let load = |o: &BTreeMap<String, f64>| {
                let f = [
                    get(o, "force_x_n"),
                    get(o, "force_y_n"),
                    get(o, "force_z_n"),
                ];
                BearingLoad {
                    name: e.name().to_string(),
                    force_n: f,
                    magnitude_n: (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt(),
                }
            };
            match e.role() {
                Role::Bearing => r.bearings.push(load(&output(model, params, id, state))),
                Role::Mount => r.isolators.push(load(&output(model, params, id, state))),
                Role::Mesh => {
                    let o = output(model, params, id, state);
                    r.meshes.push(MeshReport {
                        name: e.name().to_string(),
                        transmission_error_rad: get(&o, "transmission_error_rad"),
                        mesh_deflection_rad: get(&o, "mesh_deflection_rad"),
                        moment_nm: get(&o, "moment_nm"),
                        force_n: get(&o, "mesh_force_n"),
                    });
                }
                Role::Coupling => {
                    let o = output(model, params, id, state);
                    // a coupling that does not measure its misalignment has no row here
                    if !o.contains_key("deflection_dx_m") {
                        continue;
                    }
                    let m = Misalignment {
                        dx_m: get(&o, "deflection_dx_m"),
                        dy_m: get(&o, "deflection_dy_m"),
                        dz_m: get(&o, "deflection_dz_m"),
                        theta_y_rad: get(&o, "deflection_theta_y_rad"),
                        theta_z_rad: get(&o, "deflection_theta_z_rad"),
                    };
                    let within_limits = spec
                        .and_then(|s| s.coupling_joints.iter().find(|c| c.name == e.name()))
                        .and_then(|c| within(c, &m));
                    r.couplings.push(CouplingReport {
                        name: e.name().to_string(),
                        misalignment: m,
                        within_limits,
                    });
                }
                _ => {}
            }
        }
        r
    }

    /// Mean of several reports of the same model (averaging a settled run); limits are
    /// re-checked on the mean misalignment.
    pub fn mean(reports: &[SteadyStateReport], spec: Option<&ModelSpec>) -> Option<Self> {
        let first = reports.first()?;
        let n = reports.len() as f64;
        let mut m = first.clone();
        let avg = |f: &dyn Fn(&SteadyStateReport) -> f64| reports.iter().map(f).sum::<f64>() / n;
        for (k, v) in m.speeds_rad_s.iter_mut() {
            *v = avg(&|r| r.speeds_rad_s[k]);
        }
        let mean_loads = |sel: &dyn Fn(&SteadyStateReport) -> &Vec<BearingLoad>,
                          out: &mut Vec<BearingLoad>| {
            for (i, b) in out.iter_mut().enumerate() {
                for c in 0..3 {
                    b.force_n[c] = avg(&|r| sel(r)[i].force_n[c]);
                }
                b.magnitude_n = avg(&|r| sel(r)[i].magnitude_n);
            }
        };
        mean_loads(&|r| &r.bearings, &mut m.bearings);
        mean_loads(&|r| &r.isolators, &mut m.isolators);
        for (i, x) in m.meshes.iter_mut().enumerate() {
            x.transmission_error_rad = avg(&|r| r.meshes[i].transmission_error_rad);
            x.mesh_deflection_rad = avg(&|r| r.meshes[i].mesh_deflection_rad);
            x.moment_nm = avg(&|r| r.meshes[i].moment_nm);
            x.force_n = avg(&|r| r.meshes[i].force_n);
        }
        for (i, c) in m.couplings.iter_mut().enumerate() {
            let mm = &mut c.misalignment;
            mm.dx_m = avg(&|r| r.couplings[i].misalignment.dx_m);
            mm.dy_m = avg(&|r| r.couplings[i].misalignment.dy_m);
            mm.dz_m = avg(&|r| r.couplings[i].misalignment.dz_m);
            mm.theta_y_rad = avg(&|r| r.couplings[i].misalignment.theta_y_rad);
            mm.theta_z_rad = avg(&|r| r.couplings[i].misalignment.theta_z_rad);
            c.within_limits = spec
                .and_then(|s| s.coupling_joints.iter().find(|j| j.name == c.name))
                .and_then(|j| within(j, &c.misalignment));
        }
        if let Some(cm) = m.case.as_mut() {
            for k in 0..3 {
                cm.displacement_m[k] =
                    avg(&|r| r.case.as_ref().map(|c| c.displacement_m[k]).unwrap_or(0.0));
                cm.rotation_rad[k] =
                    avg(&|r| r.case.as_ref().map(|c| c.rotation_rad[k]).unwrap_or(0.0));
            }
        }
        Some(m)
    }

    /// Load of bearing (or support) `name`.
    pub fn bearing(&self, name: &str) -> Option<&BearingLoad> {
        self.bearings.iter().find(|b| b.name == name)
    }

    /// Mesh `name`.
    pub fn mesh(&self, name: &str) -> Option<&MeshReport> {
        self.meshes.iter().find(|m| m.name == name)
    }

    /// Coupling `name`.
    pub fn coupling(&self, name: &str) -> Option<&CouplingReport> {
        self.couplings.iter().find(|c| c.name == name)
    }
}

/// The body speed that changes most across a settled run's averaging window, relative to
/// its mean: `|mean of second half - mean of first half| / |mean|`. A settled run has
/// round-off here; a run still winding up shows it, so an average is never passed off as
/// steady.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpeedDrift {
    /// The body.
    pub body: String,
    /// Its relative drift.
    pub relative: f64,
}

impl SpeedDrift {
    /// The largest drift over `samples` (reports in time order; `None` for fewer than 4).
    /// Only spinning bodies count: a body whose mean speed is below 1e-3 of the fastest
    /// body's (a case rocking on its mounts, a body at rest) has no meaningful relative
    /// drift.
    pub fn largest(samples: &[SteadyStateReport]) -> Option<Self> {
        if samples.len() < 4 {
            return None;
        }
        let half = samples.len() / 2;
        let mean = |s: &[SteadyStateReport], k: &str| {
            s.iter().map(|r| r.speeds_rad_s[k]).sum::<f64>() / s.len() as f64
        };
        let halves: Vec<(&String, f64, f64)> = samples[0]
            .speeds_rad_s
            .keys()
            .map(|k| (k, mean(&samples[..half], k), mean(&samples[half..], k)))
            .collect();
        let fastest = halves
            .iter()
            .map(|(_, a, b)| (0.5 * (a + b)).abs())
            .fold(0.0, f64::max);
        let mut worst: Option<SpeedDrift> = None;
        for (k, a, b) in halves {
            let m = 0.5 * (a + b);
            if !(m.abs() > 1e-3 * fastest) || m.abs() < 1e-9 {
                continue;
            }
            let d = (b - a).abs() / m.abs();
            if worst.as_ref().is_none_or(|w| d > w.relative) {
                worst = Some(SpeedDrift {
                    body: k.clone(),
                    relative: d,
                });
            }
        }
        worst
    }
}

/// The direct steady state of a scenario and its report.
#[derive(Clone, Debug)]
pub struct DirectSteadyState {
    /// The report.
    pub report: SteadyStateReport,
    /// The solver's convergence report.
    pub solver: SteadyReport,
    /// The steady state.
    pub state: State,
    /// Wall time (s).
    pub wall_s: f64,
}

/// Solve the direct steady state of `model` (compiled from `spec`), with the scenario's
/// `steady_tolerance` as both convergence tests of the Newton iteration (the
/// configuration correction, m or rad, and the relative speed correction), and report it.
pub fn direct_steady_state(
    spec: &ModelSpec,
    model: &Model,
) -> Result<DirectSteadyState, SolveError> {
    let t0 = std::time::Instant::now();
    let params = model.params();
    let mut state = State::initial(model);
    let mut opts = SteadyOptions::default();
    if let Some(tol) = spec.analysis.steady_tolerance {
        opts.abs_tol = tol;
        opts.speed_tol = tol;
    }
    let solver = opts.solve(model, &params, &mut state)?;
    let wall_s = t0.elapsed().as_secs_f64();
    Ok(DirectSteadyState {
        report: SteadyStateReport::measure(model, &params, &state, Some(spec)),
        solver,
        state,
        wall_s,
    })
}

impl SteadyStateReport {
    /// A human-readable table (SI units, the scenario's names).
    pub fn table(&self) -> String {
        let mut s = String::new();
        s += "speeds (rad/s about each body's axis):\n";
        for (k, v) in &self.speeds_rad_s {
            s += &format!("  {k:<20} {v:>16.9}\n");
        }
        s += "gear meshes:            TE (rad)     deflection (rad)   moment (N m)   LoA force (N)\n";
        for m in &self.meshes {
            s += &format!(
                "  {:<16} {:>14.6e} {:>16.6e} {:>15.2} {:>15.2}\n",
                m.name, m.transmission_error_rad, m.mesh_deflection_rad, m.moment_nm, m.force_n
            );
        }
        s += "bearings and supports (force on the shaft, N):   x              y              z          |F|\n";
        for b in &self.bearings {
            s += &format!(
                "  {:<16} {:>14.2} {:>14.2} {:>14.2} {:>14.2}\n",
                b.name, b.force_n[0], b.force_n[1], b.force_n[2], b.magnitude_n
            );
        }
        if !self.couplings.is_empty() {
            s += "coupling joints:  dx (m)       dy (m)       dz (m)     theta_y (rad) theta_z (rad) limits\n";
            for c in &self.couplings {
                let m = &c.misalignment;
                let ok = match c.within_limits {
                    Some(true) => "pass",
                    Some(false) => "FAIL",
                    None => "-",
                };
                s += &format!(
                    "  {:<8} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}  {ok}\n",
                    c.name, m.dx_m, m.dy_m, m.dz_m, m.theta_y_rad, m.theta_z_rad
                );
            }
        }
        if let Some(c) = &self.case {
            s += &format!(
                "case: displacement {:.4e} {:.4e} {:.4e} m, rotation {:.4e} {:.4e} {:.4e} rad\n",
                c.displacement_m[0],
                c.displacement_m[1],
                c.displacement_m[2],
                c.rotation_rad[0],
                c.rotation_rad[1],
                c.rotation_rad[2]
            );
        }
        if !self.isolators.is_empty() {
            s += "isolators (force on the case, N):\n";
            for b in &self.isolators {
                s += &format!(
                    "  {:<16} {:>14.2} {:>14.2} {:>14.2} {:>14.2}\n",
                    b.name, b.force_n[0], b.force_n[1], b.force_n[2], b.magnitude_n
                );
            }
        }
        s
    }
}
