//! The reading driver: parse the XML, validate and read the standard part, then the
//! extension elements, and record where every named item is.

use super::units::Dim;
use super::xml::{Cx, El};
use super::{Loc, Scenario, ScenarioError, ScenarioWarning, SourceMap};
use crate::spec::{Assets, ElementKind, GROUND, ModelSpec, Pose};
use std::collections::HashMap;

/// Top-level elements: URDF's, the other extensions, then the element kinds
/// ([`ElementKind::ALL`]) and the analysis and outputs.
pub(super) fn top_level() -> Vec<&'static str> {
    let mut v = vec![
        "link",
        "joint",
        "material",
        "loop_joint",
        "gravity",
        "marker",
        "initial_velocity",
    ];
    v.extend(ElementKind::ALL.map(ElementKind::tag));
    v.extend(["analysis", "output"]);
    v
}

/// State while reading one document.
pub(super) struct Reader<'a, 'i> {
    pub cx: &'a Cx<'a, 'i>,
    pub spec: ModelSpec,
    pub map: SourceMap,
    pub warnings: Vec<ScenarioWarning>,
    names: HashMap<String, Loc>,
}

impl<'a, 'i> Reader<'a, 'i> {
    /// Record a named item; names are unique across links, joints, markers and all
    /// extension elements (and `ground` is reserved).
    pub fn register(&mut self, name: &str, el: &El<'_, '_>) -> Result<(), ScenarioError> {
        if name == GROUND {
            return Err(el.err("the name 'ground' is reserved for the fixed frame"));
        }
        if let Some(first) = self.names.get(name) {
            return Err(el.err(format!(
                "duplicate name '{name}' (first defined at line {}, column {})",
                first.line, first.column
            )));
        }
        self.names.insert(name.into(), el.loc());
        self.map.insert(name, el.loc(), el.describe());
        Ok(())
    }

    /// Record where an unnamed item (e.g. `analysis`, `output 3`) is.
    pub fn locate(&mut self, key: &str, el: &El<'_, '_>) {
        self.map.insert(key, el.loc(), el.describe());
    }

    pub fn warn(&mut self, el: &El<'_, '_>, message: String) {
        self.warnings.push(ScenarioWarning {
            file: self.cx.file.into(),
            loc: Some(el.loc()),
            element: Some(el.describe()),
            message,
        });
    }

    /// Whether `name` is a declared link (or ground).
    pub fn is_body(&self, name: &str) -> bool {
        name == GROUND || self.spec.bodies.iter().any(|b| b.name == name)
    }
}

/// An `<origin xyz rpy>` child (plain numbers in standard elements; units allowed in
/// extensions).
pub(super) fn origin(
    el: &El<'_, '_>,
    kids: &[El<'_, '_>],
    units: bool,
) -> Result<Pose, ScenarioError> {
    let Some(o) = el.one(kids, "origin")? else {
        return Ok(Pose::default());
    };
    o.attrs(&["xyz", "rpy"])?;
    o.children(&[])?;
    let (dl, da) = if units {
        (Dim::Length, Dim::Angle)
    } else {
        (Dim::Plain, Dim::Plain)
    };
    Ok(Pose {
        xyz: o.vec_or("xyz", dl, [0.0; 3])?,
        rpy: o.vec_or("rpy", da, [0.0; 3])?,
    })
}

/// Read and validate a whole scenario document.
pub(super) fn read(xml: &str, file: &str, assets: Assets) -> Result<Scenario, ScenarioError> {
    check_depth(xml, file)?;
    let doc = roxmltree::Document::parse(xml).map_err(|e| {
        // the parser has no position for a file that stops early: the end of the text
        let loc = match e {
            roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode => {
                end_of(xml)
            }
            _ => {
                let p = e.pos();
                Loc {
                    line: p.row,
                    column: p.col,
                }
            }
        };
        ScenarioError::at(file, loc, None, format!("malformed XML: {e}"))
    })?;
    let cx = Cx { file, doc: &doc };
    let robot = El::new(&cx, doc.root_element());
    if robot.tag() != "robot" {
        return Err(robot.err(format!(
            "the root element must be <robot>, found <{}>",
            robot.tag()
        )));
    }
    robot.attrs(&["name"])?;
    let name = robot.req("name")?;
    let kids = robot.children(&top_level())?;
    let mut r = Reader {
        cx: &cx,
        spec: ModelSpec::new(name),
        map: SourceMap::default(),
        warnings: Vec::new(),
        names: HashMap::new(),
    };
    r.spec.assets = assets;
    r.locate("analysis", &robot);
    super::standard::read_standard(&mut r, xml, &kids)?;
    super::extensions::read_extensions(&mut r, &kids)?;
    // URDF joints and loop joints in document order
    let pos = |name: &str| r.map.locate(name).map(|(l, _)| (l.line, l.column));
    let mut joints = std::mem::take(&mut r.spec.joints);
    joints.sort_by_key(|j| pos(&j.name));
    r.spec.joints = joints;
    let Reader {
        spec,
        map,
        warnings,
        ..
    } = r;
    Ok(Scenario {
        spec,
        file: file.into(),
        warnings,
        sources: map,
    })
}

/// Deepest element nesting accepted. Scenarios nest at most 5 deep (`robot`, `link`,
/// `visual`, `geometry`, `mesh`); the XML parser recurses per level, so a file nested
/// thousands deep would overflow a thread's stack instead of failing with a message.
pub(super) const MAX_DEPTH: usize = 32;

/// Reject documents nested deeper than [`MAX_DEPTH`] before parsing, by a scan of the
/// tags (comments, processing instructions, CDATA, declarations and quoted attribute
/// values skipped). Malformed markup is left to the parser.
fn check_depth(xml: &str, file: &str) -> Result<(), ScenarioError> {
    let b = xml.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    let skip_to = |from: usize, pat: &[u8]| -> usize {
        b[from..]
            .windows(pat.len())
            .position(|w| w == pat)
            .map_or(b.len(), |k| from + k + pat.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = skip_to(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_to(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_to(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i + 2, b">");
        } else {
            // an opening tag: find its end outside quotes
            let start = i;
            let mut j = i + 1;
            let mut quote = None;
            while j < b.len() {
                match (quote, b[j]) {
                    (None, b'"' | b'\'') => quote = Some(b[j]),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            let empty = j < b.len() && b[j - 1] == b'/';
            if !empty {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Err(ScenarioError::at(
                        file,
                        end_of(&xml[..start]),
                        None,
                        format!("elements nested deeper than {MAX_DEPTH} levels"),
                    ));
                }
            }
            i = j + 1;
        }
    }
    Ok(())
}

/// The position just after `text` (1-based line and column).
fn end_of(text: &str) -> Loc {
    let line = text.matches('\n').count() as u32 + 1;
    let column = text[text.rfind('\n').map_or(0, |k| k + 1)..]
        .chars()
        .count() as u32
        + 1;
    Loc { line, column }
}
