//! Synthesis of the gearbox suspension (issue 6, part 6; the reduction-gear paper, section 6, Table 2,
//! Table 3, Fig. 12): minimise the highest suspension frequency over the eight design
//! variables `K_a, K_r, x_A, y_A, z_A, x_B, y_B, z_B` within the Table 2 bounds, subject to
//! the coupling-joint misalignments within their limits and the bearing loads the caller
//! names ([`SynthesisOptions::loads`]) within a band (85-115 %) of the hard-mounted steady
//! state, all evaluated on the full model with its direct steady state. The paper's
//! choices (the thrust bearing's vertical reaction and the bull-gear bearings' loads, the
//! gearbox case as the suspended body) are
//! [`crate::reference::gearbox::paper_synthesis_options`].
//!
//! # Method
//! COBYLA (Powell's derivative-free linear approximations; the `cobyla` crate, constraints
//! feasible where `c(x) >= 0`). The variables are scaled to `[0, 1]`: the stiffnesses on a
//! log scale (their bounds span 3-4 decades), the positions linearly. Every constraint is
//! normalised to O(1): misalignments as `1 - |d| / d_max` (two sides for the axial one),
//! loads as `R / R_hard - 0.85` and `1.15 - R / R_hard`. The objective is the highest
//! suspension frequency of the chosen model ([`Objective`]): the paper's closed form, the
//! coupled 6x6 (default) or the full model.
//!
//! The iteration history lists every design that improved on the best feasible one so far
//! (iteration 0 is the start), like Table 3; every evaluation is kept in
//! [`SynthesisResult::evaluations`].
//!
//! ```no_run
//! use driveline::analyses::synthesis::{Objective, SynthesisOptions};
//! use driveline::reference::gearbox::{paper_synthesis_options, synthesize_reference};
//! let opts = SynthesisOptions { objective: Objective::Coupled, ..paper_synthesis_options() };
//! let r = synthesize_reference(&opts).unwrap();
//! print!("{}", r.table());
//! assert!(r.optimum.feasible);
//! ```

mod optimize;
mod table;

use crate::analyses::compare::Quantity;
use crate::analyses::report::SteadyStateReport;
use crate::analyses::suspension::SuspensionDesign;
use crate::analyses::suspension_full::{
    AssemblyInertia, MountLayout, SuspensionFullError, SuspensionStudy, assembly_inertia,
    compare_solved, read_layout, suspended_body, with_design,
};
use crate::model::{Model, Params, State};
use crate::solvers::steady::SteadyOptions;
use crate::spec::{GROUND, JointSpec, ModelSpec};
use serde::Serialize;

/// Which suspension frequencies the objective takes the highest of.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// The reduction-gear paper eq. 1, uncoupled (the paper's objective).
    ClosedForm,
    /// The coupled 6x6 rigid-body modes of the assembly on its isolators.
    #[default]
    Coupled,
    /// The six suspension modes of the full model (see
    /// [`crate::analyses::suspension_full`]).
    Full,
}

impl Objective {
    /// `closed`, `coupled` or `full`.
    pub fn label(&self) -> &'static str {
        match self {
            Objective::ClosedForm => "closed",
            Objective::Coupled => "coupled",
            Objective::Full => "full",
        }
    }
}

/// Errors of the synthesis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SynthesisError {
    /// The scenario or a model evaluation failed.
    #[error(transparent)]
    Suspension(#[from] SuspensionFullError),
    /// The hard-mounted reference lacks a bearing whose load is constrained.
    #[error(
        "bearing '{0}' is not in the hard-mounted reference (needed for the 85-115 % load constraint)"
    )]
    MissingBearing(String),
    /// The hard-mounted load is zero, so a percentage band means nothing.
    #[error("bearing '{0}' carries no load in the hard-mounted reference")]
    ZeroLoad(String),
    /// Invalid options.
    #[error("invalid synthesis option: {0}")]
    InvalidOption(String),
    /// The starting design already fails to evaluate.
    #[error("the starting design cannot be evaluated: {0}")]
    Start(String),
}

/// Which part of a bearing's load a [`LoadConstraint`] holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadComponent {
    /// The magnitude of the force.
    Magnitude,
    /// The vertical (global z) reaction.
    Vertical,
}

/// A bearing load kept within [`SynthesisOptions::load_band`] of its hard-mounted value.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadConstraint {
    /// The bearing (or shaft-line support).
    pub bearing: String,
    /// Which part of its load.
    pub component: LoadComponent,
}

impl LoadConstraint {
    /// The magnitude of `bearing`'s load.
    pub fn magnitude(bearing: &str) -> Self {
        Self {
            bearing: bearing.into(),
            component: LoadComponent::Magnitude,
        }
    }

    /// The vertical reaction of `bearing`.
    pub fn vertical(bearing: &str) -> Self {
        Self {
            bearing: bearing.into(),
            component: LoadComponent::Vertical,
        }
    }

    /// Its label in constraint names and [`SynthesisResult::hard_loads_n`]: the bearing,
    /// with ` z` for the vertical reaction.
    pub fn label(&self) -> String {
        match self.component {
            LoadComponent::Magnitude => self.bearing.clone(),
            LoadComponent::Vertical => format!("{} z", self.bearing),
        }
    }

    /// Its value in report `r`.
    fn value(&self, r: &SteadyStateReport) -> Option<f64> {
        let bearing = self.bearing.clone();
        match self.component {
            LoadComponent::Magnitude => Quantity::BearingLoad { bearing },
            LoadComponent::Vertical => Quantity::BearingReaction { bearing, axis: 2 },
        }
        .value(r)
    }
}

/// Options of the synthesis.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthesisOptions {
    /// The objective.
    pub objective: Objective,
    /// Largest number of model evaluations.
    pub max_evaluations: usize,
    /// Initial step of the scaled variables (COBYLA's `rhobeg`).
    pub rho_begin: f64,
    /// Relative change of the objective at which COBYLA stops.
    pub ftol_rel: f64,
    /// The bearing loads held within `load_band` of the hard-mounted state.
    pub loads: Vec<LoadConstraint>,
    /// Allowed band of the constrained bearing loads relative to the hard-mounted state.
    pub load_band: (f64, f64),
    /// The suspended body (`None`: the one the model's mounts carry).
    pub body: Option<String>,
    /// A constraint whose normalised value is below this at the optimum is active.
    pub active_tolerance: f64,
}

impl Default for SynthesisOptions {
    fn default() -> Self {
        Self {
            objective: Objective::Coupled,
            max_evaluations: 300,
            // a tenth of each scaled range: large enough to see the constraints' slopes,
            // small enough not to leave the region where the start is feasible
            rho_begin: 0.1,
            ftol_rel: 1e-6,
            loads: Vec::new(),
            // the reduction-gear paper, Table 2
            load_band: (0.85, 1.15),
            body: None,
            // 1 % of a constraint's range (loads: 1 % of R_hard; misalignments 1 % of the limit)
            active_tolerance: 1e-2,
        }
    }
}

/// One constraint at a design (feasible where `value >= 0`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConstraintValue {
    /// e.g. `CJ_R dy`, `GB1 load (upper)`.
    pub name: String,
    /// Normalised value (`>= 0` feasible).
    pub value: f64,
    /// The constrained quantity (m, rad, or load ratio).
    pub quantity: f64,
    /// Its allowed range.
    pub range: (f64, f64),
}

/// One evaluated design.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Evaluation {
    /// Evaluation number (0: the start).
    pub number: usize,
    /// The design.
    pub design: SuspensionDesign,
    /// The six frequencies of the objective's model (Hz): `[X, Y, Z, RX, RY, RZ]` for the
    /// closed form, ascending for the coupled and full models.
    pub frequencies_hz: Vec<f64>,
    /// The objective (Hz): the highest of them.
    pub objective_hz: f64,
    /// Every constraint.
    pub constraints: Vec<ConstraintValue>,
    /// Whether every constraint holds (to 1e-9).
    pub feasible: bool,
    /// Why the evaluation failed, if it did (then the design counts as infeasible).
    pub error: Option<String>,
}

impl Evaluation {
    /// The smallest constraint value and its name.
    pub fn worst(&self) -> Option<&ConstraintValue> {
        self.constraints
            .iter()
            .min_by(|a, b| a.value.total_cmp(&b.value))
    }
}

/// One row of the Table 3-like history.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HistoryRow {
    /// Iteration (0: the start).
    pub iteration: usize,
    /// The design and its values.
    pub evaluation: Evaluation,
}

/// The synthesis result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SynthesisResult {
    /// Scenario name.
    pub scenario: String,
    /// Objective used.
    pub objective: Objective,
    /// The constrained bearing loads of the hard-mounted reference (N), by
    /// [`LoadConstraint::label`].
    pub hard_loads_n: Vec<(String, f64)>,
    /// Mass properties of the suspended assembly.
    pub assembly: AssemblyInertia,
    /// The Table 3-like history (improvements of the best feasible design).
    pub history: Vec<HistoryRow>,
    /// Every evaluation.
    pub evaluations: Vec<Evaluation>,
    /// The optimum, re-evaluated on the full model (with the full-model frequencies when
    /// the objective is the full model).
    pub optimum: Evaluation,
    /// Constraints active at the optimum (normalised value below the tolerance).
    pub active: Vec<String>,
    /// COBYLA's termination status.
    pub status: String,
    /// The scenario of the optimal design (write it with [`ModelSpec::save`]).
    #[serde(skip)]
    pub optimal_spec: ModelSpec,
}

/// The problem: the resilient scenario, its layout, the hard-mounted reference loads.
#[derive(Clone, Debug)]
pub struct Synthesis {
    spec: ModelSpec,
    layout: MountLayout,
    assembly: AssemblyInertia,
    hard: Vec<(String, f64)>,
    opts: SynthesisOptions,
}

/// The hard-mounted counterpart of a resilient scenario: the body's mounts replaced by a
/// fixed joint to ground at its link frame (what `hard_mounted.urdf` does).
pub fn hard_mounted(spec: &ModelSpec, body: &str) -> Result<ModelSpec, SuspensionFullError> {
    let b = spec
        .bodies
        .iter()
        .find(|b| b.name == body)
        .ok_or_else(|| SuspensionFullError::NoBody(body.into()))?;
    let mut s = spec.clone();
    s.mounts.retain(|m| m.body != body);
    let mut j = JointSpec::fixed(&format!("{body}_mount"), GROUND, body);
    j.origin = b.pose;
    s.joints.push(j);
    Ok(s)
}

fn solve(spec: &ModelSpec) -> Result<(Model, Params, State), SuspensionFullError> {
    let model = crate::analyses::chock::builder(spec)
        .map_err(|e| SuspensionFullError::Model {
            scenario: spec.name.clone(),
            why: e.to_string(),
        })?
        .compile()
        .map_err(|e| SuspensionFullError::Model {
            scenario: spec.name.clone(),
            why: e.to_string(),
        })?;
    let params = model.params();
    let mut state = State::initial(&model);
    SteadyOptions::default()
        .solve(&model, &params, &mut state)
        .map_err(|e| SuspensionFullError::Steady {
            scenario: spec.name.clone(),
            why: e.to_string(),
        })?;
    Ok((model, params, state))
}

impl SynthesisOptions {
    /// Reject options the optimiser cannot work with.
    fn check(&self) -> Result<(), SynthesisError> {
        let opts = self;
        if !(opts.rho_begin > 0.0 && opts.rho_begin <= 0.5) {
            return Err(SynthesisError::InvalidOption(format!(
                "rho_begin must be in (0, 0.5] (scaled variables), got {}",
                opts.rho_begin
            )));
        }
        if opts.max_evaluations < 10 {
            return Err(SynthesisError::InvalidOption(format!(
                "max_evaluations must be at least 10 (COBYLA needs n + 1 = 9 to start), got {}",
                opts.max_evaluations
            )));
        }
        let (lo, hi) = opts.load_band;
        if !(lo.is_finite() && hi.is_finite() && lo < 1.0 && hi > 1.0) {
            return Err(SynthesisError::InvalidOption(format!(
                "load band must contain 1, got ({lo}, {hi})"
            )));
        }
        Ok(())
    }
}

impl Synthesis {
    /// Set up from a resilient scenario; the hard-mounted reference is the same scenario
    /// with the suspended body fixed to ground ([`hard_mounted`]).
    pub fn new(spec: &ModelSpec, opts: SynthesisOptions) -> Result<Self, SynthesisError> {
        Self::setup(spec, None, opts)
    }

    /// Set up with an explicit hard-mounted reference scenario.
    pub fn with_reference(
        spec: &ModelSpec,
        hard: &ModelSpec,
        opts: SynthesisOptions,
    ) -> Result<Self, SynthesisError> {
        Self::setup(spec, Some(hard), opts)
    }

    /// The problem of the resilient `spec` against the load reference `hard` (`None`:
    /// [`hard_mounted`] of `spec`).
    fn setup(
        spec: &ModelSpec,
        hard: Option<&ModelSpec>,
        opts: SynthesisOptions,
    ) -> Result<Self, SynthesisError> {
        opts.check()?;
        // a named body is checked against the scenario before anything is solved; one not
        // named is found in the solved model
        let (body, resilient) = match &opts.body {
            Some(b) => (b.clone(), None),
            None => {
                let solved = solve(spec)?;
                (suspended_body(&solved.0, None, &spec.name)?, Some(solved))
            }
        };
        let derived;
        let hard = match hard {
            Some(h) => h,
            None => {
                derived = hard_mounted(spec, &body)?;
                &derived
            }
        };
        let layout = read_layout(spec, &body)?;
        let (hm, hp, hs) = solve(hard)?;
        let hr = SteadyStateReport::measure(&hm, &hp, &hs, Some(hard));
        let mut loads = Vec::new();
        for c in &opts.loads {
            let v = c
                .value(&hr)
                .ok_or_else(|| SynthesisError::MissingBearing(c.bearing.clone()))?;
            if v == 0.0 {
                return Err(SynthesisError::ZeroLoad(c.bearing.clone()));
            }
            loads.push((c.label(), v));
        }
        let (rm, _, rs) = match resilient {
            Some(solved) => solved,
            None => solve(spec)?,
        };
        let assembly = assembly_inertia(spec, &rm, &rs, &body)?;
        Ok(Self {
            spec: spec.clone(),
            layout,
            assembly,
            hard: loads,
            opts,
        })
    }

    /// The starting design (the scenario's mounts).
    pub fn start(&self) -> SuspensionDesign {
        self.layout.design
    }

    /// Evaluate design `d` on the full model: constraints and the objective's frequencies.
    /// Failures (no steady state, too few suspension modes) give an infeasible evaluation
    /// with the reason, not an error, so the optimiser can step back.
    pub fn evaluate(
        &self,
        d: &SuspensionDesign,
        objective: Objective,
        number: usize,
    ) -> Evaluation {
        match self.try_evaluate(d, objective, number) {
            Ok(e) => e,
            Err(e) => Evaluation {
                number,
                design: *d,
                frequencies_hz: vec![],
                objective_hz: f64::NAN,
                constraints: vec![],
                feasible: false,
                error: Some(e.to_string()),
            },
        }
    }

    fn try_evaluate(
        &self,
        d: &SuspensionDesign,
        objective: Objective,
        number: usize,
    ) -> Result<Evaluation, SuspensionFullError> {
        let spec = with_design(&self.spec, &self.layout, d)?;
        let (model, params, state) = solve(&spec)?;
        let report = SteadyStateReport::measure(&model, &params, &state, Some(&spec));
        let mut cons = Vec::new();
        for c in &report.couplings {
            let Some(l) = spec
                .coupling_joints
                .iter()
                .find(|x| x.name == c.name)
                .and_then(|x| x.limits)
            else {
                continue;
            };
            let m = &c.misalignment;
            let mut push = |what: &str, q: f64, v: f64, range: (f64, f64)| {
                cons.push(ConstraintValue {
                    name: format!("{} {what}", c.name),
                    value: v,
                    quantity: q,
                    range,
                })
            };
            push(
                "dx (lower)",
                m.dx_m,
                (m.dx_m - l.dx_min) / l.dx_min.abs().max(1e-12),
                (l.dx_min, l.dx_max),
            );
            push(
                "dx (upper)",
                m.dx_m,
                (l.dx_max - m.dx_m) / l.dx_max.abs().max(1e-12),
                (l.dx_min, l.dx_max),
            );
            push("dy", m.dy_m, 1.0 - m.dy_m.abs() / l.dy, (-l.dy, l.dy));
            push("dz", m.dz_m, 1.0 - m.dz_m.abs() / l.dz, (-l.dz, l.dz));
            push(
                "theta_y",
                m.theta_y_rad,
                1.0 - m.theta_y_rad.abs() / l.theta_y,
                (-l.theta_y, l.theta_y),
            );
            push(
                "theta_z",
                m.theta_z_rad,
                1.0 - m.theta_z_rad.abs() / l.theta_z,
                (-l.theta_z, l.theta_z),
            );
        }
        let (lo, hi) = self.opts.load_band;
        for (c, (label, r0)) in self.opts.loads.iter().zip(&self.hard) {
            let r = c.value(&report).unwrap_or(f64::NAN) / r0;
            for (side, v) in [("lower", r - lo), ("upper", hi - r)] {
                cons.push(ConstraintValue {
                    name: format!("{label} load ratio ({side})"),
                    value: if v.is_finite() { v } else { -1.0 },
                    quantity: r,
                    range: (lo, hi),
                });
            }
        }
        let study = SuspensionStudy {
            body: Some(self.layout.body.clone()),
            full_model: objective == Objective::Full,
            ..SuspensionStudy::default()
        };
        let layout = MountLayout {
            design: *d,
            ..self.layout.clone()
        };
        let cmp = compare_solved(
            &spec,
            &layout,
            &self.assembly,
            Some((&model, &params, &state)),
            &study,
        )?;
        let freqs: Vec<f64> = match objective {
            Objective::ClosedForm => cmp.closed_form_hz.to_vec(),
            Objective::Coupled => cmp.coupled.iter().map(|m| m.frequency_hz).collect(),
            Objective::Full => cmp.full.iter().map(|m| m.frequency_hz).collect(),
        };
        let obj = freqs.iter().copied().fold(f64::NAN, f64::max);
        let feasible = cons.iter().all(|c| c.value >= -1e-9);
        Ok(Evaluation {
            number,
            design: *d,
            frequencies_hz: freqs,
            objective_hz: obj,
            constraints: cons,
            feasible,
            error: None,
        })
    }
}
