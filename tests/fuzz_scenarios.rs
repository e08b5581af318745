//! Fuzzing the scenario reader (cargo-fuzz needs nightly; this is a seeded generator run as
//! a test). Inputs are every file in `scenarios/` and `tests/bad_scenarios/`, mutated by
//! byte flips, deletion / duplication / swapping of lines, tags, attributes and elements,
//! numeric mutations (NaN, inf, negative, huge, 1e308, subnormal, empty, unit garbage),
//! deep nesting, very long strings and splices between files, 1 to 4 mutations per input.
//!
//! For every input the reader must not panic and must return `Ok` or a `ScenarioError`
//! that names the file and a line, in one line of text. A scenario that loads is
//! compiled: it must compile or fail with a typed error, never panic. A counting
//! allocator flags any single allocation, or peak of live heap for one input, above
//! 256 MiB (a count or length read from the file driving an allocation), caps the live
//! heap at 2 GiB (abort rather than exhaust the machine), and a watchdog aborts with the
//! input if one input stops
//! making progress for 5 minutes (an unbounded loop), so a hang cannot stall the suite.
//!
//! `cargo test --release --test fuzz_scenarios` runs 1200 inputs (seed 1). The long
//! campaign: `DRIVELINE_FUZZ_CASES=100000 DRIVELINE_FUZZ_SEED=7 cargo test --release
//! --test fuzz_scenarios -- --nocapture campaign`. Any finding is written to
//! `target/fuzz_findings/` (under `CARGO_TARGET_DIR`'s parent if set) to be added to
//! `tests/fuzz_regressions/`, whose files are replayed by `regressions_do_not_panic`.

use driveline::io::scenario::{Scenario, ScenarioError};
use std::alloc::{GlobalAlloc, Layout, System};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Any single allocation larger than this, or a peak of live heap above it during one
/// input, is a finding.
const BIG_ALLOC: usize = 256 << 20;
/// Hard cap on live heap: an allocation beyond it fails (the process aborts with
/// "memory allocation of N bytes failed" and the input is in DRIVELINE_FUZZ_TRACE)
/// instead of exhausting the machine's memory.
const HARD_CAP: usize = 2 << 30;
static LARGEST: AtomicUsize = AtomicUsize::new(0);
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

struct Counting;
impl Counting {
    fn grow(&self, by: usize) -> bool {
        LARGEST.fetch_max(by, Ordering::Relaxed);
        let live = LIVE.fetch_add(by, Ordering::Relaxed) + by;
        PEAK.fetch_max(live, Ordering::Relaxed);
        if live > HARD_CAP {
            LIVE.fetch_sub(by, Ordering::Relaxed);
            return false;
        }
        true
    }
}
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if !self.grow(l.size()) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size(), Ordering::Relaxed);
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        if !self.grow(l.size()) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc_zeroed(l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        if new > l.size() && !self.grow(new - l.size()) {
            return std::ptr::null_mut();
        }
        let q = unsafe { System.realloc(p, l, new) };
        if new < l.size() {
            LIVE.fetch_sub(l.size() - new, Ordering::Relaxed);
        }
        q
    }
}
#[global_allocator]
static ALLOC: Counting = Counting;

/// SplitMix64: small, seeded, the same on every platform.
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
    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every seed file, sorted (the generator is deterministic for a given seed).
fn seeds() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for dir in ["scenarios", "tests/bad_scenarios"] {
        let mut v: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
            .collect();
        v.sort();
        for p in v {
            let name = format!("{dir}/{}", p.file_name().unwrap().to_string_lossy());
            out.push((name, std::fs::read_to_string(&p).unwrap()));
        }
    }
    assert!(out.len() >= 40, "{} seed files", out.len());
    out
}

/// Values a number can be replaced by.
const NUMBERS: &[&str] = &[
    "NaN",
    "nan",
    "inf",
    "-inf",
    "Infinity",
    "1e308",
    "-1e308",
    "1e309",
    "5e-324",
    "-0",
    "0",
    "-1",
    "-1e9",
    "1e30",
    "1e-30",
    "",
    " ",
    "1e8 furlongs",
    "3 rpm/s",
    "1 2 3 4 5 6 7",
    "1,5",
    "0x10",
    "18446744073709551616",
    "4294967297",
    "999999999999",
    "1000000",
    "65536",
    "1e",
    "--1",
    "1 1",
    "1e8 N/m N/m",
    "deg",
    "1e-320 m",
    "7 kN m/rad",
];

/// Byte ranges `[a, b)` of every `<...>` tag.
fn tags(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'<' {
            if let Some(j) = b[i..].iter().position(|&c| c == b'>') {
                out.push((i, i + j + 1));
                i += j + 1;
                continue;
            }
        }
        i += 1;
    }
    out
}

/// Byte ranges of every `name="value"` attribute and of its value.
fn attributes(s: &str) -> Vec<((usize, usize), (usize, usize))> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    for (i, w) in b.windows(2).enumerate() {
        if w == b"=\"" {
            let mut a = i;
            while a > 0 && (b[a - 1].is_ascii_alphanumeric() || b[a - 1] == b'_') {
                a -= 1;
            }
            if let Some(k) = b[i + 2..].iter().position(|&c| c == b'"') {
                let ve = i + 2 + k;
                out.push(((a, ve + 1), (i + 2, ve)));
            }
        }
    }
    out
}

/// Byte ranges of numbers inside attribute values.
fn numbers(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    for (_, (vs, ve)) in attributes(s) {
        let mut i = vs;
        while i < ve {
            if b[i].is_ascii_digit() || b[i] == b'-' || b[i] == b'.' {
                let st = i;
                while i < ve && (b[i].is_ascii_alphanumeric() || b"+-.".contains(&b[i])) {
                    i += 1;
                }
                out.push((st, i));
            } else {
                i += 1;
            }
        }
    }
    out
}

/// Byte ranges of elements `<tag ...>...</tag>` or `<tag .../>` (not nested names).
fn elements(s: &str) -> Vec<(usize, usize)> {
    let t = tags(s);
    let mut out = Vec::new();
    for (k, &(a, b)) in t.iter().enumerate() {
        let tag = &s[a..b];
        if tag.starts_with("</") || tag.starts_with("<!") || tag.starts_with("<?") {
            continue;
        }
        if tag.ends_with("/>") {
            out.push((a, b));
            continue;
        }
        let name: String = tag[1..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let close = format!("</{name}>");
        let mut depth = 0;
        for &(c, d) in &t[k + 1..] {
            let x = &s[c..d];
            if x.starts_with(&format!("<{name}")) && !x.ends_with("/>") {
                depth += 1;
            } else if x == close {
                if depth == 0 {
                    out.push((a, d));
                    break;
                }
                depth -= 1;
            }
        }
    }
    out
}

fn lines(s: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut st = 0;
    for (i, c) in s.char_indices() {
        if c == '\n' {
            out.push((st, i + 1));
            st = i + 1;
        }
    }
    if st < s.len() {
        out.push((st, s.len()));
    }
    out
}

fn splice(s: &str, (a, b): (usize, usize), with: &str) -> String {
    let mut o = String::with_capacity(s.len() + with.len());
    o.push_str(&s[..a]);
    o.push_str(with);
    o.push_str(&s[b..]);
    o
}

fn swap(s: &str, x: (usize, usize), y: (usize, usize)) -> String {
    let (x, y) = if x.0 <= y.0 { (x, y) } else { (y, x) };
    if x.1 > y.0 {
        return s.to_string();
    }
    format!(
        "{}{}{}{}{}",
        &s[..x.0],
        &s[y.0..y.1],
        &s[x.1..y.0],
        &s[x.0..x.1],
        &s[y.1..]
    )
}

/// One mutation of `s` (`other` is another seed, for splices).
fn mutate(rng: &mut Rng, s: &str, other: &str) -> String {
    match rng.below(16) {
        0 => {
            // byte flips (kept UTF-8 by lossy conversion)
            let mut b = s.as_bytes().to_vec();
            for _ in 0..1 + rng.below(4) {
                if !b.is_empty() {
                    let i = rng.below(b.len());
                    b[i] = match rng.below(3) {
                        0 => b[i] ^ (1 << rng.below(8)),
                        1 => *rng.pick(b"<>\"'=/&;# \n0-.eE"),
                        _ => rng.next() as u8,
                    };
                }
            }
            String::from_utf8_lossy(&b).into_owned()
        }
        1 | 2 => {
            let n = numbers(s);
            if n.is_empty() {
                return s.to_string();
            }
            let r = *rng.pick(&n);
            let with = match rng.below(4) {
                0 => format!("-{}", &s[r.0..r.1]),
                1 => format!("{}e300", &s[r.0..r.1]),
                _ => rng.pick(NUMBERS).to_string(),
            };
            splice(s, r, &with)
        }
        3 => {
            // an attribute value replaced by another's (cross-pollination)
            let a = attributes(s);
            if a.len() < 2 {
                return s.to_string();
            }
            let (_, x) = *rng.pick(&a);
            let (_, y) = *rng.pick(&a);
            let v = s[y.0..y.1].to_string();
            splice(s, x, &v)
        }
        4 => {
            let a = attributes(s);
            if a.is_empty() {
                return s.to_string();
            }
            let (full, _) = *rng.pick(&a);
            splice(s, full, "")
        }
        5 => {
            let a = attributes(s);
            if a.is_empty() {
                return s.to_string();
            }
            let (full, _) = *rng.pick(&a);
            let dup = format!(" {}", &s[full.0..full.1]);
            splice(s, (full.1, full.1), &dup)
        }
        6 => {
            let t = tags(s);
            if t.is_empty() {
                return s.to_string();
            }
            splice(s, *rng.pick(&t), "")
        }
        7 => {
            let e = elements(s);
            if e.is_empty() {
                return s.to_string();
            }
            splice(s, *rng.pick(&e), "")
        }
        8 => {
            let e = elements(s);
            if e.is_empty() {
                return s.to_string();
            }
            let r = *rng.pick(&e);
            let dup = s[r.0..r.1].to_string();
            splice(s, (r.1, r.1), &dup)
        }
        9 => {
            let e = elements(s);
            if e.len() < 2 {
                return s.to_string();
            }
            let x = *rng.pick(&e);
            let y = *rng.pick(&e);
            swap(s, x, y)
        }
        10 => {
            let l = lines(s);
            if l.len() < 2 {
                return s.to_string();
            }
            match rng.below(3) {
                0 => splice(s, *rng.pick(&l), ""),
                1 => {
                    let r = *rng.pick(&l);
                    let dup = s[r.0..r.1].to_string();
                    splice(s, (r.0, r.0), &dup)
                }
                _ => {
                    let x = *rng.pick(&l);
                    let y = *rng.pick(&l);
                    swap(s, x, y)
                }
            }
        }
        11 => {
            // deep nesting inside an element
            let e = elements(s);
            let at = if e.is_empty() {
                // the middle, moved back to a character boundary
                let mut k = s.len() / 2;
                while !s.is_char_boundary(k) {
                    k -= 1;
                }
                k
            } else {
                let (a, b) = *rng.pick(&e);
                let t = &s[a..b];
                match t.find('>') {
                    Some(k) if !t[..=k].ends_with("/>") => a + k + 1,
                    _ => a,
                }
            };
            let depth = [10, 100, 1000, 5000][rng.below(4)];
            let tag = ["link", "inertial", "a", "origin", "robot"][rng.below(5)];
            let open = format!("<{tag}>").repeat(depth);
            let close = format!("</{tag}>").repeat(depth);
            splice(s, (at, at), &format!("{open}{close}"))
        }
        12 => {
            // very long strings: a name, a value, a number
            let a = attributes(s);
            if a.is_empty() {
                return s.to_string();
            }
            let (_, v) = *rng.pick(&a);
            let n = [1000, 100_000, 1_000_000][rng.below(3)];
            let with = match rng.below(3) {
                0 => "x".repeat(n),
                1 => "1".repeat(n),
                _ => "1 ".repeat(n / 2),
            };
            splice(s, v, &with)
        }
        13 => {
            // splice a chunk of another file in
            let l = lines(other);
            if l.is_empty() {
                return s.to_string();
            }
            let a = rng.below(l.len());
            let b = (a + 1 + rng.below(8)).min(l.len());
            let chunk = &other[l[a].0..l[b - 1].1];
            let ls = lines(s);
            let at = if ls.is_empty() { 0 } else { rng.pick(&ls).0 };
            splice(s, (at, at), chunk)
        }
        14 => {
            // truncation
            let mut k = rng.below(s.len() + 1);
            while !s.is_char_boundary(k) {
                k -= 1;
            }
            s[..k].to_string()
        }
        _ => {
            // entity and special-character garbage in a value
            let a = attributes(s);
            if a.is_empty() {
                return s.to_string();
            }
            let (_, v) = *rng.pick(&a);
            let g = *rng.pick(&[
                "&#10;1",
                "&amp;",
                "&#0;",
                "&lt;b&gt;",
                "\u{FEFF}1",
                "１",
                "1e8\u{00A0}N/m",
                "../../../../etc/passwd",
                "/dev/null",
                ".",
                "ground",
                "GB1",
            ]);
            splice(s, v, g)
        }
    }
}

/// What one input did.
#[derive(Debug)]
enum Outcome {
    Loaded { compiled: bool },
    Rejected,
}

/// Run one input; `Err` is a finding.
fn check(text: &str) -> Result<Outcome, String> {
    const FILE: &str = "fuzz.urdf";
    let assets = Some(root().join("scenarios"));
    LARGEST.store(0, Ordering::Relaxed);
    let live0 = LIVE.load(Ordering::Relaxed);
    PEAK.store(live0, Ordering::Relaxed);
    let loaded = catch_unwind(AssertUnwindSafe(|| Scenario::from_xml(text, FILE, assets)))
        .map_err(|p| format!("panic while reading: {}", panic_text(&p)))?;
    let out = match loaded {
        Err(e) => {
            located(&e, FILE)?;
            Outcome::Rejected
        }
        Ok(sc) => {
            let c = catch_unwind(AssertUnwindSafe(|| sc.compile().map(|m| m.n_dof())))
                .map_err(|p| format!("panic while compiling: {}", panic_text(&p)))?;
            if let Err(e) = &c {
                let m = e.to_string();
                if m.contains('\n') || !m.starts_with(FILE) {
                    return Err(format!("compile error not one line naming the file: {m}"));
                }
            }
            Outcome::Loaded {
                compiled: c.is_ok(),
            }
        }
    };
    let big = LARGEST.load(Ordering::Relaxed);
    if big > BIG_ALLOC {
        return Err(format!("allocation of {big} bytes"));
    }
    let peak = PEAK.load(Ordering::Relaxed).saturating_sub(live0);
    if peak > BIG_ALLOC {
        return Err(format!("{peak} bytes of live heap for one input"));
    }
    Ok(out)
}

fn located(e: &ScenarioError, file: &str) -> Result<(), String> {
    let m = e.to_string();
    match e.loc {
        Some(l) if l.line > 0 && m.starts_with(&format!("{file}:{}:", l.line)) => {}
        _ => return Err(format!("error without a line: {m}")),
    }
    if m.contains('\n') || m.contains('\r') {
        return Err(format!("error message on more than one line: {m:?}"));
    }
    Ok(())
}

fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(non-string panic)".into())
}

#[derive(Default, Debug)]
struct Stats {
    inputs: usize,
    rejected: usize,
    loaded: usize,
    compiled: usize,
    findings: Vec<(usize, String, String)>,
}

/// Run `cases` inputs from `seed`; a watchdog aborts if one input stalls (hang).
fn campaign(seed: u64, cases: usize) -> Stats {
    let files = seeds();
    let n_good = files
        .iter()
        .filter(|(n, _)| n.starts_with("scenarios/"))
        .count();
    let mut rng = Rng(seed);
    let mut st = Stats::default();
    let current = Arc::new(Mutex::new((0usize, String::new())));
    let progress = Arc::new(AtomicUsize::new(0));
    {
        let (current, progress) = (current.clone(), progress.clone());
        std::thread::spawn(move || {
            let mut last = usize::MAX;
            loop {
                std::thread::sleep(std::time::Duration::from_secs(300));
                let p = progress.load(Ordering::Relaxed);
                if p == usize::MAX {
                    return;
                }
                if p == last {
                    let c = current.lock().unwrap_or_else(|e| e.into_inner());
                    let _ = save_finding(c.0, "hang", &c.1);
                    eprintln!("input {} made no progress for 300 s (hang); saved", c.0);
                    std::process::abort();
                }
                last = p;
            }
        });
    }
    // quiet panics: they are caught and reported as findings
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for i in 0..cases {
        // half the inputs start from a valid scenario, so that many load and compile
        let (_, base) = if rng.below(2) == 0 {
            rng.pick(&files[..n_good])
        } else {
            rng.pick(&files)
        };
        let (_, other) = rng.pick(&files);
        let mut text = base.clone();
        let n_mut = [1, 1, 1, 2, 2, 3, 4][rng.below(7)];
        // a bug of the generator itself is reported as such (the panic hook is silent)
        let generated = catch_unwind(AssertUnwindSafe(|| {
            let mut t = text.clone();
            for _ in 0..n_mut {
                t = mutate(&mut rng, &t, other);
            }
            t
        }));
        match generated {
            Ok(t) => text = t,
            Err(p) => {
                st.findings
                    .push((i, format!("generator panic: {}", panic_text(&p)), text));
                continue;
            }
        }
        // random pure garbage now and then
        if rng.below(50) == 0 {
            let n = rng.below(300);
            let b: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
            text = String::from_utf8_lossy(&b).into_owned();
        }
        if let Ok(mut c) = current.lock() {
            *c = (i, text.clone());
        }
        if let Some(t) = std::env::var_os("DRIVELINE_FUZZ_TRACE") {
            // the input about to run (to catch what aborts the process: stack overflow)
            let _ = std::fs::write(t, &text);
        }
        st.inputs += 1;
        match check(&text) {
            Ok(Outcome::Rejected) => st.rejected += 1,
            Ok(Outcome::Loaded { compiled }) => {
                st.loaded += 1;
                st.compiled += compiled as usize;
            }
            Err(f) => {
                let _ = save_finding(i, &format!("seed{seed}"), &text);
                st.findings.push((i, f, text));
            }
        }
        progress.store(i, Ordering::Relaxed);
        if (i + 1) % 5000 == 0 {
            eprintln!("fuzz seed {seed}: {}", report(&st));
        }
    }
    progress.store(usize::MAX, Ordering::Relaxed);
    std::panic::set_hook(hook);
    st
}

fn save_finding(i: usize, tag: &str, text: &str) -> std::io::Result<()> {
    let d = match std::env::var_os("CARGO_TARGET_DIR") {
        Some(t) => PathBuf::from(t).join("fuzz_findings"),
        None => root().join("target/fuzz_findings"),
    };
    std::fs::create_dir_all(&d)?;
    std::fs::write(d.join(format!("{tag}-{i}.urdf")), text)
}

fn report(st: &Stats) -> String {
    let mut s = format!(
        "{} inputs: {} rejected with a located error, {} loaded ({} compiled), {} findings",
        st.inputs,
        st.rejected,
        st.loaded,
        st.compiled,
        st.findings.len()
    );
    for (i, f, _) in st.findings.iter().take(20) {
        s += &format!("\n  input {i}: {f}");
    }
    s
}

#[test]
fn campaign_of_mutated_scenarios_never_panics() {
    let cases = std::env::var("DRIVELINE_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1200);
    let seed = std::env::var("DRIVELINE_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let st = campaign(seed, cases);
    println!("fuzz seed {seed}: {}", report(&st));
    assert!(st.findings.is_empty(), "{}", report(&st));
    // the generator must reach both sides: files that load, and each kind of rejection
    assert!(st.loaded > cases / 100, "{}", report(&st));
    assert!(st.rejected > cases / 2, "{}", report(&st));
}

#[test]
fn generator_is_deterministic() {
    let files = seeds();
    let run = |seed| {
        let mut rng = Rng(seed);
        (0..50)
            .map(|_| {
                let (_, b) = rng.pick(&files);
                let (_, o) = rng.pick(&files);
                mutate(&mut rng, b, o)
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
}

#[test]
fn every_seed_is_accepted_or_rejected_with_a_line() {
    for (name, text) in seeds() {
        check(&text).unwrap_or_else(|f| panic!("{name}: {f}"));
    }
}

/// Replay every saved crash input in tests/fuzz_regressions/ (each `.urdf` with a
/// `.expected` sidecar holding a fragment of the message it must now produce, or `ok`
/// when it must load).
#[test]
fn regressions_do_not_panic() {
    let dir = root().join("tests/fuzz_regressions");
    let mut n = 0;
    let mut failures = Vec::new();
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|it| it.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    v.sort();
    for p in v
        .iter()
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
    {
        n += 1;
        let text = std::fs::read_to_string(p).unwrap();
        if let Err(f) = check(&text) {
            failures.push(format!("{}: {f}", p.display()));
            continue;
        }
        let want = std::fs::read_to_string(p.with_extension("expected"))
            .unwrap_or_else(|_| panic!("{}: no .expected sidecar", p.display()));
        let got = outcome_text(&text);
        if !got.contains(want.trim()) {
            failures.push(format!(
                "{}: got '{got}', expected '{}'",
                p.display(),
                want.trim()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    let _ = n;
}

/// `ok`, or the load or compile error message.
fn outcome_text(text: &str) -> String {
    let assets = Some(root().join("scenarios"));
    match Scenario::from_xml(text, "fuzz.urdf", assets) {
        Err(e) => e.to_string(),
        Ok(sc) => match sc.compile() {
            Ok(_) => "ok".into(),
            Err(e) => e.to_string(),
        },
    }
}
