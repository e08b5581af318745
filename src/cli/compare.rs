//! `driveline compare [A B]`: two scenarios side by side (default: the reference gearbox
//! hard-mounted and on resilient mounts, the reduction-gear paper), by the direct steady state and by time
//! integration (settle, then average, as the paper), with differences: the rows of
//! [`driveline::analyses::compare`] (first the outputs scenario A declares: for the
//! reference the paper's Fig. 9 quantities and the bull-gear bearing loads), coupling-joint
//! misalignments against their limits, isolator loads and the suspension modes.

use super::transient::integrate;
use super::{CliError, print_json};
use driveline::analyses::compare::{
    Comparison, CouplingLimits, Row, compare, coupling_limits, headline_of, relative_differences,
};
use driveline::analyses::report::DirectSteadyState;
use driveline::analyses::settle::TransientRun;
use driveline::analyses::suspension_full::SuspensionComparison;
use driveline::io::scenario::Scenario;
use driveline::model::Model;
use serde_json::json;
use std::path::{Path, PathBuf};

/// Arguments of `compare`.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// First scenario (default: the built-in `hard_mounted`).
    pub a: Option<String>,
    /// Second scenario (default: the built-in `resilient`).
    pub b: Option<String>,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Skip the time integrations (direct steady states only).
    #[arg(long)]
    pub no_transient: bool,
    /// Write the time histories of both runs into this directory: CSV per scenario, and an
    /// SVG and PNG chart per output channel with both scenarios on it.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The built-in reference pair, compared when no scenario is given.
const DEFAULT_PAIR: (&str, &str) = ("hard_mounted", "resilient");

/// A value at round-off level against the row's scale prints as 0 (a fixed case moves
/// 1e-29 m); the unrounded value stays in `--json`.
fn shown(v: f64, scale: f64) -> f64 {
    if v.abs() <= 1e-14 * scale { 0.0 } else { v }
}

fn table(title: &str, names: (&str, &str), rows: &[Row]) -> String {
    let mut s = format!(
        "{title}\n  {:<34} {:>6} {:>16} {:>16} {:>14} {:>9}\n",
        "quantity", "unit", names.0, names.1, "difference", "%"
    );
    for r in rows {
        let scale = r.a.abs().max(r.b.abs());
        let (va, vb) = (shown(r.a, scale), shown(r.b, scale));
        let pct = if r.difference_percent.is_finite() {
            format!("{:>9.3}", r.difference_percent)
        } else {
            format!("{:>9}", "-")
        };
        s += &format!(
            "  {:<34} {:>6} {:>16.6e} {:>16.6e} {:>14.4e} {pct}\n",
            r.quantity,
            r.unit,
            va,
            vb,
            shown(r.difference, scale)
        );
    }
    s
}

/// The misalignment of every coupling joint against its allowed range (the reduction-gear paper, Table
/// 2), with pass/fail in both scenarios.
fn limits_text(names: (&str, &str), limits: &[CouplingLimits]) -> String {
    let mut s = String::new();
    for c in limits {
        s += &format!(
            "  coupling joint {:<6} {:>10} {:>14} {:>14}   allowed\n",
            c.name, "", names.0, names.1
        );
        for r in &c.rows {
            let mark = |x: f64| match r.within(x) {
                Some(false) => "FAIL",
                Some(true) => "pass",
                None => "",
            };
            let allowed = r
                .range
                .map(|(lo, hi)| format!("[{lo:.4e}, {hi:.4e}]"))
                .unwrap_or_else(|| "no limits given".into());
            s += &format!(
                "    {:<8} {:>4} {:>14.4e} {:<4} {:>14.4e} {:<4} {allowed}\n",
                r.component,
                r.unit,
                r.a,
                mark(r.a),
                r.b,
                mark(r.b)
            );
        }
        let verdict = |w: Option<bool>| match w {
            Some(true) => "within limits",
            Some(false) => "OUTSIDE LIMITS",
            None => "no limits given",
        };
        s += &format!(
            "    {}: {}; {}: {}\n",
            names.0,
            verdict(c.within.0),
            names.1,
            verdict(c.within.1)
        );
    }
    s
}

/// One side of the comparison: the scenario, its model, its direct steady state and the
/// suspension modes about it (when it has a suspension on the paper's layout).
struct Side {
    sc: Scenario,
    model: Model,
    direct: DirectSteadyState,
    suspension: Option<SuspensionComparison>,
}

fn side(sc: Scenario, model: Model) -> Result<Side, CliError> {
    let direct = super::steady::direct(&sc, &model)?;
    let suspension = super::modes::suspension(&sc, &model, &direct.state)?;
    Ok(Side {
        sc,
        model,
        direct,
        suspension,
    })
}

/// Whether `arg` names the built-in scenario `builtin` (absent counts: it is the
/// default), not a file of that name.
fn is_builtin(arg: Option<&str>, builtin: &str) -> bool {
    arg.is_none_or(|a| a == builtin && !Path::new(a).exists())
}

/// Run `compare`.
pub fn execute(a: &CompareArgs) -> Result<(), CliError> {
    let t0 = std::time::Instant::now();
    let na = a.a.as_deref().unwrap_or(DEFAULT_PAIR.0);
    let nb = a.b.as_deref().unwrap_or(DEFAULT_PAIR.1);
    let (sa, sb) = (Scenario::open(na)?, Scenario::open(nb)?);
    // the headline: the outputs A declares; for the reference pair those are the paper's
    // Fig. 9 quantities, and the reference says so in the titles
    let headline = headline_of(&sa.spec);
    let headline_title = if is_builtin(a.a.as_deref(), DEFAULT_PAIR.0)
        && is_builtin(a.b.as_deref(), DEFAULT_PAIR.1)
    {
        driveline::reference::gearbox::OUTPUTS_TITLE.to_string()
    } else {
        format!("the outputs of {}", sa.spec.name)
    };
    let (ma, mb) = (sa.compile()?, sb.compile()?);
    let (sa, sb) = (side(sa, ma)?, side(sb, mb)?);
    let (da, db) = (&sa.direct, &sb.direct);
    let direct = compare(&da.report, &db.report, &headline);
    let mut transient = None;
    let mut steps = 0usize;
    let mut files = Vec::new();
    if !a.no_transient {
        let ta = integrate(&sa.sc, &sa.model, a.json)?;
        let tb = integrate(&sb.sc, &sb.model, a.json)?;
        steps = ta.stats.steps + tb.stats.steps;
        if let Some(dir) = &a.out {
            files = super::transient::write_histories(
                dir,
                &[
                    (sa.sc.spec.name.as_str(), &ta.recorder),
                    (sb.sc.spec.name.as_str(), &tb.recorder),
                ],
            )?;
        }
        transient = Some((ta, tb));
    }
    let wall = t0.elapsed().as_secs_f64();
    let trows: Option<Comparison> =
        transient
            .as_ref()
            .and_then(|(ta, tb)| match (&ta.averaged, &tb.averaged) {
                (Some(x), Some(y)) => Some(compare(x, y, &headline)),
                _ => None,
            });
    let side_json = |s: &Side, t: Option<&TransientRun>| {
        let d = &s.direct;
        json!({
            "scenario": s.sc.spec.name,
            "file": s.sc.file,
            "steady_state": d.report,
            "convergence": {"iterations": d.solver.iterations, "residual_force_n": d.solver.residual_force, "wall_s": d.wall_s},
            "transient": t.map(|t| json!({
                "settled_at_s": t.settled_at,
                "fixed_schedule": t.fixed_schedule,
                "speed_drift": t.speed_drift,
                "steady_state": t.averaged,
                "timing": {"wall_s": t.wall_s, "steps": t.stats.steps},
            })),
        })
    };
    let names = (sa.sc.spec.name.as_str(), sb.sc.spec.name.as_str());
    if a.json {
        return print_json(&json!({
            "scenarios": [names.0, names.1],
            "a": side_json(&sa, transient.as_ref().map(|t| &t.0)),
            "b": side_json(&sb, transient.as_ref().map(|t| &t.1)),
            "comparison": {"direct": direct.rows, "transient": trows.as_ref().map(|t| &t.rows)},
            "suspension": {
                names.0: sa.suspension,
                names.1: sb.suspension,
            },
            "timing": {"wall_s": wall, "steps": steps},
            "files": files,
        }));
    }
    println!(
        "driveline compare: {} ({}) vs {} ({})\n",
        names.0, sa.sc.file, names.1, sb.sc.file
    );
    print!(
        "{}",
        table(
            &format!(
                "direct steady state ({} and {} Newton iterations, {:.1} and {:.1} ms):",
                da.solver.iterations,
                db.solver.iterations,
                da.wall_s * 1e3,
                db.wall_s * 1e3
            ),
            names,
            &direct.rows
        )
    );
    println!(
        "\ncoupling-joint misalignment against the allowed range (the reduction-gear paper, Table 2):"
    );
    print!(
        "{}",
        limits_text(names, &coupling_limits(&sa.sc.spec, &da.report, &db.report))
    );
    if !db.report.isolators.is_empty() {
        println!("\nisolator loads in {} (force on the case, N):", names.1);
        for i in &db.report.isolators {
            println!(
                "  {:<10} {:>14.2} {:>14.2} {:>14.2}   |F| {:>14.2}",
                i.name, i.force_n[0], i.force_n[1], i.force_n[2], i.magnitude_n
            );
        }
    }
    for sus in [&sa.suspension, &sb.suspension].into_iter().flatten() {
        println!(
            "\nsuspended gearbox modes (the reduction-gear paper, s. 6; closed form eq. 1, coupled 6x6, full model):"
        );
        print!("{}", sus.table());
        println!(
            "  highest: closed form {:.2} Hz, 6x6 {:.2} Hz, full model {:.2} Hz",
            sus.closed_form_max(),
            sus.coupled_max(),
            sus.full_max()
        );
    }
    if let (Some((ta, tb)), Some(tr)) = (&transient, &trows) {
        println!();
        let an = &sa.sc.spec.analysis;
        let schedule = if ta.fixed_schedule {
            format!(
                "the paper's schedule: settle {:.2} s, then average {:.2} s",
                an.settle_window.unwrap_or(0.0),
                an.average_window.unwrap_or(0.0)
            )
        } else {
            let when = |t: &TransientRun| {
                t.settled_at
                    .map(|s| format!("{s:.2} s"))
                    .unwrap_or_else(|| "not settled".into())
            };
            format!("stationary at {} and {}, then averaged", when(ta), when(tb))
        };
        let shown_rows = if headline.is_empty() {
            "every compared quantity".to_string()
        } else {
            format!("{headline_title}, all in --json")
        };
        print!(
            "{}",
            table(
                &format!(
                    "time integration ({schedule}; {:.1} and {:.1} s wall; {shown_rows}):",
                    ta.wall_s, tb.wall_s
                ),
                names,
                tr.headline()
            )
        );
        for (n, t) in [(names.0, ta), (names.1, tb)] {
            if let Some(d) = &t.speed_drift {
                println!(
                    "  {n}: largest speed drift across the averaging window (second half vs first): {:.2e} ({})",
                    d.relative, d.body
                );
            }
        }
        // how far the averaged run is from the direct steady state
        println!("time-integrated vs direct steady state (relative difference):");
        for (q, ra, rb) in relative_differences(direct.headline(), tr.headline()) {
            println!("  {q:<34} {ra:>12.3e} {rb:>12.3e}");
        }
    }
    for f in &files {
        println!("wrote {f}");
    }
    println!("\ntotal {:.2} s", wall);
    Ok(())
}
