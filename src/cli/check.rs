//! `driveline check SCENARIO`: validate a scenario, compile its model and summarise it.

use super::summary::{check_json, check_text};
use super::{CliError, print_json};
use driveline::io::scenario::Scenario;

/// Arguments of `check`.
#[derive(clap::Args, Debug)]
pub struct CheckArgs {
    /// Scenario file or built-in name.
    pub scenario: String,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write `<scenario>_check.json` (the `--json` document) into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<std::path::PathBuf>,
}

/// Run `check`.
pub fn execute(a: &CheckArgs) -> Result<(), CliError> {
    let sc = Scenario::open(&a.scenario)?;
    let model = sc.compile()?;
    let doc = check_json(&sc, &model);
    if let Some(dir) = &a.out {
        let path = dir.join(format!(
            "{}_check.json",
            super::transient::file_stem(&sc.spec.name)
        ));
        let text =
            serde_json::to_string_pretty(&doc).map_err(|e| CliError::Output(e.to_string()))? + "\n";
        std::fs::create_dir_all(dir)
            .and_then(|()| driveline::io::atomic::write_atomic(&path, text.as_bytes()))
            .map_err(|e| CliError::Output(format!("{}: {e}", path.display())))?;
        if !a.json {
            println!("wrote {}", path.display());
        }
    }
    if a.json {
        print_json(&doc)
    } else {
        for w in &sc.warnings {
            eprintln!("warning: {w}");
        }
        print!("{}", check_text(&sc, &model));
        Ok(())
    }
}
