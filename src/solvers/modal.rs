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

use crate::math::rotation::orthogonal_unit;
use crate::solvers::linearize::{LinearError, LinearModel};
use faer::{Mat, Side};
use nalgebra::{Complex, Matrix3, Vector3};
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
    /// Number of rigid-body modes.
    pub fn rigid_count(&self) -> usize {
        self.modes
            .iter()
            .filter(|m| m.kind == ModeKind::Rigid)
            .count()
    }
}

impl ModalOptions {
    /// Modes of `lin` by the method of these options (see the module docs).
    pub fn modes(&self, lin: &LinearModel) -> Result<ModeSet, LinearError> {
        modes(lin, self)
    }
}

pub(crate) fn modes(lin: &LinearModel, opts: &ModalOptions) -> Result<ModeSet, LinearError> {
    check_options(opts)?;
    let method = match opts.method {
        ModalMethod::Auto if lin.is_undamped() => ModalMethod::Undamped,
        ModalMethod::Auto => ModalMethod::Damped,
        m => m,
    };
    let rigid_s = 2.0 * PI * opts.rigid_tolerance_hz;
    let raw = match method {
        ModalMethod::Undamped => undamped_eigen(lin)?,
        _ => damped_eigen(lin, rigid_s)?,
    };
    let ctx = ShapeContext::new(lin, opts);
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
    Ok(())
}

/// Lower Cholesky factor of the reduced mass, or the named massless direction.
fn mass_factor(lin: &LinearModel) -> Result<Mat<f64>, LinearError> {
    let m = lin.reduced_mass();
    let n = m.nrows();
    let ms = Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]));
    let massless = |lin: &LinearModel| -> LinearError {
        // the direction of the smallest eigenvalue of M_r, mapped to the DOFs
        let dof = ms
            .self_adjoint_eigen(Side::Lower)
            .ok()
            .map(|e| {
                let y: Vec<C64> = (0..n).map(|i| C64::new(e.U()[(i, 0)], 0.0)).collect();
                let x = lin.expand(&y);
                let i = (0..x.len())
                    .max_by(|&a, &b| x[a].norm().total_cmp(&x[b].norm()))
                    .unwrap_or(0);
                lin.dof_names().get(i).cloned().unwrap_or_default()
            })
            .unwrap_or_default();
        LinearError::MassNotPositiveDefinite { dof }
    };
    let l = ms
        .llt(Side::Lower)
        .map_err(|_| massless(lin))?
        .L()
        .to_owned();
    // reject a numerically singular factor: pivot^2 / diagonal below round-off
    let dmin = (0..n)
        .map(|i| l[(i, i)] * l[(i, i)] / ms[(i, i)].abs().max(f64::MIN_POSITIVE))
        .fold(f64::INFINITY, f64::min);
    if n > 0 && (dmin.is_nan() || dmin <= 1e-13) {
        return Err(massless(lin));
    }
    Ok(l)
}

/// `(s, y)` pairs of the undamped problem (s = i w, or real for negative w^2).
fn undamped_eigen(lin: &LinearModel) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let l = mass_factor(lin)?;
    let k = lin.reduced_stiffness();
    let n = k.nrows();
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let ms = {
        let m = lin.reduced_mass();
        Mat::from_fn(n, n, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
    };
    let (lam, x) = match crate::math::eigen::dense_generalized(ks.as_ref(), ms.as_ref()) {
        Ok(r) if r.0.iter().all(|v| v.is_finite()) => r,
        _ => {
            // K_r indefinite: Cholesky-of-M form, y = L^-T u
            let mut d = ks.clone();
            l.solve_lower_triangular_in_place(d.as_mut());
            let mut at = d.transpose().to_owned();
            l.solve_lower_triangular_in_place(at.as_mut());
            let a = Mat::from_fn(n, n, |i, j| 0.5 * (at[(i, j)] + at[(j, i)]));
            let e = a
                .self_adjoint_eigen(Side::Lower)
                .map_err(|e| LinearError::Eigen(format!("{e:?}")))?;
            let mut x = e.U().to_owned();
            l.transpose().solve_upper_triangular_in_place(x.as_mut());
            ((0..n).map(|i| e.S()[i]).collect(), x)
        }
    };
    Ok((0..n)
        .map(|c| {
            let w2 = lam[c];
            let s = if w2 >= 0.0 {
                C64::new(0.0, w2.sqrt())
            } else {
                C64::new((-w2).sqrt(), 0.0)
            };
            (s, (0..n).map(|i| C64::new(x[(i, c)], 0.0)).collect())
        })
        .collect())
}

/// An M-orthonormal basis of the rigid-mode shapes accepted so far.
#[derive(Default)]
struct RigidBasis {
    basis: Vec<Vec<C64>>,
}

impl RigidBasis {
    /// Add `y` if it is not (to 1 % of its energy) in the span of the basis.
    fn add(&mut self, m: &Mat<f64>, y: &[C64]) -> bool {
        let my = mat_vec(m, y);
        let yy: f64 = y.iter().zip(&my).map(|(a, b)| (a.conj() * b).re).sum();
        if yy.is_nan() || yy <= 0.0 {
            return false;
        }
        let mut r = y.to_vec();
        for q in &self.basis {
            let c: C64 = q.iter().zip(&my).map(|(a, b)| a.conj() * b).sum();
            r.iter_mut().zip(q).for_each(|(ri, qi)| *ri -= c * qi);
        }
        let mr = mat_vec(m, &r);
        let rr: f64 = r.iter().zip(&mr).map(|(a, b)| (a.conj() * b).re).sum();
        if rr > 0.01 * yy {
            let f = 1.0 / rr.sqrt();
            self.basis.push(r.into_iter().map(|v| v * f).collect());
            true
        } else {
            false
        }
    }
}

/// `(s, y)` of the damped first-order problem: one per conjugate pair, every real one, and
/// every eigenvalue below `rigid_s` (rad/s; deduplicated by the caller).
fn damped_eigen(lin: &LinearModel, rigid_s: f64) -> Result<Vec<(C64, Vec<C64>)>, LinearError> {
    let l = mass_factor(lin)?;
    let n = l.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    let sandwich = |a: &Mat<f64>| {
        let mut d = a.clone();
        l.solve_lower_triangular_in_place(d.as_mut());
        let mut t = d.transpose().to_owned();
        l.solve_lower_triangular_in_place(t.as_mut());
        t.transpose().to_owned()
    };
    let kt = sandwich(lin.reduced_stiffness());
    let ct = sandwich(lin.reduced_damping());
    let kmax = kt.norm_max();
    let w0 = if kmax > 0.0 {
        kmax.sqrt()
    } else {
        ct.norm_max().max(1.0)
    };
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                w0
            } else {
                0.0
            }
        }
        (false, true) => -kt[(i - n, j)] / w0,
        (false, false) => -ct[(i - n, j - n)],
    });
    let e = a
        .eigen()
        .map_err(|e| LinearError::Eigen(format!("state-space eigen: {e:?}")))?;
    let (sv, u) = (e.S(), e.U());
    let smax = (0..2 * n).map(|i| sv[i].norm()).fold(0.0f64, f64::max);
    let tol_im = 1e-12 * smax.max(1.0);
    let keep: Vec<usize> = (0..2 * n)
        .filter(|&i| sv[i].im > -tol_im || sv[i].norm() < rigid_s)
        .collect();
    // y = L^-T z, real and imaginary parts together
    let mut z = Mat::<f64>::zeros(n, 2 * keep.len());
    for (c, &i) in keep.iter().enumerate() {
        for r in 0..n {
            z[(r, 2 * c)] = u[(r, i)].re;
            z[(r, 2 * c + 1)] = u[(r, i)].im;
        }
    }
    l.transpose().solve_upper_triangular_in_place(z.as_mut());
    Ok(keep
        .iter()
        .enumerate()
        .map(|(c, &i)| {
            let mut s = C64::new(sv[i].re, sv[i].im);
            if s.im.abs() <= tol_im || s.norm() < rigid_s {
                s.im = s.im.abs();
            }
            if s.im <= tol_im {
                s.im = 0.0;
            }
            (
                s,
                (0..n)
                    .map(|r| C64::new(z[(r, 2 * c)], z[(r, 2 * c + 1)]))
                    .collect(),
            )
        })
        .collect())
}

/// Per-node mass blocks and axes, shared by every mode of one solve.
pub(crate) struct ShapeContext<'a> {
    lin: &'a LinearModel,
    /// (first dof, n dof, rigid, axis, spinning, M block 6x6 or diagonal for linear)
    nodes: Vec<NodeAxes>,
    energies: bool,
}

struct NodeAxes {
    first: usize,
    n: usize,
    rigid: bool,
    axis: Vector3<f64>,
    spinning: bool,
    mtt: Matrix3<f64>,
    mrr: Matrix3<f64>,
}

impl<'a> ShapeContext<'a> {
    pub(crate) fn new(lin: &'a LinearModel, opts: &ModalOptions) -> Self {
        let m = lin.mass();
        let default_axis = Vector3::from(opts.axis).normalize();
        let nodes = lin
            .nodes()
            .iter()
            .map(|nd| {
                let o = nd.first_dof;
                let blk = |r: usize, c: usize| {
                    if nd.rigid {
                        Matrix3::from_fn(|i, j| m[(o + r + i, o + c + j)])
                    } else {
                        Matrix3::zeros()
                    }
                };
                let spinning = nd.omega.norm() > 0.0;
                NodeAxes {
                    first: o,
                    n: nd.n_dof,
                    rigid: nd.rigid,
                    axis: if spinning {
                        nd.omega.normalize()
                    } else {
                        default_axis
                    },
                    spinning,
                    mtt: blk(0, 0),
                    mrr: blk(3, 3),
                }
            })
            .collect();
        Self {
            lin,
            nodes,
            energies: opts.energies,
        }
    }

    /// A mode from eigenvalue `s` and reduced shape `y`.
    pub(crate) fn mode(&self, s: C64, y: Vec<C64>, opts: &ModalOptions) -> Mode {
        let lin = self.lin;
        let mut phi = lin.expand(&y);
        let mut y = y;
        // unit modal mass, largest DOF real positive
        let mphi = mat_vec(lin.mass(), &phi);
        let mm: f64 = phi.iter().zip(&mphi).map(|(a, b)| (a.conj() * b).re).sum();
        let big = phi
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(C64::new(1.0, 0.0));
        if mm > 0.0 && big.norm() > 0.0 {
            let f = big.conj() / big.norm() / mm.sqrt();
            phi.iter_mut().for_each(|v| *v *= f);
            y.iter_mut().for_each(|v| *v *= f);
        }
        let fn_hz = s.norm() / (2.0 * PI);
        let rigid = fn_hz < opts.rigid_tolerance_hz;
        let kind = if rigid {
            ModeKind::Rigid
        } else if s.im > 0.0 {
            ModeKind::Oscillatory
        } else {
            ModeKind::Overdamped
        };
        let zeta = if s.norm() > 0.0 {
            -s.re / s.norm()
        } else {
            0.0
        };
        let (whirl, whirl_ratio) = self.whirl(&phi, opts.whirl_threshold);
        let motion = self.motion(&phi);
        // velocity perturbation dv = (s - W) phi (rigid modes: the shape itself)
        let dv: Vec<C64> = if rigid {
            phi.clone()
        } else {
            let wphi = lin.w_times(&phi);
            phi.iter().zip(&wphi).map(|(p, w)| s * p - w).collect()
        };
        let (kinetic_energy, strain_energy, dissipation) = if self.energies {
            self.energies(&phi, &dv)
        } else {
            (Vec::new(), Vec::new(), Vec::new())
        };
        Mode {
            eigenvalue: s,
            frequency_hz: s.im.max(0.0) / (2.0 * PI),
            natural_frequency_hz: fn_hz,
            damping_ratio: zeta,
            kind,
            unstable: !rigid && s.re > 1e-9 * s.norm(),
            shape: phi,
            reduced_shape: y,
            whirl,
            whirl_ratio,
            motion,
            motion_kind: motion.dominant(),
            kinetic_energy,
            strain_energy,
            dissipation,
        }
    }

    fn frame(axis: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let e1 = orthogonal_unit(axis);
        (e1, axis.cross(&e1))
    }

    fn whirl(&self, phi: &[C64], threshold: f64) -> (Whirl, f64) {
        let (mut num, mut den, mut total) = (0.0, 0.0, 0.0);
        for nd in &self.nodes {
            if !nd.rigid {
                continue;
            }
            let t = vec3(phi, nd.first);
            let r = vec3(phi, nd.first + 3);
            total += quad3(&nd.mtt, &t) + quad3(&nd.mrr, &r);
            if !nd.spinning {
                continue;
            }
            let (e1, e2) = Self::frame(&nd.axis);
            for (v, m) in [(t, &nd.mtt), (r, &nd.mrr)] {
                let (a, b) = (dot3(&e1, &v), dot3(&e2, &v));
                let w = 0.5 * ((e1.transpose() * m * e1)[0] + (e2.transpose() * m * e2)[0]);
                num += -2.0 * (a.conj() * b).im * w;
                den += (a.norm_sqr() + b.norm_sqr()) * w;
            }
        }
        // no lateral motion of spinning parts worth a label
        if den.is_nan() || den <= 1e-6 * total {
            return (Whirl::None, 0.0);
        }
        let ratio = num / den;
        let w = if ratio > threshold {
            Whirl::Forward
        } else if ratio < -threshold {
            Whirl::Backward
        } else {
            Whirl::None
        };
        (w, ratio)
    }

    fn motion(&self, phi: &[C64]) -> MotionShares {
        let mut s = MotionShares::default();
        let m = self.lin.mass();
        for nd in &self.nodes {
            if !nd.rigid {
                for i in nd.first..nd.first + nd.n {
                    let mut mi = C64::new(0.0, 0.0);
                    for j in nd.first..nd.first + nd.n {
                        mi += phi[j] * m[(i, j)];
                    }
                    s.other += (phi[i].conj() * mi).re;
                }
                continue;
            }
            let a = nd.axis;
            let t = vec3(phi, nd.first);
            let r = vec3(phi, nd.first + 3);
            let ta = dot3(&a, &t);
            let ra = dot3(&a, &r);
            let t_ax = a.map(|x| C64::new(x, 0.0)) * ta;
            let r_ax = a.map(|x| C64::new(x, 0.0)) * ra;
            s.axial += quad3(&nd.mtt, &t_ax);
            s.torsional += quad3(&nd.mrr, &r_ax);
            s.lateral += quad3(&nd.mtt, &(t - t_ax)) + quad3(&nd.mrr, &(r - r_ax));
        }
        let sum = s.torsional + s.axial + s.lateral + s.other;
        if sum > 0.0 {
            s.torsional /= sum;
            s.axial /= sum;
            s.lateral /= sum;
            s.other /= sum;
        }
        s
    }

    fn energies(
        &self,
        phi: &[C64],
        dv: &[C64],
    ) -> (Vec<EnergyShare>, Vec<EnergyShare>, Vec<EnergyShare>) {
        let lin = self.lin;
        let mdv = mat_vec(lin.mass(), dv);
        let mut kin: Vec<EnergyShare> = lin
            .nodes()
            .iter()
            .map(|nd| {
                let e: f64 = (nd.first_dof..nd.first_dof + nd.n_dof)
                    .map(|i| (dv[i].conj() * mdv[i]).re)
                    .sum();
                EnergyShare {
                    name: nd.name.clone(),
                    kind: if nd.rigid { "body" } else { "node" }.into(),
                    fraction: e,
                }
            })
            .collect();
        normalise(&mut kin);
        let mut strain = Vec::new();
        let mut diss = Vec::new();
        for e in lin.elements() {
            // a body's inertia is kinetic energy, counted per node above
            if e.role == crate::model::Role::Body {
                continue;
            }
            if e.stiffness.iter().any(|v| *v != 0.0) {
                strain.push(EnergyShare {
                    name: e.name.clone(),
                    kind: e.kind.into(),
                    fraction: e.quadratic(&e.stiffness, phi),
                });
            }
            if e.damping.iter().any(|v| *v != 0.0) {
                diss.push(EnergyShare {
                    name: e.name.clone(),
                    kind: e.kind.into(),
                    fraction: e.quadratic(&e.damping, dv),
                });
            }
        }
        normalise(&mut strain);
        normalise(&mut diss);
        (kin, strain, diss)
    }
}

/// Divide by the sum (fractions sum to 1); all zero when the total vanishes (rigid modes).
fn normalise(v: &mut [EnergyShare]) {
    let total: f64 = v.iter().map(|e| e.fraction).sum();
    let scale: f64 = v.iter().map(|e| e.fraction.abs()).sum();
    for e in v.iter_mut() {
        e.fraction = if total.abs() > 1e-12 * scale && total != 0.0 {
            e.fraction / total
        } else {
            0.0
        };
    }
}

pub(crate) fn mat_vec(a: &Mat<f64>, x: &[C64]) -> Vec<C64> {
    // real and imaginary parts as the two columns of one real product: faer's blocked
    // kernel instead of n^2 bounds-checked reads (the energies of every mode need this)
    let xr = Mat::from_fn(x.len(), 2, |i, c| if c == 0 { x[i].re } else { x[i].im });
    let y = a * &xr;
    (0..y.nrows())
        .map(|i| C64::new(y[(i, 0)], y[(i, 1)]))
        .collect()
}

fn vec3(x: &[C64], o: usize) -> Vector3<C64> {
    Vector3::new(x[o], x[o + 1], x[o + 2])
}

fn dot3(a: &Vector3<f64>, v: &Vector3<C64>) -> C64 {
    v[0] * a[0] + v[1] * a[1] + v[2] * a[2]
}

/// `Re(v^H M v)`.
fn quad3(m: &Matrix3<f64>, v: &Vector3<C64>) -> f64 {
    let mut s = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            s += m[(i, j)] * (v[i].conj() * v[j]).re;
        }
    }
    s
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
