//! Campbell diagrams: modes over a speed range, tracked through crossings and veering by
//! the modal assurance criterion (MAC), with forward/backward whirl labels,
//! torsional/axial/lateral classification, excitation orders and critical speeds.
//!
//! # Speed sweep
//! The base state (normally the direct steady state) fixes the configuration, the
//! constraint forces and the speed *pattern*; speed `n` of the reference body scales every
//! velocity by `s = n / n_base`, so gear ratios stay. Everything that depends on velocity is
//! re-linearised at each speed (gyroscopic and centrifugal terms, the kinematic coupling,
//! speed-dependent loads such as a propeller law); the deflections and preloads stay those
//! of the base state (a frozen configuration: re-solve the steady state per speed when the
//! load-dependent stiffness matters).
//!
//! # Tracking
//! At each speed the oscillatory modes are matched to the tracks alive at the previous
//! speed by maximising the total mass-weighted MAC,
//! `MAC(a, b) = |a^H M_r b|^2 / ((a^H M_r a)(b^H M_r b))` (Allemang, Sound & Vibration 37
//! (2003)), with an optimal assignment (Kuhn-Munkres). A true crossing keeps each mode's
//! shape, so the tracks cross; in a veering the shapes rotate continuously along each
//! branch, so with a fine enough speed step the tracks follow the branches. A match below
//! [`CampbellOptions::min_mac`] ends the old track and starts a new one.
//!
//! # Orders and critical speeds
//! An order line is `f = multiple * n_body / 60` (1x of any body, mesh frequency = teeth x
//! pinion speed). A critical speed is a sign change of `f_track - f_order` between adjacent
//! speeds, located by linear interpolation (exact for straight curves; error
//! `~ dn^2 |f''| / 8` otherwise).
//!
//! # Example: the gear pair from rest to twice its steady speed
//! ```
//! use driveline::reference::GearPair;
//! use driveline::solvers::campbell::{CampbellOptions, ExcitationOrder};
//! use driveline::solvers::steady::{SteadyOptions};
//! use driveline::model::State;
//!
//! let model = GearPair::benchmark().builder().compile().unwrap();
//! let mut base = State::initial(&model);
//! base.set_angular_velocity(&model, "pinion", [200.0, 0.0, 0.0]).unwrap();
//! base.set_angular_velocity(&model, "gear", [-50.0, 0.0, 0.0]).unwrap();
//! SteadyOptions::default().solve(&model, &model.params(), &mut base).unwrap();
//! let mut opts = CampbellOptions::new("pinion", CampbellOptions::rpm_range(0.0, 8000.0, 9));
//! opts.orders = vec![ExcitationOrder::once_per_revolution("pinion")];
//! let diagram = opts.run(&model, &model.params(), &base).unwrap();
//! assert_eq!(diagram.speeds_rpm.len(), 9);
//! // the 10 oscillatory modes of the pair, each followed over the whole sweep
//! assert_eq!(diagram.tracks.len(), 10);
//! assert!(diagram.tracks.iter().all(|t| t.points.iter().all(|p| p.is_some())));
//! let json = serde_json::to_string(&diagram).unwrap();
//! assert!(json.contains("\"1x pinion\""));
//! ```

mod tracking;

use tracking::Tracker;
pub use tracking::track_modes;

use crate::model::{Model, Params, State};
use crate::solvers::linearize::{LinearError, LinearizeOptions, linearize};
use crate::solvers::modal::{ModalOptions, ModeSet, MotionKind, Whirl};
use faer::Mat;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// An excitation order: `multiple` times the rotational frequency of `body`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExcitationOrder {
    /// Label for reports, e.g. `"1x HSP_R"` or `"mesh 1RG_UR"`.
    pub label: String,
    /// The body whose speed the order follows.
    pub body: String,
    /// Events per revolution of `body` (1 for unbalance, teeth for a mesh).
    pub multiple: f64,
}

impl ExcitationOrder {
    /// Once per revolution of `body` (unbalance, misalignment).
    pub fn once_per_revolution(body: &str) -> Self {
        Self::harmonic(body, 1.0)
    }
    /// `n` times per revolution of `body`, labelled `"{n}x {body}"`.
    pub fn harmonic(body: &str, n: f64) -> Self {
        Self {
            label: format!("{n}x {body}"),
            body: body.into(),
            multiple: n,
        }
    }
    /// Mesh frequency: `teeth` x the speed of the pinion `pinion` (labelled `label`).
    pub fn mesh(label: &str, pinion: &str, teeth: u32) -> Self {
        Self {
            label: label.into(),
            body: pinion.into(),
            multiple: f64::from(teeth),
        }
    }
}

/// Options of a Campbell sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct CampbellOptions {
    /// The body whose speed (rpm) the sweep is expressed in.
    pub reference_body: String,
    /// Speeds of the reference body (rpm), in sweep order.
    pub speeds_rpm: Vec<f64>,
    /// Excitation orders to draw and intersect.
    pub orders: Vec<ExcitationOrder>,
    /// Modal options at each speed (frequency limit, rigid tolerance, whirl threshold).
    /// The method is forced to damped: spin makes the problem gyroscopic.
    pub modal: ModalOptions,
    /// Linearisation options.
    pub linearize: LinearizeOptions,
    /// Smallest MAC accepted as the same mode at the next speed.
    pub min_mac: f64,
    /// Solve the speeds in parallel (rayon).
    pub parallel: bool,
}

impl CampbellOptions {
    /// A sweep of `reference_body` over `speeds_rpm`, no orders, no frequency limit, no
    /// energy shares (they are not needed for tracking).
    pub fn new(reference_body: &str, speeds_rpm: Vec<f64>) -> Self {
        Self {
            reference_body: reference_body.into(),
            speeds_rpm,
            orders: Vec::new(),
            modal: ModalOptions {
                energies: false,
                ..ModalOptions::default()
            },
            linearize: LinearizeOptions::default(),
            // 0.3: consecutive shapes of one mode stay above 0.9 at practical speed steps,
            // while unrelated modes are near 0; a degenerate pair split by spin gives 0.5.
            min_mac: 0.3,
            parallel: true,
        }
    }
    /// `n` equally spaced speeds from `from` to `to` (rpm), both included.
    pub fn rpm_range(from: f64, to: f64, n: usize) -> Vec<f64> {
        match n {
            0 => Vec::new(),
            1 => vec![from],
            _ => (0..n)
                .map(|i| from + (to - from) * i as f64 / (n - 1) as f64)
                .collect(),
        }
    }
}

/// One tracked mode at one speed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackPoint {
    /// Damped frequency (Hz).
    pub frequency_hz: f64,
    /// Natural frequency (Hz).
    pub natural_frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// Whirl sense.
    pub whirl: Whirl,
    /// Whirl ratio in [-1, 1].
    pub whirl_ratio: f64,
    /// Dominant motion.
    pub motion_kind: MotionKind,
    /// MAC with the track's point at the previous speed (1 at its first point).
    pub mac: f64,
    /// Growth rate `Re s` (1/s): positive for a growing mode.
    pub growth_rate_per_s: f64,
    /// Whether the mode grows here (`Re s > 0` beyond round-off, [`crate::solvers::modal::Mode::unstable`]).
    pub unstable: bool,
}

/// A mode followed over the speeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeTrack {
    /// Track number.
    pub id: usize,
    /// Point at each speed (`None` where the mode is not in the set: outside the frequency
    /// limit, not yet or no longer tracked).
    pub points: Vec<Option<TrackPoint>>,
    /// Most frequent whirl label along the track.
    pub whirl: Whirl,
    /// Most frequent motion class along the track.
    pub motion_kind: MotionKind,
}

impl ModeTrack {
    /// Frequencies (Hz) where the track exists.
    pub fn frequencies_hz(&self) -> Vec<Option<f64>> {
        self.points
            .iter()
            .map(|p| p.map(|p| p.frequency_hz))
            .collect()
    }
}

/// An excitation order line over the speeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OrderLine {
    /// The order.
    pub order: ExcitationOrder,
    /// Its frequency at each speed (Hz).
    pub frequencies_hz: Vec<f64>,
}

/// A crossing of a mode track with an order line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriticalSpeed {
    /// Order label.
    pub order: String,
    /// Track id.
    pub track: usize,
    /// Speed of the reference body (rpm).
    pub speed_rpm: f64,
    /// Speed of the order's body (rpm).
    pub body_speed_rpm: f64,
    /// Frequency at the crossing (Hz).
    pub frequency_hz: f64,
    /// Damping ratio of the mode there (interpolated).
    pub damping_ratio: f64,
    /// Whirl sense of the mode at the nearer speed.
    pub whirl: Whirl,
    /// Motion class at the nearer speed.
    pub motion_kind: MotionKind,
}

/// Where a tracked mode starts to grow.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InstabilityOnset {
    /// Track id.
    pub track: usize,
    /// Speed of the reference body (rpm) where the growth rate crosses zero, interpolated
    /// linearly between the last stable and the first unstable speed; the first speed of
    /// the sweep when the mode is unstable there already (`at_sweep_start`).
    pub speed_rpm: f64,
    /// Whether the mode is already unstable at the first speed where it is tracked (the
    /// onset is then at or below `speed_rpm`, outside the sweep or before the track starts).
    pub at_sweep_start: bool,
    /// Damped frequency there (Hz, interpolated).
    pub frequency_hz: f64,
    /// Whirl sense at the first unstable speed.
    pub whirl: Whirl,
    /// Motion class at the first unstable speed.
    pub motion_kind: MotionKind,
}

/// The stability of the sweep: every tracked mode's onset of growth.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CampbellStability {
    /// The lowest onset speed over all tracks (`None`: every tracked mode decays at every
    /// speed).
    pub onset: Option<InstabilityOnset>,
    /// The onset of each track that grows somewhere, ascending speed.
    pub unstable_tracks: Vec<InstabilityOnset>,
}

/// The first speed of `track` where its growth rate becomes positive (see
/// [`InstabilityOnset`]); `None` when it decays everywhere.
fn onset(track: &ModeTrack, rpm: &[f64]) -> Option<InstabilityOnset> {
    let k = track
        .points
        .iter()
        .position(|p| p.is_some_and(|p| p.unstable))?;
    let b = track.points[k]?;
    let prev = k.checked_sub(1).and_then(|j| track.points[j]);
    let (speed_rpm, frequency_hz, at_sweep_start) = match prev {
        Some(a) => {
            // the zero of the growth rate between the two speeds (a decays, b grows)
            let (ga, gb) = (a.growth_rate_per_s, b.growth_rate_per_s);
            let x = if gb > ga {
                (-ga / (gb - ga)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            (
                rpm[k - 1] + x * (rpm[k] - rpm[k - 1]),
                a.frequency_hz + x * (b.frequency_hz - a.frequency_hz),
                false,
            )
        }
        None => (rpm[k], b.frequency_hz, true),
    };
    Some(InstabilityOnset {
        track: track.id,
        speed_rpm,
        at_sweep_start,
        frequency_hz,
        whirl: b.whirl,
        motion_kind: b.motion_kind,
    })
}

/// The onsets of instability of `tracks` over `rpm`.
pub fn stability(tracks: &[ModeTrack], rpm: &[f64]) -> CampbellStability {
    let mut unstable_tracks: Vec<InstabilityOnset> =
        tracks.iter().filter_map(|t| onset(t, rpm)).collect();
    unstable_tracks.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    CampbellStability {
        onset: unstable_tracks.first().cloned(),
        unstable_tracks,
    }
}

/// A Campbell diagram.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CampbellDiagram {
    /// Reference body.
    pub reference_body: String,
    /// Its speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Tracked oscillatory modes.
    pub tracks: Vec<ModeTrack>,
    /// Order lines.
    pub orders: Vec<OrderLine>,
    /// Critical speeds, ascending speed.
    pub critical_speeds: Vec<CriticalSpeed>,
    /// Number of rigid modes at each speed.
    pub rigid_modes: Vec<usize>,
    /// Number of overdamped (real) modes at each speed.
    pub overdamped_modes: Vec<usize>,
    /// Onset of instability of the tracked modes.
    pub stability: CampbellStability,
}

/// Spin rate (rad/s) of node `name` in `state`.
fn body_rate(model: &Model, state: &State, name: &str) -> Result<f64, LinearError> {
    let id = model.node_id(name).ok_or_else(|| LinearError::Unknown {
        kind: "body",
        name: name.into(),
        hint: String::new(),
    })?;
    let node = &model.nodes()[id.0];
    if !node.is_rigid() {
        return Err(LinearError::InvalidInput(format!(
            "'{name}' is not a rigid body: it has no speed"
        )));
    }
    let o = node.dof_offset + 3;
    Ok(nalgebra::Vector3::new(state.v[o], state.v[o + 1], state.v[o + 2]).norm())
}

/// The state at speed scale `s`: every velocity scaled, configuration and multipliers kept.
pub fn scaled_state(base: &State, s: f64) -> State {
    let mut st = base.clone();
    st.v.iter_mut().for_each(|v| *v *= s);
    st.vdot.iter_mut().for_each(|v| *v *= s * s);
    st.a.iter_mut().for_each(|v| *v *= s * s);
    st
}

/// Linearise and solve the modes at each speed scale of `base` (damped: spin makes the
/// problem gyroscopic), in parallel when asked. Returns the mode sets and the reduced mass
/// (the same at every speed: the configuration is frozen).
pub fn sweep_modes(
    model: &Model,
    params: &Params,
    base: &State,
    scales: &[f64],
    lin_opts: &LinearizeOptions,
    modal: &ModalOptions,
    parallel: bool,
) -> Result<(Vec<ModeSet>, Mat<f64>), LinearError> {
    let mut sets = Vec::with_capacity(scales.len());
    let mut mass = None;
    sweep(
        model,
        params,
        base,
        scales,
        lin_opts,
        modal,
        parallel,
        false,
        |set, m| {
            if mass.is_none() {
                mass = Some(m.clone());
            }
            sets.push(set);
        },
    )?;
    Ok((sets, mass.unwrap_or_else(|| Mat::zeros(0, 0))))
}

/// Solve the speeds in chunks (in parallel within a chunk) and hand each mode set, in
/// speed order, to `sink` with the reduced mass; memory stays that of one chunk. With
/// `strip`, the DOF-space shapes are dropped (tracking needs the reduced ones only).
#[allow(clippy::too_many_arguments)]
fn sweep(
    model: &Model,
    params: &Params,
    base: &State,
    scales: &[f64],
    lin_opts: &LinearizeOptions,
    modal: &ModalOptions,
    parallel: bool,
    strip: bool,
    mut sink: impl FnMut(ModeSet, &Mat<f64>),
) -> Result<(), LinearError> {
    let modal = ModalOptions {
        method: crate::solvers::modal::ModalMethod::Damped,
        ..modal.clone()
    };
    let one = |&s: &f64| -> Result<(ModeSet, Mat<f64>), LinearError> {
        let st = scaled_state(base, s);
        let lin = linearize(model, params, &st, lin_opts)?;
        let mut set = modal.modes(&lin)?;
        if strip {
            set.modes.iter_mut().for_each(|m| m.shape = Vec::new());
        }
        Ok((set, lin.reduced_mass().clone()))
    };
    let chunk = if parallel {
        4 * rayon::current_num_threads().max(1)
    } else {
        1
    };
    for part in scales.chunks(chunk) {
        let solved: Vec<(ModeSet, Mat<f64>)> = if parallel {
            part.par_iter().map(one).collect::<Result<_, _>>()?
        } else {
            part.iter().map(one).collect::<Result<_, _>>()?
        };
        for (set, m) in solved {
            sink(set, &m);
        }
    }
    Ok(())
}

impl CampbellOptions {
    /// The Campbell diagram of `model` with `params` about `base` (see the module docs).
    pub fn run(
        &self,
        model: &Model,
        params: &Params,
        base: &State,
    ) -> Result<CampbellDiagram, LinearError> {
        campbell(model, params, base, self)
    }
}

fn campbell(
    model: &Model,
    params: &Params,
    base: &State,
    opts: &CampbellOptions,
) -> Result<CampbellDiagram, LinearError> {
    crate::solvers::linearize::check_state(model, base)?;
    if opts.speeds_rpm.is_empty() || opts.speeds_rpm.iter().any(|v| !v.is_finite()) {
        return Err(LinearError::InvalidInput(
            "the speed list must be non-empty and finite".into(),
        ));
    }
    if !(0.0..1.0).contains(&opts.min_mac) {
        return Err(LinearError::InvalidInput(format!(
            "min_mac must be in [0, 1), got {}",
            opts.min_mac
        )));
    }
    let w_ref = body_rate(model, base, &opts.reference_body)?;
    if w_ref.is_nan() || w_ref <= 0.0 {
        return Err(LinearError::InvalidInput(format!(
            "the reference body '{}' does not turn in the base state: give the base state its speed pattern (e.g. the steady state)",
            opts.reference_body
        )));
    }
    let n_ref = w_ref * 30.0 / PI;
    let scales: Vec<f64> = opts.speeds_rpm.iter().map(|n| n / n_ref).collect();
    let mut orders = Vec::with_capacity(opts.orders.len());
    let mut ratios = Vec::with_capacity(opts.orders.len());
    for o in &opts.orders {
        if !(o.multiple.is_finite() && o.multiple > 0.0) {
            return Err(LinearError::InvalidInput(format!(
                "order '{}' needs a positive multiple, got {}",
                o.label, o.multiple
            )));
        }
        let w = body_rate(model, base, &o.body)?;
        ratios.push(w / w_ref);
        orders.push(OrderLine {
            order: o.clone(),
            frequencies_hz: scales
                .iter()
                .map(|s| o.multiple * s.abs() * w / (2.0 * PI))
                .collect(),
        });
    }
    let mut tracker = Tracker::new(scales.len(), opts.min_mac);
    let mut rigid_modes = Vec::with_capacity(scales.len());
    let mut overdamped_modes = Vec::with_capacity(scales.len());
    sweep(
        model,
        params,
        base,
        &scales,
        &opts.linearize,
        &opts.modal,
        opts.parallel,
        true,
        |set, mass| {
            rigid_modes.push(set.rigid_count());
            overdamped_modes.push(
                set.modes
                    .iter()
                    .filter(|m| m.kind == crate::solvers::modal::ModeKind::Overdamped)
                    .count(),
            );
            tracker.push(&set, mass);
        },
    )?;
    let tracks = tracker.finish();
    let critical_speeds = critical_speeds(&tracks, &orders, &ratios, &opts.speeds_rpm);
    let stability = stability(&tracks, &opts.speeds_rpm);
    Ok(CampbellDiagram {
        stability,
        reference_body: opts.reference_body.clone(),
        speeds_rpm: opts.speeds_rpm.clone(),
        rigid_modes,
        overdamped_modes,
        tracks,
        orders,
        critical_speeds,
    })
}

/// Crossings of tracks with order lines; `ratios[i]` is order `i`'s body speed per unit
/// reference speed.
fn critical_speeds(
    tracks: &[ModeTrack],
    orders: &[OrderLine],
    ratios: &[f64],
    rpm: &[f64],
) -> Vec<CriticalSpeed> {
    let mut out = Vec::new();
    for (o, &ratio) in orders.iter().zip(ratios) {
        for t in tracks {
            for k in 0..rpm.len().saturating_sub(1) {
                let (Some(a), Some(b)) = (t.points[k], t.points[k + 1]) else {
                    continue;
                };
                let ga = a.frequency_hz - o.frequencies_hz[k];
                let gb = b.frequency_hz - o.frequencies_hz[k + 1];
                // a zero at a grid point counts once: as the left end of its interval
                if !(ga == 0.0 || ga * gb < 0.0) {
                    continue;
                }
                let x = if ga == 0.0 { 0.0 } else { ga / (ga - gb) };
                let speed = rpm[k] + x * (rpm[k + 1] - rpm[k]);
                let near = if x <= 0.5 { a } else { b };
                out.push(CriticalSpeed {
                    order: o.order.label.clone(),
                    track: t.id,
                    speed_rpm: speed,
                    body_speed_rpm: speed.abs() * ratio,
                    frequency_hz: o.frequencies_hz[k]
                        + x * (o.frequencies_hz[k + 1] - o.frequencies_hz[k]),
                    damping_ratio: a.damping_ratio + x * (b.damping_ratio - a.damping_ratio),
                    whirl: near.whirl,
                    motion_kind: near.motion_kind,
                });
            }
        }
    }
    out.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    out
}
