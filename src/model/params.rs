//! The parameter path: the numbers of a compiled model that studies vary without
//! recompiling (MuJoCo keeps them in `mjModel`, Drake in the `Context`; here they are a
//! value of their own beside the immutable [`Model`] and the mutable [`State`]).
//!
//! A [`Params`] holds one instance of every element of a model. Its defaults are the
//! model's own elements (shared, not copied); [`Params::set`] replaces the one element a
//! parameter belongs to by a copy with the new value, after checking the value against the
//! parameter's [`Rule`] and the copy against the element's own validator. Nothing else is
//! redone: the nodes, markers, DOF layout, sparsity pattern and every other element
//! (a shaft line's reduced matrices included) stay as compiled. Solvers evaluate elements
//! through the `Params` they are given.
//!
//! ```
//! use driveline::prelude::*;
//!
//! let mut b = ModelBuilder::new();
//! b.add_body(RigidBody::new("disk").mass(10.0).inertia_diag([0.5, 0.25, 0.25]));
//! b.add_marker(Marker::new("hub", "ground"));
//! b.add_connector(Bushing::new("mount", "hub", "disk").stiffness_diag([1e6; 6]));
//! let model = b.compile()?;
//! let mut params = model.params();
//! let k = model.param("mount", "stiffness_z")?;
//! assert_eq!(params.get(k), 1e6);
//! params.set(k, 2e6)?;
//! assert_eq!(params.get(k), 2e6);
//! // the rule of the parameter is checked, and the error names the element
//! let err = params.set(k, -1.0).unwrap_err();
//! assert!(err.to_string().contains("mount"));
//! # Ok::<(), driveline::Error>(())
//! ```

use super::{Element, ElementError, ElementId, Model};
use std::sync::Arc;

/// What values a parameter accepts. The one rule a parameter has: the model compiler, the
/// scenario validation and [`Params::set`] all check it (through [`ParamInfo::check`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    /// Any finite value.
    Finite,
    /// Finite and `>= 0`.
    NonNegative,
    /// Finite and `> 0`.
    Positive,
    /// Finite and within `[min, max]`.
    Within {
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// Finite and strictly between `min` and `max`: `(min, max)`.
    Between {
        /// Lower bound (excluded).
        min: f64,
        /// Upper bound (excluded).
        max: f64,
    },
    /// Finite, `>= min` and `< max`: `[min, max)`.
    HalfOpen {
        /// Smallest allowed value.
        min: f64,
        /// Upper bound (excluded).
        max: f64,
    },
}

impl Rule {
    /// Whether `value` satisfies the rule.
    pub fn accepts(&self, value: f64) -> bool {
        value.is_finite()
            && match *self {
                Rule::Finite => true,
                Rule::NonNegative => value >= 0.0,
                Rule::Positive => value > 0.0,
                Rule::Within { min, max } => (min..=max).contains(&value),
                Rule::Between { min, max } => value > min && value < max,
                Rule::HalfOpen { min, max } => value >= min && value < max,
            }
    }

    /// What the rule asks for, for messages (e.g. "finite and >= 0").
    pub fn describe(&self) -> String {
        match *self {
            Rule::Finite => "finite".into(),
            Rule::NonNegative => "finite and >= 0".into(),
            Rule::Positive => "finite and > 0".into(),
            Rule::Within { min, max } => format!("within [{min}, {max}]"),
            Rule::Between { min, max } => format!("within ({min}, {max})"),
            Rule::HalfOpen { min, max } => format!("within [{min}, {max})"),
        }
    }

    /// What the rule asks for, short, for a value in `unit` ("> 0", "in [0, 1]"); bounds of
    /// angles (`unit` "rad") in degrees ("in (0, 90) deg").
    pub fn requirement(&self, unit: &str) -> String {
        let deg = unit == "rad";
        let b = |x: f64| if deg { x.to_degrees() } else { x };
        let tail = if deg { " deg" } else { "" };
        match *self {
            Rule::Finite => "finite".into(),
            Rule::NonNegative => ">= 0".into(),
            Rule::Positive => "> 0".into(),
            Rule::Within { min, max } => format!("in [{}, {}]{tail}", b(min), b(max)),
            Rule::Between { min, max } => format!("in ({}, {}){tail}", b(min), b(max)),
            Rule::HalfOpen { min, max } => format!("in [{}, {}){tail}", b(min), b(max)),
        }
    }
}

/// A numeric parameter an element exposes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamInfo {
    /// Name, as the scenario attribute (e.g. `radial_stiffness`).
    pub name: &'static str,
    /// SI unit (e.g. `N/m`).
    pub unit: &'static str,
    /// Allowed values.
    pub rule: Rule,
}

impl ParamInfo {
    /// A parameter.
    pub const fn new(name: &'static str, unit: &'static str, rule: Rule) -> Self {
        Self { name, unit, rule }
    }

    /// The same parameter under another name (e.g. a scenario attribute `x` of the child
    /// element `limits`, `limits.x`), with the same unit and rule.
    pub const fn renamed(self, name: &'static str) -> Self {
        Self { name, ..self }
    }

    /// Check `value` against the rule: the one validator of the limit, used by the
    /// element, the scenario validation and [`Params::set`].
    pub fn check(&self, value: f64) -> Result<(), ElementError> {
        if self.rule.accepts(value) {
            Ok(())
        } else {
            Err(ElementError::OutOfRange {
                parameter: self.name.into(),
                value,
                requirement: self.rule,
                unit: self.unit,
            })
        }
    }
}

/// Check every parameter of `infos` (`value(i)` of parameter `i`) against its rule, in
/// order; the first one that breaks it is the error.
pub fn check_params(infos: &[ParamInfo], value: impl Fn(usize) -> f64) -> Result<(), ElementError> {
    infos
        .iter()
        .enumerate()
        .try_for_each(|(i, p)| p.check(value(i)))
}

/// The parameter called `name` in `infos`, found at compile time (a missing name does not
/// compile), so that a table elsewhere (the scenario attributes) takes its rule from the
/// element instead of stating it again.
pub const fn param(infos: &[ParamInfo], name: &str) -> ParamInfo {
    let mut i = 0;
    while i < infos.len() {
        if str_eq(infos[i].name, name) {
            return infos[i];
        }
        i += 1;
    }
    panic!("no parameter of that name")
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The parameters of `parts` one after the other (`N` their total), for elements whose
/// parameter list depends on their options.
pub const fn concat_params<const N: usize>(parts: &[&[ParamInfo]]) -> [ParamInfo; N] {
    let mut out = [ParamInfo::new("", "", Rule::Finite); N];
    let (mut k, mut i) = (0, 0);
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            out[k] = parts[i][j];
            k += 1;
            j += 1;
        }
        i += 1;
    }
    assert!(k == N, "concat_params: N is not the total length");
    out
}

/// A typed handle to one parameter of one element of one model
/// ([`Model::param`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ParamId {
    model: u64,
    element: ElementId,
    index: usize,
}

impl ParamId {
    /// The element the parameter belongs to.
    pub fn element(&self) -> ElementId {
        self.element
    }
    /// Its index in the element's [`Element::params`].
    pub fn index(&self) -> usize {
        self.index
    }
}

/// Why a parameter cannot be found or set.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ParamError {
    /// No element of that name.
    #[error("no element named '{element}'")]
    UnknownElement {
        /// The name asked for.
        element: String,
    },
    /// The element has no such parameter.
    #[error("{kind} '{element}' has no parameter '{attribute}' (it has: {known})")]
    UnknownAttribute {
        /// Element.
        element: String,
        /// Its kind.
        kind: &'static str,
        /// The attribute asked for.
        attribute: String,
        /// The parameters it has, comma-separated (or "none").
        known: String,
    },
    /// The value breaks the parameter's rule.
    #[error("{kind} '{element}': {attribute} = {value} {unit} must be {rule}")]
    OutOfRange {
        /// Element.
        element: String,
        /// Its kind.
        kind: &'static str,
        /// Parameter.
        attribute: &'static str,
        /// Value given.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// What the rule asks for.
        rule: String,
    },
    /// The element's validator rejects the new value (a rule across its parameters).
    #[error("{kind} '{element}': {attribute} = {value}: {reason}")]
    Rejected {
        /// Element.
        element: String,
        /// Its kind.
        kind: &'static str,
        /// Parameter.
        attribute: &'static str,
        /// Value given.
        value: f64,
        /// Why.
        reason: ElementError,
    },
    /// The element cannot change this parameter once compiled.
    #[error(
        "{kind} '{element}': {attribute} = {value}: the element cannot change this parameter after compiling"
    )]
    NotSettable {
        /// Element.
        element: String,
        /// Its kind.
        kind: &'static str,
        /// Parameter.
        attribute: &'static str,
        /// Value given.
        value: f64,
    },
    /// The new value would change what the element attaches to or how many equations it
    /// adds.
    #[error(
        "{kind} '{element}': {attribute} = {value}: the change would alter the model's structure"
    )]
    Structural {
        /// Element.
        element: String,
        /// Its kind.
        kind: &'static str,
        /// Parameter.
        attribute: &'static str,
        /// Value given.
        value: f64,
    },
    /// The parameter handle belongs to another model.
    #[error("the parameter handle belongs to another model")]
    ForeignModel,
}

/// The values of every element parameter of one model (see the module documentation).
#[derive(Clone, Debug)]
pub struct Params {
    model: u64,
    elements: Vec<Arc<dyn Element>>,
}

impl Params {
    pub(crate) fn new(model: u64, elements: Vec<Arc<dyn Element>>) -> Self {
        Self { model, elements }
    }

    /// The element instances, in the model's element order.
    pub fn elements(&self) -> &[Arc<dyn Element>] {
        &self.elements
    }

    /// The instance of element `id`.
    pub fn element(&self, id: ElementId) -> &dyn Element {
        self.elements[id.0].as_ref()
    }

    /// Whether these are the parameters of `model`.
    pub fn belongs_to(&self, model: &Model) -> bool {
        self.model == model.tag() && self.elements.len() == model.elements().len()
    }

    /// The value of parameter `id`.
    pub fn get(&self, id: ParamId) -> f64 {
        self.elements[id.element.0].param(id.index)
    }

    /// Set parameter `id` to `value`: checked against its rule, then the element's copy
    /// against the element's validator. On error nothing changes.
    pub fn set(&mut self, id: ParamId, value: f64) -> Result<(), ParamError> {
        if id.model != self.model {
            return Err(ParamError::ForeignModel);
        }
        let old = &self.elements[id.element.0];
        let info = old.params()[id.index];
        let (element, kind) = (old.name().to_string(), old.kind());
        if !info.rule.accepts(value) {
            return Err(ParamError::OutOfRange {
                element,
                kind,
                attribute: info.name,
                value,
                unit: info.unit,
                rule: info.rule.describe(),
            });
        }
        let attribute = info.name;
        let Some(new) = old.with_param(id.index, value) else {
            return Err(ParamError::NotSettable {
                element,
                kind,
                attribute,
                value,
            });
        };
        if let Err(reason) = new.validate() {
            return Err(ParamError::Rejected {
                element,
                kind,
                attribute,
                value,
                reason,
            });
        }
        // a parameter is a number of a force law: it may not change what the element
        // attaches to or how many equations it adds
        if new.connectivity() != old.connectivity()
            || new.n_multipliers() != old.n_multipliers()
            || new.memory_len() != old.memory_len()
        {
            return Err(ParamError::Structural {
                element,
                kind,
                attribute,
                value,
            });
        }
        self.elements[id.element.0] = Arc::from(new);
        Ok(())
    }
}

impl Model {
    /// The default parameters: the values the model was compiled with (cheap: the elements
    /// are shared until a parameter is set).
    pub fn params(&self) -> Params {
        Params::new(self.tag, self.elements.clone())
    }

    /// The handle of parameter `attribute` of element `element`.
    pub fn param(&self, element: &str, attribute: &str) -> Result<ParamId, ParamError> {
        let id = self
            .element_id(element)
            .ok_or_else(|| ParamError::UnknownElement {
                element: element.into(),
            })?;
        let e = &self.elements[id.0];
        let infos = e.params();
        match infos.iter().position(|p| p.name == attribute) {
            Some(index) => Ok(ParamId {
                model: self.tag,
                element: id,
                index,
            }),
            None => Err(ParamError::UnknownAttribute {
                element: element.into(),
                kind: e.kind(),
                attribute: attribute.into(),
                known: if infos.is_empty() {
                    "none".into()
                } else {
                    infos.iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
                },
            }),
        }
    }

    /// Every parameter of the model: `(element name, parameter)`, in element order.
    pub fn parameter_list(&self) -> Vec<(&str, ParamInfo)> {
        self.elements
            .iter()
            .flat_map(|e| e.params().iter().map(move |p| (e.name(), *p)))
            .collect()
    }

    pub(crate) fn tag(&self) -> u64 {
        self.tag
    }
}

/// A tag unique to each compiled model in this process, so a parameter handle of one model
/// is never applied to another.
pub(crate) fn next_tag() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}
