//! The SVG picture of a shaded, subdivided scene: triangles filled by their
//! [`Shade`], painted back to front, with the shadow boundaries, contacts and face
//! edges drawn over them, a legend and a title.
//!
//! The output is deterministic (no clock, no hashing, stable sort) and compact: one
//! `<path>` per visible triangle, with a CSS class for its fill and stroke and the
//! outline written as one absolute point and relative steps, every number rounded to
//! [`COORDINATE_DECIMALS`] decimal (a trailing `.0` omitted).

use super::render_view::{Camera, View};
use crate::meshing::Shade;
use glam::{DVec2, DVec3};
use std::fmt::Write as _;

/// What a line of the picture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stroke {
    /// A shadow boundary (red).
    ShadowBoundary,
    /// A contact between two objects (blue).
    Contact,
    /// A face edge of the mesh (thin grey, under the other lines).
    FaceEdge,
}

/// The decimals kept in picture coordinates (pixels): a tenth of a pixel is below
/// what anti-aliasing shows.
pub const COORDINATE_DECIMALS: u32 = 1;

/// The number of coordinate units per pixel, `10^COORDINATE_DECIMALS`.
const UNITS_PER_PIXEL: f64 = 10.0;

/// The diffuse shading: a face seen edge-on gets this fraction of its shade's colour,
/// a face seen head-on gets all of it (a directional light along the viewing
/// direction, both sides lit, so that a plane has one colour).
pub const AMBIENT: f64 = 0.6;

/// The number of brightness levels per shade (one CSS class each). Odd, so that the
/// level of a cosine of exactly 1/2 (a horizontal floor seen from 30° up) is not a tie.
pub const SHADING_LEVELS: usize = 25;

/// Triangles whose corner angle has a smaller sine are collinear up to rounding and
/// are not drawn.
const DEGENERATE_SINE: f64 = 1e-12;

/// How far beyond the picture, in picture sizes, polygons and lines are kept before
/// being clipped: far enough not to show, close enough to keep numbers short.
const GUARD_BAND: f64 = 1.0;

/// The width of the stroke each triangle gets in its own colour, hiding the seams the
/// renderer's anti-aliasing leaves between neighbours, in pixels.
const SEAM_STROKE_WIDTH: &str = "0.6";

/// The base colours (fully lit by the camera) of the three shades.
const SHADE_RGB: [(Shade, char, [f64; 3]); 3] = [
    (Shade::Lit, 'l', [248.0, 238.0, 208.0]),
    (Shade::Penumbra, 'p', [158.0, 154.0, 172.0]),
    (Shade::Umbra, 'u', [66.0, 64.0, 86.0]),
];

/// The lines' colour, width (pixels) and legend label, drawn in this order (later on top).
const STROKE_STYLE: [(Stroke, &str, &str, &str); 3] = [
    (Stroke::FaceEdge, "#7a7a7a", "0.4", "face edge"),
    (Stroke::ShadowBoundary, "#d62728", "1.2", "shadow boundary"),
    (Stroke::Contact, "#1f5fd6", "1.8", "contact"),
];

/// A triangle that survives culling: its outline in picture units and its paint.
struct Painted {
    /// The sort key: the depth of the triangle's centroid in camera space.
    depth: f64,
    /// The input position, breaking depth ties.
    index: usize,
    /// `outlines[start .. start + len]` is the outline.
    start: usize,
    len: usize,
    /// The CSS class: shade letter and brightness level.
    shade: char,
    level: usize,
}

/// The SVG picture of the triangles, seen through `view`, with the lines over them.
///
/// * Triangles with a non-finite corner, or collinear corners (the sine of the angle at
///   the first corner at most `1e-12`), are skipped; those entirely nearer than the
///   near plane ([`View::near`]), which includes all behind the eye, are culled; those
///   crossing it are clipped to it; those entirely outside the picture are dropped.
/// * Painter's algorithm: the triangles are drawn by decreasing depth of their
///   centroid along the viewing direction (farthest first), ties in input order.
/// * Fill: lit light, penumbra mid, umbra dark, times `AMBIENT + (1 − AMBIENT) |cos|`
///   where the cosine is between the face normal and the viewing direction, quantized
///   to [`SHADING_LEVELS`]; each triangle is also stroked in its fill colour.
/// * Lines are drawn on top (not hidden by faces): face edges, then shadow boundaries
///   (red), then contacts (blue); consecutive segments meeting in the picture are
///   chained into one `<polyline>`.
/// * A legend (bottom left) and `title` (top left, escaped) complete the picture.
///
/// Each visible triangle is one `<path>` element (the picture has no other `<path>`);
/// at about 53 bytes a triangle, 140 000 triangles make an SVG of about 7.4 MB.
#[must_use]
pub fn render_svg(
    view: &View,
    triangles: &[([DVec3; 3], Shade)],
    boundaries: &[([DVec3; 2], Stroke)],
    title: &str,
) -> String {
    let camera = view.camera();
    let size = view.size();
    let (mut painted, outlines) = paint_triangles(&camera, size, triangles);
    painted.sort_by(|a, b| b.depth.total_cmp(&a.depth).then(a.index.cmp(&b.index)));
    let mut out = String::with_capacity(painted.len() * 48 + 4096);
    write_header(&mut out, size);
    let _ = writeln!(
        out,
        "<g stroke-width=\"{SEAM_STROKE_WIDTH}\" stroke-linejoin=\"round\">"
    );
    for p in &painted {
        write_triangle(&mut out, p, &outlines[p.start..p.start + p.len]);
    }
    out.push_str("</g>\n");
    write_lines(&mut out, &camera, size, boundaries);
    write_legend(&mut out, size, painted.len());
    write_title(&mut out, title);
    out.push_str("</svg>\n");
    out
}

/// The visible triangles and their outlines (picture units, concatenated).
fn paint_triangles(camera: &Camera, size: DVec2, triangles: &[([DVec3; 3], Shade)]) -> (Vec<Painted>, Vec<[i64; 2]>) {
    let mut painted = Vec::with_capacity(triangles.len());
    let mut outlines = Vec::with_capacity(triangles.len() * 3);
    let mut scratch = Scratch::default();
    for (index, (corners, shade)) in triangles.iter().enumerate() {
        let c = corners.map(|p| camera.camera_space(p));
        if !c.iter().all(|p| p.is_finite()) {
            continue;
        }
        let Some(normal) = unit_normal(corners) else {
            continue;
        };
        if c.iter().all(|p| p.z < camera.near) {
            continue;
        }
        if !scratch.outline(camera, size, &c) {
            continue;
        }
        let centroid = (c[0] + c[1] + c[2]) / 3.0;
        let cosine = normal.dot(camera.forward()).abs();
        let start = outlines.len();
        outlines.extend(scratch.flat.iter().map(|&p| to_units(p)));
        painted.push(Painted {
            depth: centroid.z,
            index,
            start,
            len: scratch.flat.len(),
            shade: shade_letter(*shade),
            level: shading_level(cosine),
        });
    }
    (painted, outlines)
}

/// The unit normal of a triangle, unless it is degenerate: the sine of its angle at
/// the first corner is at most [`DEGENERATE_SINE`] (or not finite).
fn unit_normal([a, b, c]: &[DVec3; 3]) -> Option<DVec3> {
    let (u, v) = (*b - *a, *c - *a);
    let n = u.cross(v);
    let sine = n.length() / (u.length() * v.length());
    (sine > DEGENERATE_SINE)
        .then(|| n.normalize_or_zero())
        .filter(|n| *n != DVec3::ZERO)
}

/// Reused buffers for clipping one polygon.
#[derive(Default)]
struct Scratch {
    space: Vec<DVec3>,
    clipped: Vec<DVec3>,
    flat: Vec<DVec2>,
    other: Vec<DVec2>,
}

impl Scratch {
    /// Clips the camera-space triangle to the near plane, projects it and clips it to
    /// the guard band, leaving the outline in `flat`; false when nothing of it shows.
    fn outline(&mut self, camera: &Camera, size: DVec2, corners: &[DVec3; 3]) -> bool {
        self.space.clear();
        self.space.extend_from_slice(corners);
        clip_polygon(
            &self.space,
            &mut self.clipped,
            |p| p.z - camera.near,
            |a, b, t| {
                let mut p = a.lerp(b, t);
                p.z = camera.near;
                p
            },
        );
        self.flat.clear();
        self.flat.extend(self.clipped.iter().map(|&p| camera.picture_space(p)));
        if self.flat.len() < 3 || !self.flat.iter().all(|p| p.is_finite()) {
            return false;
        }
        let (lo, hi) = bounds(&self.flat);
        if hi.x < 0.0 || hi.y < 0.0 || lo.x > size.x || lo.y > size.y {
            return false;
        }
        let (g_lo, g_hi) = (-GUARD_BAND * size, (1.0 + GUARD_BAND) * size);
        if lo.cmplt(g_lo).any() || hi.cmpgt(g_hi).any() {
            for axis in 0..2 {
                for (bound, sign) in [(g_lo[axis], 1.0), (g_hi[axis], -1.0)] {
                    std::mem::swap(&mut self.flat, &mut self.other);
                    clip_polygon(&self.other, &mut self.flat, |p| sign * (p[axis] - bound), DVec2::lerp);
                }
            }
        }
        self.flat.len() >= 3
    }
}

/// One Sutherland–Hodgman step: the part of `poly` where `inside(p) ≥ 0`, with the
/// crossing points given by `at(a, b, t)`.
fn clip_polygon<P: Copy>(poly: &[P], out: &mut Vec<P>, inside: impl Fn(P) -> f64, at: impl Fn(P, P, f64) -> P) {
    out.clear();
    for (i, &a) in poly.iter().enumerate() {
        let b = poly[(i + 1) % poly.len()];
        let (sa, sb) = (inside(a), inside(b));
        if sa >= 0.0 {
            out.push(a);
        }
        if (sa >= 0.0) != (sb >= 0.0) {
            out.push(at(a, b, sa / (sa - sb)));
        }
    }
}

/// The bounding box of a non-empty point list.
fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    points
        .iter()
        .fold((points[0], points[0]), |(lo, hi), &p| (lo.min(p), hi.max(p)))
}

/// A picture point in coordinate units (tenths of a pixel), for a finite point within
/// the guard band.
fn to_units(p: DVec2) -> [i64; 2] {
    [
        (p.x * UNITS_PER_PIXEL).round() as i64,
        (p.y * UNITS_PER_PIXEL).round() as i64,
    ]
}

/// The CSS class letter of a shade.
fn shade_letter(shade: Shade) -> char {
    SHADE_RGB.iter().find(|s| s.0 == shade).map_or('u', |s| s.1)
}

/// The brightness level, `0 .. SHADING_LEVELS`, of a face at this |cosine|.
fn shading_level(cosine: f64) -> usize {
    let top = (SHADING_LEVELS - 1) as f64;
    ((cosine.clamp(0.0, 1.0) * top).round() as usize).min(SHADING_LEVELS - 1)
}

/// The colour of a shade's base colour at a brightness level, as `#rrggbb`.
fn level_colour(rgb: [f64; 3], level: usize) -> String {
    let t = level as f64 / (SHADING_LEVELS - 1) as f64;
    let k = AMBIENT + (1.0 - AMBIENT) * t;
    let c = rgb.map(|v| (v * k).round().clamp(0.0, 255.0) as u8);
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// Appends a number of coordinate units as pixels: at most one decimal, no `.0`.
fn push_units(out: &mut String, units: i64) {
    if units < 0 {
        out.push('-');
    }
    let a = units.unsigned_abs();
    let (whole, tenths) = (a / 10, a % 10);
    let _ = write!(out, "{whole}");
    if tenths > 0 {
        out.push('.');
        out.push(char::from(b'0' + tenths as u8));
    }
}

/// Appends `x y` (or `x-y`), preceded by a space unless `x` is negative or `first`.
fn push_pair(out: &mut String, [x, y]: [i64; 2], first: bool) {
    if !first && x >= 0 {
        out.push(' ');
    }
    push_units(out, x);
    if y >= 0 {
        out.push(' ');
    }
    push_units(out, y);
}

/// One triangle: `<path class="l17" d="M x y l dx dy … z"/>`.
fn write_triangle(out: &mut String, p: &Painted, outline: &[[i64; 2]]) {
    let _ = write!(out, "<path class=\"{}{}\" d=\"M", p.shade, p.level);
    push_pair(out, outline[0], true);
    out.push('l');
    for (i, w) in outline.windows(2).enumerate() {
        push_pair(out, [w[1][0] - w[0][0], w[1][1] - w[0][1]], i == 0);
    }
    out.push_str("z\"/>\n");
}

/// The `<svg>` element, the style sheet of the shading classes and the background.
fn write_header(out: &mut String, size: DVec2) {
    let (w, h) = (size.x, size.y);
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">"
    );
    out.push_str("<style>\n");
    for (_, letter, rgb) in SHADE_RGB {
        for level in 0..SHADING_LEVELS {
            let c = level_colour(rgb, level);
            let _ = writeln!(out, ".{letter}{level}{{fill:{c};stroke:{c}}}");
        }
    }
    out.push_str("text{font-family:sans-serif;fill:#222}\n</style>\n");
    let _ = writeln!(out, "<rect width=\"{w}\" height=\"{h}\" fill=\"#fbfbfd\"/>");
}

/// The lines, one group per [`Stroke`] in [`STROKE_STYLE`] order.
fn write_lines(out: &mut String, camera: &Camera, size: DVec2, boundaries: &[([DVec3; 2], Stroke)]) {
    for (stroke, colour, width, _) in STROKE_STYLE {
        let chains = chain_segments(camera, size, boundaries.iter().filter(|b| b.1 == stroke).map(|b| b.0));
        if chains.is_empty() {
            continue;
        }
        let _ = writeln!(
            out,
            "<g fill=\"none\" stroke=\"{colour}\" stroke-width=\"{width}\" stroke-linecap=\"round\" stroke-linejoin=\"round\">"
        );
        for chain in chains {
            out.push_str("<polyline points=\"");
            for (i, &[x, y]) in chain.iter().enumerate() {
                if i > 0 {
                    out.push(' ');
                }
                push_units(out, x);
                out.push(',');
                push_units(out, y);
            }
            out.push_str("\"/>\n");
        }
        out.push_str("</g>\n");
    }
}

/// The visible parts of the segments as polylines in picture units: a segment starting
/// where the previous one ended (in picture units) extends its polyline.
fn chain_segments(camera: &Camera, size: DVec2, segments: impl Iterator<Item = [DVec3; 2]>) -> Vec<Vec<[i64; 2]>> {
    let mut chains: Vec<Vec<[i64; 2]>> = Vec::new();
    for [a, b] in segments {
        let Some([pa, pb]) = visible_segment(camera, size, camera.camera_space(a), camera.camera_space(b)) else {
            continue;
        };
        let (ua, ub) = (to_units(pa), to_units(pb));
        match chains.last_mut() {
            Some(chain) if chain.last() == Some(&ua) => chain.push(ub),
            _ => chains.push(vec![ua, ub]),
        }
    }
    chains
}

/// The picture end points of the part of a camera-space segment in front of the near
/// plane and within the guard band, if any.
fn visible_segment(camera: &Camera, size: DVec2, a: DVec3, b: DVec3) -> Option<[DVec2; 2]> {
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let [a, b] = clip_segment([a, b], |p| p.z - camera.near)?;
    let [mut a, mut b] = [a, b].map(|p| camera.picture_space(p));
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (g_lo, g_hi) = (-GUARD_BAND * size, (1.0 + GUARD_BAND) * size);
    for axis in 0..2 {
        for (bound, sign) in [(g_lo[axis], 1.0), (g_hi[axis], -1.0)] {
            [a, b] = clip_segment([a, b], |p: DVec2| sign * (p[axis] - bound))?;
        }
    }
    let (lo, hi) = (a.min(b), a.max(b));
    let outside = hi.x < 0.0 || hi.y < 0.0 || lo.x > size.x || lo.y > size.y;
    (!outside).then_some([a, b])
}

/// The part of a segment where `inside(p) ≥ 0`, if any.
fn clip_segment<P>(s: [P; 2], inside: impl Fn(P) -> f64) -> Option<[P; 2]>
where
    P: Copy + std::ops::Add<Output = P> + std::ops::Sub<Output = P> + std::ops::Mul<f64, Output = P>,
{
    let [a, b] = s;
    let (sa, sb) = (inside(a), inside(b));
    match (sa >= 0.0, sb >= 0.0) {
        (true, true) => Some([a, b]),
        (false, false) => None,
        (true, false) => Some([a, a + (b - a) * (sa / (sa - sb))]),
        (false, true) => Some([a + (b - a) * (sa / (sa - sb)), b]),
    }
}

/// Legend rows: swatch height and row pitch, in pixels.
const LEGEND_ROW: f64 = 18.0;

/// The legend's margin from the picture's edges and its width, in pixels.
const LEGEND_MARGIN: f64 = 10.0;
const LEGEND_WIDTH: f64 = 170.0;

/// The legend (bottom left): the three shades, the line kinds and the triangle count.
fn write_legend(out: &mut String, size: DVec2, drawn: usize) {
    let rows = SHADE_RGB.len() + STROKE_STYLE.len() + 1;
    let height = LEGEND_ROW * rows as f64 + LEGEND_MARGIN;
    let (x, y0) = (LEGEND_MARGIN, size.y - LEGEND_MARGIN - height);
    let _ = writeln!(
        out,
        "<g font-size=\"12\"><rect x=\"{x}\" y=\"{y0}\" width=\"{LEGEND_WIDTH}\" height=\"{height}\" fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#999\"/>"
    );
    let mut y = y0 + LEGEND_MARGIN / 2.0;
    for (shade, _, rgb) in SHADE_RGB {
        let (sx, sy, c) = (x + 8.0, y + 2.0, level_colour(rgb, SHADING_LEVELS - 1));
        let swatch = format!(
            "<rect x=\"{sx}\" y=\"{sy}\" width=\"24\" height=\"12\" fill=\"{c}\" stroke=\"#555\" stroke-width=\"0.5\"/>"
        );
        legend_row(out, x, y, &swatch, shade.material());
        y += LEGEND_ROW;
    }
    for (_, colour, width, label) in STROKE_STYLE {
        let (x1, x2, ly) = (x + 8.0, x + 32.0, y + 8.0);
        let swatch = format!(
            "<line x1=\"{x1}\" y1=\"{ly}\" x2=\"{x2}\" y2=\"{ly}\" stroke=\"{colour}\" stroke-width=\"{width}\"/>"
        );
        legend_row(out, x, y, &swatch, label);
        y += LEGEND_ROW;
    }
    legend_row(out, x - 32.0, y, "", &format!("{drawn} triangles drawn"));
    out.push_str("</g>\n");
}

/// One legend row at `(x, y)` (its top left): a swatch and a label to its right.
fn legend_row(out: &mut String, x: f64, y: f64, swatch: &str, label: &str) {
    let (tx, ty) = (x + 40.0, y + 12.0);
    let _ = writeln!(out, "{swatch}<text x=\"{tx}\" y=\"{ty}\">{label}</text>");
}

/// The title line (top left), escaped for XML.
fn write_title(out: &mut String, title: &str) {
    out.push_str("<text x=\"12\" y=\"24\" font-size=\"16\">");
    for ch in title.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out.push_str("</text>\n");
}
