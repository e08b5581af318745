//! What the elements of a compiled model are in the train, by [`Role`]: the selections the
//! reports and analyses make (the bearings, the mounts and the body they carry, the case),
//! so that none of them goes by an element's name or kind label.
//!
//! The rules:
//! - the **mounted bodies** are the bodies Mount-role elements attach to (the other end of
//!   a mount is ground);
//! - the **suspended body** is the one mounted body, when the mounts carry exactly one;
//! - the **case** is the body the gear and bearing forces react on: the suspended body, or,
//!   in a train without mounts (hard-mounted), the one body that houses bearings without
//!   turning in one itself. A bearing's housing is its first marker's body (the bushing
//!   convention: marker A on the non-rotating side; a `<bearing>`'s parent).

use crate::model::{BodyInfo, Element, ElementId, Model, Role};

/// The elements of `model` that play `role`, in model order.
pub fn elements_with(
    model: &Model,
    role: Role,
) -> impl Iterator<Item = (ElementId, &dyn Element)> + '_ {
    model
        .elements()
        .iter()
        .enumerate()
        .filter(move |(_, e)| e.role() == role)
        .map(|(i, e)| (ElementId(i), e.as_ref()))
}

/// The body each marker of element `id` is on, in the element's marker order (`None` for a
/// marker on ground or on a node that is not a rigid body).
pub fn marker_bodies(model: &Model, id: ElementId) -> Vec<Option<&BodyInfo>> {
    model
        .layout(id)
        .markers
        .iter()
        .map(|m| {
            let node = model.markers()[m.index()].node?;
            model.bodies().iter().find(|b| b.node == node)
        })
        .collect()
}

/// `bodies` without repeats, in the order first met.
fn distinct<'m>(bodies: impl Iterator<Item = &'m BodyInfo>) -> Vec<&'m BodyInfo> {
    let mut out: Vec<&BodyInfo> = Vec::new();
    for b in bodies {
        if !out.iter().any(|o| o.node == b.node) {
            out.push(b);
        }
    }
    out
}

/// The one body of `bodies`, if there is exactly one.
fn the_one<'m>(bodies: &[&'m BodyInfo]) -> Option<&'m BodyInfo> {
    match bodies {
        [b] => Some(b),
        _ => None,
    }
}

/// Every body Mount-role elements attach to, in the order first met.
pub fn mounted_bodies(model: &Model) -> Vec<&BodyInfo> {
    distinct(
        elements_with(model, Role::Mount)
            .flat_map(|(id, _)| marker_bodies(model, id))
            .flatten(),
    )
}

/// The suspended body: the one body the mounts carry (`None` without mounts, or when they
/// carry several bodies).
pub fn suspended_body(model: &Model) -> Option<&BodyInfo> {
    the_one(&mounted_bodies(model))
}

/// The case (see the module documentation): the suspended body, or in a train without
/// mounts the one body housing bearings that does not turn in a bearing itself.
pub fn case_body(model: &Model) -> Option<&BodyInfo> {
    let mounted = mounted_bodies(model);
    if !mounted.is_empty() {
        return the_one(&mounted);
    }
    let (mut housings, mut journals) = (Vec::new(), Vec::new());
    for (id, _) in elements_with(model, Role::Bearing) {
        let mut bodies = marker_bodies(model, id).into_iter();
        housings.extend(bodies.next().flatten());
        journals.extend(bodies.flatten());
    }
    let housings = distinct(
        housings
            .into_iter()
            .filter(|h| !journals.iter().any(|j: &&BodyInfo| j.node == h.node)),
    );
    the_one(&housings)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elements::bushing::{BearingParams, Bushing, IsolatorDamping, IsolatorParams};
    use crate::elements::constraint::fixed::FixedJoint;
    use crate::model::{Marker, ModelBuilder, RigidBody};

    const ISOLATOR: IsolatorParams = IsolatorParams {
        axial_stiffness: 1e8,
        radial_stiffness: 1e7,
        damping: IsolatorDamping::Time(1e-3),
    };

    /// A housing and a rotor turning in a bearing in it; the housing either on two
    /// isolators or fixed to ground.
    fn train(mounted: bool) -> ModelBuilder {
        let mut b = ModelBuilder::new();
        for n in ["housing", "rotor"] {
            b.add_body(RigidBody::new(n).mass(10.0).inertia_diag([1.0; 3]));
        }
        b.add_marker(Marker::new("seat", "housing"));
        b.add_marker(Marker::new("journal", "rotor"));
        b.add_connector(Bushing::bearing(
            "brg",
            "seat",
            "journal",
            BearingParams {
                radial_stiffness: 1e9,
                ..Default::default()
            },
        ));
        if mounted {
            for (i, y) in [(1, 1.0), (2, -1.0)] {
                let (g, h) = (format!("g{i}"), format!("h{i}"));
                b.add_marker(Marker::new(&g, "ground").at([0.0, y, 0.0]));
                b.add_marker(Marker::new(&h, "housing").at([0.0, y, 0.0]));
                b.add_connector(Bushing::isolator(&format!("iso{i}"), &g, &h, ISOLATOR));
            }
        } else {
            b.add_marker(Marker::new("foundation", "ground"));
            b.add_connector(FixedJoint::new("fix", "foundation", "housing"));
        }
        b
    }

    #[test]
    fn the_mounted_housing_is_the_suspended_body_and_the_case() {
        let m = train(true).compile().unwrap();
        let names = |v: Vec<&BodyInfo>| v.iter().map(|b| b.name.clone()).collect::<Vec<_>>();
        assert_eq!(names(mounted_bodies(&m)), ["housing"]);
        assert_eq!(suspended_body(&m).unwrap().name, "housing");
        assert_eq!(case_body(&m).unwrap().name, "housing");
        assert_eq!(elements_with(&m, Role::Mount).count(), 2);
    }

    #[test]
    fn a_hard_mounted_case_is_the_housing_of_the_bearings() {
        let m = train(false).compile().unwrap();
        assert!(mounted_bodies(&m).is_empty() && suspended_body(&m).is_none());
        // the rotor turns in the bearing, so only the housing is left
        assert_eq!(case_body(&m).unwrap().name, "housing");
    }

    #[test]
    fn two_mounted_bodies_have_no_single_case() {
        let mut b = train(true);
        b.add_body(RigidBody::new("other").mass(1.0).inertia_diag([1.0; 3]));
        b.add_marker(Marker::new("g3", "ground"));
        b.add_marker(Marker::new("o3", "other"));
        b.add_connector(Bushing::isolator("iso3", "g3", "o3", ISOLATOR));
        let m = b.compile().unwrap();
        assert_eq!(mounted_bodies(&m).len(), 2);
        assert!(suspended_body(&m).is_none() && case_body(&m).is_none());
    }
}
