//! The reduction-gear paper's isolator layout: the 8 design variables with their Table 2
//! bounds, the closed-form stiffness totals of eq. 1, the uncoupled frequencies and the
//! Table 3 designs.

use super::error::{InertiaProblem, SuspensionError};
use super::isolator::Isolator;
use std::f64::consts::PI;

/// The paper's 8 design variables (the reduction-gear paper, section 6, Table 2): stiffnesses in N/m,
/// positions in m relative to the gearbox CM.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SuspensionDesign {
    /// axial stiffness of every isolator, N/m
    pub k_a: f64,
    /// radial stiffness of every isolator, N/m
    pub k_r: f64,
    /// group A (six vertical isolators): at `(+/-x_A, +/-y_A, z_A)` and `(0, +/-y_A, z_A)`
    pub x_a: f64,
    /// see `x_a`
    pub y_a: f64,
    /// see `x_a`
    pub z_a: f64,
    /// group B (two longitudinal isolators, axis x): at `(x_B, +/-y_B, z_B)`
    pub x_b: f64,
    /// see `x_b`
    pub y_b: f64,
    /// see `x_b`
    pub z_b: f64,
}

/// Names of the design variables in [`SuspensionDesign::to_array`] order.
pub const DESIGN_VARIABLES: [&str; 8] = ["K_a", "K_r", "x_A", "y_A", "z_A", "x_B", "y_B", "z_B"];

/// The reduction-gear paper's Table 2 bounds `(min, max)` in [`SuspensionDesign::to_array`]
/// order (SI).
pub const DESIGN_BOUNDS: [(f64, f64); 8] = [
    (1e7, 1e10),
    (1e5, 1e9),
    (1.4, 2.0),
    (1.5, 2.7),
    (-1.2, 1.0),
    (1.0, 1.5),
    (0.5, 0.9),
    (0.5, 1.3),
];

/// Damping time of the isolators in `docs/reference-gearbox.md`: `D = 1e-3 s * K`.
pub const REFERENCE_DAMPING_TIME: f64 = 1e-3;

/// The reduction-gear paper's Table 3: the published f_RX (Hz) at iterations 0 and 5.
pub const TABLE3_F_RX_HZ: [f64; 2] = [147.8, 86.2];

impl SuspensionDesign {
    /// `[K_a, K_r, x_A, y_A, z_A, x_B, y_B, z_B]`.
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.k_a, self.k_r, self.x_a, self.y_a, self.z_a, self.x_b, self.y_b, self.z_b,
        ]
    }

    /// From `[K_a, K_r, x_A, y_A, z_A, x_B, y_B, z_B]`; errors on non-finite entries.
    pub fn from_array(v: [f64; 8]) -> Result<Self, SuspensionError> {
        if v.iter().any(|x| !x.is_finite()) {
            return Err(SuspensionError::InvalidDesign { design: v });
        }
        Ok(Self {
            k_a: v[0],
            k_r: v[1],
            x_a: v[2],
            y_a: v[3],
            z_a: v[4],
            x_b: v[5],
            y_b: v[6],
            z_b: v[7],
        })
    }

    /// Checks the Table 2 bounds.
    pub fn check_bounds(&self) -> Result<(), SuspensionError> {
        for ((name, (lo, hi)), v) in DESIGN_VARIABLES
            .iter()
            .zip(DESIGN_BOUNDS)
            .zip(self.to_array())
        {
            if !(v >= lo && v <= hi) {
                return Err(SuspensionError::OutOfBounds {
                    name,
                    value: v,
                    min: lo,
                    max: hi,
                });
            }
        }
        Ok(())
    }

    /// The reduction-gear paper's Table 3, iteration 0 (the starting design).
    pub fn table3_iteration0() -> Self {
        Self {
            k_a: 1.00e8,
            k_r: 1.00e7,
            x_a: 1.7,
            y_a: 2.1108,
            z_a: 0.7,
            x_b: 1.3,
            y_b: 0.84115,
            z_b: 0.7,
        }
    }

    /// The reduction-gear paper's Table 3, iteration 5 (the optimum).
    pub fn table3_iteration5() -> Self {
        Self {
            k_a: 4.65e7,
            k_r: 2.65e6,
            x_a: 1.774,
            y_a: 1.81,
            z_a: 0.6805,
            x_b: 1.3032,
            y_b: 0.85037,
            z_b: 0.73587,
        }
    }

    /// The eight isolators: six vertical (axis z) at `(+/-x_A, +/-y_A, z_A)`,
    /// `(0, +/-y_A, z_A)`, two longitudinal (axis x) at `(x_B, +/-y_B, z_B)`, all with
    /// `D = damping_time * K`.
    pub fn isolators(&self, damping_time: f64) -> Result<Vec<Isolator>, SuspensionError> {
        let mut v = Vec::with_capacity(8);
        for x in [self.x_a, 0.0, -self.x_a] {
            for y in [self.y_a, -self.y_a] {
                v.push(Isolator::new(
                    [x, y, self.z_a],
                    [0.0, 0.0, 1.0],
                    self.k_a,
                    self.k_r,
                    damping_time,
                )?);
            }
        }
        for y in [self.y_b, -self.y_b] {
            v.push(Isolator::new(
                [self.x_b, y, self.z_b],
                [1.0, 0.0, 0.0],
                self.k_a,
                self.k_r,
                damping_time,
            )?);
        }
        Ok(v)
    }

    /// The reduction-gear paper's eq. 1: `[K_totX, K_totY, K_totZ, K_totRX, K_totRY, K_totRZ]` (N/m, N m/rad).
    /// These are exactly the diagonal of [`stiffness_matrix`] for this layout (checked in
    /// `tests/suspension_*.rs`, to round-off over 200 random designs), so the layout is as
    /// described. The layout also has off-diagonal couplings that eq. 1 leaves out:
    /// x-ry (`6 K_r z_A + 2 K_a z_B`) and y-rx (`-(6 z_A + 2 z_B) K_r`) through the heights,
    /// y-rz (`2 K_r x_B`), z-ry (`-2 K_r x_B`) and rx-rz (`-2 K_r x_B z_B`) through the
    /// one-sided group B; the coupled modes of [`undamped_modes`] include them.
    pub fn stiffness_totals(&self) -> [f64; 6] {
        let (ka, kr) = (self.k_a, self.k_r);
        let (xa, ya, za, xb, yb, zb) = (self.x_a, self.y_a, self.z_a, self.x_b, self.y_b, self.z_b);
        [
            6.0 * kr + 2.0 * ka,
            8.0 * kr,
            6.0 * ka + 2.0 * kr,
            6.0 * ya * ya * ka + 2.0 * (3.0 * za * za + yb * yb + zb * zb) * kr,
            2.0 * (2.0 * xa * xa + zb * zb) * ka + 2.0 * (3.0 * za * za + xb * xb) * kr,
            2.0 * yb * yb * ka + 2.0 * (2.0 * xa * xa + 3.0 * ya * ya + xb * xb) * kr,
        ]
    }

    /// The reduction-gear paper's six uncoupled frequencies (Hz) `[f_X, f_Y, f_Z, f_RX, f_RY, f_RZ]`:
    /// `f = sqrt(K_tot / M) / 2 pi` with `M` and the diagonal inertias `[Jxx, Jyy, Jzz]`.
    pub fn uncoupled_frequencies(
        &self,
        mass: f64,
        inertia_diagonal: [f64; 3],
    ) -> Result<[f64; 6], SuspensionError> {
        let m = [
            mass,
            mass,
            mass,
            inertia_diagonal[0],
            inertia_diagonal[1],
            inertia_diagonal[2],
        ];
        if m.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(SuspensionError::InvalidInertia(InertiaProblem::Uncoupled {
                values: m,
            }));
        }
        let k = self.stiffness_totals();
        Ok(std::array::from_fn(|i| (k[i] / m[i]).sqrt() / (2.0 * PI)))
    }

    /// The reduction-gear paper's Table 2 objective: `max(f_X, f_Y, f_Z, f_RX, f_RY, f_RZ)`
    /// of the uncoupled frequencies (Hz), to be minimised.
    pub fn objective(&self, mass: f64, inertia_diagonal: [f64; 3]) -> Result<f64, SuspensionError> {
        Ok(self
            .uncoupled_frequencies(mass, inertia_diagonal)?
            .into_iter()
            .fold(0.0, f64::max))
    }
}

/// The one J_xx (kg m^2) consistent with both Table 3 rows: each row implies
/// `J_i = K_totRX,i / (2 pi f_RX,i)^2`; the least-squares fit of `ln f` over the two rows
/// is the geometric mean of the `J_i` (3162.8 kg m^2; the rows alone give 3161.7 and 3163.9).
///
/// Note: this is about 1/100 of the J_xx of the `docs/reference-gearbox.md` bodies about the
/// case CM (about 3.4e5 kg m^2, the case alone 1.6e5), i.e. a radius of gyration of 0.19 m
/// for an 86 t gearbox. A scenario with the reference inertias therefore gives f_RX near
/// 14 Hz at iteration 0, not 147.8 Hz; the paper's frequencies are reproduced only with
/// this backed-out J_xx.
pub fn table3_jxx() -> f64 {
    let rows = [
        SuspensionDesign::table3_iteration0(),
        SuspensionDesign::table3_iteration5(),
    ];
    let ln_mean = rows
        .iter()
        .zip(TABLE3_F_RX_HZ)
        .map(|(d, f)| (d.stiffness_totals()[3] / (2.0 * PI * f).powi(2)).ln())
        .sum::<f64>()
        / 2.0;
    ln_mean.exp()
}
