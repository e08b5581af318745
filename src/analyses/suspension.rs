//! Resilient suspension of a rigid body on cylindrical isolators (the reduction-gear paper:
//! M. Codda, P. Fanghella, R. Iaccarino, "Optimal synthesis of an elastic suspension system
//! for a marine reduction gear by multibody modelling", section 6).
//!
//! Two levels:
//! - **general**: any number of [`Isolator`]s at any positions and axis orientations under a
//!   rigid body of given mass and full inertia tensor; the coupled 6x6 stiffness and damping
//!   about the centre of mass, undamped modes (generalized eigenproblem `K phi = w^2 M phi`)
//!   and damped complex modes (state space);
//! - **the paper's layout**: the 8-variable [`SuspensionDesign`] (`K_a, K_r, x_A, y_A, z_A,
//!   x_B, y_B, z_B`) with its Table 2 bounds, the closed-form stiffness totals of eq. 1, the
//!   six uncoupled frequencies, and the Table 3 designs.
//!
//! Frame: body frame at the centre of mass (CM), axes parallel to the global frame of
//! `reference-gearbox.md` (x along the shaft line, z up). Coordinates of the 6x6 matrices:
//! `[ux, uy, uz, rx, ry, rz]` (CM translation, small rotations).
//!
//! ```
//! use driveline::analyses::suspension::{SuspensionDesign, RigidBodyInertia, undamped_modes};
//! let d = SuspensionDesign::table3_iteration0();
//! let k = d.stiffness_totals();                       // the paper's eq. 1
//! let iso = d.isolators(1e-3).unwrap();               // D = 1e-3 s * K
//! let kk = driveline::analyses::suspension::stiffness_matrix(&iso);
//! assert!((kk[(3, 3)] - k[3]).abs() < 1e-6 * k[3]);    // eq. 1 is the diagonal
//! let body = RigidBodyInertia::diagonal(86_000.0, [3.16e3, 1.0e5, 1.0e5]).unwrap();
//! let modes = undamped_modes(&iso, &body).unwrap();
//! assert_eq!(modes.len(), 6);
//! ```

use nalgebra::{Complex, Matrix3, Matrix6, SMatrix, Vector3, Vector6};
use std::f64::consts::PI;

/// Errors of the suspension analyses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SuspensionError {
    /// An isolator input is invalid.
    #[error("invalid isolator {index}: {why}")]
    InvalidIsolator {
        /// position in the list
        index: usize,
        /// what is wrong
        why: IsolatorProblem,
    },
    /// The mass or inertia is invalid (not finite, not positive definite).
    #[error("invalid rigid-body inertia: {0}")]
    InvalidInertia(InertiaProblem),
    /// A design variable is outside the paper's Table 2 bounds.
    #[error(
        "design variable {name} = {value} is outside [{min}, {max}] (the reduction-gear paper, Table 2)"
    )]
    OutOfBounds {
        /// variable name
        name: &'static str,
        /// its value
        value: f64,
        /// lower bound
        min: f64,
        /// upper bound
        max: f64,
    },
    /// A design vector has non-finite entries.
    #[error("invalid design: non-finite design vector {design:?}")]
    InvalidDesign {
        /// the design vector `[K_a, K_r, x_A, y_A, z_A, x_B, y_B, z_B]`
        design: [f64; 8],
    },
    /// The eigenvalue solver failed.
    #[error("eigenvalue problem failed: {problem}")]
    Eigen {
        /// what failed
        problem: &'static str,
    },
}

/// What is wrong with an isolator.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IsolatorProblem {
    /// The position or the axis has a non-finite component.
    #[error("position and axis must be finite")]
    NotFinite,
    /// The axis is not a unit vector.
    #[error("axis must be a unit vector (norm {norm})")]
    Axis {
        /// the axis' norm
        norm: f64,
    },
    /// A stiffness or damping is negative or not finite.
    #[error("{what} must be finite and >= 0, got {value}")]
    Coefficient {
        /// `k_axial`, `k_radial`, `c_axial` or `c_radial`
        what: &'static str,
        /// its value
        value: f64,
    },
}

/// What is wrong with a rigid body's mass or inertia.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InertiaProblem {
    /// The mass is not finite and positive.
    #[error("mass must be finite and positive, got {mass}")]
    Mass {
        /// the mass, kg
        mass: f64,
    },
    /// The inertia tensor has a non-finite entry or is not symmetric.
    #[error("inertia must be finite and symmetric")]
    NotSymmetric,
    /// The inertia tensor is not positive definite.
    #[error("inertia must be positive definite")]
    NotPositiveDefinite,
    /// The 6x6 mass matrix has no Cholesky factor.
    #[error("mass matrix not positive definite")]
    MassMatrix,
    /// The 6x6 mass matrix cannot be inverted.
    #[error("singular mass matrix")]
    SingularMassMatrix,
    /// A mass or principal inertia of the uncoupled frequencies is not finite and positive.
    #[error("mass and inertias must be finite and positive, got {values:?}")]
    Uncoupled {
        /// `[m, m, m, Jxx, Jyy, Jzz]`
        values: [f64; 6],
    },
}

/// A cylindrical isolator between ground and the body: axial stiffness along its axis,
/// radial stiffness in the two perpendicular directions (the reduction-gear paper, section 6).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Isolator {
    /// attachment point relative to the body's CM, m
    pub position: [f64; 3],
    /// unit axis direction
    pub axis: [f64; 3],
    /// axial stiffness K_a, N/m
    pub k_axial: f64,
    /// radial stiffness K_r, N/m
    pub k_radial: f64,
    /// axial damping D_a, N s/m
    pub c_axial: f64,
    /// radial damping D_r, N s/m
    pub c_radial: f64,
}

impl Isolator {
    /// An isolator with damping `D = damping_time * K` (axial and radial alike;
    /// `reference-gearbox.md` uses 1e-3 s). The axis is normalised.
    pub fn new(
        position: [f64; 3],
        axis: [f64; 3],
        k_axial: f64,
        k_radial: f64,
        damping_time: f64,
    ) -> Result<Self, SuspensionError> {
        let n = Vector3::from(axis).norm();
        let iso = Isolator {
            position,
            axis: if n > 0.0 {
                [axis[0] / n, axis[1] / n, axis[2] / n]
            } else {
                axis
            },
            k_axial,
            k_radial,
            c_axial: damping_time * k_axial,
            c_radial: damping_time * k_radial,
        };
        iso.validate(0)?;
        Ok(iso)
    }

    fn validate(&self, index: usize) -> Result<(), SuspensionError> {
        let bad = |why: IsolatorProblem| SuspensionError::InvalidIsolator { index, why };
        if self
            .position
            .iter()
            .chain(&self.axis)
            .any(|v| !v.is_finite())
        {
            return Err(bad(IsolatorProblem::NotFinite));
        }
        let n = Vector3::from(self.axis).norm();
        if (n - 1.0).abs() > 1e-9 {
            return Err(bad(IsolatorProblem::Axis { norm: n }));
        }
        for (name, v) in [
            ("k_axial", self.k_axial),
            ("k_radial", self.k_radial),
            ("c_axial", self.c_axial),
            ("c_radial", self.c_radial),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(IsolatorProblem::Coefficient {
                    what: name,
                    value: v,
                }));
            }
        }
        Ok(())
    }

    /// 3x3 translational stiffness in the body frame: `K_r I + (K_a - K_r) a a^T`.
    pub fn stiffness3(&self) -> Matrix3<f64> {
        cylindrical(self.axis, self.k_axial, self.k_radial)
    }

    /// 3x3 translational damping in the body frame.
    pub fn damping3(&self) -> Matrix3<f64> {
        cylindrical(self.axis, self.c_axial, self.c_radial)
    }

    /// 6x6 stiffness about the CM: `T^T K3 T`, `T = [I, -[p]x]` (the attachment point moves
    /// by `u + theta x p` for a CM translation `u` and small rotation `theta`).
    pub fn stiffness6(&self) -> Matrix6<f64> {
        to_cm(&self.stiffness3(), self.position)
    }

    /// 6x6 damping about the CM.
    pub fn damping6(&self) -> Matrix6<f64> {
        to_cm(&self.damping3(), self.position)
    }
}

fn cylindrical(axis: [f64; 3], ka: f64, kr: f64) -> Matrix3<f64> {
    let a = Vector3::from(axis);
    Matrix3::identity() * kr + a * a.transpose() * (ka - kr)
}

fn to_cm(k3: &Matrix3<f64>, p: [f64; 3]) -> Matrix6<f64> {
    let px = Vector3::from(p).cross_matrix();
    let mut t = SMatrix::<f64, 3, 6>::zeros();
    t.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-px));
    let k = t.transpose() * k3 * t;
    0.5 * (k + k.transpose())
}

/// Coupled 6x6 stiffness about the CM of a set of isolators (sum of [`Isolator::stiffness6`]).
pub fn stiffness_matrix(isolators: &[Isolator]) -> Matrix6<f64> {
    isolators.iter().map(Isolator::stiffness6).sum()
}

/// Coupled 6x6 damping about the CM.
pub fn damping_matrix(isolators: &[Isolator]) -> Matrix6<f64> {
    isolators.iter().map(Isolator::damping6).sum()
}

/// Mass and inertia tensor about the CM of a rigid body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBodyInertia {
    /// mass, kg
    pub mass: f64,
    /// inertia tensor about the CM in the body frame, kg m^2 (full, symmetric)
    pub inertia: Matrix3<f64>,
}

impl RigidBodyInertia {
    /// Validates: positive finite mass, symmetric positive-definite inertia.
    pub fn new(mass: f64, inertia: Matrix3<f64>) -> Result<Self, SuspensionError> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(SuspensionError::InvalidInertia(InertiaProblem::Mass {
                mass,
            }));
        }
        if inertia.iter().any(|v| !v.is_finite())
            || (inertia - inertia.transpose()).abs().max() > 1e-9 * inertia.abs().max()
        {
            return Err(SuspensionError::InvalidInertia(
                InertiaProblem::NotSymmetric,
            ));
        }
        if inertia.cholesky().is_none() {
            return Err(SuspensionError::InvalidInertia(
                InertiaProblem::NotPositiveDefinite,
            ));
        }
        Ok(Self { mass, inertia })
    }

    /// Principal-axis body: `diag(Jxx, Jyy, Jzz)`.
    pub fn diagonal(mass: f64, j: [f64; 3]) -> Result<Self, SuspensionError> {
        Self::new(mass, Matrix3::from_diagonal(&Vector3::from(j)))
    }

    /// 6x6 rigid-body mass matrix about the CM: `diag(m I, J)`.
    pub fn mass_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        m
    }
}

/// An undamped mode of the suspended body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// natural frequency, Hz
    pub frequency_hz: f64,
    /// mass-normalised shape `[ux, uy, uz, rx, ry, rz]` (`phi^T M phi = 1`)
    pub shape: Vector6<f64>,
}

/// A damped (complex) mode: one of each conjugate pair (`Im(lambda) >= 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    /// eigenvalue `lambda` of the first-order system, 1/s
    pub eigenvalue: Complex<f64>,
    /// `|lambda| / 2 pi`, Hz (the undamped natural frequency for viscous modal damping)
    pub natural_frequency_hz: f64,
    /// `Im(lambda) / 2 pi`, Hz
    pub damped_frequency_hz: f64,
    /// `-Re(lambda) / |lambda|` (1 for a real, overdamped eigenvalue)
    pub damping_ratio: f64,
    /// displacement part of the eigenvector, scaled so its largest entry is 1
    pub shape: [Complex<f64>; 6],
}

fn check_all(isolators: &[Isolator]) -> Result<(), SuspensionError> {
    isolators
        .iter()
        .enumerate()
        .try_for_each(|(i, iso)| iso.validate(i))
}

/// Undamped modes, ascending: `K phi = w^2 M phi` by Cholesky of M (`M = L L^T`) and the
/// symmetric eigenproblem of `L^-1 K L^-T`. A zero frequency means a mechanism (a direction
/// the isolators do not restrain).
pub fn undamped_modes(
    isolators: &[Isolator],
    body: &RigidBodyInertia,
) -> Result<Vec<Mode>, SuspensionError> {
    check_all(isolators)?;
    let k = stiffness_matrix(isolators);
    let m = body.mass_matrix();
    let l = m
        .cholesky()
        .ok_or(SuspensionError::InvalidInertia(InertiaProblem::MassMatrix))?
        .l();
    let linv = l.try_inverse().ok_or(SuspensionError::Eigen {
        problem: "singular Cholesky factor",
    })?;
    let a = linv * k * linv.transpose();
    let a = 0.5 * (a + a.transpose());
    let eig = a.symmetric_eigen();
    let mut modes: Vec<Mode> = (0..6)
        .map(|i| {
            let w2 = eig.eigenvalues[i].max(0.0);
            let shape = linv.transpose() * eig.eigenvectors.column(i);
            Mode {
                frequency_hz: w2.sqrt() / (2.0 * PI),
                shape,
            }
        })
        .collect();
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(modes)
}

/// Damped complex modes from the first-order form `x' = [[0, I], [-M^-1 K, -M^-1 C]] x`,
/// sorted by natural frequency; one entry per conjugate pair and one per real eigenvalue.
pub fn damped_modes(
    isolators: &[Isolator],
    body: &RigidBodyInertia,
) -> Result<Vec<DampedMode>, SuspensionError> {
    check_all(isolators)?;
    let k = stiffness_matrix(isolators);
    let c = damping_matrix(isolators);
    let minv = body
        .mass_matrix()
        .try_inverse()
        .ok_or(SuspensionError::InvalidInertia(
            InertiaProblem::SingularMassMatrix,
        ))?;
    let mk = minv * k;
    let mc = minv * c;
    let a = faer::Mat::<f64>::from_fn(12, 12, |i, j| match (i < 6, j < 6) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - 6 == i)),
        (false, true) => -mk[(i - 6, j)],
        (false, false) => -mc[(i - 6, j - 6)],
    });
    let evd = a.eigen().map_err(|_| SuspensionError::Eigen {
        problem: "the state-space eigen decomposition did not converge",
    })?;
    let (s, u) = (evd.S(), evd.U());
    let scale = a.norm_max().max(1.0);
    let mut out = Vec::new();
    for i in 0..12 {
        let lam = Complex::new(s[i].re, s[i].im);
        if lam.im < -1e-12 * scale {
            continue; // keep one of each conjugate pair
        }
        let mut shape = [Complex::new(0.0, 0.0); 6];
        for (r, v) in shape.iter_mut().enumerate() {
            *v = Complex::new(u[(r, i)].re, u[(r, i)].im);
        }
        let big = shape
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(Complex::new(1.0, 0.0));
        if big.norm() > 0.0 {
            for v in shape.iter_mut() {
                *v /= big;
            }
        }
        let mag = lam.norm();
        out.push(DampedMode {
            eigenvalue: lam,
            natural_frequency_hz: mag / (2.0 * PI),
            damped_frequency_hz: lam.im.max(0.0) / (2.0 * PI),
            damping_ratio: if mag > 0.0 { -lam.re / mag } else { 0.0 },
            shape,
        });
    }
    out.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Ok(out)
}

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

/// Damping time of the isolators in `reference-gearbox.md`: `D = 1e-3 s * K`.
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
/// Note: this is about 1/100 of the J_xx of the `reference-gearbox.md` bodies about the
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
