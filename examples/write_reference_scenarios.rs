//! Regenerate `scenarios/hard_mounted.urdf` and `scenarios/resilient.urdf` from
//! `driveline::reference::ReferenceGearbox` (the test `reference_scenarios` checks
//! that the files and the code agree): `cargo run --release --example write_reference_scenarios`.

use driveline::reference::ReferenceGearbox;

fn main() -> std::io::Result<()> {
    for g in [ReferenceGearbox::hard(), ReferenceGearbox::resilient()] {
        let path = format!("{}/scenarios/{}.urdf", env!("CARGO_MANIFEST_DIR"), g.name());
        g.spec().save(&path)?;
        println!("wrote {path}");
    }
    Ok(())
}
