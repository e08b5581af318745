//! The linear-analysis commands of the `driveline` binary: `modes`, `campbell`, `frf` and
//! `synthesize` (JSON keys and values, files written, typed errors with exit code 1 and no
//! panic). Each run is kept short (small models, few speeds, few evaluations).

use std::path::PathBuf;

#[path = "common/cli.rs"]
mod common;
use common::{json, run};

fn fails(args: &[&str], needle: &str) {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} succeeded");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert!(err.contains(needle), "{args:?}: '{needle}' not in: {err}");
}

fn tmp(name: &str) -> PathBuf {
    common::tmp("cli_linear", name)
}

#[test]
fn modes_of_the_gear_pair_at_rest_and_the_frf_peaks_there() {
    let v = json(&["modes", "gear_pair", "--at-rest", "--json"]);
    assert_eq!(v["scenario"], "gear_pair");
    assert_eq!(v["n_dof"], 12);
    let modes = v["modes"].as_array().unwrap();
    assert!(!modes.is_empty());
    assert_eq!(modes[0]["kind"], "Rigid");
    // ascending natural frequencies, all finite
    let f: Vec<f64> = modes
        .iter()
        .map(|m| m["natural_frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    // --below keeps the rigid mode and nothing above the limit
    let below = json(&[
        "modes",
        "gear_pair",
        "--at-rest",
        "--below",
        "200",
        "--json",
    ]);
    for m in below["modes"].as_array().unwrap() {
        assert!(m["natural_frequency_hz"].as_f64().unwrap() <= 200.0);
    }
    assert!(below["modes"].as_array().unwrap().len() < modes.len());
    assert!(v["suspension"].is_null());
    // the FRF of the gear's lateral motion to a mesh force peaks at a lightly damped
    // oscillatory mode (second method: eigenvalues vs the direct solution per frequency);
    // 2 Hz grid, so the peak sits within a grid step of a damped frequency
    let r = json(&[
        "frf",
        "gear_pair",
        "--at-rest",
        "--input",
        "mesh@gear:fy",
        "--output",
        "gear:y",
        "--hz",
        "250:450:101",
        "--json",
    ]);
    let c = &r["frequency_response"]["responses"][0];
    // an element output beside a DOF: the bearing force responds too, finite everywhere
    let e = json(&[
        "frf",
        "gear_pair",
        "--at-rest",
        "--input",
        "mesh@gear:fy",
        "--output",
        "gear:y",
        "--output",
        "gear_fore:force_y_n",
        "--hz",
        "250:450:5",
        "--json",
    ]);
    let rs = e["frequency_response"]["responses"].as_array().unwrap();
    assert_eq!(rs.len(), 2);
    assert!(
        rs[1]["magnitude"]
            .as_array()
            .unwrap()
            .iter()
            .all(|m| m.as_f64().unwrap().is_finite() && m.as_f64().unwrap() > 0.0)
    );
    let mag: Vec<f64> = c["magnitude"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let hz: Vec<f64> = r["frequency_response"]["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let (i, _) = mag
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    let peak = hz[i];
    let near = modes
        .iter()
        .filter(|m| m["kind"] == "Oscillatory")
        .map(|m| (m["frequency_hz"].as_f64().unwrap() - peak).abs())
        .fold(f64::INFINITY, f64::min);
    println!("FRF peak {peak} Hz, nearest damped mode {near} Hz away");
    assert!(
        near <= 2.0 * 2.0,
        "peak {peak} Hz is {near} Hz from every mode"
    );
}

#[test]
fn modes_of_the_resilient_reference_report_the_suspension() {
    let v = json(&[
        "modes",
        "resilient",
        "--undamped",
        "--below",
        "30",
        "--json",
    ]);
    let s = &v["suspension"];
    assert_eq!(s["closed_form_hz"].as_array().unwrap().len(), 6);
    assert_eq!(s["coupled"].as_array().unwrap().len(), 6);
    let full = s["full"].as_array().unwrap();
    assert_eq!(full.len(), 6);
    for m in full {
        assert!(m["mac"].as_f64().unwrap() >= 0.5);
        assert!(m["frequency_hz"].as_f64().unwrap() > 1.0);
    }
    assert!((s["assembly"]["mass"].as_f64().unwrap() - 86_000.0).abs() < 1.0);
}

#[test]
fn campbell_of_the_hard_mounted_reference() {
    let d = tmp("campbell");
    let ds = d.to_string_lossy().into_owned();
    let v = json(&[
        "campbell",
        "hard_mounted",
        "--rpm",
        "0:3600:4",
        "--below",
        "20",
        "--json",
        "--out",
        &ds,
    ]);
    let c = &v["campbell"];
    assert_eq!(c["reference_body"], "HSP_R");
    assert_eq!(c["speeds_rpm"].as_array().unwrap().len(), 4);
    assert!(!c["tracks"].as_array().unwrap().is_empty());
    assert_eq!(c["orders"].as_array().unwrap().len(), 2);
    // the 1x line of HSP_R at 3600 rpm is 60 Hz
    let o = c["orders"][0]["frequencies_hz"].as_array().unwrap();
    assert!((o[3].as_f64().unwrap() - 60.0).abs() < 1e-9);
    assert!(d.join("campbell.svg").exists() && d.join("campbell.png").exists());
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn synthesize_few_evaluations_writes_a_runnable_scenario() {
    let d = tmp("synth");
    let ds = d.to_string_lossy().into_owned();
    let v = json(&["synthesize", "--max-evals", "12", "--json", "--out", &ds]);
    let s = &v["synthesis"];
    assert_eq!(s["objective"], "coupled");
    let h = s["history"].as_array().unwrap();
    assert_eq!(h[0]["iteration"], 0);
    assert_eq!(h[0]["evaluation"]["design"]["k_a"], 1e8);
    assert_eq!(
        h[0]["evaluation"]["frequencies_hz"]
            .as_array()
            .unwrap()
            .len(),
        6
    );
    assert!(s["optimum"]["feasible"].as_bool().unwrap());
    assert!(
        s["optimum"]["objective_hz"].as_f64().unwrap()
            < h[0]["evaluation"]["objective_hz"].as_f64().unwrap()
    );
    assert_eq!(s["hard_loads_n"].as_array().unwrap().len(), 3);
    // the written scenario loads and steady-solves
    let file = d.join("resilient_optimal.urdf");
    let f = file.to_string_lossy().into_owned();
    let st = json(&["steady", &f, "--json"]);
    assert_eq!(st["scenario"], "resilient");
    for c in st["steady_state"]["couplings"].as_array().unwrap() {
        assert_eq!(c["within_limits"], true);
    }
    for stem in ["frequencies", "stiffnesses", "positions"] {
        assert!(d.join(format!("synthesis_{stem}.png")).exists());
    }
    assert!(d.join("synthesis.csv").exists());
    // and its text output is the Table 3-like history
    let o = run(&["synthesize", "--max-evals", "10"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success());
    assert!(out.contains("iter") && out.contains("K_a") && out.contains("active constraints"));
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn bad_input_is_a_typed_error_not_a_panic() {
    fails(
        &["campbell", "gear_pair", "--rpm", "5:1:3"],
        "expected FROM:TO:N",
    );
    fails(
        &["campbell", "gear_pair", "--rpm", "a:b"],
        "expected FROM:TO:N",
    );
    fails(&["modes", "no_such_scenario"], "not a built-in scenario");
    fails(
        &["modes", "gear_pair", "--below=-3"],
        "--below must be a positive number",
    );
    fails(
        &[
            "frf",
            "gear_pair",
            "--at-rest",
            "--input",
            "nowhere:fy",
            "--output",
            "gear:y",
            "--hz",
            "1:10:3",
        ],
        "no marker 'nowhere'",
    );
    fails(
        &[
            "frf",
            "gear_pair",
            "--at-rest",
            "--input",
            "mesh@gear:fq",
            "--output",
            "gear:y",
            "--hz",
            "1:10:3",
        ],
        "is not one of fx fy fz mx my mz",
    );
    fails(
        &[
            "frf",
            "gear_pair",
            "--at-rest",
            "--input",
            "mesh@gear:fy",
            "--output",
            "nobody:y",
            "--hz",
            "1:10:3",
        ],
        "nobody",
    );
    fails(
        &[
            "frf",
            "gear_pair",
            "--at-rest",
            "--input",
            "mesh@gear:fy",
            "--output",
            "gear_fore:no_such_output",
            "--hz",
            "1:10:3",
        ],
        "no_such_output",
    );
    fails(&["synthesize", "gear_pair"], "no body 'case'");
    fails(&["synthesize", "hard_mounted"], "0 mounts found");
    fails(
        &["synthesize", "--max-evals", "3"],
        "max_evaluations must be at least 10",
    );
}

/// The gear pair with its brake as a propeller law (`P_max / w_max = T0`, `w_max = w0`: the
/// same quadratic torque), `blades` = `blades` (or none), written into `d`.
fn propeller_gear_pair(d: &std::path::Path, blades: Option<&str>) -> String {
    let src = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/gear_pair.urdf"),
    )
    .unwrap();
    let quadratic =
        r#"<load name="brake" type="quadratic" link="gear" t0="40 kN m" w0="100 rad/s"/>"#;
    assert!(src.contains(quadratic));
    let b = blades
        .map(|b| format!(r#" blades="{b}""#))
        .unwrap_or_default();
    let propeller = format!(
        r#"<load name="brake" type="propeller" link="gear" p_max="4 MW" w_max="100 rad/s"{b}/>"#
    );
    std::fs::create_dir_all(d).unwrap();
    let f = d.join(format!("propeller_{}.urdf", blades.unwrap_or("none")));
    // nominal speeds (the steady state needs them): 4 : 1, opposite senses
    let speeds = r#"<initial_velocity link="pinion" linear="0 0 0" angular="400 0 0"/>
  <initial_velocity link="gear" linear="0 0 0" angular="-100 0 0"/>
</robot>"#;
    let text = src
        .replace(quadratic, &propeller)
        .replace("</robot>", speeds);
    std::fs::write(&f, text).unwrap();
    f.to_string_lossy().into_owned()
}

#[test]
fn blade_order_is_the_propeller_blade_count_times_its_body() {
    let d = tmp("blades");
    let f = propeller_gear_pair(&d, Some("4"));
    let campbell = |orders: &str| {
        json(&[
            "campbell",
            &f,
            "--rpm",
            "0:60000:13",
            "--below",
            "1000",
            "--orders",
            orders,
            "--json",
        ])
    };
    let (blades, four) = (campbell("blades*gear"), campbell("4*gear"));
    let o = &blades["campbell"]["orders"][0]["order"];
    assert_eq!(o["body"], "gear");
    assert_eq!(o["multiple"], 4.0);
    let crit = |v: &serde_json::Value| -> Vec<(f64, f64, u64)> {
        v["campbell"]["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                (
                    c["speed_rpm"].as_f64().unwrap(),
                    c["frequency_hz"].as_f64().unwrap(),
                    c["track"].as_u64().unwrap(),
                )
            })
            .collect()
    };
    let (cb, c4) = (crit(&blades), crit(&four));
    assert!(!cb.is_empty(), "no crossing of the blade order");
    assert_eq!(cb, c4);
    assert_eq!(
        blades["campbell"]["orders"][0]["frequencies_hz"],
        four["campbell"]["orders"][0]["frequencies_hz"]
    );
    // a propeller load without a blade count, and a body without a propeller load
    let none = propeller_gear_pair(&d, None);
    fails(
        &[
            "campbell",
            &none,
            "--rpm",
            "0:600:3",
            "--orders",
            "blades*gear",
        ],
        r#"--orders 'blades*gear': the <load type="propeller"> of 'gear' ('brake') has no blade count: add blades="N" to it, or write the count, e.g. 4*gear"#,
    );
    fails(
        &[
            "campbell",
            &f,
            "--rpm",
            "0:600:3",
            "--orders",
            "blades*pinion",
        ],
        r#"--orders 'blades*pinion': no <load type="propeller"> acts on 'pinion'"#,
    );
    fails(
        &[
            "campbell",
            &f,
            "--rpm",
            "0:600:3",
            "--orders",
            "blades*nobody",
        ],
        "--orders 'blades*nobody': no body 'nobody'",
    );
    // a blade count that is not an integer >= 1: located at the load's line
    let line = std::fs::read_to_string(&f)
        .unwrap()
        .lines()
        .position(|l| l.contains(r#"type="propeller""#))
        .unwrap()
        + 1;
    for bad in ["0", "2.5", "-4", "four"] {
        let g = propeller_gear_pair(&d, Some(bad));
        fails(
            &[
                "campbell",
                &g,
                "--rpm",
                "0:600:3",
                "--orders",
                "blades*gear",
            ],
            &format!("{g}:{line}:"),
        );
        fails(
            &["check", &g],
            &format!("attribute 'blades': '{bad}' is not a blade count (an integer >= 1)"),
        );
    }
    std::fs::remove_dir_all(&d).ok();
}
