//! Gyroscopic matrix: sign convention, skew symmetry, frame invariance, and the whirl
//! split of a disk on a massless cantilever against its closed form.

use driveline::fe;
use driveline::fe::sparse::Sparse;
use driveline::fe::{BeamModel, DofMask, Material, Section, ShearModel, WhirlDirection};

fn dense(a: &Sparse) -> Vec<Vec<f64>> {
    let mut d = vec![vec![0.0; a.ncols()]; a.nrows()];
    for j in 0..a.ncols() {
        let r = a.as_ref().col_range(j);
        for (&i, &v) in a.as_ref().symbolic().row_idx()[r.clone()]
            .iter()
            .zip(&a.as_ref().val()[r])
        {
            d[i][j] += v;
        }
    }
    d
}

/// Disk (m, Ip, Id) at the tip of a massless Euler-Bernoulli cantilever (length L, EI):
/// in complex coordinates r = uy + i uz, s = rz - i ry the equations are
/// m r'' + k11 r + k12 s = 0, Id s'' - i Ip Omega s' + k12 r + k22 s = 0 with the tip stiffness
/// k = EI / L^3 [[12, -6L], [-6L, 4L^2]]. With r, s ~ e^{i w t} the whirl frequencies solve
/// D(w) = (k11 - m w^2)(k22 - Id w^2 + Ip Omega w) - k12^2 = 0: w > 0 forward, w < 0 backward.
/// This is the classical overhung-disk (Jeffcott-type) gyroscopic problem, e.g. Genta,
/// Dynamics of Rotating Systems (2005), sec. 4.6.
#[test]
fn overhung_disk_whirl_split_matches_closed_form() {
    let (len, d): (f64, f64) = (0.5, 0.05);
    let (m, ip, id) = (100.0, 4.0, 2.0);
    let mat = Material::steel().with_density(0.0).unwrap();
    let sec = Section::solid_circle(d).unwrap();
    let ei = mat.e() * sec.iz();
    let (k11, k12, k22) = (
        12.0 * ei / len.powi(3),
        -6.0 * ei / len.powi(2),
        4.0 * ei / len,
    );
    let mut model = BeamModel::new();
    let a = model.add_node([0.0, 0.0, 0.0], None).unwrap();
    let b = model.add_node([len, 0.0, 0.0], Some("disk")).unwrap();
    model.add_beam(a, b, sec, mat).unwrap();
    model.set_beam_theory(ShearModel::EulerBernoulli, false);
    model.add_point_mass("disk", m, ip, id).unwrap();
    model.fix(a, DofMask::ALL).unwrap();
    let sys = model.assemble().unwrap();
    let mut prev: Option<(Vec<f64>, Vec<f64>)> = None;
    let mut worst = 0.0f64;
    for omega in [0.0, 300.0, 1500.0] {
        let det = |w: f64| (k11 - m * w * w) * (k22 - id * w * w + ip * omega * w) - k12 * k12;
        // all four real roots by scanning |w| < 20000 rad/s (the forward one tends to Ip Omega / Id)
        let mut roots = Vec::new();
        let h = 0.02;
        let mut w = -20000.0;
        while w < 20000.0 {
            if det(w).signum() != det(w + h).signum() {
                let (mut lo, mut hi) = (w, w + h);
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if det(mid).signum() == det(lo).signum() {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                roots.push(0.5 * (lo + hi));
            }
            w += h;
        }
        assert_eq!(
            roots.len(),
            4,
            "quartic with four real roots at Omega = {omega}"
        );
        let hz = |w: f64| w.abs() / (2.0 * std::f64::consts::PI);
        let mut fwd: Vec<f64> = roots.iter().filter(|&&w| w > 0.0).map(|&w| hz(w)).collect();
        let mut bwd: Vec<f64> = roots.iter().filter(|&&w| w < 0.0).map(|&w| hz(w)).collect();
        fwd.sort_by(f64::total_cmp);
        bwd.sort_by(f64::total_cmp);
        let modes = fe::whirl(&sys, omega).unwrap();
        let pick = |dir| -> Vec<f64> {
            modes
                .iter()
                .filter(|w| w.direction == dir)
                .map(|w| w.frequency_hz)
                .collect()
        };
        let (ffe, bfe) = (
            pick(WhirlDirection::Forward),
            pick(WhirlDirection::Backward),
        );
        if omega == 0.0 {
            // no spin: lateral modes are degenerate pairs (sense arbitrary); compare the whole
            // spectrum with the pairs plus the axial (EA/L, m) and torsional (GJ/L, Ip) modes
            let two_pi = 2.0 * std::f64::consts::PI;
            let fax = (mat.e() * sec.area() / len / m).sqrt() / two_pi;
            let ftor = (mat.g() * sec.j() / len / ip).sqrt() / two_pi;
            let mut expect = vec![fwd[0], fwd[0], fwd[1], fwd[1], fax, ftor];
            expect.sort_by(f64::total_cmp);
            let got: Vec<f64> = modes.iter().map(|w| w.frequency_hz).collect();
            assert_eq!(got.len(), 6);
            for (a, b) in got.iter().zip(&expect) {
                assert!((a / b - 1.0).abs() < 1e-9, "FE {a} vs {b} at rest");
            }
        } else {
            assert_eq!(ffe.len(), 2, "two forward modes at {omega}: {modes:?}");
            assert_eq!(bfe.len(), 2, "two backward modes at {omega}: {modes:?}");
            // one element is exact for a massless cantilever: only round-off remains
            for (a, b) in ffe.iter().zip(&fwd).chain(bfe.iter().zip(&bwd)) {
                assert!(
                    (a / b - 1.0).abs() < 1e-9,
                    "FE {a} vs closed form {b} at Omega {omega}"
                );
                worst = worst.max((a / b - 1.0).abs());
            }
            if let Some((pf, pb)) = &prev {
                // forward whirl rises, backward falls with speed
                assert!(fwd[0] > pf[0] && fwd[1] > pf[1]);
                assert!(bwd[0] < pb[0] && bwd[1] < pb[1]);
            }
            println!(
                "Omega {omega:6.0} rad/s: forward {fwd:.6?} Hz (FE {ffe:.6?}), backward {bwd:.6?} Hz (FE {bfe:.6?})"
            );
        }
        prev = Some((fwd, bwd));
    }
    println!("overhung disk: worst relative error of whirl frequencies {worst:.2e}");
}

#[test]
fn gyroscopic_matrix_sign_skew_and_frame_invariance() {
    let sec = Section::hollow_circle(0.6, 0.25).unwrap();
    let mat = Material::steel();
    // disk convention: G[ry, rz] = +Ip for spin about +x
    let mut disk = BeamModel::new();
    let a = disk.add_node([0.0; 3], None).unwrap();
    let b = disk.add_node([1.0, 0.0, 0.0], None).unwrap();
    disk.add_beam(a, b, sec, mat).unwrap();
    disk.add_point_mass(b, 10.0, 7.0, 3.0).unwrap();
    let with = dense(disk.assemble().unwrap().g().unwrap());
    disk.point_masses.clear();
    let without = dense(disk.assemble().unwrap().g().unwrap());
    assert!((with[10][11] - without[10][11] - 7.0).abs() < 1e-12);
    assert!((with[11][10] - without[11][10] + 7.0).abs() < 1e-12);
    // beam G is skew-symmetric and its (ry1, rz1) term is positive like a disk's
    let g = &without;
    for i in 0..12 {
        for j in 0..12 {
            assert!((g[i][j] + g[j][i]).abs() < 1e-12 * 1e3);
        }
    }
    assert!(g[4][5] > 0.0);
    // rigid tilts (about y: uz = -x, ry = 1; about z: uy = x, rz = 1) couple through the
    // total polar inertia rho (Iy + Iz) L, exactly, since the interpolation reproduces
    // rigid motions: the beam acts as a disk of that inertia
    let (x1, x2) = (0.0, 1.0);
    let mut ty = [0.0; 12];
    let mut tz = [0.0; 12];
    for (node, x) in [(0usize, x1), (1, x2)] {
        ty[6 * node + 2] = -x;
        ty[6 * node + 4] = 1.0;
        tz[6 * node + 1] = x;
        tz[6 * node + 5] = 1.0;
    }
    let coupling: f64 = (0..12)
        .map(|i| (0..12).map(|j| ty[i] * g[i][j] * tz[j]).sum::<f64>())
        .sum();
    let ip_total = mat.density() * sec.polar() * 1.0;
    assert!(
        (coupling / ip_total - 1.0).abs() < 1e-12,
        "{coupling} vs {ip_total}"
    );
    // same element with reversed node order (local x along -X): identical global G
    let mut rev = BeamModel::new();
    let a2 = rev.add_node([1.0, 0.0, 0.0], None).unwrap();
    let b2 = rev.add_node([0.0; 3], None).unwrap();
    rev.add_beam(a2, b2, sec, mat).unwrap();
    let gr = dense(rev.assemble().unwrap().g().unwrap());
    // node 0 of `rev` is node 1 of `disk`
    let p = |i: usize| if i < 6 { i + 6 } else { i - 6 };
    let scale = g[4][5].abs();
    for i in 0..12 {
        for j in 0..12 {
            assert!(
                (gr[i][j] - g[p(i)][p(j)]).abs() < 1e-12 * scale,
                "({i},{j})"
            );
        }
    }
    // the reference line: G skew-symmetric to round-off
    let sys = driveline::reference::shaft_line::shaft_line()
        .assemble()
        .unwrap();
    let gl = sys.g().unwrap();
    let gd = dense(gl);
    let max = gd.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut asym = 0.0f64;
    for i in 0..gd.len() {
        for j in 0..gd.len() {
            asym = asym.max((gd[i][j] + gd[j][i]).abs());
        }
    }
    assert!(asym <= 1e-14 * max, "relative skew defect {}", asym / max);
}

/// Spinning simply supported Rayleigh beam (Euler-Bernoulli with rotary inertia and the
/// distributed gyroscopic moment, polar inertia 2 rho I per length): with r = uy + i uz =
/// sin(a x) e^{i w t}, a = n pi / L, the whirl frequencies solve
/// (rho A + rho I a^2) w^2 - 2 rho I a^2 Omega w - E I a^4 = 0 (w > 0 forward, w < 0
/// backward); e.g. Genta, Dynamics of Rotating Systems (2005), sec. 5.4. This checks the
/// distributed beam G (the disk test checks the lumped one).
#[test]
fn spinning_simply_supported_rayleigh_beam() {
    use driveline::fe::{Segment, ShaftLineSpec};
    let (len, d, omega) = (3.0, 0.5, 2000.0);
    let mut model = ShaftLineSpec {
        x_start: 0.0,
        segments: vec![Segment {
            x_end: len,
            outer: d,
            inner: 0.0,
        }],
        material: Material::steel(),
        max_element_length: len / 30.0,
        points: vec![],
        shear: ShearModel::EulerBernoulli,
        rotary_inertia: true,
    }
    .mesh()
    .unwrap();
    let last = model.nodes.len() - 1;
    for i in 0..=last {
        model
            .fix(i, DofMask::AXIAL.union(DofMask::TORSION))
            .unwrap();
    }
    model.fix(0usize, DofMask::LATERAL).unwrap();
    model.fix(last, DofMask::LATERAL).unwrap();
    let sys = model.assemble().unwrap();
    let modes = fe::whirl(&sys, omega).unwrap();
    let sec = Section::solid_circle(d).unwrap();
    let (rho, e) = (7850.0, 210e9);
    let (a_, i_) = (sec.area(), sec.iz());
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut worst = 0.0f64;
    for n in 1..=2 {
        let al = n as f64 * std::f64::consts::PI / len;
        let qa = rho * a_ + rho * i_ * al * al;
        let qb = 2.0 * rho * i_ * al * al * omega;
        let qc = e * i_ * al.powi(4);
        let disc = (qb * qb + 4.0 * qa * qc).sqrt();
        let fwd = (qb + disc) / (2.0 * qa) / two_pi;
        let bwd = (-qb + disc) / (2.0 * qa) / two_pi;
        let pick = |dir: WhirlDirection, target: f64| {
            modes
                .iter()
                .filter(|w| w.direction == dir)
                .map(|w| w.frequency_hz)
                .min_by(|x, y| (x - target).abs().total_cmp(&(y - target).abs()))
                .unwrap()
        };
        let (ffe, bfe) = (
            pick(WhirlDirection::Forward, fwd),
            pick(WhirlDirection::Backward, bwd),
        );
        // 30 cubic elements: discretisation error ~1e-6 on these modes
        for (got, want) in [(ffe, fwd), (bfe, bwd)] {
            let err = (got / want - 1.0).abs();
            worst = worst.max(err);
            assert!(err < 1e-4, "mode {n}: FE {got} vs closed form {want}");
        }
        assert!(fwd / bwd > 1.02, "the split must be visible");
        println!(
            "SS Rayleigh beam at {omega} rad/s, n = {n}: forward {fwd:.5} Hz (FE {ffe:.5}), backward {bwd:.5} Hz (FE {bfe:.5})"
        );
    }
    println!("spinning SS beam: worst relative error {worst:.1e}");
}
