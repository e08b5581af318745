//! Fuzzing the commands behind the scenario reader (a seeded generator run as a test, like
//! `tests/fuzz_scenarios.rs`). Inputs are VALID models: the built-in scenarios (and every
//! `scenarios/*.urdf` that loads) mutated at the spec level, 1 to 3 mutations each:
//! a numeric attribute of any item scaled by 0.01x..100x (stiffness, damping, mass,
//! inertia, lengths, speeds, ...), a beam-line segment's diameters, modulus or density
//! scaled, an element removed, or duplicated under a new name, the initial speeds zeroed or
//! reversed, a prescribed speed zeroed or reversed, a beam line shortened or stretched, a
//! flexible body's interface moved to `ground` (a clamped end); a third of the models also
//! get a structural mutation (a body grounded by a fixed joint or freed of its joints, a
//! joint's kind swapped, a mount moved). The analysis end time is cut
//! to 20 steps (so `run` is a few steps) and the mutated spec is written with the project's
//! writer (`ModelSpec::to_xml`); only files that `driveline check` accepts are kept.
//!
//! On each kept model the built binary runs `steady`, `run`, `modes`, `campbell` at two
//! speeds, `frf` at two frequencies, `tmm` (the torsional chain, and each beam line in
//! torsion and bending), `align`, `sweep` of the first in-line torsional stiffness (x0.5,
//! x2) and, on a model with mounts, `synthesize` with 10
//! evaluations, every one with `--json` and a 20 s limit (the child is killed after it).
//! A run must exit 0 with a JSON document on stdout, or exit 1 with an `error:` message on
//! stderr that names the file or a `--flag`. Findings: exit 101 (a panic) or any other code,
//! a timeout, `NaN` or `inf` in stdout, a JSON document that does not parse, a `null` in
//! a `steady` result (serde_json writes a non-finite number as `null`), an error that
//! names neither the file nor a flag.
//!
//! Invariants, in-process on each kept model at rest (spins and prescribed speeds zeroed) at
//! its static equilibrium, where it has one: the frequency response at 0 Hz of every rigid
//! translation to a unit force equals the static influence (central differences of two
//! static solves with the force added to the scenario); an undamped model with a symmetric
//! stiffness has its eigenvalues on the real or imaginary axis; where every element touching
//! ground is a bearing or a mount, their reported loads balance the weight and the constant
//! loads. A model without a static equilibrium at rest (a free spin) is not checked;
//! `DRIVELINE_FUZZ_DEBUG=1` prints why each check did not apply, and the report counts the
//! models each check covered.
//!
//! `cargo test --release --test fuzz_commands` runs 16 models (seed 1). The long campaign:
//! `DRIVELINE_FUZZ_COMMANDS=200 DRIVELINE_FUZZ_SEED=7 cargo test --release --test
//! fuzz_commands -- --ignored --nocapture command_campaign` (N models). Each finding is
//! written to `target/fuzz_findings/commands/` (the model and a `.txt` with the command
//! and its output), to be added to `tests/fuzz_regressions/commands/`, whose files are
//! replayed by `command_regressions_do_not_panic`.

use driveline::analyses::report::direct_steady_state;
use driveline::elements::loads::LoadFrame;
use driveline::io::scenario::{BUILTIN, Scenario};
use driveline::model::{ElementId, Model, Role, State};
use driveline::solvers::frequency_response::{FrfOptions, HarmonicLoad, Response};
use driveline::solvers::linearize::LinearizeOptions;
use driveline::solvers::modal::{ModalMethod, ModalOptions};
use driveline::solvers::statics::StaticOptions;
use driveline::spec::attributes::{Item, set_item};
use driveline::spec::{
    FlanksSpec, FlexModelSpec, GROUND, JointKind, JointSpec, LoadFrameSpec, LoadKind, LoadSpec,
    ModelSpec, Pose, flexible_body_masses,
};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The limit of one command run.
const LIMIT: Duration = Duration::from_secs(20);

/// SplitMix64 (as in `fuzz_scenarios.rs`).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
    /// A factor 10^u, u uniform in [-2, 2] (0.01x..100x).
    fn decades(&mut self) -> f64 {
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        10f64.powf(4.0 * u - 2.0)
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn target() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(t) => PathBuf::from(t),
        None => root().join("target"),
    }
}

/// The base models: every built-in scenario, every `scenarios/*.urdf` that loads and is
/// not a built-in, and every scenario of `tests/fuzz_regressions/commands/`.
fn bases() -> Vec<(String, ModelSpec)> {
    let mut out: Vec<(String, ModelSpec)> = Vec::new();
    for (name, _) in BUILTIN {
        let sc = Scenario::builtin(name).unwrap().unwrap();
        out.push((name.to_string(), sc.spec));
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
        .collect();
    files.sort();
    for p in files {
        let stem = p.file_stem().unwrap().to_string_lossy().to_string();
        if out.iter().any(|(n, _)| *n == stem) {
            continue;
        }
        if let Ok(sc) = Scenario::from_file(&p) {
            out.push((stem, sc.spec));
        }
    }
    // and the command findings, so that the generator mutates around them
    for p in regression_files() {
        let stem = p.file_stem().unwrap().to_string_lossy().to_string();
        out.push((stem, Scenario::from_file(&p).unwrap().spec));
    }
    assert!(out.len() >= 6, "{} base models", out.len());
    out
}

/// Scale one numeric attribute of one of `items` by 0.01x..100x (`None`: nothing to scale).
fn scale_one<T: Item>(rng: &mut Rng, items: &mut [T]) -> Option<String> {
    if items.is_empty() {
        return None;
    }
    let k = rng.below(items.len());
    let item = &mut items[k];
    let mut table = item.attributes();
    table.extend(item.components());
    let nonzero: Vec<_> = table.into_iter().filter(|a| (a.get)(item) != 0.0).collect();
    if nonzero.is_empty() {
        return None;
    }
    let a = nonzero[rng.below(nonzero.len())];
    let f = rng.decades();
    let v = (a.get)(item) * f;
    let what = format!("{} {}.{} x{f:.3}", T::KIND, item.item_name(), a.name);
    set_item(item, a.name, v).ok().map(|_| what)
}

/// Remove item `k % len` of `v` (`None` if empty).
fn remove_from<T>(v: &mut Vec<T>, k: usize) -> Option<()> {
    if v.is_empty() {
        return None;
    }
    v.remove(k % v.len());
    Some(())
}

/// Duplicate item `k % len` of `v` under a new name.
fn duplicate_in<T: Clone>(v: &mut Vec<T>, k: usize, name: fn(&mut T) -> &mut String) -> bool {
    if v.is_empty() {
        return false;
    }
    let mut x = v[k % v.len()].clone();
    let n = name(&mut x);
    *n = format!("{n}_dup");
    v.push(x);
    true
}

/// Apply `$body` to every element vector of a spec (a macro: the vectors have different
/// item types).
macro_rules! with_vectors {
    ($spec:expr, $k:expr, |$v:ident| $body:expr) => {
        match $k {
            0 => {
                let $v = &mut $spec.bushings;
                $body
            }
            1 => {
                let $v = &mut $spec.bearings;
                $body
            }
            2 => {
                let $v = &mut $spec.torsional_springs;
                $body
            }
            3 => {
                let $v = &mut $spec.prescribed_speeds;
                $body
            }
            4 => {
                let $v = &mut $spec.loads;
                $body
            }
            5 => {
                let $v = &mut $spec.mounts;
                $body
            }
            6 => {
                let $v = &mut $spec.coupling_joints;
                $body
            }
            7 => {
                let $v = &mut $spec.couplings;
                $body
            }
            8 => {
                let $v = &mut $spec.ball_bearings;
                $body
            }
            9 => {
                let $v = &mut $spec.gear_meshes;
                $body
            }
            10 => {
                let $v = &mut $spec.quill_shafts;
                $body
            }
            11 => {
                let $v = &mut $spec.flexible_bodies;
                $body
            }
            _ => {
                let $v = &mut $spec.joints;
                $body
            }
        }
    };
}
const N_VECTORS: usize = 13;

/// One mutation of `s`; returns what it did (`None`: it did not apply).
fn mutate(rng: &mut Rng, s: &mut ModelSpec) -> Option<String> {
    match rng.below(12) {
        0..=3 => {
            // scale an attribute of an item of a random kind
            let k = rng.below(N_VECTORS + 1);
            match k {
                0 => scale_one(rng, &mut s.bushings),
                1 => scale_one(rng, &mut s.bearings),
                2 => scale_one(rng, &mut s.torsional_springs),
                3 => scale_one(rng, &mut s.prescribed_speeds),
                4 => scale_one(rng, &mut s.loads),
                5 => scale_one(rng, &mut s.mounts),
                6 => scale_one(rng, &mut s.coupling_joints),
                7 => scale_one(rng, &mut s.couplings),
                8 => scale_one(rng, &mut s.ball_bearings),
                9 => scale_one(rng, &mut s.gear_meshes),
                10 => scale_one(rng, &mut s.quill_shafts),
                11 => scale_one(rng, &mut s.flexible_bodies),
                12 => {
                    let mut out = None;
                    for f in &mut s.flexible_bodies {
                        if let FlexModelSpec::BeamLine { point_masses, .. } = &mut f.model {
                            out = out.or_else(|| scale_one(rng, point_masses));
                        }
                    }
                    out
                }
                _ => scale_one(rng, &mut s.bodies),
            }
        }
        4 => {
            // a beam-line segment's section or material
            let f = s.flexible_bodies.iter_mut().next()?;
            let FlexModelSpec::BeamLine { segments, .. } = &mut f.model else {
                return None;
            };
            if segments.is_empty() {
                return None;
            }
            let i = rng.below(segments.len());
            let g = &mut segments[i];
            let x = rng.decades();
            match rng.below(3) {
                0 => {
                    g.outer_diameter *= x;
                    g.inner_diameter *= x;
                    Some(format!("segment {i} diameters x{x:.3}"))
                }
                1 => {
                    g.youngs_modulus *= x;
                    g.shear_modulus *= x;
                    Some(format!("segment {i} moduli x{x:.3}"))
                }
                _ => {
                    g.density *= x;
                    Some(format!("segment {i} density x{x:.3}"))
                }
            }
        }
        5 => {
            let k = rng.below(N_VECTORS);
            let i = rng.next() as usize;
            with_vectors!(s, k, |v| remove_from(v, i)).map(|_| format!("removed from vector {k}"))
        }
        6 => {
            let k = rng.below(N_VECTORS);
            let i = rng.next() as usize;
            let done = with_vectors!(s, k, |v| duplicate_in(v, i, |x| &mut x.name));
            done.then(|| format!("duplicated in vector {k}"))
        }
        7 => {
            // initial speeds zeroed or reversed
            let zero = rng.below(2) == 0;
            let mut any = false;
            for b in &mut s.bodies {
                for w in &mut b.angular_velocity {
                    any |= *w != 0.0;
                    *w = if zero { 0.0 } else { -*w };
                }
            }
            any.then(|| {
                if zero {
                    "speeds zeroed"
                } else {
                    "speeds reversed"
                }
                .to_string()
            })
        }
        8 => {
            // a prescribed speed zeroed or reversed
            let p = s.prescribed_speeds.first_mut()?;
            let zero = rng.below(2) == 0;
            let t = p.attributes();
            let a = t.iter().find(|a| a.name.contains("speed"))?;
            let v = if zero { 0.0 } else { -(a.get)(p) };
            set_item(p, a.name, v).ok()?;
            Some(format!("prescribed speed {} set to {v}", p.name))
        }
        9 => {
            // a beam line shortened (or stretched): every station scaled about the start
            let f = s.flexible_bodies.iter_mut().next()?;
            let FlexModelSpec::BeamLine {
                segments,
                point_masses,
            } = &mut f.model
            else {
                return None;
            };
            let x0 = segments.first()?.x_start;
            let r = [0.1, 0.3, 0.5, 0.9, 2.0][rng.below(5)];
            let sc = |x: f64| x0 + (x - x0) * r;
            for g in segments.iter_mut() {
                g.x_start = sc(g.x_start);
                g.x_end = sc(g.x_end);
                g.max_element_length *= r;
            }
            for p in point_masses.iter_mut() {
                p.station = sc(p.station);
            }
            for i in &mut f.interfaces {
                i.station = sc(i.station);
            }
            for p in &mut f.supports {
                p.station = sc(p.station);
            }
            Some(format!("line {} length x{r}", f.name))
        }
        10 => {
            // an interface of a flexible body to ground (a clamped end)
            let f = s.flexible_bodies.iter_mut().next()?;
            let n = f.interfaces.len();
            let i = f.interfaces.get_mut(rng.below(n))?;
            i.body = GROUND.into();
            Some(format!("interface {} to ground", i.name))
        }
        _ => {
            // a marker, output, support or point mass removed
            match rng.below(3) {
                0 => remove_from(&mut s.outputs, rng.next() as usize).map(|_| "output".into()),
                1 => remove_from(&mut s.markers, rng.next() as usize).map(|_| "marker".into()),
                _ => {
                    let f = s.flexible_bodies.iter_mut().next()?;
                    remove_from(&mut f.supports, rng.next() as usize)
                        .map(|_| format!("support of {}", f.name))
                }
            }
        }
    }
}

/// One structural mutation of `s` (drawn from its own stream, see `campaign`): a body
/// grounded by a fixed joint at its pose, a body freed of its joints, a joint's kind
/// swapped (fixed and revolute), or a mount moved in its body's frame.
fn restructure(rng: &mut Rng, s: &mut ModelSpec) -> Option<String> {
    match rng.below(4) {
        0 => {
            let b = s.bodies.get(rng.below(s.bodies.len()))?;
            let mut j = JointSpec::fixed(&format!("{}_grounded", b.name), GROUND, &b.name);
            j.origin = b.pose;
            let what = format!("body {} grounded", b.name);
            s.joints.push(j);
            Some(what)
        }
        1 => {
            let b = s.bodies.get(rng.below(s.bodies.len()))?.name.clone();
            let n = s.joints.len();
            s.joints.retain(|j| j.child != b);
            (s.joints.len() < n).then(|| format!("body {b} freed of its joints"))
        }
        2 => {
            let n = s.joints.len();
            let j = s.joints.get_mut(rng.below(n))?;
            j.kind = match j.kind {
                JointKind::Fixed => JointKind::Revolute,
                JointKind::Revolute => JointKind::Fixed,
            };
            Some(format!("joint {} now {:?}", j.name, j.kind))
        }
        _ => {
            let n = s.mounts.len();
            let m = s.mounts.get_mut(rng.below(n))?;
            let d = [0.01, 0.1, 1.0][rng.below(3)];
            let k = rng.below(3);
            m.position[k] += if rng.below(2) == 0 { d } else { -d };
            Some(format!(
                "mount {} moved {d} m along {}",
                m.name,
                ["x", "y", "z"][k]
            ))
        }
    }
}

/// What one command run did.
#[derive(Debug, PartialEq)]
enum Outcome {
    Result,
    Error,
}

/// Run the binary with `args`; `Err` is a finding.
fn run(args: &[String], file: &str) -> Result<Outcome, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_driveline"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start the binary: {e}"))?;
    // read the pipes on threads, so that a large output cannot block the child
    let mut so = child.stdout.take().unwrap();
    let mut se = child.stderr.take().unwrap();
    let to = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = so.read_to_string(&mut s);
        s
    });
    let te = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = se.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().map_err(|e| e.to_string())? {
            break Some(st);
        }
        if start.elapsed() > LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let (out, err) = (to.join().unwrap(), te.join().unwrap());
    let Some(status) = status else {
        return Err(format!("timeout after {} s", LIMIT.as_secs()));
    };
    let first_err = err.lines().find(|l| l.starts_with("error:")).unwrap_or("");
    match status.code() {
        Some(0) => {
            if let Some(w) = non_finite_word(&out) {
                return Err(format!("'{w}' in stdout"));
            }
            let v: serde_json::Value = serde_json::from_str(&out)
                .map_err(|e| format!("stdout is not one JSON document: {e}"))?;
            if args[0] == "steady" && out.contains("null") {
                return Err("a null (non-finite number) in the steady state".into());
            }
            let _ = v;
            Ok(Outcome::Result)
        }
        Some(1) => {
            if first_err.is_empty() {
                return Err(format!("exit 1 without an error: line; stderr: {err}"));
            }
            if !first_err.contains(file) && !first_err.contains("--") {
                return Err(format!(
                    "error names neither the file nor a flag: {first_err}"
                ));
            }
            Ok(Outcome::Error)
        }
        Some(c) => Err(format!("exit code {c}: {}", err.trim())),
        None => Err(format!("killed by a signal: {}", err.trim())),
    }
}

/// A `NaN`, `inf` or `Infinity` standing as a word in `text` (not `info`, `influence`).
fn non_finite_word(text: &str) -> Option<&str> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .find(|w| matches!(w.to_ascii_lowercase().as_str(), "nan" | "inf" | "infinity"))
}

/// `NAME.ATTRIBUTE` and the value of the first of `items` whose `attribute` is positive.
fn first_positive<T: Item>(items: &[T], attribute: &str) -> Option<(String, f64)> {
    items.iter().find_map(|it| {
        let a = it.attributes().into_iter().find(|a| a.name == attribute)?;
        let v = (a.get)(it);
        (v > 0.0).then(|| (format!("{}.{attribute}", it.item_name()), v))
    })
}

/// The command lines to run on a model written to `file` (all with `--json`).
fn commands(rng: &mut Rng, s: &ModelSpec, file: &str) -> Vec<Vec<String>> {
    let f = file.to_string();
    let mut v: Vec<Vec<&str>> = vec![vec!["steady"], vec!["run"], vec!["tmm"]];
    v.push(if rng.below(2) == 0 {
        vec!["modes", "--below", "200"]
    } else {
        vec!["modes", "--at-rest", "--below", "200"]
    });
    let rpm = ["100:1000:2", "0:3000:2", "500:200:2"][rng.below(3)];
    v.push(vec!["campbell", "--rpm", rpm, "--below", "100"]);
    let mut out: Vec<Vec<String>> = v
        .into_iter()
        .map(|a| {
            let mut a: Vec<String> = a.into_iter().map(String::from).collect();
            a.insert(1, f.clone());
            a.push("--json".into());
            a
        })
        .collect();
    if let Some(b) = s.bodies.get(rng.below(s.bodies.len())) {
        let dir = ["fx", "fy", "fz", "mx", "my", "mz"][rng.below(6)];
        let dof = ["x", "y", "z", "rx", "ry", "rz"][rng.below(6)];
        let mut a = vec![
            "frf".to_string(),
            f.clone(),
            "--input".into(),
            format!("{}:{dir}", b.name),
            "--output".into(),
            format!("{}:{dof}", b.name),
            "--hz".into(),
            ["5:50:2", "0.1:1000:2"][rng.below(2)].into(),
            "--json".into(),
        ];
        if rng.below(2) == 0 {
            a.push("--at-rest".into());
        }
        out.push(a);
    }
    let names: Vec<String> = s.flexible_bodies.iter().map(|x| x.name.clone()).collect();
    for n in &names {
        for m in ["torsional", "bending"] {
            out.push(
                [
                    "tmm", &f, "--line", n, "--motion", m, "--modes", "3", "--json",
                ]
                .map(String::from)
                .to_vec(),
            );
        }
        out.push(
            ["align", &f, "--line", n, "--json"]
                .map(String::from)
                .to_vec(),
        );
    }
    if names.is_empty() {
        out.push(["align", &f, "--json"].map(String::from).to_vec());
    }
    // `sweep` of an in-line torsional stiffness (no draw from `rng`: the models of a seed
    // stay those of earlier campaigns)
    let sweep = first_positive(&s.couplings, "torsional_stiffness")
        .or_else(|| first_positive(&s.torsional_springs, "stiffness"));
    if let Some((p, v)) = sweep {
        out.push(
            [
                "sweep".to_string(),
                f.clone(),
                "--param".into(),
                p,
                "--values".into(),
                format!("{:e},{:e}", 0.5 * v, 2.0 * v),
                "--modes".into(),
                "3".into(),
                "--json".into(),
            ]
            .to_vec(),
        );
    }
    if !s.mounts.is_empty() {
        out.push(
            ["synthesize", &f, "--max-evals", "10", "--json"]
                .map(String::from)
                .to_vec(),
        );
    }
    out
}

// ---------------------------------------------------------------------------------------
// Invariants, checked in-process on every accepted model (at rest, at its static
// equilibrium). A command can exit 0 and still be wrong; these catch a wrong Jacobian, a
// frequency response that is not the static influence at zero frequency, or a conservative
// model with eigenvalues off the axes.

/// What the invariant checks found on one model: `None` where the check did not apply
/// (the reason is counted, not a finding).
#[derive(Default, Debug)]
struct Checked {
    frf_static: Option<Result<(), String>>,
    conservative: Option<Result<(), String>>,
    balance: Option<Result<(), String>>,
    steady_balance: Option<Result<(), String>>,
}

/// An invariant that does not apply (`None`); `DRIVELINE_FUZZ_DEBUG` prints why.
fn skip<T>(why: impl std::fmt::Display) -> Option<T> {
    if std::env::var_os("DRIVELINE_FUZZ_DEBUG").is_some() {
        eprintln!("invariant skipped: {why}");
    }
    None
}

/// The model at rest: every initial spin and prescribed speed zeroed; a mesh loaded on the
/// flank its pinion drives engages both flanks (at rest no flank is driven).
fn at_rest(s: &ModelSpec) -> ModelSpec {
    let mut r = s.clone();
    for g in &mut r.gear_meshes {
        if g.flanks == FlanksSpec::DrivingPinion {
            g.flanks = FlanksSpec::Both;
        }
    }
    for b in &mut r.bodies {
        b.angular_velocity = [0.0; 3];
    }
    for p in &mut r.prescribed_speeds {
        let t = p.attributes();
        let names: Vec<&str> = t
            .iter()
            .filter(|a| a.name.contains("speed"))
            .map(|a| a.name)
            .collect();
        for n in names {
            let _ = set_item(p, n, 0.0);
        }
    }
    r
}

/// Zero every damping coefficient of `items` (not time constants).
fn undamp<T: Item>(items: &mut [T]) {
    for it in items.iter_mut() {
        let mut table = it.attributes();
        table.extend(it.components());
        for a in table {
            if a.name.contains("damp") && !a.name.contains("time") && (a.get)(it) != 0.0 {
                let _ = set_item(it, a.name, 0.0);
            }
        }
    }
}

fn undamped(s: &ModelSpec) -> ModelSpec {
    let mut r = s.clone();
    undamp(&mut r.bushings);
    undamp(&mut r.bearings);
    undamp(&mut r.torsional_springs);
    undamp(&mut r.mounts);
    undamp(&mut r.coupling_joints);
    undamp(&mut r.couplings);
    undamp(&mut r.ball_bearings);
    undamp(&mut r.gear_meshes);
    undamp(&mut r.quill_shafts);
    undamp(&mut r.flexible_bodies);
    r
}

/// Compile `s` and solve its static equilibrium from the initial state (`None`: it has none
/// the solver can find, e.g. a free rotation; the commands report that as a located error).
fn statics(s: &ModelSpec) -> Option<(Model, State)> {
    let model = match driveline::analyses::chock::builder(s).map(|b| b.compile()) {
        Ok(Ok(m)) => m,
        e => return skip(format!("compile: {:?}", e.map(|_| ()))),
    };
    let mut st = State::initial(&model);
    if let Err(e) = StaticOptions::default().solve(&model, &model.params(), &mut st) {
        return skip(format!("statics: {e}"));
    }
    Some((model, st))
}

/// Translations of every rigid node (m), in node order.
fn translations(model: &Model, st: &State) -> Vec<f64> {
    model
        .nodes()
        .iter()
        .filter(|n| n.is_rigid())
        .flat_map(|n| {
            st.rigid[n.config_offset]
                .position
                .iter()
                .copied()
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The zero-frequency response of every rigid translation to a unit force on `body` along
/// `dir` equals the static influence: central differences of two static solves with a
/// constant force of +-eps added to the scenario (eps scaled so that the largest response
/// is about 1e-7 m, small against every clearance and contact deflection of these trains).
/// Tolerance 1e-3 of the largest response: the differencing error is O(eps^2) on a smooth
/// model, the statics converge to 1e-12 m (1e-5 of 1e-7 m).
fn frf_matches_statics(s: &ModelSpec, body: &str, dir: usize) -> Option<Result<(), String>> {
    let (model, x0) = statics(s)?;
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &x0)
        .ok()?;
    model.marker_id(body)?;
    let mut e = [0.0; 3];
    e[dir] = 1.0;
    let load = HarmonicLoad::force(body, e, LoadFrame::Global);
    let rigid: Vec<&str> = model
        .nodes()
        .iter()
        .filter(|n| n.is_rigid())
        .map(|n| n.name.as_str())
        .collect();
    let resp: Vec<Response> = rigid
        .iter()
        .flat_map(|n| (0..3).map(move |i| Response::dof(n, i)))
        .collect();
    let h = FrfOptions::default()
        .response(&model, &lin, std::slice::from_ref(&load), &resp, &[0.0])
        .ok()?;
    let y: Vec<f64> = h.responses.iter().map(|c| c.values[0].re).collect();
    let big = y.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    // below 1e-14 m/N (a stiffness beyond 1e14 N/m, far above any element's) the force goes
    // to ground through constraints and the response is round-off
    if !(big.is_finite() && big > 1e-14) {
        return skip(format!(
            "frf vs statics: a force on {body} moves nothing ({big:.1e} m/N)"
        ));
    }
    let eps = 1e-7 / big;
    let probe = |f: f64| {
        let mut p = s.clone();
        let mut force = [0.0; 3];
        force[dir] = f;
        p.loads.push(LoadSpec {
            name: "fuzz_probe".into(),
            body: body.into(),
            origin: Pose::default(),
            kind: LoadKind::Constant {
                force,
                torque: [0.0; 3],
                frame: LoadFrameSpec::Global,
            },
        });
        statics(&p).map(|(m, x)| translations(&m, &x))
    };
    let (plus, minus) = (probe(eps)?, probe(-eps)?);
    let x = translations(&model, &x0);
    // one-sided slopes that disagree: the static response has a kink here (a mesh with both
    // flanks and no backlash engages one flank each way), where any linearisation is a
    // one-sided choice
    let kink = plus
        .iter()
        .zip(&minus)
        .zip(&x)
        .map(|((p, m), x)| ((p - x) - (x - m)).abs() / eps)
        .fold(0.0f64, f64::max);
    if kink > 1e-3 * big {
        return skip(format!(
            "frf vs statics: the static response to a force on {body} has a kink at rest"
        ));
    }
    let worst = plus
        .iter()
        .zip(&minus)
        .zip(&y)
        .map(|((p, m), y)| ((p - m) / (2.0 * eps) - y).abs())
        .fold(0.0f64, f64::max);
    Some(if worst <= 1e-3 * big {
        Ok(())
    } else {
        Err(format!(
            "frf at 0 Hz of a unit force on {body} along {} differs from the static influence \
             by {:.3e} m/N (largest response {big:.3e} m/N)",
            ["x", "y", "z"][dir],
            worst
        ))
    })
}

/// An undamped model at rest with a symmetric stiffness is conservative: `M s^2 + K = 0`
/// with symmetric `M`, `K` has `s^2` real, so every eigenvalue is on the real or the
/// imaginary axis (real pairs only where `K` is indefinite). Tolerance 1e-6 of `|s|` on the
/// smaller part: the dense eigen solver's backward error is about 1e-13 of the matrix norm,
/// which moves a simple eigenvalue by about that much of `|s|max`.
fn conservative_on_axes(s: &ModelSpec) -> Option<Result<(), String>> {
    let (model, x0) = statics(&undamped(s))?;
    let lin = LinearizeOptions::default()
        .linearize(&model, &model.params(), &x0)
        .ok()?;
    if !lin.is_undamped() {
        return None;
    }
    let k = lin.reduced_stiffness();
    let n = k.nrows();
    let (mut skew, mut norm) = (0.0f64, 0.0f64);
    for i in 0..n {
        for j in 0..n {
            skew = skew.max((k[(i, j)] - k[(j, i)]).abs());
            norm = norm.max(k[(i, j)].abs());
        }
    }
    if !(skew <= 1e-10 * norm) {
        return None;
    }
    let set = ModalOptions {
        method: ModalMethod::Damped,
        energies: false,
        ..Default::default()
    }
    .modes(&lin)
    .ok()?;
    // A rigid-body motion is a double zero eigenvalue of the first-order form; round-off
    // splits it by about sqrt(eps) |s|max (1.5e-8 |s|max) in any direction, so eigenvalues
    // below 1e-6 |s|max are numerically zero and exempt.
    let top = set
        .modes
        .iter()
        .fold(0.0f64, |a, m| a.max(m.eigenvalue.norm()));
    for m in set
        .modes
        .iter()
        .filter(|m| m.eigenvalue.norm() > 1e-6 * top)
    {
        let (re, im) = (m.eigenvalue.re.abs(), m.eigenvalue.im.abs());
        // a pair +-i w near zero comes from a nearly defective block of the first-order
        // form: round-off moves it by about eps |s|max^2 / w, not eps |s|max
        let near_zero = 1e3 * f64::EPSILON * top * top / re.hypot(im);
        if re.min(im) > 1e-6 * re.hypot(im) + near_zero {
            return Some(Err(format!(
                "an undamped model at rest with symmetric stiffness has the eigenvalue \
                 {:.6e} {:+.6e}i, off both axes",
                m.eigenvalue.re, m.eigenvalue.im
            )));
        }
    }
    Some(Ok(()))
}

/// At rest, the forces that the elements on ground report (bearings, shaft-line supports,
/// mounts, couplings from a fixed machine: the force on the carried body) balance the weight
/// (rigid and flexible bodies) and the constant loads: `sum F_reported + m g + sum F_loads
/// = 0`. It applies when every element on ground reports its force (a prescribed speed or a
/// speed-torque law to ground carries torque only; a fixed joint reports no reaction yet). Tolerance 1e-6 of the largest
/// force involved: the statics converge to 1e-12 m against stiffnesses up to 1e12 N/m.
fn weight_balances(s: &ModelSpec) -> Option<Result<(), String>> {
    // a force in a body's axes turns with the body's (small) static rotation; torques do not
    // enter the force balance
    if s.loads.iter().any(|l| {
        matches!(
            l.kind,
            LoadKind::Constant {
                frame: LoadFrameSpec::Local,
                force,
                ..
            } if force != [0.0; 3]
        )
    }) {
        return None;
    }
    let (model, x0) = statics(s)?;
    balance_at(s, &model, &x0)
}

/// The balance of [`weight_balances`] at any state whose bodies do not accelerate (a static
/// equilibrium, or a steady state spinning about axes through the centres of mass; speed
/// laws load the line with torques only).
fn balance_at(s: &ModelSpec, model: &Model, x0: &State) -> Option<Result<(), String>> {
    let params = model.params();
    let mut sum = nalgebra::Vector3::zeros();
    let mut scale = 0.0f64;
    for (i, e) in model.elements().iter().enumerate() {
        let id = ElementId(i);
        // on ground: a marker on ground, or no marker at all (a support holding a flexible
        // body's coordinates; the superelement itself has none and is not on ground)
        let markers = &model.layout(id).markers;
        let grounded = if markers.is_empty() {
            e.role() != Role::Flexible
        } else {
            markers
                .iter()
                .any(|m| model.markers()[m.index()].node.is_none())
        };
        // a prescribed speed and a speed law to ground carry torques only
        if !grounded || matches!(e.role(), Role::Prescribed | Role::Load) {
            continue;
        }
        let o = model.element_outputs(&params, id, x0);
        let get = |k: &str| o.iter().find(|x| x.name == k).map(|x| x.value);
        // a support that holds only lateral coordinates reports only those
        let (fx, fy, fz) = (get("force_x_n"), get("force_y_n"), get("force_z_n"));
        if fx.is_none() && fy.is_none() && fz.is_none() {
            return skip(format!(
                "balance: {} ({:?}) touches ground and reports no force",
                e.name(),
                e.role()
            ));
        }
        let f = nalgebra::Vector3::new(fx.unwrap_or(0.0), fy.unwrap_or(0.0), fz.unwrap_or(0.0));
        scale = scale.max(f.norm());
        sum += f;
    }
    let Ok(masses) = flexible_body_masses(s) else {
        return skip("balance: no flexible-body masses");
    };
    let flex: f64 = masses.iter().map(|(_, m)| m).sum();
    let weight = (model.total_mass() + flex) * model.gravity();
    scale = scale.max(weight.norm());
    let mut applied = nalgebra::Vector3::zeros();
    for l in &s.loads {
        if let LoadKind::Constant { force, .. } = &l.kind {
            let f = nalgebra::Vector3::from(*force);
            scale = scale.max(f.norm());
            applied += f;
        }
    }
    if scale == 0.0 {
        return None;
    }
    let r = sum + weight + applied;
    Some(if r.norm() <= 1e-6 * scale {
        Ok(())
    } else {
        Err(format!(
            "at rest the bearing and mount loads sum to [{:.6e}, {:.6e}, {:.6e}] N, the weight \
             is [{:.6e}, {:.6e}, {:.6e}] N and the constant loads [{:.6e}, {:.6e}, {:.6e}] N: \
             off balance by {:.3e} N",
            sum.x,
            sum.y,
            sum.z,
            weight.x,
            weight.y,
            weight.z,
            applied.x,
            applied.y,
            applied.z,
            r.norm()
        ))
    })
}

/// The balance of [`weight_balances`] at the direct steady state (what `steady` reports),
/// where the solver finds one.
fn steady_balances(s: &ModelSpec) -> Option<Result<(), String>> {
    let model = driveline::analyses::chock::builder(s)
        .ok()?
        .compile()
        .ok()?;
    let st = match direct_steady_state(s, &model) {
        Ok(st) => st,
        Err(e) => return skip(format!("steady: {e}")),
    };
    balance_at(s, &model, &st.state)
}

/// Run the invariants on one accepted model.
fn invariants(rng: &mut Rng, s: &ModelSpec) -> Checked {
    let rest = at_rest(s);
    let mut c = Checked::default();
    if let Some(b) = s.bodies.get(rng.below(s.bodies.len())) {
        c.frf_static = frf_matches_statics(&rest, &b.name, rng.below(3));
    }
    c.conservative = conservative_on_axes(&rest);
    c.balance = weight_balances(&rest);
    c.steady_balance = steady_balances(s);
    c
}

#[derive(Default, Debug)]
struct Stats {
    generated: usize,
    rejected: usize,
    models: usize,
    runs: usize,
    results: usize,
    errors: usize,
    /// Models on which each invariant applied (frf vs statics, conservative eigenvalues).
    frf_static: usize,
    conservative: usize,
    balance: usize,
    steady_balance: usize,
    findings: Vec<String>,
}

fn report(st: &Stats) -> String {
    let mut s = format!(
        "{} mutated models: {} rejected by check, {} accepted; {} command runs: {} results, \
         {} located errors; invariants checked: frf = statics on {}, conservative \
         eigenvalues on {}, weight balance at rest on {} and in the steady state on {} \
         models; {} findings",
        st.generated,
        st.rejected,
        st.models,
        st.runs,
        st.results,
        st.errors,
        st.frf_static,
        st.conservative,
        st.balance,
        st.steady_balance,
        st.findings.len()
    );
    for f in st.findings.iter().take(30) {
        s += &format!("\n  {f}");
    }
    s
}

/// Save a finding: the model and the command with its message.
fn save_finding(tag: &str, xml: &str, args: &[String], what: &str) {
    let d = target().join("fuzz_findings/commands");
    let _ = std::fs::create_dir_all(&d);
    let _ = std::fs::write(d.join(format!("{tag}.urdf")), xml);
    let _ = std::fs::write(
        d.join(format!("{tag}.txt")),
        format!("driveline {}\n{what}\n", args.join(" ")),
    );
}

/// Generate mutated models from `seed` until `models` are accepted by `check`, and run
/// every command on each.
fn campaign(seed: u64, models: usize) -> Stats {
    let bases = bases();
    let dir = target().join(format!("fuzz_commands/seed{seed}"));
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Rng(seed);
    let mut st = Stats::default();
    while st.models < models && st.generated < models * 20 {
        let i = st.generated;
        st.generated += 1;
        let (base, spec) = &bases[rng.below(bases.len())];
        let mut s = spec.clone();
        let mut did = Vec::new();
        for _ in 0..1 + rng.below(3) {
            if let Some(d) = mutate(&mut rng, &mut s) {
                did.push(d);
            }
        }
        // a third of the models also get a structural mutation, from a stream of its own so
        // that the main stream (and the models of earlier campaigns' indices) is unchanged
        let mut srng = Rng(seed ^ (i as u64).wrapping_mul(0x9FB2_1C65_1E98_DF25));
        if srng.below(3) == 0
            && let Some(d) = restructure(&mut srng, &mut s)
        {
            did.push(d);
        }
        // `run` is a few steps
        s.analysis.end_time = s.analysis.end_time.min(20.0 * s.analysis.step);
        s.analysis.settle_window = None;
        s.analysis.average_window = None;
        let xml = s.to_xml();
        let path = dir.join(format!("m{i}.urdf"));
        std::fs::write(&path, &xml).unwrap();
        let file = path.display().to_string();
        let check = vec!["check".to_string(), file.clone(), "--json".into()];
        match run(&check, &file) {
            Ok(Outcome::Result) => {}
            Ok(Outcome::Error) => {
                st.rejected += 1;
                let _ = std::fs::remove_file(&path);
                continue;
            }
            Err(f) => {
                save_finding(&format!("seed{seed}-{i}-check"), &xml, &check, &f);
                st.findings
                    .push(format!("model {i} ({base}: {did:?}) check: {f}"));
                continue;
            }
        }
        st.models += 1;
        for args in commands(&mut rng, &s, &file) {
            st.runs += 1;
            match run(&args, &file) {
                Ok(Outcome::Result) => st.results += 1,
                Ok(Outcome::Error) => st.errors += 1,
                Err(f) => {
                    save_finding(&format!("seed{seed}-{i}-{}", args[0]), &xml, &args, &f);
                    st.findings.push(format!(
                        "model {i} ({base}: {}) driveline {}: {f}",
                        did.join("; "),
                        args.join(" ")
                    ));
                }
            }
        }
        // the invariants draw from their own stream, so that the models generated from a
        // seed stay the ones of the campaigns recorded in docs/reliability.md
        let mut irng = Rng(seed ^ (i as u64).wrapping_mul(0xA24B_AED4_963E_E407));
        let c = invariants(&mut irng, &s);
        for (what, r, n) in [
            ("frf vs statics", c.frf_static, &mut st.frf_static),
            (
                "conservative eigenvalues",
                c.conservative,
                &mut st.conservative,
            ),
            ("weight balance at rest", c.balance, &mut st.balance),
            (
                "weight balance in the steady state",
                c.steady_balance,
                &mut st.steady_balance,
            ),
        ] {
            match r {
                None => {}
                Some(Ok(())) => *n += 1,
                Some(Err(f)) => {
                    *n += 1;
                    save_finding(
                        &format!("seed{seed}-{i}-invariant"),
                        &xml,
                        &["(invariant)".to_string(), what.to_string()],
                        &f,
                    );
                    st.findings.push(format!(
                        "model {i} ({base}: {}) {what}: {f}",
                        did.join("; ")
                    ));
                }
            }
        }
        let _ = std::fs::remove_file(&path);
        if st.models % 25 == 0 {
            eprintln!("fuzz commands seed {seed}: {}", report(&st));
        }
    }
    st
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Models in the default test.
const MODELS: usize = 16;

#[test]
fn commands_on_mutated_models_never_panic() {
    let seed = env_or("DRIVELINE_FUZZ_SEED", 1);
    let st = campaign(seed, MODELS);
    println!("fuzz commands seed {seed}: {}", report(&st));
    assert!(st.findings.is_empty(), "{}", report(&st));
    assert!(
        st.models == MODELS && st.results > st.runs / 5,
        "{}",
        report(&st)
    );
}

/// The long campaign: `DRIVELINE_FUZZ_COMMANDS` models (default 200).
#[test]
#[ignore]
fn command_campaign() {
    let seed = env_or("DRIVELINE_FUZZ_SEED", 7);
    let n = env_or("DRIVELINE_FUZZ_COMMANDS", 200);
    let st = campaign(seed, n);
    println!("fuzz commands seed {seed}: {}", report(&st));
    assert!(st.findings.is_empty(), "{}", report(&st));
}

#[test]
fn generator_is_deterministic() {
    let bases = bases();
    let gen_ = |seed| {
        let mut rng = Rng(seed);
        (0..30)
            .map(|_| {
                let mut s = bases[rng.below(bases.len())].1.clone();
                let d = mutate(&mut rng, &mut s);
                (d, s.to_xml())
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(gen_(3), gen_(3));
    assert_ne!(gen_(3), gen_(4));
}

/// Replay every saved finding in `tests/fuzz_regressions/commands/`: each `NAME.urdf` has a
/// `NAME.args` (command lines, one a line, `FILE` standing for the scenario) and a
/// `NAME.expected` (for each command line, a fragment of its stdout for a result, or of
/// its error message). Every run must also pass the fuzzer's checks.
#[test]
fn command_regressions_do_not_panic() {
    let dir = root().join("tests/fuzz_regressions/commands");
    let mut failures = Vec::new();
    let mut n = 0;
    for p in regression_files() {
        let file = p.display().to_string();
        let lines = read(&p.with_extension("args"));
        let wants = read(&p.with_extension("expected"));
        let wants: Vec<&str> = wants.lines().collect();
        for (k, line) in lines.lines().enumerate() {
            n += 1;
            let args: Vec<String> = line
                .split_whitespace()
                .map(|a| {
                    if a == "FILE" {
                        file.clone()
                    } else {
                        a.to_string()
                    }
                })
                .collect();
            if let Err(f) = run(&args, &file) {
                failures.push(format!("{file}: {line}: {f}"));
                continue;
            }
            let out = Command::new(env!("CARGO_BIN_EXE_driveline"))
                .args(&args)
                .output()
                .unwrap();
            let text = String::from_utf8_lossy(&out.stdout).to_string()
                + &String::from_utf8_lossy(&out.stderr);
            let want = wants
                .get(k)
                .map(|w| w.trim())
                .unwrap_or("(no expected line)");
            if !text.contains(want) {
                failures.push(format!("{file}: {line}: expected '{want}' in: {text}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(n >= 1, "no regression in {}", dir.display());
}

/// The regression scenarios, sorted.
fn regression_files() -> Vec<PathBuf> {
    let dir = root().join("tests/fuzz_regressions/commands");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|it| it.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|x| x == "urdf"));
    v.sort();
    v
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|_| panic!("{}: missing", p.display()))
}
