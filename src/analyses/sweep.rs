//! Parallel parameter sweeps (seed 001, section 5 and Fig. 11): the forced response of the
//! UUV shaft over coupling stiffness x speed x excitation order, computed with rayon, and
//! the same grid split into shards (`--shard i/n`: a job array computes shard `i` of `n`,
//! [`merge`] joins them). Every point is a pure function of the spec and its index, and the
//! modal models are computed by a deterministic single-threaded solver, so serial,
//! parallel and sharded runs give bitwise identical results.
//!
//! ```
//! use driveline::analyses::sweep::{self, Shard, SweepSpec};
//! let mut spec = SweepSpec::seed001();
//! spec.stiffness_nm_per_deg = vec![300.0, 1000.0];
//! spec.speeds_rpm = vec![12_000.0, 24_000.0];
//! spec.max_element_length = 5e-3; // a coarse mesh keeps the example fast
//! let whole = sweep::run(&spec, true).unwrap();
//! let parts: Vec<_> = (0..3)
//!     .map(|i| sweep::run_shard(&spec, Shard::new(i, 3).unwrap()).unwrap())
//!     .collect();
//! assert_eq!(sweep::merge(parts).unwrap(), whole);
//! ```

use crate::analyses::torsional;
use crate::analyses::torsional::{ForcedPoint, ModalModel, TimeDomainOptions, TorsionalError};
use crate::reference::uuv;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Errors of the sweeps.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The spec is invalid.
    #[error("sweep spec: {0}")]
    InvalidSpec(String),
    /// A shard designation is invalid.
    #[error("shard: {0}")]
    InvalidShard(String),
    /// Shards do not fit together.
    #[error("merge: {0}")]
    Merge(String),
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
    /// coupling stiffnesses (N m/deg, the seed's unit)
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
    /// Seed 001's grid: k = 300..1000 N m/deg (8 values) x 12 000..60 000 rpm (9 values),
    /// orders 1x and 2x, closed form, 1.25 mm elements (`reference-uuv.md`).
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
        let bad = |s: String| Err(SweepError::InvalidSpec(s));
        if self.is_empty() {
            return bad("the grid is empty".into());
        }
        if let Some(k) = self
            .stiffness_nm_per_deg
            .iter()
            .find(|k| !(k.is_finite() && **k > 0.0))
        {
            return bad(format!("stiffness {k} N m/deg must be finite and > 0"));
        }
        if let Some(s) = self
            .speeds_rpm
            .iter()
            .find(|s| !(s.is_finite() && **s > 0.0))
        {
            return bad(format!("speed {s} rpm must be finite and > 0"));
        }
        if self.orders.contains(&0) {
            return bad("order 0 has no excitation frequency".into());
        }
        if !(self.max_element_length.is_finite() && self.max_element_length > 0.0) {
            return bad(format!("element length {} m", self.max_element_length));
        }
        Ok(())
    }
}

/// Shard `index` of `count` (0-based): the points whose grid index is `index` modulo
/// `count` (round robin, so every shard gets a share of every stiffness).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// which shard, `0 <= index < count`
    pub index: usize,
    /// number of shards
    pub count: usize,
}

impl Shard {
    /// A shard, checked.
    pub fn new(index: usize, count: usize) -> Result<Self, SweepError> {
        if count == 0 || index >= count {
            return Err(SweepError::InvalidShard(format!(
                "shard {index}/{count}: need 0 <= i < n"
            )));
        }
        Ok(Self { index, count })
    }

    /// Parse `"i/n"` (0-based `i`), the command line's `--shard` value.
    pub fn parse(s: &str) -> Result<Self, SweepError> {
        let (a, b) = s
            .split_once('/')
            .ok_or_else(|| SweepError::InvalidShard(format!("'{s}' is not of the form i/n")))?;
        let p = |t: &str| {
            t.trim()
                .parse::<usize>()
                .map_err(|_| SweepError::InvalidShard(format!("'{t}' in '{s}' is not an integer")))
        };
        Self::new(p(a)?, p(b)?)
    }

    fn contains(&self, i: usize) -> bool {
        i % self.count == self.index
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
    /// stiffness, columns the speed (seed 001 Fig. 11).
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
/// the points, both in parallel when `parallel`. The first failure in grid order is
/// returned, so errors are deterministic too.
fn compute(
    spec: &SweepSpec,
    idx: &[usize],
    parallel: bool,
) -> Result<Vec<ForcedPoint>, SweepError> {
    spec.validate()?;
    let nk = spec.stiffness_nm_per_deg.len();
    let mut need = vec![false; nk];
    for &i in idx {
        need[spec.indices(i).0] = true;
    }
    let build = |k: usize| -> Result<Option<ModalModel>, SweepError> {
        if !need[k] {
            return Ok(None);
        }
        let ks = uuv::stiffness_from_nm_per_deg(spec.stiffness_nm_per_deg[k]);
        ModalModel::uuv(ks, spec.max_element_length)
            .map(Some)
            .map_err(|source| SweepError::Point {
                index: idx
                    .iter()
                    .copied()
                    .find(|&i| spec.indices(i).0 == k)
                    .unwrap_or(0),
                source,
            })
    };
    let models: Vec<Result<Option<ModalModel>, SweepError>> = if parallel {
        (0..nk).into_par_iter().map(build).collect()
    } else {
        (0..nk).map(build).collect()
    };
    let models: Vec<Option<ModalModel>> = models.into_iter().collect::<Result<_, _>>()?;
    let out: Vec<Result<ForcedPoint, SweepError>> = if parallel {
        idx.par_iter()
            .map(|&i| evaluate(spec, &models, i))
            .collect()
    } else {
        idx.iter().map(|&i| evaluate(spec, &models, i)).collect()
    };
    out.into_iter().collect()
}

/// The whole grid, serially or in parallel (rayon).
pub fn run(spec: &SweepSpec, parallel: bool) -> Result<SweepResult, SweepError> {
    let idx: Vec<usize> = (0..spec.len()).collect();
    Ok(SweepResult {
        spec: spec.clone(),
        points: compute(spec, &idx, parallel)?,
    })
}

/// One shard of the grid (computed in parallel inside the shard).
pub fn run_shard(spec: &SweepSpec, shard: Shard) -> Result<SweepShard, SweepError> {
    let idx: Vec<usize> = (0..spec.len()).filter(|&i| shard.contains(i)).collect();
    let pts = compute(spec, &idx, true)?;
    Ok(SweepShard {
        spec: spec.clone(),
        shard,
        points: idx.into_iter().zip(pts).collect(),
    })
}

/// Join the shards of one sweep: same spec and shard count, each shard once, every point
/// present exactly once.
pub fn merge(shards: Vec<SweepShard>) -> Result<SweepResult, SweepError> {
    let first = shards
        .first()
        .ok_or_else(|| SweepError::Merge("no shards".into()))?;
    let spec = first.spec.clone();
    let count = first.shard.count;
    let mut seen = vec![false; count];
    let mut slots: Vec<Option<ForcedPoint>> = vec![None; spec.len()];
    for s in shards {
        if s.spec != spec {
            return Err(SweepError::Merge("shards of different sweeps".into()));
        }
        if s.shard.count != count {
            return Err(SweepError::Merge(format!(
                "shard counts differ ({} and {count})",
                s.shard.count
            )));
        }
        if std::mem::replace(&mut seen[s.shard.index], true) {
            return Err(SweepError::Merge(format!(
                "shard {} given twice",
                s.shard.index
            )));
        }
        for (i, p) in s.points {
            if i >= slots.len() || !s.shard.contains(i) {
                return Err(SweepError::Merge(format!(
                    "point {i} does not belong to shard {}/{count}",
                    s.shard.index
                )));
            }
            slots[i] = Some(p);
        }
    }
    if let Some(m) = seen.iter().position(|s| !s) {
        return Err(SweepError::Merge(format!("shard {m}/{count} is missing")));
    }
    let points = slots
        .into_iter()
        .enumerate()
        .map(|(i, p)| p.ok_or_else(|| SweepError::Merge(format!("point {i} is missing"))))
        .collect::<Result<_, _>>()?;
    Ok(SweepResult { spec, points })
}
