//! The element passes of the linearisation: every element evaluated with unit
//! coefficients for `M`, `C`, `K` and `B` in turn, its local blocks kept for the energy
//! shares and scattered into the dense matrices.

use super::{ElementBlocks, LinearError};
use crate::model::{
    Coefficients, Element, ElementContext, ElementId, ElementLayout, ElementOutput, Model, Params,
    State,
};
use faer::Mat;

/// The dense matrices at the reference, the element blocks, and the residuals of the
/// dynamics (`forces`) and constraints.
pub(super) struct Dense {
    pub(super) mass: Mat<f64>,
    pub(super) damping: Mat<f64>,
    pub(super) stiffness: Mat<f64>,
    pub(super) constraint: Mat<f64>,
    pub(super) elements: Vec<ElementBlocks>,
    pub(super) forces: Vec<f64>,
    pub(super) residuals: Vec<f64>,
}

/// Output buffers of one element evaluation, sized for the largest element.
struct Scratch {
    force: Vec<f64>,
    phi: Vec<f64>,
    jac: Vec<f64>,
}

/// Every element's `M`, `C`, `K` and `B` at `state`.
pub(super) fn assemble(
    model: &Model,
    params: &Params,
    state: &State,
) -> Result<Dense, LinearError> {
    let n = model.n_dof();
    let nm = model.n_multipliers();
    let mut dense = Dense {
        mass: Mat::<f64>::zeros(n, n),
        damping: Mat::<f64>::zeros(n, n),
        stiffness: Mat::<f64>::zeros(n, n),
        constraint: Mat::<f64>::zeros(nm, n),
        elements: Vec::new(),
        forces: vec![0.0; n],
        residuals: vec![0.0; nm],
    };
    let ml = model.max_local();
    let mut scratch = Scratch {
        force: vec![0.0; ml],
        phi: vec![0.0; ml],
        jac: vec![0.0; ml * ml],
    };
    let unit = |m: f64, d: f64, k: f64, c: f64| Coefficients {
        mass: m,
        damping: d,
        stiffness: k,
        multiplier: 0.0,
        constraint: c,
    };
    let passes = [
        unit(1.0, 0.0, 0.0, 0.0),
        unit(0.0, 1.0, 0.0, 0.0),
        unit(0.0, 0.0, 1.0, 0.0),
        unit(0.0, 0.0, 0.0, 1.0),
    ];
    for (i, e) in params.elements().iter().enumerate() {
        let id = ElementId(i);
        let l = model.layout(id);
        let (nd, nl) = (l.n_dof, l.n_local());
        if nl == 0 {
            continue;
        }
        let ctx = model.context(id, state);
        let mut blocks = ElementBlocks {
            name: e.name().to_string(),
            kind: e.kind(),
            role: e.role(),
            dofs: l.global[..nd].to_vec(),
            mass: vec![0.0; nd * nd],
            damping: vec![0.0; nd * nd],
            stiffness: vec![0.0; nd * nd],
        };
        for (p, coeffs) in passes.iter().enumerate() {
            evaluate(e.as_ref(), &ctx, l, *coeffs, &mut scratch)?;
            dense.add(p, l, &scratch, &mut blocks);
        }
        let any = |v: &[f64]| v.iter().any(|x| *x != 0.0);
        if any(&blocks.mass) || any(&blocks.damping) || any(&blocks.stiffness) {
            dense.elements.push(blocks);
        }
    }
    Ok(dense)
}

/// One pass of element `e` with `coeffs` into `scratch`; an error if anything is not
/// finite.
fn evaluate(
    e: &dyn Element,
    ctx: &ElementContext<'_>,
    l: &ElementLayout,
    coeffs: Coefficients,
    scratch: &mut Scratch,
) -> Result<(), LinearError> {
    let (nd, nl) = (l.n_dof, l.n_local());
    let Scratch { force, phi, jac } = scratch;
    force[..nd].fill(0.0);
    phi[..l.n_mult].fill(0.0);
    jac[..nl * nl].fill(0.0);
    let mut out = ElementOutput {
        force: &mut force[..nd],
        phi: &mut phi[..l.n_mult],
        jacobian: Some(&mut jac[..nl * nl]),
        coeffs,
        n: nl,
    };
    e.evaluate(ctx, &mut out);
    let finite = force[..nd].iter().all(|v| v.is_finite())
        && phi[..l.n_mult].iter().all(|v| v.is_finite())
        && jac[..nl * nl].iter().all(|v| v.is_finite());
    if !finite {
        return Err(LinearError::NotFinite {
            element: e.name().to_string(),
            kind: e.kind(),
        });
    }
    Ok(())
}

impl Dense {
    /// Scatter pass `p` (0 mass, 1 damping, 2 stiffness, 3 constraints) of the element of
    /// layout `l`; the mass pass also adds its residuals.
    fn add(&mut self, p: usize, l: &ElementLayout, scratch: &Scratch, blocks: &mut ElementBlocks) {
        let n = self.forces.len();
        let (nd, nl) = (l.n_dof, l.n_local());
        let Scratch { force, phi, jac } = scratch;
        if p == 0 {
            for a in 0..nd {
                self.forces[l.global[a]] += force[a];
            }
            for m in 0..l.n_mult {
                self.residuals[l.global[nd + m] - n] += phi[m];
            }
        }
        if p < 3 {
            let (dense, local) = match p {
                0 => (&mut self.mass, &mut blocks.mass),
                1 => (&mut self.damping, &mut blocks.damping),
                _ => (&mut self.stiffness, &mut blocks.stiffness),
            };
            for b in 0..nd {
                for a in 0..nd {
                    let v = jac[a + b * nl];
                    local[a + b * nd] = v;
                    dense[(l.global[a], l.global[b])] += v;
                }
            }
        } else {
            for m in 0..l.n_mult {
                let r = l.global[nd + m] - n;
                for b in 0..nd {
                    self.constraint[(r, l.global[b])] += jac[(nd + m) + b * nl];
                }
            }
        }
    }
}
