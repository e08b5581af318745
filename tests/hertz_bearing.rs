//! Ball-bearing model: per-ball loads, kinematics, stiffness and static solutions, each
//! against an independent value computed here.

use driveline::elements::bearing::hertz_ball::{
    Arrangement, BallBearing, BallBearingGeometry, BearingError, Iso5753Group, Material,
    StaticOptions, iso5753_deep_groove_clearance,
};
use std::f64::consts::PI;

fn geometry1(clearance: f64) -> BallBearingGeometry {
    *BallBearing::uuv_table1(1)
        .map(|b| {
            let mut g = *b.geometry();
            g.arrangement = Arrangement::DeepGroove {
                radial_clearance: clearance,
            };
            g
        })
        .as_ref()
        .unwrap()
}

#[test]
fn table1_clearances_are_iso5753_normal_mid_range() {
    let expect_um = [24.0, 18.0, 14.5, 14.5];
    for n in 1..=4 {
        let b = BallBearing::uuv_table1(n).unwrap();
        let Arrangement::DeepGroove { radial_clearance } = b.geometry().arrangement else {
            panic!("deep groove expected")
        };
        println!(
            "#{n}: bore {} mm, Pd = {} um, A = {:.4} mm, axial play {:.2} um, free contact angle {:.3} deg",
            BallBearing::uuv_table1_bore(n).unwrap() * 1e3,
            radial_clearance * 1e6,
            b.loaded_distance_reference() * 1e3,
            b.axial_play() * 1e6,
            b.free_contact_angle().to_degrees()
        );
        // exact table values (decimal um -> m round-off only)
        assert!((radial_clearance * 1e6 - expect_um[n - 1]).abs() < 1e-9);
    }
    assert!(BallBearing::uuv_table1(0).is_err());
    assert!(BallBearing::uuv_table1(5).is_err());
    assert!(iso5753_deep_groove_clearance(0.5, Iso5753Group::Normal).is_err());
    let (lo, hi) = iso5753_deep_groove_clearance(0.050, Iso5753Group::C3).unwrap();
    assert!((lo - 18e-6).abs() < 1e-12 && (hi - 36e-6).abs() < 1e-12);
}

#[test]
fn invalid_geometry_is_a_typed_error() {
    let good = geometry1(24e-6);
    let cases: Vec<(&str, BallBearingGeometry)> = vec![
        (
            "ball count",
            BallBearingGeometry {
                ball_count: 2,
                ..good
            },
        ),
        (
            "ball diameter",
            BallBearingGeometry {
                ball_diameter: 0.2,
                ..good
            },
        ),
        (
            "groove radius",
            BallBearingGeometry {
                inner_groove_radius: 5.0e-3,
                ..good
            },
        ),
        (
            "pitch diameter",
            BallBearingGeometry {
                pitch_diameter: f64::NAN,
                ..good
            },
        ),
        (
            "radial clearance",
            BallBearingGeometry {
                arrangement: Arrangement::DeepGroove {
                    radial_clearance: 1e-3,
                },
                ..good
            },
        ),
        (
            "initial contact angle",
            BallBearingGeometry {
                arrangement: Arrangement::AngularContact {
                    contact_angle: -0.1,
                },
                ..good
            },
        ),
        (
            "ball material",
            BallBearingGeometry {
                ball_material: Material {
                    elastic_modulus: -1.0,
                    poisson_ratio: 0.3,
                },
                ..good
            },
        ),
    ];
    for (what, g) in cases {
        match BallBearing::new(g) {
            Err(BearingError::InvalidGeometry { what: w, .. }) => assert_eq!(w, what),
            other => panic!("{what}: expected InvalidGeometry, got {other:?}"),
        }
    }
    let b = BallBearing::new(good).unwrap();
    assert!(matches!(
        b.solve_static([f64::NAN, 0.0, 0.0, 0.0, 0.0], &StaticOptions::default()),
        Err(BearingError::InvalidLoad(_))
    ));
}

/// Independent per-ball equilibrium of a deep-groove bearing under a pure radial load:
/// `Fr = sum K_n (delta cos psi_j - Pd/2)^1.5 cos psi_j`, solved for delta by bisection.
fn radial_deflection_direct(kn: f64, z: usize, pd: f64, fr: f64) -> f64 {
    let force = |d: f64| -> f64 {
        (0..z)
            .map(|j| {
                let c = (2.0 * PI * j as f64 / z as f64).cos();
                let x = d * c - 0.5 * pd;
                if x > 0.0 { kn * x.powf(1.5) * c } else { 0.0 }
            })
            .sum()
    };
    let (mut lo, mut hi) = (0.0, 1e-3);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if force(m) < fr { lo = m } else { hi = m }
    }
    0.5 * (lo + hi)
}

#[test]
fn radial_load_deflection_curve_matches_direct_ball_equilibrium() {
    let mut worst: f64 = 0.0;
    for n in 1..=4 {
        let b = BallBearing::uuv_table1(n).unwrap();
        let g = b.geometry();
        let Arrangement::DeepGroove {
            radial_clearance: pd,
        } = g.arrangement
        else {
            unreachable!()
        };
        let loads = [1.0, 10.0, 100.0, 1000.0, 5000.0];
        let curve = b.radial_load_deflection_curve(&loads).unwrap();
        for (fr, dy) in loads.iter().zip(&curve) {
            let direct = radial_deflection_direct(b.k_n(), g.ball_count, pd, *fr);
            worst = worst.max((dy / direct - 1.0).abs());
            if n == 1 {
                println!(
                    "#1: Fr = {fr:>6} N -> dy = {:.4} um (direct {:.4} um)",
                    dy * 1e6,
                    direct * 1e6
                );
            }
        }
    }
    println!("radial curve vs direct per-ball equilibrium: worst relative difference {worst:e}");
    // tolerance 1e-9: both solve the same scalar equation to ~1e-14 (Newton to 1e-12 of the
    // load, bisection to 2^-200); a kinematics or sign error would show at >= 1e-3
    assert!(worst < 1e-9);
}

#[test]
fn stribeck_max_ball_load_is_4_37_fr_over_z_for_zero_clearance() {
    // Stribeck: Q_max = Fr / (Z J_r(0.5)), J_r = (1/2pi) int_{-pi/2}^{pi/2} cos^2.5 psi dpsi,
    // so Z Q_max / Fr = 1/J_r = 4.37 for a continuous ball set. Evaluated here by Simpson.
    let m = 20_000;
    let h = PI / m as f64;
    let mut jr = 0.0;
    for i in 0..=m {
        let psi = -0.5 * PI + i as f64 * h;
        let w = if i == 0 || i == m {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        jr += w * psi.cos().max(0.0).powf(2.5);
    }
    jr *= h / 3.0 / (2.0 * PI);
    let b = BallBearing::new(geometry1(0.0)).unwrap();
    let z = b.geometry().ball_count as f64;
    for fr in [500.0, 5000.0] {
        let sol = b.solve_radial_axial(fr, 0.0).unwrap();
        let qmax = sol.loads.ball_loads.iter().cloned().fold(0.0, f64::max);
        let ratio = z * qmax / fr;
        println!(
            "Fr {fr}: Z Qmax / Fr = {ratio:.5}, Stribeck 1/J_r = {:.5} (J_r = {jr:.5})",
            1.0 / jr
        );
        // tolerance 0.5 %: 18 discrete balls vs Stribeck's continuous integral (the
        // discrete sum of cos^2.5 over 18 equally spaced balls differs by ~1e-3)
        assert!((ratio * jr - 1.0).abs() < 5e-3);
    }
    assert!((1.0 / jr - 4.37).abs() < 0.005);
}

#[test]
fn axial_load_contact_angle_matches_harris_equation() {
    // Harris & Kotzalas ch. 7, pure thrust on a deep-groove bearing:
    // Fa / (Z K_n A^1.5) = sin(a) (cos a0 / cos a - 1)^1.5, cos a0 = 1 - Pd/(2A); solved here
    // for the operating angle a by bisection.
    let mut worst: f64 = 0.0;
    for n in 1..=4 {
        let b = BallBearing::uuv_table1(n).unwrap();
        let g = b.geometry();
        let Arrangement::DeepGroove {
            radial_clearance: pd,
        } = g.arrangement
        else {
            unreachable!()
        };
        let a = b.loaded_distance_reference();
        let cos0 = 1.0 - pd / (2.0 * a);
        for fa in [50.0, 500.0, 3000.0] {
            let lhs = fa / (g.ball_count as f64 * b.k_n() * a.powf(1.5));
            let f = |al: f64| al.sin() * (cos0 / al.cos() - 1.0).max(0.0).powf(1.5) - lhs;
            let (mut lo, mut hi) = (cos0.acos(), 1.4);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if f(m) < 0.0 { lo = m } else { hi = m }
            }
            let alpha = 0.5 * (lo + hi);
            let sol = b.solve_radial_axial(0.0, fa).unwrap();
            for (&q, &al) in sol.loads.ball_loads.iter().zip(&sol.loads.contact_angles) {
                worst = worst.max((al - alpha).abs());
                let q_exp = fa / (g.ball_count as f64 * alpha.sin());
                worst = worst.max((q / q_exp - 1.0).abs());
            }
            if n == 1 {
                println!(
                    "#1: Fa = {fa} N: contact angle {:.4} deg, dx = {:.3} um",
                    alpha.to_degrees(),
                    sol.displacement[0] * 1e6
                );
            }
        }
    }
    println!("thrust: worst |angle error| (rad) or relative ball-load error {worst:e}");
    // tolerance 1e-9: both sides converge to round-off; a wrong kinematic relation (e.g.
    // ignoring the angle change) errs by > 1e-2
    assert!(worst < 1e-9);
}

/// Hertz energy U = sum 2/5 K_n delta^2.5 with delta from the groove-centre distance,
/// written here independently of the library's force code.
fn energy(b: &BallBearing, u: [f64; 5]) -> f64 {
    let g = b.geometry();
    let d = g.ball_diameter;
    let a_ref = (g.inner_groove_radius + g.outer_groove_radius) - d;
    let Arrangement::DeepGroove {
        radial_clearance: pd,
    } = g.arrangement
    else {
        unreachable!()
    };
    let rr = 0.5 * g.pitch_diameter + (g.inner_groove_radius / d - 0.5) * d;
    let z = g.ball_count;
    (0..z)
        .map(|j| {
            let psi = 2.0 * PI * j as f64 / z as f64;
            // displacement of the inner groove-centre point (0, rr cos, rr sin) under
            // translation u and small rotation (0, ry, rz): axial u_x + (theta x p)_x
            let p = [0.0, rr * psi.cos(), rr * psi.sin()];
            let th = [0.0, u[3], u[4]];
            let dxp = u[0] + (th[1] * p[2] - th[2] * p[1]);
            let radial = u[1] * psi.cos() + u[2] * psi.sin();
            let s = dxp.hypot(a_ref - 0.5 * pd + radial);
            let delta = (s - a_ref).max(0.0);
            0.4 * b.k_n() * delta.powf(2.5)
        })
        .sum()
}

fn states() -> Vec<[f64; 5]> {
    vec![
        [0.0, 25e-6, 0.0, 0.0, 0.0],
        [8e-6, 20e-6, -6e-6, 0.0, 0.0],
        [-30e-6, 4e-6, 15e-6, 2e-4, -1e-4],
        [40e-6, 0.0, 0.0, -3e-4, 3e-4],
        [5e-6, 14e-6, 3e-6, 1e-4, 2e-4],
    ]
}

#[test]
fn forces_are_minus_gradient_of_independent_energy() {
    let b = BallBearing::uuv_table1(1).unwrap();
    let rr = b.tilt_radius();
    let mut worst: f64 = 0.0;
    for u in states() {
        let f = b.loads(u).generalized_force();
        let fmax = f.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for k in 0..5 {
            let h = if k < 3 { 1e-9 } else { 1e-9 / rr };
            let (mut up, mut um) = (u, u);
            up[k] += h;
            um[k] -= h;
            let g = -(energy(&b, up) - energy(&b, um)) / (2.0 * h);
            let scale = if k < 3 { 1.0 } else { 1.0 / rr };
            worst = worst.max((g - f[k]).abs() * scale / fmax);
        }
    }
    println!("force vs -grad U (central differences): worst error / max force {worst:e}");
    // tolerance 1e-6: central differences of step 1e-9 m on deflections of ~1e-5 m have
    // truncation ~1e-8 and round-off ~1e-16 U / h; a sign or lever-arm error would be O(1)
    assert!(worst < 1e-6);
}

#[test]
fn tangent_stiffness_matches_finite_differences_and_is_symmetric() {
    let rr = BallBearing::uuv_table1(1).unwrap().tilt_radius();
    let mut worst: f64 = 0.0;
    let mut worst_sym: f64 = 0.0;
    for n in [1usize, 3] {
        let b = BallBearing::uuv_table1(n).unwrap();
        for u in states() {
            let l = b.loads(u);
            let k = l.stiffness5();
            let kmax = k.iter().map(|v| v.abs()).fold(0.0, f64::max);
            for c in 0..5 {
                let h = if c < 3 { 1e-10 } else { 1e-10 / rr };
                let (mut up, mut um) = (u, u);
                up[c] += h;
                um[c] -= h;
                let fp = b.loads(up).generalized_force();
                let fm = b.loads(um).generalized_force();
                for r in 0..5 {
                    let fd = -(fp[r] - fm[r]) / (2.0 * h);
                    // compare in length-scaled units so tilt rows/columns are commensurate
                    let sr = if r < 3 { 1.0 } else { 1.0 / rr };
                    let sc = if c < 3 { 1.0 } else { 1.0 / rr };
                    let km = kmax; // largest entry is a force/length one
                    worst = worst.max((fd - k[(r, c)]).abs() * sr * sc / km);
                }
            }
            for r in 0..5 {
                for c in 0..5 {
                    worst_sym = worst_sym.max((k[(r, c)] - k[(c, r)]).abs() / kmax);
                }
            }
            // spin row and column are zero
            for i in 0..6 {
                assert_eq!(l.stiffness[(3, i)], 0.0);
                assert_eq!(l.stiffness[(i, 3)], 0.0);
            }
        }
    }
    println!(
        "stiffness vs central differences: worst error / max entry {worst:e}; asymmetry {worst_sym:e}"
    );
    // tolerance 1e-6: truncation (h/delta)^2 ~ 1e-10, round-off ~1e-16 F/(h K) ~ 1e-7
    assert!(worst < 1e-6);
    assert!(worst_sym < 1e-12);
}

#[test]
fn static_solution_balances_combined_loads_and_ball_loads_sum_up() {
    let b = BallBearing::uuv_table1(2).unwrap();
    let rr = b.tilt_radius();
    let applied = [300.0, 1200.0, -400.0, 2.0, -1.5];
    let sol = b.solve_static(applied, &StaticOptions::default()).unwrap();
    let f = sol.loads.generalized_force();
    let mut worst: f64 = 0.0;
    for k in 0..5 {
        let s = if k < 3 { 1.0 } else { 1.0 / rr };
        worst = worst.max((f[k] + applied[k]).abs() * s);
    }
    // ball loads reassembled: F = -sum Q (sin a, cos a cos psi, cos a sin psi)
    let z = b.geometry().ball_count;
    let mut fr = [0.0; 5];
    for j in 0..z {
        let psi = 2.0 * PI * j as f64 / z as f64;
        let (q, a) = (sol.loads.ball_loads[j], sol.loads.contact_angles[j]);
        fr[0] -= q * a.sin();
        fr[1] -= q * a.cos() * psi.cos();
        fr[2] -= q * a.cos() * psi.sin();
        fr[3] -= q * a.sin() * rr * psi.sin();
        fr[4] += q * a.sin() * rr * psi.cos();
    }
    let mut worst_sum: f64 = 0.0;
    for k in 0..5 {
        worst_sum = worst_sum.max((fr[k] - f[k]).abs());
    }
    let loaded = sol.loads.ball_loads.iter().filter(|q| **q > 0.0).count();
    println!(
        "combined load: residual {worst:e} N in {} iterations, {loaded}/{z} balls loaded, disp {:?}; ball-load resultant error {worst_sum:e}",
        sol.iterations, sol.displacement
    );
    // tolerance 1e-8 N on ~1.3 kN: Newton converges to 1e-12 relative
    assert!(worst < 1e-8);
    assert!(worst_sum < 1e-8);
    assert!(
        loaded < z,
        "a combined load with clearance leaves some balls unloaded"
    );
    assert!(sol.loads.ball_loads.iter().all(|q| *q >= 0.0));
}

#[test]
fn clearance_gives_zero_load_until_taken_up() {
    let b = BallBearing::uuv_table1(1).unwrap();
    // half the clearance is 12 um: no ball touches below it
    let l = b.loads([0.0, 11.9e-6, 0.0, 0.0, 0.0]);
    assert!(l.ball_loads.iter().all(|q| *q == 0.0));
    assert!(l.stiffness.iter().all(|k| *k == 0.0));
    assert!(b.radial_force_at(12.5e-6) > 0.0);
    // and nothing pulls: large opposite displacement keeps the far balls unloaded
    let l = b.loads([0.0, -200e-6, 0.0, 0.0, 0.0]);
    let loaded: Vec<usize> = (0..18).filter(|&j| l.ball_loads[j] > 0.0).collect();
    assert!(
        loaded
            .iter()
            .all(|&j| (2.0 * PI * j as f64 / 18.0).cos() < 0.0)
    );
}

#[test]
fn angular_contact_bearing_carries_thrust_one_way_only() {
    let mut g = geometry1(0.0);
    g.arrangement = Arrangement::AngularContact {
        contact_angle: 25f64.to_radians(),
    };
    let b = BallBearing::new(g).unwrap();
    let sol = b.solve_radial_axial(500.0, 2000.0).unwrap();
    assert!((sol.loads.force[0] + 2000.0).abs() < 1e-6);
    assert!((sol.loads.force[1] + 500.0).abs() < 1e-6);
    // pushing the inner ring the other way unloads every ball
    let l = b.loads([-5e-6, 0.0, 0.0, 0.0, 0.0]);
    assert!(l.ball_loads.iter().all(|q| *q == 0.0));
    // reverse thrust cannot be carried: a typed error, not a panic
    assert!(b.solve_radial_axial(0.0, -100.0).is_err());
}
