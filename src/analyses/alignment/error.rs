//! Errors of the alignment analyses: which item of the line is invalid, which option of the
//! offset optimisation, and the failures of the solutions.

use crate::analyses::tmm::TmmError;

/// Errors of the alignment analyses.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AlignmentError {
    /// The line description is invalid.
    #[error("shaft line: {0}")]
    InvalidLine(LineProblem),
    /// The static solution failed (e.g. a mechanism: fewer than two supports).
    #[error(transparent)]
    Tmm(#[from] TmmError),
    /// A section or material is invalid.
    #[error(transparent)]
    Fe(#[from] crate::fe::FeError),
    /// The gear-coupling misalignment iteration did not converge.
    #[error("gear-coupling misalignment iteration did not converge in {0} iterations")]
    NoConvergence(usize),
    /// The offset optimisation found no feasible or optimal point.
    #[error("offset optimisation: {0}")]
    Optimisation(OptimisationProblem),
}

/// What is wrong with a shaft line, naming the item.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LineProblem {
    /// The line has no segments.
    #[error("no segments")]
    NoSegments,
    /// A segment ends at or before the previous station.
    #[error("segment {index} does not advance from the previous station")]
    SegmentOrder {
        /// index of the segment
        index: usize,
    },
    /// A bearing lies outside the line.
    #[error("bearing '{name}' at x = {x} lies outside the line")]
    BearingOutside {
        /// the bearing
        name: String,
        /// its station (m)
        x: f64,
    },
    /// A bearing offset or thermal rise is not finite.
    #[error("bearing '{name}': offsets must be finite")]
    BearingOffsets {
        /// the bearing
        name: String,
    },
    /// A bearing stiffness is not finite and positive.
    #[error("bearing '{name}': stiffness must be finite and > 0")]
    BearingStiffness {
        /// the bearing
        name: String,
        /// its stiffness (N/m)
        stiffness: f64,
    },
    /// A clamped bearing also has a stiffness (a clamp is rigid).
    #[error("bearing '{name}': a clamp is rigid; it cannot also have a stiffness")]
    ClampStiffness {
        /// the bearing
        name: String,
    },
    /// A coupling lies outside the line.
    #[error("coupling '{name}' at x = {x} lies outside the line")]
    CouplingOutside {
        /// the coupling
        name: String,
        /// its station (m)
        x: f64,
    },
    /// A gear coupling's bending stiffness is negative or not finite.
    #[error("coupling '{name}': bending stiffness must be >= 0")]
    BendingStiffness {
        /// the coupling
        name: String,
        /// its bending stiffness (N m/rad)
        stiffness: f64,
    },
    /// A gear coupling's Mancuso parameters are invalid.
    #[error("{reason}")]
    Mancuso {
        /// the coupling
        coupling: String,
        /// what is wrong (from the parameters' own check)
        reason: crate::model::ElementError,
    },
    /// A gear coupling's transmitted torque is not finite.
    #[error("coupling '{name}': torque must be finite")]
    Torque {
        /// the coupling
        name: String,
    },
    /// A flange's equivalent segment extends beyond the line.
    #[error("flange '{name}' extends beyond the line")]
    FlangeOutside {
        /// the flange
        name: String,
    },
    /// A lumped weight is outside the line or not finite.
    #[error("weight '{name}' is outside the line or not finite")]
    Weight {
        /// the weight
        name: String,
        /// its station (m)
        x: f64,
        /// its value (N)
        weight: f64,
    },
    /// Gravity is negative or not finite.
    #[error("gravity must be finite and >= 0")]
    Gravity {
        /// the value given (m/s^2)
        gravity: f64,
    },
}

/// Why the offset optimisation has no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OptimisationProblem {
    /// No adjustable bearing, or an index beyond the bearings.
    #[error("adjustable bearings must be valid indices, at least one")]
    Adjustable {
        /// the indices given
        adjustable: Vec<usize>,
        /// number of bearings
        bearings: usize,
    },
    /// The regularisation is not positive or the minimum reaction not finite.
    #[error("regularisation must be > 0 and the minimum reaction finite")]
    Weights {
        /// the regularisation weight
        regularisation: f64,
        /// the minimum reaction (N)
        min_reaction: f64,
    },
    /// The explicit targets do not match the bearings.
    #[error("{targets} targets for {bearings} bearings")]
    TargetCount {
        /// targets given
        targets: usize,
        /// bearings of the line
        bearings: usize,
    },
    /// The KKT system of an active set is singular.
    #[error("singular KKT system")]
    SingularKkt,
    /// The active set kept changing.
    #[error("the active-set iteration did not settle")]
    NotSettled {
        /// active-set iterations done
        iterations: usize,
    },
    /// A reaction ends below the minimum at the optimum.
    #[error("bearing {name} ends below the minimum reaction ({reaction} N): no feasible offsets")]
    Infeasible {
        /// the bearing
        name: String,
        /// its reaction (N)
        reaction: f64,
    },
}
