//! Building couplings and ball bearings from their specs into the element types of
//! [`crate::elements::coupling`] and [`crate::elements::bearing::ball_element`].

use super::validate::{R, invalid, table};
use super::*;
use crate::elements::bearing::ball_element::BallBearingElement;
use crate::elements::constraint::fixed::FixedJoint;
use crate::elements::coupling::MancusoParams;
use crate::elements::coupling::diaphragm::DiaphragmCoupling;
use crate::elements::coupling::disc::DiscCoupling;
use crate::elements::coupling::flexible::FlexibleCoupling;
use crate::elements::coupling::fluid::FluidCoupling;
use crate::elements::coupling::gear::GearCoupling;
use crate::model::{ModelBuilder, Role};

/// Add the element of coupling `c` between markers `a` (parent) and `b` (child).
pub(super) fn add_coupling(mb: &mut ModelBuilder, c: &CouplingSpec, a: &str, b: &str) -> R {
    let k = "coupling";
    let n = c.name.as_str();
    match &c.kind {
        CouplingKindSpec::Flange => {
            mb.add_connector(FixedJoint::new(n, a, b).with_role(Role::Coupling));
        }
        CouplingKindSpec::Gear { .. } => {
            mb.add_connector(gear_coupling(&c.kind, n, a, b));
        }
        CouplingKindSpec::Disc {
            deflection,
            force,
            axial_damping,
            radial,
            bending,
            torsion,
        } => {
            let t = table(k, n, "axial force-deflection table", deflection, force)?;
            mb.add_connector(
                DiscCoupling::new(n, a, b, t)
                    .axial_damping(*axial_damping)
                    .radial(radial.stiffness, radial.damping)
                    .bending(bending.stiffness, bending.damping)
                    .torsion(torsion.stiffness, torsion.damping),
            );
        }
        CouplingKindSpec::Diaphragm {
            plate,
            speed,
            axial_stiffness,
            axial_damping,
            radial,
            bending_damping,
            torsion,
        } => {
            let mut d = DiaphragmCoupling::from_plate(n, a, b, plate)
                .map_err(|e| invalid(k, n, format!("diaphragm plate: {e}")))?
                .radial(radial.stiffness, radial.damping)
                .bending_damping(*bending_damping)
                .torsion(torsion.stiffness, torsion.damping);
            if !speed.is_empty() {
                let t = table(k, n, "axial stiffness-speed table", speed, axial_stiffness)?;
                d = d.axial_speed_table(t, *axial_damping);
            }
            mb.add_connector(d);
        }
        CouplingKindSpec::Fluid {
            speed,
            stiffness,
            damping,
            source,
            slip,
        } => {
            let kt = table(k, n, "stiffness-speed table", speed, stiffness)?;
            let ct = table(k, n, "damping-speed table", speed, damping)?;
            mb.add_connector(FluidCoupling::new(n, a, b, kt, ct, *source, *slip));
        }
        CouplingKindSpec::Elastomeric {
            axial,
            radial,
            bending,
            torsion,
        } => {
            mb.add_connector(
                FlexibleCoupling::new(n, a, b)
                    .axial(axial.stiffness, axial.damping)
                    .radial(radial.stiffness, radial.damping)
                    .bending(bending.stiffness, bending.damping)
                    .torsion(torsion.stiffness, torsion.damping),
            );
        }
    }
    Ok(())
}

/// Add the element of ball bearing `s` between the housing marker `a` and shaft marker `b`.
pub(super) fn add_ball_bearing(mb: &mut ModelBuilder, s: &BallBearingSpec, a: &str, b: &str) -> R {
    let bearing = s
        .source
        .bearing()
        .map_err(|e| invalid("ball_bearing", &s.name, e.to_string()))?;
    mb.add_connector(
        BallBearingElement::new(&s.name, a, b, bearing)
            .damping(s.damping)
            .cage_angle(s.cage_angle),
    );
    Ok(())
}

/// The gear coupling of kind `kind` (a `CouplingKindSpec::Gear`) between markers `a`, `b`.
fn gear_coupling(kind: &CouplingKindSpec, n: &str, a: &str, b: &str) -> GearCoupling {
    let CouplingKindSpec::Gear {
        radial,
        bending,
        torsion,
        backlash,
        smoothing,
        axial,
        mancuso,
    } = kind
    else {
        unreachable!("a gear coupling's kind")
    };
    let mut g = GearCoupling::new(n, a, b)
        .radial(radial.stiffness, radial.damping)
        .bending(bending.stiffness, bending.damping)
        .torsion(torsion.stiffness, torsion.damping, *backlash, *smoothing);
    if let Some(x) = axial {
        g = g
            .axial_friction(
                x.stiffness,
                x.friction,
                x.pitch_radius,
                x.pressure_angle,
                x.friction_force,
            )
            .axial_damping(x.damping);
    }
    if let Some(m) = mancuso {
        g = g.mancuso(
            MancusoParams {
                mu: m.friction,
                pitch_radius: m.pitch_radius,
                contact_angle: m.contact_angle,
                crown_radius: m.crown_radius,
            },
            m.sharpness,
        );
    }
    g
}
