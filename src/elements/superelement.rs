//! A reduced flexible body (Craig-Bampton superelement) on a linear node: the spinning,
//! axisymmetric shaft line in a non-rotating frame (numerics-notes section 5; Nelson &
//! McVaugh, J. Eng. Ind. 98 (1976)).
//!
//! Coordinates are the reduced ones: physical interface DOFs (translations and small tilts
//! in global axes, and the torsion angle, which for a spinning shaft is the large absolute
//! spin angle: exact, because an axisymmetric shaft is linear in it) followed by modal
//! coordinates. Equations: `M q'' + (C + Omega G) q' + K q = f_g`, with `Omega` the spin
//! speed of a chosen coordinate (the flange torsion), so the gyroscopic coupling follows the
//! train's actual speed.

use crate::fe::ReducedModel;
use crate::model::{
    Connectivity, Element, ElementContext, ElementError, ElementOutput, Output, Role, Rule,
};

/// A reduced flexible body.
#[derive(Clone, Debug)]
pub struct Superelement {
    name: String,
    node: String,
    n: usize,
    mass: Vec<f64>,
    stiffness: Vec<f64>,
    damping: Vec<f64>,
    gyroscopic: Vec<f64>,
    gravity: Vec<f64>,
    spin: Option<usize>,
}

fn dense(m: &faer::Mat<f64>) -> Vec<f64> {
    let n = m.nrows();
    let mut v = vec![0.0; n * n];
    for j in 0..n {
        for i in 0..n {
            v[i + j * n] = m[(i, j)];
        }
    }
    v
}

impl Superelement {
    /// A superelement named `name` on the linear node `node` (which must have
    /// `reduced.n()` coordinates), spinning with coordinate `spin` (the torsion coordinate
    /// of an interface node; `None` for no gyroscopic coupling). The reduced gravity load is
    /// the one of the FE model's gravity setting.
    pub fn new(name: &str, node: &str, reduced: &ReducedModel, spin: Option<usize>) -> Self {
        Self {
            name: name.into(),
            node: node.into(),
            n: reduced.n(),
            mass: dense(reduced.mass()),
            stiffness: dense(reduced.stiffness()),
            damping: dense(reduced.damping()),
            gyroscopic: dense(reduced.gyroscopic()),
            gravity: reduced.gravity_load().to_vec(),
            spin,
        }
    }

    /// Number of coordinates.
    pub fn n(&self) -> usize {
        self.n
    }

    fn mat_vec(m: &[f64], x: &[f64], n: usize, out: &mut [f64], scale: f64) {
        for j in 0..n {
            let xj = x[j] * scale;
            if xj == 0.0 {
                continue;
            }
            let col = &m[j * n..(j + 1) * n];
            for i in 0..n {
                out[i] += col[i] * xj;
            }
        }
    }

    /// Strain and kinetic energy (J) at coordinates `q`, velocities `v`.
    pub fn energies(&self, q: &[f64], v: &[f64]) -> (f64, f64) {
        let n = self.n;
        let mut kq = vec![0.0; n];
        let mut mv = vec![0.0; n];
        Self::mat_vec(&self.stiffness, q, n, &mut kq, 1.0);
        Self::mat_vec(&self.mass, v, n, &mut mv, 1.0);
        let es: f64 = 0.5 * q.iter().zip(&kq).map(|(a, b)| a * b).sum::<f64>();
        let ek: f64 = 0.5 * v.iter().zip(&mv).map(|(a, b)| a * b).sum::<f64>();
        (es, ek)
    }
}

impl Element for Superelement {
    fn name(&self) -> &str {
        &self.name
    }
    fn kind(&self) -> &'static str {
        "flexible_body"
    }
    fn role(&self) -> Role {
        Role::Flexible
    }
    fn connectivity(&self) -> Connectivity {
        Connectivity {
            markers: Vec::new(),
            linear: vec![(self.node.clone(), 0, self.n)],
        }
    }
    fn validate(&self) -> Result<(), ElementError> {
        let n = self.n;
        for (what, m) in [
            ("mass matrix", &self.mass),
            ("stiffness matrix", &self.stiffness),
            ("damping matrix", &self.damping),
            ("gyroscopic matrix", &self.gyroscopic),
        ] {
            if m.len() != n * n || m.iter().any(|v| !v.is_finite()) {
                return Err(ElementError::BadShape {
                    what,
                    expected: format!("{n}x{n} matrix"),
                });
            }
        }
        if self.gravity.len() != n || self.gravity.iter().any(|v| !v.is_finite()) {
            return Err(ElementError::BadShape {
                what: "gravity load",
                expected: "vector of the model's size".into(),
            });
        }
        if let Some(s) = self.spin
            && s >= n
        {
            return Err(ElementError::OutOfRange {
                parameter: "spin coordinate".into(),
                value: s as f64,
                requirement: Rule::Within {
                    min: 0.0,
                    max: n.saturating_sub(1) as f64,
                },
                unit: "",
            });
        }
        Ok(())
    }
    fn evaluate(&self, ctx: &ElementContext<'_>, out: &mut ElementOutput<'_>) {
        let n = self.n;
        let (q, v, a) = ctx.linear(0);
        let f = &mut *out.force;
        f.copy_from_slice(&self.gravity);
        let omega = self.spin.map(|s| v[s]).unwrap_or(0.0);
        // one pass over the columns of the four matrices (memory-bound: read each once)
        for j in 0..n {
            let (aj, vj, qj) = (a[j], v[j], q[j]);
            let r = j * n..(j + 1) * n;
            let (m, c, g, k) = (
                &self.mass[r.clone()],
                &self.damping[r.clone()],
                &self.gyroscopic[r.clone()],
                &self.stiffness[r],
            );
            let wv = omega * vj;
            for i in 0..n {
                f[i] -= m[i] * aj + c[i] * vj + g[i] * wv + k[i] * qj;
            }
        }
        let c = out.coeffs;
        let nl = out.n;
        if let Some(j) = out.jacobian.as_deref_mut() {
            for col in 0..n {
                for row in 0..n {
                    let k = row + col * n;
                    j[row + col * nl] += c.mass * self.mass[k]
                        + c.damping * (self.damping[k] + omega * self.gyroscopic[k])
                        + c.stiffness * self.stiffness[k];
                }
            }
            // d(Omega G v)/dv_spin = G v
            if let Some(s) = self.spin {
                let mut gv = vec![0.0; n];
                Self::mat_vec(&self.gyroscopic, v, n, &mut gv, 1.0);
                for row in 0..n {
                    j[row + s * nl] += c.damping * gv[row];
                }
            }
        }
    }
    fn outputs(&self, ctx: &ElementContext<'_>) -> Vec<Output> {
        let (q, v, _) = ctx.linear(0);
        let (es, ek) = self.energies(q, v);
        let mut o = vec![
            Output::new("strain_energy_j", es),
            Output::new("kinetic_energy_j", ek),
        ];
        if let Some(s) = self.spin {
            o.push(Output::new("speed_rad_s", v[s]));
        }
        o
    }
}
