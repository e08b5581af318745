//! `driveline steady SCENARIO`: the direct steady state (Newton on the equilibrium in the
//! rotating configuration) and its report.

use super::{CliError, print_json};
use driveline::analyses::report::{DirectSteadyState, SteadyStateReport, direct_steady_state};
use driveline::io::scenario::Scenario;
use driveline::model::Model;
use serde_json::json;

/// Arguments of `steady`.
#[derive(clap::Args, Debug)]
pub struct SteadyArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write `<scenario>_steady_state.json` (the `--json` document) and CSV tables of the
    /// bearing and isolator loads and of the meshes into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<std::path::PathBuf>,
}

/// Write the JSON document and the CSV tables of `report` into `dir` (each file atomically);
/// returns the paths written.
fn write_tables(
    dir: &std::path::Path,
    name: &str,
    doc: &serde_json::Value,
    report: &SteadyStateReport,
) -> Result<Vec<String>, CliError> {
    let io = |e: std::io::Error| CliError::Output(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(io)?;
    let stem = super::transient::file_stem(name);
    let mut files = Vec::new();
    let mut put = |file: String, text: String| -> Result<(), CliError> {
        let path = dir.join(file);
        driveline::io::atomic::write_atomic(&path, text.as_bytes())
            .map_err(|e| CliError::Output(format!("{}: {e}", path.display())))?;
        files.push(path.display().to_string());
        Ok(())
    };
    let json = serde_json::to_string_pretty(doc).map_err(|e| CliError::Output(e.to_string()))?;
    put(format!("{stem}_steady_state.json"), json + "\n")?;
    let mut loads = String::from("element,kind,force_x_n,force_y_n,force_z_n,magnitude_n\n");
    for (kind, set) in [
        ("bearing", &report.bearings),
        ("isolator", &report.isolators),
    ] {
        for b in set {
            let f = b.force_n;
            loads += &format!(
                "{},{kind},{:e},{:e},{:e},{:e}\n",
                b.name, f[0], f[1], f[2], b.magnitude_n
            );
        }
    }
    put(format!("{stem}_loads.csv"), loads)?;
    let mut meshes =
        String::from("element,transmission_error_rad,mesh_deflection_rad,moment_nm,force_n\n");
    for m in &report.meshes {
        meshes += &format!(
            "{},{:e},{:e},{:e},{:e}\n",
            m.name, m.transmission_error_rad, m.mesh_deflection_rad, m.moment_nm, m.force_n
        );
    }
    put(format!("{stem}_meshes.csv"), meshes)?;
    Ok(files)
}

/// The direct steady state of `model` (compiled from `sc`), its failure located in `sc`.
pub(crate) fn direct(sc: &Scenario, model: &Model) -> Result<DirectSteadyState, CliError> {
    direct_steady_state(&sc.spec, model).map_err(|source| CliError::Steady {
        file: sc.file.clone(),
        source: Box::new(source),
    })
}

/// Run `steady`.
pub fn execute(a: &SteadyArgs) -> Result<(), CliError> {
    let sc = Scenario::open(&a.scenario)?;
    let direct = direct(&sc, &sc.compile()?)?;
    let (report, rep, wall) = (&direct.report, &direct.solver, direct.wall_s);
    let doc = json!({
            "scenario": sc.spec.name,
            "file": sc.file,
            "steady_state": report,
            "convergence": {
                "iterations": rep.iterations,
                "speed_scale": rep.speed_scale,
                "residual_force_n": rep.residual_force,
                "residual_constraint": rep.residual_constraint,
                "speed_prescribed": rep.speed_prescribed,
            },
            "timing": {"wall_s": wall, "steps": 0},
            "warnings": sc.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
    });
    let files = match &a.out {
        Some(dir) => write_tables(dir, &sc.spec.name, &doc, report)?,
        None => Vec::new(),
    };
    if a.json {
        let mut doc = doc;
        doc["files"] = json!(files);
        return print_json(&doc);
    }
    for w in &sc.warnings {
        eprintln!("warning: {w}");
    }
    println!(
        "scenario {} ({}): direct steady state in {} Newton iterations, {:.3} ms (largest residual {:.2e} N, speed x {:.9})",
        sc.spec.name,
        sc.file,
        rep.iterations,
        wall * 1e3,
        rep.residual_force,
        rep.speed_scale
    );
    print!("{}", report.table());
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
