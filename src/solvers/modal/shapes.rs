//! Mode shapes from the eigenvectors: normalisation, whirl and motion labels, and the
//! energy shares of bodies and elements.

use super::{C64, EnergyShare, ModalOptions, Mode, ModeKind, MotionShares, Whirl};
use crate::math::rotation::orthogonal_unit;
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
    pub(crate) fn new(lin: &'a LinearModel, opts: &ModalOptions) -> Self {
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
        } else if s.im > 0.0 {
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
        let motion = self.motion(&phi);
        // velocity perturbation dv = (s - W) phi (rigid modes: the shape itself)
        let dv: Vec<C64> = if rigid {
            phi.clone()
        } else {
            let wphi = lin.w_times(&phi);
            phi.iter().zip(&wphi).map(|(p, w)| s * p - w).collect()
        };
        let (kinetic_energy, strain_energy, dissipation) = if self.energies {
            self.energies(&phi, &dv)
        } else {
            (Vec::new(), Vec::new(), Vec::new())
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
        }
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

    fn motion(&self, phi: &[C64]) -> MotionShares {
        let mut s = MotionShares::default();
        let m = self.lin.mass();
        for nd in &self.nodes {
            if !nd.rigid {
                for i in nd.first..nd.first + nd.n {
                    let mut mi = C64::new(0.0, 0.0);
                    for j in nd.first..nd.first + nd.n {
                        mi += phi[j] * m[(i, j)];
                    }
                    s.other += (phi[i].conj() * mi).re;
                }
                continue;
            }
            let a = nd.axis;
            let t = vec3(phi, nd.first);
            let r = vec3(phi, nd.first + 3);
            let ta = dot3(&a, &t);
            let ra = dot3(&a, &r);
            let t_ax = a.map(|x| C64::new(x, 0.0)) * ta;
            let r_ax = a.map(|x| C64::new(x, 0.0)) * ra;
            s.axial += quad3(&nd.mtt, &t_ax);
            s.torsional += quad3(&nd.mrr, &r_ax);
            s.lateral += quad3(&nd.mtt, &(t - t_ax)) + quad3(&nd.mrr, &(r - r_ax));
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
