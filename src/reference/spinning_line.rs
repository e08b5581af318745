//! The reduced reference shaft line alone, spinning on its bearing constraints under
//! gravity: the flexible body of the reference gearbox without the gearbox, for tests and
//! benchmarks of the superelement in the multibody system.

use crate::elements::constraint::speed::{SpeedConstraint, SpeedProfile};
use crate::elements::flexible_joint::{CoordinateSupport, FlexibleJoint};
use crate::elements::superelement::Superelement;
use crate::error::Error;
use crate::fe;
use crate::model::{Marker, Model, ModelBuilder, RigidBody};
use crate::reference::shaft_line;

/// The 109 m reference line of `docs/reference-gearbox.md`, free-free, reduced with `options` on
/// its 13 interface nodes, as a linear node `line` with the superelement `shaft_line`;
/// supports at the thrust bearing `TB` (lateral and axial) and the line bearings `B1`..`B10`
/// (lateral); a massless hub `hub` at the flange whose spin is prescribed at `speed`
/// (rad/s) by the speed constraint `motor`; gravity along -z. Every interface node starts
/// with the rigid spin `speed`, undeformed.
///
/// ```no_run
/// use driveline::reference::shaft_line;
/// use driveline::reference::spinning_line::spinning_shaft_line;
/// let (model, reduced) = spinning_shaft_line(&shaft_line::paper_options(), 14.6608)?;
/// assert_eq!(reduced.n(), 90);
/// # Ok::<(), driveline::Error>(())
/// ```
pub fn spinning_shaft_line(
    options: &fe::ReductionOptions,
    speed: f64,
) -> Result<(Model, fe::ReducedModel), Error> {
    let fe_err = |e: fe::FeError| {
        Error::Spec(crate::spec::SpecError::Invalid {
            kind: "flexible_body",
            item: "shaft_line".into(),
            reason: e.to_string(),
        })
    };
    let free = shaft_line::shaft_line().assemble().map_err(fe_err)?;
    let red = fe::reduce(&free, &shaft_line::interface_nodes(), options).map_err(fe_err)?;
    let coords = |name: &str| {
        red.interface_coordinates(name)
            .map(<[usize]>::to_vec)
            .map_err(fe_err)
    };
    let n = red.n();
    let flange = coords("flange")?;
    let mut v0 = vec![0.0; n];
    for name in shaft_line::INTERFACE_NODES {
        v0[coords(name)?[3]] = speed; // rigid spin of the line
    }
    let mut b = ModelBuilder::new();
    b.gravity([0.0, 0.0, -9.81]);
    b.add_linear_node("line", vec![0.0; n], v0);
    b.add_element(Box::new(Superelement::new(
        "shaft_line",
        "line",
        &red,
        Some(flange[3]),
    )));
    b.add_connector(CoordinateSupport::new("TB", "line", coords("TB")?[0], 3));
    for i in 1..=10 {
        let c = coords(&format!("B{i}"))?[1];
        b.add_connector(CoordinateSupport::new(&format!("B{i}"), "line", c, 2));
    }
    b.add_body(
        RigidBody::new("hub")
            .mass(1e-6)
            .inertia_diag([1e-6, 1e-6, 1e-6])
            .position([shaft_line::FLANGE_X, 0.0, 0.0])
            .angular_velocity([speed, 0.0, 0.0]),
    );
    b.add_connector(FlexibleJoint::new("flange", "hub", "line", flange[0]));
    b.add_marker(Marker::new("hub_ref", "ground").at([shaft_line::FLANGE_X, 0.0, 0.0]));
    b.add_connector(SpeedConstraint::new(
        "motor",
        "hub_ref",
        "hub",
        SpeedProfile::Constant(speed),
    ));
    Ok((b.compile()?, red))
}
