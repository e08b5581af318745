//! Reading and writing the numeric attributes of an element through its kind's attribute
//! table ([`crate::spec::attributes`]): each is read in the units of its dimension, required
//! or with its default, and written in plain SI numbers in table order.

use super::ScenarioError;
use super::write::X;
use super::xml::El;
use crate::spec::attributes::Attribute;

/// Read every attribute of `table` from `e` into `item`.
pub(super) fn read_table<S>(
    e: &El<'_, '_>,
    table: &[&Attribute<S>],
    item: &mut S,
) -> Result<(), ScenarioError> {
    for a in table {
        let v = match a.default {
            None => e.num(a.name, a.dim)?,
            Some(d) => e.num_or(a.name, a.dim, d)?,
        };
        (a.set)(item, v);
    }
    Ok(())
}

/// [`read_table`] of a table of values.
pub(super) fn read_all<S>(
    e: &El<'_, '_>,
    table: &[Attribute<S>],
    item: &mut S,
) -> Result<(), ScenarioError> {
    read_table(e, &table.iter().collect::<Vec<_>>(), item)
}

/// The attribute names of `table`.
pub(super) fn names<'t, S>(table: impl IntoIterator<Item = &'t Attribute<S>>) -> Vec<&'static str>
where
    S: 't,
{
    table.into_iter().map(|a| a.name).collect()
}

/// `x` with the attributes of `table` of `item` that are written.
pub(super) fn write_table<'t, S: 't>(
    x: X,
    table: impl IntoIterator<Item = &'t Attribute<S>>,
    item: &S,
) -> X {
    table.into_iter().fold(x, |x, a| {
        if a.written(item) {
            x.n(a.name, (a.get)(item))
        } else {
            x
        }
    })
}
