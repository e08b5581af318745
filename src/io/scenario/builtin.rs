//! Scenarios embedded in the binary, usable by name wherever a path is.

/// `(name, XML)` of every built-in scenario.
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "hard_mounted",
        include_str!("../../../scenarios/hard_mounted.urdf"),
    ),
    (
        "resilient",
        include_str!("../../../scenarios/resilient.urdf"),
    ),
    (
        "gear_pair",
        include_str!("../../../scenarios/gear_pair.urdf"),
    ),
    (
        "torsional_chain",
        include_str!("../../../scenarios/torsional_chain.urdf"),
    ),
    (
        "uuv_shaft",
        include_str!("../../../scenarios/uuv_shaft.urdf"),
    ),
    (
        "chocked_block",
        include_str!("../../../scenarios/chocked_block.urdf"),
    ),
];
