//! Errors of the suspension analyses, naming the isolator, the value or the failed step.

/// Errors of the suspension analyses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SuspensionError {
    /// An isolator input is invalid.
    #[error("invalid isolator {index}: {why}")]
    InvalidIsolator {
        /// position in the list
        index: usize,
        /// what is wrong
        why: IsolatorProblem,
    },
    /// The mass or inertia is invalid (not finite, not positive definite).
    #[error("invalid rigid-body inertia: {0}")]
    InvalidInertia(InertiaProblem),
    /// A design variable is outside the paper's Table 2 bounds.
    #[error(
        "design variable {name} = {value} is outside [{min}, {max}] (the reduction-gear paper, Table 2)"
    )]
    OutOfBounds {
        /// variable name
        name: &'static str,
        /// its value
        value: f64,
        /// lower bound
        min: f64,
        /// upper bound
        max: f64,
    },
    /// A design vector has non-finite entries.
    #[error("invalid design: non-finite design vector {design:?}")]
    InvalidDesign {
        /// the design vector `[K_a, K_r, x_A, y_A, z_A, x_B, y_B, z_B]`
        design: [f64; 8],
    },
    /// The eigenvalue solver failed.
    #[error("eigenvalue problem failed: {problem}")]
    Eigen {
        /// what failed
        problem: &'static str,
    },
}

/// What is wrong with an isolator.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IsolatorProblem {
    /// The position or the axis has a non-finite component.
    #[error("position and axis must be finite")]
    NotFinite,
    /// The axis is not a unit vector.
    #[error("axis must be a unit vector (norm {norm})")]
    Axis {
        /// the axis' norm
        norm: f64,
    },
    /// A stiffness or damping is negative or not finite.
    #[error("{what} must be finite and >= 0, got {value}")]
    Coefficient {
        /// `k_axial`, `k_radial`, `c_axial` or `c_radial`
        what: &'static str,
        /// its value
        value: f64,
    },
}

/// What is wrong with a rigid body's mass or inertia.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InertiaProblem {
    /// The mass is not finite and positive.
    #[error("mass must be finite and positive, got {mass}")]
    Mass {
        /// the mass, kg
        mass: f64,
    },
    /// The inertia tensor has a non-finite entry or is not symmetric.
    #[error("inertia must be finite and symmetric")]
    NotSymmetric,
    /// The inertia tensor is not positive definite.
    #[error("inertia must be positive definite")]
    NotPositiveDefinite,
    /// The 6x6 mass matrix has no Cholesky factor.
    #[error("mass matrix not positive definite")]
    MassMatrix,
    /// The 6x6 mass matrix cannot be inverted.
    #[error("singular mass matrix")]
    SingularMassMatrix,
    /// A mass or principal inertia of the uncoupled frequencies is not finite and positive.
    #[error("mass and inertias must be finite and positive, got {values:?}")]
    Uncoupled {
        /// `[m, m, m, Jxx, Jyy, Jzz]`
        values: [f64; 6],
    },
}
