//! `driveline sweep SCENARIO --param ELEMENT.ATTRIBUTE --values a,b,c|FROM:TO:N [--unit U]
//! [--speeds ...] [--orders 1,2] [--shard i/n] [--json] [--out DIR]` and
//! `driveline sweep --merge FILE...`: a parameter sweep of the scenario's torsional chain
//! (seed 001, Table 2 and Figs. 9-11: natural frequency against coupling stiffness, and the
//! forced response over stiffness x speed).
//!
//! Each grid point sets the parameter on a copy of the scenario, maps it to its torsional
//! transfer-matrix chain ([`from_spec::torsional_chain`]) and computes the first `--modes`
//! natural frequencies; with `--speeds` (rpm) it also computes, for each excitation order
//! `n`, the steady amplitude of the twist across the swept element under a 1 N m harmonic
//! torque at `n x rpm / 60` Hz on the last station of the chain (reference-uuv.md, "Forced-
//! response definition": the ripple at the stern end), with a hysteretic loss factor
//! `--loss-factor` on every in-line spring (default 0.04 = 2 x the reference's modal
//! damping ratio 0.02: the same resonant amplification for a mode whose strain energy is in
//! the springs).
//!
//! Points are numbered value-major, then speed, then order; a shard `i/n` computes the
//! points `i, i + n, ...` (round robin, [`Shard`]) and prints them with the sweep's
//! definition; `--merge` checks that the shards belong to one sweep, each once, and prints
//! the same document the whole sweep prints. Every point is a pure, single-threaded
//! function of the definition and its index, so merged shards equal the whole sweep bit
//! for bit (`serde_json` float round trip).

use super::{CliError, print_json};
use driveline::analyses::sweep::Shard;
use driveline::analyses::tmm::from_spec::SpecChain;
use driveline::analyses::tmm::{C64, Item, Point, ResponseOptions, forced_response, from_spec};
use driveline::io::plot::{Chart, Series};
use driveline::io::scenario::units::Dim;
use driveline::io::scenario::{Scenario, units};
use driveline::spec::{CouplingKindSpec, ModelSpec};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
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

/// The definition of a sweep (everything a point depends on).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDef {
    /// scenario name
    pub scenario: String,
    /// where it was read
    pub file: String,
    /// `ELEMENT.ATTRIBUTE`
    pub param: String,
    /// values (SI)
    pub values: Vec<f64>,
    /// speeds (rpm); empty: natural frequencies only
    pub speeds_rpm: Vec<f64>,
    /// excitation orders
    pub orders: Vec<u32>,
    /// natural frequencies per point
    pub modes: usize,
    /// loss factor of the forced response
    pub loss_factor: f64,
}

impl SweepDef {
    /// Number of grid points.
    pub fn len(&self) -> usize {
        if self.speeds_rpm.is_empty() {
            self.values.len()
        } else {
            self.values.len() * self.speeds_rpm.len() * self.orders.len()
        }
    }
    /// Whether the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// `(value index, speed index, order index)` of point `i`.
    fn indices(&self, i: usize) -> (usize, Option<(usize, usize)>) {
        if self.speeds_rpm.is_empty() {
            return (i, None);
        }
        let (ns, no) = (self.speeds_rpm.len(), self.orders.len());
        (i / (ns * no), Some(((i / no) % ns, i % no)))
    }
}

/// One grid point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// grid index
    pub index: usize,
    /// parameter value (SI)
    pub value: f64,
    /// first natural frequencies (Hz)
    pub frequencies_hz: Vec<f64>,
    /// shaft speed (rpm), with `--speeds`
    pub rpm: Option<f64>,
    /// excitation order
    pub order: Option<u32>,
    /// excitation frequency (Hz)
    pub excitation_hz: Option<f64>,
    /// steady twist amplitude across the swept element (rad)
    pub twist_amplitude_rad: Option<f64>,
    /// the same in degrees (the seed's unit)
    pub twist_amplitude_deg: Option<f64>,
}

/// A sweep, or one shard of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDoc {
    /// `driveline-sweep` or `driveline-sweep-shard`
    pub kind: String,
    /// the definition
    pub sweep: SweepDef,
    /// which shard (none for a whole sweep)
    pub shard: Option<Shard>,
    /// the points, ascending index
    pub points: Vec<SweepPoint>,
}

fn bad(s: String) -> CliError {
    CliError::Solve(s)
}

/// Parse `a,b,c` or `FROM:TO:N` with an optional unit of dimension `dim`.
pub fn parse_values(text: &str, unit: Option<&str>, dim: Dim) -> Result<Vec<f64>, String> {
    let one = |t: &str| -> Result<f64, String> {
        let s = match unit {
            Some(u) => format!("{} {u}", t.trim()),
            None => t.trim().to_string(),
        };
        units::parse(&s, Some(1), dim).map(|v| v[0])
    };
    let parts: Vec<&str> = text.split(':').collect();
    let v = match parts.as_slice() {
        [a, b, n] => {
            let (a, b) = (one(a)?, one(b)?);
            let n: usize = n
                .trim()
                .parse()
                .map_err(|_| format!("'{n}' in '{text}' is not a count"))?;
            if n < 2 {
                return Err(format!("'{text}': FROM:TO:N needs N >= 2"));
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
        _ => return Err(format!("'{text}' is neither a list a,b,c nor FROM:TO:N")),
    };
    if v.is_empty() {
        return Err("no values".into());
    }
    Ok(v)
}

/// Set `param` (`ELEMENT.ATTRIBUTE`) to `value` on `spec`.
fn set_param(spec: &mut ModelSpec, param: &str, value: f64) -> Result<(), String> {
    let (el, attr) = param
        .split_once('.')
        .ok_or_else(|| format!("--param '{param}' is not ELEMENT.ATTRIBUTE"))?;
    if let Some(c) = spec.couplings.iter_mut().find(|c| c.name == el) {
        let t = match &mut c.kind {
            CouplingKindSpec::Gear { torsion, .. }
            | CouplingKindSpec::Disc { torsion, .. }
            | CouplingKindSpec::Diaphragm { torsion, .. }
            | CouplingKindSpec::Elastomeric { torsion, .. } => torsion,
            k => {
                return Err(format!(
                    "coupling '{el}' is a {} coupling: it has no torsional spring to sweep",
                    k.type_name()
                ));
            }
        };
        match attr {
            "torsional_stiffness" => t.stiffness = value,
            "torsional_damping" => t.damping = value,
            _ => {
                return Err(format!(
                    "coupling '{el}': cannot sweep '{attr}' (torsional_stiffness, torsional_damping)"
                ));
            }
        }
        return Ok(());
    }
    if let Some(s) = spec.torsional_springs.iter_mut().find(|s| s.name == el) {
        match attr {
            "stiffness" => s.stiffness = value,
            "damping" => s.damping = value,
            _ => {
                return Err(format!(
                    "torsional_spring '{el}': cannot sweep '{attr}' (stiffness, damping)"
                ));
            }
        }
        return Ok(());
    }
    Err(format!(
        "--param '{param}': no coupling or torsional spring named '{el}'"
    ))
}

fn dim_of(param: &str) -> Dim {
    if param.ends_with("damping") {
        Dim::RotationalDamping
    } else {
        Dim::RotationalStiffness
    }
}

/// The chain of `spec` with `param` = `value`, and the stations flanking the element.
fn chain_for(spec: &ModelSpec, def: &SweepDef, value: f64) -> Result<(SpecChain, usize), String> {
    let mut s = spec.clone();
    set_param(&mut s, &def.param, value)?;
    let c = from_spec::torsional_chain(&s).map_err(|e| e.to_string())?;
    let el = def.param.split('.').next().unwrap_or("");
    let j = c
        .springs
        .iter()
        .position(|(names, _, _)| names.iter().any(|n| n == el))
        .ok_or_else(|| format!("'{el}' is not an in-line spring of the torsional chain"))?;
    Ok((c, j))
}

fn first_frequencies(c: &SpecChain, n: usize) -> Result<Vec<f64>, String> {
    let fv = super::tmm::first_modes(c, n)?;
    Ok(fv.frequencies_hz().into_iter().take(n).collect())
}

/// The twist amplitude across spring `j` of `c` under 1 N m at `f_hz` on the last station.
fn twist_amplitude(c: &SpecChain, j: usize, f_hz: f64, eta: f64) -> Result<f64, String> {
    let mut chain = c.chain.clone();
    for it in &mut chain.items {
        if let Item::Point(Point::Series(s)) = it {
            s.loss_factor = eta;
        }
    }
    chain
        .items
        .push(Item::Point(Point::Force(C64::new(1.0, 0.0))));
    let r =
        forced_response(&chain, f_hz, &ResponseOptions::default()).map_err(|e| e.to_string())?;
    let at = |name: &str| {
        r.at(name)
            .map(|s| s[0])
            .ok_or_else(|| format!("station '{name}' not in the response"))
    };
    Ok((at(&c.stations[j + 1])? - at(&c.stations[j])?).norm())
}

/// Compute the points `idx` of a sweep of `spec`.
pub fn compute(spec: &ModelSpec, def: &SweepDef, idx: &[usize]) -> Result<Vec<SweepPoint>, String> {
    // chains and frequencies once per value that a point needs
    let mut need: Vec<usize> = idx.iter().map(|&i| def.indices(i).0).collect();
    need.sort();
    need.dedup();
    let per_value: Vec<(usize, SpecChain, usize, Vec<f64>)> = need
        .par_iter()
        .map(|&iv| {
            let (c, j) = chain_for(spec, def, def.values[iv])?;
            let f = first_frequencies(&c, def.modes)?;
            Ok((iv, c, j, f))
        })
        .collect::<Result<_, String>>()?;
    idx.par_iter()
        .map(|&i| {
            let (iv, so) = def.indices(i);
            let (_, c, j, f) = per_value
                .iter()
                .find(|p| p.0 == iv)
                .ok_or_else(|| format!("point {i}: value {iv} has no chain"))?;
            let mut p = SweepPoint {
                index: i,
                value: def.values[iv],
                frequencies_hz: f.clone(),
                rpm: None,
                order: None,
                excitation_hz: None,
                twist_amplitude_rad: None,
                twist_amplitude_deg: None,
            };
            if let Some((is, io)) = so {
                let (rpm, n) = (def.speeds_rpm[is], def.orders[io]);
                let fx = rpm / 60.0 * f64::from(n);
                let a = twist_amplitude(c, *j, fx, def.loss_factor)
                    .map_err(|e| format!("point {i} ({rpm} rpm, order {n}): {e}"))?;
                p.rpm = Some(rpm);
                p.order = Some(n);
                p.excitation_hz = Some(fx);
                p.twist_amplitude_rad = Some(a);
                p.twist_amplitude_deg = Some(a.to_degrees());
            }
            Ok(p)
        })
        .collect()
}

/// Join shard documents into the whole sweep.
pub fn merge(docs: Vec<SweepDoc>) -> Result<SweepDoc, String> {
    let first = docs.first().ok_or("no shards to merge")?;
    let def = first.sweep.clone();
    let count = first.shard.map(|s| s.count).ok_or("not a shard document")?;
    let mut seen = vec![false; count];
    let mut slots: Vec<Option<SweepPoint>> = vec![None; def.len()];
    for d in docs {
        let s = d.shard.ok_or("a document is a whole sweep, not a shard")?;
        if d.sweep != def {
            return Err("the shards belong to different sweeps".into());
        }
        if s.count != count {
            return Err(format!("shard counts differ ({} and {count})", s.count));
        }
        if std::mem::replace(&mut seen[s.index], true) {
            return Err(format!("shard {}/{count} given twice", s.index));
        }
        for p in d.points {
            if p.index >= slots.len() || p.index % count != s.index {
                return Err(format!(
                    "point {} does not belong to shard {}/{count}",
                    p.index, s.index
                ));
            }
            let i = p.index;
            slots[i] = Some(p);
        }
    }
    if let Some(m) = seen.iter().position(|s| !s) {
        return Err(format!("shard {m}/{count} is missing"));
    }
    let points = slots
        .into_iter()
        .enumerate()
        .map(|(i, p)| p.ok_or_else(|| format!("point {i} is missing")))
        .collect::<Result<_, _>>()?;
    Ok(SweepDoc {
        kind: "driveline-sweep".into(),
        sweep: def,
        shard: None,
        points,
    })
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
        merge(docs).map_err(|e| bad(format!("sweep --merge: {e}")))?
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
        set_param(&mut sc.spec.clone(), &param, def.values[0])
            .map_err(|e| bad(format!("{}: {e}", sc.file)))?;
        let shard = match &a.shard {
            Some(s) => Some(Shard::parse(s).map_err(|e| bad(format!("--shard: {e}")))?),
            None => None,
        };
        let idx: Vec<usize> = (0..def.len())
            .filter(|i| shard.is_none_or(|s| i % s.count == s.index))
            .collect();
        let points =
            compute(&sc.spec, &def, &idx).map_err(|e| bad(format!("{}: sweep: {e}", sc.file)))?;
        SweepDoc {
            kind: if shard.is_some() {
                "driveline-sweep-shard"
            } else {
                "driveline-sweep"
            }
            .into(),
            sweep: def,
            shard,
            points,
        }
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
    // natural frequencies against the parameter (seed 001 Table 2 trend)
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
    // twist amplitude against speed, one line per value and order (seed 001 Figs. 9-11)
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
