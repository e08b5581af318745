//! Modes of a [`LinearModel`]: undamped (symmetric generalised eigenproblem) and damped
//! complex modes of the first-order system, mode shapes in the DOFs, per-mode energy
//! distribution by body (kinetic) and element (strain, dissipation), rigid-body modes,
//! forward/backward whirl and torsional/axial/lateral classification.
//!
//! # Methods
//! - **Undamped**: `K_r y = w^2 M_r y` with `K_r` symmetrised, by the shift-inverted dense
//!   solver of [`crate::fe::eigen::dense_generalized`] (relative accuracy at the bottom of
//!   wide spectra: soft couplings next to 1e9 N/m bearings), falling back to the Cholesky
//!   form `L^-1 K L^-T` when `K_r` is indefinite (centrifugal softening, compressive
//!   preload). Exact when the effective damping `C_r` vanishes (no damping, no spin).
//! - **Damped**: with `M_r = L L^T` and `y = L^-T z`, the first-order form
//!   `d/dt [z; z'/w0] = [[0, w0 I], [-K~/w0, -C~]] [z; z'/w0]`, `K~ = L^-1 K_r L^-T`,
//!   `C~ = L^-1 C_r L^-T`, `w0 = sqrt(max |K~|)` (the time scaling balances the blocks, so
//!   eigenvalue errors are ~eps w_max rather than eps w_max^2), dense real eigen (faer).
//!   Each conjugate pair is reported once (`Im s > 0`); real eigenvalues are overdamped or
//!   rigid motions.
//!
//! # Reported quantities
//! For an eigenvalue `s`: natural frequency `|s| / 2 pi`, damped frequency `Im s / 2 pi`,
//! damping ratio `-Re s / |s|`. Shapes are scaled to unit modal mass `phi^H M phi = 1`
//! with the largest DOF real and positive. Energy fractions are time averages over a cycle:
//! kinetic `Re(dv_n^H (M dv)_n)` per node with the velocity perturbation
//! `dv = (s - W) phi` (see [`crate::solvers::linearize`]), strain `Re(phi_e^H K_e phi_e)`
//! and dissipation `Re(dv_e^H C_e dv_e)` of each element's own local block. Body elements
//! (inertia, gyroscopic and centrifugal terms) are not springs and are left out of the
//! strain and dissipation lists; fractions are of the sums over the remaining elements.
//!
//! # Example: all modes of the gear pair at rest
//! ```
//! use driveline::reference::GearPair;
//! use driveline::solvers::linearize::{LinearizeOptions};
//! use driveline::solvers::modal::{ModalOptions};
//! use driveline::model::State;
//!
//! let model = GearPair::benchmark().builder().compile().unwrap();
//! let lin = LinearizeOptions::default().linearize(&model, &model.params(), &State::initial(&model)).unwrap();
//! let set = ModalOptions::default().modes(&lin).unwrap();
//! // 12 DOFs: one rigid motion (the train turning as a whole), 10 damped oscillations and
//! // the pinion's critically damped axial mode (two real eigenvalues)
//! assert_eq!(set.rigid_count(), 1);
//! assert_eq!(set.oscillatory().count(), 10);
//! // the mode that lives most in the mesh, and where the rest of its strain energy is
//! let m = set
//!     .elastic()
//!     .max_by(|a, b| a.strain_fraction("mesh").total_cmp(&b.strain_fraction("mesh")))
//!     .unwrap();
//! assert!(m.strain_fraction("mesh") > 0.4);
//! assert!(m.strain_fraction("pinion_fore_bearing") > 0.2);
//! ```

mod eigen;
mod krylov;
mod physical;
mod shapes;

pub use physical::{BodyShape, LineShape, ModeShape, ShapeMap, Station, StationKind, mac_vectors};
pub(crate) use shapes::{ShapeContext, mat_vec};

use crate::solvers::linearize::{LinearError, LinearModel};
use eigen::{RigidBasis, damped_eigen, undamped_eigen};
use nalgebra::{Complex, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

type C64 = Complex<f64>;

/// Which eigenproblem to solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModalMethod {
    /// Undamped when the effective damping vanishes, damped otherwise.
    #[default]
    Auto,
    /// Symmetric generalised eigenproblem of `M_r`, `K_r` (damping and gyroscopic terms
    /// ignored).
    Undamped,
    /// Complex modes of the first-order system.
    Damped,
}

/// Options of the modal analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalOptions {
    /// Eigenproblem.
    pub method: ModalMethod,
    /// Keep only modes with natural frequency at or below this (Hz); rigid modes are kept.
    pub max_frequency_hz: Option<f64>,
    /// Natural frequency (Hz) below which a mode is a rigid-body mode.
    pub rigid_tolerance_hz: f64,
    /// Compute kinetic, strain and dissipation shares (by body and element).
    pub energies: bool,
    /// Reference axis (global) of torsion and axial motion for nodes that do not turn;
    /// turning nodes use their own spin axis.
    pub axis: [f64; 3],
    /// |whirl ratio| below which a lateral mode is labelled planar (no whirl sense).
    pub whirl_threshold: f64,
    /// Share (of kinetic energy by direction, or of strain energy in the mounts) at or above
    /// which a mode takes that class; below it in every direction the mode is mixed.
    pub class_threshold: f64,
}

impl Default for ModalOptions {
    fn default() -> Self {
        Self {
            method: ModalMethod::Auto,
            max_frequency_hz: None,
            // The lowest elastic mode of a marine train (soft couplings, resilient mounts) is
            // above 0.5 Hz; a numerically zero eigenvalue of these models comes out below
            // 1e-5 Hz (eps * w_max with w_max ~ 1e5 rad/s).
            rigid_tolerance_hz: 1e-3,
            energies: true,
            axis: [1.0, 0.0, 0.0],
            // 1e-3: circular orbits give +-1, the elliptical orbits of anisotropic bearings
            // stay well above; an exactly planar mode gives round-off (~1e-12).
            whirl_threshold: 1e-3,
            // a clear majority: a mode with 60 % in one direction reads as that direction;
            // the coupled modes of a geared train below that are reported with their shares
            class_threshold: 0.6,
        }
    }
}

/// What kind of motion an eigenvalue describes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModeKind {
    /// Natural frequency below the rigid tolerance: a motion the model does not restrain.
    Rigid,
    /// An oscillating mode (`Im s > 0`).
    Oscillatory,
    /// A real, non-oscillating eigenvalue (overdamped, or a speed mode of a train held by a
    /// speed-dependent load).
    Overdamped,
}

/// Whirl sense of a lateral mode of spinning parts relative to their spin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Whirl {
    /// Orbits in the sense of the spin.
    Forward,
    /// Orbits against the spin.
    Backward,
    /// No lateral motion of spinning parts, or a planar orbit.
    None,
}

/// Dominant motion of a mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum MotionKind {
    /// Rotation about the (spin) axis.
    Torsional,
    /// Translation along the axis.
    Axial,
    /// Translation across the axis and tilt of the axis.
    Lateral,
    /// Coordinates of linear (modal) nodes.
    Other,
}

/// The class of a mode (see [`ModalOptions::class_threshold`] and the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModeClass {
    /// Zero frequency: a motion the model does not restrain (no damping ratio).
    RigidBody,
    /// A real eigenvalue (or a damped frequency below 1e-3 of the natural one): a decaying
    /// motion, not an oscillation; listed apart from the modes.
    Overdamped,
    /// Mount elements store at least the class threshold of the strain energy.
    Suspension,
    /// Rotation about the axis carries at least the threshold of the kinetic energy.
    Torsional,
    /// Transverse translation and tilt carry at least the threshold (whirl in [`Mode::whirl`]).
    Lateral,
    /// Translation along the axis carries at least the threshold.
    Axial,
    /// No direction reaches the threshold (see [`Mode::motion`] for the shares).
    Mixed,
}

impl ModeClass {
    /// Whether the eigenvalue is an oscillating mode (not rigid, not overdamped).
    pub fn is_mode(self) -> bool {
        !matches!(self, ModeClass::RigidBody | ModeClass::Overdamped)
    }
}

/// One element's work per cycle on a mode (see [`Mode::energy_feed`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ElementWork {
    /// Element name.
    pub name: String,
    /// Element kind.
    pub kind: String,
    /// Work per cycle done by the element on the unit-modal-mass shape (J; > 0 feeds the
    /// mode, < 0 dissipates).
    pub work_per_cycle_j: f64,
}

/// Kinetic-energy shares of a mode by direction (they sum to 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MotionShares {
    /// Rotation about the axis.
    pub torsional: f64,
    /// Translation along the axis.
    pub axial: f64,
    /// Transverse translation and tilt.
    pub lateral: f64,
    /// Linear-node coordinates.
    pub other: f64,
}

impl MotionShares {
    /// The largest share.
    pub fn dominant(&self) -> MotionKind {
        let v = [
            (self.torsional, MotionKind::Torsional),
            (self.axial, MotionKind::Axial),
            (self.lateral, MotionKind::Lateral),
            (self.other, MotionKind::Other),
        ];
        v.iter()
            .copied()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|x| x.1)
            .unwrap_or(MotionKind::Other)
    }
}

/// One body's or element's share of a mode's energy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnergyShare {
    /// Body (node) or element name.
    pub name: String,
    /// `"body"`/`"node"` for kinetic shares, the element kind otherwise.
    pub kind: String,
    /// Fraction of the total (signed: geometric stiffness can store negative energy).
    pub fraction: f64,
}

/// One mode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Eigenvalue `s` (1/s) of `x = phi e^{s t}`, `[re, im]` in JSON.
    #[serde(with = "complex_serde")]
    pub eigenvalue: C64,
    /// Damped frequency `Im s / 2 pi` (Hz).
    pub frequency_hz: f64,
    /// Natural frequency `|s| / 2 pi` (Hz).
    pub natural_frequency_hz: f64,
    /// Damping ratio `-Re s / |s|` (0 for `s = 0`, 1 for a real negative `s`).
    pub damping_ratio: f64,
    /// Rigid, oscillatory or overdamped.
    pub kind: ModeKind,
    /// Whether the mode grows (`Re s > 0` beyond round-off).
    pub unstable: bool,
    /// Shape in the DOFs, unit modal mass, largest DOF real positive; `[re, im]` pairs.
    #[serde(with = "complex_serde::vec")]
    pub shape: Vec<C64>,
    /// Shape in the reduced (independent) coordinates, same scaling.
    #[serde(with = "complex_serde::vec")]
    pub reduced_shape: Vec<C64>,
    /// Whirl sense (lateral modes of spinning parts).
    pub whirl: Whirl,
    /// Mass-weighted precession ratio in [-1, 1]: +1 circular forward, -1 circular backward.
    pub whirl_ratio: f64,
    /// Kinetic-energy shares by direction.
    pub motion: MotionShares,
    /// The dominant direction.
    pub motion_kind: MotionKind,
    /// Kinetic energy by body/node (empty unless energies were requested).
    pub kinetic_energy: Vec<EnergyShare>,
    /// Strain energy by element (elements with a stiffness block, bodies excluded).
    pub strain_energy: Vec<EnergyShare>,
    /// Dissipated power by element (elements with a damping block, bodies excluded).
    pub dissipation: Vec<EnergyShare>,
    /// The class (rigid-body, overdamped, suspension, torsional, lateral, axial, mixed).
    pub class: ModeClass,
    /// Strain-energy share of the Mount-role elements (0 without energies).
    pub mount_share: f64,
    /// Work per cycle of every element with a stiffness or damping block on the mode's
    /// oscillation (largest first; empty for rigid and overdamped modes or without energies).
    pub energy_feed: Vec<ElementWork>,
}

impl Mode {
    /// The element with the largest strain-energy share.
    pub fn dominant_element(&self) -> Option<&EnergyShare> {
        self.strain_energy
            .iter()
            .max_by(|a, b| a.fraction.total_cmp(&b.fraction))
    }
    /// The body (node) with the largest kinetic-energy share.
    pub fn dominant_body(&self) -> Option<&EnergyShare> {
        self.kinetic_energy
            .iter()
            .max_by(|a, b| a.fraction.total_cmp(&b.fraction))
    }
    /// Strain-energy fraction of element `name` (0 if it stores none).
    pub fn strain_fraction(&self, name: &str) -> f64 {
        self.strain_energy
            .iter()
            .find(|e| e.name == name)
            .map_or(0.0, |e| e.fraction)
    }
    /// Damping ratio, `None` for a rigid-body mode (where it means nothing).
    pub fn damping(&self) -> Option<f64> {
        (self.class != ModeClass::RigidBody).then_some(self.damping_ratio)
    }
    /// Growth rate `Re s` (1/s) of an unstable mode.
    pub fn growth_rate(&self) -> Option<f64> {
        self.unstable.then_some(self.eigenvalue.re)
    }
    /// A label of the class, e.g. `"lateral (forward)"`, `"mixed (T 40 %, L 55 %)"`.
    pub fn class_label(&self) -> String {
        let m = &self.motion;
        match self.class {
            ModeClass::RigidBody => "rigid-body".into(),
            ModeClass::Overdamped => "overdamped".into(),
            ModeClass::Suspension => {
                format!("suspension ({:.0} % mounts)", 100.0 * self.mount_share)
            }
            ModeClass::Torsional => "torsional".into(),
            ModeClass::Axial => "axial".into(),
            ModeClass::Lateral => match self.whirl {
                Whirl::Forward => "lateral (forward)".into(),
                Whirl::Backward => "lateral (backward)".into(),
                Whirl::None => "lateral".into(),
            },
            ModeClass::Mixed => {
                let mut v = format!(
                    "mixed (T {:.0} %, A {:.0} %, L {:.0} %",
                    100.0 * m.torsional,
                    100.0 * m.axial,
                    100.0 * m.lateral
                );
                if m.other > 0.005 {
                    v += &format!(", other {:.0} %", 100.0 * m.other);
                }
                v + ")"
            }
        }
    }
    /// Kinetic-energy fraction of body `name`.
    pub fn kinetic_fraction(&self, name: &str) -> f64 {
        self.kinetic_energy
            .iter()
            .find(|e| e.name == name)
            .map_or(0.0, |e| e.fraction)
    }
}

/// The modes of a linear model, ascending natural frequency.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeSet {
    /// The eigenproblem solved (`Undamped` or `Damped`, never `Auto`).
    pub method: ModalMethod,
    /// The rigid tolerance used (Hz).
    pub rigid_tolerance_hz: f64,
    /// DOF names, in shape order.
    pub dof_names: Vec<String>,
    /// The modes.
    pub modes: Vec<Mode>,
}

impl ModeSet {
    /// Modes that are not rigid.
    pub fn elastic(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().filter(|m| m.kind != ModeKind::Rigid)
    }
    /// Oscillatory modes (what a Campbell diagram draws).
    pub fn oscillatory(&self) -> impl Iterator<Item = &Mode> {
        self.modes
            .iter()
            .filter(|m| m.kind == ModeKind::Oscillatory)
    }
    /// Elastic modes in which body (node) `name` carries at least `min_fraction` of the
    /// kinetic energy, e.g. the suspension modes of a gearbox case on its mounts (needs
    /// energies).
    pub fn modes_of_body(&self, name: &str, min_fraction: f64) -> Vec<&Mode> {
        self.elastic()
            .filter(|m| m.kinetic_fraction(name) >= min_fraction)
            .collect()
    }
    /// The modes proper: oscillating, neither rigid nor overdamped (see [`ModeClass`]).
    pub fn proper(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().filter(|m| m.class.is_mode())
    }
    /// The overdamped poles (listed apart from the modes).
    pub fn overdamped_poles(&self) -> impl Iterator<Item = &Mode> {
        self.modes
            .iter()
            .filter(|m| m.class == ModeClass::Overdamped)
    }
    /// The unstable eigenvalues (`Re s > 1e-9 |s|`), fastest growing first.
    pub fn unstable(&self) -> Vec<&Mode> {
        let mut v: Vec<&Mode> = self.modes.iter().filter(|m| m.unstable).collect();
        v.sort_by(|a, b| b.eigenvalue.re.total_cmp(&a.eigenvalue.re));
        v
    }
    /// The least-damped mode proper (smallest damping ratio; the most unstable if any).
    pub fn least_damped(&self) -> Option<&Mode> {
        self.proper()
            .min_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio))
    }
    /// The stability summary (see [`StabilitySummary`]).
    pub fn stability(&self) -> StabilitySummary {
        let unstable = self.unstable();
        let least = self.least_damped();
        StabilitySummary {
            stable: unstable.is_empty(),
            unstable_count: unstable.len(),
            least_damped: least.map(|m| StabilityMode::of(m)),
            unstable: unstable.iter().map(|m| StabilityMode::of(m)).collect(),
        }
    }
    /// Number of rigid-body modes.
    pub fn rigid_count(&self) -> usize {
        self.modes
            .iter()
            .filter(|m| m.kind == ModeKind::Rigid)
            .count()
    }
}

/// One mode in a [`StabilitySummary`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilityMode {
    /// Natural frequency (Hz).
    pub natural_frequency_hz: f64,
    /// Damped frequency (Hz).
    pub frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// `Re s` (1/s): growth rate if positive, decay rate if negative.
    pub growth_rate_per_s: f64,
    /// Class label.
    pub class: String,
    /// The elements that feed it (positive work per cycle, at least 1e-3 of the largest),
    /// largest first, at most five.
    pub fed_by: Vec<ElementWork>,
}

impl StabilityMode {
    fn of(m: &Mode) -> Self {
        Self {
            natural_frequency_hz: m.natural_frequency_hz,
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            growth_rate_per_s: m.eigenvalue.re,
            class: m.class_label(),
            // feeders down to 1e-3 of the largest (below that: round-off of symmetric blocks)
            fed_by: {
                let top = m.energy_feed.first().map_or(0.0, |w| w.work_per_cycle_j);
                m.energy_feed
                    .iter()
                    .filter(|w| w.work_per_cycle_j > 0.0 && w.work_per_cycle_j >= 1e-3 * top)
                    .take(5)
                    .cloned()
                    .collect()
            },
        }
    }
}

/// Stability of a mode set: the unstable modes (`Re s > 1e-9 |s|`: beyond the round-off of
/// the eigen solver, whose eigenvalue errors are ~eps |s_max|), the least-damped mode, and
/// the elements that feed them by their work per cycle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilitySummary {
    /// No unstable eigenvalue.
    pub stable: bool,
    /// Number of unstable eigenvalues.
    pub unstable_count: usize,
    /// The least-damped mode proper.
    pub least_damped: Option<StabilityMode>,
    /// The unstable ones, fastest growing first.
    pub unstable: Vec<StabilityMode>,
}

/// MAC matrix `mac[i][j]` of mode `i` of `a` against mode `j` of `b` ([`mac_vectors`],
/// unweighted) on the DOFs the two sets share by name (e.g. two speeds of one model, or a
/// hard-mounted and a resilient variant of one train); an error if they share none.
pub fn mac(a: &ModeSet, b: &ModeSet) -> Result<Vec<Vec<f64>>, LinearError> {
    let pairs: Vec<(usize, usize)> = a
        .dof_names
        .iter()
        .enumerate()
        .filter_map(|(i, n)| b.dof_names.iter().position(|m| m == n).map(|j| (i, j)))
        .collect();
    if pairs.is_empty() {
        return Err(LinearError::InvalidInput(
            "the two mode sets share no DOF name: nothing to compare".into(),
        ));
    }
    let kept = |s: &ModeSet| s.modes.iter().all(|m| m.shape.len() == s.dof_names.len());
    if !kept(a) || !kept(b) {
        return Err(LinearError::InvalidInput(
            "a mode set without its shapes (stripped, e.g. by a Campbell sweep) has no MAC".into(),
        ));
    }
    let pick = |m: &Mode, first: bool| -> Vec<C64> {
        pairs
            .iter()
            .map(|&(i, j)| m.shape[if first { i } else { j }])
            .collect()
    };
    let bs: Vec<Vec<C64>> = b.modes.iter().map(|m| pick(m, false)).collect();
    Ok(a.modes
        .iter()
        .map(|ma| {
            let va = pick(ma, true);
            bs.iter().map(|vb| mac_vectors(&va, vb)).collect()
        })
        .collect())
}

impl ModalOptions {
    /// Modes of `lin` by the method of these options (see the module docs). Flexible
    /// bodies' coordinates count as "other" motion; [`Self::modes_mapped`] resolves them.
    pub fn modes(&self, lin: &LinearModel) -> Result<ModeSet, LinearError> {
        modes(lin, self, None)
    }
    /// Modes of `lin` with the flexible bodies' kinetic energy split into directions
    /// through the shape map (`map` built from the scenario `lin` came from).
    pub fn modes_mapped(&self, lin: &LinearModel, map: &ShapeMap) -> Result<ModeSet, LinearError> {
        modes(lin, self, Some(map))
    }
}

pub(crate) fn modes(
    lin: &LinearModel,
    opts: &ModalOptions,
    map: Option<&ShapeMap>,
) -> Result<ModeSet, LinearError> {
    check_options(opts)?;
    let method = match opts.method {
        ModalMethod::Auto if lin.is_undamped() => ModalMethod::Undamped,
        ModalMethod::Auto => ModalMethod::Damped,
        m => m,
    };
    let rigid_s = 2.0 * PI * opts.rigid_tolerance_hz;
    let s_max = opts.max_frequency_hz.map(|f| 2.0 * PI * f);
    let raw = match method {
        ModalMethod::Undamped => undamped_eigen(lin, s_max)?,
        _ => damped_eigen(lin, rigid_s, s_max)?,
    };
    let ctx = ShapeContext::new(lin, opts, map);
    let mut out = Vec::with_capacity(raw.len());
    let mut rigid = RigidBasis::default();
    for (s, y) in raw {
        let fn_hz = s.norm() / (2.0 * PI);
        if opts
            .max_frequency_hz
            .is_some_and(|fmax| fn_hz > fmax && fn_hz >= opts.rigid_tolerance_hz)
        {
            continue;
        }
        // A free, undamped rigid motion is a double zero eigenvalue (a Jordan block) of the
        // first-order system: its two computed eigenvectors span one motion. Keep a rigid
        // mode only if it adds a direction to the rigid subspace found so far.
        if fn_hz < opts.rigid_tolerance_hz && !rigid.add(lin.reduced_mass(), &y) {
            continue;
        }
        out.push(ctx.mode(s, y, opts));
    }
    out.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Ok(ModeSet {
        method,
        rigid_tolerance_hz: opts.rigid_tolerance_hz,
        dof_names: lin.dof_names().to_vec(),
        modes: out,
    })
}

fn check_options(opts: &ModalOptions) -> Result<(), LinearError> {
    if !(opts.rigid_tolerance_hz.is_finite() && opts.rigid_tolerance_hz >= 0.0) {
        return Err(LinearError::InvalidInput(format!(
            "rigid tolerance must be finite and >= 0 Hz, got {}",
            opts.rigid_tolerance_hz
        )));
    }
    if let Some(f) = opts.max_frequency_hz.filter(|f| f.is_nan() || *f <= 0.0) {
        return Err(LinearError::InvalidInput(format!(
            "frequency limit must be > 0 Hz, got {f}"
        )));
    }
    let a = Vector3::from(opts.axis);
    if !(a.norm() > 0.0 && a.iter().all(|x| x.is_finite())) {
        return Err(LinearError::InvalidInput(
            "the reference axis must be a finite non-zero vector".into(),
        ));
    }
    if !(opts.whirl_threshold >= 0.0 && opts.whirl_threshold < 1.0) {
        return Err(LinearError::InvalidInput(format!(
            "whirl threshold must be in [0, 1), got {}",
            opts.whirl_threshold
        )));
    }
    if !(opts.class_threshold > 0.5 && opts.class_threshold <= 1.0) {
        return Err(LinearError::InvalidInput(format!(
            "class threshold must be in (0.5, 1], got {}",
            opts.class_threshold
        )));
    }
    Ok(())
}

/// Serde for complex numbers as `[re, im]`.
pub mod complex_serde {
    use nalgebra::Complex;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serialise as `[re, im]`.
    pub fn serialize<S: Serializer>(c: &Complex<f64>, s: S) -> Result<S::Ok, S::Error> {
        [c.re, c.im].serialize(s)
    }
    /// Deserialise from `[re, im]`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Complex<f64>, D::Error> {
        let [re, im] = <[f64; 2]>::deserialize(d)?;
        Ok(Complex::new(re, im))
    }

    /// Vectors of complex numbers as arrays of `[re, im]`.
    pub mod vec {
        use nalgebra::Complex;
        use serde::{Deserialize, Deserializer, Serialize, Serializer};

        /// Serialise as `[[re, im], ...]`.
        pub fn serialize<S: Serializer>(v: &[Complex<f64>], s: S) -> Result<S::Ok, S::Error> {
            let a: Vec<[f64; 2]> = v.iter().map(|c| [c.re, c.im]).collect();
            a.serialize(s)
        }
        /// Deserialise from `[[re, im], ...]`.
        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Complex<f64>>, D::Error> {
            let a = Vec::<[f64; 2]>::deserialize(d)?;
            Ok(a.into_iter().map(|[re, im]| Complex::new(re, im)).collect())
        }
    }
}
