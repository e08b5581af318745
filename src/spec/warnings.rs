//! Values that are legal but probably in the wrong unit: warnings, not errors.

use super::*;

impl ModelSpec {
    /// Values that are legal but probably in the wrong unit (e.g. a stiffness below 1 N/m).
    pub fn warnings(&self) -> Vec<SpecWarning> {
        let mut w = Vec::new();
        for b in &self.bushings {
            for (i, v) in b.stiffness.diagonal().iter().enumerate() {
                let unit = if i < 3 { "N/m" } else { "N m/rad" };
                low_stiffness(&mut w, "bushing", &b.name, "stiffness", unit, *v);
            }
        }
        for b in &self.bearings {
            low_stiffness(
                &mut w,
                "bearing",
                &b.name,
                "radial_stiffness",
                "N/m",
                b.radial_stiffness,
            );
            low_stiffness(
                &mut w,
                "bearing",
                &b.name,
                "axial_stiffness",
                "N/m",
                b.axial_stiffness,
            );
        }
        for s in &self.torsional_springs {
            low_stiffness(
                &mut w,
                "torsional_spring",
                &s.name,
                "stiffness",
                "N m/rad",
                s.stiffness,
            );
        }
        for m in &self.mounts {
            low_stiffness(
                &mut w,
                "mount",
                &m.name,
                "axial_stiffness",
                "N/m",
                m.axial_stiffness,
            );
            low_stiffness(
                &mut w,
                "mount",
                &m.name,
                "radial_stiffness",
                "N/m",
                m.radial_stiffness,
            );
        }
        for c in &self.coupling_joints {
            low_stiffness(
                &mut w,
                "coupling_joint",
                &c.name,
                "axial_stiffness",
                "N/m",
                c.axial_stiffness,
            );
            let k = c.bending_stiffness;
            low_stiffness(
                &mut w,
                "coupling_joint",
                &c.name,
                "bending_stiffness",
                "N m/rad",
                k,
            );
        }
        for b in &self.bodies {
            if let MassSpec::Geometry { density } = b.mass
                && density > 0.0
                && !(100.0..=30_000.0).contains(&density)
            {
                warn(
                    &mut w,
                    "body",
                    &b.name,
                    format!(
                        "density {density} kg/m^3 is outside 100..30000 kg/m^3: is the unit right (kg/m^3)?"
                    ),
                );
            }
        }
        for g in &self.gear_meshes {
            if g.pinion_radius > 10.0 || g.gear_radius > 10.0 {
                let m = "a pitch radius above 10 m: is the unit right (m, not mm)?".to_string();
                warn(&mut w, "gear_mesh", &g.name, m);
            }
        }
        if self.analysis.step > 1e-2 {
            warn(
                &mut w,
                "analysis",
                "analysis",
                format!(
                    "step {} s is coarse for drivetrain dynamics (typically 1e-5..1e-3 s)",
                    self.analysis.step
                ),
            );
        }
        w
    }
}

fn warn(w: &mut Vec<SpecWarning>, kind: &'static str, item: &str, message: String) {
    w.push(SpecWarning {
        kind,
        item: item.into(),
        message,
    });
}

/// A stiffness between 0 and 1 (N/m or N m/rad) is almost surely in the wrong unit.
fn low_stiffness(
    w: &mut Vec<SpecWarning>,
    kind: &'static str,
    item: &str,
    what: &str,
    unit: &str,
    v: f64,
) {
    if v > 0.0 && v < 1.0 {
        warn(
            w,
            kind,
            item,
            format!("{what} {v} {unit} is below 1 {unit}: is the unit right (SI, {unit})?"),
        );
    }
}
