//! Couplings in shaft alignment: the gear coupling's moment release and the cusp of
//! the couplings paper, Figs. 25-26 against the statically determinate halves of a symmetric line, the
//! lumped bending spring between release and flange, Mancuso's moments solved iteratively,
//! the flange equivalent and the fluid coupling's separation; offset optimisation with an
//! achievable target and with an active bound.

use driveline::analyses::alignment::{
    Bearing, Condition, Coupling, CouplingKind, OptimiseOptions, ReactionTargets, ShaftLine,
    optimise_offsets,
};
use driveline::elements::coupling::{FlangeEquivalent, MancusoParams, mancuso_moments};
use driveline::fe::Material;
use std::f64::consts::PI;

const D: f64 = 0.1;

fn weight_per_length() -> f64 {
    7850.0 * PI * D * D / 4.0 * 9.81
}

/// Symmetric line: overhang 0.5, spans 2.0, 3.0 (coupling at its middle), 2.0, overhang
/// 0.5; bearings at 0.5, 2.5, 5.5, 7.5 of an 8 m line.
fn symmetric(kind: Option<CouplingKind>) -> ShaftLine {
    let mut l = ShaftLine::new(0.0, Material::steel());
    l.timoshenko = false;
    l.sample_spacing = Some(0.05);
    l.segment(8.0, D, 0.0);
    for (i, x) in [0.5, 2.5, 5.5, 7.5].iter().enumerate() {
        l.bearings.push(Bearing::rigid(&format!("B{i}"), *x));
    }
    if let Some(k) = kind {
        l.couplings.push(Coupling {
            name: "gc".into(),
            x: 4.0,
            kind: k,
        });
    }
    l
}

#[test]
fn gear_coupling_moment_release_cusp() {
    let l = symmetric(Some(CouplingKind::Gear {
        bending_stiffness: 0.0,
        mancuso: None,
    }));
    let r = l.solve(Condition::Cold).unwrap();
    let cs = &r.vertical.couplings[0];
    // a pure release transmits no moment; by symmetry no shear either, so each half is
    // a beam on two supports with overhangs 0.5 and 1.5 m (statically determinate)
    assert!(cs.moment.abs() < 1e-9 * weight_per_length());
    let w = weight_per_length();
    // half: x from 0 to 4, supports at 0.5 and 2.5, load w over [0, 4]
    let rb = w * 4.0 * (2.0 - 0.5) / 2.0; // moments about the support at 0.5
    let ra = w * 4.0 - rb;
    let got = &r.vertical.reactions;
    eprintln!(
        "release: reactions {:?} vs halves {ra}, {rb}",
        got.iter().map(|b| b.reaction).collect::<Vec<_>>()
    );
    assert!(
        (got[0].reaction / ra - 1.0).abs() < 1e-10 && (got[1].reaction / rb - 1.0).abs() < 1e-10
    );
    // the cusp: slope jump = 2 x the half's end slope, from integrating M / EI (Simpson)
    let ei = 210e9 * PI * D.powi(4) / 64.0;
    let m = |x: f64| -> f64 {
        let mut v = -w * x * x / 2.0;
        if x > 0.5 {
            v += ra * (x - 0.5);
        }
        if x > 2.5 {
            v += rb * (x - 2.5);
        }
        v
    };
    // slope from w(0.5) = w(2.5) = 0: theta(x) = theta0 + int_0.5^x M/EI
    let n = 20_000;
    let integ = |a: f64, b: f64| -> f64 {
        let h = (b - a) / n as f64;
        let mut s = m(a) + m(b);
        for k in 1..n {
            s += m(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0 / ei
    };
    // w(2.5) - w(0.5) = 2 theta0 + int_0.5^2.5 (2.5 - s) M(s)/EI ds = 0
    let wint = {
        let h = 2.0 / n as f64;
        let f = |s: f64| (2.5 - s) * m(s) / ei;
        let mut acc = f(0.5) + f(2.5);
        for k in 1..n {
            acc += f(0.5 + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        acc * h / 3.0
    };
    let theta0 = -wint / 2.0;
    let theta_end = theta0 + integ(0.5, 4.0);
    let jump = cs.slope_jump;
    eprintln!(
        "cusp: slope jump {jump:.9e} rad vs 2 x half-beam end slope {:.9e}",
        -2.0 * theta_end
    );
    assert!((jump / (-2.0 * theta_end) - 1.0).abs() < 1e-8);
    // deflection continuous across the release
    let near: Vec<_> = r
        .vertical
        .line
        .iter()
        .filter(|p| (p.x - 4.0).abs() < 1e-12)
        .collect();
    assert!(
        near.len() >= 2 && (near[0].deflection - near[near.len() - 1].deflection).abs() < 1e-15
    );
}

#[test]
fn bending_spring_between_release_and_flange() {
    let solid = symmetric(None).solve(Condition::Cold).unwrap();
    let release = symmetric(Some(CouplingKind::Gear {
        bending_stiffness: 0.0,
        mancuso: None,
    }))
    .solve(Condition::Cold)
    .unwrap();
    let r = |k: f64| {
        symmetric(Some(CouplingKind::Gear {
            bending_stiffness: k,
            mancuso: None,
        }))
        .solve(Condition::Cold)
        .unwrap()
    };
    let stiff = r(1e13);
    let soft = r(1e-3);
    for i in 0..4 {
        let (a, b, c, d) = (
            solid.vertical.reactions[i].reaction,
            stiff.vertical.reactions[i].reaction,
            release.vertical.reactions[i].reaction,
            soft.vertical.reactions[i].reaction,
        );
        // K -> inf is the solid shaft, K -> 0 the pure release (errors ~ EI/(K L) and K L/EI)
        assert!(
            (b / a - 1.0).abs() < 1e-6 && (d / c - 1.0).abs() < 1e-6,
            "{i}: {a} {b} {c} {d}"
        );
    }
    // a moderate spring: the slope jump is M / K
    let k = 2e5;
    let mid = r(k);
    let cs = &mid.vertical.couplings[0];
    assert!((cs.slope_jump * k / cs.moment - 1.0).abs() < 1e-9, "{cs:?}");
}

#[test]
fn mancuso_moments_solved_iteratively() {
    let p = MancusoParams {
        mu: 0.1,
        pitch_radius: 0.08,
        contact_angle: 0.5,
        crown_radius: 0.3,
    };
    // a light torque: Mancuso's moments (M_z ~ mu T across the misalignment) stay below
    // what the line's stiffness balances, so the static equilibrium exists
    let (kb, torque) = (5e4, 150.0);
    let mut l = symmetric(Some(CouplingKind::Gear {
        bending_stiffness: kb,
        mancuso: Some((p, torque)),
    }));
    // a vertical and a horizontal misalignment from the bearing offsets
    l.bearings[2].cold_offset = [-1e-3, 5e-4];
    l.bearings[3].cold_offset = [-1.5e-3, 8e-4];
    let r = l.solve(Condition::Cold).unwrap();
    let (v, h) = (&r.vertical.couplings[0], &r.horizontal.couplings[0]);
    let psi = v.slope_jump.hypot(h.slope_jump);
    let (my, mz) = mancuso_moments(
        torque,
        psi,
        p.mu,
        p.pitch_radius,
        p.contact_angle,
        p.crown_radius,
    );
    // self-consistency of the converged iteration: the in-plane moment is K_b psi + M_y
    // along the misalignment (switched on by psi / sqrt(psi^2 + 1e-14), 1 - 1e-8 here),
    // the normal-plane one M_z across it
    let (nv, nh) = (v.slope_jump / psi, h.slope_jump / psi);
    let m_in = v.moment * nv + h.moment * nh;
    let m_out = -v.moment * nh + h.moment * nv;
    eprintln!(
        "Mancuso: {} iterations, psi = {psi:.6e} rad, in-plane {m_in:.4} vs {:.4}, normal {m_out:.4} vs {mz:.4}",
        r.iterations,
        kb * psi + my
    );
    assert!(r.iterations > 2);
    assert!((m_in / (kb * psi + my) - 1.0).abs() < 1e-8);
    assert!((m_out.abs() / mz - 1.0).abs() < 1e-8);
}

#[test]
fn flange_and_fluid_couplings() {
    // flange: the reactions carry the shaft's weight plus the lost flange weight
    let f = FlangeEquivalent::new(D, 0.2, 0.12, 1.3, 7850.0).unwrap();
    let l = symmetric(Some(CouplingKind::Flange(f)));
    let r = l.solve(Condition::Cold).unwrap();
    let sum: f64 = r.vertical.reactions.iter().map(|b| b.reaction).sum();
    let w = weight_per_length() * (8.0 - 0.12)
        + 7850.0 * PI * (1.3 * D).powi(2) / 4.0 * 0.12 * 9.81
        + 2.0 * f.end_mass * 9.81;
    assert!((sum / w - 1.0).abs() < 1e-10, "{sum} vs {w}");
    // no release: the moment is continuous through the flange's ends
    for xe in [3.94, 4.06] {
        let pts: Vec<_> = r
            .vertical
            .line
            .iter()
            .filter(|p| (p.x - xe).abs() < 1e-9)
            .collect();
        assert!(pts.len() >= 2);
        assert!(
            pts.windows(2)
                .all(|w| (w[0].moment - w[1].moment).abs() < 1e-9 * w[0].moment.abs().max(1.0))
        );
    }
    // fluid: no moment or shear across; each half carries its weights
    let fl = symmetric(Some(CouplingKind::Fluid {
        driving_weight: 300.0,
        driven_weight: 200.0,
    }));
    let r = fl.solve(Condition::Cold).unwrap();
    let wl = weight_per_length();
    let left: f64 = r.vertical.reactions[..2].iter().map(|b| b.reaction).sum();
    eprintln!(
        "fluid: {:?}, expect {} / {}",
        r.vertical
            .reactions
            .iter()
            .map(|b| b.reaction)
            .collect::<Vec<_>>(),
        wl * 4.0 + 300.0,
        wl * 4.0 + 200.0
    );
    assert!((left / (wl * 4.0 + 300.0) - 1.0).abs() < 1e-10);
    let right: f64 = r.vertical.reactions[2..].iter().map(|b| b.reaction).sum();
    assert!((right / (wl * 4.0 + 200.0) - 1.0).abs() < 1e-10);
}

#[test]
fn optimisation_achievable_target_and_active_bound() {
    // four bearings, the two middle ones movable: equal sharing is reachable exactly
    let l = symmetric(None);
    let o = optimise_offsets(
        &l,
        &OptimiseOptions {
            adjustable: vec![1, 2],
            targets: ReactionTargets::EqualSharing,
            min_reaction: 0.0,
            regularisation: 1e-12,
        },
    )
    .unwrap();
    let w = weight_per_length() * 8.0;
    eprintln!(
        "equal sharing: reactions {:?}, offsets {:?}",
        o.reactions, o.offsets
    );
    for r in &o.reactions {
        assert!((r / (w / 4.0) - 1.0).abs() < 1e-8);
    }
    // ask B1 to carry nothing and B2 its share (two offsets, two targets: reachable
    // without the bound) while every reaction must stay >= 20 % of the share: the bound
    // is active at the optimum and B1 sits on it
    let share = w / 4.0;
    let o = optimise_offsets(
        &l,
        &OptimiseOptions {
            adjustable: vec![1, 2],
            targets: ReactionTargets::Explicit(vec![None, Some(0.0), Some(share), None]),
            min_reaction: 0.2 * share,
            regularisation: 1e-12,
        },
    )
    .unwrap();
    eprintln!(
        "bounded: reactions {:?}, active {:?}",
        o.reactions, o.active
    );
    assert_eq!(o.active, vec![1]);
    assert!((o.reactions[1] / (0.2 * share) - 1.0).abs() < 1e-8);
    assert!(o.reactions.iter().all(|r| *r >= 0.2 * share * (1.0 - 1e-9)));
}
