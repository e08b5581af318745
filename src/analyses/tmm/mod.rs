//! Transfer-matrix method (the couplings paper, "Modeling of Shaft Couplings for Alignment
//! and Vibration Calculations": "Transfer Matrices", Figs. 15-20, eq. 4-6) for axial,
//! torsional and bending vibration of shaft lines with lumped couplings, supports and
//! geared branches.
//!
//! A [`Chain`] is a start boundary, a list of [`Item`]s (uniform [`Field`]s, lumped
//! [`Point`]s, named stations, geared [`Branch`]es) and an end boundary. The state after the
//! whole chain is `s_n = T_n s_0` with `T_n = F_n P_{n-1} ... P_1 F_1` (eq. 4-5) and
//! `P = I + D` (eq. 6).
//!
//! # Intermediate conditions without loss of precision
//! Rigid supports, pure moment releases, separations and branches add unknowns (a
//! reaction, a slope jump, the far side's state, a branch torque) and conditions (zero
//! deflection, zero moment, ...). The state is carried as `s = S u + s_p` over the current
//! unknowns `u` (and a particular part `s_p` for loads and support offsets); every
//! condition is eliminated as soon as it appears by pivoting on its largest coefficient,
//! and in bending the columns of `S` are re-orthonormalised after every field step (the
//! growing `cosh` solutions otherwise swamp the decaying ones on long lines, the classical
//! weakness of the method). Each elimination or change of basis multiplies the boundary
//! determinant by a known factor whose sign is tracked, so [`determinant`] keeps the sign
//! of the true boundary determinant and its zeros, with no poles (no branch is ever
//! divided out).
//!
//! # Free vibration that misses no root
//! [`free_vibration`] brackets sign changes of the determinant on a frequency grid, refines
//! each by bisection, and checks the result against the Sturm count (negative pivots of
//! `K - lambda M`) of an independent finite-element model of the same chain, meshed finely
//! enough to be an accurate upper bound: between consecutive roots, and at the top of the
//! band, the counts must agree; an interval that holds more FE eigenvalues than roots is
//! searched again on a finer grid (and for touching double roots), and if roots are still
//! missing the call fails with [`TmmError::MissedRoots`] instead of returning a short list.
//!
//! ```
//! use driveline::analyses::tmm::{Boundary, Chain, Field, FreeVibrationOptions, Motion, free_vibration};
//! // steel shaft 1 m, fixed-free: f_n = (2n - 1) c / 4L with c = sqrt(G / rho)
//! let (g, rho, d) = (80.8e9_f64, 7850.0_f64, 0.05_f64);
//! let ip = std::f64::consts::PI * d.powi(4) / 32.0;
//! let chain = Chain::new(Motion::Torsional, Boundary::Fixed)
//!     .field(Field::Shaft { length: 1.0, gj: g * ip, inertia_per_length: rho * ip })
//!     .end(Boundary::Free);
//! let fv = free_vibration(&chain, &FreeVibrationOptions::up_to(5000.0)).unwrap();
//! let c = (g / rho).sqrt();
//! assert!((fv.modes[0].frequency_hz / (c / 4.0) - 1.0).abs() < 1e-10);
//! assert!(fv.check.unwrap().passed);
//! ```

mod chain;
mod check;
pub mod couplings;
mod error;
pub mod from_spec;
pub mod matrices;
mod propagate;
mod response;
mod search;
mod validate;

pub use chain::{BeamField, Boundary, Branch, Chain, Field, Item, Motion, Point, Spring};
pub use error::{Bound, ItemPath, ItemProblem, OptionProblem, TmmError};
pub use response::{
    Response, ResponseOptions, StationKind, StationState, determinant, forced_response, mode_shape,
};
pub use search::{
    FreeVibration, FreeVibrationOptions, RootCheck, TmmMode, band_for_modes, free_vibration,
};

/// Complex scalar of the frequency-domain analyses.
pub type C64 = nalgebra::Complex<f64>;
