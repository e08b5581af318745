//! Checks of flexible bodies: the beam line's segments (contiguous, one material, a bounded
//! element count) or the imported matrices, every station on the line, the numbers of the
//! segments, point masses and interfaces against their rules ([`super::attributes`]) and
//! the bounds on what the reduction keeps.

use super::attributes::{
    CUTOFF_ATTRIBUTES, MODAL_DAMPING_ATTRIBUTES, SEGMENT_ATTRIBUTES, check_all, check_item,
};
use super::validate::{Names, R, bore, invalid};
use super::*;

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
                    let table: Vec<_> = SEGMENT_ATTRIBUTES.iter().collect();
                    check_all(k, &f.name, &table, s).map_err(|e| match e {
                        SpecError::Element { error, .. } => {
                            invalid(k, &f.name, w(&error.to_string()))
                        }
                        e => e,
                    })?;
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
                    check_item(p)?;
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
            check_item(i)?;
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
                check_all(k, &f.name, &CUTOFF_ATTRIBUTES.iter().collect::<Vec<_>>(), f)?;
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
        check_all(
            k,
            &f.name,
            &MODAL_DAMPING_ATTRIBUTES.iter().collect::<Vec<_>>(),
            f,
        )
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
