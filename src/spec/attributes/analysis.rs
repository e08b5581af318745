//! The attribute table of `<analysis>` (its optional windows and tolerances, absent by
//! default, are read and written by hand).

use super::{Attribute, attr};
use crate::model::{ParamInfo, Rule};
use crate::spec::{AnalysisSpec, DEFAULT_RHO_INF, DEFAULT_STEP, Dim};

/// The attributes of `<analysis>` with a default.
pub const ANALYSIS_ATTRIBUTES: [Attribute<AnalysisSpec>; 4] = [
    attr!(opt AnalysisSpec, ParamInfo::new("step", "s", Rule::Positive), Dim::Time, DEFAULT_STEP, step),
    attr!(opt AnalysisSpec, ParamInfo::new("rho_inf", "", Rule::Within { min: 0.0, max: 1.0 }), Dim::Ratio, DEFAULT_RHO_INF, rho_inf),
    attr!(opt AnalysisSpec, ParamInfo::new("end_time", "s", Rule::Positive), Dim::Time, 1.0, end_time),
    attr!(opt AnalysisSpec, ParamInfo::new("output_interval", "s", Rule::NonNegative), Dim::Time, 0.0, output_interval),
];

/// An optional analysis number (absent by default).
pub struct AnalysisOptional {
    /// Name (the scenario attribute), unit and rule when given.
    pub info: ParamInfo,
    /// Its dimension.
    pub dim: Dim,
    /// The field.
    pub field: fn(&mut AnalysisSpec) -> &mut Option<f64>,
    /// Its value.
    pub get: fn(&AnalysisSpec) -> Option<f64>,
}

/// The optional windows and tolerances of `<analysis>`.
pub const ANALYSIS_OPTIONAL: [AnalysisOptional; 4] = [
    AnalysisOptional {
        info: ParamInfo::new("settle_window", "s", Rule::Positive),
        dim: Dim::Time,
        field: |a| &mut a.settle_window,
        get: |a| a.settle_window,
    },
    AnalysisOptional {
        info: ParamInfo::new("settle_tolerance", "", Rule::Positive),
        dim: Dim::Ratio,
        field: |a| &mut a.settle_tolerance,
        get: |a| a.settle_tolerance,
    },
    AnalysisOptional {
        info: ParamInfo::new("average_window", "s", Rule::Positive),
        dim: Dim::Time,
        field: |a| &mut a.average_window,
        get: |a| a.average_window,
    },
    AnalysisOptional {
        info: ParamInfo::new("steady_tolerance", "", Rule::Positive),
        dim: Dim::Ratio,
        field: |a| &mut a.steady_tolerance,
        get: |a| a.steady_tolerance,
    },
];

/// The optional analysis number called `name`.
pub fn analysis_optional(name: &str) -> Option<&'static AnalysisOptional> {
    ANALYSIS_OPTIONAL.iter().find(|o| o.info.name == name)
}
