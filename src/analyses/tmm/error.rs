//! Errors of the transfer-matrix analyses: what is wrong with which item of a chain, which
//! option is out of range, and the failures of the solutions.

use super::{Boundary, Motion};

/// Errors of the transfer-matrix analyses.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TmmError {
    /// An item has an invalid parameter or does not belong to the chain's motion.
    #[error("transfer-matrix chain, {item}: {why}")]
    InvalidItem {
        /// where in the chain (e.g. `item 3`, `item 1 / branch item 0`, `start boundary`)
        item: ItemPath,
        /// what is wrong
        why: ItemProblem,
    },
    /// Options are out of range.
    #[error("transfer-matrix options: {0}")]
    InvalidOptions(OptionProblem),
    /// The boundary matrix is singular at a forcing frequency (a natural frequency of the
    /// undamped chain) or the chain is a mechanism under static load.
    #[error(
        "the boundary matrix is singular at {frequency_hz} Hz (a natural frequency, or a mechanism under static load)"
    )]
    Singular {
        /// the frequency
        frequency_hz: f64,
    },
    /// The finite-element Sturm count finds more natural frequencies than the root search.
    #[error(
        "root search missed natural frequencies: {fe_count} FE eigenvalues but {found} TMM roots in ({low_hz}, {high_hz}) Hz"
    )]
    MissedRoots {
        /// lower end of the interval, Hz
        low_hz: f64,
        /// upper end of the interval, Hz
        high_hz: f64,
        /// eigenvalues of the checking FE model in it
        fe_count: usize,
        /// roots found in it
        found: usize,
    },
    /// The finite-element check failed.
    #[error(transparent)]
    Fe(#[from] crate::fe::FeError),
    /// The Sturm count of the finite-element check failed.
    #[error(transparent)]
    Eigen(#[from] crate::math::EigenError),
}

/// Where an item sits in a chain.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ItemPath {
    /// The condition at the start of the main chain.
    StartBoundary,
    /// The condition at the end of the main chain.
    EndBoundary,
    /// An item: its index in its chain, inside the branches at `branches` (indices of the
    /// branch items, outermost first; empty on the main chain).
    Item {
        /// branch items leading to the item's chain
        branches: Vec<usize>,
        /// index of the item in its chain
        index: usize,
    },
}

impl std::fmt::Display for ItemPath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ItemPath::StartBoundary => write!(f, "start boundary"),
            ItemPath::EndBoundary => write!(f, "end boundary"),
            ItemPath::Item { branches, index } => {
                for b in branches {
                    write!(f, "item {b} / branch ")?;
                }
                write!(f, "item {index}")
            }
        }
    }
}

/// A lower bound of a parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// `> 0`
    Positive,
    /// `>= 0`
    NonNegative,
}

impl std::fmt::Display for Bound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Bound::Positive => "> 0",
            Bound::NonNegative => ">= 0",
        })
    }
}

/// What is wrong with an item of a chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ItemProblem {
    /// A parameter is not finite or below its bound.
    #[error("{what} must be finite and {bound}, got {value}")]
    OutOfRange {
        /// the parameter (`length`, `EA`, `stiffness`, ...)
        what: &'static str,
        /// its value
        value: f64,
        /// its bound
        bound: Bound,
    },
    /// A load or offset is not finite.
    #[error("{what} is not finite")]
    NotFinite {
        /// the value (`distributed load`, `support offset`, `force`, `moment`)
        what: &'static str,
    },
    /// A boundary condition does not exist for the chain's motion.
    #[error("{boundary:?} does not apply to {motion:?} motion")]
    BoundaryMotion {
        /// the condition
        boundary: Boundary,
        /// the chain's motion
        motion: Motion,
    },
    /// A field of another motion.
    #[error("a {field:?} field in a {chain:?} chain")]
    FieldMotion {
        /// the field's motion
        field: Motion,
        /// the chain's motion
        chain: Motion,
    },
    /// A lumped element that does not exist for the chain's motion.
    #[error("{what} does not apply to {motion:?} motion")]
    PointMotion {
        /// the element (`this lumped element`, `a point moment`, ...)
        what: &'static str,
        /// the chain's motion
        motion: Motion,
    },
    /// An in-line spring with neither stiffness nor damping.
    #[error("an in-line spring needs stiffness or damping (use Separation for none)")]
    EmptySeries,
    /// A geared branch in a bending chain.
    #[error("branches apply to axial and torsional chains")]
    BranchInBending,
    /// A branch ratio that is zero or not finite.
    #[error("ratio must be finite and non-zero, got {ratio}")]
    BranchRatio {
        /// the ratio
        ratio: f64,
    },
    /// A branch's far-end condition that does not exist for the motion.
    #[error("branch end {boundary:?} does not apply")]
    BranchEnd {
        /// the condition
        boundary: Boundary,
    },
}

/// Which option of an analysis is out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OptionProblem {
    /// The forcing frequency.
    #[error("frequency must be finite and >= 0, got {frequency_hz}")]
    Frequency {
        /// the frequency, Hz
        frequency_hz: f64,
    },
    /// The sample spacing inside fields.
    #[error("sample spacing must be finite and > 0, got {spacing}")]
    SampleSpacing {
        /// the spacing, m
        spacing: f64,
    },
    /// The band of a free-vibration search.
    #[error("the band must satisfy 0 <= f_min < f_max, got ({f_min_hz}, {f_max_hz}) Hz")]
    Band {
        /// lower end, Hz
        f_min_hz: f64,
        /// upper end, Hz
        f_max_hz: f64,
    },
    /// The bisection tolerance or the grid size.
    #[error("tolerance must be > 0 and grid_points >= 2")]
    Grid {
        /// the relative tolerance
        tolerance: f64,
        /// the number of grid points
        grid_points: usize,
    },
    /// The refinement of the checking FE model.
    #[error("fe_refinement must be > 0")]
    FeRefinement {
        /// the refinement factor
        fe_refinement: f64,
    },
}
