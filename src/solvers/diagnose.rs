//! Failure diagnostics shared by the solvers: which elements act on an equation, and a
//! step-size hint from the stiffest of them ("mesh M1_UR: stiffness 3.96e8 N m/rad on
//! body 1RG_UR dof rx with h = 1e-3 s is under-resolved; try h <= 2.1e-5 s").

use crate::model::{Coefficients, ElementId, ElementOutput, Model, Role, State};

/// Indices of the elements (bodies excluded) whose equations include global unknown `u`.
pub(crate) fn elements_on(model: &Model, u: usize) -> Vec<usize> {
    (0..model.elements().len())
        .filter(|&e| {
            model.elements()[e].role() != Role::Body
                && model.layout(ElementId(e)).global.contains(&u)
        })
        .collect()
}

/// `"bushing B1, gear_mesh M1"`, or `"nothing but its inertia"` (at most 6 named).
pub(crate) fn describe_elements_on(model: &Model, u: usize) -> String {
    let on = elements_on(model, u);
    if on.is_empty() {
        return "nothing but its inertia".into();
    }
    let mut names: Vec<String> = on
        .iter()
        .take(6)
        .map(|&e| {
            let el = &model.elements()[e];
            format!("{} {}", el.kind(), el.name())
        })
        .collect();
    if on.len() > 6 {
        names.push(format!("and {} more", on.len() - 6));
    }
    names.join(", ")
}

/// Diagonal entry `(u, u)` of element `e`'s local Jacobian with weights `c` at `state`.
fn local_diagonal(model: &Model, state: &State, e: usize, u: usize, c: Coefficients) -> f64 {
    let l = model.layout(ElementId(e));
    let Some(k) = l.global.iter().position(|&g| g == u) else {
        return 0.0;
    };
    let n = l.n_local();
    let mut f = vec![0.0; l.n_dof];
    let mut p = vec![0.0; l.n_mult];
    let mut j = vec![0.0; n * n];
    let ctx = model.context(ElementId(e), state);
    let mut out = ElementOutput {
        force: &mut f,
        phi: &mut p,
        jacobian: Some(&mut j),
        coeffs: c,
        n,
    };
    model.elements()[e].evaluate(&ctx, &mut out);
    j[k + k * n]
}

const MASS: Coefficients = Coefficients {
    mass: 1.0,
    damping: 0.0,
    stiffness: 0.0,
    multiplier: 0.0,
    constraint: 0.0,
};
const STIFFNESS: Coefficients = Coefficients {
    mass: 0.0,
    damping: 0.0,
    stiffness: 1.0,
    multiplier: 0.0,
    constraint: 0.0,
};

/// The element with the highest frequency `sqrt(k_uu / m_uu)` on the DOFs `unknowns`:
/// `(element, unknown, k_uu, m_uu, omega)`.
fn stiffest(
    model: &Model,
    state: &State,
    unknowns: &[usize],
) -> Option<(usize, usize, f64, f64, f64)> {
    let mut best: Option<(usize, usize, f64, f64, f64)> = None;
    for &u in unknowns.iter().filter(|&&u| u < model.n_dof()) {
        let m: f64 = (0..model.elements().len())
            .filter(|&e| {
                model.elements()[e].role() == Role::Body
                    || model.layout(ElementId(e)).global.contains(&u)
            })
            .map(|e| local_diagonal(model, state, e, u, MASS))
            .sum();
        if !(m > 0.0) {
            continue;
        }
        for e in elements_on(model, u) {
            let k = local_diagonal(model, state, e, u, STIFFNESS);
            if !(k.is_finite() && k > 0.0) {
                continue;
            }
            let w = (k / m).sqrt();
            if best.is_none_or(|b| w > b.4) {
                best = Some((e, u, k, m, w));
            }
        }
    }
    best
}

/// Unit of a stiffness on unknown `u` (`N/m` on translations, `N m/rad` on rotations).
fn stiffness_unit(model: &Model, u: usize) -> &'static str {
    for n in model.nodes() {
        if u >= n.dof_offset && u < n.dof_offset + n.n_dof {
            return if !n.is_rigid() {
                "(coordinate units)"
            } else if u - n.dof_offset < 3 {
                "N/m"
            } else {
                "N m/rad"
            };
        }
    }
    ""
}

/// A hint for a step `h` that failed on the equations `unknowns`: the stiffest element on
/// them and the step that resolves it (`h omega <= 0.5`, about 12 steps per period), or
/// where the elements acting on the first equation are when no stiffness explains it.
pub(crate) fn step_hint(model: &Model, state: &State, unknowns: &[usize], h: f64) -> String {
    if let Some((e, u, k, m, w)) = stiffest(model, state, unknowns) {
        let el = &model.elements()[e];
        let period = 2.0 * std::f64::consts::PI / w;
        let verdict = if h * w > 0.5 {
            format!(
                "is under-resolved (h omega = {:.2}); try h <= {:.2e} s",
                h * w,
                0.5 / w
            )
        } else {
            format!(
                "is resolved (h omega = {:.2}), so the failure is nonlinear: check the elements' parameters and initial state",
                h * w
            )
        };
        return format!(
            "{} {}: stiffness {k:.3e} {} on {} (inertia {m:.3e}, period {period:.3e} s) with h = {h:.3e} s {verdict}",
            el.kind(),
            el.name(),
            stiffness_unit(model, u),
            model.describe_unknown(u),
        );
    }
    match unknowns.first() {
        Some(&u) => format!(
            "try a smaller step than h = {h:.3e} s; acting on {}: {}",
            model.describe_unknown(u),
            describe_elements_on(model, u)
        ),
        None => format!("try a smaller step than h = {h:.3e} s"),
    }
}

/// Global unknowns of the `k` largest weighted entries of `values`.
pub(crate) fn largest(
    values: &[f64],
    weights: impl Fn(usize) -> f64,
    k: usize,
) -> Vec<(usize, f64)> {
    let mut idx: Vec<(usize, f64)> = values
        .iter()
        .enumerate()
        .map(|(i, v)| (i, (v / weights(i)).abs()))
        .collect();
    // NaN first: a non-finite residual is the most important thing to report
    idx.sort_by(|a, b| match (a.1.is_nan(), b.1.is_nan()) {
        (true, false) => std::cmp::Ordering::Less,
        (false, true) => std::cmp::Ordering::Greater,
        _ => b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)),
    });
    idx.truncate(k);
    idx
}
