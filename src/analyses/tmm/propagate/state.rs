//! The state of a propagation: `s = S u + s_p` over the current unknowns `u`, the
//! elimination of a condition as soon as it appears (pivoting on its largest coefficient),
//! new unknowns, re-orthonormalisation of the bending basis, the determinant's sign and
//! scale, and the recorded stations.

use super::super::{C64, Chain, Motion, Spring, StationKind};
use nalgebra::{DMatrix, DVector, Matrix4};

/// A recorded station: where, its state matrix, the stage (number of basis changes applied
/// before it was recorded).
pub(super) struct Rec {
    pub(super) branch: Vec<usize>,
    pub(super) item: usize,
    pub(super) kind: StationKind,
    pub(super) name: Option<String>,
    pub(super) support: bool,
    pub(super) x: f64,
    pub(super) s: DVector<C64>,
    pub(super) stage: usize,
}

pub(super) struct Prop {
    pub(super) motion: Motion,
    pub(super) dim: usize,
    pub(super) omega: f64,
    /// loads and offsets enter the particular column
    pub(super) loads: bool,
    /// damping enters the stiffnesses
    pub(super) damped: bool,
    pub(super) n: usize,
    pub(super) sign: f64,
    /// log of the magnitudes divided out (pivots, triangular factors)
    pub(super) log_scale: f64,
    pub(super) degenerate: bool,
    /// live state matrices (main chain, then open branches), `dim x (n + 1)`
    pub(super) stack: Vec<DMatrix<C64>>,
    /// basis changes `u_old = E u_new` (only when recording)
    pub(super) stages: Option<Vec<DMatrix<C64>>>,
    pub(super) recs: Vec<Rec>,
    pub(super) spacing: Option<f64>,
    pub(super) path: Vec<usize>,
}

pub(super) fn one() -> C64 {
    C64::new(1.0, 0.0)
}

impl Prop {
    pub(super) fn new(
        chain: &Chain,
        omega: f64,
        loads: bool,
        damped: bool,
        record: bool,
        spacing: Option<f64>,
    ) -> Self {
        let motion = chain.motion;
        let dim = motion.dim();
        let zero = chain
            .start
            .zero_components(motion)
            .expect("validated start boundary");
        // unknowns: the components that are not zero at the start
        let free: Vec<usize> = (0..dim).filter(|i| !zero.contains(i)).collect();
        let n = free.len();
        let mut s = DMatrix::zeros(dim, n + 1);
        for (c, &r) in free.iter().enumerate() {
            s[(r, c)] = one();
        }
        Self {
            motion,
            dim,
            omega,
            loads,
            damped,
            n,
            sign: 1.0,
            log_scale: 0.0,
            degenerate: false,
            stack: vec![s],
            stages: if record { Some(Vec::new()) } else { None },
            recs: Vec::new(),
            spacing,
            path: Vec::new(),
        }
    }

    pub(super) fn top(&mut self) -> &mut DMatrix<C64> {
        self.stack.last_mut().expect("a live chain")
    }

    pub(super) fn spring(&self, s: &Spring) -> C64 {
        if self.damped {
            s.at(self.omega)
        } else {
            C64::new(s.stiffness, 0.0)
        }
    }

    /// Apply a change of unknowns `u_old = E u_new` to every live matrix.
    pub(super) fn transform(&mut self, e: DMatrix<C64>) {
        for s in &mut self.stack {
            *s = &*s * &e;
        }
        if let Some(st) = &mut self.stages {
            st.push(e);
        }
    }

    /// Append an unknown (before the particular column); returns its column.
    pub(super) fn new_unknown(&mut self) -> usize {
        let n = self.n;
        let mut e = DMatrix::zeros(n + 1, n + 2);
        for i in 0..n {
            e[(i, i)] = one();
        }
        e[(n, n + 1)] = one();
        self.transform(e);
        self.n += 1;
        n
    }

    /// Eliminate the condition `c . [u; 1] = 0` by pivoting on its largest coefficient.
    pub(super) fn constrain(&mut self, c: &[C64]) {
        let n = self.n;
        let (mut p, mut best) = (usize::MAX, 0.0);
        for (j, v) in c.iter().take(n).enumerate() {
            if v.norm() > best {
                best = v.norm();
                p = j;
            }
        }
        if p == usize::MAX {
            // the condition does not involve any unknown: det = 0 (or an inconsistent load)
            self.degenerate = true;
            return;
        }
        let cp = c[p];
        self.log_scale += cp.norm().ln();
        if cp.re != 0.0 {
            self.sign *= cp.re.signum();
        }
        if p % 2 == 1 {
            self.sign = -self.sign;
        }
        let mut e = DMatrix::zeros(n + 1, n);
        let newi = |i: usize| if i < p { i } else { i - 1 };
        for i in 0..n {
            if i != p {
                e[(i, newi(i))] = one();
                e[(p, newi(i))] = -c[i] / cp;
            }
        }
        e[(n, n - 1)] = one();
        e[(p, n - 1)] = -c[n] / cp;
        self.transform(e);
        self.n -= 1;
    }

    /// Eliminate several conditions (rows over the current unknowns): each elimination
    /// changes the basis, so the pending rows ride on the stack and are transformed too.
    pub(super) fn constrain_rows(&mut self, rows: Vec<Vec<C64>>) {
        if rows.is_empty() {
            return;
        }
        let k = rows.len();
        let m = DMatrix::from_fn(k, self.n + 1, |i, j| rows[i][j]);
        self.stack.push(m);
        for r in 0..k {
            let c: Vec<C64> = self
                .stack
                .last()
                .expect("rows")
                .row(r)
                .iter()
                .copied()
                .collect();
            self.constrain(&c);
        }
        self.stack.pop();
    }

    /// Re-orthonormalise the homogeneous columns of the active matrix (modified
    /// Gram-Schmidt, twice) and make the particular column orthogonal to them. The
    /// triangular factor has a positive diagonal, so the determinant keeps its sign.
    pub(super) fn orthonormalize(&mut self) {
        let n = self.n;
        if n == 0 || n > self.dim || self.stack.len() != 1 {
            return;
        }
        let s = self.stack[0].clone();
        let mut q = s.columns(0, n).into_owned();
        let mut r = DMatrix::<C64>::identity(n, n);
        for _pass in 0..2 {
            let mut rp = DMatrix::<C64>::zeros(n, n);
            for j in 0..n {
                for i in 0..j {
                    let qi = q.column(i).into_owned();
                    let h = qi.dotc(&q.column(j));
                    let upd = q.column(j) - &qi * h;
                    q.set_column(j, &upd);
                    rp[(i, j)] = h;
                }
                let nrm = q.column(j).norm();
                if !(nrm > 1e-300 && nrm.is_finite()) {
                    return;
                }
                let upd = q.column(j) / C64::new(nrm, 0.0);
                q.set_column(j, &upd);
                rp[(j, j)] = C64::new(nrm, 0.0);
            }
            r = &rp * &r;
        }
        self.log_scale += (0..n).map(|i| r[(i, i)].re.ln()).sum::<f64>();
        let rinv = match r.clone().try_inverse() {
            Some(x) => x,
            None => return,
        };
        let sp = s.column(n).into_owned();
        let h = q.adjoint() * &sp;
        let mut e = DMatrix::zeros(n + 1, n + 1);
        e.view_mut((0, 0), (n, n)).copy_from(&rinv);
        let corr = -(&rinv * &h);
        e.view_mut((0, n), (n, 1)).copy_from(&corr);
        e[(n, n)] = one();
        self.transform(e);
    }

    pub(super) fn record(
        &mut self,
        item: usize,
        kind: StationKind,
        name: Option<String>,
        support: bool,
        x: f64,
    ) {
        if let Some(st) = &self.stages {
            let stage = st.len();
            let s = self.stack.last().expect("live").clone();
            // store the whole matrix column-stacked; rows = state components
            let v = DVector::from_iterator(s.len(), s.iter().copied());
            self.recs.push(Rec {
                branch: self.path.clone(),
                item,
                kind,
                name,
                support,
                x,
                s: v,
                stage,
            });
        }
    }

    pub(super) fn apply2(&mut self, m: &nalgebra::Matrix2<C64>) {
        let d = DMatrix::from_fn(2, 2, |i, j| m[(i, j)]);
        let t = self.top();
        *t = &d * &*t;
    }

    pub(super) fn apply4(&mut self, m: &Matrix4<C64>) {
        let d = DMatrix::from_fn(4, 4, |i, j| m[(i, j)]);
        let t = self.top();
        *t = &d * &*t;
    }
}
