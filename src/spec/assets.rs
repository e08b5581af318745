//! Assets of a spec (mesh files of link geometry, Matrix Market files of imported flexible
//! bodies) arrive through an [`AssetSource`], as MuJoCo's virtual file system does: the
//! spec layer reads no files. `io` provides the file-system source a scenario is read with
//! (relative names resolve against the scenario's directory); a program can supply its own
//! (files in memory, an archive).

use super::mass_properties::TriangleMesh;
use std::sync::Arc;

/// Why an asset cannot be had.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AssetError {
    /// The spec refers to an asset but has no source to get it from.
    #[error(
        "'{file}' cannot be read: the spec has no asset source (load it from a scenario file, or set ModelSpec::assets)"
    )]
    NoSource {
        /// The asset's name.
        file: String,
    },
    /// No such asset.
    #[error("'{file}' not found (looked for {looked_for})")]
    NotFound {
        /// The asset's name.
        file: String,
        /// Where the source looked.
        looked_for: String,
    },
    /// The asset exists but cannot be read or parsed.
    #[error("cannot read '{file}': {reason}")]
    Unreadable {
        /// The asset's name.
        file: String,
        /// Why.
        reason: String,
    },
}

/// Where a spec's assets come from.
pub trait AssetSource: Send + Sync + std::fmt::Debug {
    /// Whether asset `file` exists (`Err(NotFound)` naming where it looked if not).
    fn locate(&self, file: &str) -> Result<(), AssetError>;
    /// The triangles of mesh asset `file` (STL or OBJ; vertices in the file's units,
    /// faces as vertex indices).
    fn mesh(&self, file: &str) -> Result<TriangleMesh, AssetError>;
    /// The text of asset `file` (a Matrix Market matrix).
    fn text(&self, file: &str) -> Result<String, AssetError>;
    /// A key that changes when the assets may have (for caches of derived data, e.g. a
    /// reduced flexible body): the source's identity, e.g. its root directory.
    fn key(&self) -> String;
}

/// A spec's asset source (none by default). Provenance, not part of the model: two specs
/// that differ only in their assets compare equal.
#[derive(Clone, Default)]
pub struct Assets(Option<Arc<dyn AssetSource>>);

impl Assets {
    /// Assets from `source`.
    pub fn new(source: impl AssetSource + 'static) -> Self {
        Self(Some(Arc::new(source)))
    }

    fn source(&self, file: &str) -> Result<&dyn AssetSource, AssetError> {
        self.0
            .as_deref()
            .ok_or_else(|| AssetError::NoSource { file: file.into() })
    }

    /// See [`AssetSource::locate`].
    pub fn locate(&self, file: &str) -> Result<(), AssetError> {
        self.source(file)?.locate(file)
    }

    /// See [`AssetSource::mesh`].
    pub fn mesh(&self, file: &str) -> Result<TriangleMesh, AssetError> {
        self.source(file)?.mesh(file)
    }

    /// See [`AssetSource::text`].
    pub fn text(&self, file: &str) -> Result<String, AssetError> {
        self.source(file)?.text(file)
    }

    /// See [`AssetSource::key`] (empty without a source).
    pub fn key(&self) -> String {
        self.0.as_ref().map(|s| s.key()).unwrap_or_default()
    }
}

impl PartialEq for Assets {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for Assets {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.0 {
            Some(s) => write!(f, "Assets({s:?})"),
            None => write!(f, "Assets(none)"),
        }
    }
}
