//! Checks of a chain before it is propagated: every parameter in range, every item and
//! boundary one that exists for the chain's motion. Errors name the item.

use super::error::{Bound, ItemPath, ItemProblem, TmmError};
use super::{Chain, Field, Item, Motion, Point, Spring};

/// `value` finite and above `bound`, else the problem naming `what`.
fn check(what: &'static str, value: f64, bound: Bound) -> Result<(), ItemProblem> {
    let ok = match bound {
        Bound::Positive => value > 0.0,
        Bound::NonNegative => value >= 0.0,
    };
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ItemProblem::OutOfRange { what, value, bound })
    }
}

impl Spring {
    fn validate(&self) -> Result<(), ItemProblem> {
        check("stiffness", self.stiffness, Bound::NonNegative)?;
        check("damping", self.damping, Bound::NonNegative)?;
        check("loss factor", self.loss_factor, Bound::NonNegative)
    }
}

impl Field {
    fn validate(&self) -> Result<(), ItemProblem> {
        use Bound::{NonNegative, Positive};
        match *self {
            Field::Rod {
                length,
                ea,
                mass_per_length,
            } => {
                check("length", length, Positive)?;
                check("EA", ea, Positive)?;
                check("mass per length", mass_per_length, NonNegative)
            }
            Field::Shaft {
                length,
                gj,
                inertia_per_length,
            } => {
                check("length", length, Positive)?;
                check("GJ", gj, Positive)?;
                check("inertia per length", inertia_per_length, NonNegative)
            }
            Field::Beam(b) => {
                check("length", b.length, Positive)?;
                check("EI", b.ei, Positive)?;
                check("mass per length", b.mass_per_length, NonNegative)?;
                check(
                    "rotary inertia per length",
                    b.rotary_inertia_per_length,
                    NonNegative,
                )?;
                if let Some(k) = b.shear_stiffness {
                    check("shear stiffness", k, Positive)?;
                }
                if !b.load_per_length.is_finite() {
                    return Err(ItemProblem::NotFinite {
                        what: "distributed load",
                    });
                }
                Ok(())
            }
        }
    }
}

impl Point {
    fn validate(&self, motion: Motion) -> Result<(), ItemProblem> {
        let bending = motion == Motion::Bending;
        let need = |ok: bool, what: &'static str| {
            if ok {
                Ok(())
            } else {
                Err(ItemProblem::PointMotion { what, motion })
            }
        };
        let finite = |ok: bool, what: &'static str| {
            if ok {
                Ok(())
            } else {
                Err(ItemProblem::NotFinite { what })
            }
        };
        match self {
            Point::Mass(m) | Point::Inertia(m) => {
                check("lumped mass/inertia", *m, Bound::NonNegative)?;
                // axial chains have no inertia, torsional ones no translational mass
                let misplaced = (motion == Motion::Axial && matches!(self, Point::Inertia(_)))
                    || (motion == Motion::Torsional && matches!(self, Point::Mass(_)));
                need(!misplaced, "this lumped element")
            }
            Point::Ground(s) => s.validate(),
            Point::GroundRotation(s) => {
                s.validate()?;
                need(bending, "a rotational spring to ground")
            }
            Point::Series(s) => {
                s.validate()?;
                if s.stiffness == 0.0 && s.damping == 0.0 && s.loss_factor == 0.0 {
                    return Err(ItemProblem::EmptySeries);
                }
                need(!bending, "an in-line spring (use Hinge in bending)")
            }
            Point::Hinge(s) => {
                if let Some(s) = s {
                    s.validate()?;
                }
                need(bending, "a moment release")
            }
            Point::Support { offset } | Point::Clamp { offset } => {
                finite(offset.is_finite(), "support offset")
            }
            Point::Separation => Ok(()),
            Point::Force(f) => finite(f.re.is_finite() && f.im.is_finite(), "force"),
            Point::Moment(f) => {
                finite(f.re.is_finite() && f.im.is_finite(), "moment")?;
                need(bending, "a point moment")
            }
        }
    }
}

/// Checks `items` (of the chain or branch at `branches`) against the motion `m`.
fn validate_items(items: &[Item], m: Motion, branches: &[usize]) -> Result<(), TmmError> {
    for (index, it) in items.iter().enumerate() {
        let bad = |why: ItemProblem| TmmError::InvalidItem {
            item: ItemPath::Item {
                branches: branches.to_vec(),
                index,
            },
            why,
        };
        match it {
            Item::Field(f) => {
                if f.motion() != m {
                    return Err(bad(ItemProblem::FieldMotion {
                        field: f.motion(),
                        chain: m,
                    }));
                }
                f.validate().map_err(bad)?;
            }
            Item::Point(p) => p.validate(m).map_err(bad)?,
            Item::Station(_) => {}
            Item::Branch(b) => {
                if m == Motion::Bending {
                    return Err(bad(ItemProblem::BranchInBending));
                }
                if !(b.ratio.is_finite() && b.ratio != 0.0) {
                    return Err(bad(ItemProblem::BranchRatio { ratio: b.ratio }));
                }
                if b.end.zero_components(m).is_none() {
                    return Err(bad(ItemProblem::BranchEnd { boundary: b.end }));
                }
                let mut inner = branches.to_vec();
                inner.push(index);
                validate_items(&b.items, m, &inner)?;
            }
        }
    }
    Ok(())
}

impl Chain {
    /// Check every item against the motion; errors name the item.
    pub fn validate(&self) -> Result<(), TmmError> {
        let m = self.motion;
        for (item, b) in [
            (ItemPath::StartBoundary, self.start),
            (ItemPath::EndBoundary, self.end),
        ] {
            if b.zero_components(m).is_none() {
                return Err(TmmError::InvalidItem {
                    item,
                    why: ItemProblem::BoundaryMotion {
                        boundary: b,
                        motion: m,
                    },
                });
            }
        }
        validate_items(&self.items, m, &[])
    }
}
