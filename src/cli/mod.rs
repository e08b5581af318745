//! The `driveline` command line (clap derive). Each command is one file with an `Args`
//! struct and an `execute` function; adding a command is that file plus one variant of
//! [`Command`] (and its arm in [`Command::execute`]).
//!
//! Contract (DESIGN.md): every command takes a scenario path or a built-in name; prints a
//! human-readable table, or with `--json` one JSON document on stdout (stable keys, SI
//! units, the scenario's names); errors go to stderr with a non-zero exit code.

pub mod align;
pub mod campbell;
pub mod check;
pub mod compare;
pub mod frf;
pub mod modes;
pub mod run;
pub mod steady;
pub mod summary;
pub mod sweep;
pub mod synthesize;
pub mod tmm;
pub mod transient;

use clap::{Parser, Subcommand};
use driveline::analyses::settle::SettleError;
use driveline::analyses::suspension_full::SuspensionFullError;
use driveline::analyses::synthesis::SynthesisError;
use driveline::error::SolveError;
use driveline::io::scenario::{BUILTIN, ScenarioError};
use std::process::ExitCode;

const OVERVIEW: &str = "\
driveline: multibody dynamics of geared propulsion trains (gas turbines, gearbox on hard or
resilient mounts, flexible shaft line, propeller).

A train is described in a scenario file: URDF-like XML with links (bodies), joints and
drivetrain extension elements (bearings, bushings, mounts, couplings, gear meshes, loads,
flexible bodies, analysis settings). The schema is documented in scenarios/README.md.

Commands:
  driveline compare [A B] [--json] [--out DIR]  two scenarios side by side (default: the
                                               reference gearbox hard-mounted vs resilient)
  driveline steady SCENARIO [--json]           direct steady state
  driveline run SCENARIO [--json] [--out DIR]  time integration, settled and averaged
  driveline check SCENARIO [--json]            validate and summarise a scenario
  driveline tmm | align | sweep SCENARIO ...   transfer-matrix modes, shaft alignment,
                                               coupling stiffness x speed sweep (--shard, --merge)
  driveline modes|campbell|frf|synthesize ...  modes, Campbell diagram, frequency response,
                                               suspension synthesis (the reduction-gear paper, s. 6)

SCENARIO is a file path or a built-in scenario name.";

/// The command line.
#[derive(Parser, Debug)]
#[command(name = "driveline", version, about = "Multibody dynamics of geared propulsion trains", long_about = OVERVIEW)]
pub struct Cli {
    /// The command (none: print an overview).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// One command.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Validate a scenario and summarise its model (bodies, elements, DOFs, masses, warnings).
    Check(check::CheckArgs),
    /// Run the generalized-alpha transient with the scenario's analysis settings.
    Run(run::RunArgs),
    /// The direct steady state (Newton on the equilibrium in the rotating configuration).
    Steady(steady::SteadyArgs),
    /// Two scenarios side by side (default: the reference hard-mounted vs resilient).
    Compare(compare::CompareArgs),
    /// Transfer-matrix free vibration of the scenario's shaft line (the couplings paper).
    Tmm(tmm::TmmArgs),
    /// Shaft alignment of a beam line: reactions, influence coefficients, lines.
    Align(align::AlignArgs),
    /// Parameter x speed sweep of the torsional chain (shardable, mergeable).
    Sweep(sweep::SweepArgs),
    /// Modes about the steady state (and the suspension modes beside the 6x6 and closed form).
    Modes(modes::ModesArgs),
    /// Campbell diagram over a speed range.
    Campbell(campbell::CampbellArgs),
    /// Frequency response to a harmonic force or torque.
    Frf(frf::FrfArgs),
    /// Suspension synthesis (the reduction-gear paper, section 6), Table 3-like history.
    Synthesize(synthesize::SynthesizeArgs),
}

impl Command {
    /// Run the command.
    pub fn execute(&self) -> Result<(), CliError> {
        match self {
            Command::Check(a) => check::execute(a),
            Command::Run(a) => run::execute(a),
            Command::Steady(a) => steady::execute(a),
            Command::Compare(a) => compare::execute(a),
            Command::Tmm(a) => tmm::execute(a),
            Command::Align(a) => align::execute(a),
            Command::Sweep(a) => sweep::execute(a),
            Command::Modes(a) => modes::execute(a),
            Command::Campbell(a) => campbell::execute(a),
            Command::Frf(a) => frf::execute(a),
            Command::Synthesize(a) => synthesize::execute(a),
        }
    }
}

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The scenario is invalid (message has file:line).
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// A solver failed.
    #[error("{0}")]
    Solve(String),
    /// The direct steady state of a scenario failed.
    #[error("{file}: steady state failed: {source}")]
    Steady {
        /// The scenario's file (or built-in name).
        file: String,
        /// Why (boxed: it is large, and errors are the rare path).
        source: Box<SolveError>,
    },
    /// The time integration of a scenario failed.
    #[error("{file}: {source}")]
    Run {
        /// The scenario's file (or built-in name).
        file: String,
        /// Why (boxed: it is large, and errors are the rare path).
        source: Box<SettleError>,
    },
    /// The suspension modes of a scenario failed.
    #[error("{file}: suspension modes: {source}")]
    Suspension {
        /// The scenario's file (or built-in name).
        file: String,
        /// Why (boxed: it is large, and errors are the rare path).
        source: Box<SuspensionFullError>,
    },
    /// The suspension synthesis of a scenario failed.
    #[error("{file}: {source}")]
    Synthesis {
        /// The scenario's file (or built-in name).
        file: String,
        /// Why (boxed: it is large, and errors are the rare path).
        source: Box<SynthesisError>,
    },
    /// A command-line option has a value the command cannot use.
    #[error("{flag}: {reason}")]
    Argument {
        /// The option, e.g. `--end-time`.
        flag: &'static str,
        /// What is wrong with its value.
        reason: String,
    },
    /// Writing results failed.
    #[error("{0}")]
    Output(String),
}

fn overview() -> String {
    let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
    format!(
        "{OVERVIEW}\nBuilt-in scenarios: {}.\n\nRun 'driveline help COMMAND' for a command's options.\n",
        names.join(", ")
    )
}

/// Parse the arguments and run; exit code 0 on success, 1 on a failed command, 2 on a
/// usage error.
pub fn main() -> ExitCode {
    // The parallel work is ours (Campbell speeds, shooting columns, study points, on rayon);
    // faer's own threads inside dense products of a few hundred rows cost more than they
    // save and oversubscribe the cores (steady resilient: 105 ms CPU with them, 57 without).
    faer::set_global_parallelism(faer::Par::Seq);
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        None => {
            print!("{}", overview());
            ExitCode::SUCCESS
        }
        Some(cmd) => match cmd.execute() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(1)
            }
        },
    }
}

/// Print `value` as one JSON document on stdout.
pub(crate) fn print_json(value: &serde_json::Value) -> Result<(), CliError> {
    let s = serde_json::to_string_pretty(value).map_err(|e| CliError::Output(e.to_string()))?;
    println!("{s}");
    Ok(())
}
