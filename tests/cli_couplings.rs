//! The `tmm`, `align` and `sweep` commands of the `driveline` binary: their JSON against
//! the library computed independently (the reference chains of `reference::tmm_line`, the
//! exact UUV continuum of `reference::uuv`, the reference alignment line, the modal FE
//! forced response of `analyses::torsional`), shard merge equal to the whole sweep bit for
//! bit, and bad input exiting 1 with one clear message.

use driveline::analyses::alignment::Condition;
use driveline::analyses::tmm::{FreeVibrationOptions, free_vibration};
use driveline::analyses::torsional;
use driveline::analyses::torsional::ModalModel;
use driveline::reference::{shaft_line, tmm_line, uuv};
use serde_json::Value;
use std::path::PathBuf;

#[path = "common/cli.rs"]
mod common;
use common::{json, run};

fn fails(args: &[&str], fragment: &str) {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    assert!(
        err.starts_with("error: ") && err.contains(fragment),
        "{args:?}: {err}"
    );
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: one line: {err}"
    );
    assert!(!err.contains("panicked"));
}

fn tmp(name: &str) -> PathBuf {
    common::tmp("cc", name)
}

fn freqs(v: &Value) -> Vec<f64> {
    v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect()
}

#[test]
fn tmm_uuv_shaft_matches_the_exact_continuum() {
    let d = tmp("tmm");
    let v = json(&[
        "tmm",
        "uuv_shaft",
        "--modes",
        "3",
        "--json",
        "--out",
        d.to_str().unwrap(),
    ]);
    for f in ["modes.csv", "mode_shapes.svg", "mode_shapes.png"] {
        assert!(d.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(d.join("modes.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4);
    let _ = std::fs::remove_dir_all(&d);
    assert_eq!(v["motion"], "torsional");
    assert_eq!(v["held"][0], "journal1");
    assert_eq!(v["stations"].as_array().unwrap().len(), 48);
    assert_eq!(v["check"]["passed"], true);
    assert_eq!(v["springs"][19]["elements"][0], "coupling");
    let f = freqs(&v);
    // independent: the continuous shafts by exact field matrices (uuv.rs), k = 300 N m/deg
    let exact = free_vibration(
        &uuv::torsional_chain(uuv::stiffness_from_nm_per_deg(300.0), None),
        &FreeVibrationOptions::up_to(6000.0),
    )
    .unwrap()
    .frequencies_hz();
    for i in 0..3 {
        let e = (f[i] / exact[i] - 1.0).abs();
        eprintln!(
            "tmm uuv_shaft mode {}: {:.6} Hz vs exact {:.6} Hz, rel {e:.1e}",
            i + 1,
            f[i],
            exact[i]
        );
        // 10 mm lumped slices: second order in h, growing with the mode's wave number
        // (mode 1 ~1e-6; modes 2-3 at 4.2 kHz have omega h / c ~ 0.08, ~ 1e-3 relative)
        assert!(e < if i == 0 { 1e-5 } else { 5e-3 }, "{e}");
    }
    // mode shapes are normalised to a largest station value of 1
    let s = v["modes"][0]["shape"].as_array().unwrap();
    let big = s
        .iter()
        .map(|x| x.as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert_eq!(big, 1.0);
}

#[test]
fn tmm_reference_shaft_line_matches_the_reference_chains() {
    for (motion, chain) in [
        ("torsional", tmm_line::torsional_chain().unwrap()),
        ("bending", tmm_line::bending_chain().unwrap()),
    ] {
        let v = json(&[
            "tmm",
            "hard_mounted",
            "--line",
            "shaft_line",
            "--motion",
            motion,
            "--modes",
            "10",
            "--json",
        ]);
        let f = freqs(&v);
        assert_eq!(f.len(), 10);
        let want = free_vibration(&chain, &FreeVibrationOptions::up_to(f[9] * 1.01))
            .unwrap()
            .frequencies_hz();
        let e = f
            .iter()
            .zip(&want)
            .map(|(a, b)| (a / b - 1.0).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "tmm hard_mounted --line shaft_line {motion}: 10 modes {:.4}..{:.4} Hz, worst rel {e:.1e} vs tmm::reference",
            f[0], f[9]
        );
        // the same continuum (fields, supports, propeller) built from the scenario file:
        // only the bisection tolerance (1e-13) and station round-off separate them
        assert!(e < 1e-9, "{motion}: {e}");
    }
}

#[test]
fn align_reference_line_matches_the_library() {
    let d = tmp("align");
    let v = json(&[
        "align",
        "hard_mounted",
        "--json",
        "--out",
        d.to_str().unwrap(),
    ]);
    let want = shaft_line::alignment_line().solve(Condition::Cold).unwrap();
    let r = v["vertical"]["reactions"].as_array().unwrap();
    assert_eq!(r.len(), 11);
    let mut worst = 0.0f64;
    for (got, w) in r.iter().zip(&want.vertical.reactions) {
        assert_eq!(got["name"], w.name.as_str());
        worst = worst.max((got["reaction_n"].as_f64().unwrap() / w.reaction - 1.0).abs());
    }
    let inf = v["influence_n_per_m"].as_array().unwrap();
    let scale = want.influence[0][0].abs();
    for (i, row) in inf.iter().enumerate() {
        for (j, x) in row.as_array().unwrap().iter().enumerate() {
            worst = worst.max((x.as_f64().unwrap() - want.influence[i][j]).abs() / scale);
        }
    }
    eprintln!(
        "align hard_mounted: reactions and influence matrix vs shaft_line::alignment_line, worst rel {worst:.1e}"
    );
    // the same line (segments, bearings, propeller weight) from the scenario: equal up to
    // station round-off in the transfer matrices
    assert!(worst < 1e-9, "{worst}");
    // self-weight: the reactions carry the line and the propeller
    let sum: f64 = r.iter().map(|b| b["reaction_n"].as_f64().unwrap()).sum();
    let w = 9.81
        * (7850.0 * std::f64::consts::PI / 4.0 * (0.6f64.powi(2) - 0.25f64.powi(2)) * 109.0
            + 30_000.0);
    assert!((sum / w - 1.0).abs() < 1e-9, "{sum} vs {w}");
    for f in [
        "line.csv",
        "influence.csv",
        "deflection.svg",
        "deflection.png",
        "moment.svg",
        "moment.png",
    ] {
        assert!(d.join(f).is_file(), "{f}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// The UUV shaft of links and quill shafts against the same line written directly from
/// `reference-uuv.md` (the seven segments with the coupling gap closed, the hubs as weights
/// at their nodes, the coupling a moment release with its 2e3 N m/rad bending spring, the
/// four bearings rigid): the scenario mapping (slices, beams, ball bearings) must give
/// the same reactions; and equilibrium: the reactions carry the whole weight.
#[test]
fn align_uuv_quill_line_matches_the_reference_line() {
    use driveline::analyses::alignment::{Bearing, Coupling, CouplingKind, ShaftLine};
    use driveline::fe::Material;
    let v = json(&["align", "uuv_shaft", "--json"]);
    let gap = uuv::STERN_HUB_X - uuv::DRIVE_HUB_X;
    let mut l = ShaftLine::new(
        0.0,
        Material::new(uuv::YOUNGS_MODULUS, uuv::SHEAR_MODULUS, uuv::DENSITY).unwrap(),
    );
    for s in uuv::segments() {
        let shift = if s.shaft == uuv::Shaft::Stern {
            gap
        } else {
            0.0
        };
        l.segment(s.x_to - shift, s.diameter, 0.0);
    }
    for (i, &x) in uuv::BEARING_X.iter().enumerate() {
        let shift = if i >= 2 { gap } else { 0.0 };
        l.bearings
            .push(Bearing::rigid(&format!("bearing{}", i + 1), x - shift));
    }
    for h in uuv::hubs() {
        l.weights
            .push((h.name.into(), uuv::DRIVE_HUB_X, h.mass() * 9.81));
    }
    l.couplings.push(Coupling {
        name: "coupling".into(),
        x: uuv::DRIVE_HUB_X,
        kind: CouplingKind::Gear {
            bending_stiffness: uuv::COUPLING_OTHER_STIFFNESS.2,
            mancuso: None,
        },
    });
    let want = l.solve(Condition::Cold).unwrap();
    let r = v["vertical"]["reactions"].as_array().unwrap();
    let mut worst = 0.0f64;
    for (i, (got, w)) in r.iter().zip(&want.vertical.reactions).enumerate() {
        assert_eq!(got["x_m"].as_f64().unwrap(), uuv::BEARING_X[i]);
        worst = worst.max((got["reaction_n"].as_f64().unwrap() / w.reaction - 1.0).abs());
    }
    let sum: f64 = r.iter().map(|b| b["reaction_n"].as_f64().unwrap()).sum();
    let weight = uuv::mass_properties().total_mass * 9.81;
    let e_sum = (sum / weight - 1.0).abs();
    eprintln!(
        "align uuv_shaft: reactions {:?} N vs the reference line, worst rel {worst:.1e}; sum {sum:.6} N vs weight {weight:.6} N, rel {e_sum:.1e}",
        r.iter()
            .map(|b| b["reaction_n"].as_f64().unwrap())
            .collect::<Vec<_>>()
    );
    // the same beams split at more stations, the same weights: round-off in the transfer
    // matrices over 48 fields
    assert!(worst < 1e-9, "{worst}");
    assert!(e_sum < 1e-12, "{e_sum}");
}

const SWEEP: [&str; 14] = [
    "sweep",
    "uuv_shaft",
    "--param",
    "coupling.torsional_stiffness",
    "--values",
    "300,1000",
    "--unit",
    "N m/deg",
    "--speeds",
    "12000,24000,60000",
    "--orders",
    "1,2",
    "--modes",
    "2",
];

#[test]
fn sweep_values_against_the_modal_fe_and_shards_merge_bitwise() {
    let dw = tmp("sweep_whole");
    let mut whole_args = SWEEP.to_vec();
    whole_args.extend(["--json", "--out", dw.to_str().unwrap()]);
    let whole = run(&whole_args);
    assert!(
        whole.status.success(),
        "{}",
        String::from_utf8_lossy(&whole.stderr)
    );
    let v: Value = serde_json::from_slice(&whole.stdout).unwrap();
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 2 * 3 * 2);
    for f in [
        "sweep.json",
        "frequencies.svg",
        "amplitude_order1.png",
        "amplitude_order2.svg",
    ] {
        assert!(dw.join(f).is_file(), "{f}");
    }
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string(dw.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(file, v);
    let _ = std::fs::remove_dir_all(&dw);
    // natural frequencies: the same chain as `tmm` (the scenario's k is this value); the
    // search bands differ (2 modes here, 1 there), so the bisection tolerance 1e-13 decides
    let t = json(&["tmm", "uuv_shaft", "--modes", "1", "--json"]);
    let (a, b) = (
        pts[0]["frequencies_hz"][0].as_f64().unwrap(),
        t["modes"][0]["frequency_hz"].as_f64().unwrap(),
    );
    assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b}");
    // forced response vs the reference's modal FE closed form (1.25 mm elements, 2 %
    // modal damping; independent model and damping law: the loss factor 0.04 = 2 zeta
    // matches the modal damping at resonance only, off resonance the two differ by
    // ~(eta^2 - (2 zeta r)^2) / (2 (1 - r^2)^2), plus the lumping of the 10 mm slices;
    // measured 1.9e-3 at worst)
    let mut worst = 0.0f64;
    for p in pts {
        let k = p["value"].as_f64().unwrap();
        let m = ModalModel::uuv(k, 1.25e-3).unwrap();
        let rpm = p["rpm"].as_f64().unwrap();
        let n = p["order"].as_u64().unwrap() as u32;
        let want = torsional::forced_closed_form(&m, rpm, n).amplitude_deg;
        let got = p["twist_amplitude_deg"].as_f64().unwrap();
        let e = (got / want - 1.0).abs();
        eprintln!(
            "sweep k = {:.0} N m/deg, {rpm} rpm x{n}: {got:.6e} deg vs modal FE {want:.6e} deg, rel {e:.1e}",
            k * std::f64::consts::PI / 180.0
        );
        worst = worst.max(e);
    }
    eprintln!("sweep vs modal FE closed form: worst rel {worst:.1e}");
    assert!(worst < 1e-2, "{worst}");
    // three shards, written with --out, merged by the binary: the same document bit for bit
    let d = tmp("sweep");
    let mut files = Vec::new();
    for i in 0..3 {
        let mut a = SWEEP.to_vec();
        let shard = format!("{i}/3");
        a.extend(["--shard", shard.as_str(), "--out", d.to_str().unwrap()]);
        let o = run(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        files.push(d.join(format!("shard_{i}_of_3.json")));
    }
    let mut m = vec!["sweep", "--merge"];
    let names: Vec<String> = files
        .iter()
        .rev()
        .map(|f| f.display().to_string())
        .collect();
    m.extend(names.iter().map(|s| s.as_str()));
    m.push("--json");
    let merged = run(&m);
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    assert_eq!(
        String::from_utf8_lossy(&merged.stdout),
        String::from_utf8_lossy(&whole.stdout),
        "merged shards differ from the whole sweep"
    );
    // a missing shard is an error
    let mut bad = vec!["sweep", "--merge"];
    bad.extend(names[..2].iter().map(|s| s.as_str()));
    fails(&bad, "is missing");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_input_exits_1_with_a_clear_message() {
    // a geared system is not a single shaft line: located at the gear mesh
    fails(
        &["tmm", "hard_mounted"],
        "hard_mounted>:254:3: <gear_mesh name=\"M1_UR\">",
    );
    fails(
        &["tmm", "torsional_chain", "--line", "x"],
        "no flexible body 'x'",
    );
    fails(
        &["tmm", "uuv_shaft", "--motion", "bending"],
        "--motion bending needs --line",
    );
    fails(
        &["align", "torsional_chain"],
        "no quill shafts to make a line of",
    );
    fails(
        &[
            "sweep",
            "uuv_shaft",
            "--param",
            "coupling.radial_stiffness",
            "--values",
            "1,2",
        ],
        "cannot sweep 'radial_stiffness'",
    );
    fails(
        &[
            "sweep",
            "uuv_shaft",
            "--param",
            "coupling.torsional_stiffness",
            "--values",
            "1:2:1",
        ],
        "FROM:TO:N needs N >= 2",
    );
    fails(
        &[
            "sweep",
            "uuv_shaft",
            "--param",
            "coupling.torsional_stiffness",
            "--values",
            "300",
            "--unit",
            "N/m",
        ],
        "wrong unit 'N/m'",
    );
    fails(
        &[
            "sweep",
            "uuv_shaft",
            "--param",
            "coupling.torsional_stiffness",
            "--values",
            "300",
            "--shard",
            "3/3",
        ],
        "need 0 <= i < n",
    );
    fails(&["tmm", "no_such_scenario"], "not a built-in scenario");
}
