//! A flexible body's line in the transfer-matrix and alignment analyses: clamped ends
//! (an interface to ground) in bending and torsion against the closed forms, inertias at
//! the stations they belong to, the alignment line sampled at every FE node with its
//! largest deflection, and the first modes of a long thin line against an independent FE
//! model (the fuzzer finding of docs/reliability.md, section 1a).

use driveline::analyses::chain_sweep::first_modes;
use driveline::analyses::tmm::Motion;
use driveline::analyses::tmm::from_spec::line_chain;
use driveline::fe;
use driveline::fe::{DofMask, EigenOptions, Material, Section};
use driveline::io::scenario::Scenario;
use std::f64::consts::PI;
use std::process::Command;

const E: f64 = 210e9;
const G: f64 = 80.8e9;
const RHO: f64 = 7850.0;

/// A steel line `length` m of `d` m from station 0, element length `h`, with `extra`
/// (interfaces, supports, point masses) inside its `<flexible_body>`, and `links` before
/// it.
fn scenario(links: &str, length: f64, d: f64, h: f64, extra: &str) -> Scenario {
    let xml = format!(
        r#"<?xml version="1.0"?>
<robot name="line_ends">
  <analysis step="1e-4" rho_inf="0.9" end_time="0.002" output_interval="0"/>
  {links}
  <flexible_body name="beam" modes="4" modal_damping="0.02">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <segment x_start="0" x_end="{length}" outer_diameter="{d}" inner_diameter="0" youngs_modulus="{E}" shear_modulus="{G}" density="{RHO}" max_element_length="{h}"/>
    {extra}
  </flexible_body>
</robot>
"#
    );
    Scenario::from_xml(&xml, "line_ends.urdf", None).unwrap()
}

/// Euler-Bernoulli frequency of `beta_l` for a solid steel beam `l` m of `d` m (Hz).
fn eb_hz(beta_l: f64, l: f64, d: f64) -> f64 {
    let (ei, mu) = (E * PI * d.powi(4) / 64.0, RHO * PI * d * d / 4.0);
    beta_l * beta_l / (2.0 * PI * l * l) * (ei / mu).sqrt()
}

/// The order of the Timoshenko lowering of mode `beta_l` (relative): `(beta r)^2 (1 + E /
/// (k G)) / 2`, `r` the radius of gyration, the first-order correction of a simply
/// supported beam (Timoshenko, "Vibration Problems in Engineering", s. 5.13); other ends
/// change its coefficient (the clamped modes measured here are lowered 1.1-1.6x as much).
/// The line chain is a Timoshenko beam with rotary inertia, the closed form
/// Euler-Bernoulli.
fn timoshenko_shift(beta_l: f64, l: f64, d: f64) -> f64 {
    let sec = Section::solid_circle(d).unwrap();
    let (k, _) = sec
        .shear_coefficients(&Material::new(E, G, RHO).unwrap())
        .unwrap();
    let r = d / 4.0;
    (beta_l / l * r).powi(2) * (1.0 + E / (k * G)) / 2.0
}

/// Bending frequencies of line `beam` against the closed form `beta_l`: each below the
/// Euler-Bernoulli value (shear and rotary inertia only lower it) by at most 3x the
/// order of the Timoshenko lowering ([`timoshenko_shift`]); returns the largest relative
/// difference.
fn check_bending(sc: &Scenario, l: f64, d: f64, beta_l: &[f64]) -> f64 {
    let c = line_chain(&sc.spec, "beam", Motion::Bending).unwrap();
    let fv = first_modes(&c, beta_l.len()).unwrap();
    assert!(fv.check.unwrap().passed);
    let f = fv.frequencies_hz();
    let mut worst = 0.0f64;
    for (n, bl) in beta_l.iter().enumerate() {
        let exact = eb_hz(*bl, l, d);
        let shift = timoshenko_shift(*bl, l, d);
        let rel = 1.0 - f[n] / exact;
        assert!(
            rel > 0.0 && rel <= 3.0 * shift,
            "mode {}: {} Hz against {exact} Hz (EB): lowered by {rel:.3e}, Timoshenko {shift:.3e}",
            n + 1,
            f[n]
        );
        worst = worst.max(rel);
    }
    worst
}

#[test]
fn clamped_free_line_in_bending_matches_the_closed_form() {
    // 4 m, 20 mm: slender (L / r = 800), so the Timoshenko lowering is below 4e-4
    let (l, d) = (4.0, 0.02);
    let sc = scenario(
        "",
        l,
        d,
        0.05,
        r#"<interface name="clamp" station="0" link="ground" connection="fixed"/>"#,
    );
    let beta_l = [1.8751041, 4.6940911, 7.8547574, 10.9955407];
    let worst = check_bending(&sc, l, d, &beta_l);
    // the difference is the Timoshenko term: it falls as (r / L)^2, to the closed form
    let thin = scenario(
        "",
        l,
        d / 2.0,
        0.05,
        r#"<interface name="clamp" station="0" link="ground" connection="fixed"/>"#,
    );
    let worst_thin = check_bending(&thin, l, d / 2.0, &beta_l);
    let ratio = worst / worst_thin;
    assert!(
        (ratio / 4.0 - 1.0).abs() < 0.02,
        "{worst:e} / {worst_thin:e}"
    );
    eprintln!(
        "clamped-free bending: largest relative difference to Euler-Bernoulli {worst:.2e} \
         (d = {d} m), {worst_thin:.2e} (d/2), ratio {ratio:.3}"
    );
}

#[test]
fn clamped_flange_on_a_bearing_in_bending_matches_the_closed_form() {
    // clamped at the flange (station 0), a bearing at the far end: clamped-pinned,
    // tan(beta L) = tanh(beta L)
    let (l, d) = (4.0, 0.02);
    let sc = scenario(
        "",
        l,
        d,
        0.05,
        r#"<interface name="flange" station="0" link="ground" connection="fixed"/>
    <support name="B1" station="4" type="lateral"/>"#,
    );
    let worst = check_bending(&sc, l, d, &[3.9266023, 7.0685835, 10.2101761, 13.3517688]);
    eprintln!("clamped-pinned bending: largest relative difference to Euler-Bernoulli {worst:.2e}");
    // the same clamp at the other end: the line read backwards (pinned-clamped)
    let sc = scenario(
        "",
        l,
        d,
        0.05,
        r#"<interface name="flange" station="4" link="ground" connection="fixed"/>
    <support name="B1" station="0" type="lateral"/>"#,
    );
    let w2 = check_bending(&sc, l, d, &[3.9266023, 7.0685835, 10.2101761, 13.3517688]);
    assert!((w2 - worst).abs() < 1e-8, "{w2:e} vs {worst:e}");
}

#[test]
fn clamped_free_line_in_torsion_matches_the_closed_form() {
    let (l, d) = (2.0, 0.05);
    let sc = scenario(
        "",
        l,
        d,
        0.1,
        r#"<interface name="clamp" station="0" link="ground" connection="fixed"/>"#,
    );
    let c = line_chain(&sc.spec, "beam", Motion::Torsional).unwrap();
    let fv = first_modes(&c, 4).unwrap();
    assert!(fv.check.unwrap().passed);
    let cs = (G / RHO).sqrt();
    let mut worst = 0.0f64;
    for (n, f) in fv.frequencies_hz().iter().take(4).enumerate() {
        let exact = (2 * n + 1) as f64 * cs / (4.0 * l);
        worst = worst.max((f / exact - 1.0).abs());
    }
    // a uniform shaft field is exact; what is left is the bisection tolerance
    assert!(worst < 1e-10, "{worst:e}");
    eprintln!("clamped-free torsion: largest relative error {worst:.2e}");
}

/// Runs the built binary; stdout.
fn driveline(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_driveline"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn write(name: &str, sc: &Scenario) -> String {
    let dir = std::env::temp_dir().join("driveline_tmm_line_ends");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, sc.spec.to_xml()).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn tmm_json_attaches_inertias_to_their_stations() {
    // clamped at 0, two bearings, then a disk hung on the free end (a body joined only to
    // the line): the disk's inertia belongs to the last station, not the first
    let (l, d, jp, jd, m) = (2.0, 0.05, 0.2, 0.1, 20.0);
    let links = format!(
        r#"<link name="disk">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{m}"/>
      <inertia ixx="{jp}" ixy="0" ixz="0" iyy="{jd}" iyz="0" izz="{jd}"/></inertial>
  </link>
  <joint name="disk_free" type="floating"><parent link="ground"/><child link="disk"/>
    <origin xyz="{l} 0 0" rpy="0 0 0"/></joint>"#
    );
    let sc = scenario(
        &links,
        l,
        d,
        0.1,
        r#"<interface name="clamp" station="0" link="ground" connection="fixed"/>
    <support name="B1" station="0.5" type="lateral"/>
    <support name="B2" station="1.0" type="lateral"/>
    <interface name="disk_flange" station="2" link="disk" connection="fixed"/>"#,
    );
    let file = write("inertia_station.urdf", &sc);
    for (motion, inertia) in [("torsional", jp), ("bending", jd)] {
        let out = driveline(&["tmm", &file, "--line", "beam", "--motion", motion, "--json"]);
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let st = v["stations"].as_array().unwrap();
        let names: Vec<&str> = st.iter().map(|s| s["name"].as_str().unwrap()).collect();
        assert_eq!(names, ["clamp", "B1", "B2", "disk_flange"], "{motion}");
        let j: Vec<f64> = st
            .iter()
            .map(|s| s["inertia_kg_m2"].as_f64().unwrap())
            .collect();
        assert_eq!(j, [0.0, 0.0, 0.0, inertia], "{motion}");
        let x: Vec<f64> = st.iter().map(|s| s["x_m"].as_f64().unwrap()).collect();
        assert_eq!(x, [0.0, 0.5, 1.0, 2.0], "{motion}");
        if motion == "bending" {
            assert_eq!(st[3]["mass_kg"].as_f64(), Some(m));
            assert_eq!(st[0]["mass_kg"].as_f64(), Some(0.0));
        } else {
            // clamped shaft with a tip disk: beta tan beta = J_shaft / J_tip,
            // f = beta c / (2 pi L) (Den Hartog, "Mechanical Vibrations", s. 8.2)
            let j_shaft = RHO * PI * d.powi(4) / 32.0 * l;
            let ratio = j_shaft / jp;
            let (mut lo, mut hi) = (1e-9, PI / 2.0 - 1e-12);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid * mid.tan() < ratio {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let exact = lo * (G / RHO).sqrt() / (2.0 * PI * l);
            let f = v["modes"][0]["frequency_hz"].as_f64().unwrap();
            assert!((f / exact - 1.0).abs() < 1e-9, "{f} vs {exact}");
            eprintln!(
                "shaft with end disk: {f} Hz vs {exact} Hz ({:.1e})",
                (f / exact - 1.0).abs()
            );
        }
        // the largest amplitude of the first mode is at the disk, on the overhang
        let at = v["modes"][0]["largest_at"].as_str().unwrap();
        assert!(at.starts_with("disk_flange"), "{motion}: {at}");
    }
}

/// `(x_m, deflection_m)` of the vertical line of an `align --json` run, and the largest
/// |deflection| its text output prints (mm).
fn align_line(file: &str) -> (Vec<(f64, f64)>, f64) {
    let v: serde_json::Value =
        serde_json::from_str(&driveline(&["align", file, "--json"])).unwrap();
    let line: Vec<(f64, f64)> = v["vertical"]["line"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["x_m"].as_f64().unwrap(),
                p["deflection_m"].as_f64().unwrap(),
            )
        })
        .collect();
    let text = driveline(&["align", file]);
    let printed: f64 = text
        .lines()
        .find_map(|l| l.strip_prefix("largest deflection "))
        .and_then(|l| l.split_whitespace().next())
        .unwrap()
        .parse()
        .unwrap();
    (line, printed)
}

/// Every FE node `k h` (0..=n) is a point of the line.
fn has_every_node(line: &[(f64, f64)], n: usize, h: f64) {
    for k in 0..=n {
        let x = k as f64 * h;
        assert!(
            line.iter().any(|p| (p.0 - x).abs() < 1e-9),
            "no line point at the FE node x = {x}"
        );
    }
}

#[test]
fn simply_supported_line_sags_5wl4_over_384ei_at_midspan() {
    let (l, d, h) = (4.0, 0.05, 0.1);
    let sc = scenario(
        "",
        l,
        d,
        h,
        r#"<support name="A" station="0" type="lateral"/>
    <support name="B" station="4" type="lateral"/>"#,
    );
    let file = write("simply_supported.urdf", &sc);
    let (line, printed) = align_line(&file);
    has_every_node(&line, 40, h);
    let wmax = line.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
    // printed with 4 decimals in mm
    assert!(
        (printed - wmax * 1e3).abs() <= 0.5e-4,
        "{printed} vs {wmax}"
    );
    let mid = line
        .iter()
        .find(|p| (p.0 - 2.0).abs() < 1e-9)
        .unwrap()
        .1
        .abs();
    assert_eq!(mid, wmax);
    let sec = Section::solid_circle(d).unwrap();
    let mat = Material::new(E, G, RHO).unwrap();
    let (k, _) = sec.shear_coefficients(&mat).unwrap();
    let w = RHO * sec.area() * 9.81;
    let eb = 5.0 * w * l.powi(4) / (384.0 * E * sec.iz());
    // the static Timoshenko solution adds the shear sag w L^2 / (8 k G A)
    let shear = w * l * l / (8.0 * k * G * sec.area());
    assert!(
        (mid / (eb + shear) - 1.0).abs() < 1e-9,
        "{mid} vs {eb} + {shear}"
    );
    assert!((mid / eb - 1.0).abs() < 2.0 * shear / eb);
    eprintln!(
        "simply supported: midspan {mid:.6e} m, 5wL^4/384EI {eb:.6e} m (shear sag {:.1e} relative); with the shear sag {:.1e}",
        shear / eb,
        (mid / (eb + shear) - 1.0).abs()
    );
}

#[test]
fn continuous_and_overhung_lines_report_their_largest_deflection() {
    // three equal spans: the old line (field ends only) had only the bearings, 0 mm
    let (l, d, h) = (6.0, 0.05, 0.1);
    let sc = scenario(
        "",
        l,
        d,
        h,
        r#"<support name="A" station="0" type="lateral"/>
    <support name="B" station="2" type="lateral"/>
    <support name="C" station="4" type="lateral"/>
    <support name="D" station="6" type="lateral"/>"#,
    );
    let file = write("continuous.urdf", &sc);
    let (line, printed) = align_line(&file);
    has_every_node(&line, 60, h);
    let wmax = line.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
    assert!(wmax > 0.0);
    assert!(
        (printed - wmax * 1e3).abs() <= 0.5e-4,
        "{printed} vs {wmax}"
    );
    // end span of a three-span continuous beam: 0.0069 w L^4 / EI (Roark, Table 8.x)
    let sec = Section::solid_circle(d).unwrap();
    let w = RHO * sec.area() * 9.81;
    let eb = 0.0069 * w * 2f64.powi(4) / (E * sec.iz());
    assert!((wmax / eb - 1.0).abs() < 0.01, "{wmax} vs {eb}");
    // an overhung rotor: a 30 kg disk 0.5 m beyond the second bearing
    let links = r#"<link name="disk">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="30"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="disk_free" type="floating"><parent link="ground"/><child link="disk"/>
    <origin xyz="2.5 0 0" rpy="0 0 0"/></joint>"#;
    let sc = scenario(
        links,
        2.5,
        d,
        h,
        r#"<support name="A" station="0" type="lateral"/>
    <support name="B" station="2" type="lateral"/>
    <interface name="disk_flange" station="2.5" link="disk" connection="fixed"/>"#,
    );
    let file = write("overhung.urdf", &sc);
    let (line, printed) = align_line(&file);
    has_every_node(&line, 25, h);
    let wmax = line.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
    assert!(
        (printed - wmax * 1e3).abs() <= 0.5e-4,
        "{printed} vs {wmax}"
    );
    // the tip deflection of the overhang (superposition, Euler-Bernoulli + shear), the
    // largest: P a^2 (L + a) / 3EI + q a^3 (4 L + 3 a) / 24 EI - q L^3 a / 24 EI
    let (ll, a, p) = (2.0, 0.5, 30.0 * 9.81);
    let ei = E * sec.iz();
    let tip = p * a * a * (ll + a) / (3.0 * ei)
        + w * a.powi(3) * (4.0 * ll + 3.0 * a) / (24.0 * ei)
        - w * ll.powi(3) * a / (24.0 * ei);
    let at_tip = line.last().unwrap();
    assert!((at_tip.0 - 2.5).abs() < 1e-12);
    assert!(
        (at_tip.1.abs() / tip - 1.0).abs() < 0.01,
        "{} vs {tip}",
        at_tip.1
    );
}

#[test]
fn long_thin_line_first_modes_match_an_independent_fe_model() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fuzz_regressions/commands/long_thin_line.urdf"
    );
    let sc = Scenario::open(file).unwrap();
    let c = line_chain(&sc.spec, "shaft_line", Motion::Bending).unwrap();
    let n = 5;
    let fv = first_modes(&c, n).unwrap();
    let check = fv.check.unwrap();
    assert!(check.passed);
    // the cross-check covered the reported modes, not the 179 below 100 Hz
    assert!(check.fe_count <= 2 * n, "{check:?}");
    let t = fv.frequencies_hz();
    // the FE model of the same line (Timoshenko elements of src/fe, 0.25 m), bending in
    // one plane, supports fixed laterally, the gear and propeller bodies lumped
    let f = &sc.spec.flexible_bodies[0];
    let driveline::spec::FlexModelSpec::BeamLine { segments, .. } = &f.model else {
        panic!("a beam line")
    };
    let s = &segments[0];
    let mut points: Vec<(String, f64)> = f
        .supports
        .iter()
        .map(|p| (p.name.clone(), -1.0 - p.station))
        .collect();
    points.push(("flange".into(), -1.0));
    points.push(("propeller".into(), -219.0));
    let line = fe::ShaftLineSpec {
        x_start: -1.0,
        segments: vec![fe::Segment {
            x_end: -219.0,
            outer: s.outer_diameter,
            inner: s.inner_diameter,
        }],
        material: Material::new(s.youngs_modulus, s.shear_modulus, s.density).unwrap(),
        max_element_length: 0.25,
        points,
        shear: fe::ShearModel::Timoshenko,
        rotary_inertia: true,
    };
    let mut model = line.mesh().unwrap();
    model
        .add_point_mass("flange", 22000.0, 40000.0, 22000.0)
        .unwrap();
    model
        .add_point_mass("propeller", 30000.0, 95000.0, 50000.0)
        .unwrap();
    // bending in x-y: uy and rz free
    let keep = [1usize, 5];
    let mask = DofMask(std::array::from_fn(|i| !keep.contains(&i)));
    for k in 0..model.nodes.len() {
        model.fix(k, mask).unwrap();
    }
    for p in &f.supports {
        model.fix(p.name.as_str(), DofMask::LATERAL).unwrap();
    }
    let sys = model.assemble().unwrap();
    let fe_f = fe::modes(&sys, n, &EigenOptions::default())
        .unwrap()
        .frequencies_hz();
    let mut worst = 0.0f64;
    for k in 0..n {
        worst = worst.max((t[k] / fe_f[k] - 1.0).abs());
    }
    // Timoshenko elements with consistent mass, 0.25 m against wavelengths of tens of m
    assert!(worst < 1e-6, "{t:?} vs {fe_f:?}");
    eprintln!("long thin line: first {n} TMM vs FE, largest relative difference {worst:.2e}");
}

#[test]
fn two_rigid_holds_at_one_station_are_a_located_error() {
    // a clamp and a bearing at the same station: the reaction split is undetermined, the
    // boundary matrix singular at every frequency (the alignment printed 1e32 kN/mm)
    let sc = scenario(
        "",
        2.0,
        0.05,
        0.1,
        r#"<interface name="clamp" station="0" link="ground" connection="fixed"/>
    <support name="S0" station="0" type="lateral"/>
    <support name="S1" station="1" type="lateral"/>
    <support name="S1b" station="1" type="lateral"/>"#,
    );
    for e in [
        line_chain(&sc.spec, "beam", Motion::Bending).unwrap_err(),
        driveline::analyses::tmm::from_spec::alignment_line(&sc.spec, "beam").unwrap_err(),
    ] {
        let m = e.to_string();
        assert!(
            m.contains("'clamp'") && m.contains("already held by 'S0'"),
            "{m}"
        );
    }
    // in torsion a bearing holds nothing: the chain is built
    assert!(line_chain(&sc.spec, "beam", Motion::Torsional).is_ok());
}
