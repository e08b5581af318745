//! Input and output: scenario files, atomic result files, reports and plots.

pub mod assets;
pub mod atomic;
pub mod matrix_market;
pub mod plot;
pub mod scenario;
pub mod shape_plot;
