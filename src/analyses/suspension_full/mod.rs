//! The suspended gearbox in the full model (issue 6, part 5c; the reduction-gear paper, section 6): the
//! paper's eight-isolator layout read from and written into a scenario, the mass
//! properties of the suspended assembly, and the six suspension modes of the full model
//! (flexible shaft line, gears, couplings, isolators) side by side with the closed form
//! (the reduction-gear paper, eq. 1, uncoupled) and the coupled 6x6 rigid-body model.
//!
//! # What is compared
//! - **closed form**: [`SuspensionDesign::uncoupled_frequencies`] with the mass and the
//!   diagonal inertia of the suspended assembly about its centre of mass and the design's
//!   positions as the paper uses them (relative to the gearbox CM);
//! - **coupled 6x6**: [`crate::analyses::suspension::undamped_modes`] of the same assembly
//!   on the eight isolators at their true positions relative to the assembly's CM (the
//!   off-diagonal couplings eq. 1 leaves out are included);
//! - **full model**: the undamped modes of the whole train linearised about its direct
//!   steady state ([`crate::solvers::linearize`], [`crate::solvers::modal`]); a mode is a
//!   suspension mode when the isolators hold most of its strain energy. Each is paired with
//!   the 6x6 mode of largest MAC of the case's rigid motion (mass-weighted with the 6x6
//!   mass matrix).
//!
//! The suspended body is the one the model's mounts carry
//! ([`crate::analyses::roles::suspended_body`]) unless the caller names it. The suspended
//! assembly is that body (the case) plus every body held by a bearing on it (the rotors
//! of the gearbox): at suspension frequencies (5-100 Hz) the 1e9 N/m gearbox bearings are
//! rigid, so the rotors move with the case laterally; about their spin axes the rotors are
//! only held by the meshes and the line, so their polar inertia is counted once with the
//! case (the rigid-lock assumption) — one of the things the full model does better.
//!
//! ```no_run
//! use driveline::analyses::suspension_full::{SuspensionStudy, suspension_comparison};
//! use driveline::reference::ReferenceGearbox;
//! let spec = ReferenceGearbox::resilient().spec();
//! let c = suspension_comparison(&spec, &SuspensionStudy::default()).unwrap();
//! for (i, m) in c.full.iter().enumerate() {
//!     println!("{}: closed {:.2} Hz, 6x6 {:.2} Hz, full {:.2} Hz ({:.0} % in the isolators)",
//!         m.direction, c.closed_form_hz[i], c.coupled[m.coupled_index].frequency_hz,
//!         m.frequency_hz, 100.0 * m.isolator_energy);
//! }
//! ```

mod layout;
mod modes;

pub use layout::{MountLayout, read_layout, with_design};

use crate::analyses::roles;
use crate::analyses::suspension;
use crate::analyses::suspension::{Isolator, RigidBodyInertia, SuspensionError};
use crate::model::{Model, Params, State};
use crate::solvers::linearize::LinearError;
use crate::solvers::steady::SteadyOptions;
use crate::spec::ModelSpec;
use modes::full_modes;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use serde::Serialize;

// the names of the documentation's links
#[cfg(doc)]
use crate::analyses::suspension::SuspensionDesign;

/// Direction labels of the closed-form frequencies, in [`SuspensionDesign::uncoupled_frequencies`]
/// order.
pub const DIRECTIONS: [&str; 6] = ["X", "Y", "Z", "RX", "RY", "RZ"];

/// Errors of the full-model suspension analyses; each names the item at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SuspensionFullError {
    /// The scenario has no body of that name.
    #[error("no body '{0}' in the scenario (the suspended case)")]
    NoBody(String),
    /// No body was named and the mounts do not carry exactly one.
    #[error(
        "model '{scenario}': no suspended body (the mounts carry {}); name it",
        if .found.is_empty() { "none".to_string() } else { .found.join(", ") }
    )]
    NoSuspendedBody {
        /// Scenario name.
        scenario: String,
        /// The bodies the mounts carry.
        found: Vec<String>,
    },
    /// The mounts of the case do not follow the reduction-gear paper's eight-isolator layout.
    #[error(
        "mount '{mount}' on '{body}': {why} (the reduction-gear paper, section 6 layout: six vertical isolators at (+/-x_A | 0, +/-y_A, z_A), two axial at (x_B, +/-y_B, z_B), one K_a and K_r)"
    )]
    Layout {
        /// The body.
        body: String,
        /// The mount (or `"*"` for the set).
        mount: String,
        /// What is wrong.
        why: String,
    },
    /// Building or compiling the model failed.
    #[error("model '{scenario}': {why}")]
    Model {
        /// Scenario name.
        scenario: String,
        /// The build or compile error.
        why: String,
    },
    /// The direct steady state failed.
    #[error("model '{scenario}': steady state failed: {why}")]
    Steady {
        /// Scenario name.
        scenario: String,
        /// The solver error.
        why: String,
    },
    /// Linearisation or modes failed.
    #[error("model '{scenario}': {source}")]
    Linear {
        /// Scenario name.
        scenario: String,
        /// The error.
        source: LinearError,
    },
    /// The 6x6 analyses failed.
    #[error(transparent)]
    Suspension(#[from] SuspensionError),
    /// Fewer than six full-model modes could be paired with the six 6x6 modes.
    #[error(
        "model '{scenario}': only {found} of the six 6x6 suspension modes have a full-model mode with case-motion MAC >= {min_mac}"
    )]
    TooFewModes {
        /// Scenario name.
        scenario: String,
        /// How many were paired.
        found: usize,
        /// The MAC required.
        min_mac: f64,
    },
}

/// Mass properties of the suspended assembly (global axes).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AssemblyInertia {
    /// Bodies included (the case first).
    pub bodies: Vec<String>,
    /// Total mass (kg).
    pub mass: f64,
    /// Centre of mass (m), global.
    pub centre_of_mass: [f64; 3],
    /// Inertia about the CM, global axes (kg m^2), row-major.
    pub inertia: [[f64; 3]; 3],
}

impl AssemblyInertia {
    /// As a [`RigidBodyInertia`].
    pub fn rigid_body(&self) -> Result<RigidBodyInertia, SuspensionError> {
        RigidBodyInertia::new(self.mass, Matrix3::from_fn(|i, j| self.inertia[i][j]))
    }
    /// `[Jxx, Jyy, Jzz]`.
    pub fn diagonal(&self) -> [f64; 3] {
        [self.inertia[0][0], self.inertia[1][1], self.inertia[2][2]]
    }
}

/// The case and every body a bearing joins to it, with their mass properties combined
/// about the common CM (parallel axes), from the compiled model at `state`.
pub fn assembly_inertia(
    spec: &ModelSpec,
    model: &Model,
    state: &State,
    body: &str,
) -> Result<AssemblyInertia, SuspensionFullError> {
    let mut names = vec![body.to_string()];
    for b in &spec.bearings {
        let other = if b.parent == body {
            &b.child
        } else if b.child == body {
            &b.parent
        } else {
            continue;
        };
        if !names.contains(other) && model.bodies().iter().any(|x| &x.name == other) {
            names.push(other.clone());
        }
    }
    let mut parts = Vec::new();
    for n in &names {
        let info = model
            .bodies()
            .iter()
            .find(|b| &b.name == n)
            .ok_or_else(|| SuspensionFullError::NoBody(n.clone()))?;
        let node = &model.nodes()[info.node.index()];
        let pose = &state.rigid[node.config_offset];
        let r = pose.orientation.to_rotation_matrix();
        let j = r.matrix() * info.inertia * r.matrix().transpose();
        parts.push((info.mass, pose.position, j));
    }
    let mass: f64 = parts.iter().map(|p| p.0).sum();
    let cm = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / mass;
    let mut j = Matrix3::zeros();
    for (m, p, jb) in &parts {
        let d = p - cm;
        j += jb + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * *m;
    }
    Ok(AssemblyInertia {
        bodies: names,
        mass,
        centre_of_mass: cm.into(),
        inertia: std::array::from_fn(|i| std::array::from_fn(|k| j[(i, k)])),
    })
}

/// Options of [`suspension_comparison`].
#[derive(Clone, Debug, PartialEq)]
pub struct SuspensionStudy {
    /// The suspended body (`None`: the one the model's mounts carry).
    pub body: Option<String>,
    /// Smallest MAC of a full-model mode's case motion with the 6x6 mode it is paired with.
    pub min_mac: f64,
    /// Compute the full-model modes (the expensive part); `false` gives closed form and 6x6
    /// only.
    pub full_model: bool,
}

impl Default for SuspensionStudy {
    fn default() -> Self {
        Self {
            body: None,
            // one half: the case moves mostly as in that 6x6 mode (MAC is a squared cosine)
            min_mac: 0.5,
            full_model: true,
        }
    }
}

/// One coupled 6x6 mode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CoupledMode {
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Dominant direction of its kinetic energy (`X` ... `RZ`).
    pub direction: &'static str,
    /// Kinetic-energy shares by direction, `[X, Y, Z, RX, RY, RZ]`.
    pub shares: [f64; 6],
    /// Mass-normalised shape about the assembly CM, `[ux, uy, uz, rx, ry, rz]`.
    pub shape: [f64; 6],
}

/// One suspension mode of the full model.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FullSuspensionMode {
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Share of the mode's strain energy in the isolators.
    pub isolator_energy: f64,
    /// Share of the kinetic energy in the suspended assembly's bodies.
    pub assembly_kinetic_energy: f64,
    /// The paired 6x6 mode (index into [`SuspensionComparison::coupled`]).
    pub coupled_index: usize,
    /// MAC of the case's rigid motion with that 6x6 mode.
    pub mac: f64,
    /// Kinetic energy the assembly would have moving rigidly with the case, as a share of
    /// the mode's kinetic energy (`x^T M6 x` for the unit-modal-mass shape).
    pub rigid_share: f64,
    /// Its dominant direction (that of the paired 6x6 mode).
    pub direction: &'static str,
    /// Index of the mode among all full-model modes (ascending frequency).
    pub mode_index: usize,
}

/// The three models of the suspension side by side.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SuspensionComparison {
    /// Scenario name.
    pub scenario: String,
    /// The design the scenario's mounts describe.
    pub layout: MountLayout,
    /// The suspended assembly.
    pub assembly: AssemblyInertia,
    /// The reduction-gear paper eq. 1 with the assembly's mass and diagonal inertia, `[X, Y, Z, RX, RY, RZ]` (Hz).
    pub closed_form_hz: [f64; 6],
    /// The coupled 6x6 modes, ascending.
    pub coupled: Vec<CoupledMode>,
    /// The six suspension modes of the full model, ascending (empty without `full_model`).
    pub full: Vec<FullSuspensionMode>,
}

impl SuspensionComparison {
    /// Highest closed-form frequency (Hz): the paper's objective.
    pub fn closed_form_max(&self) -> f64 {
        self.closed_form_hz.iter().copied().fold(0.0, f64::max)
    }
    /// Highest coupled 6x6 frequency (Hz).
    pub fn coupled_max(&self) -> f64 {
        self.coupled
            .iter()
            .map(|m| m.frequency_hz)
            .fold(0.0, f64::max)
    }
    /// Highest full-model suspension frequency (Hz; NaN without the full model).
    pub fn full_max(&self) -> f64 {
        self.full
            .iter()
            .map(|m| m.frequency_hz)
            .fold(f64::NAN, f64::max)
    }

    /// Text table: closed form per direction, 6x6 and full model per mode.
    pub fn table(&self) -> String {
        let a = &self.assembly;
        let mut s = format!(
            "suspension of '{}' in '{}' ({} bodies, {:.0} kg, CM [{:.3}, {:.3}, {:.3}] m, Jxx {:.4e}, Jyy {:.4e}, Jzz {:.4e} kg m^2)\n",
            self.layout.body,
            self.scenario,
            a.bodies.len(),
            a.mass,
            a.centre_of_mass[0],
            a.centre_of_mass[1],
            a.centre_of_mass[2],
            a.inertia[0][0],
            a.inertia[1][1],
            a.inertia[2][2]
        );
        s += "  closed form (the reduction-gear paper, eq. 1, uncoupled):";
        for (d, f) in DIRECTIONS.iter().zip(self.closed_form_hz) {
            s += &format!("  f_{d} {f:.2}");
        }
        s += " Hz\n";
        s += &format!(
            "  {:>4} {:>10} {:>6} {:>10} {:>10} {:>7} {:>9}\n",
            "mode", "6x6 Hz", "dir", "closed Hz", "full Hz", "MAC", "isolators"
        );
        for (i, c) in self.coupled.iter().enumerate() {
            let closed = DIRECTIONS
                .iter()
                .position(|d| *d == c.direction)
                .map(|k| self.closed_form_hz[k])
                .unwrap_or(f64::NAN);
            let full = self.full.iter().find(|m| m.coupled_index == i);
            s += &format!(
                "  {:>4} {:>10.3} {:>6} {:>10.3} {:>10} {:>7} {:>9}\n",
                i + 1,
                c.frequency_hz,
                c.direction,
                closed,
                full.map(|m| format!("{:.3}", m.frequency_hz))
                    .unwrap_or("-".into()),
                full.map(|m| format!("{:.3}", m.mac)).unwrap_or("-".into()),
                full.map(|m| format!("{:.1} %", 100.0 * m.isolator_energy))
                    .unwrap_or("-".into()),
            );
        }
        s
    }
}

/// Kinetic-energy shares by direction of a 6x6 shape (`phi_i (M phi)_i / phi^T M phi`).
fn shares(m: &Matrix6<f64>, phi: &Vector6<f64>) -> [f64; 6] {
    let mp = m * phi;
    let tot = phi.dot(&mp);
    std::array::from_fn(|i| if tot > 0.0 { phi[i] * mp[i] / tot } else { 0.0 })
}

fn dominant(sh: &[f64; 6]) -> &'static str {
    let i = (0..6).max_by(|a, b| sh[*a].total_cmp(&sh[*b])).unwrap_or(0);
    DIRECTIONS[i]
}

/// The isolators of `layout` at their positions relative to the assembly CM.
pub fn isolators_about(
    spec: &ModelSpec,
    layout: &MountLayout,
    assembly: &AssemblyInertia,
) -> Result<Vec<Isolator>, SuspensionFullError> {
    let b = spec
        .bodies
        .iter()
        .find(|b| b.name == layout.body)
        .ok_or_else(|| SuspensionFullError::NoBody(layout.body.clone()))?;
    let origin = Vector3::from(b.pose.xyz);
    let cm = Vector3::from(assembly.centre_of_mass);
    layout
        .design
        .isolators(layout.damping_time)?
        .into_iter()
        .map(|mut iso| {
            iso.position = (Vector3::from(iso.position) + origin - cm).into();
            Ok(iso)
        })
        .collect()
}

/// The suspended body of `model` (compiled from the scenario `scenario`): `body` when
/// given, else the one body the mounts carry.
pub fn suspended_body(
    model: &Model,
    body: Option<&str>,
    scenario: &str,
) -> Result<String, SuspensionFullError> {
    if let Some(b) = body {
        return Ok(b.to_string());
    }
    roles::suspended_body(model)
        .map(|b| b.name.clone())
        .ok_or_else(|| SuspensionFullError::NoSuspendedBody {
            scenario: scenario.into(),
            found: roles::mounted_bodies(model)
                .iter()
                .map(|b| b.name.clone())
                .collect(),
        })
}

/// The suspension of a model already solved (`spec` compiled into `model`, its direct
/// steady state `state`), when it has one on the reduction-gear paper's eight-isolator layout: `None`
/// when no body is suspended, or when its mounts do not follow that layout (the closed
/// form and the 6x6 are defined for it only).
pub fn suspension_at(
    spec: &ModelSpec,
    model: &Model,
    params: &Params,
    state: &State,
    study: &SuspensionStudy,
) -> Result<Option<SuspensionComparison>, SuspensionFullError> {
    let Ok(body) = suspended_body(model, study.body.as_deref(), &spec.name) else {
        return Ok(None);
    };
    let Ok(layout) = read_layout(spec, &body) else {
        return Ok(None);
    };
    let assembly = assembly_inertia(spec, model, state, &body)?;
    compare_solved(
        spec,
        &layout,
        &assembly,
        Some((model, params, state)),
        study,
    )
    .map(Some)
}

/// Closed form, coupled 6x6 and (optionally) full-model suspension modes of the resilient
/// scenario `spec`, all about its direct steady state (see the module docs).
pub fn suspension_comparison(
    spec: &ModelSpec,
    study: &SuspensionStudy,
) -> Result<SuspensionComparison, SuspensionFullError> {
    let name = spec.name.clone();
    let model_err = |e: String| SuspensionFullError::Model {
        scenario: name.clone(),
        why: e,
    };
    let model = crate::analyses::chock::builder(spec)
        .map_err(|e| model_err(e.to_string()))?
        .compile()
        .map_err(|e| model_err(e.to_string()))?;
    let params = model.params();
    let mut state = State::initial(&model);
    SteadyOptions::default()
        .solve(&model, &params, &mut state)
        .map_err(|e| SuspensionFullError::Steady {
            scenario: name.clone(),
            why: e.to_string(),
        })?;
    let body = suspended_body(&model, study.body.as_deref(), &name)?;
    let layout = read_layout(spec, &body)?;
    let assembly = assembly_inertia(spec, &model, &state, &body)?;
    compare_solved(
        spec,
        &layout,
        &assembly,
        Some((&model, &params, &state)),
        study,
    )
}

/// [`suspension_comparison`] for a model already solved (`solved`: the compiled `spec`
/// and its direct steady state; `None`: closed form and 6x6 only), with the assembly's
/// mass properties given (they do not depend on the mounts).
pub fn compare_solved(
    spec: &ModelSpec,
    layout: &MountLayout,
    assembly: &AssemblyInertia,
    solved: Option<(&Model, &Params, &State)>,
    study: &SuspensionStudy,
) -> Result<SuspensionComparison, SuspensionFullError> {
    let name = spec.name.clone();
    let body = assembly.rigid_body()?;
    let closed_form_hz = layout
        .design
        .uncoupled_frequencies(assembly.mass, assembly.diagonal())?;
    let isos = isolators_about(spec, layout, assembly)?;
    let mm = body.mass_matrix();
    let coupled: Vec<CoupledMode> = suspension::undamped_modes(&isos, &body)?
        .into_iter()
        .map(|m| {
            let sh = shares(&mm, &m.shape);
            CoupledMode {
                frequency_hz: m.frequency_hz,
                direction: dominant(&sh),
                shares: sh,
                shape: m.shape.into(),
            }
        })
        .collect();
    let mut full = Vec::new();
    if let (true, Some((model, params, state))) = (study.full_model, solved) {
        full = full_modes(
            model,
            params,
            state,
            &layout.body,
            assembly,
            &coupled,
            &mm,
            study,
            &name,
        )?;
    }
    Ok(SuspensionComparison {
        scenario: name,
        layout: layout.clone(),
        assembly: assembly.clone(),
        closed_form_hz,
        coupled,
        full,
    })
}
