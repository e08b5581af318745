//! Mode tracking over the speed sweep: mass-weighted MAC between neighbouring speeds, an
//! optimal assignment of modes to tracks, and the tracks' labels by majority.

use super::{ModeTrack, TrackPoint};
use crate::solvers::modal::{ModeSet, MotionKind, Whirl, mat_vec};
use faer::Mat;
use nalgebra::Complex;

type C64 = Complex<f64>;

/// Mass-weighted MAC of two reduced shapes given `M_r b` for the second.
fn mac(a: &[C64], ma: &[C64], b: &[C64], mb: &[C64]) -> f64 {
    let ab: C64 = a.iter().zip(mb).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().zip(ma).map(|(x, y)| (x.conj() * y).re).sum();
    let bb: f64 = b.iter().zip(mb).map(|(x, y)| (x.conj() * y).re).sum();
    if aa > 0.0 && bb > 0.0 {
        ab.norm_sqr() / (aa * bb)
    } else {
        0.0
    }
}

/// Track the oscillatory modes of consecutive mode sets (same reduced coordinates, mass
/// `mass`) by MAC with an optimal assignment; matches below `min_mac` start new tracks.
pub fn track_modes(sets: &[ModeSet], mass: &Mat<f64>, min_mac: f64) -> Vec<ModeTrack> {
    let mut t = Tracker::new(sets.len(), min_mac);
    for set in sets {
        t.push(set, mass);
    }
    t.finish()
}

/// Incremental MAC tracker: mode sets are pushed in speed order.
pub(super) struct Tracker {
    n_speeds: usize,
    min_mac: f64,
    k: usize,
    tracks: Vec<ModeTrack>,
    /// Tracks alive at the last speed: (track id, reduced shape, M_r shape).
    alive: Vec<(usize, Vec<C64>, Vec<C64>)>,
}

impl Tracker {
    pub(super) fn new(n_speeds: usize, min_mac: f64) -> Self {
        Self {
            n_speeds,
            min_mac,
            k: 0,
            tracks: Vec::new(),
            alive: Vec::new(),
        }
    }

    pub(super) fn push(&mut self, set: &ModeSet, mass: &Mat<f64>) {
        let k = self.k;
        self.k += 1;
        let cands: Vec<(&crate::solvers::modal::Mode, Vec<C64>)> = set
            .oscillatory()
            .map(|m| (m, mat_vec(mass, &m.reduced_shape)))
            .collect();
        let mut assigned = vec![None; cands.len()];
        if !self.alive.is_empty() && !cands.is_empty() {
            let score: Vec<Vec<f64>> = self
                .alive
                .iter()
                .map(|(_, a, ma)| {
                    cands
                        .iter()
                        .map(|(m, mb)| mac(a, ma, &m.reduced_shape, mb))
                        .collect()
                })
                .collect();
            for (r, c) in assignment(&score) {
                if score[r][c] >= self.min_mac {
                    assigned[c] = Some((self.alive[r].0, score[r][c]));
                }
            }
        }
        let mut next = Vec::with_capacity(cands.len());
        for (c, (m, mb)) in cands.into_iter().enumerate() {
            let (id, mac) = match assigned[c] {
                Some(x) => x,
                None => {
                    self.tracks.push(ModeTrack {
                        id: self.tracks.len(),
                        points: vec![None; self.n_speeds],
                        whirl: Whirl::None,
                        motion_kind: MotionKind::Other,
                    });
                    (self.tracks.len() - 1, 1.0)
                }
            };
            if k < self.n_speeds {
                self.tracks[id].points[k] = Some(TrackPoint {
                    frequency_hz: m.frequency_hz,
                    natural_frequency_hz: m.natural_frequency_hz,
                    damping_ratio: m.damping_ratio,
                    whirl: m.whirl,
                    whirl_ratio: m.whirl_ratio,
                    motion_kind: m.motion_kind,
                    mac,
                    growth_rate_per_s: m.eigenvalue.re,
                    unstable: m.unstable,
                });
            }
            next.push((id, m.reduced_shape.clone(), mb));
        }
        self.alive = next;
    }

    pub(super) fn finish(self) -> Vec<ModeTrack> {
        let mut tracks = self.tracks;
        for t in &mut tracks {
            let pts: Vec<TrackPoint> = t.points.iter().flatten().copied().collect();
            t.whirl = majority(pts.iter().map(|p| p.whirl), Whirl::None);
            t.motion_kind = majority(pts.iter().map(|p| p.motion_kind), MotionKind::Other);
        }
        // order tracks by where they start, then by their first frequency
        tracks.sort_by(|a, b| {
            let f = |t: &ModeTrack| {
                t.points
                    .iter()
                    .flatten()
                    .next()
                    .map_or(f64::INFINITY, |p| p.frequency_hz)
            };
            let first = |t: &ModeTrack| t.points.iter().position(|p| p.is_some()).unwrap_or(0);
            first(a).cmp(&first(b)).then(f(a).total_cmp(&f(b)))
        });
        for (i, t) in tracks.iter_mut().enumerate() {
            t.id = i;
        }
        tracks
    }
}

fn majority<T: Copy + PartialEq>(it: impl Iterator<Item = T>, default: T) -> T {
    let v: Vec<T> = it.collect();
    let mut best = (default, 0);
    for x in &v {
        let c = v.iter().filter(|y| *y == x).count();
        if c > best.1 {
            best = (*x, c);
        }
    }
    best.0
}

/// Maximum-weight assignment of rows to columns of `score` (Kuhn-Munkres with potentials,
/// O(n^2 m)); returns (row, column) pairs, one per row or per column, whichever is fewer.
fn assignment(score: &[Vec<f64>]) -> Vec<(usize, usize)> {
    let nr = score.len();
    let nc = score.first().map_or(0, |r| r.len());
    if nr == 0 || nc == 0 {
        return Vec::new();
    }
    let transpose = nr > nc;
    let (n, m) = if transpose { (nc, nr) } else { (nr, nc) };
    let cost = |i: usize, j: usize| -> f64 {
        if transpose {
            -score[j][i]
        } else {
            -score[i][j]
        }
    };
    // 1-based arrays of the classic formulation (rows 1..=n assigned to columns 1..=m)
    let inf = f64::INFINITY;
    let mut u = vec![0.0; n + 1];
    let mut v = vec![0.0; m + 1];
    let mut p = vec![0usize; m + 1];
    let mut way = vec![0usize; m + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![inf; m + 1];
        let mut used = vec![false; m + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = inf;
            let mut j1 = 0;
            for j in 1..=m {
                if !used[j] {
                    let cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=m {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    (1..=m)
        .filter(|&j| p[j] != 0)
        .map(|j| {
            let (i, jj) = (p[j] - 1, j - 1);
            if transpose { (jj, i) } else { (i, jj) }
        })
        .collect()
}
