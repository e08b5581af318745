//! Time integration of a scenario for `run` and `compare` (the run itself is
//! [`driveline::analyses::settle::integrate`]): a progress bar on stderr, errors located in
//! the scenario, and the `--out` files of the sampled histories.

use super::CliError;
use driveline::analyses::settle::{SettleError, TransientRun};
use driveline::io::atomic::write_atomic;
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::Scenario;
use driveline::model::Model;
use driveline::solvers::sensors::Recorder;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::Path;

/// Integrate `model` (compiled from `sc`) with the scenario's analysis settings; a
/// progress bar on stderr unless `quiet`.
pub fn integrate(sc: &Scenario, model: &Model, quiet: bool) -> Result<TransientRun, CliError> {
    let an = &sc.spec.analysis;
    let n_steps = (an.end_time / an.step).ceil() as u64;
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::with_draw_target(Some(n_steps), ProgressDrawTarget::stderr())
    };
    if let Ok(style) = ProgressStyle::with_template(&format!(
        "{} {{bar:40}} {{pos}}/{{len}} steps, {{elapsed}} elapsed, ETA {{eta}}",
        sc.spec.name
    )) {
        bar.set_style(style);
    }
    // about 200 redraws per run
    let stride = (n_steps / 200).max(1);
    let run = driveline::analyses::settle::integrate(&sc.spec, model, &mut |count| {
        if count.is_multiple_of(stride) {
            bar.set_position(count);
        }
    });
    bar.finish_and_clear();
    run.map_err(|e| match e {
        SettleError::Output(e) => {
            CliError::Scenario(sc.error_at(&format!("output {}", e.index + 1), e.reason))
        }
        source => CliError::Run {
            file: sc.file.clone(),
            source: Box::new(source),
        },
    })
}

/// Write `--out DIR` results of one or more runs: `<scenario>_time_history.csv` per run,
/// and for every output channel an SVG and a PNG chart with one curve per run (for
/// `compare` the Fig. 9 histories of both scenarios on one chart). Returns the files.
pub fn write_histories(dir: &Path, runs: &[(&str, &Recorder)]) -> Result<Vec<String>, CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::Output(format!("cannot create {}: {e}", dir.display())))?;
    let mut files = Vec::new();
    for (name, rec) in runs {
        let path = dir.join(format!("{}_time_history.csv", file_stem(name)));
        write_atomic(&path, csv(rec).as_bytes())
            .map_err(|e| CliError::Output(format!("cannot write {}: {e}", path.display())))?;
        files.push(path.display().to_string());
    }
    let Some((_, first)) = runs.first() else {
        return Ok(files);
    };
    for channel in first.names() {
        let mut chart = Chart::new(channel.clone(), "time (s)", channel_unit(channel));
        for (name, rec) in runs {
            if let Some(v) = rec.channel(channel) {
                chart = chart.series(Series::new(*name, rec.time.clone(), v.to_vec()));
            }
        }
        let stem = dir.join(file_stem(channel));
        match chart.write(&stem) {
            Ok(paths) => files.extend(paths),
            // a channel that is NaN throughout has nothing to draw; its CSV column says so
            Err(driveline::io::plot::PlotError::Empty(_)) => {}
            Err(e) => return Err(CliError::Output(e.to_string())),
        }
    }
    Ok(files)
}

/// A file-name-safe version of a channel or scenario name.
pub(crate) fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The axis label of a channel, from the unit suffix of its quantity name.
fn channel_unit(channel: &str) -> String {
    let unit = if channel.ends_with("_rad_s") || channel.contains("speed") {
        "rad/s"
    } else if channel.ends_with("_rad") {
        "rad"
    } else if channel.ends_with("_nm") {
        "N m"
    } else if channel.ends_with("_n") {
        "N"
    } else if channel.ends_with("_m") || channel.contains("position") {
        "m"
    } else {
        ""
    };
    if unit.is_empty() {
        channel.to_string()
    } else {
        format!("{channel} ({unit})")
    }
}

/// CSV of a recorder (`time_s`, then one column per channel).
pub fn csv(rec: &Recorder) -> String {
    let mut s = String::from("time_s");
    for n in rec.names() {
        s.push(',');
        s.push_str(n);
    }
    s.push('\n');
    for (i, t) in rec.time.iter().enumerate() {
        s += &t.to_string();
        for ch in &rec.values {
            s.push(',');
            s += &ch[i].to_string();
        }
        s.push('\n');
    }
    s
}
