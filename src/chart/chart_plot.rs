//! The speed–accuracy chart as an SVG (plotters, SVG backend) and the CSV behind it
//! (issue 6, item 4).

use plotters::prelude::*;

use super::chart_inputs::InputKind;
use super::chart_run::{ChartRow, Tally};
use crate::stability::{StabilityMethod, wrap};

/// Where a zero rate is drawn on the logarithmic rate axis (with a hollow marker):
/// below the smallest rate a run of this size can measure.
pub const ZERO_RATE_FLOOR: f64 = 1e-5;

/// The width and height of the SVG, in pixels.
const SIZE: (u32, u32) = (1500, 1100);
/// The height of the title strip and of the legend strip, in pixels.
const TITLE_HEIGHT: u32 = 70;
/// See [`TITLE_HEIGHT`].
const LEGEND_HEIGHT: u32 = 110;
/// The radius of a marker, in pixels.
const MARKER: i32 = 5;
/// The font sizes of the title, the panel captions and the labels.
const FONT_TITLE: u32 = 26;
/// See [`FONT_TITLE`].
const FONT_CAPTION: u32 = 20;
/// See [`FONT_TITLE`].
const FONT_LABEL: u32 = 15;

/// The header of [`chart_csv`].
const CSV_HEADER: &str = "input,kind,method,eps_fraction,scenes,ray_queries,ray_leaks,ray_false_blocks,\
ray_undecided,disagreement_rate,samples,gt_leaks,gt_false_shadows,gt_undecided,gt_mismatch_rate,\
landing_samples,landing_mismatches,timed_queries,time_per_query_ns,time_per_scene_us";

/// A rate as CSV text (empty when nothing was judged).
fn rate_text(t: Option<&Tally>) -> String {
    t.and_then(Tally::rate).map_or_else(String::new, |r| format!("{r:.6}"))
}

/// The CSV behind the chart: one line per (input, method, ε) with the counts behind
/// each rate and the times. The disagreement columns of the oracle's own rows are
/// empty (it is the reference).
#[must_use]
pub fn chart_csv(rows: &[ChartRow]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for r in rows {
        let d = r.disagreement.as_ref();
        let opt = |f: fn(&Tally) -> usize| d.map_or_else(String::new, |t| f(t).to_string());
        let g = &r.ground_truth;
        out.push_str(&format!(
            "{},{},{},{:e},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.1},{:.3}\n",
            r.input,
            r.kind.name(),
            r.method.name(),
            r.eps_fraction,
            r.scenes,
            opt(|t| t.queries),
            opt(|t| t.leaks),
            opt(|t| t.false_blocks),
            opt(|t| t.undecided),
            rate_text(d),
            g.queries,
            g.leaks,
            g.false_blocks,
            g.undecided,
            rate_text(Some(g)),
            r.ground_truth_landing.queries,
            r.ground_truth_landing.mismatches(),
            r.timed_queries,
            r.time_per_query_ns(),
            r.time_per_scene_us(),
        ));
    }
    out
}

/// The summary table of the pooled rows, one aligned line per (kind, method, ε).
#[must_use]
pub fn chart_table(rows: &[ChartRow]) -> String {
    let mut out = format!(
        "{:<10} {:<13} {:>7} {:>16} {:>16} {:>12} {:>12}\n",
        "inputs", "method", "eps", "disagreement", "ground truth", "ns/query", "us/scene"
    );
    let pct = |t: Option<&Tally>| match t {
        Some(t) => format!(
            "{}/{} {:.2}%",
            t.mismatches(),
            t.queries - t.undecided,
            100.0 * t.rate().unwrap_or(0.0)
        ),
        None => "-".to_owned(),
    };
    for r in rows.iter().filter(|r| r.input == r.kind.name()) {
        out.push_str(&format!(
            "{:<10} {:<13} {:>7} {:>16} {:>16} {:>12.0} {:>12.0}\n",
            r.input,
            r.method.name(),
            format!("{:.0e}", r.eps_fraction),
            pct(r.disagreement.as_ref()),
            pct(Some(&r.ground_truth)),
            r.time_per_query_ns(),
            r.time_per_scene_us(),
        ));
    }
    out
}

/// The colour of a method's series.
fn colour(m: StabilityMethod) -> RGBColor {
    match m {
        StabilityMethod::Naive => RGBColor(214, 39, 40),
        StabilityMethod::EpsPlain => RGBColor(255, 127, 14),
        StabilityMethod::EpsFiltered => RGBColor(31, 119, 180),
        StabilityMethod::Exact => RGBColor(60, 60, 60),
    }
}

/// What a panel shows.
#[derive(Clone, Copy)]
struct PanelSpec {
    /// The y value: the ground-truth mismatch rather than the disagreement.
    ground_truth: bool,
    /// The x value: time per scene rather than per query.
    per_scene: bool,
}

impl PanelSpec {
    fn caption(self) -> &'static str {
        match (self.ground_truth, self.per_scene) {
            (false, false) => "disagreement with the oracle at the same eps  vs  time per query",
            (true, false) => "ground-truth mismatch (oracle, eps = 0)  vs  time per query",
            (false, true) => "disagreement with the oracle at the same eps  vs  time per scene",
            (true, true) => "ground-truth mismatch (oracle, eps = 0)  vs  time per scene",
        }
    }

    fn x_label(self) -> &'static str {
        if self.per_scene {
            "time per scene (us, log)"
        } else {
            "time per query (ns, log)"
        }
    }

    fn x(self, r: &ChartRow) -> f64 {
        if self.per_scene {
            r.time_per_scene_us()
        } else {
            r.time_per_query_ns()
        }
    }

    /// The rate of `r` in this panel (`None`: not drawn).
    fn y(self, r: &ChartRow) -> Option<f64> {
        if self.ground_truth {
            r.ground_truth.rate()
        } else {
            r.disagreement.as_ref().and_then(Tally::rate)
        }
    }
}

/// One series: a method on the pooled inputs of a kind, its points in increasing ε
/// (x, rate, ε fraction).
struct Series {
    method: StabilityMethod,
    kind: InputKind,
    points: Vec<(f64, f64, f64)>,
}

/// The series of a panel, from the pooled rows.
fn series(rows: &[ChartRow], spec: PanelSpec) -> Vec<Series> {
    let mut out = Vec::new();
    for kind in [InputKind::Generated, InputKind::Real] {
        for &method in StabilityMethod::ALL {
            let mut points: Vec<(f64, f64, f64)> = rows
                .iter()
                .filter(|r| r.input == kind.name() && r.kind == kind && r.method == method)
                .filter_map(|r| spec.y(r).map(|y| (spec.x(r), y, r.eps_fraction)))
                .collect();
            points.sort_by(|a, b| a.2.total_cmp(&b.2));
            if !points.is_empty() {
                out.push(Series { method, kind, points });
            }
        }
    }
    out
}

/// The x range of every panel of one time axis, as powers of ten around the data.
fn x_range(rows: &[ChartRow], per_scene: bool) -> (f64, f64) {
    let spec = PanelSpec {
        ground_truth: false,
        per_scene,
    };
    let xs = rows.iter().filter(|r| r.input == r.kind.name()).map(|r| spec.x(r));
    let (lo, hi) = xs.fold((f64::INFINITY, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    if !(lo.is_finite() && hi > 0.0) {
        return (1.0, 10.0);
    }
    let lo = 10f64.powf(lo.max(1e-3).log10().floor());
    let hi = 10f64.powf(hi.log10().ceil()).max(lo * 10.0);
    (lo, hi)
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<LogCoord<f64>, LogCoord<f64>>>;

/// Draws one series: a line through its points and a marker at each (hollow at the
/// zero floor), ε exponents beside the points of the ε methods.
fn draw_series(chart: &mut Chart<'_, '_>, s: &Series) -> Result<(), String> {
    let c = colour(s.method);
    let y = |r: f64| r.max(ZERO_RATE_FLOOR);
    let width = if s.kind == InputKind::Generated { 2 } else { 1 };
    // The exact ε = 0 reference is a point of its own, not joined to the ε series.
    let line: Vec<(f64, f64)> = s.points.iter().filter(|p| p.2 > 0.0).map(|p| (p.0, y(p.1))).collect();
    chart
        .draw_series(LineSeries::new(line, c.stroke_width(width)))
        .map_err(|e| e.to_string())?;
    let (first, last) = (
        s.points.iter().map(|p| p.2).find(|e| *e > 0.0),
        s.points.last().map(|p| p.2),
    );
    for &(x, r, eps) in &s.points {
        let style = if r > 0.0 { c.filled() } else { c.stroke_width(2) };
        let p = (x, y(r));
        let marker: DynElement<SVGBackend<'_>, (f64, f64)> = match (s.kind, r > 0.0) {
            (InputKind::Generated, _) => Circle::new(p, MARKER, style).into_dyn(),
            (InputKind::Real, true) => TriangleMarker::new(p, MARKER + 1, style).into_dyn(),
            (InputKind::Real, false) => Cross::new(p, MARKER, style).into_dyn(),
        };
        chart.draw_series(std::iter::once(marker)).map_err(|e| e.to_string())?;
        let end = Some(eps) == first || Some(eps) == last;
        if eps > 0.0 && end && s.method != StabilityMethod::EpsPlain {
            let label = format!("{:.0}", eps.log10());
            let text = Text::new(label, p, ("sans-serif", 12).into_font().color(&c));
            chart.draw_series(std::iter::once(text)).map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

/// Draws one panel into `area`.
fn draw_panel(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    rows: &[ChartRow],
    spec: PanelSpec,
) -> Result<(), String> {
    let (x0, x1) = x_range(rows, spec.per_scene);
    let mut chart = ChartBuilder::on(area)
        .caption(spec.caption(), ("sans-serif", FONT_CAPTION))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d((x0..x1).log_scale(), (ZERO_RATE_FLOOR * 0.5..1.5f64).log_scale())
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(spec.x_label())
        .y_desc(if spec.ground_truth {
            "mismatch rate (log)"
        } else {
            "disagreement rate (log)"
        })
        .label_style(("sans-serif", FONT_LABEL))
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .draw()
        .map_err(|e| e.to_string())?;
    let floor = vec![(x0, ZERO_RATE_FLOOR), (x1, ZERO_RATE_FLOOR)];
    chart
        .draw_series(LineSeries::new(floor, RGBColor(170, 170, 170).stroke_width(1)))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(std::iter::once(Text::new(
            "rate 0: hollow circles, crosses",
            (x1 / 300.0, ZERO_RATE_FLOOR * 1.25),
            ("sans-serif", 12).into_font().color(&RGBColor(120, 120, 120)),
        )))
        .map_err(|e| e.to_string())?;
    for s in series(rows, spec) {
        draw_series(&mut chart, &s)?;
    }
    Ok(())
}

/// The legend strip: a marker and a name per (method, kind), and how to read it.
fn draw_legend(area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>) -> Result<(), String> {
    let font = ("sans-serif", FONT_LABEL).into_font();
    let mut x = 20;
    for &method in StabilityMethod::ALL {
        let c = colour(method);
        for (k, kind) in [InputKind::Generated, InputKind::Real].iter().enumerate() {
            let y = 18 + 26 * k as i32;
            let marker: DynElement<SVGBackend<'_>, (i32, i32)> = match kind {
                InputKind::Generated => Circle::new((x, y), MARKER, c.filled()).into_dyn(),
                InputKind::Real => TriangleMarker::new((x, y), MARKER + 1, c.filled()).into_dyn(),
            };
            area.draw(&marker).map_err(|e| e.to_string())?;
            let name = format!("{} ({} scenes)", method.name(), kind.name());
            area.draw(&Text::new(name, (x + 12, y - 8), font.clone()))
                .map_err(|e| e.to_string())?;
        }
        x += 340;
    }
    let note = "Each point: a method at one eps, pooled over the inputs of a kind; the small numbers give the ends of \
                each eps series, log10(eps / scene diagonal), from 1e-12 to 1e-2. naive and the exact reference are \
                single points (eps = 0); a rate 0 is drawn on the grey line (hollow circle, or a cross for real scenes). \
                Disagreement: ray queries vs the oracle's exact eps-casting at the same eps (naive: at eps = 0). \
                Ground truth: points on faces lit or not, vs the oracle at eps = 0.";
    for (k, line) in wrap(note, 190).iter().enumerate() {
        area.draw(&Text::new(
            line.clone(),
            (20, 62 + 18 * k as i32),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The chart as SVG text: a title, four panels (disagreement with the oracle and
/// ground-truth mismatch, each against time per query and time per scene; log–log)
/// and a legend. The pooled rows (`generated`, `real`) are drawn.
///
/// # Errors
/// A message if plotters fails to draw (it does not on an in-memory string).
pub fn chart_svg(rows: &[ChartRow], title: &str) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (top, rest) = root.split_vertically(TITLE_HEIGHT);
        let (body, legend) = rest.split_vertically(SIZE.1 - TITLE_HEIGHT - LEGEND_HEIGHT);
        top.draw(&Text::new(
            title.to_owned(),
            (20, 20),
            ("sans-serif", FONT_TITLE).into_font(),
        ))
        .map_err(|e| e.to_string())?;
        let panels = body.split_evenly((2, 2));
        for (area, (per_scene, ground_truth)) in
            panels
                .iter()
                .zip([(false, false), (false, true), (true, false), (true, true)])
        {
            draw_panel(
                area,
                rows,
                PanelSpec {
                    ground_truth,
                    per_scene,
                },
            )?;
        }
        draw_legend(&legend)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}
