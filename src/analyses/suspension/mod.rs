//! Resilient suspension of a rigid body on cylindrical isolators (the reduction-gear paper:
//! M. Codda, P. Fanghella, R. Iaccarino, "Optimal synthesis of an elastic suspension system
//! for a marine reduction gear by multibody modelling", section 6).
//!
//! Two levels:
//! - **general**: any number of [`Isolator`]s at any positions and axis orientations under a
//!   rigid body of given mass and full inertia tensor; the coupled 6x6 stiffness and damping
//!   about the centre of mass, undamped modes (generalized eigenproblem `K phi = w^2 M phi`)
//!   and damped complex modes (state space);
//! - **the paper's layout**: the 8-variable [`SuspensionDesign`] (`K_a, K_r, x_A, y_A, z_A,
//!   x_B, y_B, z_B`) with its Table 2 bounds, the closed-form stiffness totals of eq. 1, the
//!   six uncoupled frequencies, and the Table 3 designs.
//!
//! Frame: body frame at the centre of mass (CM), axes parallel to the global frame of
//! `docs/reference-gearbox.md` (x along the shaft line, z up). Coordinates of the 6x6 matrices:
//! `[ux, uy, uz, rx, ry, rz]` (CM translation, small rotations).
//!
//! ```
//! use driveline::analyses::suspension::{SuspensionDesign, RigidBodyInertia, undamped_modes};
//! let d = SuspensionDesign::table3_iteration0();
//! let k = d.stiffness_totals();                       // the paper's eq. 1
//! let iso = d.isolators(1e-3).unwrap();               // D = 1e-3 s * K
//! let kk = driveline::analyses::suspension::stiffness_matrix(&iso);
//! assert!((kk[(3, 3)] - k[3]).abs() < 1e-6 * k[3]);    // eq. 1 is the diagonal
//! let body = RigidBodyInertia::diagonal(86_000.0, [3.16e3, 1.0e5, 1.0e5]).unwrap();
//! let modes = undamped_modes(&iso, &body).unwrap();
//! assert_eq!(modes.len(), 6);
//! ```

mod design;
mod error;
mod isolator;
mod modes;

pub use design::{
    DESIGN_BOUNDS, DESIGN_VARIABLES, REFERENCE_DAMPING_TIME, SuspensionDesign, TABLE3_F_RX_HZ,
    table3_jxx,
};
pub use error::{InertiaProblem, IsolatorProblem, SuspensionError};
pub use isolator::{Isolator, damping_matrix, stiffness_matrix};
pub use modes::{DampedMode, Mode, RigidBodyInertia, damped_modes, undamped_modes};
