//! The independent finite-element model of a chain used to check the root search: linear
//! rod/shaft elements with consistent mass, and the beam elements of [`crate::fe::beam`]
//! (Timoshenko interdependent interpolation, Euler-Bernoulli as its limit) restricted to
//! one bending plane, meshed from the top frequency; lumped points as in the TMM; the
//! undamped stiffness only. Its eigenvalues are Rayleigh-Ritz upper bounds of the exact
//! ones, and its Sturm count (negative pivots of `K - lambda M`) is exact for the model.

use super::{BeamField, Boundary, Chain, Field, Item, Motion, Point, TmmError};
use crate::fe;
use crate::fe::system::Triplets;
use crate::fe::{GeneralSection, Material, Section, ShearModel};
use crate::math::eigen;
use crate::math::sparse::Sparse;

/// A DOF reference: global index and factor (geared branches scale the junction DOF).
type Dof = (usize, f64);

pub(crate) struct CheckModel {
    k: Sparse,
    m: Sparse,
    /// free DOFs
    pub n: usize,
}

struct Asm {
    motion: Motion,
    omega_top: f64,
    refine: f64,
    n: usize,
    fixed: Vec<bool>,
    k: Vec<(usize, usize, f64)>,
    m: Vec<(usize, usize, f64)>,
}

impl Asm {
    fn dof(&mut self) -> Dof {
        self.n += 1;
        self.fixed.push(false);
        (self.n - 1, 1.0)
    }
    fn node(&mut self) -> Vec<Dof> {
        (0..self.motion.dim() / 2).map(|_| self.dof()).collect()
    }
    fn add(&mut self, which: u8, dofs: &[Dof], a: &[f64], nd: usize) {
        for (r, &(gi, fi)) in dofs.iter().enumerate() {
            for (c, &(gj, fj)) in dofs.iter().enumerate() {
                let v = a[r + nd * c] * fi * fj;
                if v != 0.0 {
                    match which {
                        0 => self.k.push((gi, gj, v)),
                        _ => self.m.push((gi, gj, v)),
                    }
                }
            }
        }
    }
    fn fix(&mut self, d: Dof) {
        self.fixed[d.0] = true;
    }

    fn boundary(&mut self, b: Boundary, cur: &[Dof]) {
        // essential conditions only; force conditions are natural
        let disp = b.zero_components(self.motion).expect("validated");
        for &c in disp {
            if c < cur.len() {
                self.fix(cur[c]);
            }
        }
    }

    fn field(&mut self, f: &Field, cur: &mut Vec<Dof>) -> Result<(), TmmError> {
        match *f {
            Field::Rod {
                length,
                ea,
                mass_per_length,
            }
            | Field::Shaft {
                length,
                gj: ea,
                inertia_per_length: mass_per_length,
            } => {
                // linear elements: relative error (kh)^2/24; kh <= 0.1 / refine
                let kw = self.omega_top * (mass_per_length / ea).sqrt();
                let ne = ((kw * length * 10.0 * self.refine).ceil() as usize).max(1);
                let l = length / ne as f64;
                let (ke, me) = (ea / l, mass_per_length * l / 6.0);
                for _ in 0..ne {
                    let next = self.dof();
                    let d = [cur[0], next];
                    self.add(0, &d, &[ke, -ke, -ke, ke], 2);
                    self.add(1, &d, &[2.0 * me, me, me, 2.0 * me], 2);
                    cur[0] = next;
                }
            }
            Field::Beam(b) => self.beam(&b, cur)?,
        }
        Ok(())
    }

    fn beam(&mut self, b: &BeamField, cur: &mut Vec<Dof>) -> Result<(), TmmError> {
        let w = self.omega_top;
        let alpha = (b.mass_per_length * w * w / b.ei).sqrt().sqrt();
        let ks = b
            .shear_stiffness
            .map_or(0.0, |k| w * (b.mass_per_length / k).sqrt());
        let kr = w * (b.rotary_inertia_per_length / b.ei).sqrt();
        let kmax = (alpha * 2.0).max(ks * 3.0).max(kr * 3.0);
        let ne = ((kmax * b.length * self.refine).ceil() as usize).max(1);
        let l = b.length / ne as f64;
        // an equivalent section and material for the fe element: density 1 so that
        // A = mu and I = rho I; E and G from EI and kGA
        let (density, area) = if b.mass_per_length > 0.0 {
            (1.0, b.mass_per_length)
        } else {
            (0.0, 1.0)
        };
        let (inertia, rotary) = if density > 0.0 && b.rotary_inertia_per_length > 0.0 {
            (b.rotary_inertia_per_length, true)
        } else {
            (1.0, false)
        };
        let e = b.ei / inertia;
        let (g, shear) = match b.shear_stiffness {
            Some(k) => (k / area, ShearModel::Timoshenko),
            None => (e, ShearModel::EulerBernoulli),
        };
        let mat = Material::new(e, g, density)?;
        let sec = Section::general(GeneralSection {
            area,
            iy: inertia,
            iz: inertia,
            j: inertia,
            ky: 1.0,
            kz: 1.0,
            max_y: 1.0,
            max_z: 1.0,
            torsion_modulus: 1.0,
        })?;
        let k12 = fe::beam::try_beam_local_stiffness(l, &sec, &mat, shear)?;
        let m12 = fe::beam_local_mass(l, &sec, &mat, shear, rotary)?;
        // bending in the local x-y plane: (uy, rz), rz = duy/dx
        let idx = [1usize, 5, 7, 11];
        let mut ke = [0.0; 16];
        let mut me = [0.0; 16];
        for r in 0..4 {
            for c in 0..4 {
                ke[r + 4 * c] = k12[(idx[r], idx[c])];
                me[r + 4 * c] = m12[(idx[r], idx[c])];
            }
        }
        for _ in 0..ne {
            let next = self.node();
            let d = [cur[0], cur[1], next[0], next[1]];
            self.add(0, &d, &ke, 4);
            self.add(1, &d, &me, 4);
            *cur = next;
        }
        Ok(())
    }

    fn point(&mut self, p: &Point, cur: &mut Vec<Dof>) {
        let bending = self.motion == Motion::Bending;
        match *p {
            Point::Mass(m) => self.add(1, &cur[..1], &[m], 1),
            Point::Inertia(j) => {
                let d = if bending { cur[1] } else { cur[0] };
                self.add(1, &[d], &[j], 1);
            }
            Point::Ground(s) => self.add(0, &cur[..1], &[s.stiffness], 1),
            Point::GroundRotation(s) => self.add(0, &[cur[1]], &[s.stiffness], 1),
            Point::Series(s) => {
                let next = self.dof();
                let k = s.stiffness;
                self.add(0, &[cur[0], next], &[k, -k, -k, k], 2);
                cur[0] = next;
            }
            Point::Hinge(s) => {
                let next = self.dof();
                let k = s.map_or(0.0, |s| s.stiffness);
                self.add(0, &[cur[1], next], &[k, -k, -k, k], 2);
                cur[1] = next;
            }
            Point::Support { .. } => self.fix(cur[0]),
            Point::Clamp { .. } => {
                for &d in cur.iter() {
                    self.fix(d);
                }
            }
            Point::Separation => *cur = self.node(),
            Point::Force(_) | Point::Moment(_) => {}
        }
    }

    fn items(&mut self, items: &[Item], cur: &mut Vec<Dof>) -> Result<(), TmmError> {
        for it in items {
            match it {
                Item::Field(f) => self.field(f, cur)?,
                Item::Point(p) => self.point(p, cur),
                Item::Station(_) => {}
                Item::Branch(b) => {
                    let (g, f) = cur[0];
                    let mut bc = vec![(g, f * b.ratio)];
                    self.items(&b.items, &mut bc)?;
                    self.boundary(b.end, &bc);
                }
            }
        }
        Ok(())
    }
}

impl CheckModel {
    /// Mesh the chain for frequencies up to `f_top_hz`; `refine` > 1 refines the mesh.
    pub fn new(chain: &Chain, f_top_hz: f64, refine: f64) -> Result<Self, TmmError> {
        let mut a = Asm {
            motion: chain.motion,
            omega_top: 2.0 * std::f64::consts::PI * f_top_hz,
            refine,
            n: 0,
            fixed: Vec::new(),
            k: Vec::new(),
            m: Vec::new(),
        };
        let mut cur = a.node();
        a.boundary(chain.start, &cur);
        a.items(&chain.items, &mut cur)?;
        a.boundary(chain.end, &cur);
        let mut map = vec![usize::MAX; a.n];
        let mut nf = 0;
        for (m, &fixed) in map.iter_mut().zip(&a.fixed) {
            if !fixed {
                *m = nf;
                nf += 1;
            }
        }
        let build = |t: &[(usize, usize, f64)]| -> Result<Sparse, TmmError> {
            let mut tr = Triplets::new(nf);
            for &(i, j, v) in t {
                if map[i] != usize::MAX && map[j] != usize::MAX {
                    tr.push(map[i], map[j], v);
                }
            }
            // a diagonal entry on every DOF keeps the pattern square and symmetric
            for i in 0..nf {
                tr.push(i, i, 0.0);
            }
            Ok(tr.build()?)
        };
        Ok(Self {
            k: build(&a.k)?,
            m: build(&a.m)?,
            n: nf,
        })
    }

    /// Number of eigenvalues below `f_hz`.
    pub fn count_below(&self, f_hz: f64) -> Result<usize, TmmError> {
        if self.n == 0 {
            return Ok(0);
        }
        Ok(eigen::sturm_count(
            self.k.as_ref(),
            self.m.as_ref(),
            eigen::hz_to_lambda(f_hz),
        )?)
    }
}
