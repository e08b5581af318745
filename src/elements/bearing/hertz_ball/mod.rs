//! Hertzian ball bearings from geometry (the UUV shaft paper, eq. 1-3; Harris & Kotzalas, *Rolling
//! Bearing Analysis*, ch. 6-7).
//!
//! From the geometry (pitch diameter, ball count and diameter, groove radii, radial internal
//! clearance or an initial contact angle, materials) this module computes each contact's
//! curvature sum, curvature difference, exact ellipticity and load-deflection constant, the
//! series constant `K_n`, and, for a 5-DOF displacement of the inner ring relative to the
//! outer ring, the per-ball loads, the forces and moments on the inner ring and the
//! analytic tangent stiffness.
//!
//! Frame: the bearing frame has `x` along the bearing axis; `y`, `z` radial. The
//! displacement is `[dx, dy, dz, ry, rz]` of the inner ring relative to the outer ring
//! (translations in m, small tilts about y and z in rad); spin about x is free.
//!
//! ```
//! use driveline::elements::bearing::hertz_ball::BallBearing;
//! let b = BallBearing::uuv_table1(1).unwrap();          // the UUV shaft paper, Table 1, bearing #1
//! let loads = b.loads([0.0, 20e-6, 0.0, 0.0, 0.0]);     // 20 um radial
//! assert!(loads.force[1] < 0.0);                          // the rings push the inner ring back
//! let sol = b.solve_radial_axial(1000.0, 0.0).unwrap(); // 1 kN radial load
//! assert!((sol.loads.force[1] + 1000.0).abs() < 1e-6);
//! ```

mod contact;
mod library;
mod static_solve;

pub use contact::{
    HertzContact, Material, complete_elliptic_integrals, curvature_difference_of_ellipticity,
    effective_modulus, ellipticity_from_curvature_difference, series_stiffness_constant,
};
pub use library::{Iso5753Group, iso5753_deep_groove_clearance};
pub use static_solve::{StaticOptions, StaticSolution};

use nalgebra::SMatrix;
use std::f64::consts::PI;

/// Errors of the ball-bearing model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BearingError {
    /// A geometric or material input is out of its valid range.
    #[error("invalid bearing {what}: {why}")]
    InvalidGeometry {
        /// which input
        what: &'static str,
        /// what is wrong with it
        why: String,
    },
    /// A load or displacement given to a solver is not finite.
    #[error("invalid bearing load: {0}")]
    InvalidLoad(String),
    /// The static Newton solution did not converge.
    #[error(
        "bearing static solution did not converge in {iterations} iterations (residual {residual:e} N)"
    )]
    NoConvergence {
        /// iterations done
        iterations: usize,
        /// last scaled residual norm, N
        residual: f64,
    },
    /// No library entry of that number.
    #[error("no bearing #{0} in the UUV shaft paper, Table 1 (entries are 1 to 4)")]
    UnknownEntry(usize),
}

/// How the rings sit at zero displacement.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Arrangement {
    /// Deep-groove ball bearing: at zero displacement the rings are concentric and axially
    /// centred, with the given diametral (ISO "radial internal") clearance `P_d`, m
    /// (negative = preload). The balls can contact either groove shoulder.
    DeepGroove {
        /// radial internal clearance `P_d = d_o - d_i - 2 D`, m
        radial_clearance: f64,
    },
    /// Angular-contact ball bearing: at zero displacement every ball touches both
    /// raceways without load at the initial contact angle `alpha_0` (rad), the inner ring
    /// being shifted towards +x; a ball carries load only on that one shoulder.
    AngularContact {
        /// initial (free) contact angle, rad
        contact_angle: f64,
    },
}

/// Geometry and materials of a ball bearing (SI units).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BallBearingGeometry {
    /// pitch diameter `d_m`, m
    pub pitch_diameter: f64,
    /// number of balls `Z`
    pub ball_count: usize,
    /// ball diameter `D`, m
    pub ball_diameter: f64,
    /// inner raceway groove radius (radial section) `r_i`, m
    pub inner_groove_radius: f64,
    /// outer raceway groove radius (radial section) `r_o`, m
    pub outer_groove_radius: f64,
    /// clearance or initial contact angle
    pub arrangement: Arrangement,
    /// ball material
    pub ball_material: Material,
    /// ring material (both rings)
    pub ring_material: Material,
}

/// A ball bearing with its contact constants computed once.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BallBearing {
    geometry: BallBearingGeometry,
    inner: HertzContact,
    outer: HertzContact,
    k_n: f64,
    /// loaded-distance reference `A = (f_i + f_o - 1) D`
    a_dist: f64,
    /// axial and radial offsets of the inner groove-curvature centre from the outer one at
    /// zero displacement
    axial0: f64,
    radial0: f64,
    /// radius of the locus of inner-groove curvature centres (moment arm of tilts)
    tilt_radius: f64,
    reference_angle: f64,
    one_sided: bool,
}

/// Result of [`BallBearing::loads`]: loads on the inner ring in the bearing frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BearingLoads {
    /// force on the inner ring `[Fx, Fy, Fz]`, N
    pub force: [f64; 3],
    /// moment on the inner ring about the bearing centre `[Mx = 0, My, Mz]`, N m
    pub moment: [f64; 3],
    /// normal load of each ball, N (ball j at azimuth `cage + 2 pi j / Z` from +y to +z)
    pub ball_loads: Vec<f64>,
    /// operating contact angle of each ball, rad (positive when the inner ring is
    /// displaced towards +x relative to the contact)
    pub contact_angles: Vec<f64>,
    /// tangent stiffness `-d(force, moment)/d(dx, dy, dz, rx, ry, rz)`, with the spin row and
    /// column (index 3) zero. Symmetric positive semi-definite.
    pub stiffness: SMatrix<f64, 6, 6>,
}

impl BearingLoads {
    /// The 5x5 stiffness on `[dx, dy, dz, ry, rz]` (spin row and column removed).
    pub fn stiffness5(&self) -> SMatrix<f64, 5, 5> {
        let idx = [0usize, 1, 2, 4, 5];
        SMatrix::<f64, 5, 5>::from_fn(|i, j| self.stiffness[(idx[i], idx[j])])
    }

    /// `[Fx, Fy, Fz, My, Mz]`: the generalized forces conjugate to the 5 displacements.
    pub fn generalized_force(&self) -> [f64; 5] {
        [
            self.force[0],
            self.force[1],
            self.force[2],
            self.moment[1],
            self.moment[2],
        ]
    }
}

fn positive(what: &'static str, v: f64) -> Result<f64, BearingError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(BearingError::InvalidGeometry {
            what,
            why: format!("must be finite and positive, got {v}"),
        })
    }
}

impl BallBearing {
    /// Validates the geometry and computes the contact constants.
    ///
    /// `K_i`, `K_o` are evaluated at the reference contact angle (0 for a deep-groove
    /// bearing, `alpha_0` for an angular-contact one) and held constant, so the bearing is
    /// conservative and its tangent stiffness symmetric. The change of `gamma = D cos(alpha)
    /// / d_m` with the operating angle moves `K_n` by well under 1 % for the bearings of
    /// the UUV shaft paper at 20 degrees (see [`BallBearing::contact_constants_at`]).
    pub fn new(geometry: BallBearingGeometry) -> Result<Self, BearingError> {
        let g = geometry;
        let dm = positive("pitch diameter", g.pitch_diameter)?;
        let d = positive("ball diameter", g.ball_diameter)?;
        let ri = positive("inner groove radius", g.inner_groove_radius)?;
        let ro = positive("outer groove radius", g.outer_groove_radius)?;
        if g.ball_count < 3 {
            return Err(BearingError::InvalidGeometry {
                what: "ball count",
                why: format!("at least 3 balls are needed, got {}", g.ball_count),
            });
        }
        if d >= dm {
            return Err(BearingError::InvalidGeometry {
                what: "ball diameter",
                why: format!("must be smaller than the pitch diameter ({d} >= {dm})"),
            });
        }
        let (f_i, f_o) = (ri / d, ro / d);
        if f_i <= 0.5 || f_o <= 0.5 {
            return Err(BearingError::InvalidGeometry {
                what: "groove radius",
                why: format!(
                    "groove radii must exceed the ball radius (f_i = {f_i}, f_o = {f_o}; need > 0.5)"
                ),
            });
        }
        g.ball_material.validate("ball material")?;
        g.ring_material.validate("ring material")?;
        let a_dist = (f_i + f_o - 1.0) * d;
        let (axial0, radial0, reference_angle, one_sided) = match g.arrangement {
            Arrangement::DeepGroove { radial_clearance } => {
                if !radial_clearance.is_finite() || radial_clearance.abs() >= a_dist {
                    return Err(BearingError::InvalidGeometry {
                        what: "radial clearance",
                        why: format!(
                            "|P_d| must be finite and below A = (f_i + f_o - 1) D = {a_dist:e} m, got {radial_clearance:e} m"
                        ),
                    });
                }
                (0.0, a_dist - 0.5 * radial_clearance, 0.0, false)
            }
            Arrangement::AngularContact { contact_angle } => {
                if !(contact_angle.is_finite()
                    && contact_angle > 0.0
                    && contact_angle < 80f64.to_radians())
                {
                    return Err(BearingError::InvalidGeometry {
                        what: "initial contact angle",
                        why: format!("must lie in (0, 80) degrees, got {contact_angle} rad"),
                    });
                }
                (
                    a_dist * contact_angle.sin(),
                    a_dist * contact_angle.cos(),
                    contact_angle,
                    true,
                )
            }
        };
        let ep = effective_modulus(&g.ball_material, &g.ring_material);
        let inner = HertzContact::ball_inner_race(d, dm, f_i, reference_angle, ep)?;
        let outer = HertzContact::ball_outer_race(d, dm, f_o, reference_angle, ep)?;
        let k_n = series_stiffness_constant(inner.stiffness_constant, outer.stiffness_constant);
        // Harris: locus radius of inner groove curvature centres 0.5 dm + (f_i - 0.5) D cos a0
        let tilt_radius = 0.5 * dm + (f_i - 0.5) * d * reference_angle.cos();
        Ok(Self {
            geometry,
            inner,
            outer,
            k_n,
            a_dist,
            axial0,
            radial0,
            tilt_radius,
            reference_angle,
            one_sided,
        })
    }

    /// The geometry this bearing was built from.
    pub fn geometry(&self) -> &BallBearingGeometry {
        &self.geometry
    }
    /// Ball / inner-raceway contact.
    pub fn inner_contact(&self) -> &HertzContact {
        &self.inner
    }
    /// Ball / outer-raceway contact.
    pub fn outer_contact(&self) -> &HertzContact {
        &self.outer
    }
    /// Series load-deflection constant `K_n` (N/m^1.5) of one ball (the UUV shaft paper, eq. 2).
    pub fn k_n(&self) -> f64 {
        self.k_n
    }
    /// Distance between groove-curvature centres when just touching, `A = (f_i + f_o - 1) D`, m.
    pub fn loaded_distance_reference(&self) -> f64 {
        self.a_dist
    }
    /// Axial play of a deep-groove bearing (total axial movement from one contact to the
    /// other is twice this): `sqrt(A^2 - (A - P_d/2)^2)`, m. Zero for angular contact.
    pub fn axial_play(&self) -> f64 {
        if self.one_sided {
            0.0
        } else {
            (self.a_dist * self.a_dist - self.radial0 * self.radial0)
                .max(0.0)
                .sqrt()
        }
    }
    /// Free contact angle of a deep-groove bearing `acos(1 - P_d/(2A))` (rad), or the given
    /// initial angle for angular contact.
    pub fn free_contact_angle(&self) -> f64 {
        (self.radial0.hypot(self.axial0) / self.a_dist)
            .min(1.0)
            .acos()
            .max(0.0)
            .max(self.reference_angle)
    }
    /// Moment arm used for the tilts: radius of the locus of inner groove-curvature
    /// centres, `0.5 d_m + (f_i - 0.5) D cos(alpha_ref)`, m.
    pub fn tilt_radius(&self) -> f64 {
        self.tilt_radius
    }

    /// The contact constants `(inner, outer, K_n)` recomputed at another contact angle:
    /// quantifies the effect of holding them at the reference angle.
    pub fn contact_constants_at(
        &self,
        alpha: f64,
    ) -> Result<(HertzContact, HertzContact, f64), BearingError> {
        let g = &self.geometry;
        let ep = effective_modulus(&g.ball_material, &g.ring_material);
        let d = g.ball_diameter;
        let i = HertzContact::ball_inner_race(
            d,
            g.pitch_diameter,
            g.inner_groove_radius / d,
            alpha,
            ep,
        )?;
        let o = HertzContact::ball_outer_race(
            d,
            g.pitch_diameter,
            g.outer_groove_radius / d,
            alpha,
            ep,
        )?;
        let kn = series_stiffness_constant(i.stiffness_constant, o.stiffness_constant);
        Ok((i, o, kn))
    }

    /// Loads on the inner ring for the displacement `[dx, dy, dz, ry, rz]` (cage angle 0).
    pub fn loads(&self, disp: [f64; 5]) -> BearingLoads {
        let mut out = BearingLoads::default();
        self.loads_into(disp, 0.0, &mut out);
        out
    }

    /// Loads with the balls at azimuths `cage_angle + 2 pi j / Z` (measured from +y towards
    /// +z), written into `out` without allocating once its vectors have `Z` capacity.
    ///
    /// Kinematics (Jones; Harris & Kotzalas ch. 7): at ball j the inner groove-curvature
    /// centre sits, relative to the outer one, at axial `a = a0 + dx + R (ry sin psi - rz cos
    /// psi)` and radial `r = r0 + dy cos psi + dz sin psi` (small tilts); the loaded distance
    /// is `s = sqrt(a^2 + r^2)`, the contact deflection `delta = s - A` (inner and outer in
    /// series), the contact angle `atan2(a, r)`, and `Q = K_n delta^1.5` where `delta > 0`
    /// (no tensile load, the UUV shaft paper, eq. 3). Forces and moments are the generalized forces
    /// `-dU/du` of the Hertz energy `U = sum 2/5 K_n delta^2.5`, so the returned stiffness is
    /// exactly their Jacobian and symmetric.
    pub fn loads_into(&self, disp: [f64; 5], cage_angle: f64, out: &mut BearingLoads) {
        let z = self.geometry.ball_count;
        let [dx, dy, dz, ry, rz] = disp;
        let rr = self.tilt_radius;
        out.force = [0.0; 3];
        out.moment = [0.0; 3];
        out.ball_loads.clear();
        out.contact_angles.clear();
        let mut k5 = SMatrix::<f64, 5, 5>::zeros();
        let mut f5 = [0.0f64; 5];
        for j in 0..z {
            let psi = cage_angle + 2.0 * PI * j as f64 / z as f64;
            let (sp, cp) = psi.sin_cos();
            // gradients of the axial and radial offsets w.r.t. [dx, dy, dz, ry, rz]
            let ga = [1.0, 0.0, 0.0, rr * sp, -rr * cp];
            let gr = [0.0, cp, sp, 0.0, 0.0];
            let a = self.axial0 + dx + rr * (ry * sp - rz * cp);
            let r = self.radial0 + dy * cp + dz * sp;
            let s = a.hypot(r);
            let delta = s - self.a_dist;
            let in_contact = r > 0.0 && delta > 0.0 && (!self.one_sided || a > 0.0);
            let alpha = a.atan2(r);
            out.contact_angles.push(alpha);
            if !in_contact {
                out.ball_loads.push(0.0);
                continue;
            }
            let sqd = delta.sqrt();
            let q = self.k_n * delta * sqd;
            out.ball_loads.push(q);
            let (sa, ca) = (a / s, r / s);
            let mut n = [0.0; 5];
            let mut t = [0.0; 5];
            for k in 0..5 {
                n[k] = sa * ga[k] + ca * gr[k];
                t[k] = ca * ga[k] - sa * gr[k];
                f5[k] -= q * n[k];
            }
            // d2U/du2 = dQ/ddelta n n^T + Q/s t t^T  (d2s/du2 = t t^T / s)
            let kn_ = 1.5 * self.k_n * sqd;
            let kt = q / s;
            for r_ in 0..5 {
                for c in 0..5 {
                    k5[(r_, c)] += kn_ * n[r_] * n[c] + kt * t[r_] * t[c];
                }
            }
        }
        out.force = [f5[0], f5[1], f5[2]];
        out.moment = [0.0, f5[3], f5[4]];
        let idx = [0usize, 1, 2, 4, 5];
        out.stiffness = SMatrix::<f64, 6, 6>::zeros();
        for i in 0..5 {
            for j in 0..5 {
                out.stiffness[(idx[i], idx[j])] = k5[(i, j)];
            }
        }
    }

    /// Radial force magnitude for a pure radial displacement `delta_r` along +y, everything
    /// else zero: `sum_j Q_j cos(alpha_j) cos(psi_j)` (N). For a deep-groove bearing this is
    /// `sum K_n (delta_r cos psi - P_d/2)^1.5 cos psi` over the loaded balls (the UUV shaft paper, eq. 2).
    pub fn radial_force_at(&self, delta_r: f64) -> f64 {
        -self.loads([0.0, delta_r, 0.0, 0.0, 0.0]).force[1]
    }
}
