//! Common imports: `use driveline::prelude::*;`.

pub use crate::elements::bushing::Bushing;
pub use crate::elements::constraint::fixed::FixedJoint;
pub use crate::elements::constraint::revolute::RevoluteJoint;
pub use crate::elements::constraint::speed::{SpeedConstraint, SpeedProfile};
pub use crate::elements::loads::{ConstantLoad, LoadFrame, SpeedTorque, TorqueLaw, UserLoad};
pub use crate::elements::torsional_spring::TorsionalSpring;
pub use crate::error::{CompileError, Error, SolveError};
pub use crate::math::Real;
pub use crate::model::connector::{Connector, ConnectorOut, Kinematics};
pub use crate::model::params::Params;
pub use crate::model::{Element, Marker, Model, ModelBuilder, Output, RigidBody, State};
