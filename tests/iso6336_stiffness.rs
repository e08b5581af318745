//! ISO 6336-1 method B mesh stiffness.
//!
//! No published worked example of c' and c_gamma is available offline, so the helical
//! example below is an independent hand computation written in this file in another way
//! (degrees and millimetres, the contact ratio from the tip pressure angles, the working
//! pressure angle from tooth-thickness closure at the working pitch circles instead of the
//! involute-function formula).

use driveline::elements::iso6336::{
    GearBlank, GearPair, IsoGearError, Q_PRIME_COEFFICIENTS, gear_blank_factor, q_prime,
};
use std::f64::consts::PI;

/// ISO 6336-1:2006 Table 8, typed again from the standard for this test.
const ISO_TABLE_8: [f64; 9] = [
    0.04723,  // C1
    0.15551,  // C2
    0.25791,  // C3
    -0.00635, // C4
    -0.11654, // C5
    -0.00193, // C6
    -0.24188, // C7
    0.00529,  // C8
    0.00182,  // C9
];

#[test]
fn q_prime_coefficients_are_the_standards_table() {
    assert_eq!(Q_PRIME_COEFFICIENTS, ISO_TABLE_8);
    // evaluate the published polynomial independently on a grid
    let c = ISO_TABLE_8;
    let mut worst: f64 = 0.0;
    for zn1 in [12.0, 17.3, 25.0, 60.0, 400.0] {
        for zn2 in [20.0, 55.5, 120.0, 1e6] {
            for (x1, x2) in [(0.0, 0.0), (0.5, -0.2), (1.0, 0.6), (0.2, -0.6)] {
                let mine = c[0]
                    + c[1] / zn1
                    + c[2] / zn2
                    + x1 * (c[3] + c[4] / zn1 + c[7] * x1)
                    + x2 * (c[5] + c[6] / zn2 + c[8] * x2);
                worst = worst.max((q_prime(zn1, zn2, x1, x2) - mine).abs() / mine);
            }
        }
    }
    println!("q' vs independent evaluation of Table 8: worst relative difference {worst:e}");
    // round-off of a 9-term sum: 1e-14
    assert!(worst < 1e-14);
    // the rack limit z -> infinity, x = 0: c'_th = 1/C1 = 21.17 N/(mm um)
    assert!((1.0 / q_prime(1e12, 1e12, 0.0, 0.0) - 21.173).abs() < 1e-3);
}

fn inv(a: f64) -> f64 {
    a.tan() - a
}

#[test]
fn helical_pair_matches_independent_hand_computation() {
    // m_n = 5 mm, z = 23 / 71, x = +0.30 / +0.10, alpha_n = 20 deg, beta = 15 deg, b = 60 mm
    let pair = GearPair {
        profile_shift: [0.30, 0.10],
        helix_angle: 15f64.to_radians(),
        ..GearPair::spur(5e-3, 23, 71, 0.060)
    };
    let s = pair.mesh_stiffness().unwrap();

    // --- hand computation, mm and degrees ---
    let (mn, z1, z2, x1, x2, b) = (5.0, 23.0, 71.0, 0.30, 0.10, 60.0);
    let (an_deg, beta_deg) = (20.0f64, 15.0f64);
    let (an, beta) = (an_deg * PI / 180.0, beta_deg * PI / 180.0);
    let at = (an.tan() / beta.cos()).atan();
    let mt = mn / beta.cos();
    let (rb1, rb2) = (0.5 * z1 * mt * at.cos(), 0.5 * z2 * mt * at.cos());
    // working pressure angle: tooth thicknesses at the working pitch circles close the pitch
    let st = |x: f64| mt * (PI / 2.0 + 2.0 * x * an.tan());
    let thickness =
        |r: f64, z: f64, x: f64, ar: f64| 2.0 * r * (st(x) / (z * mt) + inv(at) - inv(ar));
    let closure = |aw: f64| {
        let (r1, r2) = (rb1 / aw.cos(), rb2 / aw.cos());
        thickness(r1, z1, x1, aw) + thickness(r2, z2, x2, aw) - 2.0 * PI * r1 / z1
    };
    let (mut lo, mut hi) = (at, at + 0.3);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        // closure decreases with alpha_w (thinner teeth higher up)
        if closure(m) > 0.0 { lo = m } else { hi = m }
    }
    let awt = 0.5 * (lo + hi);
    let aw = (rb1 + rb2) / awt.cos();
    // contact ratio from the tip pressure angles
    let (ra1, ra2) = (
        0.5 * z1 * mt + mn * (1.0 + x1),
        0.5 * z2 * mt + mn * (1.0 + x2),
    );
    let (aa1, aa2) = ((rb1 / ra1).acos(), (rb2 / ra2).acos());
    let eps_a = (z1 * (aa1.tan() - awt.tan()) + z2 * (aa2.tan() - awt.tan())) / (2.0 * PI);
    // virtual teeth and ISO method B
    let bb = (beta.tan() * at.cos()).atan();
    let (zn1, zn2) = (
        z1 / (bb.cos().powi(2) * beta.cos()),
        z2 / (bb.cos().powi(2) * beta.cos()),
    );
    let c = ISO_TABLE_8;
    let q = c[0]
        + c[1] / zn1
        + c[2] / zn2
        + c[3] * x1
        + c[4] * x1 / zn1
        + c[5] * x2
        + c[6] * x2 / zn2
        + c[7] * x1 * x1
        + c[8] * x2 * x2;
    let c_b = 1.0 + 0.5 * (1.2 - 1.25); // h_fP = 1.25 m_n, alpha_n = 20 deg
    let c1 = 0.8 * c_b * beta.cos() / q; // C_M = 0.8, C_R = 1, steel
    let cga = c1 * (0.75 * eps_a + 0.25);
    // SI conversions: N/(mm um) * 1e9 = N/m^2; times b in m; times r_b1^2 in m^2
    let k_si = cga * 1e9 * (b * 1e-3);
    let kt_si = k_si * (rb1 * 1e-3).powi(2);

    println!(
        "helical example: alpha_wt {:.6} deg (hand {:.6}), a_w {:.6} mm (hand {aw:.6}), eps_a {:.6} (hand {eps_a:.6}), z_n {:.4}/{:.4}, q' {:.6} mm um/N, c' {:.4}, c_ga {:.4}, c_gb {:.4} N/(mm um), k {:.5e} N/m, K {:.5e} N m/rad",
        s.working_pressure_angle.to_degrees(),
        awt.to_degrees(),
        s.centre_distance * 1e3,
        s.contact_ratio,
        s.virtual_teeth[0],
        s.virtual_teeth[1],
        s.q_prime_iso,
        s.single_stiffness_iso,
        s.mesh_stiffness_alpha_iso,
        s.mesh_stiffness_beta_iso,
        s.line_of_action_stiffness,
        s.torsional_stiffness_pinion
    );
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    let worst = [
        rel(s.working_pressure_angle, awt),
        rel(s.centre_distance * 1e3, aw),
        rel(s.contact_ratio, eps_a),
        rel(s.q_prime_iso, q),
        rel(s.single_stiffness_iso, c1),
        rel(s.mesh_stiffness_alpha_iso, cga),
        rel(s.mesh_stiffness_beta_iso, 0.85 * cga),
        rel(s.line_of_action_stiffness, k_si),
        rel(s.torsional_stiffness_pinion, kt_si),
        rel(s.mesh_stiffness_alpha, cga * 1e9),
    ]
    .into_iter()
    .fold(0.0, f64::max);
    println!("helical example: worst relative difference to the hand computation {worst:e}");
    // 1e-12: the bisection converges to round-off; any formula or unit slip is >= 1e-3
    assert!(worst < 1e-12);
    assert!((s.overlap_ratio - b * beta.sin() / (PI * mn)).abs() < 1e-12);
}

#[test]
fn typical_single_stiffness_of_standard_solid_spur_gears_is_about_14() {
    // ISO 6336-1 gives c' ~ 14 N/(mm um) as the typical value for solid steel spur gears
    // (method C). Grid: z1 = 20..60, u = 1.5..5, x = 0, ISO 53 rack, solid blanks.
    let mut all = Vec::new();
    for z1 in [20u32, 25, 30, 40, 50, 60] {
        for u in [1.5, 2.0, 3.0, 5.0] {
            let z2 = (z1 as f64 * u).round() as u32;
            let s = GearPair::spur(4e-3, z1, z2, 0.04).mesh_stiffness().unwrap();
            all.push(s.single_stiffness_iso);
        }
    }
    let mean = all.iter().sum::<f64>() / all.len() as f64;
    let (lo, hi) = all
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    println!("standard spur c' over the grid: {lo:.2} .. {hi:.2}, mean {mean:.2} N/(mm um)");
    // the typical value is a rounded average over typical designs: mean within 10 %, every
    // grid point within 15 %
    assert!((mean / 14.0 - 1.0).abs() < 0.10);
    assert!(lo > 14.0 * 0.85 && hi < 14.0 * 1.15);
}

#[test]
fn factors_and_load_correction() {
    // webbed blank: b_s/b = 0.5, s_R = 3 m_n: C_R = 1 + ln 0.5 / (5 e^0.6)
    let cr = gear_blank_factor(
        GearBlank::Webbed {
            web_thickness: 0.02,
            rim_thickness: 0.012,
        },
        0.04,
        0.004,
    );
    assert!((cr - (1.0 + 0.5f64.ln() / (5.0 * 0.6f64.exp()))).abs() < 1e-15);
    // clamping: b_s/b below 0.2 is taken as 0.2, s_R/m_n below 1 as 1
    let c_low = gear_blank_factor(
        GearBlank::Webbed {
            web_thickness: 0.001,
            rim_thickness: 0.001,
        },
        0.04,
        0.004,
    );
    assert!((c_low - (1.0 + 0.2f64.ln() / (5.0 * 0.2f64.exp()))).abs() < 1e-15);
    let base = GearPair::spur(4e-3, 20, 40, 0.04);
    let s0 = base.mesh_stiffness().unwrap();
    let light = GearPair {
        specific_load: Some(50e3),
        ..base
    }
    .mesh_stiffness()
    .unwrap(); // 50 N/mm
    assert!(
        (light.single_stiffness_iso / s0.single_stiffness_iso - 0.5f64.powf(0.25)).abs() < 1e-14
    );
    let heavy = GearPair {
        specific_load: Some(300e3),
        ..base
    }
    .mesh_stiffness()
    .unwrap();
    assert_eq!(heavy.single_stiffness_iso, s0.single_stiffness_iso);
    // steel / cast iron (E = 206 / 118 GPa): E = 2 E1 E2 / (E1 + E2)
    let mixed = GearPair {
        elastic_modulus: [206e9, 118e9],
        ..base
    }
    .mesh_stiffness()
    .unwrap();
    let e = 2.0 * 206.0 * 118.0 / (206.0 + 118.0) / 206.0;
    assert!((mixed.single_stiffness_iso / s0.single_stiffness_iso - e).abs() < 1e-14);
    // C_B of the ISO 53 rack (h_fP = 1.25 m_n) is 0.975
    assert!((s0.c_b - 0.975).abs() < 1e-15);
}

#[test]
fn invalid_geometry_is_a_typed_error() {
    let base = GearPair::spur(4e-3, 20, 40, 0.04);
    assert!(matches!(
        GearPair {
            profile_shift: [0.0, 0.3],
            ..base
        }
        .mesh_stiffness(),
        Err(IsoGearError::OutsideValidity { .. })
    ));
    assert!(matches!(
        GearPair {
            profile_shift: [1.5, 0.8],
            ..base
        }
        .mesh_stiffness(),
        Err(IsoGearError::OutsideValidity { .. })
    ));
    assert!(matches!(
        GearPair {
            teeth: [40, 20],
            ..base
        }
        .mesh_stiffness(),
        Err(IsoGearError::InvalidGeometry {
            what: "tooth numbers",
            ..
        })
    ));
    assert!(matches!(
        GearPair {
            normal_module: f64::NAN,
            ..base
        }
        .mesh_stiffness(),
        Err(IsoGearError::InvalidGeometry {
            what: "normal module",
            ..
        })
    ));
    // short tips: contact ratio below 1
    assert!(matches!(
        GearPair {
            tip_diameters: Some([0.0835, 0.1635]),
            ..base
        }
        .mesh_stiffness(),
        Err(IsoGearError::ContactRatio(_))
    ));
    // a huge wheel tip reaches below the pinion's base-circle tangent point
    assert!(matches!(
        GearPair {
            teeth: [8, 60],
            ..base
        }
        .mesh_stiffness(),
        Err(IsoGearError::Interference(_))
    ));
}
