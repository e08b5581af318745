//! The UUV torsional studies of the UUV shaft paper on the model of `reference-uuv.md`: masses,
//! natural frequencies against Table 2 (exact TMM and mesh-converged FE), the tridiagonal
//! eigensolver, the closed-form forced response against the exact undamped TMM response
//! and against time integration (RMS, PPV, FFA), and the impact test.

use driveline::analyses::tmm::{C64, ResponseOptions};
use driveline::analyses::torsional::{Metrics, ModalModel, TimeDomainOptions, TridiagonalPencil};
use driveline::analyses::{tmm, torsional};
use driveline::reference::uuv::TorsionalFe;
use driveline::reference::{uuv, uuv_study};
use std::f64::consts::PI;

const H: f64 = 1.25e-3;

#[test]
fn masses_and_inertias_of_every_part() {
    let m = uuv::mass_properties();
    // independent: the reference document's formulas evaluated by hand (numpy):
    // drive hub rho pi (0.09^4 - 0.06^4) 0.03 / 32, stern hub with bore 0.045
    let jd = 7850.0 * PI * (0.09f64.powi(4) - 0.06f64.powi(4)) * 0.03 / 32.0;
    assert!((m.hubs[0].polar_inertia - 0.0012172763416034018).abs() < 1e-15);
    assert!((m.hubs[1].polar_inertia - 0.0014221064952385895).abs() < 1e-15);
    assert!((m.hubs[0].polar_inertia - jd).abs() < 1e-18);
    // D2: rho pi 0.075^2 / 4 * 0.092 kg
    let d2 = m.segments.iter().find(|p| p.name == "D2").unwrap();
    assert!((d2.mass - 7850.0 * PI * 0.075f64.powi(2) / 4.0 * 0.092).abs() < 1e-12);
    // shaft sums and total
    let drive: f64 = m.segments[..3].iter().map(|p| p.mass).sum();
    assert!((m.shafts[0].mass - drive).abs() < 1e-12);
    let total = m.shafts.iter().chain(&m.hubs).map(|p| p.mass).sum::<f64>();
    assert!((m.total_mass - total).abs() < 1e-12);
    eprintln!("{}", serde_json::to_string_pretty(&m).unwrap());
}

#[test]
fn table2_natural_frequencies_exact_and_mesh_converged() {
    let rows = uuv_study::natural_frequencies(&uuv::STIFFNESS_NM_PER_DEG, H).unwrap();
    let mut prev = 0.0;
    for r in &rows {
        eprintln!(
            "k = {:4} N m/deg: exact {:9.3} {:9.3} {:9.3} Hz, FE(1.25 mm) {:9.3} {:9.3} {:9.3} Hz, Table 2 {:?}, error {:?}",
            r.stiffness_nm_per_deg,
            r.exact_hz[0],
            r.exact_hz[1],
            r.exact_hz[2],
            r.fe_hz[0],
            r.fe_hz[1],
            r.fe_hz[2],
            r.table2_hz,
            r.table2_error.map(|e| format!("{:+.3} %", 100.0 * e))
        );
        // reference-uuv.md: the model reproduces every Table 2 frequency within 1 %
        if let Some(e) = r.table2_error {
            assert!(e.abs() < 0.01, "k = {}: {e}", r.stiffness_nm_per_deg);
        }
        // mesh convergence: linear elements overestimate by (k h)^2/24 at most; at 4.3 kHz
        // with c = 3208 m/s and h = 1.25 mm that is 4.4e-6; the hub masses add nothing
        for i in 0..3 {
            let e = r.fe_hz[i] / r.exact_hz[i] - 1.0;
            let kh = 2.0 * PI * r.exact_hz[i] / (80.8e9f64 / 7850.0).sqrt() * H;
            assert!(
                e > -1e-10 && e < kh * kh / 24.0 * 1.05 + 1e-10,
                "mode {i}: {e}"
            );
        }
        // the Table 2 trend: the first frequency rises with the coupling stiffness
        assert!(r.exact_hz[0] > prev);
        prev = r.exact_hz[0];
    }
    // the independent numpy FE (1.25 mm, same model) gave 335.5222 Hz at k = 300
    let r300 = rows
        .iter()
        .find(|r| r.stiffness_nm_per_deg == 300.0)
        .unwrap();
    assert!((r300.fe_hz[0] - 335.52223444).abs() < 1e-4);
}

#[test]
fn tridiagonal_eigensolver_is_orthonormal_and_matches_dense() {
    let fe = TorsionalFe::new(uuv::stiffness_from_nm_per_deg(500.0), 5e-3).unwrap();
    let p = TridiagonalPencil {
        k_diag: fe.k_diag.clone(),
        k_off: fe.k_off.clone(),
        m_diag: fe.m_diag.clone(),
        m_off: fe.m_off.clone(),
    };
    let (lam, x) = p.eigenpairs().unwrap();
    let n = fe.n();
    let dense = |d: &[f64], o: &[f64]| {
        faer::Mat::from_fn(n, n, |i, j| {
            if i == j {
                d[i]
            } else if i + 1 == j {
                o[i]
            } else if j + 1 == i {
                o[j]
            } else {
                0.0
            }
        })
    };
    let (k, m) = (dense(&fe.k_diag, &fe.k_off), dense(&fe.m_diag, &fe.m_off));
    let (ld, _) = driveline::fe::eigen::dense_generalized(k.as_ref(), m.as_ref()).unwrap();
    let mut worst_l: f64 = 0.0;
    for i in 0..n {
        worst_l = worst_l.max((lam[i] / ld[i] - 1.0).abs());
    }
    let mut worst_o: f64 = 0.0;
    for i in (0..n).step_by(7) {
        for j in (0..n).step_by(5) {
            let mx: f64 = (0..n)
                .map(|r| (0..n).map(|c| x[i][r] * m[(r, c)] * x[j][c]).sum::<f64>())
                .sum();
            worst_o = worst_o.max((mx - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    eprintln!("tridiagonal vs dense: eigenvalues {worst_l:.2e}, M-orthonormality {worst_o:.2e}");
    // both solvers reach round-off relative to each eigenvalue (shift-inverted dense,
    // bisection + Rayleigh quotient); orthonormality from inverse iteration
    assert!(worst_l < 1e-9);
    assert!(worst_o < 1e-9);
}

#[test]
fn closed_form_matches_exact_undamped_transfer_matrix_response() {
    // with zero modal damping the modal sum over every FE mode is the FE's exact
    // receptance; the TMM gives the continuum's: they agree to the mesh error
    for kd in [300.0, 1000.0] {
        let k = uuv::stiffness_from_nm_per_deg(kd);
        let mut modal = ModalModel::uuv(k, H).unwrap();
        let quasi = modal.coupling_receptance(0.0).re;
        assert!(
            (quasi * k - 1.0).abs() < 1e-9,
            "quasi-static twist 1/k: {}",
            quasi * k
        );
        modal.zeta = 0.0;
        let chain = uuv::torsional_chain(k, Some(C64::new(1.0, 0.0)));
        for f in [150.0, 250.0, 800.0, 2000.0] {
            let r = tmm::forced_response(&chain, f, &ResponseOptions::default()).unwrap();
            let exact = r.at("stern_hub").unwrap()[0] - r.at("drive_hub").unwrap()[0];
            let fe = modal.coupling_receptance(f);
            let e = (fe - exact).norm() / exact.norm();
            eprintln!(
                "k = {kd}: {f} Hz twist/torque TMM {:.6e}, FE modal {:.6e}, rel {e:.2e}",
                exact.re, fe.re
            );
            // dispersion of the 1.25 mm mesh shifts the first mode by < 1e-7 relative;
            // the response near it changes by that times the resonance factor (< 10 here)
            assert!(e < 1e-5);
        }
    }
}

#[test]
fn forced_response_time_domain_matches_closed_form_k300_k1000_1x_2x() {
    let opts = TimeDomainOptions::default();
    let mut worst: f64 = 0.0;
    println!("k N m/deg | rpm | order | f Hz | amplitude deg | RMS | PPV | FFA (time domain) ");
    for kd in [300.0, 1000.0] {
        let model = ModalModel::uuv(uuv::stiffness_from_nm_per_deg(kd), H).unwrap();
        for order in [1, 2] {
            for &rpm in &uuv::SPEEDS_RPM {
                let p = torsional::forced_closed_form(&model, rpm, order);
                let (m, sig, _) = torsional::forced_time_domain(&model, rpm, order, &opts).unwrap();
                let c = Metrics::of_sinusoid(p.amplitude_deg);
                let e = [
                    m.rms_deg / c.rms_deg - 1.0,
                    m.ppv_deg / c.ppv_deg - 1.0,
                    m.ffa_deg / c.ffa_deg - 1.0,
                ];
                println!(
                    "{kd:6} | {rpm:6} | {order}x | {:7.1} | {:.6} | {:.6} | {:.6} | {:.6} | rel {:+.1e} {:+.1e} {:+.1e}",
                    p.frequency_hz,
                    p.amplitude_deg,
                    m.rms_deg,
                    m.ppv_deg,
                    m.ffa_deg,
                    e[0],
                    e[1],
                    e[2]
                );
                assert_eq!(sig.len(), opts.window_periods * opts.steps_per_period);
                for v in e {
                    worst = worst.max(v.abs());
                }
            }
        }
    }
    eprintln!("time domain vs closed form: worst relative difference {worst:.2e}");
    // trapezoidal time integration warps the excitation frequency by (W h)^2/12 = 2e-5 at
    // 400 steps per period; near resonance the amplitude's sensitivity is below
    // 1/(2 zeta) = 25 times that: 5e-4. Sampled peaks lose 1 - cos(pi/400) = 3e-5.
    assert!(worst < 1e-3);
}

#[test]
fn impact_test_reproduces_the_modal_frequency() {
    for kd in [300.0, 1000.0] {
        let model = ModalModel::uuv(uuv::stiffness_from_nm_per_deg(kd), H).unwrap();
        // the paper's record: 0.2 s; a 1e-5 s step resolves the first mode (period error
        // (w h)^2 / 12 = 3.7e-4 at 600 Hz)
        let t = torsional::impact_test(&model, 0.2, 1e-5).unwrap();
        let f1 = t.modal_hz[0];
        let expect = f1 * (1.0 - 2.0 * model.zeta * model.zeta).sqrt();
        let got = t.peaks_hz[0];
        let e = got / expect - 1.0;
        eprintln!(
            "k = {kd}: impact peak {got:.3} Hz, modal {f1:.3} Hz, expected peak {expect:.3} Hz, rel {e:.2e}"
        );
        // Newmark period elongation 3.7e-4 lowers the peak, the Gaussian interpolation of
        // the 8x zero-padded spectrum adds ~1e-4: 1e-3
        assert!(e.abs() < 1e-3);
    }
}

#[test]
fn the_whole_study_report_serialises() {
    let opts = uuv_study::UuvStudyOptions {
        max_element_length: 5e-3,
        time_domain: None,
        impact: None,
        ..Default::default()
    };
    let r = uuv_study::uuv_study(&opts).unwrap();
    assert_eq!(r.frequencies.len(), 9);
    assert_eq!(r.forced.len(), 2 * 2 * 9);
    let json = serde_json::to_string(&r).unwrap();
    let back: uuv_study::UuvStudyReport = serde_json::from_str(&json).unwrap();
    assert_eq!(back.forced.len(), r.forced.len());
}
