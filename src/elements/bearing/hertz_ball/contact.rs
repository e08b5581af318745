//! Hertzian point contact: complete elliptic integrals by the arithmetic-geometric mean,
//! the exact ellipticity from the curvature difference, and the load-deflection constant.
//!
//! Source: Harris & Kotzalas, *Rolling Bearing Analysis* (5th ed., vol. 1, ch. 6,
//! "Contact stress and deformation"): curvature sum, curvature difference F(rho),
//! `F(rho) = ((k^2 + 1) E - 2 K) / ((k^2 - 1) E)`, and the dimensionless
//! `delta* = (2 K / pi) (pi / (2 k^2 E))^(1/3)` with
//! `delta = delta* (3 Q / (E' sum rho))^(2/3) (sum rho / 2)`,
//! `E' = 2 / ((1 - nu_I^2)/E_I + (1 - nu_II^2)/E_II)`.

use super::BearingError;
use std::f64::consts::PI;

/// Elastic constants of one body in contact (SI: Pa, dimensionless).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Material {
    /// Young's modulus, Pa.
    pub elastic_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
}

impl Material {
    /// Through-hardened bearing steel as used in this crate's reference models:
    /// E = 210 GPa, nu = 0.3 (the project's steel, `docs/reference-uuv.md`). Harris uses
    /// 207.5 GPa; the contact constants scale with E' and so change by 1.2 % between the two.
    pub const STEEL: Material = Material {
        elastic_modulus: 210.0e9,
        poisson_ratio: 0.3,
    };

    pub(crate) fn validate(&self, what: &'static str) -> Result<(), BearingError> {
        if !(self.elastic_modulus.is_finite() && self.elastic_modulus > 0.0) {
            return Err(BearingError::InvalidGeometry {
                what,
                why: format!(
                    "elastic modulus must be finite and positive, got {}",
                    self.elastic_modulus
                ),
            });
        }
        if !(self.poisson_ratio > -1.0 && self.poisson_ratio < 0.5) {
            return Err(BearingError::InvalidGeometry {
                what,
                why: format!(
                    "Poisson's ratio must lie in (-1, 0.5), got {}",
                    self.poisson_ratio
                ),
            });
        }
        Ok(())
    }
}

/// Harris's effective modulus `E' = 2 / ((1 - nu_I^2)/E_I + (1 - nu_II^2)/E_II)` (Pa).
/// (Johnson's contact modulus is `E* = E'/2`.)
pub fn effective_modulus(a: &Material, b: &Material) -> f64 {
    2.0 / ((1.0 - a.poisson_ratio.powi(2)) / a.elastic_modulus
        + (1.0 - b.poisson_ratio.powi(2)) / b.elastic_modulus)
}

/// Complete elliptic integrals of the first and second kind, `(K(e), E(e))`, of modulus
/// `e` (`0 <= e < 1`), by the arithmetic-geometric mean (Abramowitz & Stegun 17.6).
///
/// Returns `None` when `e` is outside `[0, 1)` or not finite.
///
/// ```
/// use driveline::elements::bearing::hertz_ball::complete_elliptic_integrals;
/// let (k, e) = complete_elliptic_integrals(0.0).unwrap();
/// assert!((k - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// assert!((e - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn complete_elliptic_integrals(e: f64) -> Option<(f64, f64)> {
    if !(0.0..1.0).contains(&e) {
        return None;
    }
    // complementary modulus computed as sqrt((1-e)(1+e)) to keep digits near e -> 1
    let kp = ((1.0 - e) * (1.0 + e)).sqrt();
    Some(elliptic_from_complement(kp, e))
}

/// `(K, E)` from the complementary modulus `k' = sqrt(1 - e^2)` and the modulus `e`.
/// For the Hertz problem `k' = 1/kappa` exactly, which avoids forming `1 - 1/kappa^2`.
pub(crate) fn elliptic_from_complement(kp: f64, e: f64) -> (f64, f64) {
    let mut a = 1.0_f64;
    let mut b = kp;
    let mut c = e;
    // E = K (1 - sum_{n>=0} 2^(n-1) c_n^2)
    let mut sum = 0.5 * c * c;
    let mut pow2 = 0.5_f64;
    for _ in 0..40 {
        if (a - b).abs() <= 1e-16 * a {
            break;
        }
        let an = 0.5 * (a + b);
        let bn = (a * b).sqrt();
        c = 0.5 * (a - b);
        a = an;
        b = bn;
        pow2 *= 2.0;
        sum += pow2 * c * c;
    }
    let k = PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// Harris's curvature-difference function of the ellipticity `kappa = a/b >= 1`:
/// `F(kappa) = ((kappa^2 + 1) E - 2 K) / ((kappa^2 - 1) E)` with modulus
/// `e = sqrt(1 - 1/kappa^2)`. Tends to 0 as kappa -> 1 and to 1 as kappa -> infinity.
pub fn curvature_difference_of_ellipticity(kappa: f64) -> f64 {
    if kappa <= 1.0 {
        return 0.0;
    }
    let kp = 1.0 / kappa;
    let e = ((1.0 - kp) * (1.0 + kp)).sqrt();
    let (k, ee) = elliptic_from_complement(kp, e);
    let k2 = kappa * kappa;
    ((k2 + 1.0) * ee - 2.0 * k) / ((k2 - 1.0) * ee)
}

/// Solves `F(rho) = ((k^2+1) E(e) - 2 K(e)) / ((k^2-1) E(e))` exactly for the ellipticity
/// `k = a/b` (Harris & Kotzalas, ch. 6), by bisection in `ln k` to full double precision
/// (F is monotone increasing in k). `F(rho) = 0` (circular contact) gives `k = 1`.
///
/// Errors when `F(rho)` is not in `[0, 1)`.
///
/// ```
/// use driveline::elements::bearing::hertz_ball::{
///     ellipticity_from_curvature_difference, curvature_difference_of_ellipticity};
/// let k = ellipticity_from_curvature_difference(0.9).unwrap();
/// assert!((curvature_difference_of_ellipticity(k) - 0.9).abs() < 1e-13);
/// ```
pub fn ellipticity_from_curvature_difference(f_rho: f64) -> Result<f64, BearingError> {
    if !(0.0..1.0).contains(&f_rho) {
        return Err(BearingError::InvalidGeometry {
            what: "curvature difference",
            why: format!("F(rho) must lie in [0, 1), got {f_rho}"),
        });
    }
    // Below ~1e-10 the 0/0 form loses its digits; the contact is circular to that accuracy.
    if f_rho < 1e-10 {
        return Ok(1.0);
    }
    let mut lo = 0.0_f64; // ln kappa
    let mut hi = 1.0_f64;
    while curvature_difference_of_ellipticity(hi.exp()) < f_rho {
        lo = hi;
        hi *= 2.0;
        if hi > 40.0 {
            return Err(BearingError::InvalidGeometry {
                what: "curvature difference",
                why: format!("F(rho) = {f_rho} is too close to 1 (ellipticity beyond e^40)"),
            });
        }
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if curvature_difference_of_ellipticity(mid.exp()) < f_rho {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((0.5 * (lo + hi)).exp())
}

/// One Hertzian point contact, with everything that depends only on geometry and material.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HertzContact {
    /// Curvature sum `sum rho`, 1/m.
    pub curvature_sum: f64,
    /// Curvature difference `F(rho)` (dimensionless, in `[0, 1)`).
    pub curvature_difference: f64,
    /// Ellipticity `kappa = a/b` (semi-major over semi-minor axis).
    pub ellipticity: f64,
    /// Complete elliptic integral of the first kind at `e = sqrt(1 - 1/kappa^2)`.
    pub elliptic_k: f64,
    /// Complete elliptic integral of the second kind at the same modulus.
    pub elliptic_e: f64,
    /// Harris's dimensionless semi-major axis `a* = (2 kappa^2 E / pi)^(1/3)`.
    pub a_star: f64,
    /// Harris's dimensionless semi-minor axis `b* = (2 E / (pi kappa))^(1/3)`.
    pub b_star: f64,
    /// Harris's dimensionless deflection `delta* = (2 K/pi) (pi/(2 kappa^2 E))^(1/3)`.
    pub delta_star: f64,
    /// Effective modulus `E'` of the pair, Pa.
    pub effective_modulus: f64,
    /// Load-deflection constant `K` in `Q = K delta^(3/2)`, N/m^1.5.
    pub stiffness_constant: f64,
}

impl HertzContact {
    /// A contact from the four principal curvatures (1/m; convex positive, concave
    /// negative) of bodies I and II in the two principal planes 1 and 2 (planes aligned):
    /// `rho_I1, rho_I2` of body I, `rho_II1, rho_II2` of body II.
    pub fn from_curvatures(
        rho_i1: f64,
        rho_i2: f64,
        rho_ii1: f64,
        rho_ii2: f64,
        effective_modulus: f64,
    ) -> Result<Self, BearingError> {
        let sum = rho_i1 + rho_i2 + rho_ii1 + rho_ii2;
        if !(sum.is_finite() && sum > 0.0) {
            return Err(BearingError::InvalidGeometry {
                what: "curvature sum",
                why: format!("must be positive (bodies must not be conformal), got {sum}"),
            });
        }
        if !(effective_modulus.is_finite() && effective_modulus > 0.0) {
            return Err(BearingError::InvalidGeometry {
                what: "effective modulus",
                why: format!("must be finite and positive, got {effective_modulus}"),
            });
        }
        // Harris eq. (6.?) F(rho) = [(rho_I1 - rho_I2) + (rho_II1 - rho_II2)] / sum rho; its
        // sign only names which plane holds the major axis.
        let f_rho = (((rho_i1 - rho_i2) + (rho_ii1 - rho_ii2)) / sum).abs();
        let kappa = ellipticity_from_curvature_difference(f_rho)?;
        let kp = 1.0 / kappa;
        let e = ((1.0 - kp) * (1.0 + kp)).sqrt();
        let (kk, ee) = elliptic_from_complement(kp, e);
        let a_star = (2.0 * kappa * kappa * ee / PI).cbrt();
        let b_star = (2.0 * ee / (PI * kappa)).cbrt();
        let delta_star = 2.0 * kk / PI * (PI / (2.0 * kappa * kappa * ee)).cbrt();
        // invert delta = delta* (3Q/(E' sum))^(2/3) sum/2 for Q = K delta^1.5
        let stiffness_constant =
            2.0 * 2.0_f64.sqrt() / 3.0 * effective_modulus / (sum.sqrt() * delta_star.powf(1.5));
        Ok(Self {
            curvature_sum: sum,
            curvature_difference: f_rho,
            ellipticity: kappa,
            elliptic_k: kk,
            elliptic_e: ee,
            a_star,
            b_star,
            delta_star,
            effective_modulus,
            stiffness_constant,
        })
    }

    /// Ball on the inner raceway (Harris & Kotzalas ch. 2 and 6): ball diameter `d`, pitch
    /// diameter `dm`, inner groove curvature ratio `f_i = r_i / d`, contact angle `alpha`.
    /// Curvatures: ball `2/d` twice; raceway `2/d * gamma/(1-gamma)` in the rolling
    /// direction and `-1/(f_i d)` across the groove, `gamma = d cos(alpha) / dm`.
    pub fn ball_inner_race(
        d: f64,
        dm: f64,
        f_i: f64,
        alpha: f64,
        effective_modulus: f64,
    ) -> Result<Self, BearingError> {
        let gamma = d * alpha.cos() / dm;
        Self::from_curvatures(
            2.0 / d,
            2.0 / d,
            2.0 / d * gamma / (1.0 - gamma),
            -1.0 / (f_i * d),
            effective_modulus,
        )
    }

    /// Ball on the outer raceway: curvatures `2/d` twice; raceway `-2/d * gamma/(1+gamma)`
    /// in the rolling direction and `-1/(f_o d)` across the groove.
    pub fn ball_outer_race(
        d: f64,
        dm: f64,
        f_o: f64,
        alpha: f64,
        effective_modulus: f64,
    ) -> Result<Self, BearingError> {
        let gamma = d * alpha.cos() / dm;
        Self::from_curvatures(
            2.0 / d,
            2.0 / d,
            -2.0 / d * gamma / (1.0 + gamma),
            -1.0 / (f_o * d),
            effective_modulus,
        )
    }

    /// Normal approach (deflection) under the normal load `q` (N): `(q/K)^(2/3)`, m.
    pub fn deflection(&self, q: f64) -> f64 {
        (q.max(0.0) / self.stiffness_constant).powf(2.0 / 3.0)
    }

    /// Semi-axes `(a, b)` of the contact ellipse under the load `q` (N), m:
    /// `a = a* (3Q/(E' sum rho))^(1/3)`, `b = b* (...)^(1/3)`.
    pub fn semi_axes(&self, q: f64) -> (f64, f64) {
        let s = (3.0 * q.max(0.0) / (self.effective_modulus * self.curvature_sum)).cbrt();
        (self.a_star * s, self.b_star * s)
    }

    /// Maximum contact pressure `3Q / (2 pi a b)` under the load `q` (N), Pa.
    pub fn max_pressure(&self, q: f64) -> f64 {
        let (a, b) = self.semi_axes(q);
        if a * b > 0.0 {
            1.5 * q / (PI * a * b)
        } else {
            0.0
        }
    }
}

/// Inner and outer contacts in series (the UUV shaft paper, eq. 1-3 context; Harris ch. 7):
/// `K_n = 1 / ((1/K_i)^(2/3) + (1/K_o)^(2/3))^(3/2)`.
pub fn series_stiffness_constant(k_i: f64, k_o: f64) -> f64 {
    1.0 / ((1.0 / k_i).powf(2.0 / 3.0) + (1.0 / k_o).powf(2.0 / 3.0)).powf(1.5)
}
