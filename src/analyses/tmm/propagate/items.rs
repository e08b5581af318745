//! How each item of a chain acts on the propagation state: field matrices (sub-stepped
//! and re-orthonormalised in bending), point matrices, supports, hinges, separations and
//! geared branches.

use super::super::matrices::{
    euler_bernoulli_field, euler_bernoulli_load, hinge_point, mass_point, rod_field, series_point,
    timoshenko_field, timoshenko_system,
};
use super::super::{BeamField, C64, Chain, Field, Item, Motion, Point, StationKind};
use super::state::{Prop, one};
use nalgebra::{DMatrix, SMatrix};

impl Prop {
    fn field(&mut self, f: &Field, item: usize, x0: f64) {
        let w = self.omega;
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
                let nsub = self
                    .spacing
                    .map_or(1, |h| (length / h).ceil().max(1.0) as usize);
                let l = length / nsub as f64;
                let m = rod_field(l, ea, mass_per_length, w).map(|v| C64::new(v, 0.0));
                for k in 1..=nsub {
                    self.apply2(&m);
                    let kind = if k == nsub {
                        StationKind::FieldEnd
                    } else {
                        StationKind::InField
                    };
                    self.record(item, kind, None, false, x0 + l * k as f64);
                }
            }
            Field::Beam(b) => self.beam(&b, item, x0),
        }
    }

    fn beam(&mut self, b: &BeamField, item: usize, x0: f64) {
        let w = self.omega;
        // growth rate of the cosh solutions: keep alpha l <= 1 per step between
        // re-orthonormalisations (Timoshenko grows no faster than Euler-Bernoulli)
        let alpha = (b.mass_per_length * w * w / b.ei).sqrt().sqrt();
        let mut nsub = (alpha * b.length).ceil().max(1.0) as usize;
        if let Some(h) = self.spacing {
            // a multiple of the sample count, so that every sample point (an FE node of
            // the line, `from_spec::line_node_spacing`) is a recorded station
            let m = (b.length / h).ceil().max(1.0) as usize;
            nsub = nsub.div_ceil(m) * m;
        }
        let l = b.length / nsub as f64;
        let eb = b.shear_stiffness.is_none() && b.rotary_inertia_per_length == 0.0;
        let (fm, load) = if eb {
            let f = euler_bernoulli_field(l, b.ei, b.mass_per_length, w);
            let p = euler_bernoulli_load(l, b.ei, b.mass_per_length, w, b.load_per_length);
            (f, p)
        } else {
            let f = timoshenko_field(
                l,
                b.ei,
                b.mass_per_length,
                b.shear_stiffness,
                b.rotary_inertia_per_length,
                w,
            );
            let mut p = [0.0; 4];
            if b.load_per_length != 0.0 {
                // augmented exponential: the last column integrates the load
                let a = timoshenko_system(
                    b.ei,
                    b.mass_per_length,
                    b.shear_stiffness,
                    b.rotary_inertia_per_length,
                    w,
                );
                let mut aug = SMatrix::<f64, 5, 5>::zeros();
                aug.view_mut((0, 0), (4, 4)).copy_from(&a);
                aug[(3, 4)] = b.load_per_length;
                let e = (aug * l).exp();
                for (i, pi) in p.iter_mut().enumerate() {
                    *pi = e[(i, 4)];
                }
            }
            (f, p)
        };
        let fc = fm.map(|v| C64::new(v, 0.0));
        for k in 1..=nsub {
            self.apply4(&fc);
            if self.loads && b.load_per_length != 0.0 {
                let n = self.n;
                let t = self.top();
                for (i, pi) in load.iter().enumerate() {
                    t[(i, n)] += C64::new(*pi, 0.0);
                }
            }
            self.orthonormalize();
            let kind = if k == nsub {
                StationKind::FieldEnd
            } else {
                StationKind::InField
            };
            self.record(item, kind, None, false, x0 + l * k as f64);
        }
    }

    fn point(&mut self, p: &Point, item: usize, x: f64) {
        let w2 = self.omega * self.omega;
        let bending = self.motion == Motion::Bending;
        // a clamp's force reaction is reported with the supports' (its moment is not)
        let support = matches!(p, Point::Support { .. } | Point::Clamp { .. });
        self.record(item, StationKind::BeforePoint, None, support, x);
        let (disp, force) = (0usize, self.dim - 1);
        match *p {
            Point::Mass(m) => {
                if bending {
                    // V+ = V- + omega^2 m w
                    let t = self.top();
                    let r = t.row(0) * C64::new(w2 * m, 0.0);
                    let mut row = t.row_mut(3);
                    row += r;
                } else {
                    self.apply2(&mass_point(m, self.omega));
                }
            }
            Point::Inertia(j) => {
                if bending {
                    // M+ = M- - omega^2 J theta
                    let t = self.top();
                    let r = t.row(1) * C64::new(-w2 * j, 0.0);
                    let mut row = t.row_mut(2);
                    row += r;
                } else {
                    self.apply2(&mass_point(j, self.omega));
                }
            }
            Point::Ground(s) => {
                let k = self.spring(&s);
                let t = self.top();
                // axial/torsion N+ = N- + k u; bending V+ = V- - k w
                let k = if bending { -k } else { k };
                let r = t.row(disp) * k;
                let mut row = t.row_mut(force);
                row += r;
            }
            Point::GroundRotation(s) => {
                // M+ = M- + k theta
                let k = self.spring(&s);
                let t = self.top();
                let r = t.row(1) * k;
                let mut row = t.row_mut(2);
                row += r;
            }
            Point::Series(s) => {
                let k = self.spring(&s);
                if k.norm() == 0.0 {
                    self.separate();
                } else {
                    self.apply2(&series_point(k));
                }
            }
            Point::Hinge(Some(s)) => {
                let k = self.spring(&s);
                if k.norm() == 0.0 {
                    self.pure_hinge();
                } else {
                    self.apply4(&hinge_point(k));
                }
            }
            Point::Hinge(None) => self.pure_hinge(),
            Point::Support { offset } => self.point_support(offset),
            Point::Clamp { offset } if bending => {
                // w = offset with a force reaction (V+ = V- + R), theta = 0 with a moment
                // reaction (M+ = M- + C): two new unknowns, two conditions
                let (cf, cm) = (self.new_unknown(), self.new_unknown());
                let n = self.n;
                let loads = self.loads;
                let t = self.top();
                let mut w: Vec<C64> = t.row(0).iter().copied().collect();
                if loads {
                    w[n] -= C64::new(offset, 0.0);
                }
                let theta: Vec<C64> = t.row(1).iter().copied().collect();
                t[(3, cf)] += one();
                t[(2, cm)] += one();
                self.constrain_rows(vec![w, theta]);
            }
            Point::Clamp { offset } => {
                // axial / torsion: the displacement held, as a support
                self.point_support(offset);
            }
            Point::Separation => self.separate(),
            Point::Force(f) => {
                if self.loads {
                    let n = self.n;
                    let t = self.top();
                    t[(force, n)] += if bending { f } else { -f };
                }
            }
            Point::Moment(m) => {
                if self.loads {
                    let n = self.n;
                    let t = self.top();
                    t[(2, n)] -= m;
                }
            }
        }
        self.record(item, StationKind::AfterPoint, None, support, x);
    }

    /// A rigid support: the displacement held at `offset`, an unknown reaction.
    fn point_support(&mut self, offset: f64) {
        let bending = self.motion == Motion::Bending;
        let (disp, force) = (0usize, self.dim - 1);
        let col = self.new_unknown();
        let n = self.n;
        let loads = self.loads;
        let t = self.top();
        let mut c: Vec<C64> = t.row(disp).iter().copied().collect();
        if loads {
            c[n] -= C64::new(offset, 0.0);
        }
        // bending V+ = V- + R; axial/torsion N+ = N- - R
        t[(force, col)] += if bending { one() } else { -one() };
        self.constrain(&c);
    }

    fn pure_hinge(&mut self) {
        let col = self.new_unknown();
        let t = self.top();
        let c: Vec<C64> = t.row(2).iter().copied().collect();
        t[(1, col)] += one();
        self.constrain(&c);
    }

    fn separate(&mut self) {
        let half = self.dim / 2;
        let cols: Vec<usize> = (0..half).map(|_| self.new_unknown()).collect();
        let dim = self.dim;
        let t = self.top();
        let conds: Vec<Vec<C64>> = (half..dim)
            .map(|r| t.row(r).iter().copied().collect())
            .collect();
        t.fill(C64::new(0.0, 0.0));
        for (r, &c) in cols.iter().enumerate() {
            t[(r, c)] = one();
        }
        self.constrain_rows(conds);
    }

    fn items(&mut self, items: &[Item], x0: f64) {
        let mut x = x0;
        for (i, it) in items.iter().enumerate() {
            match it {
                Item::Field(f) => {
                    self.field(f, i, x);
                    x += f.length();
                }
                Item::Point(p) => self.point(p, i, x),
                Item::Station(name) => {
                    self.record(i, StationKind::Named, Some(name.clone()), false, x)
                }
                Item::Branch(b) => {
                    let col = self.new_unknown();
                    let n = self.n;
                    let r = C64::new(b.ratio, 0.0);
                    let t = self.top();
                    let mut sb = DMatrix::zeros(2, n + 1);
                    for j in 0..=n {
                        sb[(0, j)] = t[(0, j)] * r;
                    }
                    sb[(1, col)] = one();
                    // the branch torque acts on the main chain times the ratio
                    t[(1, col)] -= r;
                    self.stack.push(sb);
                    self.path.push(i);
                    self.record(0, StationKind::Start, None, false, 0.0);
                    self.items(&b.items, 0.0);
                    let zero = b.end.zero_components(self.motion).expect("validated");
                    let conds: Vec<Vec<C64>> = zero
                        .iter()
                        .map(|&r| self.top().row(r).iter().copied().collect())
                        .collect();
                    self.constrain_rows(conds);
                    self.path.pop();
                    self.stack.pop();
                }
            }
        }
    }

    /// Run the chain; returns the end conditions `A [u; 1]` (n x (n + 1)).
    pub(super) fn run(&mut self, chain: &Chain) -> DMatrix<C64> {
        self.record(0, StationKind::Start, None, false, 0.0);
        self.items(&chain.items, 0.0);
        let zero = chain.end.zero_components(self.motion).expect("validated");
        let t = self.stack[0].clone();
        DMatrix::from_fn(zero.len(), self.n + 1, |i, j| t[(zero[i], j)])
    }
}
