//! SVG and PNG line charts of results (`--out DIR`), drawn with plotters.
//!
//! Text is rendered with the DejaVu Sans font shipped in `assets/fonts/` (embedded in the
//! binary), so plotting needs no system font library. Every file is written to a
//! temporary name and renamed when complete ([`crate::io::atomic`]).
//!
//! ```no_run
//! use driveline::io::plot::{Chart, Series};
//! let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
//! let y: Vec<f64> = t.iter().map(|t| (10.0 * t).sin()).collect();
//! Chart::new("response", "time (s)", "x (m)")
//!     .series(Series::new("x", t, y))
//!     .write(std::path::Path::new("out/response"))?;
//! # Ok::<(), driveline::io::plot::PlotError>(())
//! ```

use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Once;

/// The font all plot text uses (DejaVu Sans, Bitstream Vera licence, see
/// `assets/fonts/LICENSE-DejaVu.txt`).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Why a plot could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Drawing failed (plotters backend error).
    #[error("plot {path}: {message}")]
    Draw {
        /// The file being drawn.
        path: PathBuf,
        /// What the backend reported.
        message: String,
    },
    /// Writing the file failed.
    #[error("plot {path}: {source}")]
    Io {
        /// The file being written.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The data cannot be plotted (no points, or only non-finite values).
    #[error("plot {0}: nothing finite to draw")]
    Empty(String),
}

/// One curve of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label (the scenario's names).
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates (same length as `x`).
    pub y: Vec<f64>,
    /// Draw markers instead of a line (for scattered points such as critical speeds).
    pub points: bool,
    /// Write the label on the chart at the series' last point too (order lines).
    pub end_label: bool,
    /// A fixed colour (instead of the next of the palette).
    pub colour: Option<RGBColor>,
}

impl Series {
    /// A line through the points `(x[i], y[i])`.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            points: false,
            end_label: false,
            colour: None,
        }
    }

    /// Markers at the points instead of a line.
    pub fn as_points(mut self) -> Self {
        self.points = true;
        self
    }

    /// Draw in colour `c` (red, green, blue).
    pub fn colour(mut self, c: (u8, u8, u8)) -> Self {
        self.colour = Some(RGBColor(c.0, c.1, c.2));
        self
    }

    /// Also write the label next to the series' last finite point.
    pub fn labelled_at_end(mut self) -> Self {
        self.end_label = true;
        self
    }
}

/// `log10` of each value for a logarithmic ordinate; a value that is not positive (or not
/// finite) has no logarithm and becomes a gap (NaN, not drawn) instead of a floor value
/// that would stretch the axis.
pub fn log10_or_gap(v: &[f64]) -> Vec<f64> {
    v.iter()
        .map(|m| {
            if *m > 0.0 && m.is_finite() {
                m.log10()
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// Draw a PNG of `size` pixels with `draw` and write it to `png_path` only when complete:
/// the bitmap backend writes on `present`, so it draws to a temporary name (keeping `.png`
/// for the encoder) that is renamed at the end and removed on failure.
pub(crate) fn write_png(
    png_path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<BitMapBackend, plotters::coord::Shift>) -> Result<(), PlotError>,
) -> Result<(), PlotError> {
    let tmp = crate::io::atomic::temporary_name(png_path).with_extension("png");
    let drawn = {
        let root = BitMapBackend::new(&tmp, size).into_drawing_area();
        draw(&root)
    };
    if let Err(e) = drawn {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, png_path).map_err(|source| {
        let _ = std::fs::remove_file(&tmp);
        PlotError::Io {
            path: png_path.to_path_buf(),
            source,
        }
    })
}

/// Series colours: saturated and dark enough to read on white (Tableau 10 and darker
/// companions), cycled.
const COLOURS: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 0),
    RGBColor(128, 128, 0),
    RGBColor(0, 0, 128),
    RGBColor(0, 128, 128),
];

fn colour(k: usize) -> RGBAColor {
    COLOURS[k % COLOURS.len()].to_rgba()
}

/// Width of the legend panel right of the plot area (px): the legend never covers data.
const LEGEND_WIDTH: u32 = 300;
/// Height of one legend row (px).
const LEGEND_ROW: i32 = 20;

/// A 2D chart with a caption, axis labels and any number of series.
#[derive(Debug, Clone)]
pub struct Chart {
    title: String,
    x_label: String,
    y_label: String,
    series: Vec<Series>,
}

impl Chart {
    /// An empty chart.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Chart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
        }
    }

    /// Add a series.
    pub fn series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Write `STEM.svg` and `STEM.png` (1200 x 700 px); returns their paths as written
    /// (svg, png) for the command's file list.
    pub fn write(&self, stem: &Path) -> Result<[String; 2], PlotError> {
        register_font();
        let (x_range, y_range) = self.ranges()?;
        let svg_path = stem.with_extension("svg");
        let png_path = stem.with_extension("png");

        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (1200, 700)).into_drawing_area();
            self.draw(&root, &svg_path, x_range.clone(), y_range.clone())?;
        }
        crate::io::atomic::write_atomic(&svg_path, svg.as_bytes()).map_err(|source| {
            PlotError::Io {
                path: svg_path.clone(),
                source,
            }
        })?;

        write_png(&png_path, (1200, 700), |root| {
            self.draw(root, &png_path, x_range, y_range)
        })?;
        Ok([
            svg_path.display().to_string(),
            png_path.display().to_string(),
        ])
    }

    fn ranges(&self) -> Result<(std::ops::Range<f64>, std::ops::Range<f64>), PlotError> {
        let finite = |v: &f64| v.is_finite();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for s in &self.series {
            for (x, y) in s.x.iter().zip(&s.y) {
                if finite(x) && finite(y) {
                    x0 = x0.min(*x);
                    x1 = x1.max(*x);
                    y0 = y0.min(*y);
                    y1 = y1.max(*y);
                }
            }
        }
        if x0 > x1 {
            return Err(PlotError::Empty(self.title.clone()));
        }
        Ok((pad(x0, x1, 0.0), pad(y0, y1, 0.05)))
    }

    /// Draws the chart on `root`; a backend failure is [`PlotError::Draw`] for `path`.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
        path: &Path,
        x_range: std::ops::Range<f64>,
        y_range: std::ops::Range<f64>,
    ) -> Result<(), PlotError> {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Draw {
            path: path.to_path_buf(),
            message: e.to_string(),
        };
        let (x_span, y_span) = (x_range.end - x_range.start, y_range.end - y_range.start);
        root.fill(&WHITE).map_err(err)?;
        // one legend entry (and one colour) per distinct label, in first-use order
        let mut labels: Vec<&str> = Vec::new();
        for s in &self.series {
            if !s.label.is_empty() && !labels.contains(&s.label.as_str()) {
                labels.push(&s.label);
            }
        }
        let colour_of = |s: &Series, i: usize| {
            if let Some(c) = s.colour {
                return c.to_rgba();
            }
            let k = labels
                .iter()
                .position(|l| *l == s.label)
                .unwrap_or(labels.len() + i);
            colour(k)
        };
        let with_legend = self.series.len() > 1 || !labels.is_empty();
        let (w, _) = root.dim_in_pixel();
        let (plot_area, legend_area) = if with_legend {
            let (a, b) = root.split_horizontally(w.saturating_sub(LEGEND_WIDTH));
            (a, Some(b))
        } else {
            (root.clone(), None)
        };
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(&self.title, ("sans-serif", 26))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(96)
            .build_cartesian_2d(x_range.clone(), y_range.clone())
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .y_label_formatter(&|v| format_tick(*v, y_span))
            .x_label_formatter(&|v| format_tick(*v, x_span))
            .draw()
            .map_err(err)?;
        for (i, s) in self.series.iter().enumerate() {
            let color = colour_of(s, i);
            let finite = |x: &f64, y: &f64| x.is_finite() && y.is_finite();
            if s.points {
                let data = s.x.iter().zip(&s.y).filter(|(x, y)| finite(x, y));
                chart
                    .draw_series(data.map(|(x, y)| Circle::new((*x, *y), 4, color.filled())))
                    .map_err(err)?;
            } else {
                // a gap (non-finite value) breaks the line instead of bridging it
                let mut run: Vec<(f64, f64)> = Vec::new();
                for (x, y) in s.x.iter().zip(&s.y).chain([(&f64::NAN, &f64::NAN)]) {
                    if finite(x, y) {
                        run.push((*x, *y));
                    } else if !run.is_empty() {
                        if run.len() == 1 {
                            chart
                                .draw_series([Circle::new(run[0], 2, color.filled())])
                                .map_err(err)?;
                        } else {
                            chart
                                .draw_series(LineSeries::new(
                                    std::mem::take(&mut run),
                                    color.stroke_width(2),
                                ))
                                .map_err(err)?;
                        }
                        run.clear();
                    }
                }
            }
            if s.end_label {
                let last =
                    s.x.iter()
                        .zip(&s.y)
                        .rev()
                        .find(|(x, y)| finite(x, y) && x_range.contains(x) && y_range.contains(y));
                if let Some((x, y)) = last {
                    let (px, py) = chart.backend_coord(&(*x, *y));
                    let style = TextStyle::from(("sans-serif", 15).into_font()).color(&color);
                    // above and left of the end point: inside the plot area, which ends there
                    let text_w = 8 * s.label.chars().count() as i32;
                    let px = (px - text_w - 4).max(0);
                    plot_area
                        .draw(&Text::new(s.label.clone(), (px, py - 18), style))
                        .map_err(err)?;
                }
            }
        }
        if let Some(area) = legend_area {
            self.draw_legend(&area, &labels, |l| {
                let k = labels.iter().position(|x| *x == l).unwrap_or(0);
                let first = self.series.iter().position(|s| s.label == l);
                let points = first.is_some_and(|i| self.series[i].points);
                let c = first.map_or(colour(k), |i| colour_of(&self.series[i], i));
                (c, points)
            })
            .map_err(err)?;
        }
        root.present().map_err(err)
    }

    /// The legend panel: one row per label from the top; rows that do not fit are counted
    /// in a last row.
    fn draw_legend<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
        labels: &[&str],
        style_of: impl Fn(&str) -> (RGBAColor, bool),
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (_, h) = area.dim_in_pixel();
        let top = 60;
        let fit = ((h as i32 - top - 16) / LEGEND_ROW).max(1) as usize;
        let shown = if labels.len() > fit {
            fit - 1
        } else {
            labels.len()
        };
        let font = ("sans-serif", 14).into_font();
        for (r, l) in labels.iter().take(shown).enumerate() {
            let y = top + r as i32 * LEGEND_ROW;
            let (c, points) = style_of(l);
            if points {
                area.draw(&Circle::new((14, y), 4, c.filled()))?;
            } else {
                area.draw(&PathElement::new(vec![(4, y), (24, y)], c.stroke_width(2)))?;
            }
            // labels longer than the panel are cut (the full names are in the data files)
            let text: String = if l.chars().count() > 36 {
                l.chars().take(35).chain(['…']).collect()
            } else {
                l.to_string()
            };
            area.draw(&Text::new(
                text,
                (30, y - 8),
                TextStyle::from(font.clone()).color(&BLACK),
            ))?;
        }
        if shown < labels.len() {
            let y = top + shown as i32 * LEGEND_ROW;
            area.draw(&Text::new(
                format!("… and {} more", labels.len() - shown),
                (30, y - 8),
                TextStyle::from(font).color(&BLACK),
            ))?;
        }
        Ok(())
    }
}

/// A range around `[lo, hi]` with `frac` padding; a flat range gets a visible height.
fn pad(lo: f64, hi: f64, frac: f64) -> std::ops::Range<f64> {
    let span = hi - lo;
    if span <= f64::EPSILON * lo.abs().max(hi.abs()).max(1e-300) {
        let d = if lo == 0.0 { 1.0 } else { 0.01 * lo.abs() };
        return (lo - d)..(hi + d);
    }
    (lo - frac * span)..(hi + frac * span)
}

/// Tick labels that stay short over any magnitude; round-off zeros print as `0`.
fn format_tick(v: f64, span: f64) -> String {
    let a = v.abs();
    if a <= 1e-9 * span.abs() {
        "0".into()
    } else if (1e-2..1e4).contains(&a) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        }
    }
}

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is a valid TTF shipped with the crate; registration cannot fail on it.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_svg_and_png_with_text() {
        let dir = std::env::temp_dir().join(format!("driveline_plot_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let t: Vec<f64> = (0..50).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = t.iter().map(|t| t.sin()).collect();
        Chart::new("sine", "time (s)", "y (m)")
            .series(Series::new("sin t", t.clone(), y))
            .series(Series::new("points", t, vec![0.5; 50]).as_points())
            .write(&dir.join("sine"))
            .unwrap();
        let svg = std::fs::read_to_string(dir.join("sine.svg")).unwrap();
        assert!(svg.contains("sine") && svg.contains("time (s)"));
        let png = std::fs::read(dir.join("sine.png")).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn empty_chart_is_an_error() {
        let e = Chart::new("none", "x", "y")
            .series(Series::new("nan", vec![f64::NAN], vec![1.0]))
            .write(Path::new("/nonexistent/none"))
            .unwrap_err();
        assert!(matches!(e, PlotError::Empty(_)));
    }
}
