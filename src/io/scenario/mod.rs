//! Scenario files: URDF-like XML describing a train (schema: `scenarios/README.md`).
//!
//! The standard URDF part (links with `<inertial>`, `<visual>`, `<collision>`; joints
//! `fixed`, `continuous`, `revolute`, `floating`; materials) is read with urdf-rs, after the
//! whole document has been validated with roxmltree: urdf-rs silently drops unknown
//! elements and reports no positions, so every element and attribute is checked first and
//! every error names the file, line, column and element. The drivetrain extensions
//! (`<bushing>`, `<bearing>`, `<mount>`, `<gear_mesh>`, `<flexible_body>`, `<load>`, ...)
//! are read with roxmltree directly. The result is a [`ModelSpec`] plus a source map from
//! item names to their positions, so that errors found later (by
//! [`ModelSpec::validate`] or by the engine's compile step, [`CompileError::item`]) point
//! at the element that defined the item.
//!
//! ```
//! use driveline::io::scenario::Scenario;
//! let sc = Scenario::open("torsional_chain")?; // a built-in name, or a path
//! let model = sc.compile()?;
//! assert_eq!(model.n_dof(), 60);
//! # Ok::<(), driveline::io::scenario::ScenarioError>(())
//! ```

mod attributes;
mod builtin;
mod connectors;
mod couplings;
mod extensions;
mod flexible;
mod gear_mesh;
mod read;
mod standard;
pub mod units;
mod write;
mod xml;

pub use builtin::BUILTIN;

use crate::error::CompileError;
use crate::io::assets::FileAssets;
use crate::model::{Model, ModelBuilder};
use crate::spec::build::owner;
use crate::spec::{Assets, ModelSpec, SpecError};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// A line and column (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Loc {
    /// Line.
    pub line: u32,
    /// Column.
    pub column: u32,
}

/// An error in a scenario, with where it is.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}", self.render())]
pub struct ScenarioError {
    /// File (or `<builtin:NAME>`).
    pub file: String,
    /// Position, when known.
    pub loc: Option<Loc>,
    /// The element, e.g. `<bearing name="front_bearing">`.
    pub element: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl ScenarioError {
    pub(crate) fn at(file: &str, loc: Loc, element: Option<String>, message: String) -> Self {
        Self {
            file: file.into(),
            loc: Some(loc),
            element,
            message,
        }
    }

    pub(crate) fn in_file(file: &str, message: String) -> Self {
        Self {
            file: file.into(),
            loc: None,
            element: None,
            message,
        }
    }

    fn render(&self) -> String {
        let mut s = self.file.clone();
        if let Some(l) = self.loc {
            s += &format!(":{}:{}", l.line, l.column);
        }
        s += ": ";
        if let Some(e) = &self.element {
            s += &format!("{e}: ");
        }
        s += &self.message;
        one_line(&s)
    }
}

/// `s` with line breaks and other control characters escaped (`\n`, `\u{1b}`), so
/// that a message quoting file content stays one line.
fn one_line(s: &str) -> String {
    if !s.chars().any(char::is_control) {
        return s.to_string();
    }
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// A warning (a legal value that looks wrong), with where it is.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ScenarioWarning {
    /// File.
    pub file: String,
    /// Position, when known.
    pub loc: Option<Loc>,
    /// The element.
    pub element: Option<String>,
    /// What looks wrong.
    pub message: String,
}

impl std::fmt::Display for ScenarioWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let e = ScenarioError {
            file: self.file.clone(),
            loc: self.loc,
            element: self.element.clone(),
            message: self.message.clone(),
        };
        write!(f, "{}", e.render())
    }
}

/// Where each named item of a scenario was defined.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SourceMap {
    items: HashMap<String, (Loc, String)>,
}

impl SourceMap {
    pub(crate) fn insert(&mut self, name: &str, loc: Loc, element: String) {
        self.items.insert(name.to_string(), (loc, element));
    }
    /// Position and element of the item called `name` (generated names such as
    /// `"front_bearing@housing"` resolve to their owner `"front_bearing"`).
    pub fn locate(&self, name: &str) -> Option<&(Loc, String)> {
        self.items.get(name).or_else(|| self.items.get(owner(name)))
    }
}

/// A loaded scenario: the spec, where its items are, and its warnings.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The model description.
    pub spec: ModelSpec,
    /// File name (or `<builtin:NAME>`).
    pub file: String,
    /// Warnings found while loading.
    pub warnings: Vec<ScenarioWarning>,
    /// Positions of the named items.
    pub sources: SourceMap,
}

impl Scenario {
    /// Read and validate a scenario file. Relative asset paths resolve against its
    /// directory.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let xml = std::fs::read_to_string(path)
            .map_err(|e| ScenarioError::in_file(&file, format!("cannot read the file: {e}")))?;
        let root = path.parent().map(|p| {
            if p.as_os_str().is_empty() {
                PathBuf::from(".")
            } else {
                p.to_path_buf()
            }
        });
        Self::from_xml(&xml, &file, root)
    }

    /// Read and validate scenario text; `file` names it in messages and `asset_root` is
    /// where relative asset paths resolve (the working directory if `None`).
    pub fn from_xml(
        xml: &str,
        file: &str,
        asset_root: Option<PathBuf>,
    ) -> Result<Self, ScenarioError> {
        let mut sc = read::read(xml, file, Assets::new(FileAssets::new(asset_root)))?;
        sc.spec.validate().map_err(|e| sc.spec_error(&e))?;
        let extra: Vec<ScenarioWarning> = sc
            .spec
            .warnings()
            .into_iter()
            .map(|w| {
                let at = sc.sources.locate(&w.item).cloned();
                ScenarioWarning {
                    file: sc.file.clone(),
                    loc: at.as_ref().map(|a| a.0),
                    element: at.map(|a| a.1),
                    message: w.to_string(),
                }
            })
            .collect();
        sc.warnings.extend(extra);
        Ok(sc)
    }

    /// A built-in scenario by name (`None` if there is no such name).
    pub fn builtin(name: &str) -> Option<Result<Self, ScenarioError>> {
        BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, xml)| Self::from_xml(xml, &format!("<builtin:{n}>"), None))
    }

    /// A path, or a built-in name when no file of that name exists.
    pub fn open(path_or_name: &str) -> Result<Self, ScenarioError> {
        let p = Path::new(path_or_name);
        if !p.exists() {
            if let Some(sc) = Self::builtin(path_or_name) {
                return sc;
            }
            let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
            return Err(ScenarioError::in_file(
                path_or_name,
                format!(
                    "no such file, and not a built-in scenario (built-in: {})",
                    names.join(", ")
                ),
            ));
        }
        Self::from_file(p)
    }

    /// An error about the item called `item`, located at its element.
    pub fn error_at(&self, item: &str, message: String) -> ScenarioError {
        self.located(Some(item), message)
    }

    /// Locate an error about item `item`.
    fn located(&self, item: Option<&str>, message: String) -> ScenarioError {
        match item.and_then(|i| self.sources.locate(i)) {
            Some((loc, el)) => ScenarioError::at(&self.file, *loc, Some(el.clone()), message),
            None => ScenarioError::in_file(&self.file, message),
        }
    }

    /// A spec error, at the element that defined its item.
    pub fn spec_error(&self, e: &SpecError) -> ScenarioError {
        self.located(e.item(), e.to_string())
    }

    /// An engine compile error, at the element that defined its item.
    pub fn compile_error(&self, e: &CompileError) -> ScenarioError {
        self.located(e.item(), e.to_string())
    }

    /// The model builder (see [`ModelSpec::to_builder`]; chocked mounts get their
    /// preloads from [`crate::analyses::chock`]), errors located.
    pub fn to_builder(&self) -> Result<ModelBuilder, ScenarioError> {
        crate::analyses::chock::builder(&self.spec).map_err(|e| self.spec_error(&e))
    }

    /// Build and compile the model, errors located.
    pub fn compile(&self) -> Result<Model, ScenarioError> {
        self.to_builder()?
            .compile()
            .map_err(|e| self.compile_error(&e))
    }
}

impl ModelSpec {
    /// Read a scenario file into a spec (see [`Scenario::from_file`] to keep positions and
    /// warnings).
    ///
    /// ```
    /// use driveline::spec::ModelSpec;
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/torsional_chain.urdf");
    /// let spec = ModelSpec::from_file(path)?;
    /// assert_eq!(spec.bodies.len(), 10);
    /// let model = spec.to_builder()?.compile()?;
    /// assert_eq!(model.n_multipliers(), 50);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<ModelSpec, ScenarioError> {
        Scenario::from_file(path).map(|s| s.spec)
    }

    /// The spec as scenario XML (plain SI numbers; reads back to an equal spec).
    pub fn to_xml(&self) -> String {
        write::write(self)
    }

    /// Write the spec as a scenario file, atomically (a temporary file renamed into place).
    pub fn save(&self, path: impl AsRef<Path>) -> std::io::Result<()> {
        crate::io::atomic::write_atomic(path.as_ref(), self.to_xml().as_bytes())
    }
}
