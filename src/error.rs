//! Typed errors. Every layer defines its own error types next to the code that returns
//! them (every variant names the item, index or value responsible, so a scenario loader
//! can point at the file and line that defined it); [`Error`] wraps each of them once, so
//! that `?` turns any of them into `driveline::Error`:
//!
//! | layer | error types |
//! | --- | --- |
//! | `math` | [`TableError`], [`SparseError`], [`LuFailure`], [`EigenError`] |
//! | `fe` | [`FeError`] |
//! | `model` | [`CompileError`], [`ParamError`] |
//! | `elements` | [`IsoGearError`], [`BearingError`] |
//! | `spec` | [`SpecError`], [`GeometryError`] |
//! | `solvers` | [`SolveError`], [`LinearError`], [`SensorError`] |
//! | `analyses` | [`TmmError`], [`SpecChainError`], [`AlignmentError`], [`SignalError`], [`SuspensionError`], [`SuspensionFullError`], [`SynthesisError`], [`TorsionalError`], [`SweepError`] |
//! | `io` | [`ScenarioError`], [`PlotError`] |
//!
//! ```
//! use driveline::fe::{Material, Section};
//! use driveline::math::table::Table;
//! // a table (math) and a section (fe) in one function returning the crate's error
//! fn stiffness_curve(d: f64) -> Result<Table, driveline::Error> {
//!     let section = Section::solid_circle(d)?; // FeError -> Error
//!     let ea = Material::steel().e() * section.area();
//!     Ok(Table::new(vec![0.0, 1e-3], vec![0.0, ea * 1e-3])?) // TableError -> Error
//! }
//! assert!(stiffness_curve(0.1).is_ok());
//! assert!(matches!(stiffness_curve(-1.0), Err(driveline::Error::Fe(_))));
//! ```

pub use crate::analyses::alignment::AlignmentError;
pub use crate::analyses::chain_sweep::ChainSweepError;
pub use crate::analyses::settle::SettleError;
pub use crate::analyses::signals::SignalError;
pub use crate::analyses::study::StudyError;
pub use crate::analyses::suspension::SuspensionError;
pub use crate::analyses::suspension_full::SuspensionFullError;
pub use crate::analyses::synthesis::SynthesisError;
pub use crate::analyses::tmm::TmmError;
pub use crate::analyses::tmm::from_spec::SpecChainError;
pub use crate::analyses::torsional::TorsionalError;
pub use crate::elements::bearing::hertz_ball::BearingError;
pub use crate::elements::iso6336::IsoGearError;
pub use crate::fe::FeError;
pub use crate::io::plot::PlotError;
pub use crate::io::scenario::ScenarioError;
pub use crate::math::eigen::EigenError;
pub use crate::math::sparse::{LuFailure, SparseError};
pub use crate::math::table::TableError;
pub use crate::model::error::CompileError;
pub use crate::model::{ParamError, StateError};
pub use crate::reference::uuv_sweep::SweepError;
pub use crate::solvers::error::{Contributor, SolveError};
pub use crate::solvers::linearize::LinearError;
pub use crate::solvers::sensors::SensorError;
pub use crate::spec::mass_properties::GeometryError;
pub use crate::spec::{AssetError, SpecError};

/// Anything the library returns as an error: one variant per layer's error type, each
/// converted by `?` (`From`) and displayed as the wrapped error.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A table of points is invalid (math).
    #[error(transparent)]
    Table(#[from] TableError),
    /// A sparse operation failed (math).
    #[error(transparent)]
    Sparse(#[from] SparseError),
    /// A sparse LU factorisation failed (math).
    #[error(transparent)]
    Lu(#[from] LuFailure),
    /// An eigenproblem could not be solved (math).
    #[error(transparent)]
    Eigen(#[from] EigenError),
    /// A finite-element model or analysis failed (fe).
    #[error(transparent)]
    Fe(#[from] FeError),
    /// The model description is invalid (model).
    #[error(transparent)]
    Compile(#[from] CompileError),
    /// A parameter cannot be found or set (model).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A state accessor was given a name the model does not have (model).
    #[error(transparent)]
    State(#[from] StateError),
    /// ISO 6336 gear data are invalid (elements).
    #[error(transparent)]
    IsoGear(#[from] IsoGearError),
    /// Ball-bearing data are invalid (elements).
    #[error(transparent)]
    Bearing(#[from] BearingError),
    /// A model description (scenario data) is invalid (spec).
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// An asset (mesh, matrix file) cannot be had (spec).
    #[error(transparent)]
    Asset(#[from] AssetError),
    /// Link geometry has no mass properties (spec).
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A solver failed (solvers).
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A linear analysis (linearisation, modes, Campbell, frequency response) failed
    /// (solvers).
    #[error(transparent)]
    Linear(#[from] LinearError),
    /// A sensor cannot be resolved in the model (solvers).
    #[error(transparent)]
    Sensor(#[from] SensorError),
    /// A transfer-matrix analysis failed (analyses).
    #[error(transparent)]
    Tmm(#[from] TmmError),
    /// A scenario has no transfer-matrix chain (analyses).
    #[error(transparent)]
    SpecChain(#[from] SpecChainError),
    /// A shaft-alignment analysis failed (analyses).
    #[error(transparent)]
    Alignment(#[from] AlignmentError),
    /// A signal metric cannot be computed (analyses).
    #[error(transparent)]
    Signal(#[from] SignalError),
    /// A suspension analysis failed (analyses).
    #[error(transparent)]
    Suspension(#[from] SuspensionError),
    /// A full-model suspension analysis failed (analyses).
    #[error(transparent)]
    SuspensionFull(#[from] SuspensionFullError),
    /// The suspension synthesis failed (analyses).
    #[error(transparent)]
    Synthesis(#[from] SynthesisError),
    /// A torsional study failed (analyses).
    #[error(transparent)]
    Torsional(#[from] TorsionalError),
    /// A study's shards cannot be formed or merged (analyses).
    #[error(transparent)]
    Study(#[from] StudyError),
    /// A sweep of a scenario's torsional chain failed (analyses).
    #[error(transparent)]
    ChainSweep(#[from] ChainSweepError),
    /// A settled, averaged time integration failed (analyses).
    #[error(transparent)]
    Settle(#[from] SettleError),
    /// A sweep of the reference UUV shaft failed (reference).
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// A scenario cannot be read or written (io).
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A plot cannot be written (io).
    #[error(transparent)]
    Plot(#[from] PlotError),
}
