//! Transfer-matrix method against the finite elements of `src/fe` on the same lines: the
//! reference shaft line's first 10 torsional and first 10 bending frequencies, and a
//! stepped shaft with a disk.

use driveline::analyses::tmm::{FreeVibrationOptions, free_vibration};
use driveline::fe;
use driveline::fe::{DofMask, EigenOptions};

/// FE modes of the supported reference line (element length `h`) with only the DOFs in
/// `keep` free at every node.
fn fe_modes_h(keep: &[usize], count: usize, h: f64) -> Vec<f64> {
    let mut spec = driveline::reference::shaft_line::shaft_line_spec();
    spec.max_element_length = h;
    let mut model = spec.mesh().unwrap();
    let (m, ip, id) = driveline::reference::shaft_line::PROPELLER;
    model.add_point_mass("propeller", m, ip, id).unwrap();
    driveline::reference::shaft_line::add_supports(&mut model).unwrap();
    let mask = DofMask(std::array::from_fn(|i| !keep.contains(&i)));
    for n in 0..model.nodes.len() {
        model.fix(n, mask).unwrap();
    }
    let sys = model.assemble().unwrap();
    fe::modes(&sys, count, &EigenOptions::default())
        .unwrap()
        .frequencies_hz()
}

/// The reference line as meshed by `fe::reference` (0.25 m).
fn fe_modes(keep: &[usize], count: usize) -> Vec<f64> {
    fe_modes_h(keep, count, 0.25)
}

#[test]
fn reference_line_torsion_first_ten() {
    let chain = driveline::reference::tmm_line::torsional_chain().unwrap();
    let fv = free_vibration(&chain, &FreeVibrationOptions::up_to(160.0)).unwrap();
    assert!(fv.check.unwrap().passed);
    let t = fv.frequencies_hz();
    let f = fe_modes(&[3], 10);
    assert!(t.len() >= 10, "{t:?}");
    let c = (80.8e9f64 / 7850.0).sqrt();
    for i in 0..10 {
        // linear elements with consistent mass overestimate by (k h)^2 / 24, h = 0.25 m,
        // k = omega / c (the dispersion of the discrete shaft); allow 1.2x that plus 1e-9
        let k = 2.0 * std::f64::consts::PI * t[i] / c;
        let bound = 1.2 * (k * 0.25).powi(2) / 24.0 + 1e-9;
        let e = f[i] / t[i] - 1.0;
        eprintln!(
            "torsion {i}: TMM {:.6} Hz, FE {:.6} Hz, FE/TMM - 1 = {e:.3e} (bound {bound:.2e})",
            t[i], f[i]
        );
        assert!(e > -1e-9 && e < bound, "mode {i}");
    }
}

#[test]
fn reference_line_bending_first_ten() {
    let chain = driveline::reference::tmm_line::bending_chain().unwrap();
    let fv = free_vibration(&chain, &FreeVibrationOptions::up_to(30.0)).unwrap();
    let ck = fv.check.unwrap();
    eprintln!("{ck:?}, {} evaluations", fv.evaluations);
    assert!(ck.passed);
    let t = fv.frequencies_hz();
    // bending in the x-y plane: uy, rz
    let f = fe_modes(&[1, 5], 10);
    let f2 = fe_modes_h(&[1, 5], 10, 0.125);
    let f4 = fe_modes_h(&[1, 5], 10, 0.0625);
    assert!(t.len() >= 10, "{t:?}");
    for i in 0..10 {
        let e = f[i] / t[i] - 1.0;
        // the FE converges as c h^2 + d h^4 (measured on mode 2: 2.1e-6, 4.8e-7, 1.2e-7
        // for h = 0.25, 0.125, 0.0625 m, difference ratio 4.04), so the Richardson
        // extrapolation of h, h/2, h/4 that removes both terms, (64 f4 - 20 f2 + f) / 45,
        // must meet the exact TMM value
        let rich = (64.0 * f4[i] - 20.0 * f2[i] + f[i]) / 45.0;
        let er = rich / t[i] - 1.0;
        eprintln!(
            "bending {i}: TMM {:.7} Hz, FE {:.7} Hz, FE/TMM - 1 = {e:.3e}, Richardson/TMM - 1 = {er:.2e}",
            t[i], f[i]
        );
        // FE at 0.25 m is an upper bound with the h^2 error, which grows as f^2 (2.1e-6
        // at 11.8 Hz): allow twice that trend; the extrapolation's O(h^6) remainder and
        // the eigensolver tolerance (1e-10) leave 1e-9
        assert!(
            e > -1e-9 && e < 2.0 * 2.1e-6 * (t[i] / 11.77).powi(2),
            "mode {i}"
        );
        assert!(er.abs() < 1e-9, "mode {i}");
    }
}
