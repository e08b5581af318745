#![warn(missing_docs)]
//! # Beam finite elements, Craig-Bampton reduction, Matrix Market I/O
//!
//! Self-contained: this module knows nothing of the multibody system. The flow is
//!
//! 1. describe a model: [`BeamModel`] (nodes, Timoshenko beams, point masses, springs,
//!    fixed DOFs, gravity), by hand or meshed from a [`ShaftLineSpec`];
//! 2. [`BeamModel::assemble`] into an [`FeSystem`] (sparse K, M, G with a DOF map), or import
//!    one from Matrix Market files ([`matrix_market`]);
//! 3. analyse: [`solve_static`] (reactions), [`modes`] (lowest eigenpairs, dense or sparse
//!    block shift-invert Lanczos), [`whirl()`] (gyroscopic forward/backward whirl);
//! 4. reduce: [`reduce`] (Craig-Bampton) into a [`ReducedModel`] with dense reduced M, K,
//!    G, C, gravity load, interface-node coordinate map, and recovery of full displacements,
//!    section forces and stresses.
//!
//! ## Conventions
//! SI units. Beam nodes have 6 DOFs in the global frame, `[ux, uy, uz, rx, ry, rz]` (small
//! rotations); global DOF = 6 node + local. Equation of motion
//! `M q'' + (C + Omega G) q' + K q = f`, Omega the spin about the spin axis (+x by default);
//! a disk with polar inertia Ip has G[ry, rz] = +Ip, G[rz, ry] = -Ip.
//!
//! ## Example: build the reference line, reduce it, get frequencies
//! ```
//! use driveline::fe;
//! use driveline::reference::shaft_line;
//! let system = shaft_line::shaft_line().assemble()?;
//! assert_eq!(system.n_dofs(), 2622);
//! let reduced = fe::reduce(&system, &shaft_line::interface_nodes(), &shaft_line::paper_options())?;
//! assert_eq!(reduced.n(), 90);
//! // supported line (bearings fixed in the reduced model), lowest frequencies in Hz
//! let fixed = shaft_line::support_coordinates(&reduced)?;
//! let (lambda, _shapes) = reduced.modes(&fixed, 4)?;
//! let hz: Vec<f64> = lambda.iter().map(|&l| fe::lambda_to_hz(l)).collect();
//! assert!(hz[0] > 1.0 && hz[0] < 20.0);
//! # Ok::<(), fe::FeError>(())
//! ```

pub mod beam;
pub mod craig_bampton;
pub mod dof_map;
pub mod eigen;
pub mod error;
pub mod exchange;
pub mod forces;
pub mod material;
pub mod matrix_market;
pub mod mesh;
pub mod model;
pub mod reduced;
pub mod section;
pub mod sparse;
pub mod statics;
pub mod system;
pub mod whirl;

pub use beam::{ShearModel, beam_local_gyroscopic, beam_local_mass, beam_local_stiffness};
pub use craig_bampton::{Damping, ModeSelection, ReductionOptions, ReductionWarning, reduce};
pub use eigen::{EigenMethod, EigenOptions, Modes, count_below, hz_to_lambda, lambda_to_hz, modes};
pub use error::{
    DofConflict, ElementProblem, FeError, FeResult, InputProblem, SectionProblem, ShaftLineProblem,
};
pub use forces::{SectionForces, SectionResult, Stresses, section_forces};
pub use material::Material;
pub use mesh::{Segment, ShaftLineSpec};
pub use model::{BeamElement, BeamModel, DofMask, NodalSpring, Node, NodeRef, PointMass};
pub use reduced::{Basis, InterfaceNode, ReducedModel};
pub use section::{GeneralSection, Section, SectionShape};
pub use statics::{StaticSolution, solve_static};
pub use system::{DofId, FeNode, FeSystem};
pub use whirl::{Whirl, WhirlDirection, whirl};
