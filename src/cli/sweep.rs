//! `driveline sweep SCENARIO --param ELEMENT.ATTRIBUTE --values a,b,c|FROM:TO:N [--unit U]
//! [--speeds ...] [--orders 1,2] [--shard i/n] [--json] [--out DIR]` and
//! `driveline sweep --merge FILE...`: a parameter sweep of the scenario's torsional chain
//! ([`driveline::analyses::chain_sweep`]: natural frequencies against the parameter, and
//! the forced response over parameter x speed).
//!
//! This file parses the arguments (values with units), reads and writes the documents and
//! charts and prints the table. `--loss-factor` (default 0.04 = 2 x the reference's modal
//! damping ratio 0.02) gives the same resonant amplification as the reference for a mode
//! whose strain energy is in the springs. A shard `i/n` computes the points `i, i + n, ...`
//! and prints them with the sweep's definition; `--merge` prints the same document the
//! whole sweep prints, bit for bit.

use super::{CliError, print_json};
use driveline::analyses::chain_sweep::{self, SweepDef, SweepDoc, SweepPoint};
use driveline::analyses::study::Shard;
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::units::Dim;
use driveline::io::scenario::{Scenario, units};
use std::path::{Path, PathBuf};

/// Arguments of `sweep`.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// Scenario file or built-in name (not with --merge).
    #[arg(required_unless_present = "merge")]
    pub scenario: Option<String>,
    /// The parameter, `ELEMENT.ATTRIBUTE`: a coupling's `torsional_stiffness` or
    /// `torsional_damping`, a torsional spring's `stiffness` or `damping`.
    #[arg(long, required_unless_present = "merge")]
    pub param: Option<String>,
    /// Values: a list `a,b,c` or `FROM:TO:N` (N evenly spaced values, ends included).
    #[arg(long, required_unless_present = "merge", allow_hyphen_values = true)]
    pub values: Option<String>,
    /// Unit of the values (e.g. "N m/deg"; default SI).
    #[arg(long)]
    pub unit: Option<String>,
    /// Shaft speeds (rpm), a list or FROM:TO:N: adds the forced response.
    #[arg(long)]
    pub speeds: Option<String>,
    /// Excitation orders (multiples of the shaft speed).
    #[arg(long, default_value = "1")]
    pub orders: String,
    /// Natural frequencies per point.
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
    /// Hysteretic loss factor of every in-line spring in the forced response.
    #[arg(long, default_value_t = 0.04)]
    pub loss_factor: f64,
    /// Compute shard i of n (0-based), e.g. 2/8.
    #[arg(long)]
    pub shard: Option<String>,
    /// Merge shard documents (files written by --json or --out) into the whole sweep.
    #[arg(long, num_args = 1.., conflicts_with_all = ["scenario", "param", "values", "speeds", "shard"])]
    pub merge: Option<Vec<PathBuf>>,
    /// Print one JSON document on stdout.
    #[arg(long)]
    pub json: bool,
    /// Write sweep.json (or shard_I_of_N.json) and charts (SVG and PNG) here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn bad(s: String) -> CliError {
    CliError::Solve(s)
}

/// Why a list of values (`a,b,c` or `FROM:TO:N`) cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ValuesError {
    /// A value with a bad number or unit.
    #[error(transparent)]
    Unit(#[from] units::UnitError),
    /// The N of `FROM:TO:N` is not a count.
    #[error("'{count}' in '{text}' is not a count")]
    NotACount {
        /// the N given
        count: String,
        /// the whole text
        text: String,
    },
    /// `FROM:TO:N` with N below 2.
    #[error("'{text}': FROM:TO:N needs N >= 2")]
    TooFewPoints {
        /// the whole text
        text: String,
    },
    /// Neither form.
    #[error("'{text}' is neither a list a,b,c nor FROM:TO:N")]
    Form {
        /// the whole text
        text: String,
    },
}

/// Parse `a,b,c` or `FROM:TO:N` with an optional unit of dimension `dim`.
pub fn parse_values(text: &str, unit: Option<&str>, dim: Dim) -> Result<Vec<f64>, ValuesError> {
    let one = |t: &str| -> Result<f64, ValuesError> {
        let s = match unit {
            Some(u) => format!("{} {u}", t.trim()),
            None => t.trim().to_string(),
        };
        Ok(units::parse(&s, Some(1), dim)?[0])
    };
    let parts: Vec<&str> = text.split(':').collect();
    let v = match parts.as_slice() {
        [a, b, n] => {
            let (a, b) = (one(a)?, one(b)?);
            let n: usize = n.trim().parse().map_err(|_| ValuesError::NotACount {
                count: n.to_string(),
                text: text.to_string(),
            })?;
            if n < 2 {
                return Err(ValuesError::TooFewPoints {
                    text: text.to_string(),
                });
            }
            (0..n)
                .map(|i| {
                    if i + 1 == n {
                        b
                    } else {
                        a + (b - a) * i as f64 / (n - 1) as f64
                    }
                })
                .collect()
        }
        [_] => text.split(',').map(one).collect::<Result<Vec<_>, _>>()?,
        _ => {
            return Err(ValuesError::Form {
                text: text.to_string(),
            });
        }
    };
    Ok(v)
}

fn dim_of(param: &str) -> Dim {
    if param.ends_with("damping") {
        Dim::RotationalDamping
    } else {
        Dim::RotationalStiffness
    }
}

/// Run `sweep`.
pub fn execute(a: &SweepArgs) -> Result<(), CliError> {
    let doc = if let Some(files) = &a.merge {
        let mut docs = Vec::new();
        for f in files {
            let text = std::fs::read_to_string(f)
                .map_err(|e| bad(format!("{}: cannot read: {e}", f.display())))?;
            let d: SweepDoc = serde_json::from_str(&text)
                .map_err(|e| bad(format!("{}: not a sweep shard document: {e}", f.display())))?;
            docs.push(d);
        }
        chain_sweep::merge(docs).map_err(|e| bad(format!("sweep --merge: {e}")))?
    } else {
        // clap requires these without --merge; a library caller gets an error, not a panic
        let missing = |what: &str| bad(format!("sweep needs {what} (or --merge FILES)"));
        let name = a.scenario.as_deref().ok_or_else(|| missing("a SCENARIO"))?;
        let sc = Scenario::open(name)?;
        let param = a.param.clone().ok_or_else(|| missing("--param"))?;
        let values = parse_values(
            a.values.as_deref().ok_or_else(|| missing("--values"))?,
            a.unit.as_deref(),
            dim_of(&param),
        )
        .map_err(|e| bad(format!("--values: {e}")))?;
        let speeds_rpm = match &a.speeds {
            Some(s) => {
                parse_values(s, None, Dim::Plain).map_err(|e| bad(format!("--speeds: {e}")))?
            }
            None => Vec::new(),
        };
        // flag-named messages here; the library checks the definition again
        if let Some(s) = speeds_rpm.iter().find(|s| !s.is_finite() || **s <= 0.0) {
            return Err(bad(format!("--speeds: {s} rpm must be > 0")));
        }
        let orders = a
            .orders
            .split(',')
            .map(|t| match t.trim().parse::<u32>() {
                Ok(n) if n > 0 => Ok(n),
                _ => Err(bad(format!("--orders: '{t}' is not an order >= 1"))),
            })
            .collect::<Result<Vec<_>, _>>()?;
        if a.modes == 0 {
            return Err(bad("--modes must be at least 1".into()));
        }
        if !(a.loss_factor.is_finite() && a.loss_factor >= 0.0) {
            return Err(bad(format!("--loss-factor {} must be >= 0", a.loss_factor)));
        }
        let def = SweepDef {
            scenario: sc.spec.name.clone(),
            file: sc.file.clone(),
            param: param.clone(),
            values,
            speeds_rpm,
            orders,
            modes: a.modes,
            loss_factor: a.loss_factor,
        };
        // the parameter must exist before any point runs (error at the scenario)
        chain_sweep::set_param(&mut sc.spec.clone(), &param, def.values[0])
            .map_err(|e| bad(format!("{}: {e}", sc.file)))?;
        let shard = match &a.shard {
            Some(s) => Some(Shard::parse(s).map_err(|e| bad(format!("--shard: {e}")))?),
            None => None,
        };
        chain_sweep::run(&sc.spec, def, shard)
            .map_err(|e| bad(format!("{}: sweep: {e}", sc.file)))?
    };
    if let Some(dir) = &a.out {
        write_out(dir, &doc)?;
    }
    if a.json {
        let v = serde_json::to_value(&doc).map_err(|e| CliError::Output(e.to_string()))?;
        return print_json(&v);
    }
    print_table(&doc);
    Ok(())
}

fn print_table(doc: &SweepDoc) {
    let d = &doc.sweep;
    println!(
        "sweep of {} ({}): {} = {} values{}{}",
        d.scenario,
        d.file,
        d.param,
        d.values.len(),
        if d.speeds_rpm.is_empty() {
            String::new()
        } else {
            format!(
                " x {} speeds x {} orders",
                d.speeds_rpm.len(),
                d.orders.len()
            )
        },
        doc.shard
            .map(|s| format!(
                ", shard {}/{} ({} points)",
                s.index,
                s.count,
                doc.points.len()
            ))
            .unwrap_or_default()
    );
    let mut last = usize::MAX;
    for p in &doc.points {
        let iv = d.indices(p.index).0;
        if iv != last {
            let f: Vec<String> = p.frequencies_hz.iter().map(|f| format!("{f:.3}")).collect();
            println!(
                "{} = {:e}: natural frequencies {} Hz",
                d.param,
                p.value,
                f.join(", ")
            );
            last = iv;
        }
        if let (Some(r), Some(n), Some(a)) = (p.rpm, p.order, p.twist_amplitude_deg) {
            println!("  {r:>10.1} rpm  order {n}  twist amplitude {a:.6e} deg");
        }
    }
}

fn write_out(dir: &Path, doc: &SweepDoc) -> Result<(), CliError> {
    let err = |e: std::io::Error| CliError::Output(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(err)?;
    let name = match doc.shard {
        Some(s) => format!("shard_{}_of_{}.json", s.index, s.count),
        None => "sweep.json".into(),
    };
    let text = serde_json::to_string_pretty(doc).map_err(|e| CliError::Output(e.to_string()))?;
    driveline::io::atomic::write_atomic(&dir.join(name), text.as_bytes()).map_err(err)?;
    if doc.shard.is_some() {
        return Ok(()); // charts of the whole sweep only
    }
    let d = &doc.sweep;
    let pl = |e: driveline::io::plot::PlotError| CliError::Output(e.to_string());
    // natural frequencies against the parameter (the UUV shaft paper, Table 2 trend)
    let mut per_value: Vec<&SweepPoint> = Vec::new();
    for p in &doc.points {
        if per_value.last().is_none_or(|q| q.value != p.value) {
            per_value.push(p);
        }
    }
    let mut chart = Chart::new("natural frequencies", &d.param, "frequency (Hz)");
    for m in 0..d.modes {
        chart = chart.series(Series::new(
            format!("mode {}", m + 1),
            per_value.iter().map(|p| p.value).collect(),
            per_value
                .iter()
                .map(|p| p.frequencies_hz.get(m).copied().unwrap_or(f64::NAN))
                .collect(),
        ));
    }
    chart.write(&dir.join("frequencies")).map_err(pl)?;
    // twist amplitude against speed, one line per value and order (the UUV shaft paper, Figs. 9-11)
    if !d.speeds_rpm.is_empty() {
        for &n in &d.orders {
            let mut chart = Chart::new(
                format!("twist amplitude, order {n}"),
                "speed (rpm)",
                "amplitude (deg)",
            );
            for (iv, v) in d.values.iter().enumerate() {
                let pts: Vec<&SweepPoint> = doc
                    .points
                    .iter()
                    .filter(|p| d.indices(p.index).0 == iv && p.order == Some(n))
                    .collect();
                chart = chart.series(Series::new(
                    format!("{v:.4e}"),
                    pts.iter().filter_map(|p| p.rpm).collect(),
                    pts.iter().filter_map(|p| p.twist_amplitude_deg).collect(),
                ));
            }
            chart
                .write(&dir.join(format!("amplitude_order{n}")))
                .map_err(pl)?;
        }
    }
    Ok(())
}
