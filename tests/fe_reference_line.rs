//! The reference shaft line of reference-gearbox.md ("Shaft line"): mesh, gravity
//! reactions, Craig-Bampton with the paper's 90 modes and with the default cut-off.

use driveline::fe;
use driveline::fe::{EigenOptions, ReductionWarning, WhirlDirection};
use driveline::reference::shaft_line;
use std::f64::consts::PI;

#[test]
fn mesh_matches_the_description() {
    let model = shaft_line::shaft_line();
    assert_eq!(model.nodes.len(), 437);
    assert_eq!(model.elements.len(), 436);
    for e in &model.elements {
        let dx = model.nodes[e.node2].position[0] - model.nodes[e.node1].position[0];
        assert!((dx + 0.25).abs() < 1e-12, "element length {dx}");
    }
    let sys = model.assemble().unwrap();
    assert_eq!(sys.n_dofs(), 2622);
    let x = |name: &str| {
        sys.nodes()[sys.node_index(&name.into()).unwrap()]
            .position
            .unwrap()[0]
    };
    assert_eq!(x("flange"), -1.0);
    assert_eq!(x("propeller"), -110.0);
    assert_eq!(x("TB"), -3.0);
    for (i, &bx) in shaft_line::BEARING_X.iter().enumerate() {
        assert!((x(&format!("B{}", i + 1)) - bx).abs() < 1e-12);
    }
    // mass: rho pi/4 (0.6^2 - 0.25^2) 109 m + 30 000 kg propeller
    let exact = 7850.0 * PI / 4.0 * (0.36 - 0.0625) * 109.0 + 30_000.0;
    assert!((model.total_mass() / exact - 1.0).abs() < 1e-12);
}

#[test]
fn gravity_reactions_are_positive_and_sum_to_the_weight() {
    let sys = shaft_line::supported_line().assemble().unwrap();
    let sol = fe::solve_static(&sys, &sys.gravity_load(), &[]).unwrap();
    let weight = 9.81 * (7850.0 * PI / 4.0 * (0.36 - 0.0625) * 109.0 + 30_000.0);
    let mut sum = 0.0;
    println!("bearing reactions under gravity, straight alignment (N):");
    for name in shaft_line::BEARINGS {
        let n = sys.node_index(&name.into()).unwrap();
        let r = sol.reaction[6 * n + 2];
        println!("  {name:>4}: {r:12.1}");
        assert!(r > 0.0, "{name} pulls the shaft down: {r}");
        assert!(
            sol.reaction[6 * n + 1].abs() < 1e-9 * weight,
            "no lateral load in y"
        );
        sum += r;
    }
    // every vertical reaction is at a bearing (the flange only holds the torsion)
    let rel = (sum / weight - 1.0).abs();
    println!("  sum {sum:.3} N, weight {weight:.3} N, relative difference {rel:.1e}");
    assert!(rel < 1e-9);
    // section forces at every node; the shear jump across B10 is its reaction
    let forces = fe::section_forces(&sys, &sol.displacement, None, true).unwrap();
    assert_eq!(forces.len(), 2 * 436);
    let b10 = sys.node_index(&"B10".into()).unwrap();
    let at: Vec<_> = forces.iter().filter(|r| r.node == b10).collect();
    let jump = (at[0].forces.vz - at[1].forces.vz).abs();
    assert!((jump / sol.reaction[6 * b10 + 2] - 1.0).abs() < 1e-8);
    let worst = forces
        .iter()
        .max_by(|a, b| a.stresses.von_mises.total_cmp(&b.stresses.von_mises))
        .unwrap();
    let xw = sys.nodes()[worst.node].position.unwrap()[0];
    println!(
        "  largest gravity stress: von Mises {:.2} MPa (bending {:.2} MPa) at x = {xw} m",
        worst.stresses.von_mises / 1e6,
        worst.stresses.bending / 1e6
    );
}

/// Supported-line frequencies: full FE (sparse Lanczos) vs the paper's 12-mode basis and
/// the default cut-off basis, both reduced with the same supports applied to interface DOFs.
#[test]
fn craig_bampton_paper_count_vs_default_cutoff() {
    let free = shaft_line::shaft_line().assemble().unwrap();
    let sup = shaft_line::supported_line().assemble().unwrap();
    let full = fe::modes(&sup, 60, &EigenOptions::default())
        .unwrap()
        .frequencies_hz();
    let ifs = shaft_line::interface_nodes();

    let paper = fe::reduce(&free, &ifs, &shaft_line::paper_options()).unwrap();
    assert_eq!(
        paper.n(),
        90,
        "13 x 6 constraint modes + 12 fixed-interface modes"
    );
    assert_eq!(paper.n_boundary(), 78);
    // the 12-mode cut splits the 10.5 m span cluster (6 equal modes, 4 kept): reported
    assert!(
        paper.warnings().iter().any(|w| matches!(
            w,
            ReductionWarning::ClusterSplit {
                kept: 12,
                count_to_close: 14,
                ..
            }
        )),
        "{:?}",
        paper.warnings()
    );

    let default = fe::reduce(&free, &ifs, &shaft_line::default_options()).unwrap();
    assert!(
        !default
            .warnings()
            .iter()
            .any(|w| matches!(w, ReductionWarning::ClusterSplit { .. }))
    );
    let f = default.fixed_interface_frequencies_hz();
    let next = default.first_dropped_frequency_hz().unwrap();
    assert!(
        next - f[f.len() - 1] > 1e-3 * f[f.len() - 1],
        "cut inside a cluster"
    );
    assert!(
        f[f.len() - 1] < shaft_line::DEFAULT_CUTOFF_HZ && next >= shaft_line::DEFAULT_CUTOFF_HZ
    );

    let freqs = |r: &fe::ReducedModel| -> Vec<f64> {
        let fixed = shaft_line::support_coordinates(r).unwrap();
        r.modes(&fixed, 60)
            .unwrap()
            .0
            .iter()
            .map(|&l| fe::lambda_to_hz(l))
            .collect()
    };
    let (fp, fd) = (freqs(&paper), freqs(&default));
    println!(
        "supported line: full FE vs Craig-Bampton, paper 90 coords vs default cut-off {} Hz ({} coords)",
        shaft_line::DEFAULT_CUTOFF_HZ,
        default.n()
    );
    let (mut worst_p, mut worst_d) = (0.0f64, 0.0f64);
    for i in 0..30 {
        let (ep, ed) = (fp[i] / full[i] - 1.0, fd[i] / full[i] - 1.0);
        println!(
            "  {i:2} {:9.4} Hz  paper {:+.2e}  default {:+.2e}",
            full[i], ep, ed
        );
        if full[i] < 50.0 {
            worst_d = worst_d.max(ed);
        }
        if full[i] < 25.0 {
            worst_p = worst_p.max(ep);
        }
    }
    println!(
        "  worst below 25 Hz, paper: {worst_p:.2e}; worst below 50 Hz, default: {worst_d:.2e}"
    );
    // default: every mode below 50 Hz (a fifth of the cut-off) within 0.1 %
    assert!(worst_d < 1e-3, "{worst_d:e}");
    // the paper's 12 modes are several % high in the first lateral band
    assert!(worst_p > 0.02, "{worst_p:e}");
}

#[test]
fn reduced_line_static_gravity_is_exact_and_whirl_splits() {
    let free = shaft_line::shaft_line().assemble().unwrap();
    let sup = shaft_line::supported_line().assemble().unwrap();
    let exact = fe::solve_static(&sup, &sup.gravity_load(), &[])
        .unwrap()
        .displacement;
    let r = fe::reduce(
        &free,
        &shaft_line::interface_nodes(),
        &shaft_line::default_options(),
    )
    .unwrap();
    let fixed = shaft_line::support_coordinates(&r).unwrap();
    let q = r.solve_static(r.gravity_load(), &fixed).unwrap();
    let u = r.recover(&q).unwrap();
    let umax = exact.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let err = exact
        .iter()
        .zip(&u)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()))
        / umax;
    println!("reduced line, gravity: max |u| {umax:.4e} m, relative error {err:.1e}");
    assert!(err < 1e-10);
    // the paper's 90 coordinates (no correction vectors): static condensation makes the
    // boundary response, hence every bearing reaction, exact; only the sag between the
    // bearings is approximated by the 12 modes
    let full = fe::solve_static(&sup, &sup.gravity_load(), &[]).unwrap();
    let p = fe::reduce(
        &free,
        &shaft_line::interface_nodes(),
        &shaft_line::paper_options(),
    )
    .unwrap();
    let pf = shaft_line::support_coordinates(&p).unwrap();
    let qp = p.solve_static(p.gravity_load(), &pf).unwrap();
    let mut worst_r = 0.0f64;
    for name in shaft_line::BEARINGS {
        let c = p.interface_coordinates(name).unwrap()[2];
        let kq: f64 = (0..p.n()).map(|j| p.stiffness()[(c, j)] * qp[j]).sum();
        let n = sup.node_index(&name.into()).unwrap();
        worst_r = worst_r.max(((kq - p.gravity_load()[c]) / full.reaction[6 * n + 2] - 1.0).abs());
    }
    let up = p.recover(&qp).unwrap();
    let sag = exact
        .iter()
        .zip(&up)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()))
        / umax;
    println!(
        "paper basis: bearing reactions relative error {worst_r:.1e}, interior sag error {sag:.2e}"
    );
    assert!(worst_r < 1e-9, "{worst_r:e}");
    assert!(
        sag > 1e-3,
        "the 12 modes do not carry the exact sag: {sag:e}"
    );
    // at 140 rpm the propeller's gyroscopic moments split each lateral pair: the forward
    // member lies above the backward one
    let omega = 140.0 * 2.0 * PI / 60.0;
    let w = r.whirl(omega, &fixed).unwrap();
    let fwd: Vec<f64> = w
        .iter()
        .filter(|m| m.direction == WhirlDirection::Forward)
        .map(|m| m.frequency_hz)
        .collect();
    let bwd: Vec<f64> = w
        .iter()
        .filter(|m| m.direction == WhirlDirection::Backward)
        .map(|m| m.frequency_hz)
        .collect();
    assert!(
        fwd[0] > bwd[0],
        "first pair: forward {} backward {}",
        fwd[0],
        bwd[0]
    );
    println!(
        "first lateral pair at 140 rpm: backward {:.5} Hz, forward {:.5} Hz",
        bwd[0], fwd[0]
    );
}
