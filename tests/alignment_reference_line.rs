//! The reference shaft line (`fe::reference`) in alignment: reactions under gravity against
//! the finite elements of `src/fe` (all positive), the influence coefficients against
//! central finite differences of the FE reactions, cold and hot states, and offset
//! optimisation towards equal sharing with positive reactions.

use driveline::analyses::alignment::{
    Condition, OptimiseOptions, ReactionTargets, optimise_offsets,
};
use driveline::fe;
use driveline::fe::DofMask;
use driveline::reference::shaft_line::alignment_line;

/// FE reactions (uz at TB, B1..B10) with prescribed vertical offsets (m).
fn fe_reactions(offsets: &[f64]) -> Vec<f64> {
    let sys = driveline::reference::shaft_line::supported_line()
        .assemble()
        .unwrap();
    let names: Vec<String> = std::iter::once("TB".to_string())
        .chain((1..=10).map(|i| format!("B{i}")))
        .collect();
    let dofs: Vec<usize> = names
        .iter()
        .map(|n| {
            let node = sys.node_index(&fe::NodeRef::from(n.as_str())).unwrap();
            sys.dof_index(node, 2).unwrap()
        })
        .collect();
    let prescribed: Vec<(usize, f64)> = dofs.iter().copied().zip(offsets.iter().copied()).collect();
    let sol = fe::solve_static(&sys, &sys.gravity_load(), &prescribed).unwrap();
    let _ = DofMask::ALL;
    dofs.iter().map(|&d| sol.reaction[d]).collect()
}

#[test]
fn reference_line_reactions_match_fe_and_are_positive() {
    let line = alignment_line();
    let r = line.solve(Condition::Cold).unwrap();
    let got: Vec<f64> = r.vertical.reactions.iter().map(|b| b.reaction).collect();
    let want = fe_reactions(&[0.0; 11]);
    let total: f64 = want.iter().sum();
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        let e = (g - w).abs() / total;
        eprintln!(
            "{}: TMM {g:.3} N, FE {w:.3} N, |diff| / total {e:.1e}",
            r.vertical.reactions[i].name
        );
        // the exact-static Timoshenko element with the consistent gravity load gives
        // exact nodal solutions: agreement to round-off of the 2622-DOF solve
        assert!(e < 1e-9);
        assert!(*g > 0.0, "every bearing carries load under gravity");
    }
    // the horizontal plane carries nothing when straight
    assert!(
        r.horizontal
            .reactions
            .iter()
            .all(|b| b.reaction.abs() < 1e-6)
    );
    // the lines: zero moment and shear at the free flange end, deflection zero at bearings
    let first = r.vertical.line.first().unwrap();
    assert!(first.moment.abs() < 1e-6 && first.shear.abs() < 1e-6);
    assert!(r.vertical.line.len() > 20);
}

#[test]
fn influence_coefficients_match_finite_differences_of_fe_reactions() {
    let line = alignment_line();
    let a = line.influence().unwrap();
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    for j in 0..11 {
        let mut p = vec![0.0; 11];
        p[j] = h;
        let rp = fe_reactions(&p);
        p[j] = -h;
        let rm = fe_reactions(&p);
        let col_scale = (0..11).map(|i| a[i][j].abs()).fold(0.0, f64::max);
        for i in 0..11 {
            let fd = (rp[i] - rm[i]) / (2.0 * h);
            worst = worst.max((fd - a[i][j]).abs() / col_scale);
        }
    }
    eprintln!(
        "influence coefficients vs FE finite differences: worst {worst:.2e} of the column's largest"
    );
    // linear problem: the central difference is exact up to the FE solve's round-off
    assert!(worst < 1e-7);
    // reactions are in equilibrium for any offset: every column sums to zero
    for j in 0..11 {
        let s: f64 = (0..11).map(|i| a[i][j]).sum();
        assert!(s.abs() < 1e-6 * a[j][j].abs());
    }
}

#[test]
fn hot_state_is_cold_plus_influence_times_rise() {
    let mut line = alignment_line();
    let rise = [0.0, 1e-4, 2e-4, 0.0, -1e-4, 0.0, 0.0, 5e-5, 0.0, 0.0, 0.0];
    for (b, r) in line.bearings.iter_mut().zip(rise) {
        b.thermal_rise[0] = r;
        b.cold_offset[1] = 0.3 * r; // a horizontal offset too
    }
    let cold = line.solve(Condition::Cold).unwrap();
    let hot = line.solve(Condition::Hot).unwrap();
    let a = &cold.influence;
    for i in 0..11 {
        let pred =
            cold.vertical.reactions[i].reaction + (0..11).map(|j| a[i][j] * rise[j]).sum::<f64>();
        let got = hot.vertical.reactions[i].reaction;
        assert!(
            (got - pred).abs() < 1e-7 * got.abs().max(1e4),
            "{i}: {got} vs {pred}"
        );
        let hp: f64 = (0..11).map(|j| a[i][j] * 0.3 * rise[j]).sum();
        assert!((hot.horizontal.reactions[i].reaction - hp).abs() < 1e-6 * hp.abs().max(1e3));
    }
}

#[test]
fn offsets_optimised_towards_equal_sharing_with_positive_reactions() {
    // the line bearings B1..B9 share equally (targets where required); TB and the
    // propeller's aft bearing B10 carry what equilibrium leaves them; B1..B9 move
    let line = alignment_line();
    let base = line.solve(Condition::Cold).unwrap();
    let r0: Vec<f64> = base.vertical.reactions.iter().map(|r| r.reaction).collect();
    let share = r0[1..10].iter().sum::<f64>() / 9.0;
    let mut targets = vec![None; 11];
    for t in targets.iter_mut().take(10).skip(1) {
        *t = Some(share);
    }
    let opts = OptimiseOptions {
        adjustable: (1..=9).collect(),
        targets: ReactionTargets::Explicit(targets),
        min_reaction: 1e4,
        regularisation: 1e-14,
    };
    let o = optimise_offsets(&line, &opts).unwrap();
    let spread = |r: &[f64]| {
        r[1..10]
            .iter()
            .map(|v| (v - share).abs())
            .fold(0.0, f64::max)
    };
    eprintln!(
        "B1..B9 sharing: largest deviation {:.1} N -> {:.3e} N; offsets (mm) {:?}; TB {:.0} N, B10 {:.0} N",
        spread(&r0),
        spread(&o.reactions),
        o.offsets.iter().map(|v| v * 1e3).collect::<Vec<_>>(),
        o.reactions[0],
        o.reactions[10]
    );
    // nine offsets for nine targets: met to the solver's round-off, all reactions positive
    assert!(spread(&o.reactions) < 1e-6 * share);
    assert!(o.reactions.iter().all(|r| *r >= 1e4));
    let total: f64 = r0.iter().sum();
    assert!(
        (o.reactions.iter().sum::<f64>() / total - 1.0).abs() < 1e-9,
        "equilibrium"
    );
}
