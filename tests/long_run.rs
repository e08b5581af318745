//! Long runs of the gear pair from its steady state: no orientation drift, spin angles
//! that follow the analytic `w t`, and bounded memory (decimated recorder).
//!
//! `cargo test --release --test long_run` runs 10^5 steps (10 s at h = 1e-4 s). The
//! 10^6-step run (100 s) is ignored by default:
//! `cargo test --release --test long_run -- --ignored --nocapture`.

use driveline::model::Observer;
use driveline::model::Params;
use driveline::prelude::*;
use driveline::reference::GearPair;
use driveline::solvers::sensors::{Recorder, SensorSpec};
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

/// Live heap bytes of this test binary.
static LIVE: AtomicIsize = AtomicIsize::new(0);
struct Counting;
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        LIVE.fetch_add(l.size() as isize, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        LIVE.fetch_add(new as isize - l.size() as isize, Ordering::Relaxed);
        unsafe { System.realloc(p, l, new) }
    }
}
#[global_allocator]
static ALLOC: Counting = Counting;

const MAX_SAMPLES: usize = 2048;

struct Watch {
    rec: Recorder,
    pinion: usize,
    gear: usize,
    /// Largest `|R^T R - I|` and `| |q| - 1 |` seen.
    ortho: f64,
    qnorm: f64,
    /// Live heap bytes at 10 % of the run and the largest after it.
    live_at_10: isize,
    live_max: isize,
    steps: usize,
    n_steps: usize,
}

impl Observer for Watch {
    fn observe(&mut self, m: &Model, p: &Params, s: &State) -> bool {
        self.rec.observe(m, p, s);
        self.steps += 1;
        // every 100th step: orthonormality of both bodies' rotations
        if self.steps % 100 == 0 {
            for n in [self.pinion, self.gear] {
                let q = s.rigid[m.nodes()[n].config_offset].orientation;
                let r = q.to_rotation_matrix();
                let e =
                    (r.matrix().transpose() * r.matrix() - nalgebra::Matrix3::identity()).amax();
                self.ortho = self.ortho.max(e);
                self.qnorm = self.qnorm.max((q.coords.norm() - 1.0).abs());
            }
        }
        let live = LIVE.load(Ordering::Relaxed);
        if self.steps == self.n_steps / 10 {
            self.live_at_10 = live;
        } else if self.steps > self.n_steps / 10 {
            self.live_max = self.live_max.max(live);
        }
        true
    }
}

/// `(orthonormality, |q| - 1, spin-angle error (rad) vs w t of pinion and gear, speed
/// error (relative), heap growth after 10 % of the run (bytes), samples kept)`.
fn run(n_steps: usize) -> (f64, f64, f64, f64, f64, isize, usize) {
    let gp = GearPair::benchmark();
    // the benchmark with ground and body markers for the spin-angle sensors (markers on
    // the shafts' x axes)
    let mut b = gp.builder();
    b.add_marker(Marker::new("p_ref", "ground"));
    b.add_marker(Marker::new("g_ref", "ground").at([0.0, 0.5, 0.0]));
    b.add_marker(Marker::new("p_spin", "pinion"));
    b.add_marker(Marker::new("g_spin", "gear"));
    let m2 = b.compile().unwrap();
    let pinion = m2.node_id("pinion").unwrap().index();
    let gear = m2.node_id("gear").unwrap().index();
    let (wg_exact, ..) = gp.closed_form();
    // the steady state: constant speeds, deflected elements
    let mut st = State::initial(&m2);
    st.v[m2.nodes()[pinion].dof_offset + 3] = -4.0 * wg_exact;
    st.v[m2.nodes()[gear].dof_offset + 3] = wg_exact;
    SteadyOptions::default()
        .solve(&m2, &m2.params(), &mut st)
        .unwrap();
    let wp = st.v[m2.nodes()[pinion].dof_offset + 3];
    let wg = st.v[m2.nodes()[gear].dof_offset + 3];
    let specs = [
        SensorSpec::SpinAngle {
            a: "p_ref".into(),
            b: "p_spin".into(),
        },
        SensorSpec::SpinAngle {
            a: "g_ref".into(),
            b: "g_spin".into(),
        },
        SensorSpec::BodySpeed {
            body: "gear".into(),
            axis: [1.0, 0.0, 0.0],
        },
    ];
    let h = 1e-4;
    let rec = Recorder::new(&m2, &specs, h)
        .unwrap()
        .max_samples(MAX_SAMPLES);
    let mut w = Watch {
        rec,
        pinion,
        gear,
        ortho: 0.0,
        qnorm: 0.0,
        live_at_10: 0,
        live_max: 0,
        steps: 0,
        n_steps,
    };
    // the steady state rotated by the spin so far is the exact motion: angle = w t
    let th0p = spin(&m2, &st, "p_ref", "p_spin");
    let th0g = spin(&m2, &st, "g_ref", "g_spin");
    let opts = TransientOptions {
        step: h,
        ..TransientOptions::default()
    };
    let mut ga = GeneralizedAlpha::new(&m2, &m2.params(), opts).unwrap();
    ga.initialize(&mut st).unwrap();
    let t_end = n_steps as f64 * h;
    ga.run(&mut st, t_end, &mut w).unwrap();
    assert_eq!(w.steps, n_steps);
    let ap = *w
        .rec
        .channel(w.rec.names()[0].as_str())
        .unwrap()
        .last()
        .unwrap();
    let ag = *w
        .rec
        .channel(w.rec.names()[1].as_str())
        .unwrap()
        .last()
        .unwrap();
    let t_last = *w.rec.time.last().unwrap();
    let err_p = (ap - th0p - wp * t_last).abs();
    let err_g = (ag - th0g - wg * t_last).abs();
    let w_end = st.v[m2.nodes()[gear].dof_offset + 3];
    (
        w.ortho,
        w.qnorm,
        err_p.max(err_g),
        (wg * t_last).abs(),
        ((w_end - wg) / wg).abs(),
        w.live_max - w.live_at_10,
        w.rec.time.len(),
    )
}

fn spin(m: &Model, s: &State, a: &str, b: &str) -> f64 {
    let mut r = Recorder::new(
        m,
        &[SensorSpec::SpinAngle {
            a: a.into(),
            b: b.into(),
        }],
        1.0,
    )
    .unwrap();
    r.measure(m, &m.params(), s)[0]
}

fn check(n_steps: usize) {
    let (ortho, qnorm, angle_err, angle, speed_err, growth, kept) = run(n_steps);
    eprintln!(
        "{n_steps} steps: |R^T R - I| max {ortho:.2e}, ||q| - 1| max {qnorm:.2e}, spin-angle error {angle_err:.3e} rad of {angle:.3e} rad ({:.2e} relative), speed error {speed_err:.2e} relative, heap growth after 10 % {growth} bytes, {kept} samples kept",
        angle_err / angle
    );
    assert!(ortho < 1e-12, "orthonormality {ortho:e}");
    assert!(
        kept <= MAX_SAMPLES && kept >= MAX_SAMPLES / 2,
        "{kept} samples"
    );
    // relative: the angle grows to 1e3..1e4 rad; round-off accumulates ~1e-16 per step
    assert!(
        angle_err <= 1e-9 * angle,
        "spin angle error {angle_err:e} of {angle:e}"
    );
    assert!(speed_err < 1e-9, "speed error {speed_err:e}");
    // no growth with the number of steps: the recorder is bounded, the solver reuses
    // its scratch (a decimation frees half the samples; allow one recorder's worth)
    let recorder_bytes = (MAX_SAMPLES * 8 * 4 * 2) as isize;
    assert!(growth <= recorder_bytes, "heap grew by {growth} bytes");
}

#[test]
fn gear_pair_1e5_steps_without_drift() {
    check(100_000);
}

#[test]
#[ignore = "10^6 steps (100 s of the gear pair): run with --ignored"]
fn gear_pair_1e6_steps_without_drift() {
    check(1_000_000);
}
