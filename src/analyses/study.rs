//! The engine of studies on grids of independent points (parameter sweeps): which points a
//! shard holds, the evaluation of a set of points serially or in parallel, and the merge of
//! shard results into the whole grid.
//!
//! Determinism: a study's points are numbered `0..n` by its definition, and every point is
//! a pure function of the definition and its index (no shared state, no thread-dependent
//! reduction). [`evaluate`] returns the results in the order asked for and, if points fail,
//! the failure of the lowest index, whatever the thread count or the order in which threads
//! finish. So a serial run, a parallel run and merged shards ([`merge`]) give the same
//! results bit for bit, and the same error.
//!
//! Shards are round robin: shard `i` of `n` holds the points `i, i + n, i + 2n, ...`, so
//! every shard gets a share of every part of the grid (a job array of `n` jobs, one shard
//! each, takes about the same time per job).
//!
//! ```
//! use driveline::analyses::study::{self, Shard, ShardRun, Study};
//!
//! #[derive(Debug, Clone, PartialEq)]
//! struct Squares(usize);
//! impl Study for Squares {
//!     fn point_count(&self) -> usize {
//!         self.0
//!     }
//! }
//!
//! let def = Squares(10);
//! let square = |i: usize| -> Result<usize, std::convert::Infallible> { Ok(i * i) };
//! let all: Vec<usize> = (0..def.0).collect();
//! let whole = study::evaluate(&all, true, square).unwrap();
//! let shards: Vec<_> = (0..3)
//!     .map(|i| {
//!         let shard = Shard::new(i, 3).unwrap();
//!         let idx = study::indices(def.point_count(), Some(shard)).unwrap();
//!         let points = study::evaluate(&idx, true, square).unwrap();
//!         ShardRun { study: def.clone(), shard, points: idx.into_iter().zip(points).collect() }
//!     })
//!     .collect();
//! assert_eq!(study::merge(shards).unwrap(), (def, whole));
//! ```

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;

/// Errors of shard designations and of merging shard results.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A shard index outside `0..count` (or a count of zero).
    #[error("shard {index}/{count}: need 0 <= i < n")]
    ShardOutOfRange {
        /// the index given
        index: usize,
        /// the count given
        count: usize,
    },
    /// A shard designation that is not `i/n`.
    #[error("'{text}' is not of the form i/n")]
    ShardSyntax {
        /// the designation
        text: String,
    },
    /// One side of `i/n` is not a non-negative integer.
    #[error("'{part}' in '{text}' is not an integer")]
    ShardNumber {
        /// the designation
        text: String,
        /// the side that failed to parse
        part: String,
    },
    /// Nothing to merge.
    #[error("no shards to merge")]
    NoShards,
    /// A shard's study differs from the first shard's.
    #[error("the shards belong to different sweeps")]
    DifferentStudies,
    /// A shard's count differs from the first shard's.
    #[error("shard counts differ ({found} and {expected})")]
    ShardCountsDiffer {
        /// this shard's count
        found: usize,
        /// the first shard's count
        expected: usize,
    },
    /// The same shard twice.
    #[error("shard {index}/{count} given twice")]
    DuplicateShard {
        /// the shard's index
        index: usize,
        /// the shard count
        count: usize,
    },
    /// A point outside the grid or outside the shard that reports it.
    #[error("point {point} does not belong to shard {index}/{count}")]
    ForeignPoint {
        /// the point's grid index
        point: usize,
        /// the shard that reports it
        index: usize,
        /// the shard count
        count: usize,
    },
    /// The same point twice in one shard.
    #[error("point {point} given twice")]
    DuplicatePoint {
        /// the point's grid index
        point: usize,
    },
    /// A shard is not among those merged.
    #[error("shard {index}/{count} is missing")]
    MissingShard {
        /// the missing shard's index
        index: usize,
        /// the shard count
        count: usize,
    },
    /// A shard lacks one of its points.
    #[error("point {point} is missing")]
    MissingPoint {
        /// the point's grid index
        point: usize,
    },
}

/// Shard `index` of `count` (0-based): the points whose grid index is `index` modulo
/// `count`. The fields are public (and deserialised unchecked); [`indices`] and [`merge`]
/// check them again.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Shard {
    /// which shard, `0 <= index < count`
    pub index: usize,
    /// number of shards
    pub count: usize,
}

impl Shard {
    /// A shard, checked.
    pub fn new(index: usize, count: usize) -> Result<Self, StudyError> {
        if count == 0 || index >= count {
            return Err(StudyError::ShardOutOfRange { index, count });
        }
        Ok(Self { index, count })
    }

    /// Parse `"i/n"` (0-based `i`), the command line's `--shard` value.
    pub fn parse(s: &str) -> Result<Self, StudyError> {
        let (a, b) = s.split_once('/').ok_or_else(|| StudyError::ShardSyntax {
            text: s.to_string(),
        })?;
        let p = |t: &str| {
            t.trim()
                .parse::<usize>()
                .map_err(|_| StudyError::ShardNumber {
                    text: s.to_string(),
                    part: t.to_string(),
                })
        };
        Self::new(p(a)?, p(b)?)
    }

    /// Whether grid point `i` is in this shard (never, for an invalid shard).
    pub fn contains(&self, i: usize) -> bool {
        self.count != 0 && i % self.count == self.index
    }
}

/// The grid indices of a run over `len` points, ascending: all of them, or those of
/// `shard` (checked).
pub fn indices(len: usize, shard: Option<Shard>) -> Result<Vec<usize>, StudyError> {
    match shard {
        None => Ok((0..len).collect()),
        Some(s) => {
            let s = Shard::new(s.index, s.count)?;
            Ok((s.index..len).step_by(s.count).collect())
        }
    }
}

/// Evaluate `point` at every index of `indices`, serially or in parallel (rayon). The
/// results come in the order of `indices`; if any point fails, the error returned is that
/// of the lowest index among the failures (grid order), so errors are deterministic too.
/// Every point is evaluated even after a failure: stopping early would make the reported
/// failure depend on thread timing.
pub fn evaluate<T, E, F>(indices: &[usize], parallel: bool, point: F) -> Result<Vec<T>, E>
where
    T: Send,
    E: Send,
    F: Fn(usize) -> Result<T, E> + Sync,
{
    let results: Vec<Result<T, E>> = if parallel {
        indices.par_iter().map(|&i| point(i)).collect()
    } else {
        indices.iter().map(|&i| point(i)).collect()
    };
    let mut out = Vec::with_capacity(results.len());
    let mut failure: Option<(usize, E)> = None;
    for (&i, r) in indices.iter().zip(results) {
        match r {
            Ok(v) => out.push(v),
            Err(e) => {
                if failure.as_ref().is_none_or(|(j, _)| i < *j) {
                    failure = Some((i, e));
                }
            }
        }
    }
    match failure {
        Some((_, e)) => Err(e),
        None => Ok(out),
    }
}

/// A study definition: everything its points depend on. Shards merge only if their
/// definitions are equal (`PartialEq`).
pub trait Study: PartialEq {
    /// Number of points in the grid.
    fn point_count(&self) -> usize;
}

/// The result of one shard: the study it belongs to, which shard, and its points with
/// their grid indices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardRun<S, T> {
    /// the study's definition
    pub study: S,
    /// which shard
    pub shard: Shard,
    /// `(grid index, result)`
    pub points: Vec<(usize, T)>,
}

/// Join the results of the shards of one study into the whole grid: the definition and
/// one result per point in grid order. Checks: at least one shard, every shard valid and of
/// the first shard's study and count, each shard once, every point inside the grid and in
/// the shard that reports it, each point once, no shard and no point missing. The shards
/// may come in any order.
pub fn merge<S, T>(
    shards: impl IntoIterator<Item = ShardRun<S, T>>,
) -> Result<(S, Vec<T>), StudyError>
where
    S: Study,
{
    let mut shards = shards.into_iter();
    let first = shards.next().ok_or(StudyError::NoShards)?;
    let study = first.study;
    let count = first.shard.count;
    // a set, not a vector of `count` flags: the count comes from a file
    let mut seen = BTreeSet::new();
    let mut slots: Vec<Option<T>> = std::iter::repeat_with(|| None)
        .take(study.point_count())
        .collect();
    let mut take = |shard: Shard, points: Vec<(usize, T)>| -> Result<(), StudyError> {
        let shard = Shard::new(shard.index, shard.count)?;
        if shard.count != count {
            return Err(StudyError::ShardCountsDiffer {
                found: shard.count,
                expected: count,
            });
        }
        if !seen.insert(shard.index) {
            return Err(StudyError::DuplicateShard {
                index: shard.index,
                count,
            });
        }
        for (i, p) in points {
            if i >= slots.len() || !shard.contains(i) {
                return Err(StudyError::ForeignPoint {
                    point: i,
                    index: shard.index,
                    count,
                });
            }
            if slots[i].replace(p).is_some() {
                return Err(StudyError::DuplicatePoint { point: i });
            }
        }
        Ok(())
    };
    take(first.shard, first.points)?;
    for s in shards {
        if s.study != study {
            return Err(StudyError::DifferentStudies);
        }
        take(s.shard, s.points)?;
    }
    if let Some(m) = (0..count).find(|i| !seen.contains(i)) {
        return Err(StudyError::MissingShard { index: m, count });
    }
    let points = slots
        .into_iter()
        .enumerate()
        .map(|(i, p)| p.ok_or(StudyError::MissingPoint { point: i }))
        .collect::<Result<_, _>>()?;
    Ok((study, points))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq)]
    struct Grid(usize);
    impl Study for Grid {
        fn point_count(&self) -> usize {
            self.0
        }
    }

    /// Shard `i/n` of `Grid(len)` with every point's value `10 i`.
    fn run(len: usize, i: usize, n: usize) -> ShardRun<Grid, usize> {
        let shard = Shard::new(i, n).unwrap();
        let points = indices(len, Some(shard))
            .unwrap()
            .into_iter()
            .map(|k| (k, 10 * k))
            .collect();
        ShardRun {
            study: Grid(len),
            shard,
            points,
        }
    }

    #[test]
    fn shards_parse_and_hold_every_nth_point() {
        assert_eq!(Shard::parse("2/5").unwrap(), Shard { index: 2, count: 5 });
        assert_eq!(
            Shard::parse(" 0 / 1 ").unwrap(),
            Shard { index: 0, count: 1 }
        );
        assert_eq!(
            Shard::parse("5/5"),
            Err(StudyError::ShardOutOfRange { index: 5, count: 5 })
        );
        assert_eq!(
            Shard::parse("1/0"),
            Err(StudyError::ShardOutOfRange { index: 1, count: 0 })
        );
        assert_eq!(
            Shard::parse("3"),
            Err(StudyError::ShardSyntax { text: "3".into() })
        );
        for bad in ["a/2", "-1/2", "1/2/3", "/2", "1/"] {
            assert!(
                matches!(Shard::parse(bad), Err(StudyError::ShardNumber { .. })),
                "{bad}"
            );
        }
        assert_eq!(
            Shard::parse("3/3").unwrap_err().to_string(),
            "shard 3/3: need 0 <= i < n"
        );
        let s = Shard::new(1, 3).unwrap();
        assert!(s.contains(1) && s.contains(4) && !s.contains(0) && !s.contains(5));
        assert!(!Shard { index: 0, count: 0 }.contains(0));
        assert_eq!(indices(8, Some(s)).unwrap(), vec![1, 4, 7]);
        assert_eq!(indices(1, Some(s)).unwrap(), Vec::<usize>::new());
        assert_eq!(indices(3, None).unwrap(), vec![0, 1, 2]);
        assert!(indices(3, Some(Shard { index: 2, count: 2 })).is_err());
    }

    #[test]
    fn evaluation_keeps_order_and_reports_the_first_failure_in_grid_order() {
        let f = |i: usize| if i % 3 == 2 { Err(i) } else { Ok(i * 2) };
        let ok: Vec<usize> = vec![0, 1, 3, 4, 6];
        for parallel in [false, true] {
            assert_eq!(evaluate(&ok, parallel, f), Ok(vec![0, 2, 6, 8, 12]));
            let all: Vec<usize> = (0..100).collect();
            assert_eq!(evaluate(&all, parallel, f), Err(2));
            // the lowest failing index, not the first in the list
            assert_eq!(evaluate(&[8, 5, 0, 11], parallel, f), Err(5));
        }
    }

    #[test]
    fn merge_joins_shards_in_any_order() {
        let whole: Vec<usize> = (0..7).map(|k| 10 * k).collect();
        for n in 1..=8 {
            let parts: Vec<_> = (0..n).rev().map(|i| run(7, i, n)).collect();
            assert_eq!(merge(parts).unwrap(), (Grid(7), whole.clone()), "{n}");
        }
    }

    #[test]
    fn merge_rejects_inconsistent_shards() {
        let (s0, s1) = (run(5, 0, 2), run(5, 1, 2));
        let m = |v: Vec<ShardRun<Grid, usize>>| merge(v).unwrap_err();
        assert_eq!(m(vec![]), StudyError::NoShards);
        assert_eq!(
            m(vec![s0.clone()]),
            StudyError::MissingShard { index: 1, count: 2 }
        );
        assert_eq!(
            m(vec![s0.clone(), s0.clone()]),
            StudyError::DuplicateShard { index: 0, count: 2 }
        );
        assert_eq!(
            m(vec![s0.clone(), run(6, 1, 2)]),
            StudyError::DifferentStudies
        );
        assert_eq!(
            m(vec![s0.clone(), run(5, 1, 3)]),
            StudyError::ShardCountsDiffer {
                found: 3,
                expected: 2
            }
        );
        let mut foreign = s1.clone();
        foreign.points[0].0 = 0;
        assert_eq!(
            m(vec![s0.clone(), foreign]),
            StudyError::ForeignPoint {
                point: 0,
                index: 1,
                count: 2
            }
        );
        let mut outside = s1.clone();
        outside.points.push((7, 70));
        assert_eq!(
            m(vec![s0.clone(), outside]),
            StudyError::ForeignPoint {
                point: 7,
                index: 1,
                count: 2
            }
        );
        let mut twice = s1.clone();
        twice.points.push(twice.points[0]);
        assert_eq!(
            m(vec![s0.clone(), twice]),
            StudyError::DuplicatePoint { point: 1 }
        );
        let mut short = s1.clone();
        short.points.pop();
        assert_eq!(
            m(vec![s0.clone(), short]),
            StudyError::MissingPoint { point: 3 }
        );
        // deserialised shards are not checked by a constructor
        let mut invalid = s1.clone();
        invalid.shard = Shard { index: 2, count: 2 };
        assert_eq!(
            m(vec![s0.clone(), invalid]),
            StudyError::ShardOutOfRange { index: 2, count: 2 }
        );
        let mut zero = s0.clone();
        zero.shard = Shard { index: 0, count: 0 };
        assert_eq!(
            m(vec![zero]),
            StudyError::ShardOutOfRange { index: 0, count: 0 }
        );
        assert_eq!(merge(vec![s1, s0]).unwrap().1, vec![0, 10, 20, 30, 40]);
    }
}
