//! The file-system asset source of scenarios ([`crate::spec::AssetSource`]): relative names
//! resolve against a root directory (the scenario's), absolute ones as given. Meshes are
//! read with stl_io (STL, binary or ASCII) and tobj (OBJ), by extension.

use crate::spec::mass_properties::{TriangleMesh, weld};
use crate::spec::{AssetError, AssetSource};
use std::path::{Path, PathBuf};

/// Assets from files under `root` (the working directory when `None`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FileAssets {
    root: Option<PathBuf>,
}

impl FileAssets {
    /// Files under `root`.
    pub fn new(root: Option<PathBuf>) -> Self {
        Self { root }
    }

    /// Where `file` resolves.
    pub fn resolve(&self, file: &str) -> PathBuf {
        let p = PathBuf::from(file);
        match &self.root {
            Some(root) if p.is_relative() => root.join(p),
            _ => p,
        }
    }
}

impl AssetSource for FileAssets {
    fn locate(&self, file: &str) -> Result<(), AssetError> {
        let path = self.resolve(file);
        if path.is_file() {
            Ok(())
        } else {
            Err(AssetError::NotFound {
                file: file.into(),
                looked_for: path.display().to_string(),
            })
        }
    }

    fn mesh(&self, file: &str) -> Result<TriangleMesh, AssetError> {
        self.locate(file)?;
        read_mesh(&self.resolve(file))
    }

    fn text(&self, file: &str) -> Result<String, AssetError> {
        self.locate(file)?;
        std::fs::read_to_string(self.resolve(file)).map_err(|e| AssetError::Unreadable {
            file: file.into(),
            reason: e.to_string(),
        })
    }

    fn key(&self) -> String {
        format!("files:{:?}", self.root)
    }
}

/// Read a triangle mesh from an STL (binary or ASCII) or OBJ file, by extension. Vertices
/// are merged (STL) or indexed and welded (OBJ) so that closedness can be checked.
fn read_mesh(path: &Path) -> Result<TriangleMesh, AssetError> {
    let err = |reason: String| AssetError::Unreadable {
        file: path.display().to_string(),
        reason,
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "stl" => {
            let mut f = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
            let m = stl_io::read_stl(&mut f).map_err(|e| err(e.to_string()))?;
            let v = m
                .vertices
                .iter()
                .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64])
                .collect();
            let t = m.faces.iter().map(|f| f.vertices).collect();
            Ok((v, t))
        }
        "obj" => {
            let opts = tobj::LoadOptions {
                triangulate: true,
                single_index: true,
                ..Default::default()
            };
            let (models, _) = tobj::load_obj(path, &opts).map_err(|e| err(e.to_string()))?;
            let mut v = Vec::new();
            let mut t = Vec::new();
            for m in models {
                let base = v.len();
                v.extend(
                    m.mesh
                        .positions
                        .chunks_exact(3)
                        .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64]),
                );
                t.extend(m.mesh.indices.chunks_exact(3).map(|c| {
                    [
                        base + c[0] as usize,
                        base + c[1] as usize,
                        base + c[2] as usize,
                    ]
                }));
            }
            Ok(weld(v, t))
        }
        _ => Err(err(format!(
            "unknown mesh format '.{ext}' (use .stl or .obj)"
        ))),
    }
}
