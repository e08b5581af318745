//! Loads and responses at the reference: the generalized load vector of harmonic loads at
//! markers, and the position and velocity gradients of each response.

use super::{FrfOptions, HarmonicLoad, LoadKind, Response};
use crate::elements::loads::LoadFrame;
use crate::model::Model;
use crate::model::retract::retract;
use crate::solvers::linearize::{LinearError, LinearModel};
use nalgebra::{Complex, Vector3};

type C64 = Complex<f64>;

fn unit(d: [f64; 3], what: &str) -> Result<Vector3<f64>, LinearError> {
    let v = Vector3::from(d);
    if !(v.norm() > 0.0 && v.iter().all(|x| x.is_finite())) {
        return Err(LinearError::InvalidInput(format!(
            "{what}: direction must be a finite non-zero vector"
        )));
    }
    Ok(v.normalize())
}

/// A marker on a rigid node at the reference: (first DOF, lever, marker rotation).
fn marker_frame(
    model: &Model,
    lin: &LinearModel,
    name: &str,
) -> Result<(usize, Vector3<f64>, nalgebra::Rotation3<f64>), LinearError> {
    let id = model.marker_id(name).ok_or_else(|| LinearError::Unknown {
        kind: "marker",
        name: name.into(),
        hint: String::new(),
    })?;
    let m = &model.markers()[id.0];
    let node = m.node.ok_or_else(|| {
        LinearError::InvalidInput(format!("marker '{name}' is on ground: nothing moves there"))
    })?;
    let nd = &model.nodes()[node.0];
    if !nd.is_rigid() {
        return Err(LinearError::InvalidInput(format!(
            "marker '{name}' is not on a rigid body"
        )));
    }
    let q = lin.state().rigid[nd.config_offset].orientation;
    let lever = q * m.local.translation.vector;
    Ok((
        nd.dof_offset,
        lever,
        (q * m.local.rotation).to_rotation_matrix(),
    ))
}

/// The generalized load vector of `loads` (complex, DOF space).
pub fn load_vector(
    model: &Model,
    lin: &LinearModel,
    loads: &[HarmonicLoad],
) -> Result<Vec<C64>, LinearError> {
    let mut f = vec![C64::new(0.0, 0.0); lin.n_dof()];
    for l in loads {
        if !(l.amplitude.is_finite() && l.phase_rad.is_finite()) {
            return Err(LinearError::InvalidInput(format!(
                "load at '{}': amplitude and phase must be finite",
                l.marker
            )));
        }
        let (o, lever, rot) = marker_frame(model, lin, &l.marker)?;
        let mut d = unit(l.direction, &format!("load at '{}'", l.marker))?;
        if l.frame == LoadFrame::Marker {
            d = rot * d;
        }
        let a = C64::from_polar(l.amplitude, l.phase_rad);
        match l.kind {
            LoadKind::Force => {
                let m = lever.cross(&d);
                for i in 0..3 {
                    f[o + i] += a * d[i];
                    f[o + 3 + i] += a * m[i];
                }
            }
            LoadKind::Torque => {
                for i in 0..3 {
                    f[o + 3 + i] += a * d[i];
                }
            }
        }
    }
    Ok(f)
}

/// A response as a linear functional of the perturbation:
/// `y = g_q . dq + g_v . dv + g_l . dlambda`.
pub(super) struct Gradient {
    /// The response's name.
    pub(super) name: String,
    /// Position gradient (DOF space).
    pub(super) gq: Vec<f64>,
    /// Velocity gradient (DOF space).
    pub(super) gv: Vec<f64>,
    /// Multiplier gradient (one per constraint equation): constraint reactions.
    pub(super) gl: Vec<f64>,
}

impl Gradient {
    /// Whether the response does not depend on the state at all to first order.
    pub(super) fn is_zero(&self) -> bool {
        self.gq
            .iter()
            .chain(&self.gv)
            .chain(&self.gl)
            .all(|g| *g == 0.0)
    }
}

/// The gradients of a response.
pub(super) fn response_gradient(
    model: &Model,
    lin: &LinearModel,
    r: &Response,
    opts: &FrfOptions,
) -> Result<Gradient, LinearError> {
    let n = lin.n_dof();
    let mut gq = vec![0.0; n];
    let mut gv = vec![0.0; n];
    let mut gl = vec![0.0; lin.n_constraints()];
    let name = match r {
        Response::Dof { node, dof } => {
            let i = lin.dof_index(node, *dof)?;
            gq[i] = 1.0;
            lin.dof_names()[i].clone()
        }
        Response::Displacement {
            marker,
            direction,
            frame,
        }
        | Response::Rotation {
            marker,
            direction,
            frame,
        } => {
            let is_disp = matches!(r, Response::Displacement { .. });
            marker_gradient(model, lin, marker, direction, frame, is_disp, &mut gq)?
        }
        Response::ElementOutput { element, quantity } => element_gradient(
            model,
            lin,
            element,
            quantity,
            opts,
            [&mut gq, &mut gv, &mut gl],
        )?,
    };
    Ok(Gradient { name, gq, gv, gl })
}

/// The position gradient `gq` of a marker's displacement (`is_disp`) or rotation along
/// `direction`; the response's name.
fn marker_gradient(
    model: &Model,
    lin: &LinearModel,
    marker: &str,
    direction: &[f64; 3],
    frame: &LoadFrame,
    is_disp: bool,
    gq: &mut [f64],
) -> Result<String, LinearError> {
    let (o, lever, rot) = marker_frame(model, lin, marker)?;
    let mut d = unit(*direction, &format!("response at '{marker}'"))?;
    if *frame == LoadFrame::Marker {
        d = rot * d;
    }
    // point displacement dx + dtheta x lever: d . dx + dtheta . (lever x d)
    let m = lever.cross(&d);
    for i in 0..3 {
        if is_disp {
            gq[o + i] = d[i];
            gq[o + 3 + i] = m[i];
        } else {
            gq[o + 3 + i] = d[i];
        }
    }
    Ok(format!(
        "marker {marker} {} along [{:.4}, {:.4}, {:.4}]",
        if is_disp { "displacement" } else { "rotation" },
        d.x,
        d.y,
        d.z
    ))
}

/// The gradients `[gq, gv, gl]` of an element output by central differences on the
/// element's DOFs and multipliers (a constraint's reaction is its multiplier: an output
/// that depends on it alone, e.g. a rigid bearing's force, has `gq = gv = 0`); the
/// response's name.
fn element_gradient(
    model: &Model,
    lin: &LinearModel,
    element: &str,
    quantity: &str,
    opts: &FrfOptions,
    [gq, gv, gl]: [&mut [f64]; 3],
) -> Result<String, LinearError> {
    let n = lin.n_dof();
    let id = model
        .element_id(element)
        .ok_or_else(|| LinearError::Unknown {
            kind: "element",
            name: element.to_string(),
            hint: String::new(),
        })?;
    let state = lin.state();
    let params = lin.params();
    let names: Vec<String> = model
        .element_outputs(params, id, state)
        .into_iter()
        .map(|o| o.name)
        .collect();
    let k = names
        .iter()
        .position(|q| q == quantity)
        .ok_or_else(|| LinearError::Unknown {
            kind: "output",
            name: format!("{element}.{quantity}"),
            hint: format!(" (available: {})", names.join(", ")),
        })?;
    let value = |s: &crate::model::State| model.element_outputs(params, id, s)[k].value;
    let layout = model.layout(id);
    let mut dq = vec![0.0; n];
    let mut sp = state.clone();
    let mut sm = state.clone();
    for &j in &layout.global[..layout.n_dof] {
        let h = opts.position_step;
        dq[j] = h;
        retract(model, state, &dq, &mut sp);
        dq[j] = -h;
        retract(model, state, &dq, &mut sm);
        dq[j] = 0.0;
        gq[j] = (value(&sp) - value(&sm)) / (2.0 * h);
        let h = opts.velocity_step;
        let mut vp = state.clone();
        let mut vm = state.clone();
        vp.v[j] += h;
        vm.v[j] -= h;
        gv[j] = (value(&vp) - value(&vm)) / (2.0 * h);
    }
    // outputs are linear in the multipliers (reactions), so a unit step is exact; the
    // element's multipliers are its local unknowns after its DOFs
    for &j in &layout.global[layout.n_dof..layout.n_local()] {
        let i = j - n;
        let h = state.lambda[i].abs().max(1.0);
        let mut lp = state.clone();
        let mut lm = state.clone();
        lp.lambda[i] += h;
        lm.lambda[i] -= h;
        gl[i] = (value(&lp) - value(&lm)) / (2.0 * h);
    }
    if gq
        .iter()
        .chain(gv.iter())
        .chain(gl.iter())
        .any(|g| !g.is_finite())
    {
        return Err(LinearError::InvalidInput(format!(
            "output {element}.{quantity} is not differentiable at the reference state"
        )));
    }
    Ok(format!("{element} {quantity}"))
}
