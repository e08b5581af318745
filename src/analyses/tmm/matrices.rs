//! Field and point (discontinuity) matrices of the transfer-matrix method (the couplings
//! paper, "Modeling of Shaft Couplings for Alignment and Vibration Calculations", Figs.
//! 15-20, eq. 4-6).
//!
//! State vectors and sign conventions (all SI):
//! - axial `{u, N}`, `N = EA u'` (tension positive); torsion `{phi, Q}`, `Q = G J phi'`;
//! - bending in one plane `{w, theta, M, V}` with `theta = w'` (Euler-Bernoulli) or the
//!   section rotation `psi` (Timoshenko), `M = EI theta'`, and `V` the shear resultant with
//!   `M' = V` (Euler-Bernoulli: `V = EI w'''`), so that `V' = mu omega^2 w + q`.
//!
//! The paper prints its matrices with the opposite sign of `N` and `Q` in the spring and
//! damper entries of Figs. 18-19 (`-1/k`) and a garbled Fig. 17 (mismatched dimensions in
//! rows 1-2); the matrices here are re-derived from the governing equations and checked
//! against closed forms in `tests/tmm_closed_form.rs`. Fig. 20 (moment release with a lumped
//! bending spring, `D[theta, M] = 1/K`) holds as printed.

use super::C64;
use nalgebra::{Matrix2, Matrix4};

/// `sin(x)/x`, regular at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Field matrix of a uniform rod in axial vibration (the couplings paper, Fig. 15), state `{u, N}`:
/// `[[cos bL, sin bL/(EA b)], [-EA b sin bL, cos bL]]`, `b = omega sqrt(mu/EA)`, written
/// with `sinc` so it is regular at `omega = 0` (the static flexibility `L/EA`).
pub fn rod_field(length: f64, ea: f64, mass_per_length: f64, omega: f64) -> Matrix2<f64> {
    let b = omega * (mass_per_length / ea).sqrt();
    let bl = b * length;
    let c = bl.cos();
    let sc = sinc(bl);
    Matrix2::new(
        c,
        length * sc / ea,
        -mass_per_length * omega * omega * length * sc,
        c,
    )
}

/// Field matrix of a uniform shaft in torsional vibration (the couplings paper, Fig. 16), state
/// `{phi, Q}`: the rod matrix with `G J` and the polar mass moment per length `rho Ip`.
pub fn shaft_field(length: f64, gj: f64, inertia_per_length: f64, omega: f64) -> Matrix2<f64> {
    rod_field(length, gj, inertia_per_length, omega)
}

/// The functions `g0 = (cosh z + cos z)/2`, `g1 = (sinh z + sin z)/(2z)`,
/// `g2 = (cosh z - cos z)/(2 z^2)`, `g3 = (sinh z - sin z)/(2 z^3)`, `g4 = (g0 - 1)/z^4` of
/// `z = alpha L` (the couplings paper's Fig. 17 `A3, A1, A4, A2` divided by powers of `alpha L`; `g4`
/// integrates the distributed load), by their series `sum z^(4k)/(4k + j)!` for `z < 1`
/// (no cancellation) and the closed forms above.
pub fn krylov(z: f64) -> [f64; 5] {
    if z < 1.0 {
        let z4 = z.powi(4);
        let mut g = [0.0; 5];
        for (j, gj) in g.iter_mut().enumerate() {
            // term_k = z4^k / (4k + j)!
            let mut term = 1.0 / [1.0, 1.0, 2.0, 6.0, 24.0][j];
            let mut s = term;
            for k in 1..8 {
                let n = 4 * k + j;
                term *= z4 / ((n - 3) * (n - 2) * (n - 1) * n) as f64;
                s += term;
            }
            *gj = s;
        }
        g
    } else {
        let (sh, ch) = (z.sinh(), z.cosh());
        let (s, c) = z.sin_cos();
        let g0 = 0.5 * (ch + c);
        [
            g0,
            0.5 * (sh + s) / z,
            0.5 * (ch - c) / (z * z),
            0.5 * (sh - s) / (z * z * z),
            (g0 - 1.0) / z.powi(4),
        ]
    }
}

/// Field matrix of a uniform Euler-Bernoulli beam (the couplings paper, Fig. 17), state
/// `{w, theta, M, V}`, `alpha^4 = mu omega^2 / EI`. Closed form through [`krylov`]; at
/// `omega = 0` it is the exact static cubic.
pub fn euler_bernoulli_field(
    length: f64,
    ei: f64,
    mass_per_length: f64,
    omega: f64,
) -> Matrix4<f64> {
    let a4 = mass_per_length * omega * omega / ei;
    let z = a4.sqrt().sqrt() * length;
    let [g0, g1, g2, g3, _] = krylov(z);
    let l = length;
    let (l2, l3) = (l * l, l * l * l);
    Matrix4::new(
        g0,
        l * g1,
        l2 * g2 / ei,
        l3 * g3 / ei,
        a4 * l3 * g3,
        g0,
        l * g1 / ei,
        l2 * g2 / ei,
        ei * a4 * l2 * g2,
        ei * a4 * l3 * g3,
        g0,
        l * g1,
        ei * a4 * l * g1,
        ei * a4 * l2 * g2,
        a4 * l3 * g3,
        g0,
    )
}

/// Particular state `{w, theta, M, V}` at the end of an Euler-Bernoulli field of length `L`
/// under a uniform load `q` (N/m, +w) starting from a zero state:
/// `q [L^4 g4/EI, L^3 g3/EI, L^2 g2, L g1]` (the integral of the V column of Fig. 17).
pub fn euler_bernoulli_load(
    length: f64,
    ei: f64,
    mass_per_length: f64,
    omega: f64,
    q: f64,
) -> [f64; 4] {
    let a4 = mass_per_length * omega * omega / ei;
    let z = a4.sqrt().sqrt() * length;
    let [_, g1, g2, g3, g4] = krylov(z);
    let l = length;
    [
        q * l.powi(4) * g4 / ei,
        q * l.powi(3) * g3 / ei,
        q * l * l * g2,
        q * l * g1,
    ]
}

/// System matrix `A` of `s' = A s` for a Timoshenko beam (state `{w, psi, M, V}`):
/// `w' = psi - V/(kGA)`, `psi' = M/EI`, `M' = V - rho I omega^2 psi`, `V' = mu omega^2 w`,
/// from the Euler-Lagrange equations of `U = 1/2 int EI psi'^2 + kGA (w' - psi)^2` and
/// `T = 1/2 int mu w_t^2 + rho I psi_t^2` with `V = -kGA (w' - psi)`. `shear_stiffness`
/// `None` is the Euler-Bernoulli (Rayleigh, with rotary inertia) limit.
pub fn timoshenko_system(
    ei: f64,
    mass_per_length: f64,
    shear_stiffness: Option<f64>,
    rotary_inertia_per_length: f64,
    omega: f64,
) -> Matrix4<f64> {
    let w2 = omega * omega;
    let inv_kga = shear_stiffness.map_or(0.0, |k| 1.0 / k);
    Matrix4::new(
        0.0,
        1.0,
        0.0,
        -inv_kga,
        0.0,
        0.0,
        1.0 / ei,
        0.0,
        0.0,
        -rotary_inertia_per_length * w2,
        0.0,
        1.0,
        mass_per_length * w2,
        0.0,
        0.0,
        0.0,
    )
}

/// Field matrix of a uniform Timoshenko beam, `exp(A L)` of [`timoshenko_system`].
pub fn timoshenko_field(
    length: f64,
    ei: f64,
    mass_per_length: f64,
    shear_stiffness: Option<f64>,
    rotary_inertia_per_length: f64,
    omega: f64,
) -> Matrix4<f64> {
    (timoshenko_system(
        ei,
        mass_per_length,
        shear_stiffness,
        rotary_inertia_per_length,
        omega,
    ) * length)
        .exp()
}

/// Point matrix `P = I + D` (the couplings paper, eq. 6) of a lumped mass `m` in axial vibration
/// (Fig. 18), or of a polar inertia in torsion (Fig. 19): `D = [[0, 0], [-omega^2 m, 0]]`.
pub fn mass_point(m: f64, omega: f64) -> Matrix2<C64> {
    Matrix2::new(
        C64::new(1.0, 0.0),
        C64::new(0.0, 0.0),
        C64::new(-omega * omega * m, 0.0),
        C64::new(1.0, 0.0),
    )
}

/// Point matrix of an in-line (series) spring-damper of complex stiffness `k*` (Figs.
/// 18-19; a damper `c` alone has `k* = i omega c`): `D = [[0, 1/k*], [0, 0]]`.
pub fn series_point(k: C64) -> Matrix2<C64> {
    Matrix2::new(
        C64::new(1.0, 0.0),
        C64::new(1.0, 0.0) / k,
        C64::new(0.0, 0.0),
        C64::new(1.0, 0.0),
    )
}

/// Point matrix of a spring-damper to ground of complex stiffness `k*`:
/// `D = [[0, 0], [k*, 0]]`.
pub fn ground_point(k: C64) -> Matrix2<C64> {
    Matrix2::new(
        C64::new(1.0, 0.0),
        C64::new(0.0, 0.0),
        k,
        C64::new(1.0, 0.0),
    )
}

/// Point matrix of a moment release with a lumped bending spring `K` (the couplings paper, Fig. 20):
/// `theta+ = theta- + M / K`, i.e. `D[theta, M] = 1/K`.
pub fn hinge_point(k: C64) -> Matrix4<C64> {
    let mut p = Matrix4::identity();
    p[(1, 2)] = C64::new(1.0, 0.0) / k;
    p
}
