//! `driveline compare [A B]`: two scenarios side by side (default: the reference gearbox
//! hard-mounted and on resilient mounts, seed 002): the quantities of the paper's Fig. 9
//! (2RG speed, upper-right first- and second-stage transmission error, gB1 load, thrust-
//! bearing vertical reaction), the bull-gear bearing loads GB1 and GB2, coupling-joint
//! misalignments against their limits, case motion and isolator loads, by the direct steady
//! state and by time integration (settle, then average, as the paper), with differences.

use super::transient::integrate;
use super::{CliError, print_json};
use driveline::analyses::report::SteadyStateReport;
use driveline::analyses::suspension_full::{
    SuspensionComparison, SuspensionStudy, assembly_inertia, compare_solved, read_layout,
};
use driveline::io::scenario::Scenario;
use driveline::model::{Model, State};
use serde::Serialize;
use serde_json::json;
use std::path::PathBuf;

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

/// One compared quantity.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// What it is.
    pub quantity: String,
    /// Unit.
    pub unit: &'static str,
    /// Value in scenario A.
    pub a: f64,
    /// Value in scenario B.
    pub b: f64,
    /// `b - a`.
    pub difference: f64,
    /// `(b - a) / |a|` in percent (NaN when a is 0).
    pub difference_percent: f64,
}

fn row(quantity: String, unit: &'static str, a: f64, b: f64) -> Row {
    Row {
        quantity,
        unit,
        a,
        b,
        difference: b - a,
        difference_percent: percent(a, b),
    }
}

/// `(b - a) / |a|` in percent, or NaN where it means nothing: when `a` is below a
/// hundredth of `|b|` (e.g. the motion of a case fixed to ground, which is round-off),
/// a percentage only restates the ratio of a small number to a tiny one.
fn percent(a: f64, b: f64) -> f64 {
    if a != 0.0 && a.abs() >= 0.01 * b.abs() {
        100.0 * (b - a) / a.abs()
    } else {
        f64::NAN
    }
}

/// A value at round-off level against the row's scale prints as 0 (a fixed case moves
/// 1e-29 m); the unrounded value stays in `--json`.
fn shown(v: f64, scale: f64) -> f64 {
    if v.abs() <= 1e-14 * scale { 0.0 } else { v }
}

/// The compared rows: the Fig. 9 quantities first, then every common bearing, mesh,
/// coupling and the case.
pub fn rows(a: &SteadyStateReport, b: &SteadyStateReport) -> Vec<Row> {
    let mut r = Vec::new();
    if let (Some(x), Some(y)) = (a.speeds_rad_s.get("2RG"), b.speeds_rad_s.get("2RG")) {
        r.push(row("2RG speed".into(), "rad/s", *x, *y));
    }
    for m in ["M1_UR", "M2_UR"] {
        if let (Some(x), Some(y)) = (a.mesh(m), b.mesh(m)) {
            r.push(row(
                format!("{m} transmission error"),
                "rad",
                x.transmission_error_rad,
                y.transmission_error_rad,
            ));
            r.push(row(
                format!("{m} mesh deflection"),
                "rad",
                x.mesh_deflection_rad,
                y.mesh_deflection_rad,
            ));
        }
    }
    if let (Some(x), Some(y)) = (a.bearing("gB1"), b.bearing("gB1")) {
        r.push(row("gB1 load".into(), "N", x.magnitude_n, y.magnitude_n));
    }
    if let (Some(x), Some(y)) = (a.bearing("TB"), b.bearing("TB")) {
        r.push(row(
            "TB vertical reaction".into(),
            "N",
            x.force_n[2],
            y.force_n[2],
        ));
    }
    for g in ["GB1", "GB2"] {
        if let (Some(x), Some(y)) = (a.bearing(g), b.bearing(g)) {
            r.push(row(format!("{g} load"), "N", x.magnitude_n, y.magnitude_n));
        }
    }
    for x in &a.bearings {
        if ["gB1", "TB", "GB1", "GB2"].contains(&x.name.as_str()) {
            continue;
        }
        if let Some(y) = b.bearing(&x.name) {
            r.push(row(
                format!("{} load", x.name),
                "N",
                x.magnitude_n,
                y.magnitude_n,
            ));
        }
    }
    for x in &a.meshes {
        if let Some(y) = b.mesh(&x.name) {
            r.push(row(
                format!("{} moment", x.name),
                "N m",
                x.moment_nm,
                y.moment_nm,
            ));
        }
    }
    for x in &a.couplings {
        if let Some(y) = b.couplings.iter().find(|c| c.name == x.name) {
            let (p, q) = (&x.misalignment, &y.misalignment);
            for (what, unit, u, v) in [
                ("dx", "m", p.dx_m, q.dx_m),
                ("dy", "m", p.dy_m, q.dy_m),
                ("dz", "m", p.dz_m, q.dz_m),
                ("theta_y", "rad", p.theta_y_rad, q.theta_y_rad),
                ("theta_z", "rad", p.theta_z_rad, q.theta_z_rad),
            ] {
                r.push(row(format!("{} misalignment {what}", x.name), unit, u, v));
            }
        }
    }
    if let (Some(x), Some(y)) = (&a.case, &b.case) {
        for (i, c) in ["x", "y", "z"].iter().enumerate() {
            r.push(row(
                format!("case displacement {c}"),
                "m",
                x.displacement_m[i],
                y.displacement_m[i],
            ));
        }
        for (i, c) in ["x", "y", "z"].iter().enumerate() {
            r.push(row(
                format!("case rotation {c}"),
                "rad",
                x.rotation_rad[i],
                y.rotation_rad[i],
            ));
        }
    }
    r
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

/// Misalignment of every coupling joint against its allowed range (seed 002 Table 2),
/// with pass/fail for both scenarios.
fn limits_text(
    names: (&str, &str),
    sa: &Scenario,
    a: &SteadyStateReport,
    b: &SteadyStateReport,
) -> String {
    let mut s = String::new();
    for ca in &a.couplings {
        let Some(cb) = b.couplings.iter().find(|c| c.name == ca.name) else {
            continue;
        };
        let limits = sa
            .spec
            .coupling_joints
            .iter()
            .find(|c| c.name == ca.name)
            .and_then(|c| c.limits);
        s += &format!(
            "  coupling joint {:<6} {:>10} {:>14} {:>14}   allowed\n",
            ca.name, "", names.0, names.1
        );
        let (p, q) = (&ca.misalignment, &cb.misalignment);
        let rows: [(&str, &str, f64, f64, Option<(f64, f64)>); 5] = [
            (
                "dx",
                "m",
                p.dx_m,
                q.dx_m,
                limits.as_ref().map(|l| (l.dx_min, l.dx_max)),
            ),
            (
                "dy",
                "m",
                p.dy_m,
                q.dy_m,
                limits.as_ref().map(|l| (-l.dy, l.dy)),
            ),
            (
                "dz",
                "m",
                p.dz_m,
                q.dz_m,
                limits.as_ref().map(|l| (-l.dz, l.dz)),
            ),
            (
                "theta_y",
                "rad",
                p.theta_y_rad,
                q.theta_y_rad,
                limits.as_ref().map(|l| (-l.theta_y, l.theta_y)),
            ),
            (
                "theta_z",
                "rad",
                p.theta_z_rad,
                q.theta_z_rad,
                limits.as_ref().map(|l| (-l.theta_z, l.theta_z)),
            ),
        ];
        for (what, unit, u, v, range) in rows {
            let mark = |x: f64| match range {
                Some((lo, hi)) if x < lo || x > hi => "FAIL",
                Some(_) => "pass",
                None => "",
            };
            let allowed = range
                .map(|(lo, hi)| format!("[{lo:.4e}, {hi:.4e}]"))
                .unwrap_or_else(|| "no limits given".into());
            s += &format!(
                "    {what:<8} {unit:>4} {u:>14.4e} {:<4} {v:>14.4e} {:<4} {allowed}\n",
                mark(u),
                mark(v)
            );
        }
        let verdict = |c: &driveline::analyses::report::CouplingReport| match c.within_limits {
            Some(true) => "within limits",
            Some(false) => "OUTSIDE LIMITS",
            None => "no limits given",
        };
        s += &format!(
            "    {}: {}; {}: {}\n",
            names.0,
            verdict(ca),
            names.1,
            verdict(cb)
        );
    }
    s
}

/// The suspension modes of a scenario whose case sits on the paper's isolator layout
/// (closed form, coupled 6x6 and full model about the direct steady state `state`);
/// `None` for a hard-mounted case.
fn suspension(
    sc: &Scenario,
    model: &Model,
    state: &State,
) -> Result<Option<SuspensionComparison>, CliError> {
    let Ok(layout) = read_layout(&sc.spec, "case") else {
        return Ok(None);
    };
    let fail = |e: String| CliError::Solve(format!("{}: suspension modes: {e}", sc.file));
    let asm = assembly_inertia(&sc.spec, model, state, "case").map_err(|e| fail(e.to_string()))?;
    compare_solved(
        &sc.spec,
        &layout,
        &asm,
        Some((model, &model.params(), state)),
        &SuspensionStudy::default(),
    )
    .map(Some)
    .map_err(|e| fail(e.to_string()))
}

/// Run `compare`.
pub fn execute(a: &CompareArgs) -> Result<(), CliError> {
    let t0 = std::time::Instant::now();
    let na = a.a.clone().unwrap_or_else(|| "hard_mounted".into());
    let nb = a.b.clone().unwrap_or_else(|| "resilient".into());
    let sa = Scenario::open(&na)?;
    let sb = Scenario::open(&nb)?;
    let (ma, mb) = (sa.compile()?, sb.compile()?);
    let (da, ra, state_a, wa) = super::steady::solve(&sa, &ma)?;
    let (db, rb, state_b, wb) = super::steady::solve(&sb, &mb)?;
    let suspensions = [
        suspension(&sa, &ma, &state_a)?,
        suspension(&sb, &mb, &state_b)?,
    ];
    let direct = rows(&da, &db);
    let mut transient = None;
    let mut steps = 0usize;
    let mut files = Vec::new();
    if !a.no_transient {
        let ta = integrate(&sa, &ma, sa.spec.analysis.end_time, a.json)?;
        let tb = integrate(&sb, &mb, sb.spec.analysis.end_time, a.json)?;
        steps = ta.stats.steps + tb.stats.steps;
        if let Some(dir) = &a.out {
            files = super::transient::write_histories(
                dir,
                &[
                    (sa.spec.name.as_str(), &ta.recorder),
                    (sb.spec.name.as_str(), &tb.recorder),
                ],
            )?;
        }
        transient = Some((ta, tb));
    }
    let wall = t0.elapsed().as_secs_f64();
    let side = |d: &SteadyStateReport,
                r: &driveline::solvers::steady::SteadyReport,
                w: f64,
                t: Option<&super::transient::TransientOutcome>,
                sc: &Scenario| {
        json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "steady_state": d,
            "convergence": {"iterations": r.iterations, "residual_force_n": r.residual_force, "wall_s": w},
            "transient": t.map(|t| json!({
                "settled_at_s": t.settled_at,
                "fixed_schedule": t.fixed_schedule,
                "speed_drift": t.speed_drift.as_ref().map(|(b, d)| json!({"body": b, "relative": d})),
                "steady_state": t.averaged,
                "timing": {"wall_s": t.wall_s, "steps": t.stats.steps},
            })),
        })
    };
    let trows = transient
        .as_ref()
        .and_then(|(ta, tb)| match (&ta.averaged, &tb.averaged) {
            (Some(x), Some(y)) => Some(rows(x, y)),
            _ => None,
        });
    if a.json {
        return print_json(&json!({
            "scenarios": [sa.spec.name, sb.spec.name],
            "a": side(&da, &ra, wa, transient.as_ref().map(|t| &t.0), &sa),
            "b": side(&db, &rb, wb, transient.as_ref().map(|t| &t.1), &sb),
            "comparison": {"direct": direct, "transient": trows},
            "suspension": {
                sa.spec.name.as_str(): suspensions[0],
                sb.spec.name.as_str(): suspensions[1],
            },
            "timing": {"wall_s": wall, "steps": steps},
            "files": files,
        }));
    }
    let names = (sa.spec.name.as_str(), sb.spec.name.as_str());
    println!(
        "driveline compare: {} ({}) vs {} ({})\n",
        names.0, sa.file, names.1, sb.file
    );
    print!(
        "{}",
        table(
            &format!(
                "direct steady state ({} and {} Newton iterations, {:.1} and {:.1} ms):",
                ra.iterations,
                rb.iterations,
                wa * 1e3,
                wb * 1e3
            ),
            names,
            &direct
        )
    );
    println!("\ncoupling-joint misalignment against the allowed range (seed 002 Table 2):");
    print!("{}", limits_text(names, &sa, &da, &db));
    if !db.isolators.is_empty() {
        println!("\nisolator loads in {} (force on the case, N):", names.1);
        for i in &db.isolators {
            println!(
                "  {:<10} {:>14.2} {:>14.2} {:>14.2}   |F| {:>14.2}",
                i.name, i.force_n[0], i.force_n[1], i.force_n[2], i.magnitude_n
            );
        }
    }
    for sus in suspensions.iter().flatten() {
        println!(
            "\nsuspended gearbox modes (seed 002 s. 6; closed form eq. 1, coupled 6x6, full model):"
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
        let an = &sa.spec.analysis;
        let schedule = if ta.fixed_schedule {
            format!(
                "the paper's schedule: settle {:.2} s, then average {:.2} s",
                an.settle_window.unwrap_or(0.0),
                an.average_window.unwrap_or(0.0)
            )
        } else {
            let when = |t: &super::transient::TransientOutcome| {
                t.settled_at
                    .map(|s| format!("{s:.2} s"))
                    .unwrap_or_else(|| "not settled".into())
            };
            format!("stationary at {} and {}, then averaged", when(ta), when(tb))
        };
        print!(
            "{}",
            table(
                &format!(
                    "time integration ({schedule}; {:.1} and {:.1} s wall; Fig. 9 quantities and GB1, GB2, all in --json):",
                    ta.wall_s, tb.wall_s
                ),
                names,
                &tr[..tr.len().min(9)]
            )
        );
        for (n, t) in [(names.0, ta), (names.1, tb)] {
            if let Some((body, d)) = &t.speed_drift {
                println!(
                    "  {n}: largest speed drift across the averaging window (second half vs first): {d:.2e} ({body})"
                );
            }
        }
        // how far the averaged run is from the direct steady state
        println!("time-integrated vs direct steady state (relative difference):");
        for (d, t) in direct.iter().zip(tr.iter()).take(9) {
            let rel = |x: f64, y: f64| {
                if x != 0.0 {
                    (y - x) / x.abs()
                } else {
                    f64::NAN
                }
            };
            println!(
                "  {:<34} {:>12.3e} {:>12.3e}",
                d.quantity,
                rel(d.a, t.a),
                rel(d.b, t.b)
            );
        }
    }
    for f in &files {
        println!("wrote {f}");
    }
    println!("\ntotal {:.2} s", wall);
    Ok(())
}
