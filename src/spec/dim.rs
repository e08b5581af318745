//! The physical dimension of a scenario attribute and the units a value of it may be given
//! in (with their factors to SI): the attribute tables ([`super::attributes`]) name each
//! attribute's dimension, the scenario reader converts with it.

use std::f64::consts::PI;

/// The physical dimension an attribute expects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// A plain number (standard URDF attributes): no unit allowed.
    Plain,
    /// Dimensionless (ratios, counts): no unit allowed.
    Ratio,
    /// m
    Length,
    /// rad
    Angle,
    /// rad/s
    AngularVelocity,
    /// m/s
    Velocity,
    /// m/s^2
    Acceleration,
    /// kg
    Mass,
    /// kg m^2
    Inertia,
    /// N
    Force,
    /// N m
    Torque,
    /// W
    Power,
    /// N/m
    Stiffness,
    /// N m/rad
    RotationalStiffness,
    /// N s/m
    Damping,
    /// N m s/rad
    RotationalDamping,
    /// s
    Time,
    /// Hz
    Frequency,
    /// kg/m^3
    Density,
    /// Pa
    Modulus,
}

impl Dim {
    /// Name of the dimension, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Dim::Plain => "plain number",
            Dim::Ratio => "dimensionless number",
            Dim::Length => "length",
            Dim::Angle => "angle",
            Dim::AngularVelocity => "angular velocity",
            Dim::Velocity => "velocity",
            Dim::Acceleration => "acceleration",
            Dim::Mass => "mass",
            Dim::Inertia => "inertia",
            Dim::Force => "force",
            Dim::Torque => "torque",
            Dim::Power => "power",
            Dim::Stiffness => "stiffness",
            Dim::RotationalStiffness => "rotational stiffness",
            Dim::Damping => "damping",
            Dim::RotationalDamping => "rotational damping",
            Dim::Time => "time",
            Dim::Frequency => "frequency",
            Dim::Density => "density",
            Dim::Modulus => "modulus",
        }
    }

    /// Accepted units and their factors to SI; the first is the SI unit.
    pub fn units(self) -> &'static [(&'static str, f64)] {
        const DEG: f64 = PI / 180.0;
        match self {
            Dim::Plain | Dim::Ratio => &[],
            Dim::Length => &[("m", 1.0), ("mm", 1e-3), ("cm", 1e-2), ("km", 1e3)],
            Dim::Angle => &[("rad", 1.0), ("deg", DEG)],
            Dim::AngularVelocity => &[("rad/s", 1.0), ("rpm", 2.0 * PI / 60.0), ("deg/s", DEG)],
            Dim::Velocity => &[("m/s", 1.0)],
            Dim::Acceleration => &[("m/s^2", 1.0)],
            Dim::Mass => &[("kg", 1.0), ("t", 1e3), ("g", 1e-3)],
            Dim::Inertia => &[("kg m^2", 1.0)],
            Dim::Force => &[("N", 1.0), ("kN", 1e3), ("MN", 1e6)],
            Dim::Torque => &[("N m", 1.0), ("kN m", 1e3), ("MN m", 1e6)],
            Dim::Power => &[("W", 1.0), ("kW", 1e3), ("MW", 1e6)],
            Dim::Stiffness => &[
                ("N/m", 1.0),
                ("N/mm", 1e3),
                ("kN/mm", 1e6),
                ("kN/m", 1e3),
                ("MN/m", 1e6),
            ],
            Dim::RotationalStiffness => &[
                ("N m/rad", 1.0),
                ("N m/deg", 180.0 / PI),
                ("kN m/rad", 1e3),
                ("MN m/rad", 1e6),
            ],
            Dim::Damping => &[("N s/m", 1.0), ("kN s/m", 1e3)],
            Dim::RotationalDamping => &[("N m s/rad", 1.0)],
            Dim::Time => &[("s", 1.0), ("ms", 1e-3)],
            Dim::Frequency => &[("Hz", 1.0), ("kHz", 1e3)],
            Dim::Density => &[("kg/m^3", 1.0)],
            Dim::Modulus => &[("Pa", 1.0), ("kPa", 1e3), ("MPa", 1e6), ("GPa", 1e9)],
        }
    }

    /// Every dimension that has units.
    pub fn all() -> &'static [Dim] {
        &[
            Dim::Length,
            Dim::Angle,
            Dim::AngularVelocity,
            Dim::Velocity,
            Dim::Acceleration,
            Dim::Mass,
            Dim::Inertia,
            Dim::Force,
            Dim::Torque,
            Dim::Power,
            Dim::Stiffness,
            Dim::RotationalStiffness,
            Dim::Damping,
            Dim::RotationalDamping,
            Dim::Time,
            Dim::Frequency,
            Dim::Density,
            Dim::Modulus,
        ]
    }
}
