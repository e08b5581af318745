//! Common imports: `use driveline::prelude::*;`.

pub use crate::elements::bushing::Bushing;
pub use crate::elements::constraint::fixed::FixedJoint;
pub use crate::elements::constraint::revolute::RevoluteJoint;
pub use crate::elements::constraint::speed::SpeedConstraint;
pub use crate::elements::constraint::speed::SpeedProfile;
pub use crate::elements::loads::ConstantLoad;
pub use crate::elements::loads::LoadFrame;
pub use crate::elements::loads::SpeedTorque;
pub use crate::elements::loads::TorqueLaw;
pub use crate::elements::loads::UserLoad;
pub use crate::elements::torsional_spring::TorsionalSpring;
pub use crate::error::CompileError;
pub use crate::error::Error;
pub use crate::error::SolveError;
pub use crate::math::Real;
pub use crate::model::Element;
pub use crate::model::Marker;
pub use crate::model::Model;
pub use crate::model::ModelBuilder;
pub use crate::model::Output;
pub use crate::model::RigidBody;
pub use crate::model::State;
pub use crate::model::connector::Connector;
pub use crate::model::connector::ConnectorOut;
pub use crate::model::connector::Kinematics;
