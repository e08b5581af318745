//! Matrix Market files: reading and writing the text formats of [`crate::fe::matrix_market`]
//! (matrices and DOF maps) and whole models as file sets. Files are written atomically.

use super::atomic::write_atomic;
use crate::fe::exchange::{self, Source};
use crate::fe::matrix_market::{
    DofMap, MatrixData, Symmetry, format_dense, format_dof_map, format_sparse, parse_dof_map,
    parse_matrix,
};
use crate::fe::sparse::Sparse;
use crate::fe::{FeError, FeResult, FeSystem, ReducedModel};
use faer::Mat;
use std::path::{Path, PathBuf};

fn read_text(path: &Path) -> FeResult<String> {
    std::fs::read_to_string(path).map_err(|source| FeError::Io {
        file: path.to_path_buf(),
        source,
    })
}

fn write_text(path: &Path, text: &str) -> FeResult<()> {
    write_atomic(path, text.as_bytes()).map_err(|source| FeError::Io {
        file: path.to_path_buf(),
        source,
    })
}

/// Reads a Matrix Market file.
pub fn read_matrix(path: impl AsRef<Path>) -> FeResult<MatrixData> {
    let path = path.as_ref();
    parse_matrix(&read_text(path)?, path)
}

/// Writes a sparse matrix in coordinate format ([`format_sparse`]).
pub fn write_sparse(
    path: impl AsRef<Path>,
    a: &Sparse,
    symmetry: Symmetry,
    comment: &str,
) -> FeResult<()> {
    write_text(path.as_ref(), &format_sparse(a, symmetry, comment)?)
}

/// Writes a dense matrix in array format ([`format_dense`]).
pub fn write_dense(
    path: impl AsRef<Path>,
    a: &Mat<f64>,
    symmetry: Symmetry,
    comment: &str,
) -> FeResult<()> {
    let path = path.as_ref();
    let name = path.display().to_string();
    write_text(path, &format_dense(a, symmetry, comment, &name)?)
}

/// Reads a DOF map file.
pub fn read_dof_map(path: impl AsRef<Path>) -> FeResult<DofMap> {
    let path = path.as_ref();
    parse_dof_map(&read_text(path)?, path)
}

/// Writes the DOF map of a system.
pub fn write_dof_map(path: impl AsRef<Path>, system: &FeSystem) -> FeResult<()> {
    write_text(path.as_ref(), &format_dof_map(system)?)
}

/// Paths of an exported model: `<stem>_K.mtx`, `<stem>_M.mtx`, `<stem>_G.mtx` (if any),
/// `<stem>_dofs.txt`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExportedFiles {
    /// Stiffness.
    pub k: PathBuf,
    /// Mass.
    pub m: PathBuf,
    /// Gyroscopic (per unit spin), if written.
    pub g: Option<PathBuf>,
    /// DOF map.
    pub dofs: PathBuf,
}

fn write_set(text: exchange::ExportedText, dir: &Path, stem: &str) -> FeResult<ExportedFiles> {
    let files = ExportedFiles {
        k: dir.join(format!("{stem}_K.mtx")),
        m: dir.join(format!("{stem}_M.mtx")),
        g: text.g.as_ref().map(|_| dir.join(format!("{stem}_G.mtx"))),
        dofs: dir.join(format!("{stem}_dofs.txt")),
    };
    write_text(&files.k, &text.k)?;
    write_text(&files.m, &text.m)?;
    if let (Some(g), Some(path)) = (&text.g, &files.g) {
        write_text(path, g)?;
    }
    write_text(&files.dofs, &text.dofs)?;
    Ok(files)
}

/// Exports a full system ([`exchange::export_system`]) into `dir`.
pub fn export_system(
    system: &FeSystem,
    dir: impl AsRef<Path>,
    stem: &str,
) -> FeResult<ExportedFiles> {
    write_set(exchange::export_system(system)?, dir.as_ref(), stem)
}

/// Exports a reduced model ([`exchange::export_reduced`]) into `dir`.
pub fn export_reduced(
    reduced: &ReducedModel,
    dir: impl AsRef<Path>,
    stem: &str,
) -> FeResult<ExportedFiles> {
    write_set(exchange::export_reduced(reduced)?, dir.as_ref(), stem)
}

/// The texts of a file set, read.
struct Texts {
    k: String,
    m: String,
    g: Option<String>,
    dofs: String,
}

fn read_set(k: &Path, m: &Path, g: Option<&Path>, dofs: &Path) -> FeResult<Texts> {
    Ok(Texts {
        k: read_text(k)?,
        m: read_text(m)?,
        g: g.map(read_text).transpose()?,
        dofs: read_text(dofs)?,
    })
}

/// Imports a full model from files ([`exchange::import_system`]).
pub fn import_system(
    k: impl AsRef<Path>,
    m: impl AsRef<Path>,
    g: Option<&Path>,
    dof_map: impl AsRef<Path>,
) -> FeResult<FeSystem> {
    import_with(
        k.as_ref(),
        m.as_ref(),
        g,
        dof_map.as_ref(),
        exchange::import_system,
    )
}

/// Imports an already reduced model from files ([`exchange::import_reduced`]).
pub fn import_reduced(
    k: impl AsRef<Path>,
    m: impl AsRef<Path>,
    g: Option<&Path>,
    dof_map: impl AsRef<Path>,
) -> FeResult<ReducedModel> {
    import_with(
        k.as_ref(),
        m.as_ref(),
        g,
        dof_map.as_ref(),
        exchange::import_reduced,
    )
}

/// Reads the set of files and hands their texts, labelled by path, to `import`.
fn import_with<T>(
    k: &Path,
    m: &Path,
    g: Option<&Path>,
    d: &Path,
    import: impl FnOnce(Source, Source, Option<Source>, Source) -> FeResult<T>,
) -> FeResult<T> {
    let t = read_set(k, m, g, d)?;
    let source = |text, label| Source { text, label };
    import(
        source(&t.k, k),
        source(&t.m, m),
        g.zip(t.g.as_deref())
            .map(|(label, text)| source(text, label)),
        source(&t.dofs, d),
    )
}
