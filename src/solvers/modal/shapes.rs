//! Mode shapes from the eigenvectors: normalisation, whirl and motion labels, and the
//! energy shares of bodies and elements.

use super::{
    C64, ElementWork, EnergyShare, ModalOptions, Mode, ModeClass, ModeKind, MotionShares, ShapeMap,
    Whirl,
};
use crate::math::rotation::orthogonal_unit;
use crate::model::Role;
use crate::solvers::linearize::LinearModel;
use faer::Mat;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// Per-node mass blocks and axes, shared by every mode of one solve.
pub(crate) struct ShapeContext<'a> {
    lin: &'a LinearModel,
    /// (first dof, n dof, rigid, axis, spinning, M block 6x6 or diagonal for linear)
    nodes: Vec<NodeAxes>,
    energies: bool,
    map: Option<&'a ShapeMap>,
}

struct NodeAxes {
    first: usize,
    n: usize,
    rigid: bool,
    axis: Vector3<f64>,
    spinning: bool,
    mtt: Matrix3<f64>,
    mrr: Matrix3<f64>,
}

impl<'a> ShapeContext<'a> {
    pub(crate) fn new(
        lin: &'a LinearModel,
        opts: &ModalOptions,
        map: Option<&'a ShapeMap>,
    ) -> Self {
        let m = lin.mass();
        let default_axis = Vector3::from(opts.axis).normalize();
        let nodes = lin
            .nodes()
            .iter()
            .map(|nd| {
                let o = nd.first_dof;
                let blk = |r: usize, c: usize| {
                    if nd.rigid {
                        Matrix3::from_fn(|i, j| m[(o + r + i, o + c + j)])
                    } else {
                        Matrix3::zeros()
                    }
                };
                let spinning = nd.omega.norm() > 0.0;
                NodeAxes {
                    first: o,
                    n: nd.n_dof,
                    rigid: nd.rigid,
                    axis: if spinning {
                        nd.omega.normalize()
                    } else {
                        default_axis
                    },
                    spinning,
                    mtt: blk(0, 0),
                    mrr: blk(3, 3),
                }
            })
            .collect();
        Self {
            lin,
            nodes,
            energies: opts.energies,
            map,
        }
    }

    /// A mode from eigenvalue `s` and reduced shape `y`.
    pub(crate) fn mode(&self, s: C64, y: Vec<C64>, opts: &ModalOptions) -> Mode {
        let lin = self.lin;
        let mut phi = lin.expand(&y);
        let mut y = y;
        // unit modal mass, largest DOF real positive
        let mphi = mat_vec(lin.mass(), &phi);
        let mm: f64 = phi.iter().zip(&mphi).map(|(a, b)| (a.conj() * b).re).sum();
        let big = phi
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(C64::new(1.0, 0.0));
        if mm > 0.0 && big.norm() > 0.0 {
            let f = big.conj() / big.norm() / mm.sqrt();
            phi.iter_mut().for_each(|v| *v *= f);
            y.iter_mut().for_each(|v| *v *= f);
        }
        let fn_hz = s.norm() / (2.0 * PI);
        let rigid = fn_hz < opts.rigid_tolerance_hz;
        let kind = if rigid {
            ModeKind::Rigid
        } else if s.im > OVERDAMPED_IM * s.norm() {
            ModeKind::Oscillatory
        } else {
            ModeKind::Overdamped
        };
        let zeta = if s.norm() > 0.0 {
            -s.re / s.norm()
        } else {
            0.0
        };
        let (whirl, whirl_ratio) = self.whirl(&phi, opts.whirl_threshold);
        // velocity perturbation dv = (s - W) phi (rigid modes: the shape itself)
        let wphi = lin.w_times(&phi);
        let dv: Vec<C64> = if rigid {
            phi.clone()
        } else {
            phi.iter().zip(&wphi).map(|(p, w)| s * p - w).collect()
        };
        let motion = self.motion(&dv);
        let (kinetic_energy, mut strain_energy, mut dissipation) = if self.energies {
            self.energies(&phi, &dv)
        } else {
            (Vec::new(), Vec::new(), Vec::new())
        };
        // a rigid motion stores no strain energy: its "shares" would be ratios of round-off
        if rigid {
            strain_energy.clear();
            dissipation.clear();
        }
        let mount_share: f64 = strain_energy
            .iter()
            .filter(|e| {
                lin.elements()
                    .iter()
                    .any(|b| b.name == e.name && b.role == Role::Mount)
            })
            .map(|e| e.fraction)
            .sum();
        let class = match kind {
            ModeKind::Rigid => ModeClass::RigidBody,
            ModeKind::Overdamped => ModeClass::Overdamped,
            ModeKind::Oscillatory => {
                let t = opts.class_threshold;
                if mount_share >= t {
                    ModeClass::Suspension
                } else if motion.torsional >= t {
                    ModeClass::Torsional
                } else if motion.lateral >= t {
                    ModeClass::Lateral
                } else if motion.axial >= t {
                    ModeClass::Axial
                } else {
                    ModeClass::Mixed
                }
            }
        };
        let energy_feed = if self.energies && kind == ModeKind::Oscillatory {
            // the oscillation's velocity (i w - W) phi: the growth part of s changes the
            // stored energy, it is not work done by an element
            let w = C64::new(0.0, s.im);
            let osc: Vec<C64> = phi.iter().zip(&wphi).map(|(p, x)| w * p - x).collect();
            self.work_per_cycle(&phi, &osc, s.im)
        } else {
            Vec::new()
        };
        Mode {
            eigenvalue: s,
            frequency_hz: s.im.max(0.0) / (2.0 * PI),
            natural_frequency_hz: fn_hz,
            damping_ratio: zeta,
            kind,
            unstable: !rigid && s.re > 1e-9 * s.norm(),
            shape: phi,
            reduced_shape: y,
            whirl,
            whirl_ratio,
            motion,
            motion_kind: motion.dominant(),
            kinetic_energy,
            strain_energy,
            dissipation,
            class,
            mount_share,
            energy_feed,
        }
    }

    /// Work per cycle `W_e = (pi / w) Re(v^H f_e)`, `f_e = -(K_e phi + C_e v)`, of every
    /// element with a stiffness or damping block on the oscillation `phi e^{i w t}` with
    /// velocity `v` (inertia blocks left out: they exchange kinetic energy, they do no net
    /// work). A symmetric stiffness and a skew (gyroscopic) damping do none; the skew part
    /// of a stiffness (follower and cross-coupled terms) and a negative damping do.
    fn work_per_cycle(&self, phi: &[C64], v: &[C64], w: f64) -> Vec<ElementWork> {
        let mut out: Vec<ElementWork> = self
            .lin
            .elements()
            .iter()
            .filter_map(|e| {
                let n = e.dofs.len();
                let mut p = 0.0;
                for j in 0..n {
                    let (pj, vj) = (phi[e.dofs[j]], v[e.dofs[j]]);
                    for i in 0..n {
                        let (k, c) = (e.stiffness[i + j * n], e.damping[i + j * n]);
                        if k == 0.0 && c == 0.0 {
                            continue;
                        }
                        p -= (v[e.dofs[i]].conj() * (pj * k + vj * c)).re;
                    }
                }
                (p != 0.0).then(|| ElementWork {
                    name: e.name.clone(),
                    kind: e.kind.into(),
                    work_per_cycle_j: PI / w * p,
                })
            })
            .collect();
        out.sort_by(|a, b| b.work_per_cycle_j.total_cmp(&a.work_per_cycle_j));
        out
    }

    fn frame(axis: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let e1 = orthogonal_unit(axis);
        (e1, axis.cross(&e1))
    }

    fn whirl(&self, phi: &[C64], threshold: f64) -> (Whirl, f64) {
        let (mut num, mut den, mut total) = (0.0, 0.0, 0.0);
        for nd in &self.nodes {
            if !nd.rigid {
                continue;
            }
            let t = vec3(phi, nd.first);
            let r = vec3(phi, nd.first + 3);
            total += quad3(&nd.mtt, &t) + quad3(&nd.mrr, &r);
            if !nd.spinning {
                continue;
            }
            let (e1, e2) = Self::frame(&nd.axis);
            for (v, m) in [(t, &nd.mtt), (r, &nd.mrr)] {
                let (a, b) = (dot3(&e1, &v), dot3(&e2, &v));
                let w = 0.5 * ((e1.transpose() * m * e1)[0] + (e2.transpose() * m * e2)[0]);
                num += -2.0 * (a.conj() * b).im * w;
                den += (a.norm_sqr() + b.norm_sqr()) * w;
            }
        }
        // no lateral motion of spinning parts worth a label
        if den.is_nan() || den <= 1e-6 * total {
            return (Whirl::None, 0.0);
        }
        let ratio = num / den;
        let w = if ratio > threshold {
            Whirl::Forward
        } else if ratio < -threshold {
            Whirl::Backward
        } else {
            Whirl::None
        };
        (w, ratio)
    }

    /// Kinetic energy `Re(v_d^H (M v))` of the velocity amplitudes `v` split by direction
    /// `d` (the masked parts `v_d` sum to `v`, so the shares sum to 1): rigid nodes by the
    /// projection of their translation and rotation on their axis, mapped flexible bodies by
    /// their FE DOFs (`Psi_d^T M Psi`), other linear coordinates as "other".
    fn motion(&self, v: &[C64]) -> MotionShares {
        let mut s = MotionShares::default();
        let mv = mat_vec(self.lin.mass(), v);
        for nd in &self.nodes {
            if !nd.rigid {
                if let Some([ax, tor, lat]) = self.map.and_then(|m| m.split(nd.first, v)) {
                    s.axial += ax;
                    s.torsional += tor;
                    s.lateral += lat;
                } else {
                    s.other += (nd.first..nd.first + nd.n)
                        .map(|i| (v[i].conj() * mv[i]).re)
                        .sum::<f64>();
                }
                continue;
            }
            let a = nd.axis.map(|x| C64::new(x, 0.0));
            for (o, axial) in [(nd.first, true), (nd.first + 3, false)] {
                let x = vec3(v, o);
                let fx = vec3(&mv, o);
                let along = a * dot3(&nd.axis, &x);
                let e_along = dotc(&along, &fx);
                let e_across = dotc(&(x - along), &fx);
                if axial {
                    s.axial += e_along;
                } else {
                    s.torsional += e_along;
                }
                s.lateral += e_across;
            }
        }
        let sum = s.torsional + s.axial + s.lateral + s.other;
        if sum > 0.0 {
            s.torsional /= sum;
            s.axial /= sum;
            s.lateral /= sum;
            s.other /= sum;
        }
        s
    }

    fn energies(
        &self,
        phi: &[C64],
        dv: &[C64],
    ) -> (Vec<EnergyShare>, Vec<EnergyShare>, Vec<EnergyShare>) {
        let lin = self.lin;
        let mdv = mat_vec(lin.mass(), dv);
        let mut kin: Vec<EnergyShare> = lin
            .nodes()
            .iter()
            .map(|nd| {
                let e: f64 = (nd.first_dof..nd.first_dof + nd.n_dof)
                    .map(|i| (dv[i].conj() * mdv[i]).re)
                    .sum();
                EnergyShare {
                    name: nd.name.clone(),
                    kind: if nd.rigid { "body" } else { "node" }.into(),
                    fraction: e,
                }
            })
            .collect();
        normalise(&mut kin);
        let mut strain = Vec::new();
        let mut diss = Vec::new();
        for e in lin.elements() {
            // a body's inertia is kinetic energy, counted per node above
            if e.role == crate::model::Role::Body {
                continue;
            }
            if e.stiffness.iter().any(|v| *v != 0.0) {
                strain.push(EnergyShare {
                    name: e.name.clone(),
                    kind: e.kind.into(),
                    fraction: e.quadratic(&e.stiffness, phi),
                });
            }
            if e.damping.iter().any(|v| *v != 0.0) {
                diss.push(EnergyShare {
                    name: e.name.clone(),
                    kind: e.kind.into(),
                    fraction: e.quadratic(&e.damping, dv),
                });
            }
        }
        normalise(&mut strain);
        normalise(&mut diss);
        (kin, strain, diss)
    }
}

/// Divide by the sum (fractions sum to 1); all zero when the total vanishes (rigid modes).
fn normalise(v: &mut [EnergyShare]) {
    let total: f64 = v.iter().map(|e| e.fraction).sum();
    let scale: f64 = v.iter().map(|e| e.fraction.abs()).sum();
    for e in v.iter_mut() {
        e.fraction = if total.abs() > 1e-12 * scale && total != 0.0 {
            e.fraction / total
        } else {
            0.0
        };
    }
}

pub(crate) fn mat_vec(a: &Mat<f64>, x: &[C64]) -> Vec<C64> {
    // real and imaginary parts as the two columns of one real product: faer's blocked
    // kernel instead of n^2 bounds-checked reads (the energies of every mode need this)
    let xr = Mat::from_fn(x.len(), 2, |i, c| if c == 0 { x[i].re } else { x[i].im });
    let y = a * &xr;
    (0..y.nrows())
        .map(|i| C64::new(y[(i, 0)], y[(i, 1)]))
        .collect()
}

fn vec3(x: &[C64], o: usize) -> Vector3<C64> {
    Vector3::new(x[o], x[o + 1], x[o + 2])
}

/// `Re(x^H y)`.
fn dotc(x: &Vector3<C64>, y: &Vector3<C64>) -> f64 {
    (0..3).map(|i| (x[i].conj() * y[i]).re).sum()
}

/// A damped frequency below this fraction of the natural one (damping ratio at or above
/// 0.999, `sqrt(1 - 0.999^2)`) is an overdamped pole, not an oscillation: its damped period
/// is over 140 times its decay time `1 / (zeta w_n)`, so no cycle is ever seen.
const OVERDAMPED_IM: f64 = 0.044_710;

fn dot3(a: &Vector3<f64>, v: &Vector3<C64>) -> C64 {
    v[0] * a[0] + v[1] * a[1] + v[2] * a[2]
}

/// `Re(v^H M v)`.
fn quad3(m: &Matrix3<f64>, v: &Vector3<C64>) -> f64 {
    let mut s = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            s += m[(i, j)] * (v[i].conj() * v[j]).re;
        }
    }
    s
}
