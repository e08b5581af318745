//! The Table 3-like text report of a synthesis.

use super::{Objective, SynthesisResult};
use crate::analyses::suspension::DESIGN_VARIABLES;

impl SynthesisResult {
    /// The Table 3-like history: iteration, variables, the six frequencies and the worst
    /// constraint; then the optimum's active constraints.
    pub fn table(&self) -> String {
        let mut s = format!(
            "suspension synthesis of '{}' (objective: highest {} suspension frequency; {} evaluations, COBYLA {})\n",
            self.scenario,
            match self.objective {
                Objective::ClosedForm => "closed-form (the reduction-gear paper, eq. 1)",
                Objective::Coupled => "coupled 6x6",
                Objective::Full => "full-model",
            },
            self.evaluations.len(),
            self.status
        );
        s += &format!("  {:>4} {:>5}", "iter", "eval");
        for v in DESIGN_VARIABLES {
            s += &format!(" {v:>9}");
        }
        // one column per constrained load, `R_<label>` (e.g. `R_GB1`), as a ratio to its
        // hard-mounted value
        s += "   frequencies (Hz)                            max Hz ";
        for (label, _) in &self.hard_loads_n {
            s += &format!(" {:>6}", format!("R_{}", label.replace(' ', "")));
        }
        s += " (x hard)  misalign. margin  worst constraint\n";
        for r in &self.history {
            let e = &r.evaluation;
            s += &format!("  {:>4} {:>5}", r.iteration, e.number);
            for (i, v) in e.design.to_array().iter().enumerate() {
                if i < 2 {
                    s += &format!(" {v:>9.3e}");
                } else {
                    s += &format!(" {v:>9.4}");
                }
            }
            s += "  ";
            for f in &e.frequencies_hz {
                s += &format!(" {f:>6.2}");
            }
            s += &format!(" {:>9.3}", e.objective_hz);
            // the constraint values: load ratios, and the smallest misalignment margin
            // (1 = no misalignment, 0 = at a limit)
            let ratio = |label: &str| {
                let name = format!("{label} load ratio");
                e.constraints
                    .iter()
                    .find(|c| c.name.starts_with(&name))
                    .map_or(f64::NAN, |c| c.quantity)
            };
            let margin = e
                .constraints
                .iter()
                .filter(|c| !c.name.contains("load ratio"))
                .map(|c| c.value)
                .fold(f64::INFINITY, f64::min);
            s += " ";
            for (label, _) in &self.hard_loads_n {
                s += &format!(" {:>6.3}", ratio(label));
            }
            s += &format!("          {margin:>8.3}");
            if let Some(w) = e.worst() {
                s += &format!("          {} {:.3}", w.name, w.value);
            }
            s += "\n";
        }
        s += "constraints at the optimum (feasible where >= 0; quantity and allowed range):\n";
        for c in &self.optimum.constraints {
            s += &format!(
                "  {:<28} {:>9.4} {:>12.4e} [{:.4e}, {:.4e}]{}\n",
                c.name,
                c.value,
                c.quantity,
                c.range.0,
                c.range.1,
                if self.active.contains(&c.name) {
                    "  ACTIVE"
                } else {
                    ""
                }
            );
        }
        s += &format!(
            "active constraints: {}\n",
            if self.active.is_empty() {
                "none".to_string()
            } else {
                self.active.join(", ")
            }
        );
        s
    }
}
