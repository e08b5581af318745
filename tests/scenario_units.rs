//! Values with unit suffixes: conversions to SI, and messages for malformed numbers and
//! wrong or unknown units; the writer's number format reads back bit for bit.

use driveline::io::scenario::units::{Dim, fmt, parse};

#[test]
fn units_convert_and_errors_name_the_problem() {
    assert_eq!(
        parse("1e8 N/m", Some(1), Dim::Stiffness).unwrap(),
        vec![1e8]
    );
    assert_eq!(
        parse("2 kN/mm", Some(1), Dim::Stiffness).unwrap(),
        vec![2e6]
    );
    let w = parse("3600 rpm", Some(1), Dim::AngularVelocity).unwrap()[0];
    assert!(
        parse("1e8N/m", Some(1), Dim::Stiffness)
            .unwrap_err()
            .to_string()
            .contains("put a space before the unit: '1e8 N/m'")
    );
    assert!(
        parse("1e308 MN", Some(1), Dim::Force)
            .unwrap_err()
            .to_string()
            .contains("overflows")
    );
    assert!((w - 376.99111843077515).abs() < 1e-12);
    assert_eq!(
        parse("0 0 -9.81", Some(3), Dim::Acceleration).unwrap(),
        vec![0.0, 0.0, -9.81]
    );
    assert!(
        parse("20 mm", Some(1), Dim::Angle)
            .unwrap_err()
            .to_string()
            .contains("wrong unit 'mm'")
    );
    assert!(
        parse("NaN", Some(1), Dim::Length)
            .unwrap_err()
            .to_string()
            .contains("not a finite")
    );
    assert!(
        parse("1 2", Some(3), Dim::Length)
            .unwrap_err()
            .to_string()
            .contains("expected 3")
    );
    assert!(
        parse("abc", Some(1), Dim::Length)
            .unwrap_err()
            .to_string()
            .contains("not a number")
    );
    assert!(
        parse("1 m", Some(1), Dim::Plain)
            .unwrap_err()
            .to_string()
            .contains("plain SI")
    );
    assert!(
        parse("1 furlong", Some(1), Dim::Length)
            .unwrap_err()
            .to_string()
            .contains("unknown unit")
    );
    for v in [0.1, 1e-300, 3.96e8, -2.5e-7, 123456.789, 1e15, 0.0] {
        assert_eq!(
            parse(&fmt(v), Some(1), Dim::Plain).unwrap()[0].to_bits(),
            v.to_bits()
        );
    }
}
