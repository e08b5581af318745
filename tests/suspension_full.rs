//! The suspended gearbox in the full model and the suspension synthesis (the reduction-gear paper, section
//! 6): full-model suspension modes against the coupled 6x6 and the closed form, the
//! mount layout read back from a scenario, and a short synthesis whose optimum is re-run
//! from the written scenario file.

use driveline::analyses::report::SteadyStateReport;
use driveline::analyses::suspension::SuspensionDesign;
use driveline::analyses::suspension_full::{
    SuspensionFullError, SuspensionStudy, read_layout, suspension_comparison, with_design,
};
use driveline::analyses::synthesis::{Objective, SynthesisOptions};
use driveline::io::scenario::Scenario;
use driveline::model::State;
use driveline::reference::ReferenceGearbox;
use driveline::reference::gearbox::{paper_synthesis_options, synthesize_reference};
use driveline::solvers::steady::SteadyOptions;

#[test]
fn layout_reads_back_the_reference_design() {
    let spec = ReferenceGearbox::resilient().spec();
    let l = read_layout(&spec, "case").unwrap();
    assert_eq!(l.design, SuspensionDesign::table3_iteration0());
    assert_eq!(l.names[0], "iso_A1");
    assert_eq!(l.names[7], "iso_B2");
    let d5 = SuspensionDesign::table3_iteration5();
    let moved = with_design(&spec, &l, &d5).unwrap();
    let back = read_layout(&moved, "case").unwrap();
    for (a, b) in back.design.to_array().iter().zip(d5.to_array()) {
        assert!((a - b).abs() <= 1e-12 * b.abs());
    }
    // a mount off the layout is named
    let mut bad = spec.clone();
    bad.mounts[2].position[2] += 0.1;
    match read_layout(&bad, "case") {
        Err(SuspensionFullError::Layout { mount, .. }) => assert_eq!(mount, "iso_A3"),
        other => panic!("expected a layout error, got {other:?}"),
    }
    assert!(matches!(
        read_layout(&spec, "no_such_body"),
        Err(SuspensionFullError::NoBody(_))
    ));
}

#[test]
fn full_model_suspension_modes_against_the_6x6() {
    let spec = ReferenceGearbox::resilient().spec();
    let c = suspension_comparison(&spec, &SuspensionStudy::default()).unwrap();
    print!("{}", c.table());
    for m in &c.full {
        println!(
            "full {:>8.3} Hz {:<2} vs 6x6 {:>8.3} Hz ({:+.1} %), MAC {:.3}, rigid share {:.3}, isolators {:.3}",
            m.frequency_hz,
            m.direction,
            c.coupled[m.coupled_index].frequency_hz,
            100.0 * (m.frequency_hz / c.coupled[m.coupled_index].frequency_hz - 1.0),
            m.mac,
            m.rigid_share,
            m.isolator_energy
        );
    }
    // the assembly: case 35 t + the rotors (reference-gearbox.md) = 86 t, the paper's mass
    assert!((c.assembly.mass - 86_000.0).abs() < 1.0);
    // closed form vs 6x6 where the layout nearly decouples: roll (RX) has only the
    // y-rx and rx-rz couplings through K_r (10x softer than K_a): within 1 %
    let rx6 = c.coupled.iter().find(|m| m.direction == "RX").unwrap();
    assert!((c.closed_form_hz[3] / rx6.frequency_hz - 1.0).abs() < 0.01);
    // six distinct pairs, each with the case moving mostly as its 6x6 mode
    assert_eq!(c.full.len(), 6);
    let mut seen = [false; 6];
    for m in &c.full {
        assert!(!seen[m.coupled_index]);
        seen[m.coupled_index] = true;
        assert!(m.mac >= 0.5, "{m:?}");
    }
    let by = |d: &str| c.full.iter().find(|m| m.direction == d).unwrap();
    let f6 = |d: &str| c.coupled[by(d).coupled_index].frequency_hz;
    // Vertical (Z) and roll (RX): the line bearings sit on the shaft axis and the coupling
    // joints are soft (1554 N/m laterally), so the rest of the train adds little to these;
    // within 10 % of the 6x6 (the rotors' polar inertia is locked to the case in the 6x6,
    // free to lag in the full model, which lowers RX by a few percent). These modes keep
    // most of their strain energy in the isolators.
    for d in ["Z", "RX"] {
        assert!((by(d).frequency_hz / f6(d) - 1.0).abs() < 0.10, "{d}");
        assert!(by(d).isolator_energy > 0.5, "{d}");
    }
    // Lateral (Y) and fore-aft (X): the shaft line (thrust bearing TB on the case, the
    // propeller's mass behind the line's axial stiffness) adds stiffness: higher than the
    // 6x6 but still isolator modes
    for d in ["Y", "X"] {
        assert!(by(d).frequency_hz > f6(d), "{d}");
        assert!(by(d).isolator_energy > 0.5, "{d}");
    }
    // Tilts (RY, RZ) carry the bull gear and so bend the shaft line on its bearings: the
    // full model puts them above the 6x6 — what the rigid-body models miss
    for d in ["RY", "RZ"] {
        assert!(by(d).frequency_hz > f6(d), "{d}");
    }
}

#[test]
fn synthesis_optimum_satisfies_the_constraints_rerun_from_its_file() {
    let opts = SynthesisOptions {
        objective: Objective::Coupled,
        // few evaluations: the first COBYLA steps already lower the objective a lot
        max_evaluations: 40,
        ..paper_synthesis_options()
    };
    let r = synthesize_reference(&opts).unwrap();
    print!("{}", r.table());
    let start = &r.history[0].evaluation;
    assert_eq!(start.design, SuspensionDesign::table3_iteration0());
    assert!(start.feasible);
    assert!(r.optimum.feasible);
    assert!(
        r.optimum.objective_hz < 0.9 * start.objective_hz,
        "{} vs {}",
        r.optimum.objective_hz,
        start.objective_hz
    );
    r.optimum.design.check_bounds().unwrap();
    // write the optimal scenario, read it back, steady-solve it, and check every
    // constraint from the report against the scenario's limits and the hard-mounted
    // reference, independently of the synthesis' own evaluation
    let dir = std::env::temp_dir().join(format!("driveline_synth_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("resilient_optimal.urdf");
    r.optimal_spec.save(&path).unwrap();
    let sc = Scenario::from_file(&path).unwrap();
    assert_eq!(
        read_layout(&sc.spec, "case").unwrap().design,
        r.optimum.design
    );
    let report = |sc: &Scenario| {
        let m = sc.compile().unwrap();
        let mut s = State::initial(&m);
        SteadyOptions::default()
            .solve(&m, &m.params(), &mut s)
            .unwrap();
        SteadyStateReport::measure(&m, &m.params(), &s, Some(&sc.spec))
    };
    let opt = report(&sc);
    let hard = report(&Scenario::builtin("hard_mounted").unwrap().unwrap());
    for c in &opt.couplings {
        assert_eq!(c.within_limits, Some(true), "{}", c.name);
    }
    let ratio = |b: &str, vertical: bool| {
        let g = |r: &SteadyStateReport| {
            let x = r.bearing(b).unwrap();
            if vertical {
                x.force_n[2]
            } else {
                x.magnitude_n
            }
        };
        g(&opt) / g(&hard)
    };
    for (b, v) in [("TB", true), ("GB1", false), ("GB2", false)] {
        let q = ratio(b, v);
        println!("{b}: {q:.4} of the hard-mounted load");
        assert!((0.85 - 1e-9..=1.15 + 1e-9).contains(&q), "{b}: {q}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn hard_mounted_counterpart_loads_match_the_reference_scenario() {
    // the synthesis' load reference for a user scenario (case fixed at its link frame)
    // against the embedded hard-mounted reference built independently by ReferenceGearbox
    let derived =
        driveline::analyses::synthesis::hard_mounted(&ReferenceGearbox::resilient().spec(), "case")
            .unwrap();
    let loads = |spec: &driveline::spec::ModelSpec| {
        let m = driveline::analyses::chock::builder(&spec)
            .unwrap()
            .compile()
            .unwrap();
        let mut s = State::initial(&m);
        SteadyOptions::default()
            .solve(&m, &m.params(), &mut s)
            .unwrap();
        let r = SteadyStateReport::measure(&m, &m.params(), &s, Some(spec));
        [
            r.bearing("TB").unwrap().force_n[2],
            r.bearing("GB1").unwrap().magnitude_n,
            r.bearing("GB2").unwrap().magnitude_n,
        ]
    };
    let (a, b) = (loads(&derived), loads(&ReferenceGearbox::hard().spec()));
    for (x, y) in a.iter().zip(b) {
        println!("derived {x:.6} N, reference {y:.6} N");
        // same model up to the joint's name: equal to the steady solver's tolerance
        assert!((x - y).abs() <= 1e-6 * y.abs());
    }
}
