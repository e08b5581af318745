//! The optimisation: COBYLA over the scaled design variables with one cached model
//! evaluation per point, the history of improvements, and the optimum re-evaluated.

use super::{Evaluation, HistoryRow, Synthesis, SynthesisError, SynthesisResult, with_design};
use crate::analyses::suspension::{DESIGN_BOUNDS, SuspensionDesign};
use std::cell::RefCell;

/// A constraint of COBYLA (feasible where >= 0), boxed so the count can vary.
type Constraint<'a> = Box<dyn Fn(&[f64], &mut ()) -> f64 + 'a>;

/// Scaled variable in `[0, 1]` of design variable `i`.
fn scale(i: usize, v: f64) -> f64 {
    let (lo, hi) = DESIGN_BOUNDS[i];
    if i < 2 {
        (v.log10() - lo.log10()) / (hi.log10() - lo.log10())
    } else {
        (v - lo) / (hi - lo)
    }
}

fn unscale(i: usize, u: f64) -> f64 {
    let (lo, hi) = DESIGN_BOUNDS[i];
    let u = u.clamp(0.0, 1.0);
    if i < 2 {
        10f64.powf(lo.log10() + u * (hi.log10() - lo.log10()))
    } else {
        lo + u * (hi - lo)
    }
}

impl Synthesis {
    /// Run COBYLA from the scenario's design.
    pub fn run(&self) -> Result<SynthesisResult, SynthesisError> {
        let objective = self.opts.objective;
        let start = self.evaluate(&self.start(), objective, 0);
        if let Some(e) = &start.error {
            return Err(SynthesisError::Start(e.clone()));
        }
        let (evaluations, status) = self.minimize(start);
        let (history, best) = history(&evaluations);
        // re-run the full model at the optimum (constraints again, from scratch)
        let optimum = self.evaluate(&best.design, objective, best.number);
        let active = optimum
            .constraints
            .iter()
            .filter(|c| c.value < self.opts.active_tolerance)
            .map(|c| c.name.clone())
            .collect();
        let optimal_spec = with_design(&self.spec, &self.layout, &optimum.design)?;
        Ok(SynthesisResult {
            scenario: self.spec.name.clone(),
            objective,
            hard_loads_n: self.hard.clone(),
            assembly: self.assembly.clone(),
            history,
            evaluations,
            optimum,
            active,
            status,
            optimal_spec,
        })
    }

    /// COBYLA from the evaluated `start` (feasible or not) over the scaled design
    /// variables: every evaluation in order, and COBYLA's final status.
    fn minimize(&self, start: Evaluation) -> (Vec<Evaluation>, String) {
        let objective = self.opts.objective;
        let n_cons = start.constraints.len();
        // the objective scale: the start's value, so the objective is O(1) too
        let f0 = start.objective_hz.max(1e-6);
        let log: RefCell<Vec<Evaluation>> = RefCell::new(vec![start.clone()]);
        let last: RefCell<Option<(Vec<f64>, usize)>> = RefCell::new(None);
        let design_of =
            |u: &[f64]| SuspensionDesign::from_array(std::array::from_fn(|i| unscale(i, u[i])));
        // COBYLA asks for the objective and then each constraint at the same point: one
        // model evaluation per point, cached.
        let eval_at = |u: &[f64]| -> usize {
            if let Some((x, k)) = last.borrow().as_ref()
                && x.as_slice() == u
            {
                return *k;
            }
            let n = log.borrow().len();
            let e = match design_of(u) {
                Ok(d) => self.evaluate(&d, objective, n),
                Err(err) => Evaluation {
                    number: n,
                    design: self.start(),
                    frequencies_hz: vec![],
                    objective_hz: f64::NAN,
                    constraints: vec![],
                    feasible: false,
                    error: Some(err.to_string()),
                },
            };
            log.borrow_mut().push(e);
            *last.borrow_mut() = Some((u.to_vec(), n));
            n
        };
        let f = |u: &[f64], _: &mut ()| -> f64 {
            let k = eval_at(u);
            let v = log.borrow()[k].objective_hz;
            // a failed evaluation: worse than anything seen, so COBYLA steps back
            if v.is_finite() { v / f0 } else { 10.0 }
        };
        let cons: Vec<Constraint<'_>> = (0..n_cons)
            .map(|j| {
                let eval_at = &eval_at;
                let log = &log;
                Box::new(move |u: &[f64], _: &mut ()| -> f64 {
                    let k = eval_at(u);
                    log.borrow()[k].constraints.get(j).map_or(-1.0, |c| c.value)
                }) as Constraint<'_>
            })
            .collect();
        let refs: Vec<&dyn cobyla::Func<()>> =
            cons.iter().map(|c| c as &dyn cobyla::Func<()>).collect();
        let x0: Vec<f64> = self
            .start()
            .to_array()
            .iter()
            .enumerate()
            .map(|(i, v)| scale(i, *v))
            .collect();
        let bounds = vec![(0.0, 1.0); 8];
        let outcome = cobyla::minimize(
            f,
            &x0,
            &bounds,
            &refs,
            (),
            self.opts.max_evaluations,
            cobyla::RhoBeg::All(self.opts.rho_begin),
            Some(cobyla::StopTols {
                ftol_rel: self.opts.ftol_rel,
                ..cobyla::StopTols::default()
            }),
        );
        let status = match &outcome {
            Ok((s, _, _)) => format!("{s:?}"),
            Err((s, _, _)) => format!("{s:?}"),
        };
        drop(refs);
        drop(cons);
        (log.into_inner(), status)
    }
}

/// The history rows of `evaluations` and the best feasible evaluation (the start is
/// feasible or the history starts there).
fn history(evaluations: &[Evaluation]) -> (Vec<HistoryRow>, Evaluation) {
    let mut history = vec![HistoryRow {
        iteration: 0,
        evaluation: evaluations[0].clone(),
    }];
    let mut best: Option<&Evaluation> = evaluations[0].feasible.then_some(&evaluations[0]);
    // a history row per improvement of at least 0.1 % (COBYLA's last steps shave
    // micro-hertz off; Table 3 lists the major steps), and the final best
    let mut shown = best.map_or(f64::INFINITY, |b| b.objective_hz);
    for e in evaluations.iter().skip(1) {
        if e.feasible && best.is_none_or(|b| e.objective_hz < b.objective_hz) {
            best = Some(e);
            if e.objective_hz < shown * (1.0 - 1e-3) {
                shown = e.objective_hz;
                history.push(HistoryRow {
                    iteration: history.len(),
                    evaluation: e.clone(),
                });
            }
        }
    }
    let best = best.unwrap_or(&evaluations[0]).clone();
    if history
        .last()
        .is_some_and(|h| h.evaluation.number != best.number)
    {
        history.push(HistoryRow {
            iteration: history.len(),
            evaluation: best.clone(),
        });
    }
    (history, best)
}
