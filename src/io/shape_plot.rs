//! Mode-shape charts of a flexible line (`modes --out DIR`): three stacked panels (lateral
//! `uy`, `uz`; torsional `rx`; axial `ux`) against the station along the line (m), with the
//! bearings, interfaces (flanges, couplings, the propeller) and point masses drawn as
//! vertical markers at their stations. SVG and PNG, 1200 x 900 px, written atomically.

use crate::io::plot::PlotError;
use crate::solvers::modal::{LineShape, StationKind};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // the font shipped with the crate is a valid TTF; registration cannot fail on it
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Write `STEM.svg` and `STEM.png`: the real part of `line`'s shape (the shape is scaled
/// so its largest DOF is real) under the title `title`. Returns the two paths.
pub fn write_line_shape(
    line: &LineShape,
    title: &str,
    stem: &Path,
) -> Result<[String; 2], PlotError> {
    register_font();
    if line.station_m.len() < 2 {
        return Err(PlotError::Empty(title.to_string()));
    }
    let svg_path = stem.with_extension("svg");
    let png_path = stem.with_extension("png");
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 900)).into_drawing_area();
        draw(&root, line, title, &svg_path)?;
    }
    crate::io::atomic::write_atomic(&svg_path, svg.as_bytes()).map_err(|source| PlotError::Io {
        path: svg_path.clone(),
        source,
    })?;
    crate::io::plot::write_png(&png_path, (1200, 900), |root| {
        draw(root, line, title, &png_path)
    })?;
    Ok([
        svg_path.display().to_string(),
        png_path.display().to_string(),
    ])
}

fn marker_style(kind: StationKind) -> (RGBColor, &'static str) {
    match kind {
        StationKind::Bearing => (RGBColor(90, 90, 90), "bearing"),
        StationKind::Flange => (RGBColor(0, 110, 0), "flange"),
        StationKind::Coupling => (RGBColor(160, 80, 0), "coupling"),
        StationKind::Propeller => (RGBColor(180, 0, 0), "propeller"),
        StationKind::Mass => (RGBColor(110, 0, 160), "mass"),
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    line: &LineShape,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 24)).map_err(err)?;
    let x = &line.station_m;
    let (x0, x1) = (x[0], x[x.len() - 1]);
    let (x0, x1) = if x1 > x0 {
        (x0, x1)
    } else {
        (x0 - 1.0, x0 + 1.0)
    };
    let re = |d: usize| -> Vec<f64> { line.dofs.iter().map(|v| v[d].re).collect() };
    // one curve colour per panel position; the y label names them (no legend box to
    // cover the data)
    let colors = [RGBColor(200, 20, 60), RGBColor(20, 140, 60)];
    let panels: [(&str, Vec<Vec<f64>>); 3] = [
        ("lateral (m): uy red, uz green", vec![re(1), re(2)]),
        ("torsional rx (rad)", vec![re(3)]),
        ("axial ux (m)", vec![re(0)]),
    ];
    // round-off level of the whole shape: a panel below it is drawn flat, not blown up
    let all = line
        .dofs
        .iter()
        .flat_map(|v| v.iter())
        .fold(0.0f64, |a, v| a.max(v.norm()));
    let areas = root.split_evenly((3, 1));
    for (k, (area, (label, curves))) in areas.iter().zip(panels.iter()).enumerate() {
        let big = curves
            .iter()
            .flat_map(|v| v.iter())
            .fold(0.0f64, |a, v| a.max(v.abs()));
        let moved = big > 1e-9 * all;
        let h = if moved { 1.08 * big } else { 1.0 };
        let mut chart = ChartBuilder::on(area)
            .margin(8)
            .x_label_area_size(if k == 2 { 40 } else { 18 })
            .y_label_area_size(96)
            .build_cartesian_2d(x0..x1, -h..h)
            .map_err(err)?;
        // a tick at round-off from zero prints as 0, not as -2.78e-17
        let tick = |v: &f64| {
            if v.abs() < 1e-9 * h {
                "0".to_string()
            } else {
                format!("{v:.2e}")
            }
        };
        let mut mesh = chart.configure_mesh();
        let desc = if moved {
            label.to_string()
        } else {
            format!("{label}: not moved")
        };
        mesh.y_desc(desc)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .y_labels(5)
            .y_label_formatter(&tick);
        if k == 2 {
            mesh.x_desc("station along the line (m)");
        }
        mesh.draw().map_err(err)?;
        for st in &line.stations {
            let (c, _) = marker_style(st.kind);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(st.station_m, -h), (st.station_m, h)],
                    c.mix(0.6).stroke_width(1),
                )))
                .map_err(err)?;
            if k == 0 {
                // names read downwards from the top of the first panel, beside the marker
                let style = TextStyle::from(("sans-serif", 12).into_font())
                    .color(&c)
                    .transform(FontTransform::Rotate90)
                    .pos(Pos::new(HPos::Left, VPos::Bottom));
                // at the right edge the name goes left of its marker, inside the plot
                let span = x1 - x0;
                let xl = if st.station_m > x0 + 0.97 * span {
                    st.station_m - 0.015 * span
                } else {
                    st.station_m
                };
                chart
                    .draw_series(std::iter::once(Text::new(
                        st.name.clone(),
                        (xl, 0.97 * h),
                        style,
                    )))
                    .map_err(err)?;
            }
        }
        if moved {
            for (y, color) in curves.iter().zip(colors) {
                let data: Vec<(f64, f64)> = x.iter().copied().zip(y.iter().copied()).collect();
                chart
                    .draw_series(LineSeries::new(data, color.stroke_width(2)))
                    .map_err(err)?;
            }
        }
    }
    root.present().map_err(err)
}
