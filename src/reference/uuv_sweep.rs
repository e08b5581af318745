//! The stiffness x speed x order grid of the UUV shaft paper (section 5 and Fig. 11): the
//! forced response of the reference shaft ([`super::uuv`]) at every point, on the study
//! engine ([`crate::analyses::study`]): serial or parallel (rayon), or split into shards
//! (`--shard i/n`: a job array computes shard `i` of `n`, [`merge`] joins them). Every
//! point is a pure function of the spec and its index and the modal models come from a
//! deterministic single-threaded solver, so serial, parallel and sharded runs give bitwise
//! identical results.
//!
//! ```
//! use driveline::analyses::study::Shard;
//! use driveline::reference::uuv_sweep::{self, SweepSpec};
//! let mut spec = SweepSpec::seed001();
//! spec.stiffness_nm_per_deg = vec![300.0, 1000.0];
//! spec.speeds_rpm = vec![12_000.0, 24_000.0];
//! spec.max_element_length = 5e-3; // a coarse mesh keeps the example fast
//! let whole = uuv_sweep::run(&spec, true).unwrap();
//! let parts: Vec<_> = (0..3)
//!     .map(|i| uuv_sweep::run_shard(&spec, Shard::new(i, 3).unwrap()).unwrap())
//!     .collect();
//! assert_eq!(uuv_sweep::merge(parts).unwrap(), whole);
//! ```

use super::uuv;
use crate::analyses::study::{self, Shard, ShardRun, Study, StudyError};
use crate::analyses::torsional;
use crate::analyses::torsional::{ForcedPoint, ModalModel, TimeDomainOptions, TorsionalError};
use serde::{Deserialize, Serialize};

/// Errors of the sweeps.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The grid has no point.
    #[error("sweep spec: the grid is empty")]
    EmptyGrid,
    /// A stiffness is not finite and positive.
    #[error("sweep spec: stiffness {0} N m/deg must be finite and > 0")]
    Stiffness(f64),
    /// A speed is not finite and positive.
    #[error("sweep spec: speed {0} rpm must be finite and > 0")]
    Speed(f64),
    /// Order 0 among the orders.
    #[error("sweep spec: order 0 has no excitation frequency")]
    ZeroOrder,
    /// The element length bound is not finite and positive.
    #[error("sweep spec: element length {0} m")]
    ElementLength(f64),
    /// A shard designation is invalid, or shards do not fit together.
    #[error(transparent)]
    Study(#[from] StudyError),
    /// A point failed.
    #[error("sweep point {index}: {source}")]
    Point {
        /// the point's index in the grid
        index: usize,
        /// the failure
        source: TorsionalError,
    },
}

/// The grid: every stiffness x every speed x every order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    /// coupling stiffnesses (N m/deg, the paper's unit)
    pub stiffness_nm_per_deg: Vec<f64>,
    /// shaft speeds (rpm)
    pub speeds_rpm: Vec<f64>,
    /// excitation orders (1 = once per revolution)
    pub orders: Vec<u32>,
    /// also run each point in the time domain (RMS, PPV, FFA of the simulated signal)
    pub time_domain: Option<TimeDomainOptions>,
    /// element length bound of the torsional FE (m)
    pub max_element_length: f64,
}

impl SweepSpec {
    /// The UUV shaft paper's grid: k = 300..1000 N m/deg (8 values) x 12 000..60 000 rpm
    /// (9 values), orders 1x and 2x, closed form, 1.25 mm elements (`docs/reference-uuv.md`).
    pub fn seed001() -> Self {
        Self {
            stiffness_nm_per_deg: uuv::STIFFNESS_NM_PER_DEG[1..].to_vec(),
            speeds_rpm: uuv::SPEEDS_RPM.to_vec(),
            orders: vec![1, 2],
            time_domain: None,
            max_element_length: 1.25e-3,
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.stiffness_nm_per_deg.len() * self.speeds_rpm.len() * self.orders.len()
    }

    /// True if the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `(stiffness index, speed index, order index)` of point `i`; the order varies
    /// fastest, then the speed.
    pub fn indices(&self, i: usize) -> (usize, usize, usize) {
        let (ns, no) = (self.speeds_rpm.len(), self.orders.len());
        (i / (ns * no), (i / no) % ns, i % no)
    }

    fn validate(&self) -> Result<(), SweepError> {
        if self.is_empty() {
            return Err(SweepError::EmptyGrid);
        }
        let positive = |v: &f64| v.is_finite() && *v > 0.0;
        if let Some(&k) = self.stiffness_nm_per_deg.iter().find(|k| !positive(k)) {
            return Err(SweepError::Stiffness(k));
        }
        if let Some(&s) = self.speeds_rpm.iter().find(|s| !positive(s)) {
            return Err(SweepError::Speed(s));
        }
        if self.orders.contains(&0) {
            return Err(SweepError::ZeroOrder);
        }
        if !positive(&self.max_element_length) {
            return Err(SweepError::ElementLength(self.max_element_length));
        }
        Ok(())
    }
}

impl Study for SweepSpec {
    fn point_count(&self) -> usize {
        self.len()
    }
}

/// A finished sweep, points in grid order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepResult {
    /// the grid
    pub spec: SweepSpec,
    /// one result per grid point
    pub points: Vec<ForcedPoint>,
}

impl SweepResult {
    /// A heat map of the closed-form amplitude (deg) for one order: rows follow the
    /// stiffness, columns the speed (the paper's Fig. 11).
    pub fn heat_map(&self, order: u32) -> Option<Vec<Vec<f64>>> {
        let io = self.spec.orders.iter().position(|&o| o == order)?;
        let (nk, ns) = (
            self.spec.stiffness_nm_per_deg.len(),
            self.spec.speeds_rpm.len(),
        );
        let no = self.spec.orders.len();
        Some(
            (0..nk)
                .map(|k| {
                    (0..ns)
                        .map(|s| self.points[(k * ns + s) * no + io].amplitude_deg)
                        .collect()
                })
                .collect(),
        )
    }
}

/// The points of one shard, with their grid indices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepShard {
    /// the grid
    pub spec: SweepSpec,
    /// which shard
    pub shard: Shard,
    /// `(grid index, result)`, ascending
    pub points: Vec<(usize, ForcedPoint)>,
}

fn evaluate(
    spec: &SweepSpec,
    models: &[Option<ModalModel>],
    i: usize,
) -> Result<ForcedPoint, SweepError> {
    let (ik, is, io) = spec.indices(i);
    let model = models[ik]
        .as_ref()
        .expect("model computed for every needed stiffness");
    let (rpm, order) = (spec.speeds_rpm[is], spec.orders[io]);
    let mut p = torsional::forced_closed_form(model, rpm, order);
    p.stiffness_nm_per_deg = spec.stiffness_nm_per_deg[ik];
    if let Some(opts) = &spec.time_domain {
        let (m, _, _) = torsional::forced_time_domain(model, rpm, order, opts)
            .map_err(|source| SweepError::Point { index: i, source })?;
        p.time_domain = Some(m);
    }
    Ok(p)
}

/// Compute the points `idx` (ascending): modal models for the stiffnesses they need, then
/// the points, both on the study engine (first failure in grid order).
fn compute(
    spec: &SweepSpec,
    idx: &[usize],
    parallel: bool,
) -> Result<Vec<ForcedPoint>, SweepError> {
    spec.validate()?;
    let mut need: Vec<usize> = idx.iter().map(|&i| spec.indices(i).0).collect();
    need.sort_unstable();
    need.dedup();
    let built = study::evaluate(&need, parallel, |k| {
        let ks = uuv::stiffness_from_nm_per_deg(spec.stiffness_nm_per_deg[k]);
        ModalModel::uuv(ks, spec.max_element_length).map_err(|source| SweepError::Point {
            // the first point that needs this model
            index: idx
                .iter()
                .copied()
                .find(|&i| spec.indices(i).0 == k)
                .unwrap_or(0),
            source,
        })
    })?;
    let mut models: Vec<Option<ModalModel>> = vec![None; spec.stiffness_nm_per_deg.len()];
    for (k, m) in need.into_iter().zip(built) {
        models[k] = Some(m);
    }
    study::evaluate(idx, parallel, |i| evaluate(spec, &models, i))
}

/// The whole grid, serially or in parallel (rayon).
pub fn run(spec: &SweepSpec, parallel: bool) -> Result<SweepResult, SweepError> {
    let idx = study::indices(spec.len(), None)?;
    Ok(SweepResult {
        spec: spec.clone(),
        points: compute(spec, &idx, parallel)?,
    })
}

/// One shard of the grid (computed in parallel inside the shard).
pub fn run_shard(spec: &SweepSpec, shard: Shard) -> Result<SweepShard, SweepError> {
    let idx = study::indices(spec.len(), Some(shard))?;
    let pts = compute(spec, &idx, true)?;
    Ok(SweepShard {
        spec: spec.clone(),
        shard,
        points: idx.into_iter().zip(pts).collect(),
    })
}

/// Join the shards of one sweep ([`study::merge`]: same spec and shard count, each shard
/// once, every point present exactly once).
pub fn merge(shards: Vec<SweepShard>) -> Result<SweepResult, SweepError> {
    let runs = shards.into_iter().map(|s| ShardRun {
        study: s.spec,
        shard: s.shard,
        points: s.points,
    });
    let (spec, points) = study::merge(runs)?;
    Ok(SweepResult { spec, points })
}
