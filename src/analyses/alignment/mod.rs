//! Shaft alignment (the couplings paper, "Modeling of Shaft Couplings for Alignment and
//! Vibration Calculations": "Shafting system calculations" and "Modeling of flange / gear
//! couplings", Figs. 21-26): a shaft line on bearings with vertical and horizontal offsets
//! in the cold and hot states, its bearing reactions, the reaction influence-coefficient
//! matrix, deflection, slope, moment and shear lines, gear couplings as moment releases
//! with a lumped bending spring and Mancuso's moments (solved iteratively, as the paper
//! describes), rigid flanges as equivalent segments (Fig. 21), fluid couplings as
//! separations, and the optimisation of bearing offsets towards target reactions with
//! every reaction positive.
//!
//! The line is described in `line` ([`ShaftLine`]), its chain per plane built in `chain`,
//! solved in `solution` (with the Mancuso iteration in `mancuso`), the offsets optimised
//! in `optimise`.
//!
//! The static solution of each plane is the exact transfer-matrix solution at 0 Hz
//! ([`crate::analyses::tmm`]): piecewise-uniform Timoshenko (or Euler-Bernoulli) beams
//! under their weight, bearings as supports with prescribed offsets (or springs), point
//! weights. Offsets and displacements are positive up (vertical plane) or towards +y
//! (horizontal plane); reactions are the forces the bearings exert on the shaft, positive
//! up: under gravity a bearing that carries load has a positive reaction.
//!
//! ```
//! use driveline::analyses::alignment::{Bearing, ShaftLine, Condition};
//! use driveline::fe::Material;
//! // a 3 m solid shaft of 100 mm on three bearings, straight
//! let mut line = ShaftLine::new(0.0, Material::steel());
//! line.segment(3.0, 0.1, 0.0);
//! for (i, x) in [0.0, 1.5, 3.0].iter().enumerate() {
//!     line.bearings.push(Bearing::rigid(&format!("B{i}"), *x));
//! }
//! let r = line.solve(Condition::Cold).unwrap();
//! let w = 7850.0 * std::f64::consts::PI * 0.0025 * 3.0 * 9.81; // weight, N
//! let sum: f64 = r.vertical.reactions.iter().map(|b| b.reaction).sum();
//! assert!((sum - w).abs() < 1e-9 * w);
//! assert!((r.vertical.reactions[1].reaction / (0.625 * w) - 1.0).abs() < 1e-3); // 5wL/4
//! ```

mod chain;
mod error;
mod line;
mod mancuso;
mod optimise;
mod solution;

pub use error::{AlignmentError, LineProblem, OptimisationProblem};
pub use line::{Bearing, Condition, Coupling, CouplingKind, LineSegment, Plane, ShaftLine};
pub use optimise::{OptimiseOptions, OptimisedOffsets, ReactionTargets, optimise_offsets};
pub use solution::{AlignmentReport, CouplingState, LinePoint, PlaneSolution, Reaction};
