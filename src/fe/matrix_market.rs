//! Matrix Market text of M, K (and G), with a node/DOF map, so a shaft or a housing can
//! come from another FE code, full or already reduced. This module parses and formats
//! text; reading and writing files is `io::matrix_market`'s.
//!
//! ## Matrix Market
//! Reads `%%MatrixMarket matrix coordinate|array real|integer general|symmetric|skew-symmetric`
//! (NIST format, <https://math.nist.gov/MatrixMarket/formats.html>): 1-based indices,
//! symmetric and skew-symmetric files store one triangle (the lower one when written here;
//! either is accepted on reading, not both). Values are written with Rust's `{:e}`, the
//! shortest representation that reads back to the identical `f64`, so a round trip is
//! bitwise exact.
//!
//! ## DOF map (text, one item per line; `%` or `#` starts a comment)
//! ```text
//! node <id> <x> <y> <z> [name]   optional: declares a node, its position and name
//! <id> <dof>                     one line per matrix row, in row order; dof 0..5 = ux uy uz rx ry rz
//! modal                          a generalized (modal) coordinate row, reduced models only
//! ```
//! A map with `node` lines and no DOF lines means 6 DOFs per node, nodes in file order
//! (rows 6 i .. 6 i + 5), the convention of [`super::BeamModel`]. Node ids are integers;
//! names contain no white space.

use super::error::{FeError, FeResult};
use super::sparse::{self, Sparse};
use faer::Mat;
use faer::sparse::Triplet;
use std::fmt::Write as _;
use std::path::Path;

pub use super::dof_map::{DofMap, format_dof_map, parse_dof_map};
pub use super::exchange::{
    ExportedText, Source, export_reduced, export_system, import_reduced, import_system,
};

/// Symmetry declared in a Matrix Market header.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Symmetry {
    /// Every entry stored.
    General,
    /// a_ij = a_ji, one triangle stored.
    Symmetric,
    /// a_ij = -a_ji, strictly one triangle stored.
    SkewSymmetric,
}

/// Storage format of a Matrix Market file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Sparse (i, j, value) triplets.
    Coordinate,
    /// Dense, column-major.
    Array,
}

/// Entries of a matrix read from a file, symmetry already expanded (0-based).
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixData {
    /// Rows.
    pub nrows: usize,
    /// Columns.
    pub ncols: usize,
    /// (row, column, value); duplicates are to be summed.
    pub entries: Vec<(usize, usize, f64)>,
    /// Declared symmetry.
    pub symmetry: Symmetry,
    /// Declared format.
    pub format: Format,
}

impl MatrixData {
    /// As a sparse matrix (duplicates summed).
    pub fn to_sparse(&self) -> FeResult<Sparse> {
        let t: Vec<_> = self
            .entries
            .iter()
            .map(|&(i, j, v)| Triplet::new(i, j, v))
            .collect();
        Sparse::try_new_from_triplets(self.nrows, self.ncols, &t)
            .map_err(|e| FeError::LinearAlgebra(format!("{e:?}")))
    }
    /// As a dense matrix.
    pub fn to_dense(&self) -> Mat<f64> {
        let mut m = Mat::zeros(self.nrows, self.ncols);
        for &(i, j, v) in &self.entries {
            m[(i, j)] += v;
        }
        m
    }
}

pub(crate) fn perr(file: &Path, line: usize, message: impl Into<String>) -> FeError {
    FeError::Parse {
        file: file.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// Parses Matrix Market text; `path` only labels errors.
pub fn parse_matrix(text: &str, path: &Path) -> FeResult<MatrixData> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    let (ln, header) = lines
        .next()
        .ok_or_else(|| perr(path, 0, "empty file, expected a %%MatrixMarket header"))?;
    let h: Vec<String> = header
        .split_whitespace()
        .map(str::to_ascii_lowercase)
        .collect();
    if h.len() != 5 || h[0] != "%%matrixmarket" || h[1] != "matrix" {
        return Err(perr(
            path,
            ln,
            "expected '%%MatrixMarket matrix <format> <field> <symmetry>'",
        ));
    }
    let format = match h[2].as_str() {
        "coordinate" => Format::Coordinate,
        "array" => Format::Array,
        f => return Err(perr(path, ln, format!("unsupported format '{f}'"))),
    };
    match h[3].as_str() {
        "real" | "double" | "integer" => {}
        f => {
            return Err(perr(
                path,
                ln,
                format!("unsupported field '{f}' (real or integer only)"),
            ));
        }
    }
    let symmetry = match h[4].as_str() {
        "general" => Symmetry::General,
        "symmetric" => Symmetry::Symmetric,
        "skew-symmetric" => Symmetry::SkewSymmetric,
        s => return Err(perr(path, ln, format!("unsupported symmetry '{s}'"))),
    };
    // data lines: skip comments and blank lines
    let mut data = lines.filter(|(_, l)| {
        let t = l.trim_start();
        !t.is_empty() && !t.starts_with('%')
    });
    let (ln, size) = data
        .next()
        .ok_or_else(|| perr(path, 0, "missing size line"))?;
    let nums: Vec<&str> = size.split_whitespace().collect();
    let parse_usize = |s: &str, ln: usize, what: &str| {
        s.parse::<usize>().map_err(|_| {
            perr(
                path,
                ln,
                format!("{what} '{s}' is not a non-negative integer"),
            )
        })
    };
    let need = if format == Format::Coordinate { 3 } else { 2 };
    if nums.len() != need {
        return Err(perr(path, ln, format!("size line needs {need} integers")));
    }
    let nrows = parse_usize(nums[0], ln, "rows")?;
    let ncols = parse_usize(nums[1], ln, "columns")?;
    if symmetry != Symmetry::General && nrows != ncols {
        return Err(perr(
            path,
            ln,
            "a symmetric or skew-symmetric matrix must be square",
        ));
    }
    let parse_f = |s: &str, ln: usize| {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| perr(path, ln, format!("value '{s}' is not a finite number")))
    };
    let sign = if symmetry == Symmetry::SkewSymmetric {
        -1.0
    } else {
        1.0
    };
    let mut entries = Vec::new();
    let push = |i: usize, j: usize, v: f64, entries: &mut Vec<(usize, usize, f64)>| {
        entries.push((i, j, v));
        if symmetry != Symmetry::General && i != j {
            entries.push((j, i, sign * v));
        }
    };
    match format {
        Format::Coordinate => {
            let nnz = parse_usize(nums[2], ln, "entry count")?;
            let (mut lower, mut upper) = (false, false);
            let mut count = 0;
            for (ln, l) in data.by_ref() {
                if count == nnz {
                    return Err(perr(
                        path,
                        ln,
                        format!("more than the {nnz} declared entries"),
                    ));
                }
                let t: Vec<&str> = l.split_whitespace().collect();
                if t.len() != 3 {
                    return Err(perr(path, ln, "expected 'row column value'"));
                }
                let i = parse_usize(t[0], ln, "row")?;
                let j = parse_usize(t[1], ln, "column")?;
                if i == 0 || j == 0 || i > nrows || j > ncols {
                    return Err(perr(
                        path,
                        ln,
                        format!("index ({i}, {j}) outside 1..={nrows} x 1..={ncols}"),
                    ));
                }
                let v = parse_f(t[2], ln)?;
                if symmetry == Symmetry::SkewSymmetric && i == j {
                    return Err(perr(path, ln, "skew-symmetric file with a diagonal entry"));
                }
                lower |= i > j;
                upper |= i < j;
                if symmetry != Symmetry::General && lower && upper {
                    return Err(perr(
                        path,
                        ln,
                        "symmetric file with entries in both triangles (store one triangle)",
                    ));
                }
                push(i - 1, j - 1, v, &mut entries);
                count += 1;
            }
            if count != nnz {
                return Err(perr(
                    path,
                    0,
                    format!("{count} entries found, {nnz} declared"),
                ));
            }
        }
        Format::Array => {
            // column-major; symmetric: lower triangle with diagonal; skew: strictly lower
            let mut positions = Vec::new();
            for j in 0..ncols {
                let start = match symmetry {
                    Symmetry::General => 0,
                    Symmetry::Symmetric => j,
                    Symmetry::SkewSymmetric => j + 1,
                };
                for i in start..nrows {
                    positions.push((i, j));
                }
            }
            let mut k = 0;
            for (ln, l) in data.by_ref() {
                for tok in l.split_whitespace() {
                    if k == positions.len() {
                        return Err(perr(path, ln, "more values than the matrix size"));
                    }
                    let v = parse_f(tok, ln)?;
                    let (i, j) = positions[k];
                    if v != 0.0 || i == j {
                        push(i, j, v, &mut entries);
                    }
                    k += 1;
                }
            }
            if k != positions.len() {
                return Err(perr(
                    path,
                    0,
                    format!("{k} values found, {} expected", positions.len()),
                ));
            }
        }
    }
    Ok(MatrixData {
        nrows,
        ncols,
        entries,
        symmetry,
        format,
    })
}

/// A sparse matrix as coordinate-format text. With `Symmetric`/`SkewSymmetric` only the
/// lower triangle is written; the matrix is checked to have that symmetry (relative 1e-12)
/// so that nothing is silently dropped.
pub fn format_sparse(a: &Sparse, symmetry: Symmetry, comment: &str) -> FeResult<String> {
    check_symmetry("matrix", a, symmetry)?;
    let mut body = String::new();
    let mut nnz = 0usize;
    for j in 0..a.ncols() {
        let (ri, v) = sparse::col(a.as_ref(), j);
        for (&i, &x) in ri.iter().zip(v) {
            let keep = match symmetry {
                Symmetry::General => true,
                Symmetry::Symmetric => i >= j,
                Symmetry::SkewSymmetric => i > j,
            };
            if keep {
                let _ = writeln!(body, "{} {} {:e}", i + 1, j + 1, x);
                nnz += 1;
            }
        }
    }
    let mut text = header(Format::Coordinate, symmetry, comment);
    let _ = writeln!(text, "{} {} {}", a.nrows(), a.ncols(), nnz);
    text.push_str(&body);
    Ok(text)
}

/// A dense matrix as array-format text (column-major; one triangle for symmetric types);
/// `name` labels a symmetry error.
pub fn format_dense(
    a: &Mat<f64>,
    symmetry: Symmetry,
    comment: &str,
    name: &str,
) -> FeResult<String> {
    let (m, n) = (a.nrows(), a.ncols());
    let sign = match symmetry {
        Symmetry::General => None,
        Symmetry::Symmetric => Some(1.0),
        Symmetry::SkewSymmetric => Some(-1.0),
    };
    if let Some(s) = sign {
        let scale = (0..n)
            .flat_map(|j| (0..m).map(move |i| (i, j)))
            .fold(0.0f64, |acc, (i, j)| acc.max(a[(i, j)].abs()));
        let bad = m != n
            || (0..n).any(|j| (0..m).any(|i| (a[(i, j)] - s * a[(j, i)]).abs() > 1e-12 * scale));
        if bad {
            return Err(FeError::BadMatrix {
                name: name.into(),
                reason: format!("does not have the declared {symmetry:?} symmetry"),
            });
        }
    }
    let mut text = header(Format::Array, symmetry, comment);
    let _ = writeln!(text, "{m} {n}");
    for j in 0..n {
        let start = match symmetry {
            Symmetry::General => 0,
            Symmetry::Symmetric => j,
            Symmetry::SkewSymmetric => j + 1,
        };
        for i in start..m {
            let _ = writeln!(text, "{:e}", a[(i, j)]);
        }
    }
    Ok(text)
}

fn header(format: Format, symmetry: Symmetry, comment: &str) -> String {
    let f = match format {
        Format::Coordinate => "coordinate",
        Format::Array => "array",
    };
    let s = match symmetry {
        Symmetry::General => "general",
        Symmetry::Symmetric => "symmetric",
        Symmetry::SkewSymmetric => "skew-symmetric",
    };
    let mut t = format!("%%MatrixMarket matrix {f} real {s}\n");
    for l in comment.lines() {
        let _ = writeln!(t, "% {l}");
    }
    t
}

fn check_symmetry(name: &str, a: &Sparse, symmetry: Symmetry) -> FeResult<()> {
    let sign = match symmetry {
        Symmetry::General => return Ok(()),
        Symmetry::Symmetric => 1.0,
        Symmetry::SkewSymmetric => -1.0,
    };
    if a.nrows() != a.ncols() || sparse::asymmetry(a.as_ref(), sign) > 1e-12 {
        return Err(FeError::BadMatrix {
            name: name.into(),
            reason: format!("does not have the declared {symmetry:?} symmetry"),
        });
    }
    Ok(())
}
