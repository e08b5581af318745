//! Couplings as transfer-matrix items (couplings paper, "Transfer Matrices" and the
//! coupling sections): the equivalent flange segment, the elastic core of flexible, disc
//! and diaphragm couplings, the fluid coupling and the gear coupling's moment release.

use super::{Field, Item, Motion, Point, Spring};
use crate::elements::coupling::FlangeEquivalent;
use crate::elements::coupling::flexible::{AxialLaw, ElasticCore};
use crate::elements::coupling::fluid::FluidCoupling;
use crate::elements::coupling::gear::GearCoupling;
use crate::fe::{FeError, Material, Section};

/// The transfer-matrix items of a flange pair in a chain of `motion` (the equivalent field
/// between the two lumped halves), for `material`.
pub fn flange_items(
    flange: &FlangeEquivalent,
    motion: Motion,
    material: &Material,
) -> Result<Vec<Item>, FeError> {
    let sec = Section::solid_circle(flange.diameter)?;
    let (field, ends) = match motion {
        Motion::Axial => (
            Field::rod(flange.length, &sec, material),
            vec![Point::Mass(flange.end_mass)],
        ),
        Motion::Torsional => (
            Field::shaft(flange.length, &sec, material),
            vec![Point::Inertia(flange.end_polar_inertia)],
        ),
        Motion::Bending => (
            Field::timoshenko(flange.length, &sec, material)?,
            vec![
                Point::Mass(flange.end_mass),
                Point::Inertia(flange.end_diametral_inertia),
            ],
        ),
    };
    let mut items: Vec<Item> = ends.iter().map(|p| Item::Point(*p)).collect();
    items.push(Item::Field(field));
    items.extend(ends.iter().map(|p| Item::Point(*p)));
    Ok(items)
}

/// The transfer-matrix point of an elastic core in a chain of `motion` at spin `speed`
/// (rad/s, for a speed table): an in-line spring-damper in axial and torsional chains, a
/// moment release with the bending spring in bending (the radial flexibility, a shear
/// hinge, is not represented: the point is rigid in shear). A tabulated axial law enters
/// with its slope at zero deflection; use [`crate::elements::coupling::linearization`] for
/// an amplitude-dependent equivalent.
pub fn elastic_core_point(core: &ElasticCore, motion: Motion, speed: f64) -> Point {
    match motion {
        Motion::Axial => {
            let (k, c) = match &core.axial {
                AxialLaw::Linear(kc) => (kc.k, kc.c),
                AxialLaw::Table { force, damping } => (force.slope(0.0), *damping),
                AxialLaw::SpeedTable { stiffness, damping } => {
                    (stiffness.eval(speed.abs()), *damping)
                }
            };
            Point::Series(Spring::damped(k, c))
        }
        Motion::Torsional => Point::Series(Spring::damped(core.torsion.k, core.torsion.c)),
        Motion::Bending => Point::Hinge(Some(Spring::damped(core.bending.k, core.bending.c))),
    }
}

/// Torsional transfer-matrix points of a fluid coupling at the operating speed: impeller
/// inertia, the complex spring-damper, runner inertia (couplings paper: "lumped inertias
/// connected by a lumped spring and a lumped damper in parallel").
pub fn fluid_torsion_points(
    coupling: &FluidCoupling,
    impeller_inertia: f64,
    runner_inertia: f64,
    speed: f64,
) -> Vec<Point> {
    let (k, c) = coupling.coefficients(speed);
    vec![
        Point::Inertia(impeller_inertia),
        Point::Series(Spring::damped(k, c)),
        Point::Inertia(runner_inertia),
    ]
}

/// Bending (or axial, without the inertias) transfer-matrix points of a fluid coupling:
/// the two masses `(mass, diametral inertia)` and no transmission between them.
pub fn fluid_bending_points(impeller: (f64, f64), runner: (f64, f64)) -> Vec<Point> {
    vec![
        Point::Mass(impeller.0),
        Point::Inertia(impeller.1),
        Point::Separation,
        Point::Mass(runner.0),
        Point::Inertia(runner.1),
    ]
}

/// A gear coupling's lumped bending spring as the transfer-matrix point of a moment
/// release (a pure release when it has none).
pub fn gear_bending_point(coupling: &GearCoupling) -> Point {
    let b = coupling.bending_spring();
    if b.k > 0.0 || b.c > 0.0 {
        Point::Hinge(Some(Spring::damped(b.k, b.c)))
    } else {
        Point::Hinge(None)
    }
}
