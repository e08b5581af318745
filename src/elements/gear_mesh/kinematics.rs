//! The mesh kinematics of a [`GearMesh`]: the geometry in the carrier frame, the flank
//! deflections and rates with their gradients, the mesh-cycle modulation and the flank
//! forces (the law of the module documentation of [`super`]).

use super::{Flanks, GearMesh, M_C1, M_C2, M_TH1, M_TH1_0, M_TH2, M_TH2_0, MeshKind};
use crate::elements::torsional_spring::twist_gradient;
use crate::math::Real;
use crate::model::connector::{Kinematics, relative_twist};
use nalgebra::{Matrix3, Vector3};

impl GearMesh {
    /// Geometry in the carrier frame from the initial centres in memory: unit vector `e`
    /// (pinion towards gear for external, ring centre towards pinion for internal), the
    /// tangent `t = x e`, and the levers of the pitch point from both centres.
    pub(super) fn geometry(
        &self,
        mem: &[f64],
    ) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let c1 = Vector3::new(mem[M_C1], mem[M_C1 + 1], mem[M_C1 + 2]);
        let c2 = Vector3::new(mem[M_C2], mem[M_C2 + 1], mem[M_C2 + 2]);
        let mut d = match self.kind {
            MeshKind::External => c2 - c1,
            MeshKind::Internal => c1 - c2,
        };
        d.x = 0.0;
        let e = if d.norm() > 0.0 {
            d.normalize()
        } else {
            Vector3::y()
        };
        let t = Vector3::x().cross(&e);
        let p = c1 + e * self.r_p;
        // levers of the pitch point in the mesh plane (no axial offset)
        let mut rho1 = p - c1;
        let mut rho2 = p - c2;
        rho1.x = 0.0;
        rho2.x = 0.0;
        (e, t, rho1, rho2)
    }

    /// Mesh-cycle modulation of stiffness (factor) and static transmission error (m) at the
    /// absolute pinion angle `th1`.
    pub(super) fn modulation<T: Real>(&self, th1: T) -> (T, T) {
        let z = self.teeth_pinion as f64;
        let mut kf = T::one();
        for h in &self.stiffness_harmonics {
            kf += (th1.scale(h.order as f64 * z) + T::cst(h.phase))
                .cos()
                .scale(h.amplitude);
        }
        let mut es = T::zero();
        for h in &self.te_harmonics {
            es += (th1.scale(h.order as f64 * z) + T::cst(h.phase))
                .cos()
                .scale(h.amplitude);
        }
        (kf, es)
    }

    /// Everything the force law needs, generic: flank deflections and rates, gradients.
    pub(super) fn state<T: Real>(&self, k: &Kinematics<'_, T>) -> MeshState<T> {
        let (mp, mg, mc) = (k.marker(0), k.marker(1), k.marker(2));
        let mem = k.memory;
        let x = Vector3::x();
        let xt = x.map(T::cst);
        let rct = mc.rotation.transpose();
        let th1_abs = relative_twist(mc, mp, &x, mem[M_TH1]);
        let th1 = th1_abs - T::cst(mem[M_TH1_0]);
        let th2 = relative_twist(mc, mg, &x, mem[M_TH2]) - T::cst(mem[M_TH2_0]);
        let g1 = twist_gradient(mc, mp, &xt);
        let g2 = twist_gradient(mc, mg, &xt);
        let c1 = Vector3::new(mem[M_C1], mem[M_C1 + 1], mem[M_C1 + 2]).map(T::cst);
        let c2 = Vector3::new(mem[M_C2], mem[M_C2 + 1], mem[M_C2 + 2]).map(T::cst);
        let u1 = rct * (mp.position - mc.position) - c1;
        let u2 = rct * (mg.position - mc.position) - c2;
        // relative rates in the carrier frame
        let w1 = rct * (mp.angular_velocity - mc.angular_velocity);
        let w2 = rct * (mg.angular_velocity - mc.angular_velocity);
        let du1 = rct
            * (mp.velocity - mc.velocity - mc.angular_velocity.cross(&(mp.position - mc.position)));
        let du2 = rct
            * (mg.velocity - mc.velocity - mc.angular_velocity.cross(&(mg.position - mc.position)));
        // tilts psi = x x b and their Jacobians Gamma = (x.b) I - b x^T
        let b1 = rct * mp.axis(0);
        let b2 = rct * mg.axis(0);
        let psi1 = xt.cross(&b1);
        let psi2 = xt.cross(&b2);
        let gam1 = Matrix3::identity() * xt.dot(&b1) - b1 * xt.transpose();
        let gam2 = Matrix3::identity() * xt.dot(&b2) - b2 * xt.transpose();
        let (rb1, rb2) = self.base_radii();
        let sg = self.sigma();
        let rot = th1.scale(rb1) + th2.scale(sg * rb2);
        let rot_rate = g1.dot(&w1).scale(rb1) + g2.dot(&w2).scale(sg * rb2);
        let (e, t, rho1, rho2) = self.geometry(mem);
        let (ca, sa) = (self.alpha_t.cos(), self.alpha_t.sin());
        let ax = self.axial_slope();
        let mut flanks = [Flank::default(), Flank::default()];
        for (f, s) in flanks.iter_mut().zip([1.0, -1.0]) {
            let n = t * ca + e * (s * sa) + x * ax;
            let r1n = rho1.cross(&n).map(T::cst);
            let r2n = rho2.cross(&n).map(T::cst);
            let nt = n.map(T::cst);
            f.delta = rot + nt.dot(&(u1 - u2)) + r1n.dot(&psi1) - r2n.dot(&psi2);
            f.rate =
                rot_rate + nt.dot(&(du1 - du2)) + r1n.dot(&(gam1 * w1)) - r2n.dot(&(gam2 * w2));
            f.n = nt;
            // d(delta)/d(eps_i): twist and tilt parts
            f.grad1 = g1 * T::cst(rb1) + gam1.transpose() * r1n;
            f.grad2 = g2 * T::cst(sg * rb2) - gam2.transpose() * r2n;
        }
        let (kf, es) = self.modulation(th1_abs);
        MeshState {
            th1,
            th2,
            rate1: g1.dot(&w1),
            rate2: g2.dot(&w2),
            flanks,
            kf,
            es,
        }
    }

    /// Contact forces `(F_drive, F_coast)` (magnitudes, >= 0) of the two flanks.
    pub(super) fn flank_forces<T: Real>(&self, s: &MeshState<T>) -> (T, T) {
        let k = s.kf.scale(self.k);
        let hb = 0.5 * self.backlash;
        // A flank is engaged from zero penetration on (>=): an unloaded mesh in the
        // undeformed start (or linearised at rest) keeps its stiffness and damping. While
        // the teeth are pressed the total force is never tensile (a receding flank lets go);
        // exactly at the onset the linear law is kept, so that its derivatives exist there.
        let contact = |pen: T, rate: T, engaged: bool| -> T {
            if !engaged {
                return T::zero();
            }
            let fe = k * (pen - T::cst(hb));
            let f = fe + rate.scale(self.c);
            if f.re() > 0.0 || fe.re() <= 0.0 {
                f
            } else {
                T::zero()
            }
        };
        let (d0, d1) = (&s.flanks[0], &s.flanks[1]);
        let pen_pos = d0.delta - s.es;
        let pen_neg = -(d1.delta - s.es);
        let fp = contact(
            pen_pos,
            d0.rate,
            pen_pos.re() >= hb && self.flanks != Flanks::Negative,
        );
        // with both flanks and no backlash, only one of them counts at exactly zero
        let neg_engaged = if self.flanks == Flanks::Both {
            pen_neg.re() > hb
        } else {
            pen_neg.re() >= hb
        };
        let fm = contact(
            pen_neg,
            -d1.rate,
            neg_engaged && self.flanks != Flanks::Positive,
        );
        match self.flanks {
            Flanks::Both => (fp, fm),
            Flanks::Positive => (fp, T::zero()),
            Flanks::Negative => (T::zero(), fm),
        }
    }
}

#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Flank<T: Real> {
    pub(super) delta: T,
    pub(super) rate: T,
    pub(super) n: Vector3<T>,
    pub(super) grad1: Vector3<T>,
    pub(super) grad2: Vector3<T>,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct MeshState<T: Real> {
    pub(super) th1: T,
    pub(super) th2: T,
    pub(super) rate1: T,
    pub(super) rate2: T,
    pub(super) flanks: [Flank<T>; 2],
    pub(super) kf: T,
    pub(super) es: T,
}
