//! Determinism: the reference hard-mounted steady state, a short transient from it and a
//! stiffness x speed sweep give bitwise identical results (compared with `f64::to_bits`)
//! run to run and in rayon pools of 1 and 2 threads.

use driveline::analyses::torsional::TimeDomainOptions;
use driveline::model::{Model, State};
use driveline::reference::ReferenceGearbox;
use driveline::reference::uuv_sweep;
use driveline::reference::uuv_sweep::SweepSpec;
use driveline::solvers::steady::SteadyOptions;
use driveline::solvers::transient::{GeneralizedAlpha, TransientOptions};

/// Every number of a state, as bits.
fn bits(s: &State) -> Vec<u64> {
    let mut b = vec![s.t.to_bits()];
    for p in &s.rigid {
        b.extend(p.position.iter().map(|x| x.to_bits()));
        b.extend(p.orientation.coords.iter().map(|x| x.to_bits()));
    }
    for v in [&s.linear, &s.v, &s.vdot, &s.a, &s.lambda, &s.memory] {
        b.extend(v.iter().map(|x| x.to_bits()));
    }
    b
}

/// `(steady state, state after the transient, element outputs at its end)` as bits.
fn gearbox_run(m: &Model) -> (Vec<u64>, Vec<u64>, Vec<u64>) {
    let mut s = State::initial(m);
    let rep = SteadyOptions::default()
        .solve(m, &m.params(), &mut s)
        .unwrap();
    let mut steady = bits(&s);
    steady.push(rep.speed_scale.to_bits());
    steady.push(rep.iterations as u64);
    let mut ga = GeneralizedAlpha::new(m, &m.params(), TransientOptions::default()).unwrap();
    ga.initialize(&mut s).unwrap();
    let stats = ga.run(&mut s, 0.05, &mut ()).unwrap();
    let mut tr = bits(&s);
    tr.push(stats.iterations as u64);
    tr.push(stats.factorizations as u64);
    let mut outs = Vec::new();
    for (i, _) in m.elements().iter().enumerate() {
        for o in m.element_outputs(&m.params(), driveline::model::ElementId(i), &s) {
            outs.push(o.value.to_bits());
        }
    }
    (steady, tr, outs)
}

fn small_sweep() -> SweepSpec {
    let mut spec = SweepSpec::seed001();
    spec.stiffness_nm_per_deg.truncate(3);
    spec.speeds_rpm.truncate(4);
    spec.time_domain = Some(TimeDomainOptions {
        steps_per_period: 40,
        window_periods: 4,
        ..TimeDomainOptions::default()
    });
    spec
}

fn sweep_bits(spec: &SweepSpec, parallel: bool) -> Vec<u8> {
    let r = uuv_sweep::run(spec, parallel).unwrap();
    // serde_json with float_roundtrip writes every f64 exactly: equal text = equal bits
    serde_json::to_vec(&r).unwrap()
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
}

fn first_difference(a: &[u64], b: &[u64]) -> String {
    if a.len() != b.len() {
        return format!("lengths {} vs {}", a.len(), b.len());
    }
    match a.iter().zip(b).position(|(x, y)| x != y) {
        Some(i) => format!(
            "entry {i}: {:e} vs {:e}",
            f64::from_bits(a[i]),
            f64::from_bits(b[i])
        ),
        None => "equal".into(),
    }
}

#[test]
fn hard_mounted_steady_state_and_transient_are_bitwise_reproducible() {
    let m = ReferenceGearbox::hard().build().unwrap();
    let base = gearbox_run(&m);
    let again = gearbox_run(&m);
    let one = pool(1).install(|| gearbox_run(&m));
    let two = pool(2).install(|| gearbox_run(&m));
    // a model compiled again (names in hash maps, element order) gives the same too
    let m2 = ReferenceGearbox::hard().build().unwrap();
    let rebuilt = gearbox_run(&m2);
    for (what, r) in [
        ("second run", &again),
        ("1 thread", &one),
        ("2 threads", &two),
        ("recompiled model", &rebuilt),
    ] {
        assert!(
            base.0 == r.0,
            "steady state, {what}: {}",
            first_difference(&base.0, &r.0)
        );
        assert!(
            base.1 == r.1,
            "transient, {what}: {}",
            first_difference(&base.1, &r.1)
        );
        assert!(
            base.2 == r.2,
            "outputs, {what}: {}",
            first_difference(&base.2, &r.2)
        );
    }
    eprintln!(
        "steady: {} numbers, transient: {} numbers, outputs: {} numbers: identical",
        base.0.len(),
        base.1.len(),
        base.2.len()
    );
}

#[test]
fn sweep_is_bitwise_reproducible_for_any_thread_count() {
    let spec = small_sweep();
    let serial = sweep_bits(&spec, false);
    let par = sweep_bits(&spec, true);
    let one = pool(1).install(|| sweep_bits(&spec, true));
    let two = pool(2).install(|| sweep_bits(&spec, true));
    let again = pool(2).install(|| sweep_bits(&spec, true));
    assert!(serial == par, "serial vs parallel sweep differ");
    assert!(serial == one, "1-thread sweep differs");
    assert!(serial == two, "2-thread sweep differs");
    assert!(two == again, "2-thread sweep differs run to run");
    eprintln!(
        "sweep: {} points, {} bytes identical",
        spec.len(),
        serial.len()
    );
}
