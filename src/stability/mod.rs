//! Stability maps (issue 6, item 5): for the configurations where methods fail (a ray
//! near a shared vertex of a closed mesh, along an edge shared by two faces, grazing a
//! sliver thinner than ε, through a T-junction, through a coplanar gap narrower than
//! ε), the outcome of ESL casting (§5.1) over a grid of perturbations of the
//! degenerate ray, in ulps and in units of ε, one panel per method, drawn as a PNG.
//!
//! [`stability_configs`] builds the scenes and rays, [`stability_map`] casts every
//! perturbed ray with every method, [`stability_png`] draws the picture, and
//! [`stability_csv`] / [`stability_table`] give the counts behind it.

mod stability_configs;
mod stability_map;

pub use stability_configs::{
    EPS_MAP_HALF_WIDTH, PerturbationUnit, STABILITY_EPS, STABILITY_SIZES, StabilityConfig, lat_long_sphere,
    sliver_pyramid, stability_configs, step_ulps,
};
#[cfg(feature = "harness")]
pub(crate) use stability_map::UntilTarget;
#[cfg(feature = "harness")]
pub(crate) use stability_map::exact::{face_spheres, mesh_of_faces};
pub use stability_map::{
    Panel, PanelCounts, RayOutcome, StabilityMap, StabilityMethod, Verdict, stability_csv, stability_map,
    stability_map_with, stability_table,
};

/// An RGB colour.
type Rgb = [u8; 3];

/// The colour of a ray that passes (light gets through): pale yellow.
pub const COLOUR_PASSES: Rgb = [250, 236, 170];
/// The colour of a blocked ray: dark slate.
pub const COLOUR_BLOCKED: Rgb = [64, 70, 84];
/// The colour of a ray that passes through a generator: blue.
pub const COLOUR_GENERATOR: Rgb = [80, 140, 230];
/// The colour of a ray without an answer: mid grey.
pub const COLOUR_UNDECIDED: Rgb = [150, 150, 150];
/// The mark of a leak (the method passes, the oracle blocks): red.
pub const COLOUR_LEAK: Rgb = [230, 20, 20];
/// The mark of a false block (the method blocks, the oracle passes): magenta.
pub const COLOUR_FALSE_BLOCK: Rgb = [240, 0, 240];
/// The background.
const COLOUR_BACKGROUND: Rgb = [255, 255, 255];
/// The text and the ticks.
const COLOUR_INK: Rgb = [20, 20, 20];

/// Blank space around the picture and between its parts, in pixels.
const MARGIN: usize = 12;
/// Blank space between two panels, in pixels.
const PANEL_GAP: usize = 12;
/// The smallest side of a panel in pixels: small grids are drawn with square cells of
/// several pixels so that the picture stays readable.
const MIN_PANEL_SIDE: usize = 240;
/// The length of the ticks that mark the degenerate ray's row and column, in pixels.
const TICK: usize = 5;
/// The smallest width of a tick, in pixels: a one-pixel cell still gets a visible tick.
const TICK_MIN_WIDTH: usize = 3;
/// The glyph scale of the text (the font is 5×8 pixels).
const TEXT_SCALE: usize = 2;
/// The horizontal advance of one character: the glyph and one blank column.
const CHAR_ADVANCE: usize = 6 * TEXT_SCALE;
/// The height of a line of text: the glyph and one blank row.
const LINE_HEIGHT: usize = 9 * TEXT_SCALE;
/// The side of a legend swatch, in pixels.
const SWATCH: usize = 7 * TEXT_SCALE;

/// The glyphs of ASCII 32..=126, 5 columns of 8 bits each (bit 0 at the top, bit 7
/// for the descenders of g, j, p, q, y).
const FONT: [[u8; 5]; 95] = [
    [0x00, 0x00, 0x00, 0x00, 0x00],
    [0x00, 0x00, 0x5F, 0x00, 0x00],
    [0x00, 0x07, 0x00, 0x07, 0x00],
    [0x14, 0x7F, 0x14, 0x7F, 0x14],
    [0x24, 0x2A, 0x7F, 0x2A, 0x12],
    [0x23, 0x13, 0x08, 0x64, 0x62],
    [0x36, 0x49, 0x55, 0x22, 0x50],
    [0x00, 0x05, 0x03, 0x00, 0x00],
    [0x00, 0x1C, 0x22, 0x41, 0x00],
    [0x00, 0x41, 0x22, 0x1C, 0x00],
    [0x08, 0x2A, 0x1C, 0x2A, 0x08],
    [0x08, 0x08, 0x3E, 0x08, 0x08],
    [0x00, 0x50, 0x30, 0x00, 0x00],
    [0x08, 0x08, 0x08, 0x08, 0x08],
    [0x00, 0x60, 0x60, 0x00, 0x00],
    [0x20, 0x10, 0x08, 0x04, 0x02],
    [0x3E, 0x51, 0x49, 0x45, 0x3E],
    [0x00, 0x42, 0x7F, 0x40, 0x00],
    [0x42, 0x61, 0x51, 0x49, 0x46],
    [0x21, 0x41, 0x45, 0x4B, 0x31],
    [0x18, 0x14, 0x12, 0x7F, 0x10],
    [0x27, 0x45, 0x45, 0x45, 0x39],
    [0x3C, 0x4A, 0x49, 0x49, 0x30],
    [0x01, 0x71, 0x09, 0x05, 0x03],
    [0x36, 0x49, 0x49, 0x49, 0x36],
    [0x06, 0x49, 0x49, 0x29, 0x1E],
    [0x00, 0x36, 0x36, 0x00, 0x00],
    [0x00, 0x56, 0x36, 0x00, 0x00],
    [0x08, 0x14, 0x22, 0x41, 0x00],
    [0x14, 0x14, 0x14, 0x14, 0x14],
    [0x00, 0x41, 0x22, 0x14, 0x08],
    [0x02, 0x01, 0x51, 0x09, 0x06],
    [0x32, 0x49, 0x79, 0x41, 0x3E],
    [0x7E, 0x11, 0x11, 0x11, 0x7E],
    [0x7F, 0x49, 0x49, 0x49, 0x36],
    [0x3E, 0x41, 0x41, 0x41, 0x22],
    [0x7F, 0x41, 0x41, 0x22, 0x1C],
    [0x7F, 0x49, 0x49, 0x49, 0x41],
    [0x7F, 0x09, 0x09, 0x09, 0x01],
    [0x3E, 0x41, 0x49, 0x49, 0x7A],
    [0x7F, 0x08, 0x08, 0x08, 0x7F],
    [0x00, 0x41, 0x7F, 0x41, 0x00],
    [0x20, 0x40, 0x41, 0x3F, 0x01],
    [0x7F, 0x08, 0x14, 0x22, 0x41],
    [0x7F, 0x40, 0x40, 0x40, 0x40],
    [0x7F, 0x02, 0x0C, 0x02, 0x7F],
    [0x7F, 0x04, 0x08, 0x10, 0x7F],
    [0x3E, 0x41, 0x41, 0x41, 0x3E],
    [0x7F, 0x09, 0x09, 0x09, 0x06],
    [0x3E, 0x41, 0x51, 0x21, 0x5E],
    [0x7F, 0x09, 0x19, 0x29, 0x46],
    [0x46, 0x49, 0x49, 0x49, 0x31],
    [0x01, 0x01, 0x7F, 0x01, 0x01],
    [0x3F, 0x40, 0x40, 0x40, 0x3F],
    [0x1F, 0x20, 0x40, 0x20, 0x1F],
    [0x3F, 0x40, 0x38, 0x40, 0x3F],
    [0x63, 0x14, 0x08, 0x14, 0x63],
    [0x07, 0x08, 0x70, 0x08, 0x07],
    [0x61, 0x51, 0x49, 0x45, 0x43],
    [0x00, 0x7F, 0x41, 0x41, 0x00],
    [0x02, 0x04, 0x08, 0x10, 0x20],
    [0x00, 0x41, 0x41, 0x7F, 0x00],
    [0x04, 0x02, 0x01, 0x02, 0x04],
    [0x40, 0x40, 0x40, 0x40, 0x40],
    [0x00, 0x01, 0x02, 0x04, 0x00],
    [0x20, 0x54, 0x54, 0x54, 0x78],
    [0x7F, 0x48, 0x44, 0x44, 0x38],
    [0x38, 0x44, 0x44, 0x44, 0x20],
    [0x38, 0x44, 0x44, 0x48, 0x7F],
    [0x38, 0x54, 0x54, 0x54, 0x18],
    [0x08, 0x7E, 0x09, 0x01, 0x02],
    [0x10, 0x28, 0xA8, 0xA8, 0x78],
    [0x7F, 0x08, 0x04, 0x04, 0x78],
    [0x00, 0x44, 0x7D, 0x40, 0x00],
    [0x40, 0x80, 0x88, 0x7A, 0x00],
    [0x7F, 0x10, 0x28, 0x44, 0x00],
    [0x00, 0x41, 0x7F, 0x40, 0x00],
    [0x7C, 0x04, 0x18, 0x04, 0x78],
    [0x7C, 0x08, 0x04, 0x04, 0x78],
    [0x38, 0x44, 0x44, 0x44, 0x38],
    [0xF8, 0x28, 0x28, 0x28, 0x10],
    [0x10, 0x28, 0x28, 0x30, 0xF8],
    [0x7C, 0x08, 0x04, 0x04, 0x08],
    [0x48, 0x54, 0x54, 0x54, 0x20],
    [0x04, 0x3F, 0x44, 0x40, 0x20],
    [0x3C, 0x40, 0x40, 0x20, 0x7C],
    [0x1C, 0x20, 0x40, 0x20, 0x1C],
    [0x3C, 0x40, 0x30, 0x40, 0x3C],
    [0x44, 0x28, 0x10, 0x28, 0x44],
    [0x18, 0xA0, 0xA0, 0xA0, 0x78],
    [0x44, 0x64, 0x54, 0x4C, 0x44],
    [0x00, 0x08, 0x36, 0x41, 0x00],
    [0x00, 0x00, 0x7F, 0x00, 0x00],
    [0x00, 0x41, 0x36, 0x08, 0x00],
    [0x10, 0x08, 0x08, 0x10, 0x08],
];

/// An RGB picture; drawing outside it is clipped.
struct Canvas {
    width: usize,
    height: usize,
    pixels: Vec<u8>,
}

impl Canvas {
    fn new(width: usize, height: usize) -> Canvas {
        let pixels = COLOUR_BACKGROUND.repeat(width * height);
        Canvas { width, height, pixels }
    }

    fn rect(&mut self, x: usize, y: usize, w: usize, h: usize, c: Rgb) {
        for yy in y..(y + h).min(self.height) {
            for xx in x..(x + w).min(self.width) {
                let at = 3 * (yy * self.width + xx);
                self.pixels[at..at + 3].copy_from_slice(&c);
            }
        }
    }

    /// Draws `text` with its top-left corner at `(x, y)`; characters outside printable
    /// ASCII show as `?`.
    fn text(&mut self, x: usize, y: usize, text: &str) {
        for (k, ch) in text.chars().enumerate() {
            let code = u32::from(ch);
            let glyph = FONT
                .get(code.wrapping_sub(32) as usize)
                .unwrap_or(&FONT[usize::from(b'?' - 32)]);
            let gx = x + k * CHAR_ADVANCE;
            for (col, bits) in glyph.iter().enumerate() {
                for row in 0..8 {
                    if bits >> row & 1 == 1 {
                        let (px, py) = (gx + col * TEXT_SCALE, y + row * TEXT_SCALE);
                        self.rect(px, py, TEXT_SCALE, TEXT_SCALE, COLOUR_INK);
                    }
                }
            }
        }
    }
}

/// `text` broken at spaces into lines of at most `width` characters (a longer word
/// stands alone on its line).
pub(crate) fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.len() + 1 + word.len() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_owned()),
        }
    }
    lines
}

/// The title of a map: what the configuration is and how its rays are perturbed.
fn title(map: &StabilityMap) -> String {
    let [a, b] = map.axes;
    let n = map.size;
    let (lo, _) = StabilityConfig::offsets(n, 0, 0);
    let (hi, _) = StabilityConfig::offsets(n, n.saturating_sub(1), 0);
    let unit = match map.unit {
        PerturbationUnit::Ulps => format!("through-point moved by {lo}..{hi} ulps of {a} (right) and {b} (up)."),
        PerturbationUnit::Eps => format!(
            "through-point moved across +-{EPS_MAP_HALF_WIDTH} eps (eps = {:e}) perpendicular to the ray, along {a} (right) and {b} (up).",
            map.eps
        ),
    };
    format!(
        "{}: {unit} Ticks: the degenerate ray. {}x{} rays cast up to a target past the surface.",
        map.title, map.size, map.size
    )
}

/// The legend entries (`undecided` only when some ray is).
fn legend(map: &StabilityMap) -> Vec<(Rgb, &'static str)> {
    let mut items = vec![
        (COLOUR_PASSES, "passes"),
        (COLOUR_BLOCKED, "blocked"),
        (COLOUR_GENERATOR, "passes at a generator"),
    ];
    if map.panels.iter().any(|p| p.counts.undecided > 0) {
        items.push((COLOUR_UNDECIDED, "undecided"));
    }
    if map.judged {
        items.push((COLOUR_LEAK, "leak: passes where exact blocks"));
        items.push((COLOUR_FALSE_BLOCK, "blocks where exact passes"));
    }
    items
}

/// The legend laid out in rows of at most `width` pixels: each entry's x offset and
/// row.
fn legend_layout(items: &[(Rgb, &str)], width: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::with_capacity(items.len());
    let (mut x, mut row) = (0, 0);
    for (_, label) in items {
        let w = SWATCH + CHAR_ADVANCE / 2 + label.len() * CHAR_ADVANCE + 2 * CHAR_ADVANCE;
        if x > 0 && x + w > width {
            (x, row) = (0, row + 1);
        }
        out.push((x, row));
        x += w;
    }
    out
}

/// The colour of one cell of a panel.
fn cell_colour(outcome: RayOutcome, verdict: Verdict) -> Rgb {
    match (verdict, outcome) {
        (Verdict::Leak, _) => COLOUR_LEAK,
        (Verdict::FalseBlock, _) => COLOUR_FALSE_BLOCK,
        (_, RayOutcome::Passes) => COLOUR_PASSES,
        (_, RayOutcome::Blocked) => COLOUR_BLOCKED,
        (_, RayOutcome::Generator) => COLOUR_GENERATOR,
        (_, RayOutcome::Undecided) => COLOUR_UNDECIDED,
    }
}

/// The lines of text under a panel.
fn panel_notes(map: &StabilityMap, panel: &Panel) -> [String; 2] {
    let c = &panel.counts;
    if !map.judged {
        [String::new(), String::new()]
    } else if panel.method.is_reference() {
        ["reference".to_owned(), String::new()]
    } else {
        [
            format!("leaks: {}", c.leaks),
            format!("false blocks: {}", c.false_blocks),
        ]
    }
}

/// The geometry of a picture.
struct Layout {
    cell: usize,
    side: usize,
    width: usize,
    title: Vec<String>,
    panels_top: usize,
    legend_top: usize,
    height: usize,
}

fn layout(map: &StabilityMap) -> Layout {
    let n = map.size.max(1);
    let cell = MIN_PANEL_SIDE.div_ceil(n).max(1);
    let side = n * cell;
    let k = map.panels.len().max(1);
    let width = 2 * MARGIN + k * side + (k - 1) * PANEL_GAP;
    let inner = width - 2 * MARGIN;
    let title = wrap(&title(map), inner / CHAR_ADVANCE);
    let panels_top = MARGIN + title.len() * LINE_HEIGHT + MARGIN + LINE_HEIGHT + TICK;
    let legend_top = panels_top + side + TICK + 2 * LINE_HEIGHT + MARGIN;
    let rows = legend_layout(&legend(map), inner).last().map_or(0, |&(_, r)| r + 1);
    let height = legend_top + rows * LINE_HEIGHT + MARGIN;
    Layout {
        cell,
        side,
        width,
        title,
        panels_top,
        legend_top,
        height,
    }
}

/// Draws one panel with its name above, its ticks and its notes below.
fn draw_panel(canvas: &mut Canvas, map: &StabilityMap, panel: &Panel, l: &Layout, left: usize) {
    let n = map.size.max(1);
    let top = l.panels_top;
    canvas.text(left, top - TICK - LINE_HEIGHT, panel.method.name());
    for (idx, (o, v)) in panel.outcomes.iter().zip(&panel.verdicts).enumerate() {
        let (i, j) = (idx % n, idx / n);
        canvas.rect(left + i * l.cell, top + j * l.cell, l.cell, l.cell, cell_colour(*o, *v));
    }
    let (ci, cj) = (n / 2, n.saturating_sub(1) - n / 2);
    let w = l.cell.max(TICK_MIN_WIDTH);
    let centred = |start: usize| (start + l.cell / 2).saturating_sub(w / 2);
    let (cx, cy) = (centred(left + ci * l.cell), centred(top + cj * l.cell));
    canvas.rect(cx, top - TICK, w, TICK - 1, COLOUR_INK);
    canvas.rect(cx, top + l.side + 1, w, TICK - 1, COLOUR_INK);
    canvas.rect(left.saturating_sub(TICK), cy, TICK - 1, w, COLOUR_INK);
    canvas.rect(left + l.side + 1, cy, TICK - 1, w, COLOUR_INK);
    for (k, note) in panel_notes(map, panel).iter().enumerate() {
        canvas.text(left, top + l.side + TICK + 2 + k * LINE_HEIGHT, note);
    }
}

/// The picture of a map as PNG bytes: a title strip, one panel per method (left to
/// right: naive, eps-plain, eps-filtered, exact), the degenerate ray marked by ticks,
/// leaks in red and false blocks in magenta, and a legend. The bytes depend only on
/// the map.
///
/// # Errors
/// A message if the PNG encoder fails (it does not on an in-memory buffer).
pub fn stability_png(map: &StabilityMap) -> Result<Vec<u8>, String> {
    let l = layout(map);
    let mut canvas = Canvas::new(l.width, l.height);
    for (k, line) in l.title.iter().enumerate() {
        canvas.text(MARGIN, MARGIN + k * LINE_HEIGHT, line);
    }
    for (k, panel) in map.panels.iter().enumerate() {
        draw_panel(&mut canvas, map, panel, &l, MARGIN + k * (l.side + PANEL_GAP));
    }
    let items = legend(map);
    for ((colour, label), (x, row)) in items.iter().zip(legend_layout(&items, l.width - 2 * MARGIN)) {
        let (x, y) = (MARGIN + x, l.legend_top + row * LINE_HEIGHT);
        canvas.rect(x, y, SWATCH, SWATCH, COLOUR_INK);
        canvas.rect(x + 1, y + 1, SWATCH - 2, SWATCH - 2, *colour);
        canvas.text(x + SWATCH + CHAR_ADVANCE / 2, y, label);
    }
    encode_png(&canvas)
}

/// PNG bytes of an RGB canvas (8 bits per channel).
fn encode_png(canvas: &Canvas) -> Result<Vec<u8>, String> {
    let too_big = |_| "the picture is too large for a PNG".to_owned();
    let w = u32::try_from(canvas.width).map_err(too_big)?;
    let h = u32::try_from(canvas.height).map_err(too_big)?;
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(&canvas.pixels).map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
    }
    Ok(bytes)
}
