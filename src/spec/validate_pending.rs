//! Checks of the element types the engine does not have yet (gear meshes, flexible
//! bodies): the engine cannot check them, so the spec does, including the geometry it can
//! see (parallel gear axes from the bodies' orientations, stations on the beam line).

use super::validate::{Names, R, bore, invalid, nonneg, pos};
use super::*;
use nalgebra::Vector3;

/// The global direction of a body's link-frame x axis (its spin axis for gear meshes).
fn spin_axis(b: &BodySpec) -> Vector3<f64> {
    b.pose.rotation() * Vector3::x()
}

/// Most beam elements a flexible line may be meshed into (the reference shaft line has
/// 436; 10 000 compile in about 2 s and 0.4 GB).
pub const MAX_LINE_ELEMENTS: usize = 10_000;
/// Most modes a flexible line may keep.
pub const MAX_LINE_MODES: usize = 500;
/// Highest accepted modal cutoff frequency (Hz).
pub const MAX_CUTOFF_HZ: f64 = 1e6;
/// Highest accepted density of a line segment (kg/m^3; osmium is 22 590).
pub const MAX_DENSITY: f64 = 1e5;

impl ModelSpec {
    pub(super) fn check_gear_mesh(&self, n: &Names<'_>, g: &GearMeshSpec) -> R {
        let k = "gear_mesh";
        n.body(k, &g.name, &g.pinion, false)?;
        n.body(k, &g.name, &g.gear, false)?;
        n.body(k, &g.name, &g.carrier, true)?;
        if g.pinion == g.gear {
            return Err(invalid(
                k,
                &g.name,
                "pinion and gear are the same body".into(),
            ));
        }
        pos(k, &g.name, "pinion_radius", g.pinion_radius)?;
        pos(k, &g.name, "gear_radius", g.gear_radius)?;
        if g.kind == MeshKind::Internal && g.gear_radius <= g.pinion_radius {
            return Err(invalid(
                k,
                &g.name,
                "an internal gear must be larger than its pinion".into(),
            ));
        }
        let angle = |w: &str, a: f64| {
            if a.is_finite() && a > 0.0 && a < std::f64::consts::FRAC_PI_2 {
                Ok(())
            } else {
                Err(invalid(
                    k,
                    &g.name,
                    format!("{w} must be in (0, 90) deg, got {a} rad"),
                ))
            }
        };
        match g.pressure_angle {
            PressureAngleSpec::Transverse(a) | PressureAngleSpec::Normal(a) => {
                angle("pressure angle", a)?
            }
        }
        match g.helix {
            HelixSpec::Spur => {}
            HelixSpec::Single { helix_angle, .. } | HelixSpec::Double { helix_angle } => {
                angle("helix_angle", helix_angle)?
            }
        }
        match &g.stiffness {
            MeshStiffnessSpec::Torsional(v) | MeshStiffnessSpec::LineOfAction(v) => {
                pos(k, &g.name, "stiffness", *v)?
            }
            MeshStiffnessSpec::Iso6336(i) => {
                pos(k, &g.name, "normal_module", i.normal_module)?;
                pos(k, &g.name, "face_width", i.face_width)?;
                for e in i.elastic_modulus {
                    pos(k, &g.name, "elastic_modulus", e)?;
                }
                if i.teeth.iter().any(|&z| z < 5) {
                    return Err(invalid(
                        k,
                        &g.name,
                        format!("teeth {:?}: need at least 5", i.teeth),
                    ));
                }
            }
        }
        match g.damping {
            MeshDampingSpec::Torsional(d) | MeshDampingSpec::LineOfAction(d) => {
                nonneg(k, &g.name, "damping", d)?
            }
            MeshDampingSpec::Ratio(z) => nonneg(k, &g.name, "damping_ratio", z)?,
        }
        nonneg(k, &g.name, "backlash", g.backlash)?;
        for h in g.stiffness_harmonics.iter().chain(&g.te_harmonics) {
            if h.order == 0 || !h.amplitude.is_finite() || !h.phase.is_finite() {
                return Err(invalid(
                    k,
                    &g.name,
                    "harmonics need order >= 1 and finite amplitude and phase".into(),
                ));
            }
        }
        let has_harmonics = !(g.stiffness_harmonics.is_empty() && g.te_harmonics.is_empty());
        let iso_teeth = matches!(g.stiffness, MeshStiffnessSpec::Iso6336(_));
        if has_harmonics && g.pinion_teeth.unwrap_or(0) == 0 && !iso_teeth {
            return Err(invalid(
                k,
                &g.name,
                "mesh-cycle harmonics need pinion_teeth (the mesh frequency is teeth x pinion speed)".into(),
            ));
        }
        let (p, q) = (
            n.bodies.get(g.pinion.as_str()),
            n.bodies.get(g.gear.as_str()),
        );
        if let (Some(p), Some(q)) = (p, q) {
            let (a, b) = (spin_axis(p), spin_axis(q));
            // Parallel or antiparallel within 1e-6 rad: the mesh law assumes parallel axes.
            if a.cross(&b).norm() > 1e-6 {
                return Err(invalid(
                    k,
                    &g.name,
                    format!(
                        "the spin axes (link x axes) of pinion '{}' {:?} and gear '{}' {:?} are not parallel (angle {:.4} deg)",
                        g.pinion,
                        [a.x, a.y, a.z],
                        g.gear,
                        [b.x, b.y, b.z],
                        a.cross(&b).norm().clamp(-1.0, 1.0).asin().to_degrees()
                    ),
                ));
            }
        }
        Ok(())
    }

    pub(super) fn check_flexible(&self, n: &Names<'_>, f: &FlexibleBodySpec) -> R {
        let k = "flexible_body";
        // stations every interface, support and mass must lie on
        let (lo, hi, nodes): (f64, f64, Option<Vec<f64>>) = match &f.model {
            FlexModelSpec::BeamLine {
                segments,
                point_masses,
            } => {
                let (Some(first), Some(last)) = (segments.first(), segments.last()) else {
                    return Err(invalid(
                        k,
                        &f.name,
                        "a beam line needs at least one segment".into(),
                    ));
                };
                for (i, s) in segments.iter().enumerate() {
                    let w = |x: &str| format!("segment {}: {x}", i + 1);
                    if !(s.x_start.is_finite() && s.x_end.is_finite() && s.x_end > s.x_start) {
                        return Err(invalid(k, &f.name, w("x_end must be > x_start")));
                    }
                    if i > 0 && s.x_start != segments[i - 1].x_end {
                        return Err(invalid(
                            k,
                            &f.name,
                            w(&format!(
                                "starts at {} but the previous segment ends at {}",
                                s.x_start,
                                segments[i - 1].x_end
                            )),
                        ));
                    }
                    for (what, v) in [
                        ("outer_diameter", s.outer_diameter),
                        ("youngs_modulus", s.youngs_modulus),
                        ("shear_modulus", s.shear_modulus),
                        ("density", s.density),
                        ("max_element_length", s.max_element_length),
                    ] {
                        pos(k, &f.name, &w(what), v)?;
                    }
                    bore(k, &f.name, s.inner_diameter, s.outer_diameter)?;
                    if s.density > MAX_DENSITY {
                        return Err(invalid(
                            k,
                            &f.name,
                            w(&format!(
                                "density {:.3e} kg/m^3 is above {MAX_DENSITY:.0e} kg/m^3 (denser than any material)",
                                s.density
                            )),
                        ));
                    }
                }
                // the line is meshed with the smallest element length everywhere: bound
                // the element count (a typo such as 1e-6 m would otherwise allocate a
                // mesh of millions of elements and exhaust memory)
                let min_len = segments
                    .iter()
                    .map(|s| s.max_element_length)
                    .fold(f64::INFINITY, f64::min);
                let elements: f64 = segments
                    .iter()
                    .map(|s| ((s.x_end - s.x_start).abs() / min_len).ceil())
                    .sum();
                if !(elements <= MAX_LINE_ELEMENTS as f64) {
                    return Err(invalid(
                        k,
                        &f.name,
                        format!(
                            "max_element_length {min_len:.3e} m over {:.3e} m gives {elements:.3e} beam elements; at most {MAX_LINE_ELEMENTS} per line",
                            last.x_end - first.x_start
                        ),
                    ));
                }
                let (lo, hi) = (first.x_start, last.x_end);
                for p in point_masses {
                    station("point_mass", &p.name, p.station, lo, hi, None)?;
                    pos("point_mass", &p.name, "mass", p.mass)?;
                    nonneg("point_mass", &p.name, "polar_inertia", p.polar_inertia)?;
                    nonneg(
                        "point_mass",
                        &p.name,
                        "diametral_inertia",
                        p.diametral_inertia,
                    )?;
                }
                (lo, hi, None)
            }
            FlexModelSpec::Imported {
                mass_file,
                stiffness_file,
                nodes,
            } => {
                for file in [mass_file, stiffness_file] {
                    if let Err(e) = self.assets.locate(file) {
                        let why = match e {
                            AssetError::NotFound { file, looked_for } => {
                                format!("matrix file '{file}' not found (looked for {looked_for})")
                            }
                            other => format!("matrix file: {other}"),
                        };
                        return Err(invalid(k, &f.name, why));
                    }
                }
                if nodes.is_empty() {
                    return Err(invalid(
                        k,
                        &f.name,
                        "an imported model needs a node map".into(),
                    ));
                }
                let st: Vec<f64> = nodes.iter().map(|n| n.station).collect();
                let lo = st.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = st.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                (lo, hi, Some(st))
            }
        };
        for i in &f.interfaces {
            station("interface", &i.name, i.station, lo, hi, nodes.as_deref())?;
            n.body("interface", &i.name, &i.body, true)?;
            if let InterfaceConnection::Bushing { stiffness, damping } = &i.connection {
                for v in stiffness.iter().chain(damping) {
                    nonneg("interface", &i.name, "bushing stiffness and damping", *v)?;
                }
            }
        }
        for s in &f.supports {
            station("support", &s.name, s.station, lo, hi, nodes.as_deref())?;
        }
        // bounds on what the reduction keeps: every retained mode is a dense column of the
        // line's DOFs (a cutoff of 2.5e302 Hz kept all 2600 modes of the reference line,
        // 0.6 GB)
        match f.modes {
            ModeSelection::Count(n) if n > MAX_LINE_MODES => {
                return Err(invalid(
                    k,
                    &f.name,
                    format!("modes {n}: at most {MAX_LINE_MODES} modes per line"),
                ));
            }
            ModeSelection::Count(_) => {}
            ModeSelection::Cutoff(c) => {
                pos(k, &f.name, "cutoff_frequency", c)?;
                if c > MAX_CUTOFF_HZ {
                    return Err(invalid(
                        k,
                        &f.name,
                        format!(
                            "cutoff_frequency {c:.3e} Hz is above {MAX_CUTOFF_HZ:.0e} Hz (it would keep every mode); give a frequency or a mode count"
                        ),
                    ));
                }
            }
        }
        if !(f.modal_damping.is_finite() && (0.0..1.0).contains(&f.modal_damping)) {
            return Err(invalid(
                k,
                &f.name,
                format!("modal_damping must be in [0, 1), got {}", f.modal_damping),
            ));
        }
        Ok(())
    }
}

/// A station must lie on the line `[lo, hi]` (and on an FE node of an imported model).
fn station(kind: &'static str, item: &str, x: f64, lo: f64, hi: f64, nodes: Option<&[f64]>) -> R {
    // 1e-9 m: stations are written to the millimetre or finer, far above rounding.
    let tol = 1e-9 * (1.0 + lo.abs().max(hi.abs()));
    if !(x.is_finite() && x >= lo - tol && x <= hi + tol) {
        return Err(invalid(
            kind,
            item,
            format!("station {x} m is outside its beam line [{lo}, {hi}] m"),
        ));
    }
    if let Some(st) = nodes
        && !st.iter().any(|s| (s - x).abs() <= tol)
    {
        return Err(invalid(kind, item, format!("no FE node at station {x} m")));
    }
    Ok(())
}
