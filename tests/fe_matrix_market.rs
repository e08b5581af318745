//! Matrix Market import/export: bitwise round trips, an imported model that reproduces the
//! native frequencies and reduction, and typed errors (file and line) on bad input.

use driveline::fe;
use driveline::fe::matrix_market::Symmetry;
use driveline::fe::{DofMask, EigenOptions, FeError};
use driveline::io::matrix_market as mm;
use driveline::reference::shaft_line;
use proptest::prelude::*;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("driveline_fe_mm_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every stored entry of two sparse matrices, compared bit for bit.
fn same_bits(a: &fe::sparse::Sparse, b: &fe::sparse::Sparse) -> bool {
    let da = fe::sparse::Sparse::to_dense(a);
    let db = fe::sparse::Sparse::to_dense(b);
    a.nrows() == b.nrows()
        && (0..a.ncols())
            .all(|j| (0..a.nrows()).all(|i| da[(i, j)].to_bits() == db[(i, j)].to_bits()))
}

#[test]
fn full_model_round_trip_is_bitwise_and_gives_the_native_frequencies() {
    let native = shaft_line::shaft_line().assemble().unwrap();
    let dir = tmp("full");
    let files = mm::export_system(&native, &dir, "line").unwrap();
    let imported = mm::import_system(&files.k, &files.m, files.g.as_deref(), &files.dofs).unwrap();
    // `{:e}` writes the shortest representation that parses back to the same f64
    assert!(same_bits(native.k(), imported.k()), "K not bitwise equal");
    assert!(same_bits(native.m(), imported.m()), "M not bitwise equal");
    assert!(
        same_bits(native.g().unwrap(), imported.g().unwrap()),
        "G not bitwise equal"
    );
    assert_eq!(imported.n_dofs(), 2622);
    assert_eq!(imported.nodes()[0].name.as_deref(), Some("flange"));
    assert_eq!(imported.positions(), native.positions());
    // same supports on both, by name, then the same frequencies
    let support = |s: &mut fe::FeSystem| {
        s.fix("TB", DofMask::LATERAL.union(DofMask::AXIAL)).unwrap();
        for i in 1..=10 {
            s.fix(format!("B{i}").as_str(), DofMask::LATERAL).unwrap();
        }
        s.fix("flange", DofMask::TORSION).unwrap();
    };
    let (mut a, mut b) = (native.clone(), imported.clone());
    support(&mut a);
    support(&mut b);
    let fa = fe::modes(&a, 10, &EigenOptions::default())
        .unwrap()
        .frequencies_hz();
    let fb = fe::modes(&b, 10, &EigenOptions::default())
        .unwrap()
        .frequencies_hz();
    let worst = fa
        .iter()
        .zip(&fb)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-12, "imported vs native frequencies: {worst:e}");
    // the imported full model reduces with the same Craig-Bampton code
    let ifs = shaft_line::interface_nodes();
    let ra = fe::reduce(&native, &ifs, &shaft_line::paper_options()).unwrap();
    let rb = fe::reduce(&imported, &ifs, &shaft_line::paper_options()).unwrap();
    let fixed = shaft_line::support_coordinates(&ra).unwrap();
    let la = ra.modes(&fixed, 20).unwrap().0;
    let lb = rb.modes(&fixed, 20).unwrap().0;
    let worst_r = la
        .iter()
        .zip(&lb)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(worst_r < 1e-10, "reduced imported vs native: {worst_r:e}");
    println!("imported line: frequency difference {worst:.1e} (full), {worst_r:.1e} (reduced)");
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn reduced_model_round_trip_is_bitwise() {
    let sys = shaft_line::shaft_line().assemble().unwrap();
    let r = fe::reduce(
        &sys,
        &shaft_line::interface_nodes(),
        &shaft_line::paper_options(),
    )
    .unwrap();
    let dir = tmp("reduced");
    let files = mm::export_reduced(&r, &dir, "cb").unwrap();
    let back = mm::import_reduced(&files.k, &files.m, files.g.as_deref(), &files.dofs).unwrap();
    assert_eq!(back.n(), 90);
    assert_eq!(back.n_boundary(), 78);
    for (a, b) in [
        (r.mass(), back.mass()),
        (r.stiffness(), back.stiffness()),
        (r.gyroscopic(), back.gyroscopic()),
    ] {
        for i in 0..90 {
            for j in 0..90 {
                assert_eq!(a[(i, j)].to_bits(), b[(i, j)].to_bits(), "({i},{j})");
            }
        }
    }
    assert_eq!(
        back.interface_coordinates("B3").unwrap(),
        r.interface_coordinates("B3").unwrap()
    );
    assert!(matches!(
        back.recover(&vec![0.0; 90]),
        Err(FeError::NotAvailable(_))
    ));
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn dense_and_general_formats_and_the_compact_map() {
    let dir = tmp("formats");
    let a = faer::Mat::from_fn(3, 2, |i, j| (i as f64 + 1.0) * 0.1 - j as f64 / 3.0);
    mm::write_dense(dir.join("a.mtx"), &a, Symmetry::General, "test").unwrap();
    let back = mm::read_matrix(dir.join("a.mtx")).unwrap().to_dense();
    for i in 0..3 {
        for j in 0..2 {
            assert_eq!(a[(i, j)].to_bits(), back[(i, j)].to_bits());
        }
    }
    let text =
        "%%MatrixMarket matrix coordinate real general\n% c\n2 2 3\n1 1 1.5\n2 1 -2\n2 2 4e0\n";
    let d = fe::matrix_market::parse_matrix(text, Path::new("t.mtx"))
        .unwrap()
        .to_dense();
    assert_eq!(
        (d[(0, 0)], d[(1, 0)], d[(0, 1)], d[(1, 1)]),
        (1.5, -2.0, 0.0, 4.0)
    );
    let skew = "%%MatrixMarket matrix coordinate real skew-symmetric\n2 2 1\n2 1 3\n";
    let d = fe::matrix_market::parse_matrix(skew, Path::new("g.mtx"))
        .unwrap()
        .to_dense();
    assert_eq!((d[(1, 0)], d[(0, 1)]), (3.0, -3.0));
    let map =
        fe::matrix_market::parse_dof_map("node 7 0 0 0 a\nnode 9 1 0 0 b\n", Path::new("m.txt"))
            .unwrap();
    assert_eq!(map.rows.len(), 12);
    assert_eq!(map.rows[6].unwrap().dof, 0);
    assert_eq!(map.nodes[map.rows[6].unwrap().node].id, 9);
    std::fs::remove_dir_all(dir).ok();
}

fn parse_err(text: &str) -> (usize, String) {
    match fe::matrix_market::parse_matrix(text, Path::new("bad.mtx")) {
        Err(FeError::Parse {
            file,
            line,
            message,
        }) => {
            assert_eq!(file, PathBuf::from("bad.mtx"));
            (line, message)
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn bad_files_are_typed_errors_with_line_numbers() {
    assert_eq!(parse_err("").0, 0);
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate complex general\n1 1 1\n1 1 1 0\n").0,
        1
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate real general\n2 2 1\n3 1 1.0\n").0,
        3
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 abc\n").0,
        3
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n").0,
        0
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n2 1 1\n1 2 1\n").0,
        4
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate real symmetric\n2 3 0\n").0,
        2
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix array real general\n2 2\n1 2 3\n").0,
        0
    );
    assert_eq!(
        parse_err("%%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 NaN\n").0,
        3
    );
    let map_err = |t: &str| match fe::matrix_market::parse_dof_map(t, Path::new("m.txt")) {
        Err(FeError::Parse { line, .. }) => line,
        other => panic!("{other:?}"),
    };
    assert_eq!(map_err("1 0\n1 6\n"), 2);
    assert_eq!(map_err("1 0\n1 0\n"), 2);
    assert_eq!(map_err("node 1 0 0\n"), 1);
    assert_eq!(map_err("x 0\n"), 1);
    assert!(matches!(
        mm::read_matrix("/nonexistent/k.mtx"),
        Err(FeError::Io { .. })
    ));
    // a non-symmetric "stiffness" is rejected when building the system
    let dir = tmp("asym");
    std::fs::write(
        dir.join("k.mtx"),
        "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n1 2 1\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("m.mtx"),
        "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n2 2 1\n",
    )
    .unwrap();
    std::fs::write(dir.join("d.txt"), "1 0\n1 1\n").unwrap();
    let r = mm::import_system(
        dir.join("k.mtx"),
        dir.join("m.mtx"),
        None,
        dir.join("d.txt"),
    );
    assert!(matches!(r, Err(FeError::BadMatrix { .. })), "{r:?}");
    std::fs::remove_dir_all(dir).ok();
}

proptest! {
    #![proptest_config(ProptestConfig { failure_persistence: None, ..ProptestConfig::default() })]
    /// Arbitrary text never panics the parsers.
    #[test]
    fn parsers_never_panic(body in "[ -~\n]{0,200}", header in 0usize..4) {
        let heads = [
            "%%MatrixMarket matrix coordinate real general\n",
            "%%MatrixMarket matrix coordinate real symmetric\n",
            "%%MatrixMarket matrix array real general\n",
            "",
        ];
        let text = format!("{}{}", heads[header], body);
        let _ = fe::matrix_market::parse_matrix(&text, Path::new("p.mtx"));
        let _ = fe::matrix_market::parse_dof_map(&body, Path::new("p.txt"));
    }
}
