//! Frequency response to harmonic forces and torques at markers, by direct solution of the
//! complex linear system at each frequency (no time integration).
//!
//! # Equations
//! With the loads `f(t) = Re(F e^{i w t})` and the response `dq(t) = Re(Q e^{i w t})`, the
//! linearised equations of [`crate::solvers::linearize`] (`dv = dq' - W dq`) give
//!
//! `[K - C W + i w (C - M W) - w^2 M] Q + B^T L = F`, `B Q = 0`,
//!
//! solved either in the DOF space with the multipliers (sparse complex LU in the model's
//! pattern, symbolic analysis once; constraint rows scaled to the size of the dynamic
//! stiffness) or in the null-space coordinates, `(K_r + i w C_r - w^2 M_r) Y = N^T F`,
//! `Q = N Y` (dense LU). Both are exact for the linear model; they agree to round-off.
//!
//! # Responses
//! A response is a linear functional of the state, `y = g_q . dq + g_v . dv`, hence
//! `Y = (g_q + (i w - W)^T g_v) . Q`: a body DOF, the displacement or rotation of a marker
//! along a direction, or any element output that is linear in the state at the reference
//! (bushing forces and deflections, mesh force, ...), whose gradients come from central
//! differences of [`Model::element_outputs`] about the reference state.
//!
//! Marker axes (for load and response directions in [`LoadFrame::Marker`]) are taken at
//! the reference configuration. On a spinning body a load fixed in the body's axes appears
//! at `w +- Omega` in fixed axes; give such loads in global axes at the shifted frequency.
//!
//! # Example: the pinion bearing's force under a harmonic torque on the pinion
//! ```
//! use driveline::elements::loads::LoadFrame;
//! use driveline::reference::GearPair;
//! use driveline::solvers::frequency_response::{
//!     FrfOptions, HarmonicLoad, Response, linear_grid,
//! };
//! use driveline::solvers::linearize::{LinearizeOptions};
//! use driveline::model::State;
//!
//! let model = GearPair::benchmark().builder().compile().unwrap();
//! let lin = LinearizeOptions::default().linearize(&model, &model.params(), &State::initial(&model)).unwrap();
//! let load = HarmonicLoad::torque("pinion", [1.0, 0.0, 0.0], LoadFrame::Global);
//! let out = Response::element("pinion_fore_bearing", "force_z_n");
//! let frf = FrfOptions::default().response(&model, &lin, &[load], &[out], &linear_grid(10.0, 2000.0, 50)).unwrap();
//! assert_eq!(frf.responses[0].magnitude.len(), 50);
//! assert!(frf.responses[0].magnitude.iter().all(|m| m.is_finite()));
//! ```

mod excitation;

pub use excitation::load_vector;
use excitation::{Gradient, response_gradient};

use crate::elements::loads::LoadFrame;
use crate::model::Model;
use crate::solvers::linearize::{LinearError, LinearModel};
use crate::solvers::modal::complex_serde;
use faer::linalg::solvers::{Solve, SolveLstsq};
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Mat, c64};
use nalgebra::Complex;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

type C64 = Complex<f64>;

/// Force or torque.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LoadKind {
    /// A force (N) at the marker's origin.
    Force,
    /// A torque (N m) on the marker's body.
    Torque,
}

/// A harmonic load `amplitude cos(w t + phase)` along `direction` at a marker.
#[derive(Clone, Debug, PartialEq)]
pub struct HarmonicLoad {
    /// Marker name (on a body).
    pub marker: String,
    /// Force or torque.
    pub kind: LoadKind,
    /// Direction (normalised on use).
    pub direction: [f64; 3],
    /// Axes of `direction`.
    pub frame: LoadFrame,
    /// Amplitude (N or N m).
    pub amplitude: f64,
    /// Phase (rad).
    pub phase_rad: f64,
}

impl HarmonicLoad {
    /// A unit force along `direction` at `marker`.
    pub fn force(marker: &str, direction: [f64; 3], frame: LoadFrame) -> Self {
        Self {
            marker: marker.into(),
            kind: LoadKind::Force,
            direction,
            frame,
            amplitude: 1.0,
            phase_rad: 0.0,
        }
    }
    /// A unit torque about `direction` on the body of `marker`.
    pub fn torque(marker: &str, direction: [f64; 3], frame: LoadFrame) -> Self {
        Self {
            kind: LoadKind::Torque,
            ..Self::force(marker, direction, frame)
        }
    }
    /// With amplitude `a` (N or N m).
    pub fn amplitude(mut self, a: f64) -> Self {
        self.amplitude = a;
        self
    }
    /// With phase `p` (rad).
    pub fn phase(mut self, p: f64) -> Self {
        self.phase_rad = p;
        self
    }
}

/// A response quantity.
#[derive(Clone, Debug, PartialEq)]
pub enum Response {
    /// DOF `dof` (0..6: x, y, z, rx, ry, rz for bodies) of node `node` (m or rad).
    Dof {
        /// Body or node name.
        node: String,
        /// DOF index within the node.
        dof: usize,
    },
    /// Displacement of a marker's origin along a direction (m).
    Displacement {
        /// Marker.
        marker: String,
        /// Direction.
        direction: [f64; 3],
        /// Axes of the direction.
        frame: LoadFrame,
    },
    /// Rotation of a marker's body about a direction (rad).
    Rotation {
        /// Marker.
        marker: String,
        /// Direction.
        direction: [f64; 3],
        /// Axes of the direction.
        frame: LoadFrame,
    },
    /// An element output (see [`Model::element_outputs`]), linearised about the reference.
    ElementOutput {
        /// Element.
        element: String,
        /// Output name, e.g. `"force_y_n"`.
        quantity: String,
    },
}

impl Response {
    /// DOF `dof` of body `node`.
    pub fn dof(node: &str, dof: usize) -> Self {
        Self::Dof {
            node: node.into(),
            dof,
        }
    }
    /// Output `quantity` of `element`.
    pub fn element(element: &str, quantity: &str) -> Self {
        Self::ElementOutput {
            element: element.into(),
            quantity: quantity.into(),
        }
    }
    /// Displacement of `marker` along `direction` (global axes).
    pub fn displacement(marker: &str, direction: [f64; 3]) -> Self {
        Self::Displacement {
            marker: marker.into(),
            direction,
            frame: LoadFrame::Global,
        }
    }
}

/// How to solve the complex system.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrfMethod {
    /// Sparse LU in the DOF space with the multipliers.
    #[default]
    Sparse,
    /// Dense LU in the null-space coordinates.
    Dense,
}

/// Options of the frequency response.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrfOptions {
    /// Solver.
    pub method: FrfMethod,
    /// Central-difference step of element outputs in positions (m or rad).
    pub position_step: f64,
    /// Central-difference step in velocities (m/s or rad/s).
    pub velocity_step: f64,
}

impl Default for FrfOptions {
    fn default() -> Self {
        // Truncation ~h^2 (relative 1e-12 for O(1) nonlinearity scales), round-off
        // eps |y| / h: 2e-5 N/m on a 1e5 N bearing load, negligible next to 1e9 N/m.
        Self {
            method: FrfMethod::Sparse,
            position_step: 1e-6,
            velocity_step: 1e-4,
        }
    }
}

/// One response over the frequencies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ResponseCurve {
    /// Description, e.g. `"body gear dof y"` or `"gear_fore_bearing force_z_n"`.
    pub name: String,
    /// Complex amplitude at each frequency (`[re, im]` in JSON): `y(t) = Re(Y e^{i w t})`.
    #[serde(with = "complex_serde::vec")]
    pub values: Vec<C64>,
    /// `|Y|`.
    pub magnitude: Vec<f64>,
    /// `arg Y` (degrees, -180..180): lag of the response behind the load's cosine.
    pub phase_deg: Vec<f64>,
    /// Why the response is exactly zero at every frequency, when it is (`None` otherwise).
    pub zero: Option<ZeroResponse>,
}

/// Why a response curve is exactly zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ZeroResponse {
    /// The output does not depend on positions, velocities or reactions to first order at
    /// the reference: identically zero for any load.
    NoStateDependence,
    /// The output depends on the state, but the load does not move what it depends on:
    /// at every frequency the value is 0 or round-off (below 1e-12 of its gradients times
    /// the largest unknowns of the solve), e.g. a load decoupled by symmetry.
    NotExcited,
}

impl ZeroResponse {
    /// A sentence for reports.
    pub fn describe(&self) -> &'static str {
        match self {
            Self::NoStateDependence => {
                "identically zero: the output does not depend on the state to first order"
            }
            Self::NotExcited => {
                "zero (to round-off) at every frequency: the load does not reach this output"
            }
        }
    }
}

/// Frequency responses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrequencyResponse {
    /// Frequencies (Hz).
    pub frequencies_hz: Vec<f64>,
    /// One curve per response, in request order.
    pub responses: Vec<ResponseCurve>,
}

/// `n` equally spaced frequencies from `from` to `to` (Hz).
pub fn linear_grid(from: f64, to: f64, n: usize) -> Vec<f64> {
    crate::solvers::campbell::CampbellOptions::rpm_range(from, to, n)
}

/// `n` logarithmically spaced frequencies from `from` to `to` (Hz, both > 0).
pub fn log_grid(from: f64, to: f64, n: usize) -> Vec<f64> {
    linear_grid(from.ln(), to.ln(), n)
        .into_iter()
        .map(f64::exp)
        .collect()
}

impl FrfOptions {
    /// Frequency response of `responses` to `loads` (acting together) at `frequencies_hz`,
    /// about the linearisation `lin` of `model`.
    pub fn response(
        &self,
        model: &Model,
        lin: &LinearModel,
        loads: &[HarmonicLoad],
        responses: &[Response],
        frequencies_hz: &[f64],
    ) -> Result<FrequencyResponse, LinearError> {
        frequency_response(model, lin, loads, responses, frequencies_hz, self)
    }
}

fn frequency_response(
    model: &Model,
    lin: &LinearModel,
    loads: &[HarmonicLoad],
    responses: &[Response],
    frequencies_hz: &[f64],
    opts: &FrfOptions,
) -> Result<FrequencyResponse, LinearError> {
    if model.n_dof() != lin.n_dof() || model.n_multipliers() != lin.n_constraints() {
        return Err(LinearError::StateMismatch(
            "the linear model was not made from this model".into(),
        ));
    }
    if frequencies_hz.iter().any(|f| !(f.is_finite() && *f >= 0.0)) {
        return Err(LinearError::InvalidInput(
            "frequencies must be finite and >= 0 Hz".into(),
        ));
    }
    if !(opts.position_step > 0.0 && opts.velocity_step > 0.0) {
        return Err(LinearError::InvalidInput(
            "finite-difference steps must be > 0".into(),
        ));
    }
    let f = load_vector(model, lin, loads)?;
    let grads: Vec<Gradient> = responses
        .iter()
        .map(|r| response_gradient(model, lin, r, opts))
        .collect::<Result<_, _>>()?;
    // W^T g_v, so that Y = (g_q - W^T g_v + i w g_v) . Q + g_l . L
    let wt: Vec<Vec<f64>> = grads
        .iter()
        .map(|g| {
            let mut out = vec![0.0; g.gv.len()];
            for b in lin.spin_blocks() {
                let w = crate::math::rotation::skew(&b.omega);
                for i in 0..3 {
                    for j in 0..3 {
                        out[b.dof + j] += w[(i, j)] * g.gv[b.dof + i];
                    }
                }
            }
            out
        })
        .collect();
    let need_reactions = grads.iter().any(|g| g.gl.iter().any(|x| *x != 0.0));
    let mut solver = match opts.method {
        FrfMethod::Sparse => Solver::sparse(lin)?,
        FrfMethod::Dense => Solver::Dense(need_reactions.then(|| DenseReactions::new(lin))),
    };
    let mut curves: Vec<ResponseCurve> = grads
        .iter()
        .map(|g| ResponseCurve {
            name: g.name.clone(),
            values: Vec::with_capacity(frequencies_hz.len()),
            magnitude: Vec::with_capacity(frequencies_hz.len()),
            phase_deg: Vec::with_capacity(frequencies_hz.len()),
            zero: g.is_zero().then(|| ZeroResponse::NoStateDependence),
        })
        .collect();
    let mut cancelled = vec![true; curves.len()];
    for &fr in frequencies_hz {
        let w = 2.0 * PI * fr;
        let (q, l) = solver.solve(lin, &f, w, fr)?;
        let largest = |v: &[C64]| v.iter().map(|x| x.norm()).fold(0.0f64, f64::max);
        let (q_max, l_max) = (largest(&q), largest(&l));
        for ((c, (g, wtg)), cancels) in curves
            .iter_mut()
            .zip(grads.iter().zip(&wt))
            .zip(cancelled.iter_mut())
        {
            // y and its round-off scale, the gradients times the largest unknowns (the
            // solve's round-off is relative to those): a y below it is a cancellation
            // (an output the load does not reach), not a response
            let (mut y, mut terms) = (C64::new(0.0, 0.0), 0.0);
            for i in 0..q.len() {
                let gi = C64::new(g.gq[i] - wtg[i], w * g.gv[i]);
                if gi.re != 0.0 || gi.im != 0.0 {
                    y += gi * q[i];
                    terms += gi.norm() * q_max;
                }
            }
            for (gl, li) in g.gl.iter().zip(&l) {
                if *gl != 0.0 {
                    y += *li * *gl;
                    terms += gl.abs() * l_max;
                }
            }
            *cancels &= y.norm() <= ROUND_OFF * terms;
            c.values.push(y);
            c.magnitude.push(y.norm());
            c.phase_deg.push(y.arg().to_degrees());
        }
    }
    for (c, cancels) in curves.iter_mut().zip(cancelled) {
        if c.zero.is_none() && cancels {
            c.zero = Some(ZeroResponse::NotExcited);
        }
    }
    Ok(FrequencyResponse {
        frequencies_hz: frequencies_hz.to_vec(),
        responses: curves,
    })
}

/// Relative size of a response below which it is round-off of the solve (gradients times
/// the largest unknowns): 1e-12, some 5000 unit round-offs.
const ROUND_OFF: f64 = 1e-12;

/// A solution amplifying the load by more than 1e12 relative to the dynamic stiffness scale
/// `sigma` is round-off on an exactly singular system (an undamped resonance, or a rigid
/// mode at 0 Hz): a real resonance with damping ratio zeta amplifies by ~1 / (2 zeta).
/// Returns the DOF with the largest response on failure.
fn check_amplification(q: &[C64], f: &[C64], sigma: f64) -> Result<(), usize> {
    let fmax = f.iter().map(|v| v.norm()).fold(0.0f64, f64::max);
    let (imax, qmax) = q
        .iter()
        .enumerate()
        .map(|(i, v)| (i, v.norm()))
        .fold((0, 0.0f64), |a, b| if b.1 > a.1 { b } else { a });
    if fmax > 0.0 && qmax * sigma > 1e12 * fmax {
        return Err(imax);
    }
    Ok(())
}

/// The complex solver: sparse bordered system or dense reduced one (with what it needs to
/// recover the reactions, when a response asks for them).
enum Solver {
    Sparse(Box<SparseSolver>),
    Dense(Option<DenseReactions>),
}

/// The reactions of the dense reduced solution: `B^T L = F - Z Q` solved in the least-squares
/// sense (exact for a consistent system: the residual of the dynamics lies in the range of
/// `B^T` once `N^T (F - Z Q) = 0`), by a column-pivoted QR of `B^T`.
struct DenseReactions {
    qr: faer::linalg::solvers::ColPivQr<f64>,
    mass: Mat<f64>,
    damping: Mat<f64>,
    stiffness: Mat<f64>,
}

impl DenseReactions {
    fn new(lin: &LinearModel) -> Self {
        Self {
            qr: lin
                .constraint_jacobian()
                .transpose()
                .to_owned()
                .col_piv_qr(),
            mass: lin.mass().clone(),
            damping: lin.effective_damping(),
            stiffness: lin.effective_stiffness(),
        }
    }

    /// `L` for the solution `q` of load `f` at `w`.
    fn reactions(&self, f: &[C64], q: &[C64], w: f64) -> Vec<C64> {
        let n = q.len();
        let qm = Mat::from_fn(n, 2, |i, c| if c == 0 { q[i].re } else { q[i].im });
        // Z q with Z = K - w^2 M + i w C (real matrices on the (re, im) columns)
        let kq = &self.stiffness * &qm - (&self.mass * &qm) * faer::Scale(w * w);
        let cq = &self.damping * &qm;
        let r = Mat::from_fn(n, 2, |i, c| {
            if c == 0 {
                f[i].re - (kq[(i, 0)] - w * cq[(i, 1)])
            } else {
                f[i].im - (kq[(i, 1)] + w * cq[(i, 0)])
            }
        });
        let l = self.qr.solve_lstsq(&r);
        (0..l.nrows())
            .map(|i| C64::new(l[(i, 0)], l[(i, 1)]))
            .collect()
    }
}

struct SparseSolver {
    symbolic: SymbolicSparseColMat<usize>,
    lu: SymbolicLu<usize>,
    mass: Vec<f64>,
    damping: Vec<f64>,
    stiffness: Vec<f64>,
    constraint: Vec<f64>,
    diag: Vec<usize>,
    n_dof: usize,
}

impl Solver {
    fn sparse(lin: &LinearModel) -> Result<Self, LinearError> {
        let p = lin.pattern();
        let n = p.n();
        let n_dof = lin.n_dof();
        let symbolic = SymbolicSparseColMat::<usize>::new_checked(
            n,
            n,
            p.col_ptr().to_vec(),
            None,
            p.row_indices().to_vec(),
        );
        let lu = SymbolicLu::try_new(symbolic.as_ref())
            .map_err(|e| LinearError::Eigen(format!("sparse symbolic LU: {e:?}")))?;
        let mass = lin.sparse_values(lin.mass());
        let damping = lin.sparse_values(&lin.effective_damping());
        let stiffness = lin.sparse_values(&lin.effective_stiffness());
        let constraint = lin.sparse_constraint_values();
        let diag = (0..n_dof).filter_map(|i| p.index(i, i)).collect();
        Ok(Self::Sparse(Box::new(SparseSolver {
            symbolic,
            lu,
            mass,
            damping,
            stiffness,
            constraint,
            diag,
            n_dof,
        })))
    }

    /// `Q` (DOF space) and the reactions `L` (one per constraint equation; empty when the
    /// dense solver was not asked for them) at circular frequency `w`.
    fn solve(
        &mut self,
        lin: &LinearModel,
        f: &[C64],
        w: f64,
        hz: f64,
    ) -> Result<(Vec<C64>, Vec<C64>), LinearError> {
        let singular = |i: usize| LinearError::Singular {
            frequency_hz: hz,
            unknown: if i < lin.n_dof() {
                lin.dof_names()[i].clone()
            } else {
                lin.constraint_names()
                    .get(i - lin.n_dof())
                    .cloned()
                    .unwrap_or_default()
            },
        };
        match self {
            Solver::Sparse(s) => {
                // scale the constraint rows and columns to the size of the dynamic stiffness
                let sigma = s
                    .diag
                    .iter()
                    .map(|&k| (s.stiffness[k] - w * w * s.mass[k]).abs() + w * s.damping[k].abs())
                    .fold(0.0f64, f64::max)
                    .max(1.0);
                let vals: Vec<c64> = (0..s.mass.len())
                    .map(|k| {
                        c64::new(
                            s.stiffness[k] - w * w * s.mass[k] + sigma * s.constraint[k],
                            w * s.damping[k],
                        )
                    })
                    .collect();
                let a = SparseColMatRef::<usize, c64>::new(s.symbolic.as_ref(), &vals);
                let lu = Lu::try_new_with_symbolic(s.lu.clone(), a).map_err(|e| match e {
                    faer::sparse::linalg::LuError::SymbolicSingular { index } => singular(index),
                    _ => LinearError::InvalidInput("out of memory in the sparse LU".into()),
                })?;
                let n = s.symbolic.nrows();
                let mut rhs = Mat::<c64>::zeros(n, 1);
                for (i, fi) in f.iter().enumerate() {
                    rhs[(i, 0)] = *fi;
                }
                lu.solve_in_place(rhs.as_mut());
                if let Some(i) =
                    (0..n).find(|&i| !(rhs[(i, 0)].re.is_finite() && rhs[(i, 0)].im.is_finite()))
                {
                    return Err(singular(i));
                }
                let q: Vec<C64> = (0..s.n_dof).map(|i| rhs[(i, 0)]).collect();
                check_amplification(&q, f, sigma).map_err(singular)?;
                // the multiplier unknowns were scaled with the constraint columns
                let l = (s.n_dof..n).map(|i| rhs[(i, 0)] * sigma).collect();
                Ok((q, l))
            }
            Solver::Dense(reactions) => {
                let (m, c, k) = (
                    lin.reduced_mass(),
                    lin.reduced_damping(),
                    lin.reduced_stiffness(),
                );
                let nr = m.nrows();
                let d = Mat::<c64>::from_fn(nr, nr, |i, j| {
                    c64::new(k[(i, j)] - w * w * m[(i, j)], w * c[(i, j)])
                });
                let nsp = lin.null_space();
                let constrained = lin.constraint_rank() > 0;
                let mut rhs = Mat::<c64>::zeros(nr, 1);
                for r in 0..nr {
                    rhs[(r, 0)] = if constrained {
                        (0..f.len()).map(|i| f[i] * nsp[(i, r)]).sum()
                    } else {
                        f[r]
                    };
                }
                let y = d.partial_piv_lu().solve(&rhs);
                let yv: Vec<C64> = (0..nr).map(|i| y[(i, 0)]).collect();
                if let Some(i) = yv
                    .iter()
                    .position(|v| !(v.re.is_finite() && v.im.is_finite()))
                {
                    // the DOF that reduced coordinate i moves most
                    let dof = if constrained {
                        (0..nsp.nrows())
                            .max_by(|&a, &b| nsp[(a, i)].abs().total_cmp(&nsp[(b, i)].abs()))
                            .unwrap_or(0)
                    } else {
                        i
                    };
                    return Err(singular(dof));
                }
                let sigma = (0..nr)
                    .map(|i| (k[(i, i)] - w * w * m[(i, i)]).abs() + w * c[(i, i)].abs())
                    .fold(0.0f64, f64::max);
                let q = lin.expand(&yv);
                check_amplification(&q, f, sigma).map_err(singular)?;
                let l = match reactions {
                    Some(r) if constrained => r.reactions(f, &q, w),
                    _ => Vec::new(),
                };
                Ok((q, l))
            }
        }
    }
}
