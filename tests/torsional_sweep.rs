//! Stiffness x speed sweeps: serial, parallel and sharded runs are bitwise identical; merge
//! rejects inconsistent shards; the resonance speed rises with the coupling stiffness
//! (the UUV shaft paper, conclusion 4).

use driveline::analyses::study::Shard;
use driveline::analyses::torsional::TimeDomainOptions;
use driveline::reference::uuv_sweep;
use driveline::reference::uuv_sweep::SweepSpec;

fn small_time_domain_spec() -> SweepSpec {
    let mut s = SweepSpec::seed001();
    s.stiffness_nm_per_deg = vec![300.0, 650.0, 1000.0];
    s.speeds_rpm = vec![12_000.0, 30_000.0, 60_000.0];
    s.time_domain = Some(TimeDomainOptions {
        steps_per_period: 40,
        window_periods: 4,
        settle_fraction: 1e-3,
        cutoff_factor: 10.0,
    });
    s.max_element_length = 2.5e-3;
    s
}

#[test]
fn serial_parallel_and_sharded_are_bitwise_identical() {
    let spec = SweepSpec::seed001();
    assert_eq!(spec.len(), 8 * 9 * 2);
    let par = uuv_sweep::run(&spec, true).unwrap();
    let ser = uuv_sweep::run(&spec, false).unwrap();
    // PartialEq on f64: bitwise equality of every value (no NaN can occur)
    assert_eq!(par, ser);
    for n in [1, 4, 7] {
        let shards: Vec<_> = (0..n)
            .rev() // any order
            .map(|i| uuv_sweep::run_shard(&spec, Shard::new(i, n).unwrap()).unwrap())
            .collect();
        assert_eq!(uuv_sweep::merge(shards).unwrap(), par, "{n} shards");
    }
    // the same with time-domain metrics in every point
    let td = small_time_domain_spec();
    let a = uuv_sweep::run(&td, true).unwrap();
    let b = uuv_sweep::run(&td, false).unwrap();
    assert_eq!(a, b);
    assert!(a.points.iter().all(|p| p.time_domain.is_some()));
    let shards: Vec<_> = (0..2)
        .map(|i| uuv_sweep::run_shard(&td, Shard::new(i, 2).unwrap()).unwrap())
        .collect();
    assert_eq!(uuv_sweep::merge(shards).unwrap(), a);
}

#[test]
fn merge_and_shard_errors_are_typed() {
    let mut spec = SweepSpec::seed001();
    spec.stiffness_nm_per_deg = vec![400.0];
    spec.speeds_rpm = vec![12_000.0, 18_000.0, 24_000.0];
    spec.max_element_length = 5e-3;
    let s0 = uuv_sweep::run_shard(&spec, Shard::new(0, 2).unwrap()).unwrap();
    let s1 = uuv_sweep::run_shard(&spec, Shard::new(1, 2).unwrap()).unwrap();
    assert!(uuv_sweep::merge(vec![s0.clone()]).is_err(), "missing shard");
    assert!(
        uuv_sweep::merge(vec![s0.clone(), s0.clone()]).is_err(),
        "duplicate shard"
    );
    let mut other = s1.clone();
    other.spec.speeds_rpm[0] = 13_000.0;
    assert!(
        uuv_sweep::merge(vec![s0.clone(), other]).is_err(),
        "different spec"
    );
    let mut wrong = s1.clone();
    wrong.points[0].0 = 0;
    assert!(
        uuv_sweep::merge(vec![s0.clone(), wrong]).is_err(),
        "foreign point"
    );
    assert!(uuv_sweep::merge(vec![]).is_err());
    assert!(uuv_sweep::merge(vec![s0, s1]).is_ok());
    assert_eq!(Shard::parse("2/5").unwrap(), Shard::new(2, 5).unwrap());
    for bad in ["5/5", "1/0", "a/2", "3", "-1/2"] {
        assert!(Shard::parse(bad).is_err(), "{bad}");
    }
    let mut bad = spec.clone();
    bad.orders = vec![0];
    assert!(uuv_sweep::run(&bad, true).is_err());
    bad = spec.clone();
    bad.stiffness_nm_per_deg = vec![f64::NAN];
    assert!(uuv_sweep::run(&bad, false).is_err());
}

#[test]
fn resonance_speed_rises_with_coupling_stiffness() {
    let r = uuv_sweep::run(&SweepSpec::seed001(), true).unwrap();
    let map = r.heat_map(1).unwrap();
    let mut prev = 0.0;
    for (row, k) in map.iter().zip(&r.spec.stiffness_nm_per_deg) {
        let (imax, _) = row
            .iter()
            .enumerate()
            .fold((0, 0.0), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
        let rpm = r.spec.speeds_rpm[imax];
        eprintln!("k = {k} N m/deg: 1x maximum at {rpm} rpm");
        assert!(rpm >= prev, "the UUV shaft paper, conclusion 4");
        prev = rpm;
    }
    assert!(r.heat_map(3).is_none());
}
