//! Element implementations: bushings, bearings, springs, gear meshes, beams, superelements,
//! couplings, constraints and loads. The interface they implement ([`Element`] and
//! [`Connector`]) lives in [`crate::model`]; users add their own mechanisms the same way.
//!
//! [`Element`]: crate::model::Element
//! [`Connector`]: crate::model::connector::Connector

pub mod beam;
pub mod bearing;
pub mod bushing;
pub mod constraint;
pub mod coupling;
pub mod flexible_joint;
pub mod gear_mesh;
pub mod iso6336;
pub mod loads;
pub mod superelement;
pub mod torsional_spring;
