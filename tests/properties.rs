//! Property tests of the physics (proptest) on random valid models.
//!
//! Ranges: body masses 1..100 kg, principal inertias from second moments 0.05..5 kg m^2 (each an SPD matrix
//! turned by a random rotation), body positions in a 1 m cube, any orientation; element
//! markers 0.05..0.5 m from the bodies' centres; bushing stiffness `K = L L^T + k_0 I`
//! (random lower-triangular `L`, translational block scaled to 1e4..1e6 N/m, rotational to
//! 1e2..1e4 N m/rad) and damping of the same form; gear ratios 1..5 on a pinion radius
//! 0.05..0.2 m.
//!
//! Properties:
//! - Newton's third law: for every element type between free bodies (bushing, torsional
//!   spring, gear mesh with a floating carrier, quill shaft, speed-dependent torque, fixed
//!   and revolute joints with random reactions), forces sum to zero and moments sum to
//!   zero about a random point, at a random deflected moving state.
//! - Frame invariance: rotating and translating the whole model and state rotates the
//!   generalized forces (and leaves scalar outputs unchanged).
//! - Jacobians: the assembled stiffness and damping match central finite differences.
//! - Symmetry: the stiffness of conservative elements (bushing without damping or
//!   preload, torsional spring, quill shaft) is symmetric at their rest configuration.
//! - Energy balance of the integrator: work of the loads = change of kinetic and elastic
//!   energy + dissipation, to a tolerance derived from the step size.

use driveline::assembly::{JacobianRequest, Workspace, assemble};
use driveline::elements::beam::QuillShaft;
use driveline::elements::gear_mesh::{GearMesh, Helix};
use driveline::fe::{Material, Section, ShearModel};
use driveline::model::retract::retract;
use driveline::model::{Coefficients, ElementOutput};
use driveline::prelude::*;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use nalgebra::{DMatrix, Isometry3, Matrix3, Matrix6, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// A rigid transformation applied to the whole model (frame-invariance test).
#[derive(Clone, Copy, Debug)]
struct Frame {
    rot: UnitQuaternion<f64>,
    shift: Vector3<f64>,
}

impl Frame {
    fn identity() -> Self {
        Self {
            rot: UnitQuaternion::identity(),
            shift: Vector3::zeros(),
        }
    }
    fn iso(&self, p: Vector3<f64>, q: UnitQuaternion<f64>) -> Isometry3<f64> {
        Isometry3::from_parts((self.rot * p + self.shift).into(), self.rot * q)
    }
}

/// Random inputs of one model.
#[derive(Clone, Debug)]
struct Inputs {
    mass: [f64; 3],
    inertia: [[f64; 3]; 3],
    inertia_rot: [[f64; 3]; 3],
    pos: [[f64; 3]; 3],
    rot: [[f64; 3]; 3],
    marker: [f64; 3],
    marker_rot: [f64; 3],
    l: [f64; 21],
    lc: [f64; 21],
    k_scale: (f64, f64),
    preload: [f64; 6],
    ratio: f64,
    r_p: f64,
    /// Perturbation seeds of the state.
    state: [f64; 4],
}

fn arr3(r: std::ops::Range<f64>) -> impl Strategy<Value = [f64; 3]> {
    [r.clone(), r.clone(), r]
}

fn inputs() -> impl Strategy<Value = Inputs> {
    (
        (
            [1.0..100.0f64, 1.0..100.0, 1.0..100.0],
            [arr3(0.05..5.0), arr3(0.05..5.0), arr3(0.05..5.0)],
            [arr3(-3.2..3.2), arr3(-3.2..3.2), arr3(-3.2..3.2)],
            [arr3(-0.5..0.5), arr3(-0.5..0.5), arr3(-0.5..0.5)],
            [arr3(-3.2..3.2), arr3(-3.2..3.2), arr3(-3.2..3.2)],
        ),
        (
            arr3(0.05..0.3),
            arr3(-3.2..3.2),
            proptest::array::uniform21(-1.0..1.0f64),
            proptest::array::uniform21(-1.0..1.0f64),
            (4.0..6.0f64, 2.0..4.0f64),
            proptest::array::uniform6(-100.0..100.0f64),
            1.0..5.0f64,
            0.05..0.2f64,
            proptest::array::uniform4(0.0..6.0f64),
        ),
    )
        .prop_map(
            |(
                (mass, inertia, inertia_rot, pos, rot),
                (marker, marker_rot, l, lc, k, pre, ratio, r_p, st),
            )| {
                Inputs {
                    mass,
                    inertia,
                    inertia_rot,
                    pos,
                    rot,
                    marker,
                    marker_rot,
                    l,
                    lc,
                    k_scale: k,
                    preload: pre,
                    ratio,
                    r_p,
                    state: st,
                }
            },
        )
}

/// Principal moments of a body with second moments `s` (always a valid inertia).
fn principal(s: [f64; 3]) -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(s[1] + s[2], s[0] + s[2], s[0] + s[1]))
}

fn euler(a: [f64; 3]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(a[0], a[1], a[2])
}

/// `L L^T + 0.1 I`, translational block scaled by 10^t, rotational by 10^r (SPD).
fn spd(l: &[f64; 21], (t, r): (f64, f64)) -> Matrix6<f64> {
    let mut low = Matrix6::zeros();
    let mut k = 0;
    for i in 0..6 {
        for j in 0..=i {
            low[(i, j)] = l[k];
            k += 1;
        }
    }
    let mut m = low * low.transpose() + Matrix6::identity() * 0.1;
    let s: [f64; 6] = std::array::from_fn(|i| {
        if i < 3 {
            10f64.powf(t).sqrt()
        } else {
            10f64.powf(r).sqrt()
        }
    });
    for i in 0..6 {
        for j in 0..6 {
            m[(i, j)] *= s[i] * s[j];
        }
    }
    m
}

/// Which element joins the bodies.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Bushing,
    ConservativeBushing,
    TorsionalSpring,
    GearMesh,
    Quill,
    SpeedTorque,
    Fixed,
    Revolute,
}

const ALL: [Kind; 8] = [
    Kind::Bushing,
    Kind::ConservativeBushing,
    Kind::TorsionalSpring,
    Kind::GearMesh,
    Kind::Quill,
    Kind::SpeedTorque,
    Kind::Fixed,
    Kind::Revolute,
];

/// Bodies b1, b2 (and b3, a floating carrier) with element `E` of `kind` between them.
fn build(inp: &Inputs, kind: Kind, fr: Frame) -> Model {
    let mut b = ModelBuilder::new();
    b.gravity([0.0, 0.0, 0.0]);
    let n_bodies = if kind == Kind::GearMesh { 3 } else { 2 };
    for i in 0..n_bodies {
        let r = euler(inp.inertia_rot[i]).to_rotation_matrix();
        let j = r.matrix() * principal(inp.inertia[i]) * r.matrix().transpose();
        let pose = fr.iso(Vector3::from(inp.pos[i]), euler(inp.rot[i]));
        b.add_body(
            RigidBody::new(&format!("b{}", i + 1))
                .mass(inp.mass[i])
                .inertia(j)
                .position(pose.translation.vector.into())
                .orientation(pose.rotation),
        );
    }
    let mrot = euler(inp.marker_rot);
    // both markers at the same global pose between the bodies: elements start unloaded
    let c =
        (Vector3::from(inp.pos[0]) + Vector3::from(inp.pos[1])) * 0.5 + Vector3::from(inp.marker);
    let at = |b: &mut ModelBuilder, n: &str, body: &str, p: Vector3<f64>| {
        b.add_marker(Marker::new(n, body).global_pose(fr.iso(p, mrot)));
    };
    match kind {
        Kind::GearMesh => {
            // pinion on b1, gear on b2, carrier b3; axes along the marker z, centres apart
            // along the marker y by r_p + r_g
            let r_g = inp.r_p * inp.ratio;
            let e = mrot * Vector3::y();
            at(&mut b, "a", "b1", c);
            at(&mut b, "g", "b2", c + e * (inp.r_p + r_g));
            at(&mut b, "cr", "b3", c);
            b.add_connector(
                GearMesh::new("E", "a", "g", "cr", inp.r_p, r_g)
                    .normal_pressure_angle(
                        0.35,
                        Helix::Single {
                            helix_angle: 0.3,
                            hand: 1.0,
                        },
                    )
                    .line_of_action_stiffness(1e8)
                    .line_of_action_damping(1e3),
            );
        }
        Kind::Quill => {
            let ax = mrot * Vector3::x();
            at(&mut b, "a", "b1", c);
            at(&mut b, "bm", "b2", c + ax * 0.4);
            b.add_connector(QuillShaft::new(
                "E",
                "a",
                "bm",
                0.4,
                Section::solid_circle(0.02).unwrap(),
                Material::steel(),
                ShearModel::Timoshenko,
                1e-4,
            ));
        }
        _ => {
            at(&mut b, "a", "b1", c);
            at(&mut b, "bm", "b2", c);
            let k = spd(&inp.l, inp.k_scale);
            match kind {
                Kind::Bushing => b.add_connector(
                    Bushing::new("E", "a", "bm")
                        .stiffness(k)
                        .damping(spd(&inp.lc, (2.0, 0.0)))
                        .preload(inp.preload),
                ),
                Kind::ConservativeBushing => {
                    b.add_connector(Bushing::new("E", "a", "bm").stiffness(k))
                }
                Kind::TorsionalSpring => {
                    b.add_connector(TorsionalSpring::new("E", "a", "bm", k[(3, 3)], 10.0))
                }
                Kind::SpeedTorque => b.add_connector(SpeedTorque::new(
                    "E",
                    "bm",
                    "a",
                    TorqueLaw::Propeller {
                        p_max: 1e3,
                        w_max: 10.0,
                    },
                )),
                Kind::Fixed => b.add_connector(FixedJoint::new("E", "a", "bm")),
                Kind::Revolute => b.add_connector(RevoluteJoint::new("E", "a", "bm")),
                _ => unreachable!(),
            };
        }
    }
    b.compile().unwrap()
}

/// A deflected, moving state (same DOF values in every frame: `fr` rotates them).
fn state(m: &Model, inp: &Inputs, fr: Frame, deflect: bool) -> State {
    state_v(m, inp, fr, deflect, true)
}

fn state_v(m: &Model, inp: &Inputs, fr: Frame, deflect: bool, moving: bool) -> State {
    let mut s = State::initial(m);
    s.t = 0.1;
    let n = m.n_dof();
    // the perturbation is defined in the base frame and rotated with it
    let raw = |i: usize, a: f64, b: f64| a * ((i as f64) * b + inp.state[i % 4]).sin();
    let mut dq = vec![0.0; n];
    for i in 0..n {
        dq[i] = if deflect { raw(i, 2e-3, 1.7) } else { 0.0 };
        s.v[i] = if moving { raw(i, 2.0, 0.9) } else { 0.0 };
    }
    for k in 0..n / 6 {
        for blk in [0, 3] {
            let o = 6 * k + blk;
            let d = fr.rot * Vector3::new(dq[o], dq[o + 1], dq[o + 2]);
            let v = fr.rot * Vector3::new(s.v[o], s.v[o + 1], s.v[o + 2]);
            dq[o..o + 3].copy_from_slice(d.as_slice());
            s.v[o..o + 3].copy_from_slice(v.as_slice());
        }
    }
    let s0 = s.clone();
    retract(m, &s0, &dq, &mut s);
    for j in 0..m.n_multipliers() {
        s.lambda[j] = 50.0 * ((j as f64) * 2.1 + inp.state[0]).cos();
    }
    if m.n_multipliers() >= 3 {
        // the joints' first three multipliers are the point reaction in global axes
        let l = fr.rot * Vector3::new(s.lambda[0], s.lambda[1], s.lambda[2]);
        s.lambda[..3].copy_from_slice(l.as_slice());
    }
    s
}

/// The element `E` alone: (node index, force, moment) per body it acts on.
fn wrench(m: &Model, s: &State) -> Vec<(usize, Vector3<f64>, Vector3<f64>)> {
    let id = m.element_id("E").unwrap();
    let l = m.layout(id);
    let ctx = m.context(id, s);
    let mut f = vec![0.0; l.n_dof];
    let mut p = vec![0.0; l.n_mult];
    let mut out = ElementOutput {
        force: &mut f,
        phi: &mut p,
        jacobian: None,
        coeffs: Coefficients::STATIC,
        n: l.n_local(),
    };
    m.elements()[id.0].evaluate(&ctx, &mut out);
    let mut w = Vec::new();
    for g in &l.groups {
        // a group covers DOFs first..first+count of its node (0..3 force, 3..6 moment)
        let mut fm = [0.0; 6];
        for k in 0..g.count {
            fm[g.first + k] = f[g.local + k];
        }
        w.push((
            g.node.0,
            Vector3::new(fm[0], fm[1], fm[2]),
            Vector3::new(fm[3], fm[4], fm[5]),
        ));
    }
    w
}

/// Resultant force and moment about `p`, and the largest single force/moment magnitude.
fn resultant(
    m: &Model,
    s: &State,
    w: &[(usize, Vector3<f64>, Vector3<f64>)],
    p: Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>, f64, f64) {
    let (mut f, mut mo) = (Vector3::zeros(), Vector3::zeros());
    let (mut fs, mut ms) = (0.0f64, 0.0f64);
    for (node, fi, mi) in w {
        let x = s.rigid[m.nodes()[*node].config_offset].position;
        f += fi;
        mo += mi + (x - p).cross(fi);
        fs = fs.max(fi.norm());
        ms = ms.max(mi.norm() + (x - p).norm() * fi.norm());
    }
    (f, mo, fs, ms)
}

fn dense(m: &Model, s: &State, c: Coefficients) -> DMatrix<f64> {
    let n = m.n_unknowns();
    let mut values = vec![0.0; m.pattern().nnz()];
    let mut f = vec![0.0; m.n_dof()];
    let mut p = vec![0.0; m.n_multipliers()];
    assemble(
        m,
        &m.params(),
        s,
        &mut Workspace::new(m),
        &mut f,
        &mut p,
        Some(JacobianRequest {
            coeffs: c,
            values: &mut values,
        }),
    );
    let pat = m.pattern();
    let mut a = DMatrix::zeros(n, n);
    for col in 0..n {
        for k in pat.col_ptr()[col]..pat.col_ptr()[col + 1] {
            a[(pat.row_indices()[k], col)] = values[k];
        }
    }
    a
}

fn forces(m: &Model, s: &State) -> Vec<f64> {
    let mut f = vec![0.0; m.n_dof()];
    let mut p = vec![0.0; m.n_multipliers()];
    assemble(
        m,
        &m.params(),
        s,
        &mut Workspace::new(m),
        &mut f,
        &mut p,
        None,
    );
    f.extend(p);
    f
}

/// `cases` cases (times `DRIVELINE_PROPTEST_SCALE` if set) from a fixed seed, so that a
/// failure reproduces (`DRIVELINE_PROPTEST_SEED` picks another seed).
fn config(cases: u32) -> ProptestConfig {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    ProptestConfig {
        cases: cases * env("DRIVELINE_PROPTEST_SCALE").unwrap_or(1) as u32,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(
            env("DRIVELINE_PROPTEST_SEED").unwrap_or(0x5eed),
        ),
        ..ProptestConfig::default()
    }
}

/// Contact state of the gear mesh `E` (if any) at `s`: flank in contact, and whether
/// it carries force.
fn contact(m: &Model, s: &State) -> Option<(i64, bool)> {
    let st = m.element_output(&m.params(), "E", "contact_state", s)?;
    let f = m.element_output(&m.params(), "E", "mesh_force_n", s)?;
    Some((st as i64, f != 0.0))
}

const STIFF: Coefficients = Coefficients {
    mass: 0.0,
    damping: 0.0,
    stiffness: 1.0,
    multiplier: 0.0,
    constraint: 1.0,
};
const DAMP: Coefficients = Coefficients {
    mass: 0.0,
    damping: 1.0,
    stiffness: 0.0,
    multiplier: 0.0,
    constraint: 0.0,
};

proptest! {
    #![proptest_config(config(64))]

    /// Forces and moments of every element on its bodies sum to zero about any point.
    #[test]
    fn newtons_third_law(inp in inputs(), p in arr3(-5.0..5.0)) {
        for kind in ALL {
            let m = build(&inp, kind, Frame::identity());
            // joints: on the constraint manifold (off it, gradient forces of a point
            // constraint act at two different points)
            let joint = matches!(kind, Kind::Fixed | Kind::Revolute);
            let s = state(&m, &inp, Frame::identity(), !joint);
            let w = wrench(&m, &s);
            let (f, mo, fs, ms) = resultant(&m, &s, &w, Vector3::from(p));
            // (a gear mesh may have lost contact at the deflected state: zero force is allowed)
            prop_assert!(fs + ms > 0.0 || kind == Kind::GearMesh, "{kind:?}: no force or moment at a deflected state");
            prop_assert!(f.norm() <= 1e-9 * fs, "{kind:?}: sum of forces {f:?} (largest {fs:e})");
            prop_assert!(mo.norm() <= 1e-9 * ms, "{kind:?}: sum of moments {mo:?} (scale {ms:e})");
        }
    }

    /// Rotating and translating the whole model and state rotates the forces.
    #[test]
    fn frame_invariance(inp in inputs(), r in arr3(-3.2..3.2), t in arr3(-10.0..10.0)) {
        let fr = Frame { rot: euler(r), shift: Vector3::from(t) };
        for kind in ALL {
            let (ma, mb) = (build(&inp, kind, Frame::identity()), build(&inp, kind, fr));
            let (sa, sb) = (state(&ma, &inp, Frame::identity(), true), state(&mb, &inp, fr, true));
            let (fa, fb) = (forces(&ma, &sa), forces(&mb, &sb));
            let scale = fa.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for k in (0..ma.n_dof()).step_by(3) {
                let va = fr.rot * Vector3::new(fa[k], fa[k + 1], fa[k + 2]);
                let vb = Vector3::new(fb[k], fb[k + 1], fb[k + 2]);
                prop_assert!((va - vb).norm() <= 1e-8 * scale,
                    "{kind:?}: dof {k}: R F = {va:?}, rotated model F = {vb:?}");
            }
            // scalar outputs are equal; force and moment components (global axes) rotate
            let oa = ma.element_outputs(&ma.params(), ma.element_id("E").unwrap(), &sa);
            let get = |mm: &Model, ss: &State, n: &str| mm.element_output(&mm.params(), "E", n, ss).unwrap();
            for out in &oa {
                let n = &out.name;
                let vector = n.starts_with("force_") || n.starts_with("moment_") || n.starts_with("reaction_");
                let global = vector && n.contains("_x_");
                if global {
                    let c = |a: &str| n.replace("_x_", a);
                    let va = Vector3::new(out.value, get(&ma, &sa, &c("_y_")), get(&ma, &sa, &c("_z_")));
                    let vb = Vector3::new(get(&mb, &sb, n), get(&mb, &sb, &c("_y_")), get(&mb, &sb, &c("_z_")));
                    prop_assert!((fr.rot * va - vb).norm() <= 1e-8 * va.norm().max(1e-6),
                        "{kind:?}: output {n}: R {va:?} vs {vb:?}");
                } else if !vector || n.contains("magnitude") {
                    let vb = get(&mb, &sb, n);
                    prop_assert!((out.value - vb).abs() <= 1e-8 * out.value.abs().max(1e-6),
                        "{kind:?}: output {} {} vs {}", n, out.value, vb);
                }
            }
        }
    }

    /// Assembled stiffness and damping vs central finite differences.
    #[test]
    fn jacobians_match_finite_differences(inp in inputs()) {
        for kind in ALL {
            let m = build(&inp, kind, Frame::identity());
            let s = state(&m, &inp, Frame::identity(), true);
            let n_dof = m.n_dof();
            for (c, eps, what) in [(STIFF, 1e-6, "stiffness"), (DAMP, 1e-4, "damping")] {
                let a = dense(&m, &s, c);
                let mut skipped = 0;
                for j in 0..n_dof {
                    let pert = |e: f64| {
                        let mut o = s.clone();
                        if what == "stiffness" {
                            let mut dq = vec![0.0; n_dof];
                            dq[j] = e;
                            retract(&m, &s, &dq, &mut o);
                        } else {
                            o.v[j] += e;
                        }
                        (forces(&m, &o), contact(&m, &o))
                    };
                    let ((rp, cp), (rm, cm)) = (pert(eps), pert(-eps));
                    // a gear mesh whose contact opens or closes within the difference
                    // step is not differentiable there: skip that column
                    if cp != contact(&m, &s) || cm != contact(&m, &s) {
                        skipped += 1;
                        continue;
                    }
                    let fmax = rp.iter().fold(0.0f64, |x, v| x.max(v.abs()));
                    for i in 0..m.n_unknowns() {
                        let row: f64 = (0..m.n_unknowns()).fold(0.0, |x, k| x.max(a[(i, k)].abs()));
                        let d = (rp[i] - rm[i]) / (2.0 * eps);
                        let fd = if i < n_dof { -d } else { d };
                        // round-off of the difference: of this row's residual, and of the
                        // largest force (a carrier moment is a sum of large cancelling terms)
                        let cancel = (1e-14 * rp[i].abs().max(rm[i].abs()) + 1e-15 * fmax) / eps;
                        let tol = 1e-6 * row + 1e-5 * fd.abs() + 1e-8 + cancel;
                        prop_assert!((fd - a[(i, j)]).abs() <= tol,
                            "{kind:?} {what}: ({} , {}): analytic {:e} vs FD {:e}",
                            m.describe_unknown(i), m.describe_unknown(j), a[(i, j)], fd);
                    }
                }
                prop_assert!(skipped <= n_dof / 2, "{kind:?} {what}: {skipped} columns at a contact switch");
            }
        }
    }

    /// Conservative elements have a symmetric stiffness at rest.
    #[test]
    fn conservative_stiffness_is_symmetric(inp in inputs()) {
        for kind in [Kind::ConservativeBushing, Kind::TorsionalSpring, Kind::Quill] {
            let m = build(&inp, kind, Frame::identity());
            let s = state_v(&m, &inp, Frame::identity(), false, false);
            let k = dense(&m, &s, STIFF);
            let scale = k.amax();
            let asym = (&k - k.transpose()).amax();
            prop_assert!(asym <= 1e-10 * scale, "{kind:?}: |K - K^T| = {asym:e} of {scale:e}");
        }
    }
}

/// Kinetic energy of all bodies.
fn kinetic(m: &Model, s: &State) -> f64 {
    let mut e = 0.0;
    for (k, node) in m.nodes().iter().enumerate() {
        let o = node.dof_offset;
        let b = m.bodies().iter().find(|b| b.node.0 == k).unwrap();
        let r = s.rigid[node.config_offset].orientation.to_rotation_matrix();
        let v = Vector3::new(s.v[o], s.v[o + 1], s.v[o + 2]);
        let w = Vector3::new(s.v[o + 3], s.v[o + 4], s.v[o + 5]);
        let j = r.matrix() * b.inertia * r.matrix().transpose();
        e += 0.5 * b.mass * v.norm_squared() + 0.5 * w.dot(&(j * w));
    }
    e
}

/// Elastic energy `1/2 x^T K x` of a bushing between markers `a` and `b` that coincide
/// at rest (`x` = deflection in a's frame, rotation vector of the relative rotation).
fn bushing_energy(m: &Model, s: &State, element: &str, k: &Matrix6<f64>) -> f64 {
    let id = m.element_id(element).unwrap();
    let ctx = m.context(id, s);
    let (a, b) = (ctx.marker(0), ctx.marker(1));
    let d = a.orientation.inverse() * (b.position - a.position);
    let th = (a.orientation.inverse() * b.orientation).scaled_axis();
    let x = nalgebra::Vector6::new(d.x, d.y, d.z, th.x, th.y, th.z);
    0.5 * x.dot(&(k * x))
}

/// Power `F . v` of element `element` at `s`.
fn power(m: &Model, s: &State, element: &str) -> f64 {
    let id = m.element_id(element).unwrap();
    let l = m.layout(id);
    let ctx = m.context(id, s);
    let mut f = vec![0.0; l.n_dof];
    let mut p = vec![0.0; l.n_mult];
    let mut out = ElementOutput {
        force: &mut f,
        phi: &mut p,
        jacobian: None,
        coeffs: Coefficients::STATIC,
        n: l.n_local(),
    };
    m.elements()[id.0].evaluate(&ctx, &mut out);
    (0..l.n_dof).map(|k| f[k] * s.v[l.global[k]]).sum()
}

proptest! {
    #![proptest_config(config(12))]

    /// b1 on a bushing K1 to ground, b2 on a bushing K2 (spring) plus C2 (damper) to b1,
    /// a constant global force and torque on b2, random initial twists. Over 400 steps of
    /// the trapezoidal member of generalized-alpha (rho_inf = 1):
    /// W_loads = dT + dU + D, with W and D integrated by the trapezoidal rule of F . v.
    /// Tolerance: both the integrator and the quadrature are second order with relative
    /// error about (w_max h)^2 / 12 per unit of energy flow; we allow 4 times that of the
    /// largest energy quantity.
    #[test]
    fn integrator_energy_balance(inp in inputs(), f in arr3(-50.0..50.0), tq in arr3(-5.0..5.0)) {
        let k1 = spd(&inp.l, inp.k_scale);
        let k2 = spd(&inp.lc, (inp.k_scale.0 - 1.0, inp.k_scale.1 - 1.0));
        let c2 = spd(&inp.l, (1.0, -1.0));
        let mut b = ModelBuilder::new();
        b.gravity([0.0, 0.0, 0.0]);
        for i in 0..2 {
            let r = euler(inp.inertia_rot[i]).to_rotation_matrix();
            let j = r.matrix() * principal(inp.inertia[i]) * r.matrix().transpose();
            let w = Vector3::from(inp.rot[i]) * 0.3;
            b.add_body(RigidBody::new(&format!("b{}", i + 1)).mass(inp.mass[i]).inertia(j)
                .position(inp.pos[i]).orientation(euler(inp.rot[i]))
                .velocity([0.1 * w.y, -0.1 * w.x, 0.05]).angular_velocity(w.into()));
        }
        let mrot = euler(inp.marker_rot);
        let p1 = Vector3::from(inp.pos[0]) + Vector3::from(inp.marker);
        let p2 = (Vector3::from(inp.pos[0]) + Vector3::from(inp.pos[1])) * 0.5;
        let iso = |p: Vector3<f64>| Isometry3::from_parts(p.into(), mrot);
        b.add_marker(Marker::new("g", "ground").global_pose(iso(p1)));
        b.add_marker(Marker::new("b1g", "b1").global_pose(iso(p1)));
        b.add_marker(Marker::new("b1m", "b1").global_pose(iso(p2)));
        b.add_marker(Marker::new("b2m", "b2").global_pose(iso(p2)));
        b.add_connector(Bushing::new("K1", "g", "b1g").stiffness(k1));
        b.add_connector(Bushing::new("K2", "b1m", "b2m").stiffness(k2));
        b.add_connector(Bushing::new("C2", "b1m", "b2m").damping(c2));
        b.add_connector(ConstantLoad::force("F", "b2m", f, LoadFrame::Global));
        b.add_connector(ConstantLoad::torque("T", "b2m", tq, LoadFrame::Global));
        let m = b.compile().unwrap();
        // fastest natural frequency: largest eigenvalue of M^-1 K at rest
        let s0 = State::initial(&m);
        let kk = dense(&m, &s0, STIFF);
        let mm = dense(&m, &s0, Coefficients { mass: 1.0, damping: 0.0, stiffness: 0.0, multiplier: 0.0, constraint: 0.0 });
        let l = mm.clone().cholesky().unwrap().l();
        let li = l.clone().try_inverse().unwrap();
        let sym = &li * &kk * li.transpose();
        let sym = (&sym + sym.transpose()) * 0.5;
        let w_max = sym.symmetric_eigenvalues().max().sqrt();
        let h = 2.0 * std::f64::consts::PI / w_max / 40.0;
        let opts = TransientOptions { step: h, rho_inf: 1.0, abs_tol: 1e-12, rel_tol: 1e-12, abs_tol_force: 1e-9, reuse_jacobian: false, ..Default::default() };
        let mut ga = GeneralizedAlpha::new(&m, &m.params(), opts).unwrap();
        let mut s = State::initial(&m);
        ga.initialize(&mut s).unwrap();
        let energy = |s: &State| kinetic(&m, s) + bushing_energy(&m, s, "K1", &k1) + bushing_energy(&m, s, "K2", &k2);
        let e0 = energy(&s);
        let (mut w, mut d) = (0.0, 0.0);
        let mut pw = power(&m, &s, "F") + power(&m, &s, "T");
        let mut pd = -power(&m, &s, "C2");
        let mut big = e0;
        for _ in 0..400 {
            let t = s.t;
            ga.step(&mut s, h).unwrap();
            s.t = t + h;
            let (pw1, pd1) = (power(&m, &s, "F") + power(&m, &s, "T"), -power(&m, &s, "C2"));
            w += 0.5 * h * (pw + pw1);
            d += 0.5 * h * (pd + pd1);
            (pw, pd) = (pw1, pd1);
            big = big.max(energy(&s)).max(w.abs()).max(d);
        }
        let de = energy(&s) - e0;
        let err = (w - de - d).abs();
        let tol = 4.0 * (w_max * h).powi(2) / 12.0 * big;
        prop_assert!(d >= 0.0, "dissipation {d:e} < 0");
        prop_assert!(err <= tol, "W = {w:e}, dE = {de:e}, D = {d:e}: |W - dE - D| = {err:e} > {tol:e} (h = {h:e}, w_max = {w_max:e})");
    }
}
