//! The modal model of a torsional chain with an in-line coupling, and what is computed on
//! it: the receptance from an end torque to the twist across the coupling, the forced
//! response to a harmonic torque in closed form (modal damping, frequency domain) and by
//! time integration with the metrics RMS, PPV and FFA, and the impact test (impulse and
//! FFT peak picking). The reference UUV shaft's model and studies are in
//! [`crate::reference::uuv_study`].
//!
//! A finite-element chain has tridiagonal K and M: the eigenpairs come from Sturm-count
//! bisection and inverse iteration on the pencil (deterministic, single-threaded, every
//! mode), which keeps the parallel sweeps bitwise reproducible.
//!
//! ```
//! use driveline::analyses::torsional::{ChainDofs, ModalModel, TridiagonalPencil};
//! // a disk on a shaft of 1e4 N m/rad to ground, a coupling of 500 N m/rad, a second disk
//! let (ks, kc) = (1.0e4, 500.0);
//! let pencil = TridiagonalPencil {
//!     k_diag: vec![ks + kc, kc],
//!     k_off: vec![-kc],
//!     m_diag: vec![2e-3, 1e-3],
//!     m_off: vec![0.0],
//! };
//! let dofs = ChainDofs { drive_hub: 0, stern_hub: 1, end: 1 };
//! let modal = ModalModel::from_pencil(&pencil, dofs, kc, 0.0, 0.02).unwrap(); // lumped: no mesh
//! assert_eq!(modal.omega.len(), 2);
//! // quasi-static twist across the coupling under 1 N m at the end: 1/k
//! let h = modal.coupling_receptance(0.0);
//! assert!((h.re * kc - 1.0).abs() < 1e-9);
//! ```

use crate::analyses::signals;
use crate::analyses::signals::{ImpulseOptions, SignalError};
use crate::analyses::tmm::{C64, TmmError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Errors of the torsional studies.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TorsionalError {
    /// An input is out of range.
    #[error("torsional study: {0}")]
    InvalidInput(String),
    /// The eigen solution failed.
    #[error("torsional eigen solution: {0}")]
    Eigen(String),
    /// A transfer-matrix analysis failed.
    #[error(transparent)]
    Tmm(#[from] TmmError),
    /// A signal metric failed.
    #[error(transparent)]
    Signal(#[from] SignalError),
}

/// A symmetric tridiagonal pencil `(K, M)` (a torsional or axial chain) with positive
/// definite `M`.
#[derive(Debug, Clone, PartialEq)]
pub struct TridiagonalPencil {
    /// K diagonal
    pub k_diag: Vec<f64>,
    /// K sub-diagonal
    pub k_off: Vec<f64>,
    /// M diagonal
    pub m_diag: Vec<f64>,
    /// M sub-diagonal
    pub m_off: Vec<f64>,
}

impl TridiagonalPencil {
    /// Number of eigenvalues of `(K, M)` below `lambda`: negative pivots of the `LDL^T` of
    /// `K - lambda M` (Sylvester's law of inertia).
    pub fn count_below(&self, lambda: f64) -> usize {
        let n = self.k_diag.len();
        let mut count = 0;
        let mut d = 0.0f64;
        for i in 0..n {
            let a = self.k_diag[i] - lambda * self.m_diag[i];
            d = if i == 0 {
                a
            } else {
                let b = self.k_off[i - 1] - lambda * self.m_off[i - 1];
                let prev = if d == 0.0 {
                    f64::EPSILON * a.abs().max(1.0)
                } else {
                    d
                };
                a - b * b / prev
            };
            if d < 0.0 {
                count += 1;
            }
        }
        count
    }

    /// Upper bound of the spectrum (Gershgorin on K over a lower bound of M).
    fn lambda_max(&self) -> f64 {
        let n = self.k_diag.len();
        let (mut kmax, mut mmin) = (0.0f64, f64::INFINITY);
        for i in 0..n {
            let ko = |j: usize| self.k_off.get(j).map_or(0.0, |v| v.abs());
            let mo = |j: usize| self.m_off.get(j).map_or(0.0, |v| v.abs());
            let (kl, ml) = if i > 0 {
                (ko(i - 1), mo(i - 1))
            } else {
                (0.0, 0.0)
            };
            kmax = kmax.max(self.k_diag[i] + kl + ko(i));
            mmin = mmin.min(self.m_diag[i] - ml - mo(i));
        }
        kmax / mmin
    }

    /// Every eigenpair, ascending, mass-normalised (`x^T M x = 1`): eigenvalues by
    /// bisection to round-off, eigenvectors by inverse iteration with a pivoted tridiagonal
    /// solve, M-orthogonalised within clusters (decoupled parts with equal frequencies).
    pub fn eigenpairs(&self) -> Result<(Vec<f64>, Vec<Vec<f64>>), TorsionalError> {
        let n = self.k_diag.len();
        if n == 0
            || self.k_off.len() + 1 != n
            || self.m_off.len() + 1 != n
            || self.m_diag.len() != n
        {
            return Err(TorsionalError::Eigen(
                "inconsistent tridiagonal sizes".into(),
            ));
        }
        if self
            .k_diag
            .iter()
            .chain(&self.k_off)
            .chain(&self.m_diag)
            .chain(&self.m_off)
            .any(|v| !v.is_finite())
        {
            return Err(TorsionalError::Eigen("non-finite matrix entry".into()));
        }
        let top = self.lambda_max();
        if !(top.is_finite() && top > 0.0) {
            return Err(TorsionalError::Eigen(
                "M is not diagonally dominant positive".into(),
            ));
        }
        if self.count_below(0.0) > 0 {
            return Err(TorsionalError::Eigen(
                "K is not positive semi-definite".into(),
            ));
        }
        // bisection on Sturm counts with shared brackets (every count tightens the
        // brackets of all later eigenvalues, as in LAPACK dstebz), to 1e-11 relative: the
        // Rayleigh quotient after inverse iteration restores full precision
        let mut lo = vec![0.0; n];
        let mut hi = vec![top * (1.0 + 1e-12); n];
        let mut lam = Vec::with_capacity(n);
        for i in 0..n {
            let (mut a, mut b) = (lo[i], hi[i]);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if m <= a || m >= b || b - a <= 1e-11 * b {
                    break;
                }
                let c = self.count_below(m);
                for j in i..n {
                    if j < c {
                        hi[j] = hi[j].min(m);
                    } else {
                        lo[j] = lo[j].max(m);
                    }
                }
                if c > i {
                    b = m;
                } else {
                    a = m;
                }
            }
            lam.push(0.5 * (a + b));
        }
        let mut vecs: Vec<Vec<f64>> = Vec::with_capacity(n);
        for i in 0..n {
            let mut x: Vec<f64> = (0..n)
                .map(|j| 1.0 + 0.37 * ((j * 7 + i * 3) % 11) as f64)
                .collect();
            for _ in 0..4 {
                let rhs = self.m_times(&x);
                x = self.solve_shifted(lam[i], &rhs);
                // M-orthogonalise against earlier members of the same cluster
                for j in (0..i).rev() {
                    if (lam[i] - lam[j]).abs() > 1e-7 * lam[i].abs().max(1e-300) {
                        break;
                    }
                    let c = dot(&self.m_times(&x), &vecs[j]);
                    for (xk, vk) in x.iter_mut().zip(&vecs[j]) {
                        *xk -= c * vk;
                    }
                }
                let nrm = dot(&self.m_times(&x), &x).sqrt();
                if !(nrm.is_finite() && nrm > 0.0) {
                    return Err(TorsionalError::Eigen(format!(
                        "inverse iteration failed at mode {i}"
                    )));
                }
                x.iter_mut().for_each(|v| *v /= nrm);
            }
            // the Rayleigh quotient is the eigenvalue to second order in the vector error
            let kx = self.k_times(&x);
            lam[i] = dot(&kx, &x);
            vecs.push(x);
        }
        Ok((lam, vecs))
    }

    fn m_times(&self, x: &[f64]) -> Vec<f64> {
        tri_mul(&self.m_diag, &self.m_off, x)
    }
    fn k_times(&self, x: &[f64]) -> Vec<f64> {
        tri_mul(&self.k_diag, &self.k_off, x)
    }

    /// Solve `(K - s M) y = r` by Gaussian elimination with partial pivoting (LAPACK
    /// `dgtsv`); an exactly singular pivot is replaced by round-off (inverse iteration).
    fn solve_shifted(&self, s: f64, r: &[f64]) -> Vec<f64> {
        let n = r.len();
        let mut d: Vec<f64> = (0..n)
            .map(|i| self.k_diag[i] - s * self.m_diag[i])
            .collect();
        let mut dl: Vec<f64> = (0..n - 1)
            .map(|i| self.k_off[i] - s * self.m_off[i])
            .collect();
        let mut du = dl.clone();
        let mut du2 = vec![0.0; n.saturating_sub(2)];
        let mut b = r.to_vec();
        let tiny = f64::EPSILON * d.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
        for i in 0..n - 1 {
            if d[i].abs() >= dl[i].abs() {
                if d[i] == 0.0 {
                    d[i] = tiny;
                }
                let f = dl[i] / d[i];
                d[i + 1] -= f * du[i];
                b[i + 1] -= f * b[i];
                dl[i] = 0.0;
            } else {
                // swap rows i and i + 1
                let f = d[i] / dl[i];
                d[i] = dl[i];
                let t = d[i + 1];
                d[i + 1] = du[i] - f * t;
                du[i] = t;
                if i + 1 < n - 1 {
                    dl[i] = du[i + 1];
                    du[i + 1] *= -f;
                    du2[i] = dl[i];
                    dl[i] = 0.0;
                }
                b.swap(i, i + 1);
                b[i + 1] -= f * b[i];
            }
        }
        if d[n - 1] == 0.0 {
            d[n - 1] = tiny;
        }
        let mut y = vec![0.0; n];
        y[n - 1] = b[n - 1] / d[n - 1];
        if n > 1 {
            y[n - 2] = (b[n - 2] - du[n - 2] * y[n - 1]) / d[n - 2];
        }
        for i in (0..n.saturating_sub(2)).rev() {
            y[i] = (b[i] - du[i] * y[i + 1] - du2[i] * y[i + 2]) / d[i];
        }
        y
    }
}

fn tri_mul(d: &[f64], o: &[f64], x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let mut s = d[i] * x[i];
            if i > 0 {
                s += o[i - 1] * x[i - 1];
            }
            if i + 1 < n {
                s += o[i] * x[i + 1];
            }
            s
        })
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Amplitude of the harmonic end torque of [`forced_closed_form`] and
/// [`forced_time_domain`] (N m): a unit torque, so the amplitudes are per N m.
pub const END_TORQUE: f64 = 1.0;

/// Where a modal model reports: the free-DOF indices on either side of the coupling and the
/// DOF where the excitation torque acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ChainDofs {
    /// the coupling's driving side
    pub drive_hub: usize,
    /// the coupling's driven side
    pub stern_hub: usize,
    /// where the excitation torque acts
    pub end: usize,
}

/// The modal model of a torsional chain with an in-line coupling: every mode of the FE with
/// the mode values at the two sides of the coupling and at the loaded end, and the modal
/// damping ratio.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModalModel {
    /// coupling stiffness (N m/rad)
    pub coupling_stiffness: f64,
    /// element length bound of the FE (m); 0 for a lumped model
    pub max_element_length: f64,
    /// natural circular frequencies (rad/s), ascending
    pub omega: Vec<f64>,
    /// mass-normalised mode values at the drive hub
    pub drive_hub: Vec<f64>,
    /// at the stern hub
    pub stern_hub: Vec<f64>,
    /// at the stern end (where the ripple torque acts)
    pub end: Vec<f64>,
    /// modal damping ratio of every mode
    pub zeta: f64,
}

impl ModalModel {
    /// Every mode of `pencil`, reported at `dofs`, with modal damping ratio `zeta`;
    /// `coupling_stiffness` (N m/rad) and `max_element_length` (m) describe the model the
    /// pencil came from (kept for the reports).
    pub fn from_pencil(
        pencil: &TridiagonalPencil,
        dofs: ChainDofs,
        coupling_stiffness: f64,
        max_element_length: f64,
        zeta: f64,
    ) -> Result<Self, TorsionalError> {
        let n = pencil.k_diag.len();
        if let Some(d) = [dofs.drive_hub, dofs.stern_hub, dofs.end]
            .into_iter()
            .find(|&d| d >= n)
        {
            return Err(TorsionalError::InvalidInput(format!(
                "DOF {d} is not in a chain of {n} DOFs"
            )));
        }
        if !(zeta.is_finite() && zeta >= 0.0) {
            return Err(TorsionalError::InvalidInput(format!(
                "modal damping ratio {zeta} must be finite and >= 0"
            )));
        }
        let (lam, vecs) = pencil.eigenpairs()?;
        Ok(Self {
            coupling_stiffness,
            max_element_length,
            omega: lam.iter().map(|l| l.max(0.0).sqrt()).collect(),
            drive_hub: vecs.iter().map(|v| v[dofs.drive_hub]).collect(),
            stern_hub: vecs.iter().map(|v| v[dofs.stern_hub]).collect(),
            end: vecs.iter().map(|v| v[dofs.end]).collect(),
            zeta,
        })
    }

    /// Natural frequencies (Hz).
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omega.iter().map(|w| w / (2.0 * PI)).collect()
    }

    /// Closed-form receptance from a unit end torque to the twist across the coupling,
    /// `sum_i (phi_i(stern hub) - phi_i(drive hub)) phi_i(end) / (w_i^2 - W^2 + 2 i zeta
    /// w_i W)` at `frequency_hz` (rad per N m).
    pub fn coupling_receptance(&self, frequency_hz: f64) -> C64 {
        let w = 2.0 * PI * frequency_hz;
        let mut h = C64::new(0.0, 0.0);
        for i in 0..self.omega.len() {
            let wi = self.omega[i];
            let num = (self.stern_hub[i] - self.drive_hub[i]) * self.end[i];
            h += C64::new(num, 0.0) / C64::new(wi * wi - w * w, 2.0 * self.zeta * wi * w);
        }
        h
    }

    /// Time history of the twist across the coupling (rad) by Newmark average-acceleration
    /// integration of the modal equations `q'' + 2 zeta w q' + w^2 q = phi(end) T(t)`.
    /// Modes above `cutoff` (rad/s) enter as their exact quasi-static part (mode
    /// acceleration: error of order `(W / cutoff)^2` of their small share). `initial_velocity`
    /// (rad/s per unit modal mass) sets an impulse start (`phi(end) * impulse`).
    fn integrate(
        &self,
        torque: &dyn Fn(f64) -> f64,
        impulse: f64,
        dt: f64,
        steps: usize,
        cutoff: f64,
        record_from: usize,
    ) -> Vec<f64> {
        let kept: Vec<usize> = (0..self.omega.len())
            .filter(|&i| self.omega[i] <= cutoff)
            .collect();
        let residual: f64 = (0..self.omega.len())
            .filter(|&i| self.omega[i] > cutoff)
            .map(|i| {
                (self.stern_hub[i] - self.drive_hub[i]) * self.end[i]
                    / (self.omega[i] * self.omega[i])
            })
            .sum();
        let out_w: Vec<f64> = kept
            .iter()
            .map(|&i| self.stern_hub[i] - self.drive_hub[i])
            .collect();
        let nk = kept.len();
        let mut q = vec![0.0; nk];
        let mut v: Vec<f64> = kept.iter().map(|&i| self.end[i] * impulse).collect();
        let f0 = torque(0.0);
        let mut a: Vec<f64> = (0..nk)
            .map(|j| {
                let i = kept[j];
                let w = self.omega[i];
                self.end[i] * f0 - 2.0 * self.zeta * w * v[j] - w * w * q[j]
            })
            .collect();
        // Newmark gamma = 1/2, beta = 1/4: effective stiffness per mode
        let keff: Vec<f64> = kept
            .iter()
            .map(|&i| {
                let w = self.omega[i];
                w * w + 2.0 * self.zeta * w * 2.0 / dt + 4.0 / (dt * dt)
            })
            .collect();
        let mut out = Vec::with_capacity(steps + 1 - record_from.min(steps + 1));
        let twist = |q: &[f64], t: f64| -> f64 {
            q.iter().zip(&out_w).map(|(a, b)| a * b).sum::<f64>() + residual * torque(t)
        };
        if record_from == 0 {
            out.push(twist(&q, 0.0));
        }
        for n in 1..=steps {
            let t = n as f64 * dt;
            let f = torque(t);
            for j in 0..nk {
                let i = kept[j];
                let w = self.omega[i];
                let c = 2.0 * self.zeta * w;
                let rhs = self.end[i] * f
                    + (4.0 / (dt * dt)) * q[j]
                    + (4.0 / dt) * v[j]
                    + a[j]
                    + c * ((2.0 / dt) * q[j] + v[j]);
                let qn = rhs / keff[j];
                let vn = 2.0 / dt * (qn - q[j]) - v[j];
                let an = 4.0 / (dt * dt) * (qn - q[j]) - 4.0 / dt * v[j] - a[j];
                q[j] = qn;
                v[j] = vn;
                a[j] = an;
            }
            if n >= record_from {
                out.push(twist(&q, t));
            }
        }
        out
    }
}

/// Metrics of a steady-state twist signal (the UUV shaft paper's Figs. 8, 10, 11), degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// root mean square (deg)
    pub rms_deg: f64,
    /// peak-to-peak value (deg)
    pub ppv_deg: f64,
    /// fundamental frequency amplitude, `2 |X_m| / N` at the excitation (deg)
    pub ffa_deg: f64,
}

impl Metrics {
    /// The metrics of a steady sinusoid of amplitude `a` (deg): `a / sqrt 2`, `2 a`, `a`.
    pub fn of_sinusoid(a: f64) -> Self {
        Self {
            rms_deg: a / 2f64.sqrt(),
            ppv_deg: 2.0 * a,
            ffa_deg: a,
        }
    }
}

/// Options of the time-domain forced response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimeDomainOptions {
    /// steps per excitation period (at least 20, `docs/reference-uuv.md`)
    pub steps_per_period: usize,
    /// periods in the analysis window (an integer number, for the FFA)
    pub window_periods: usize,
    /// the transient must fall to this fraction before the window: settle time
    /// `ln(1/settle_fraction) / (zeta w_1)`
    pub settle_fraction: f64,
    /// modes above `cutoff_factor * max(W, w_1)` enter quasi-statically
    pub cutoff_factor: f64,
}

impl Default for TimeDomainOptions {
    fn default() -> Self {
        Self {
            steps_per_period: 400,
            window_periods: 20,
            settle_fraction: 1e-7,
            cutoff_factor: 30.0,
        }
    }
}

/// The forced response at one speed and order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ForcedPoint {
    /// coupling stiffness (N m/deg, the UUV shaft paper's unit)
    pub stiffness_nm_per_deg: f64,
    /// shaft speed (rpm)
    pub speed_rpm: f64,
    /// excitation order (1 = once per revolution)
    pub order: u32,
    /// excitation frequency (Hz)
    pub frequency_hz: f64,
    /// closed-form steady amplitude of the twist across the coupling (deg)
    pub amplitude_deg: f64,
    /// closed-form phase of the twist relative to the torque (rad)
    pub phase_rad: f64,
    /// metrics implied by the closed form (a steady sinusoid)
    pub closed_form: Metrics,
    /// metrics of the time-domain run, if computed
    pub time_domain: Option<Metrics>,
}

/// Excitation frequency (Hz) of order `n` at `rpm`.
pub fn excitation_hz(rpm: f64, order: u32) -> f64 {
    order as f64 * rpm / 60.0
}

/// The closed-form forced response (1 N m ripple at the stern end) at one speed and order.
pub fn forced_closed_form(model: &ModalModel, rpm: f64, order: u32) -> ForcedPoint {
    let f = excitation_hz(rpm, order);
    let h = model.coupling_receptance(f) * END_TORQUE;
    let a = h.norm().to_degrees();
    ForcedPoint {
        stiffness_nm_per_deg: model.coupling_stiffness * PI / 180.0,
        speed_rpm: rpm,
        order,
        frequency_hz: f,
        amplitude_deg: a,
        phase_rad: h.arg(),
        closed_form: Metrics::of_sinusoid(a),
        time_domain: None,
    }
}

/// The time-domain run at one speed and order: from rest, the ripple
/// `T = 1 N m cos(n W t)` at the stern end; after the transient has decayed (see
/// [`TimeDomainOptions`]) an integer number of periods is analysed with
/// [`signals::rms`], [`signals::peak_to_peak`] and [`signals::fundamental_amplitude`].
/// Returns the metrics and the analysed signal (deg) with its time step.
pub fn forced_time_domain(
    model: &ModalModel,
    rpm: f64,
    order: u32,
    opts: &TimeDomainOptions,
) -> Result<(Metrics, Vec<f64>, f64), TorsionalError> {
    if opts.steps_per_period < 20 || opts.window_periods == 0 {
        return Err(TorsionalError::InvalidInput(
            "at least 20 steps per period and one period in the window".into(),
        ));
    }
    if !(opts.settle_fraction > 0.0 && opts.settle_fraction < 1.0 && opts.cutoff_factor >= 2.0) {
        return Err(TorsionalError::InvalidInput(
            "settle fraction in (0, 1), cutoff factor >= 2".into(),
        ));
    }
    // the settle time is ln(1/settle_fraction) / (zeta w_1): undamped, it never ends
    if !(model.zeta.is_finite() && model.zeta > 0.0) {
        return Err(TorsionalError::InvalidInput(format!(
            "modal damping ratio {} must be finite and > 0 in the time domain",
            model.zeta
        )));
    }
    let f = excitation_hz(rpm, order);
    if !(f.is_finite() && f > 0.0) {
        return Err(TorsionalError::InvalidInput(format!(
            "excitation frequency {f} Hz"
        )));
    }
    let w = 2.0 * PI * f;
    let period = 1.0 / f;
    let dt = period / opts.steps_per_period as f64;
    let w1 = model.omega.first().copied().unwrap_or(w);
    let settle = (1.0 / opts.settle_fraction).ln() / (model.zeta * w1);
    let settle_periods = (settle / period).ceil() as usize;
    let start = settle_periods * opts.steps_per_period;
    // window of exactly window_periods periods: N samples, N dt = P / f
    let n_win = opts.window_periods * opts.steps_per_period;
    let steps = start + n_win - 1;
    let torque = move |t: f64| END_TORQUE * (w * t).cos();
    let x = model.integrate(
        &torque,
        0.0,
        dt,
        steps,
        opts.cutoff_factor * w.max(w1),
        start,
    );
    let deg: Vec<f64> = x.iter().map(|v| v.to_degrees()).collect();
    let m = Metrics {
        rms_deg: signals::rms(&deg)?,
        ppv_deg: signals::peak_to_peak(&deg)?,
        ffa_deg: signals::fundamental_amplitude(&deg, dt, f, 1e-6)?,
    };
    Ok((m, deg, dt))
}

/// Result of an impact test.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImpactTest {
    /// frequencies of the spectral peaks, ascending (Hz)
    pub peaks_hz: Vec<f64>,
    /// the modal frequencies of the model (Hz), first three
    pub modal_hz: Vec<f64>,
    /// record length (s), time step (s)
    pub record: (f64, f64),
}

/// The impact test (the UUV shaft paper's Fig. 6): a torque impulse of 1 N m s at the stern end,
/// the free decay of the twist across the coupling integrated in time (Newmark, step `dt`)
/// over `duration`, its spectrum and peaks ([`signals::impulse_natural_frequencies`]).
pub fn impact_test(
    model: &ModalModel,
    duration: f64,
    dt: f64,
) -> Result<ImpactTest, TorsionalError> {
    if !(duration > 0.0 && dt > 0.0 && duration / dt >= 16.0 && duration / dt < 1e8) {
        return Err(TorsionalError::InvalidInput(format!(
            "record {duration} s with step {dt} s"
        )));
    }
    let steps = (duration / dt).round() as usize;
    let zero = |_t: f64| 0.0;
    // resolve the modes the record can show; the rest has no quasi-static part (no force)
    let cutoff = PI / dt;
    let x = model.integrate(&zero, 1.0, dt, steps - 1, cutoff, 0);
    let opts = ImpulseOptions {
        zero_pad_factor: 8,
        ..Default::default()
    };
    let peaks = signals::impulse_natural_frequencies(&x, dt, &opts)?;
    Ok(ImpactTest {
        peaks_hz: peaks.iter().map(|p| p.frequency).collect(),
        modal_hz: model.frequencies_hz().into_iter().take(3).collect(),
        record: (duration, dt),
    })
}
