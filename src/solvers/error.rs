//! Errors of the solvers: a failed solve, with the time, iteration, residual and the
//! equations responsible.

/// One contributor to a residual, for diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct Contributor {
    /// Body, node or element name and the equation, e.g. `"body HSP_R dof ry"`.
    pub equation: String,
    /// Scaled residual or increment magnitude.
    pub value: f64,
}

impl std::fmt::Display for Contributor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({:.3e})", self.equation, self.value)
    }
}

fn list(c: &[Contributor]) -> String {
    c.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// A solver failure, with the time, iteration, residual and the equations responsible.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SolveError {
    /// Newton did not converge.
    #[error("Newton did not converge at t = {t:.6} s after {iterations} iterations (scaled residual {residual:.3e}); largest: {}; hint: {hint}", list(.worst))]
    NewtonDiverged {
        /// Time (s).
        t: f64,
        /// Iterations done.
        iterations: usize,
        /// Final scaled residual norm.
        residual: f64,
        /// Equations with the largest scaled residuals.
        worst: Vec<Contributor>,
        /// What to try.
        hint: String,
    },
    /// The iteration matrix is singular.
    #[error("singular system at t = {t:.6} s (iteration {iteration}): {equation}; hint: {hint}")]
    Singular {
        /// Time (s).
        t: f64,
        /// Newton iteration.
        iteration: usize,
        /// The equation or unknown where elimination failed.
        equation: String,
        /// What to try.
        hint: String,
    },
    /// A residual or state became NaN or infinite.
    #[error("non-finite value at t = {t:.6} s (iteration {iteration}) in {equation}; hint: {hint}")]
    NotFinite {
        /// Time (s).
        t: f64,
        /// Newton iteration.
        iteration: usize,
        /// Where: the element whose force or constraint residual is NaN or infinite.
        equation: String,
        /// What to check.
        hint: String,
    },
    /// The adaptive step size fell below its minimum.
    #[error("step size {h:.3e} s fell below the minimum {h_min:.3e} s at t = {t:.6} s after {iterations} Newton iterations in the last try (scaled error {residual:.3e}); largest: {}; hint: {hint}", list(.worst))]
    StepSizeUnderflow {
        /// Time (s).
        t: f64,
        /// Last step size tried.
        h: f64,
        /// Minimum allowed.
        h_min: f64,
        /// Newton iterations of the last try.
        iterations: usize,
        /// Scaled residual (Newton failure) or local error estimate (rejection) of the
        /// last try.
        residual: f64,
        /// Equations with the largest error estimates.
        worst: Vec<Contributor>,
        /// What to try.
        hint: String,
    },
    /// Invalid solver options.
    #[error("invalid solver options: {0}")]
    InvalidOptions(String),
    /// A steady state could not be determined.
    #[error("steady state not found: {reason}")]
    SteadyStateNotFound {
        /// Why.
        reason: String,
    },
}
