//! Input and output: scenario files, atomic result files, reports and plots.

pub mod atomic;
pub mod plot;
pub mod scenario;
