//! The suspension modes of the full model: its undamped modes paired with the 6x6 modes
//! by their rigid participation.

use super::{
    AssemblyInertia, CoupledMode, FullSuspensionMode, SuspensionFullError, SuspensionStudy,
};
use crate::analyses::roles;
use crate::model::{Model, Params, Role, State};
use crate::solvers::linearize::{LinearError, LinearizeOptions};
use crate::solvers::modal::{ModalMethod, ModalOptions, ModeSet};
use nalgebra::{Matrix6, Vector3, Vector6};

#[allow(clippy::too_many_arguments)]
pub(super) fn full_modes(
    model: &Model,
    params: &Params,
    state: &State,
    body: &str,
    assembly: &AssemblyInertia,
    coupled: &[CoupledMode],
    mm: &Matrix6<f64>,
    study: &SuspensionStudy,
    name: &str,
) -> Result<Vec<FullSuspensionMode>, SuspensionFullError> {
    let lin_err = |e: LinearError| SuspensionFullError::Linear {
        scenario: name.into(),
        source: e,
    };
    let lin = LinearizeOptions::default()
        .linearize(model, params, state)
        .map_err(lin_err)?;
    // Undamped modes: the paper's frequencies are undamped natural frequencies, and the
    // isolator damping (1e-3 s) shifts them by under 0.1 % (zeta ~ pi f 1e-3).
    let set = ModalOptions {
        method: ModalMethod::Undamped,
        // suspension modes sit below 10 x the highest 6x6 mode (the line stiffens the
        // case tilts severalfold); energies are needed to find them
        max_frequency_hz: Some(10.0 * coupled.iter().map(|c| c.frequency_hz).fold(1.0, f64::max)),
        ..ModalOptions::default()
    }
    .modes(&lin)
    .map_err(lin_err)?;
    let case = lin.dof_index(body, 0).map_err(lin_err)?;
    let case_pos = state.rigid[model.nodes()[model
        .node_id(body)
        .ok_or_else(|| SuspensionFullError::NoBody(body.into()))?
        .index()]
    .config_offset]
        .position;
    let mounts: Vec<&str> = roles::elements_with(model, Role::Mount)
        .map(|(_, e)| e.name())
        .collect();
    let lever = Vector3::from(assembly.centre_of_mass) - case_pos;
    let phis: Vec<Vector6<f64>> = coupled.iter().map(|c| Vector6::from(c.shape)).collect();
    let cands = candidates(&set, case, &lever, &phis, &mounts, assembly, mm);
    pair_modes(&cands, &set, coupled, study, name)
}

/// A full-model mode as a candidate partner of the 6x6 modes.
struct Cand {
    index: usize,
    iso: f64,
    ke: f64,
    rigid: f64,
    mac: [f64; 6],
}

/// Every elastic mode: its isolator strain share, the assembly's kinetic share and the
/// MAC of the case's rigid motion with each 6x6 mode `phis` (the case's first DOF `case`,
/// the assembly's centre of mass at `lever` from the case).
fn candidates(
    set: &ModeSet,
    case: usize,
    lever: &Vector3<f64>,
    phis: &[Vector6<f64>],
    mounts: &[&str],
    assembly: &AssemblyInertia,
    mm: &Matrix6<f64>,
) -> Vec<Cand> {
    let mut cands = Vec::new();
    for (i, m) in set.modes.iter().enumerate() {
        if m.kind == crate::solvers::modal::ModeKind::Rigid {
            continue;
        }
        let iso: f64 = m
            .strain_energy
            .iter()
            .filter(|e| mounts.contains(&e.name.as_str()))
            .map(|e| e.fraction)
            .sum();
        let ke: f64 = assembly.bodies.iter().map(|b| m.kinetic_fraction(b)).sum();
        // the case's motion (real part of the undamped shape), moved to the assembly CM
        let u = Vector3::new(m.shape[case].re, m.shape[case + 1].re, m.shape[case + 2].re);
        let th = Vector3::new(
            m.shape[case + 3].re,
            m.shape[case + 4].re,
            m.shape[case + 5].re,
        );
        let ucm = u + th.cross(lever);
        let x = Vector6::new(ucm[0], ucm[1], ucm[2], th[0], th[1], th[2]);
        let xx = x.dot(&(mm * x));
        let mac: [f64; 6] = std::array::from_fn(|k| {
            let p = &phis[k];
            let a = p.dot(&(mm * x));
            let v = a * a / (p.dot(&(mm * p)) * xx);
            if v.is_finite() { v } else { 0.0 }
        });
        cands.push(Cand {
            index: i,
            iso,
            ke,
            rigid: xx,
            mac,
        });
    }
    cands
}

/// The 6x6 modes paired with full-model modes `cands` of `set`, ascending frequency; an
/// error if fewer than six pairs reach `study.min_mac`.
fn pair_modes(
    cands: &[Cand],
    set: &ModeSet,
    coupled: &[CoupledMode],
    study: &SuspensionStudy,
    name: &str,
) -> Result<Vec<FullSuspensionMode>, SuspensionFullError> {
    // Pair each 6x6 mode with one full-model mode, best pairs first, by the participation
    // `MAC x rigid share = (phi_k^T M6 x)^2` (both unit modal mass): how much of the 6x6
    // mode's rigid motion the full mode carries. MAC alone would also pick gear modes in
    // which the case barely moves (its tiny motion can still be parallel to a 6x6 mode). Where the line stiffens a direction (the case
    // tilts carry the bull gear and so the shaft line), the paired mode moves up and
    // keeps little strain energy in the isolators: reported, not hidden.
    let mut pairs: Vec<(f64, usize, usize)> = cands
        .iter()
        .enumerate()
        .flat_map(|(c, x)| (0..6).map(move |k| (x.mac[k] * x.rigid, c, k)))
        .collect();
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let (mut used_c, mut used_k) = (vec![false; cands.len()], [false; 6]);
    let mut out = Vec::new();
    for (score, c, k) in pairs {
        if used_c[c] || used_k[k] || cands[c].mac[k] < study.min_mac {
            continue;
        }
        let _ = score;
        used_c[c] = true;
        used_k[k] = true;
        let x = &cands[c];
        out.push(FullSuspensionMode {
            frequency_hz: set.modes[x.index].natural_frequency_hz,
            isolator_energy: x.iso,
            assembly_kinetic_energy: x.ke,
            coupled_index: k,
            mac: x.mac[k],
            rigid_share: x.rigid,
            direction: coupled[k].direction,
            mode_index: x.index,
        });
    }
    if out.len() < 6 {
        return Err(SuspensionFullError::TooFewModes {
            scenario: name.into(),
            found: out.len(),
            min_mac: study.min_mac,
        });
    }
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(out)
}
