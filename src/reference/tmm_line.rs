//! The reference shaft line of [`crate::reference::shaft_line`] as transfer-matrix chains (for
//! the TMM-vs-FE tests and the `tmm` benchmark): hollow steel 0.60/0.25 m from the flange
//! (x = -1 m) to the propeller (x = -110 m), Timoshenko with rotary inertia, the propeller
//! as a lumped mass with polar and diametral inertia.

use crate::analyses::tmm::{Boundary, Chain, Field, Motion, Point, TmmError};
use crate::fe::{Material, Section};
use crate::reference::shaft_line::{BEARING_X, FLANGE_X, PROPELLER, PROPELLER_X, THRUST_BEARING_X};

fn section() -> Result<Section, TmmError> {
    Ok(Section::hollow_circle(0.60, 0.25)?)
}

/// Stations (x, name) of the supports in line order: TB, B1..B10.
fn supports() -> Vec<(f64, String)> {
    let mut s = vec![(THRUST_BEARING_X, "TB".to_string())];
    s.extend(
        BEARING_X
            .iter()
            .enumerate()
            .map(|(i, &x)| (x, format!("B{}", i + 1))),
    );
    s
}

/// Torsion: flange held (as in [`crate::reference::shaft_line::add_supports`]), propeller polar
/// inertia at the free end; named stations at the bearings.
pub fn torsional_chain() -> Result<Chain, TmmError> {
    let (sec, mat) = (section()?, Material::steel());
    let mut c = Chain::new(Motion::Torsional, Boundary::Fixed);
    let mut x = FLANGE_X;
    for (xs, name) in supports() {
        c = c.field(Field::shaft(x - xs, &sec, &mat)).station(&name);
        x = xs;
    }
    Ok(c.field(Field::shaft(x - PROPELLER_X, &sec, &mat))
        .point(Point::Inertia(PROPELLER.1))
        .station("propeller")
        .end(Boundary::Free))
}

/// Bending in one plane: free flange end, rigid lateral supports at TB and B1..B10, the
/// propeller's mass and diametral inertia at the free end.
pub fn bending_chain() -> Result<Chain, TmmError> {
    let (sec, mat) = (section()?, Material::steel());
    let mut c = Chain::new(Motion::Bending, Boundary::Free);
    let mut x = FLANGE_X;
    for (xs, name) in supports() {
        c = c
            .field(Field::timoshenko(x - xs, &sec, &mat)?)
            .station(&name)
            .point(Point::Support { offset: 0.0 });
        x = xs;
    }
    Ok(c.field(Field::timoshenko(x - PROPELLER_X, &sec, &mat)?)
        .point(Point::Mass(PROPELLER.0))
        .point(Point::Inertia(PROPELLER.2))
        .station("propeller")
        .end(Boundary::Free))
}
