//! Reading XML elements strictly, with positions: every unknown attribute or child, missing
//! required attribute, stray text or malformed value is an error naming the file, line,
//! column and element.

use super::units::{Dim, parse};
use super::{Loc, ScenarioError};
use roxmltree::{Document, Node};

/// The document being read and its file name (for messages).
pub(crate) struct Cx<'a, 'i> {
    pub file: &'a str,
    pub doc: &'a Document<'i>,
}

impl<'a, 'i> Cx<'a, 'i> {
    pub fn loc_at(&self, pos: usize) -> Loc {
        let p = self.doc.text_pos_at(pos);
        Loc {
            line: p.row,
            column: p.col,
        }
    }

    pub fn error_at(&self, pos: usize, element: String, message: String) -> ScenarioError {
        ScenarioError::at(self.file, self.loc_at(pos), Some(element), message)
    }
}

/// One element being read.
#[derive(Clone, Copy)]
pub(crate) struct El<'a, 'i> {
    pub cx: &'a Cx<'a, 'i>,
    pub node: Node<'a, 'i>,
}

impl<'a, 'i> El<'a, 'i> {
    pub fn new(cx: &'a Cx<'a, 'i>, node: Node<'a, 'i>) -> Self {
        Self { cx, node }
    }

    /// The tag name.
    pub fn tag(&self) -> &'a str {
        self.node.tag_name().name()
    }

    /// `<tag name="...">` for messages.
    pub fn describe(&self) -> String {
        match self.node.attribute("name") {
            Some(n) => format!("<{} name=\"{}\">", self.tag(), n),
            None => format!("<{}>", self.tag()),
        }
    }

    pub fn loc(&self) -> Loc {
        self.cx.loc_at(self.node.range().start)
    }

    /// An error located at this element.
    pub fn err(&self, message: impl Into<String>) -> ScenarioError {
        self.cx
            .error_at(self.node.range().start, self.describe(), message.into())
    }

    /// An error located at attribute `name` (or the element if absent).
    pub fn attr_err(&self, name: &str, message: impl Into<String>) -> ScenarioError {
        let pos = self
            .node
            .attributes()
            .find(|a| a.name() == name)
            .map(|a| a.range().start)
            .unwrap_or(self.node.range().start);
        self.cx.error_at(
            pos,
            self.describe(),
            format!("attribute '{name}': {}", message.into()),
        )
    }

    /// Only attributes in `allowed` may appear.
    pub fn attrs(&self, allowed: &[&str]) -> Result<(), ScenarioError> {
        for a in self.node.attributes() {
            if a.namespace().is_some() || !allowed.contains(&a.name()) {
                let list = if allowed.is_empty() {
                    "this element takes no attributes".to_string()
                } else {
                    format!("allowed: {}", allowed.join(", "))
                };
                return Err(self.cx.error_at(
                    a.range().start,
                    self.describe(),
                    format!("unknown attribute '{}' ({list})", a.name()),
                ));
            }
        }
        Ok(())
    }

    /// Element children, each with a tag in `allowed`; text other than white space is an
    /// error.
    pub fn children(&self, allowed: &[&str]) -> Result<Vec<El<'a, 'i>>, ScenarioError> {
        let mut out = Vec::new();
        for c in self.node.children() {
            if c.is_text() {
                let t = c.text().unwrap_or("");
                if !t.trim().is_empty() {
                    let lead = t.len() - t.trim_start().len();
                    return Err(self.cx.error_at(
                        c.range().start + lead,
                        self.describe(),
                        format!("unexpected text '{}'", t.trim()),
                    ));
                }
            } else if c.is_element() {
                let e = El::new(self.cx, c);
                if c.tag_name().namespace().is_some() || !allowed.contains(&e.tag()) {
                    let list = if allowed.is_empty() {
                        "this element takes no child elements".to_string()
                    } else {
                        format!("allowed here: {}", allowed.join(", "))
                    };
                    return Err(e.err(format!(
                        "unknown element <{}> inside {} ({list})",
                        e.tag(),
                        self.describe()
                    )));
                }
                out.push(e);
            }
        }
        Ok(out)
    }

    /// The single child `tag` among `kids`, if any (more than one is an error).
    pub fn one(&self, kids: &[El<'a, 'i>], tag: &str) -> Result<Option<El<'a, 'i>>, ScenarioError> {
        let mut it = kids.iter().filter(|k| k.tag() == tag);
        let first = it.next().copied();
        if let Some(second) = it.next() {
            return Err(second.err(format!(
                "<{tag}> may appear only once in {}",
                self.describe()
            )));
        }
        Ok(first)
    }

    /// The single required child `tag`.
    pub fn required(&self, kids: &[El<'a, 'i>], tag: &str) -> Result<El<'a, 'i>, ScenarioError> {
        self.one(kids, tag)?
            .ok_or_else(|| self.err(format!("missing required child element <{tag}>")))
    }

    pub fn opt(&self, name: &str) -> Option<&'a str> {
        self.node.attribute(name)
    }

    /// A required attribute, non-empty.
    pub fn req(&self, name: &str) -> Result<&'a str, ScenarioError> {
        match self.node.attribute(name) {
            Some(v) if !v.trim().is_empty() => Ok(v),
            Some(_) => Err(self.attr_err(name, "is empty")),
            None => Err(self.err(format!("missing required attribute '{name}'"))),
        }
    }

    fn values(
        &self,
        name: &str,
        n: Option<usize>,
        dim: Dim,
    ) -> Result<Option<Vec<f64>>, ScenarioError> {
        match self.node.attribute(name) {
            None => Ok(None),
            Some(t) => parse(t, n, dim)
                .map(Some)
                .map_err(|m| self.attr_err(name, m.to_string())),
        }
    }

    /// An optional number.
    pub fn num_opt(&self, name: &str, dim: Dim) -> Result<Option<f64>, ScenarioError> {
        Ok(self.values(name, Some(1), dim)?.map(|v| v[0]))
    }

    /// A number with a default.
    pub fn num_or(&self, name: &str, dim: Dim, default: f64) -> Result<f64, ScenarioError> {
        Ok(self.num_opt(name, dim)?.unwrap_or(default))
    }

    /// A required number.
    pub fn num(&self, name: &str, dim: Dim) -> Result<f64, ScenarioError> {
        self.num_opt(name, dim)?
            .ok_or_else(|| self.err(format!("missing required attribute '{name}'")))
    }

    /// An optional fixed-length vector.
    pub fn vec_opt<const N: usize>(
        &self,
        name: &str,
        dim: Dim,
    ) -> Result<Option<[f64; N]>, ScenarioError> {
        Ok(self
            .values(name, Some(N), dim)?
            .map(|v| std::array::from_fn(|i| v[i])))
    }

    /// A fixed-length vector with a default.
    pub fn vec_or<const N: usize>(
        &self,
        name: &str,
        dim: Dim,
        default: [f64; N],
    ) -> Result<[f64; N], ScenarioError> {
        Ok(self.vec_opt(name, dim)?.unwrap_or(default))
    }

    /// A required fixed-length vector.
    pub fn vec<const N: usize>(&self, name: &str, dim: Dim) -> Result<[f64; N], ScenarioError> {
        self.vec_opt(name, dim)?
            .ok_or_else(|| self.err(format!("missing required attribute '{name}'")))
    }

    /// A required list of any length.
    pub fn list(&self, name: &str, dim: Dim) -> Result<Vec<f64>, ScenarioError> {
        self.values(name, None, dim)?
            .ok_or_else(|| self.err(format!("missing required attribute '{name}'")))
    }

    /// An attribute that must be one of `choices` (`default` when absent, if given).
    pub fn choice(
        &self,
        name: &str,
        choices: &[&'static str],
        default: Option<&'static str>,
    ) -> Result<&'static str, ScenarioError> {
        let v = match (self.node.attribute(name), default) {
            (Some(v), _) => v,
            (None, Some(d)) => return Ok(d),
            (None, None) => return Err(self.err(format!("missing required attribute '{name}'"))),
        };
        choices
            .iter()
            .find(|c| **c == v.trim())
            .copied()
            .ok_or_else(|| {
                self.attr_err(name, format!("'{v}' is not one of: {}", choices.join(", ")))
            })
    }

    /// A boolean attribute (`true`/`false`).
    pub fn flag(&self, name: &str, default: bool) -> Result<bool, ScenarioError> {
        let d = if default { "true" } else { "false" };
        Ok(self.choice(name, &["true", "false"], Some(d))? == "true")
    }

    /// A non-negative integer.
    pub fn count(&self, name: &str) -> Result<Option<usize>, ScenarioError> {
        match self.node.attribute(name) {
            None => Ok(None),
            Some(t) => {
                t.trim().parse::<usize>().map(Some).map_err(|_| {
                    self.attr_err(name, format!("'{t}' is not a non-negative integer"))
                })
            }
        }
    }
}
