//! The reference shaft line as an alignment model.

use super::line::{Bearing, ShaftLine};
use crate::fe::Material;

/// The reference shaft line of [`crate::reference::shaft_line`] for alignment: hollow
/// 0.60/0.25 m steel from the flange (-1 m) to the propeller (-110 m), its bearings (the
/// thrust bearing and the ten line bearings, named and placed as there) rigid, the
/// propeller's weight (30 000 kg) at -110 m.
pub fn reference_line() -> ShaftLine {
    use crate::reference::shaft_line::{
        BEARING_X, BEARINGS, FLANGE_X, PROPELLER, PROPELLER_X, THRUST_BEARING_X,
    };
    let mut l = ShaftLine::new(FLANGE_X, Material::steel());
    l.segment(PROPELLER_X, 0.60, 0.25);
    // BEARINGS lists the thrust bearing first, then the line bearings of BEARING_X
    let stations = std::iter::once(THRUST_BEARING_X).chain(BEARING_X);
    for (name, x) in BEARINGS.iter().zip(stations) {
        l.bearings.push(Bearing::rigid(name, x));
    }
    l.weights
        .push(("propeller".into(), PROPELLER_X, PROPELLER.0 * 9.81));
    l
}
