//! The numeric attributes of every scenario element kind, one table per kind (and per
//! variant where a kind's attributes depend on its type, e.g. a coupling's), defined next
//! to the kind's spec type.
//!
//! An [`Attribute`] is a scenario attribute's name, its [`Dim`] (the units a value may be
//! given in), its default (`None`: required), when the writer writes it, accessors into the
//! spec item and a [`ParamInfo`]: the name used in messages, the SI unit and the one
//! [`Rule`](crate::model::Rule). Where the element has the number as a parameter the
//! `ParamInfo` is the element's own ([`param`] finds it by name at compile time), so a limit
//! is stated once, in the element, and checked by one function ([`ParamInfo::check`]):
//!
//! - the scenario reader reads every table attribute (required or with its default, in the
//!   units of its dimension) and accepts no other numeric attribute;
//! - the writer writes them in table order;
//! - [`ModelSpec::validate`] checks each value against its rule;
//! - [`ModelSpec::set_attribute`] sets any numeric attribute of a named item by its
//!   scenario name (the spec-level path: the spec is compiled again; runtime parameters of a
//!   compiled model go through [`Params`](crate::model::Params) instead).
//!
//! Attributes that are not single numbers (names, references, choices, flags, counts,
//! vectors, tables) are read and written by hand; a test checks the reader, the writer and
//! the tables against each other for every kind.
//!
//! ```
//! use driveline::spec::*;
//! let mut spec = ModelSpec::new("one_bearing");
//! spec.bodies.push(BodySpec::new(
//!     "shaft",
//!     MassSpec::Inertial(InertialSpec::new(10.0, [0.5, 0.25, 0.25])),
//! ));
//! spec.bearings.push(BearingSpec {
//!     name: "front_bearing".into(), parent: "ground".into(), child: "shaft".into(),
//!     origin: Pose::default(), radial_stiffness: 1e9, axial_stiffness: 1e8,
//!     radial_damping: 0.0, axial_damping: 0.0, tilt_stiffness: 0.0, tilt_damping: 0.0,
//! });
//! spec.set_attribute("front_bearing", "radial_stiffness", 2e9)?;
//! assert_eq!(spec.bearings[0].radial_stiffness, 2e9);
//! // the element's rule: a bearing's radial stiffness must be > 0
//! let err = spec.set_attribute("front_bearing", "radial_stiffness", 0.0).unwrap_err();
//! assert!(err.to_string().contains("radial_stiffness must be > 0"));
//! # Ok::<(), SpecError>(())
//! ```

mod analysis;
mod body;
mod connector;
mod coupling;
mod flexible;
mod gear_mesh;

pub use analysis::{ANALYSIS_ATTRIBUTES, ANALYSIS_OPTIONAL, AnalysisOptional, analysis_optional};
pub use body::{DENSITY_ATTRIBUTES, INERTIAL_ATTRIBUTES};
pub use connector::*;
pub use coupling::*;
pub use flexible::*;
pub use gear_mesh::*;

use super::{Dim, ModelSpec, SpecError};
use crate::model::{ElementError, ParamInfo};

pub use crate::model::params::param;

/// A spec item with a table of attributes: the kind it is (its scenario tag), its name, and
/// its numeric attributes.
pub trait Item: Sized + 'static {
    /// The kind (the scenario tag, e.g. `"bearing"`).
    const KIND: &'static str;
    /// The item's name.
    fn item_name(&self) -> &str;
    /// Its single-number attributes (for its variant): read, written, validated and set
    /// through the table.
    fn attributes(&self) -> Vec<&'static Attribute<Self>>;
    /// Its other numeric attributes: the components of vector attributes (`force_x`) and of
    /// 6-vector children (`stiffness_rx`), validated and set through the table but read and
    /// written by hand.
    fn components(&self) -> Vec<&'static Attribute<Self>> {
        Vec::new()
    }
    /// Set attribute `attribute` of its child element `child` (`None`: no such child).
    fn set_child(
        &mut self,
        _child: &str,
        _attribute: &str,
        _value: f64,
    ) -> Option<Result<(), SpecError>> {
        None
    }
    /// Check the attributes of its child elements.
    fn check_children(&self) -> Result<(), SpecError> {
        Ok(())
    }
    /// The names of its child elements' attributes (`child.attribute`), for messages.
    fn child_attributes(&self) -> Vec<String> {
        Vec::new()
    }
}

/// Check every numeric attribute of `item` against its rule, children included.
pub fn check_item<S: Item>(item: &S) -> Result<(), SpecError> {
    let mut table = item.attributes();
    table.extend(item.components());
    check_all(S::KIND, item.item_name(), &table, item)?;
    item.check_children()
}

/// Set attribute `attribute` of `item` to `value` (checked against its rule).
pub fn set_item<S: Item>(item: &mut S, attribute: &str, value: f64) -> Result<(), SpecError> {
    if let Some((child, a)) = attribute.split_once('.')
        && let Some(r) = item.set_child(child, a, value)
    {
        return r;
    }
    let mut table = item.attributes();
    table.extend(item.components());
    let name = item.item_name().to_string();
    set_in(S::KIND, &name, &table, item, attribute, value).map_err(|e| match e {
        SpecError::UnknownAttribute {
            kind,
            item: i,
            attribute,
            mut known,
        } => {
            for c in item.child_attributes() {
                if known == "none" {
                    known = c;
                } else {
                    known = format!("{known}, {c}");
                }
            }
            SpecError::UnknownAttribute {
                kind,
                item: i,
                attribute,
                known,
            }
        }
        e => e,
    })
}

/// Set attribute `attribute` of a child element `child` (of kind `kind`, in item `name`)
/// through its table.
pub(crate) fn set_child_in<C>(
    kind: &'static str,
    name: &str,
    table: &'static [Attribute<C>],
    child: &mut C,
    attribute: &str,
    value: f64,
) -> Result<(), SpecError> {
    let t: Vec<&Attribute<C>> = table.iter().collect();
    set_in(kind, name, &t, child, attribute, value)
}

/// When the writer writes an attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Write {
    /// Always.
    Always,
    /// Only when it is not zero.
    NonZero,
}

/// One numeric attribute of a scenario element kind, on spec items of type `S`.
pub struct Attribute<S> {
    /// Attribute name in the scenario file (`child.attribute` for an attribute of a child
    /// element, e.g. `limits.dx_min`, when addressed from the item).
    pub name: &'static str,
    /// Its dimension: the units it may be given in.
    pub dim: Dim,
    /// Its default; `None`: required.
    pub default: Option<f64>,
    /// When the writer writes it.
    pub write: Write,
    /// Name in messages, SI unit and rule (the element's parameter where it has one).
    pub info: ParamInfo,
    /// Its value in an item.
    pub get: fn(&S) -> f64,
    /// Set its value in an item.
    pub set: fn(&mut S, f64),
}

impl<S> std::fmt::Debug for Attribute<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Attribute")
            .field("name", &self.name)
            .field("dim", &self.dim)
            .field("default", &self.default)
            .field("write", &self.write)
            .field("info", &self.info)
            .finish()
    }
}

impl<S> Attribute<S> {
    /// A required attribute named and ruled by `info`, always written.
    pub const fn required(
        info: ParamInfo,
        dim: Dim,
        get: fn(&S) -> f64,
        set: fn(&mut S, f64),
    ) -> Self {
        Self {
            name: info.name,
            dim,
            default: None,
            write: Write::Always,
            info,
            get,
            set,
        }
    }

    /// An optional attribute named and ruled by `info`, default `default`.
    pub const fn optional(
        info: ParamInfo,
        dim: Dim,
        default: f64,
        write: Write,
        get: fn(&S) -> f64,
        set: fn(&mut S, f64),
    ) -> Self {
        Self {
            name: info.name,
            dim,
            default: Some(default),
            write,
            info,
            get,
            set,
        }
    }

    /// An attribute named and ruled by `info` with accessors `(get, set)` (e.g. from
    /// [`in_variant`]); `default` `None`: required.
    pub const fn with_access(
        info: ParamInfo,
        dim: Dim,
        default: Option<f64>,
        write: Write,
        access: (fn(&S) -> f64, fn(&mut S, f64)),
    ) -> Self {
        Self {
            name: info.name,
            dim,
            default,
            write,
            info,
            get: access.0,
            set: access.1,
        }
    }

    /// The same attribute under the scenario name `name` (its messages keep the name of
    /// `info`, e.g. both pressure-angle attributes report "pressure angle").
    pub const fn named(self, name: &'static str) -> Self {
        Self { name, ..self }
    }

    /// Its value in `item`, checked against its rule.
    pub fn check(&self, item: &S) -> Result<(), ElementError> {
        self.info.check((self.get)(item))
    }

    /// Whether the writer writes it for `item`.
    pub fn written(&self, item: &S) -> bool {
        match self.write {
            Write::Always => true,
            Write::NonZero => (self.get)(item) != 0.0,
        }
    }
}

/// `Attribute` of field `$f` (a path such as `radial.stiffness`) of `$S`; the forms are
/// `req` (required), `opt` (default, written always) and `nz` (default, written when not
/// zero).
macro_rules! attr {
    (req $S:ty, $info:expr, $dim:expr, $($f:tt)+) => {
        $crate::spec::attributes::Attribute::<$S>::required(
            $info,
            $dim,
            |s: &$S| s.$($f)+,
            |s: &mut $S, v| s.$($f)+ = v,
        )
    };
    (opt $S:ty, $info:expr, $dim:expr, $default:expr, $($f:tt)+) => {
        $crate::spec::attributes::Attribute::<$S>::optional(
            $info,
            $dim,
            $default,
            $crate::spec::attributes::Write::Always,
            |s: &$S| s.$($f)+,
            |s: &mut $S, v| s.$($f)+ = v,
        )
    };
    (nz $S:ty, $info:expr, $dim:expr, $($f:tt)+) => {
        $crate::spec::attributes::Attribute::<$S>::optional(
            $info,
            $dim,
            0.0,
            $crate::spec::attributes::Write::NonZero,
            |s: &$S| s.$($f)+,
            |s: &mut $S, v| s.$($f)+ = v,
        )
    };
}
pub(crate) use attr;

/// Accessors `(get, set)` of a number inside one variant of an enum field: `$e` is the
/// path from the item to the enum, `$V { $b }` the variant and its field binding, `$($f)*`
/// the path from the binding to the number (empty for the binding itself). The getter of
/// another variant is NaN and its setter does nothing (a table is only used with its own
/// variant).
macro_rules! in_variant {
    ($S:ty, $($e:ident).+, $V:path { $b:ident } $(. $f:ident)*) => {
        (
            |s: &$S| match &s.$($e).+ {
                $V { $b, .. } => (*$b)$(.$f)*,
                #[allow(unreachable_patterns)]
                _ => f64::NAN,
            },
            |s: &mut $S, v: f64| {
                #[allow(irrefutable_let_patterns)]
                if let $V { $b, .. } = &mut s.$($e).+ {
                    (*$b)$(.$f)* = v;
                }
            },
        )
    };
}
pub(crate) use in_variant;

/// The attribute of `table` called `name`.
pub fn find<'t, S>(table: &[&'t Attribute<S>], name: &str) -> Option<&'t Attribute<S>> {
    table.iter().copied().find(|a| a.name == name)
}

/// Check every attribute of `table` of `item` (kind `kind`, named `name`) against its rule.
pub(crate) fn check_all<S>(
    kind: &'static str,
    name: &str,
    table: &[&Attribute<S>],
    item: &S,
) -> Result<(), SpecError> {
    for a in table {
        a.check(item).map_err(|error| SpecError::Element {
            kind,
            item: name.into(),
            error,
        })?;
    }
    Ok(())
}

/// Set attribute `attribute` of item `item` (kind `kind`) whose table is `table`.
pub(crate) fn set_in<S>(
    kind: &'static str,
    name: &str,
    table: &[&Attribute<S>],
    item: &mut S,
    attribute: &str,
    value: f64,
) -> Result<(), SpecError> {
    let Some(a) = find(table, attribute) else {
        return Err(SpecError::UnknownAttribute {
            kind,
            item: name.into(),
            attribute: attribute.into(),
            known: if table.is_empty() {
                "none".into()
            } else {
                table.iter().map(|a| a.name).collect::<Vec<_>>().join(", ")
            },
        });
    };
    a.info.check(value).map_err(|error| SpecError::Element {
        kind,
        item: name.into(),
        error,
    })?;
    (a.set)(item, value);
    Ok(())
}

impl ModelSpec {
    /// Set the numeric attribute `attribute` (its scenario name; `child.attribute` for an
    /// attribute of a child element, e.g. `limits.dx_min` or `axial_friction.stiffness`; a
    /// vector's components as `force_x`, a 6-vector's as `stiffness_rx`) of the item named
    /// `element` to `value` (SI), checked against the attribute's rule. The spec-level path
    /// for every numeric attribute, runtime or structural: build and compile the spec again
    /// for it to take effect ([`Params`](crate::model::Params) sets the runtime parameters
    /// of a compiled model without recompiling). The whole spec is not validated again:
    /// call [`ModelSpec::validate`] (or build it) for rules across attributes.
    pub fn set_attribute(
        &mut self,
        element: &str,
        attribute: &str,
        value: f64,
    ) -> Result<(), SpecError> {
        super::items::set_attribute(self, element, attribute, value)
    }
}
