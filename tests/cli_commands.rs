//! The `driveline` binary: overview, check and run (table, --json, --out), built-in names,
//! the bad-input corpus (one message with file:line on stderr, exit code 1, no panic, no
//! output files), and an interrupted run leaving the previous complete file.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

#[path = "common/cli.rs"]
mod common;
#[path = "bad_scenarios/corpus.rs"]
mod corpus;
use common::{bin, run, text};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("driveline_cli_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn files_in(d: &Path) -> Vec<String> {
    match std::fs::read_dir(d) {
        Ok(it) => {
            let mut v: Vec<String> = it
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            v.sort();
            v
        }
        Err(_) => Vec::new(),
    }
}

#[test]
fn no_arguments_prints_an_overview() {
    let o = run(&[]);
    assert!(o.status.success());
    let s = text(&o.stdout);
    assert!(
        s.contains("driveline check SCENARIO") && s.contains("driveline run SCENARIO"),
        "{s}"
    );
    assert!(
        s.contains("Built-in scenarios: hard_mounted, resilient, gear_pair, torsional_chain"),
        "{s}"
    );
}

#[test]
fn usage_errors_exit_with_2_and_unknown_scenarios_with_1() {
    let o = run(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["check", "no_such_scenario"]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(
        e.starts_with("error: no_such_scenario: no such file, and not a built-in scenario"),
        "{e}"
    );
    assert!(o.stdout.is_empty());
}

#[test]
fn check_summarises_as_table_and_json() {
    let o = run(&["check", "torsional_chain"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(
        s.contains("10 bodies, 60 DOF, 50 constraint equations"),
        "{s}"
    );
    let o = run(&["check", "torsional_chain", "--json"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["scenario"], "torsional_chain");
    assert_eq!(v["dof"], 60);
    assert_eq!(v["constraints"], 50);
    assert_eq!(v["mass_total_kg"], 100.0);
    assert_eq!(v["elements"]["revolute_joints"], 10);
    assert_eq!(v["elements"]["torsional_springs"], 9);
    assert_eq!(v["bodies"].as_array().unwrap().len(), 10);
    assert_eq!(v["bodies"][0]["name"], "disk1");
    assert!(v["warnings"].as_array().unwrap().is_empty());
    // a path works like a built-in name
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/chocked_block.urdf");
    let o = run(&["check", p, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["elements"]["mounts"], 8);
}

#[test]
fn check_weighs_the_flexible_shaft_line() {
    let o = run(&["check", "resilient", "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // reference-gearbox.md: one steel tube, 0.6 m outer / 0.25 m inner diameter, 109 m,
    // 7850 kg/m^3, no point masses on the line: m = rho pi/4 (D^2 - d^2) L. Tolerance: the
    // FE mass is u^T M u of consistent beam mass matrices, exact for a rigid translation
    // up to round-off.
    let line = 7850.0 * std::f64::consts::FRAC_PI_4 * (0.6f64.powi(2) - 0.25f64.powi(2)) * 109.0;
    let fe = v["mass_flexible_bodies_kg"]["shaft_line"].as_f64().unwrap();
    assert!((fe - line).abs() <= 1e-9 * line, "{fe} vs {line}");
    let rigid = v["mass_rigid_bodies_kg"].as_f64().unwrap();
    let total = v["mass_total_kg"].as_f64().unwrap();
    assert!((total - rigid - line).abs() <= 1e-9 * total);
    // the 13 rigid bodies of the reference train sum to 116 t
    assert!((rigid - 1.16e5).abs() < 1e-6, "{rigid}");
}

#[test]
fn run_reports_final_state_as_json_and_writes_csv_atomically() {
    let dir = tmp("run");
    let o = run(&[
        "run",
        "torsional_chain",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["scenario"], "torsional_chain");
    assert_eq!(v["timing"]["steps"], 2000);
    assert_eq!(v["final_state"]["time_s"], 0.2);
    let w10 = v["final_state"]["speeds_rad_s"]["disk10"][0]
        .as_f64()
        .unwrap();
    // the same run through the library
    use driveline::io::scenario::Scenario;
    use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
    let model = Scenario::builtin("torsional_chain")
        .unwrap()
        .unwrap()
        .compile()
        .unwrap();
    let mut st = driveline::model::State::initial(&model);
    let mut ga =
        GeneralizedAlpha::new(&model, &model.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut st).unwrap();
    ga.run(&mut st, 0.2, &mut ()).unwrap();
    let id = model.node_id("disk10").unwrap();
    assert_eq!(w10, st.node_velocity(&model, id)[3]);
    assert_eq!(v["outputs"]["disk10.speed_rad_s"].as_f64().unwrap(), w10);
    let twist = v["final_state"]["elements"]["spring1"]["outputs"]["twist_rad"]
        .as_f64()
        .unwrap();
    assert_eq!(v["outputs"]["spring1.twist_rad"].as_f64().unwrap(), twist);
    // CSV: header, one row per millisecond plus t = 0, complete; one SVG and one PNG chart
    // per channel; no temporary left
    let mut expected = vec!["torsional_chain_time_history.csv".to_string()];
    for ch in [
        "disk1_speed_rad_s",
        "disk10_speed_rad_s",
        "spring1_twist_rad",
    ] {
        expected.push(format!("{ch}.png"));
        expected.push(format!("{ch}.svg"));
    }
    expected.sort();
    assert_eq!(files_in(&dir), expected);
    let svg = std::fs::read_to_string(dir.join("disk10_speed_rad_s.svg")).unwrap();
    assert!(svg.contains("time (s)") && svg.contains("torsional_chain"));
    let csv = std::fs::read_to_string(dir.join("torsional_chain_time_history.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,disk1.speed_rad_s,disk10.speed_rad_s,spring1.twist_rad"
    );
    let rows: Vec<&str> = lines.collect();
    assert!((200..=203).contains(&rows.len()), "{} rows", rows.len());
    let last: Vec<f64> = rows
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(last[0], 0.2);
    assert_eq!(last[2], w10);
    // the human-readable form prints the same final speed
    let o = run(&["run", "torsional_chain"]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("disk10"), "{}", text(&o.stdout));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_scenarios_fail_cleanly_through_the_binary() {
    let cases = corpus::corpus();
    assert!(cases.len() >= 25);
    let out = tmp("bad");
    for (p, line, fragment) in &cases {
        for cmd in ["check", "run"] {
            let mut args = vec![cmd, p.to_str().unwrap()];
            if cmd == "run" {
                args.extend(["--out", out.to_str().unwrap()]);
            }
            let o = run(&args);
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{}: {cmd}: {err}", p.display());
            assert!(
                o.stdout.is_empty(),
                "{}: stdout {}",
                p.display(),
                text(&o.stdout)
            );
            assert!(
                !err.contains("panicked") && !err.contains("backtrace"),
                "{err}"
            );
            let lines: Vec<&str> = err.lines().collect();
            assert_eq!(
                lines.len(),
                1,
                "{}: one message expected: {err}",
                p.display()
            );
            let at = format!("error: {}:{line}:", p.display());
            assert!(
                lines[0].starts_with(&at) && lines[0].contains(fragment.as_str()),
                "{}: {err}",
                p.display()
            );
        }
    }
    assert!(
        files_in(&out).is_empty(),
        "files left: {:?}",
        files_in(&out)
    );
}

#[test]
fn an_interrupted_run_leaves_the_previous_complete_file() {
    let dir = tmp("interrupt");
    let o = run(&["run", "torsional_chain", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success());
    let csv = "torsional_chain_time_history.csv";
    let before_files = files_in(&dir);
    let before = std::fs::read(dir.join(csv)).unwrap();
    // a run long enough to be killed while integrating
    let mut child = bin()
        .args([
            "run",
            "torsional_chain",
            "--end-time",
            "2000",
            "--out",
            dir.to_str().unwrap(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(700));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the long run ended too early"
    );
    child.kill().unwrap();
    child.wait().unwrap();
    assert_eq!(files_in(&dir), before_files);
    assert_eq!(std::fs::read(dir.join(csv)).unwrap(), before);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn steady_and_check_write_their_documents_with_out() {
    let dir = tmp("steady_out");
    let d = dir.to_str().unwrap();
    let o = run(&["steady", "hard_mounted", "--json", "--out", d]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["files"].as_array().unwrap().len(), 3);
    // the file is the document printed (less the file list)
    let f: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("hard_mounted_steady_state.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(f["steady_state"], v["steady_state"]);
    let o = run(&["check", "hard_mounted", "--out", d]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(
        files_in(&dir),
        [
            "hard_mounted_check.json",
            "hard_mounted_loads.csv",
            "hard_mounted_meshes.csv",
            "hard_mounted_steady_state.json"
        ]
    );
}

#[test]
fn steady_tolerance_of_the_scenario_reaches_the_solver() {
    let iterations = |path: &str| {
        let o = run(&["steady", path, "--json"]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["convergence"]["iterations"].as_u64().unwrap()
    };
    let original = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/hard_mounted.urdf");
    let xml = std::fs::read_to_string(original).unwrap();
    let loose = xml.replacen("<analysis ", "<analysis steady_tolerance=\"1e-3\" ", 1);
    assert_ne!(loose, xml);
    let dir = tmp("steady_tol");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("loose.urdf");
    std::fs::write(&path, loose).unwrap();
    let (tight, loose) = (iterations(original), iterations(path.to_str().unwrap()));
    // Newton converges quadratically: stopping at 1e-3 instead of 1e-12 saves iterations
    assert!(loose < tight, "{loose} vs {tight} iterations");
}

#[cfg(unix)]
#[test]
fn a_closed_stdout_ends_the_program_quietly() {
    // `true` exits without reading while the steady state is computed (tens of ms), so
    // every line of the report meets a closed pipe: that must not turn into a panic and a
    // backtrace on stderr.
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "'{}' steady hard_mounted | true",
            env!("CARGO_BIN_EXE_driveline")
        ))
        .output()
        .unwrap();
    let err = text(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn compare_runs_end_to_end_with_every_documented_key() {
    let o = run(&["compare", "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        v["scenarios"],
        serde_json::json!(["hard_mounted", "resilient"])
    );
    for side in ["a", "b"] {
        let ss = &v[side]["steady_state"];
        // the keys issue 5 documents
        assert!(ss["speeds_rad_s"]["2RG"].is_f64());
        // the 26 gearbox bearings and the 11 supports of the shaft line (TB, B1..B10)
        assert_eq!(ss["bearings"].as_array().unwrap().len(), 26 + 11);
        for b in ss["bearings"].as_array().unwrap() {
            assert!(b["name"].is_string() && b["magnitude_n"].is_f64());
            assert_eq!(b["force_n"].as_array().unwrap().len(), 3);
        }
        assert_eq!(ss["meshes"].as_array().unwrap().len(), 8);
        for m in ss["meshes"].as_array().unwrap() {
            assert!(m["transmission_error_rad"].is_f64() && m["moment_nm"].is_f64());
        }
        let couplings = ss["couplings"].as_array().unwrap();
        assert_eq!(couplings.len(), 2);
        for c in couplings {
            for k in ["dx_m", "dy_m", "dz_m", "theta_y_rad", "theta_z_rad"] {
                assert!(c["misalignment"][k].is_f64(), "{k}");
            }
            assert_eq!(c["within_limits"], true);
        }
        assert_eq!(ss["case"]["displacement_m"].as_array().unwrap().len(), 3);
        assert_eq!(ss["case"]["rotation_rad"].as_array().unwrap().len(), 3);
        assert!(v[side]["transient"]["timing"]["steps"].as_u64().unwrap() > 0);
        // the propeller-law equilibrium fixes the speed (reference_gearbox tests it to 1e-8;
        // here 1e-6 allows for the quills' rotating damping, see that test)
        let w = ss["speeds_rad_s"]["2RG"].as_f64().unwrap();
        let w_eq = driveline::reference::gearbox::propeller_equilibrium_speed();
        assert!(((w - w_eq) / w_eq).abs() < 1e-6, "{w} vs {w_eq}");
    }
    assert!(v["timing"]["wall_s"].is_f64() && v["timing"]["steps"].as_u64().unwrap() > 0);
    // the resilient mounts raise GB1 but stay inside the paper's 85-115 % (the reduction-gear paper, s. 6)
    let gb1 = |side: &str| {
        v[side]["steady_state"]["bearings"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["name"] == "GB1")
            .unwrap()["magnitude_n"]
            .as_f64()
            .unwrap()
    };
    let ratio = gb1("b") / gb1("a");
    assert!((1.0..1.15).contains(&ratio), "GB1 ratio {ratio}");
    // a hard-mounted case does not move; the suspension is reported for the resilient one
    assert!(v["suspension"]["hard_mounted"].is_null());
    let sus = &v["suspension"]["resilient"];
    assert_eq!(sus["coupled"].as_array().unwrap().len(), 6);
    assert_eq!(sus["full"].as_array().unwrap().len(), 6);
    assert_eq!(sus["closed_form_hz"].as_array().unwrap().len(), 6);
}

#[test]
fn compare_text_shows_limits_and_the_suspension() {
    let o = run(&["compare", "--no-transient"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    for needle in [
        "direct steady state",
        "coupling-joint misalignment against the allowed range",
        "hard_mounted: within limits; resilient: within limits",
        "isolator loads in resilient",
        "suspended gearbox modes",
        "highest: closed form",
    ] {
        assert!(s.contains(needle), "missing '{needle}' in\n{s}");
    }
}

#[test]
fn modes_flags_the_unstable_whirl_lists_overdamped_poles_apart_and_writes_shapes() {
    let dir = tmp("modes_shapes");
    let o = run(&[
        "modes",
        "hard_mounted",
        "--below",
        "8",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    // the 5.97 Hz forward whirl is marked in the table and summarised
    let row = s.lines().find(|l| l.contains("5.9705")).unwrap();
    assert!(
        row.contains("UNSTABLE") && row.contains("lateral (forward)"),
        "{row}"
    );
    assert!(s.contains("stability: UNSTABLE, 1 growing mode(s)"), "{s}");
    assert!(s.contains("propeller_law (speed_torque)"), "{s}");
    // no zeta -1 on the rigid-body mode, overdamped poles on a line of their own
    let rigid = s.lines().find(|l| l.contains("rigid-body")).unwrap();
    assert!(!rigid.contains("-1.0000"), "{rigid}");
    assert!(s.contains("overdamped poles: "), "{s}");
    assert!(!s.lines().any(|l| l.contains("Overdamped")), "{s}");
    let files = files_in(&dir);
    assert!(files.contains(&"modes.csv".to_string()));
    assert!(files.contains(&"mode_1.csv".to_string()));
    assert!(
        files.iter().any(|f| f.ends_with("_shaft_line.png")),
        "{files:?}"
    );
    assert!(
        files.iter().any(|f| f.ends_with("_shaft_line.svg")),
        "{files:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);

    let o = run(&["modes", "hard_mounted", "--below", "8", "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["stability"]["stable"], false);
    let modes = v["modes"].as_array().unwrap();
    let u = modes.iter().find(|m| m["unstable"] == true).unwrap();
    assert_eq!(u["class"], "lateral");
    assert!(u["growth_rate_per_s"].as_f64().unwrap() > 0.0);
    let r = modes.iter().find(|m| m["class"] == "rigid-body").unwrap();
    assert!(r["damping_ratio"].is_null());
    // shapes: every body by name, the line at its FE nodes with stations in metres
    let line = &u["shape"]["lines"][0];
    assert_eq!(line["name"], "shaft_line");
    let st = line["station_m"].as_array().unwrap();
    assert!(st.len() > 400);
    assert!((st.last().unwrap().as_f64().unwrap() - 109.0).abs() < 1e-9);
    assert!(
        u["shape"]["bodies"]
            .as_array()
            .unwrap()
            .iter()
            .any(|b| b["name"] == "propeller")
    );
    assert!(v["overdamped_poles"].as_array().unwrap().len() > 0);
}
