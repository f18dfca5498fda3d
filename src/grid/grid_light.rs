//! The light buffer: fat rays through one point (a point light), answered without a walk.
//!
//! Every cast of the sharp-shadow skeleton for a point light (the SV and SEE candidates,
//! the swaths' midlines, §5.1–5.2) runs along a line through the light. The directions
//! around the light are cut into the cells of a cube map (`n × n` on each of the six
//! faces of a cube centred on the light); each cell lists the elements whose inflated box
//! is seen from the light in a direction of that cell, sorted by the distance from the
//! light to the box. A ray through the light then reads one list and probes its elements
//! in that order, releasing a hit once every element still to probe starts farther along
//! the ray than its key. This is the light buffer of Haines and Greenberg ("The light
//! buffer: a shadow-testing accelerator", IEEE CG&A 6(9), 1986), with the fat ray's
//! inflated boxes; it is not in the report, whose §7.1 grid stays the structure for every
//! other ray.
//!
//! The probes, the keys, the clip and the order (increasing `(key, index)`) are those of
//! [`Grid::cast`](super::grid_build::Grid::cast), so a cast gives the grid's hits, bit
//! for bit (`tests` below, and `tests/grid_light.rs` on the bunny).
//!
//! Why every hit is found: a hit at key `t` has the ray point `P = ray.at(t)` in the
//! element's inflated box (the [`FatElements::probe`] contract). The ray's line passes
//! through the light `L` up to a rounding offset `δ` (`|δ|` below
//! [`LIGHT_BUFFER_MARGIN_REL`]`/2` of the scale, checked per cast), so `Q = P − δ − L`
//! lies in the box, moved by `−L` and widened by that margin, and `Q = s · dir` with
//! `s = t − w` (`w` the light's parameter on the ray). For `s > 0`, `Q` is seen from the
//! light along `dir`: the element is in the list of `dir`'s cell (its box's central
//! projection on each cube face is the hull of its corners' projections, clipped to the
//! part of the box that can project there), and `|Q| ≥` the stored distance, so
//! `t ≥ w + near / |dir|`. For `s < 0` it is in the list of `−dir`'s cell with
//! `near ≤ w |dir|`; for `s = 0` the widened box holds the light, and such elements are
//! in the *wide* list, which every cast reads (with the elements whose box would cover
//! more than [`LIGHT_BUFFER_WIDE_CELLS`] cells: large faces near the light).

use super::bounder::{Bounder, CastEnd, FatElements, RayHit, cast_bounds};
use super::fat_probe::{HalfLine, ProbeRay};
use super::grid_traversal::clip_to_box;
use super::light_walk::{Merged, Walk};
use glam::DVec3;
use std::ops::ControlFlow;
use std::time::Instant;

/// The widening of every box before it is projected, relative to the scale of the
/// coordinates (the largest of the bounds' magnitudes, their extent and the light's
/// coordinates): 2⁻⁴⁰ ≈ 9.1e-13. It must cover the offset of a cast line from the light
/// (a source `L − w · dir` rounded: a few units of 2⁻⁵³ of the scale) and the rounding of
/// the box corners' differences with the light (2⁻⁵³ of the scale each); half of it is
/// allowed to the first, half to the second, thousands of times what they need.
pub const LIGHT_BUFFER_MARGIN_REL: f64 = 1.0 / (1u64 << 40) as f64;

/// An element whose box would be listed in more than this many cells goes to the wide
/// list instead, read by every cast: it bounds the references to this many per element.
pub const LIGHT_BUFFER_WIDE_CELLS: usize = 1024;

/// The widening of the projected coordinates `u = x_i / x_m` of a box's corners,
/// relative and absolute (2⁻⁴⁰): each is one division of rounded differences, off by a
/// few units of 2⁻⁵³ relative, and the lookup's own quotient by one.
const UV_MARGIN: f64 = 1.0 / (1u64 << 40) as f64;

/// The largest number of cells per cube-face side.
pub const LIGHT_BUFFER_MAX_SIDE: usize = 1024;

/// The sizing aims at this many cells per cube-face side per median projected size of
/// an element (the size of its box's projection on its main cube face, in the face's
/// `[-1, 1]` coordinates): cells of about half an element.
const CELLS_PER_ELEMENT_SIZE: f64 = 2.0;

/// At most this many cells in all per element (the offsets cost 4 bytes per cell).
const MAX_CELLS_PER_ELEMENT: usize = 8;

/// What the light buffer holds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightBufferStats {
    /// Cells per cube-face side.
    pub side: usize,
    /// Cells in all (`6 side²`).
    pub cells: usize,
    /// Cells holding at least one element.
    pub occupied_cells: usize,
    /// Element references in the cells.
    pub references: usize,
    /// Elements in the wide list.
    pub wide: usize,
    /// Bytes held.
    pub memory_bytes: usize,
    /// Build time, seconds.
    pub build_seconds: f64,
}

/// Counters of the casts done with one scratch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LightCastStats {
    /// Casts answered.
    pub rays: u64,
    /// Casts refused (the ray's line does not pass through the light).
    pub refused: u64,
    /// Candidates read (cell and wide lists, both directions).
    pub candidates: u64,
    /// Elements probed.
    pub probes: u64,
    /// Hits handed to the visitor.
    pub reported: u64,
}

/// Working memory of a light-buffer cast.
#[derive(Debug, Default)]
pub struct LightScratch {
    /// The found hits `(key bits, index)`, sorted in decreasing order (the next to
    /// release last): a cast holds a few at a time.
    pub(super) queue: Vec<(u64, u32)>,
    pub(super) behind: Vec<u32>,
    /// The counters, accumulated over the casts.
    pub stats: LightCastStats,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<LightScratch> = std::cell::RefCell::new(LightScratch::default());
}

/// The light buffer of a point over a bounder's elements.
#[derive(Debug)]
pub struct LightBuffer {
    light: DVec3,
    side: usize,
    /// `6 side² + 1` offsets into `entries`, cell by cell.
    offsets: Vec<u32>,
    entries: Vec<Entry>,
    wide: Vec<Entry>,
    bounds: (DVec3, DVec3),
    scale: f64,
    margin: f64,
    count: usize,
    stats: LightBufferStats,
}

/// One element listed in a cell: the rectangle of its projection on the cell's cube
/// face `[u0, u1, v0, v1]` and its distance from the light, rounded outwards to f32
/// (the wide list's rectangles are the whole plane), and its index.
#[derive(Clone, Copy, Debug)]
pub(super) struct Entry {
    rect: [f32; 4],
    pub(super) near: f32,
    pub(super) e: u32,
}

impl Entry {
    /// Whether the projection holds the direction `(u, v)`, rounded to f32 (a ray whose
    /// direction it does not hold misses the element's box). Rounding to nearest is
    /// monotone and the bounds are f32 numbers, so a bound below (above) `u` stays below
    /// (above) its rounding: the test is conservative.
    #[inline]
    pub(super) fn holds(&self, u: f32, v: f32) -> bool {
        let r = self.rect;
        r[0] <= u && u <= r[1] && r[2] <= v && v <= r[3]
    }
}

/// `x` rounded to an f32 not above it.
fn f32_down(x: f64) -> f32 {
    let y = x as f32;
    if f64::from(y) > x { y.next_down() } else { y }
}

/// `x` rounded to an f32 not below it.
fn f32_up(x: f64) -> f32 {
    let y = x as f32;
    if f64::from(y) < x { y.next_up() } else { y }
}

/// A cube face: the major axis `m`, its sign, and the two other axes `(i, j)`.
#[derive(Clone, Copy, Debug)]
struct CubeFace {
    m: usize,
    positive: bool,
    i: usize,
    j: usize,
}

impl CubeFace {
    const ALL: [CubeFace; 6] = [
        CubeFace::new(0, true),
        CubeFace::new(0, false),
        CubeFace::new(1, true),
        CubeFace::new(1, false),
        CubeFace::new(2, true),
        CubeFace::new(2, false),
    ];

    const fn new(m: usize, positive: bool) -> CubeFace {
        CubeFace {
            m,
            positive,
            i: (m + 1) % 3,
            j: (m + 2) % 3,
        }
    }

    /// The face a direction is seen through (the axis of its largest component, the
    /// first on ties) and its coordinates `(u, v)`; `None` for a zero or non-finite one.
    #[inline]
    fn of(d: DVec3) -> Option<(usize, f64, f64)> {
        let a = d.abs();
        let m = if a.x >= a.y && a.x >= a.z {
            0
        } else if a.y >= a.z {
            1
        } else {
            2
        };
        let dm = d[m];
        if !(dm != 0.0 && a.is_finite()) {
            return None;
        }
        let f = CubeFace::new(m, dm > 0.0);
        let y = dm.abs();
        Some((2 * m + usize::from(dm < 0.0), d[f.i] / y, d[f.j] / y))
    }

    /// The rectangle `[u0, u1] × [v0, v1]` holding the directions of the points of the
    /// box `[lo, hi]` (relative to the light, not holding it) that this face sees, or
    /// `None` when it sees none. A point seen through the face has its front coordinate
    /// `y = ±x_m` at least `|x_i|` and `|x_j|`, hence at least the box's Chebyshev
    /// distance `h` from the face's axis; on the box cut to `y ≥ h` (all in front), `x/y`
    /// is monotone in each coordinate, so the corners bound it.
    fn project(self, lo: DVec3, hi: DVec3) -> Option<[f64; 4]> {
        let (a, b) = if self.positive {
            (lo[self.m], hi[self.m])
        } else {
            (-hi[self.m], -lo[self.m])
        };
        let gap = |k: usize| lo[k].max(-hi[k]).max(0.0);
        let h = gap(self.i).max(gap(self.j));
        let y0 = a.max(h);
        if !(b > 0.0 && y0 > 0.0 && y0 <= b) {
            return None;
        }
        let range = |k: usize| {
            let lo_u = (lo[k] / y0).min(lo[k] / b);
            let hi_u = (hi[k] / y0).max(hi[k] / b);
            (
                lo_u - UV_MARGIN * (1.0 + lo_u.abs()),
                hi_u + UV_MARGIN * (1.0 + hi_u.abs()),
            )
        };
        let (u0, u1) = range(self.i);
        let (v0, v1) = range(self.j);
        (u0 <= 1.0 && u1 >= -1.0 && v0 <= 1.0 && v1 >= -1.0).then_some([u0, u1, v0, v1])
    }
}

/// The cell index along a face side of coordinate `u ∈ [-1, 1]` (clamped).
#[inline]
fn cell_of(u: f64, side: usize) -> usize {
    let x = (u + 1.0) * 0.5 * side as f64;
    if x >= 0.0 { (x as usize).min(side - 1) } else { 0 }
}

/// The distance from the origin to the box `[lo, hi]`, rounded down (zero when the box
/// holds the origin).
fn box_distance(lo: DVec3, hi: DVec3) -> f64 {
    let g = lo.max(-hi).max(DVec3::ZERO);
    g.length() * (1.0 - 4.0 * f64::EPSILON)
}

/// Where an element goes: listed in the cells of some faces, or in the wide list.
enum Placement {
    /// Per cube face: its index, the projection's rectangle and its cells' range.
    Cells(Vec<(usize, [f64; 4], [usize; 4])>),
    Wide,
}

impl LightBuffer {
    /// The light buffer of `light` over the elements, with the default sizing.
    #[must_use]
    pub fn build<B: Bounder + ?Sized>(elements: &B, light: DVec3) -> LightBuffer {
        LightBuffer::build_with_side(elements, light, None)
    }

    /// The light buffer with `side` cells per cube-face side (the default sizing for
    /// `None`; clamped to `1..=`[`LIGHT_BUFFER_MAX_SIDE`]).
    #[must_use]
    pub fn build_with_side<B: Bounder + ?Sized>(elements: &B, light: DVec3, side: Option<usize>) -> LightBuffer {
        let start = Instant::now();
        let count = elements.count();
        let (bounds, scale) = cast_bounds(elements);
        let scale = scale.max(light.abs().max_element());
        let margin = LIGHT_BUFFER_MARGIN_REL * scale;
        let boxes: Vec<(DVec3, DVec3)> = (0..count)
            .map(|e| {
                let (lo, hi) = elements.bbox(e);
                (lo - light - DVec3::splat(margin), hi - light + DVec3::splat(margin))
            })
            .collect();
        let side = side
            .unwrap_or_else(|| default_side(&boxes))
            .clamp(1, LIGHT_BUFFER_MAX_SIDE);
        let mut buffer = LightBuffer {
            light,
            side,
            offsets: Vec::new(),
            entries: Vec::new(),
            wide: Vec::new(),
            bounds,
            scale,
            margin,
            count,
            stats: LightBufferStats::default(),
        };
        buffer.fill(&boxes);
        buffer.stats.build_seconds = start.elapsed().as_secs_f64();
        buffer
    }

    /// Lists every element in its cells or in the wide list.
    fn fill(&mut self, boxes: &[(DVec3, DVec3)]) {
        let side = self.side;
        let mut pairs: Vec<(u32, Entry)> = Vec::new();
        let mut wide: Vec<Entry> = Vec::new();
        for (e, &(lo, hi)) in boxes.iter().enumerate() {
            let near = f32_down(box_distance(lo, hi)).max(0.0);
            match placement(lo, hi, side) {
                Placement::Wide => wide.push(Entry {
                    rect: [f32::NEG_INFINITY, f32::INFINITY, f32::NEG_INFINITY, f32::INFINITY],
                    near,
                    e: e as u32,
                }),
                Placement::Cells(rects) => {
                    for (f, [u0, u1, v0, v1], [i0, i1, j0, j1]) in rects {
                        let rect = [f32_down(u0), f32_up(u1), f32_down(v0), f32_up(v1)];
                        let entry = Entry {
                            rect,
                            near,
                            e: e as u32,
                        };
                        for i in i0..=i1 {
                            for j in j0..=j1 {
                                pairs.push((((f * side + i) * side + j) as u32, entry));
                            }
                        }
                    }
                }
            }
        }
        pairs.sort_unstable_by_key(|&(c, x)| (c, x.near.to_bits(), x.e));
        wide.sort_unstable_by_key(|x| (x.near.to_bits(), x.e));
        let cells = 6 * side * side;
        let mut offsets = vec![0u32; cells + 1];
        for &(c, _) in &pairs {
            offsets[c as usize + 1] += 1;
        }
        for c in 0..cells {
            offsets[c + 1] += offsets[c];
        }
        let entry_bytes = std::mem::size_of::<Entry>();
        self.stats = LightBufferStats {
            side,
            cells,
            occupied_cells: offsets.windows(2).filter(|w| w[1] > w[0]).count(),
            references: pairs.len(),
            wide: wide.len(),
            memory_bytes: offsets.len() * 4 + (pairs.len() + wide.len()) * entry_bytes,
            build_seconds: 0.0,
        };
        self.entries = pairs.into_iter().map(|(_, x)| x).collect();
        self.wide = wide;
        self.offsets = offsets;
    }

    /// The light.
    #[must_use]
    pub fn light(&self) -> DVec3 {
        self.light
    }

    /// What the buffer holds.
    #[must_use]
    pub fn stats(&self) -> &LightBufferStats {
        &self.stats
    }

    /// The parameter `w` of the light on the ray's line, when the line passes through
    /// the light (within half the margin, in each coordinate).
    #[must_use]
    pub fn light_parameter(&self, ray: &HalfLine) -> Option<f64> {
        let len2 = ray.dir.length_squared();
        if !(len2 > 0.0 && len2.is_finite() && ray.origin.is_finite()) {
            return None;
        }
        let w = (self.light - ray.origin).dot(ray.dir) / len2;
        let off = (ray.origin + ray.dir * w - self.light).abs().max_element();
        (off <= 0.5 * self.margin && w.is_finite()).then_some(w)
    }

    /// Whether [`LightBuffer::try_cast_with`] answers this ray.
    #[must_use]
    pub fn can_cast(&self, ray: &HalfLine) -> bool {
        self.light_parameter(ray).is_some()
    }

    /// [`LightBuffer::try_cast_with`] with a per-thread scratch (or a fresh one when
    /// called from inside a visitor).
    pub fn try_cast<E, F>(&self, elements: &E, ray: &HalfLine, visit: F) -> Option<CastEnd>
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
    {
        SCRATCH.with(|s| match s.try_borrow_mut() {
            Ok(mut scratch) => self.try_cast_with(&mut scratch, elements, ray, visit),
            Err(_) => self.try_cast_with(&mut LightScratch::default(), elements, ray, visit),
        })
    }

    /// The same query as [`Grid::cast_with`](crate::Grid::cast_with) (the same hits,
    /// keys and order) for a ray whose line passes through the light; `None`, with
    /// nothing visited, for any other ray.
    pub fn try_cast_with<E, F>(
        &self,
        scratch: &mut LightScratch,
        elements: &E,
        ray: &HalfLine,
        mut visit: F,
    ) -> Option<CastEnd>
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
    {
        debug_assert_eq!(
            elements.count(),
            self.count,
            "cast against the elements the buffer was built from"
        );
        let Some(w) = self.light_parameter(ray) else {
            scratch.stats.refused += 1;
            return None;
        };
        scratch.stats.rays += 1;
        scratch.queue.clear();
        scratch.behind.clear();
        let Some((_, t1)) = clip_to_box(ray, self.bounds.0, self.bounds.1) else {
            return Some(CastEnd::Exhausted);
        };
        let probe_ray = ProbeRay::new(HalfLine { t_max: t1, ..*ray });
        if w > 0.0 {
            self.probe_behind(scratch, elements, &probe_ray, w);
        }
        let end = self.walk_ahead(scratch, elements, &probe_ray, w, &mut visit);
        let end = if end.is_break() {
            end
        } else {
            release(scratch, elements, f64::INFINITY, &mut visit)
        };
        Some(match end {
            ControlFlow::Break(()) => CastEnd::Stopped,
            ControlFlow::Continue(()) => CastEnd::Exhausted,
        })
    }

    /// The list of the cell seen along `d` with `d`'s coordinates on its cube face
    /// (empty for a degenerate direction).
    #[inline]
    fn cell_list(&self, d: DVec3) -> (&[Entry], f32, f32) {
        let Some((f, u, v)) = CubeFace::of(d) else {
            return (&[], 0.0, 0.0);
        };
        let c = (f * self.side + cell_of(u, self.side)) * self.side + cell_of(v, self.side);
        let (a, b) = (self.offsets[c] as usize, self.offsets[c + 1] as usize);
        (&self.entries[a..b], u as f32, v as f32)
    }

    /// Probes the elements the ray meets behind the light (`w > 0`): those of the cell
    /// seen along `−dir` and of the wide list no farther than `w |dir|` (a hit there has
    /// `t ≤ w`).
    fn probe_behind<E: FatElements + ?Sized>(&self, scratch: &mut LightScratch, elements: &E, ray: &ProbeRay, w: f64) {
        let reach = w * ray.dir_len2.sqrt() * (1.0 + 4.0 * f64::EPSILON) + self.margin;
        let (cell, u, v) = self.cell_list(-ray.line.dir);
        for list in [cell, &self.wide[..]] {
            for x in list {
                if f64::from(x.near) > reach {
                    break;
                }
                scratch.stats.candidates += 1;
                if x.holds(u, v) {
                    scratch.behind.push(x.e);
                    probe(scratch, elements, x.e, ray);
                }
            }
        }
        scratch.behind.sort_unstable();
    }

    /// Probes the elements of `dir`'s cell and the wide list whose projection holds
    /// `dir`, in increasing distance, releasing before each the hits below its lower
    /// bound `w + near / |dir|`. Without a wide list (the usual case: a light outside
    /// every box and no element seen in more than [`LIGHT_BUFFER_WIDE_CELLS`] cells) the
    /// cell's list is read alone, as a slice.
    fn walk_ahead<E, F>(
        &self,
        scratch: &mut LightScratch,
        elements: &E,
        ray: &ProbeRay,
        w: f64,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
    {
        let (cell, u, v) = self.cell_list(ray.line.dir);
        let walk = Walk {
            ray,
            w,
            u,
            v,
            scale: self.scale,
        };
        if self.wide.is_empty() {
            walk.run(scratch, elements, cell.iter(), visit)
        } else {
            let merged = Merged {
                cell: cell.iter().peekable(),
                wide: self.wide.iter().peekable(),
            };
            walk.run(scratch, elements, merged, visit)
        }
    }
}

/// Probes one element, queueing a hit (in decreasing order: it is inserted after the
/// queued hits above it).
#[inline]
pub(super) fn probe<E: FatElements + ?Sized>(scratch: &mut LightScratch, elements: &E, e: u32, ray: &ProbeRay) {
    scratch.stats.probes += 1;
    if let Some(t) = elements.probe(e as usize, ray) {
        let hit = (t.to_bits(), e);
        let at = scratch.queue.iter().rposition(|&q| q > hit).map_or(0, |i| i + 1);
        scratch.queue.insert(at, hit);
    }
}

/// Hands the queued hits with a key below `limit` to the visitor, in increasing
/// `(key, index)`.
#[inline]
pub(super) fn release<E, F>(scratch: &mut LightScratch, elements: &E, limit: f64, visit: &mut F) -> ControlFlow<()>
where
    E: FatElements + ?Sized,
    F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
{
    while let Some(&(bits, e)) = scratch.queue.last() {
        let t = f64::from_bits(bits);
        if t >= limit {
            break;
        }
        scratch.queue.pop();
        scratch.stats.reported += 1;
        visit(RayHit {
            element: elements.element(e as usize),
            index: e,
            t,
        })?;
    }
    ControlFlow::Continue(())
}

/// The cells (per cube face, a rectangle of cell indices) listing a box relative to the
/// light, or the wide list when the box holds the light or would cover too many cells.
fn placement(lo: DVec3, hi: DVec3, side: usize) -> Placement {
    if lo.cmple(DVec3::ZERO).all() && hi.cmpge(DVec3::ZERO).all() || !(lo.is_finite() && hi.is_finite()) {
        return Placement::Wide;
    }
    let mut rects = Vec::new();
    let mut total = 0usize;
    for (f, face) in CubeFace::ALL.iter().enumerate() {
        let Some(rect @ [u0, u1, v0, v1]) = face.project(lo, hi) else {
            continue;
        };
        let r = [
            cell_of(u0, side),
            cell_of(u1, side),
            cell_of(v0, side),
            cell_of(v1, side),
        ];
        total += (r[1] - r[0] + 1) * (r[3] - r[2] + 1);
        if total > LIGHT_BUFFER_WIDE_CELLS {
            return Placement::Wide;
        }
        rects.push((f, rect, r));
    }
    Placement::Cells(rects)
}

/// The default side: [`CELLS_PER_ELEMENT_SIZE`] cells per median projected element
/// size, within [`MAX_CELLS_PER_ELEMENT`] cells per element in all.
fn default_side(boxes: &[(DVec3, DVec3)]) -> usize {
    let mut sizes: Vec<f64> = boxes
        .iter()
        .filter_map(|&(lo, hi)| {
            let c = 0.5 * (lo + hi);
            let (f, _, _) = CubeFace::of(c)?;
            let [u0, u1, v0, v1] = CubeFace::ALL[f].project(lo, hi)?;
            let s = (u1 - u0).max(v1 - v0);
            (s.is_finite() && s > 0.0).then_some(s)
        })
        .collect();
    if sizes.is_empty() {
        return 1;
    }
    let mid = sizes.len() / 2;
    let (_, &mut median, _) = sizes.select_nth_unstable_by(mid, f64::total_cmp);
    let by_size = (2.0 / median * CELLS_PER_ELEMENT_SIZE).ceil();
    let by_memory = ((MAX_CELLS_PER_ELEMENT * boxes.len()) as f64 / 6.0).sqrt().floor();
    by_size.min(by_memory).clamp(1.0, LIGHT_BUFFER_MAX_SIDE as f64) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::grid_build::Grid;
    use crate::grid::grid_sizing::GridSizing;
    use crate::grid::grid_traversal::CastScratch;
    use crate::grid::ray_sets::SplitMix64;
    use crate::grid::scene_elements::SceneElements;
    use crate::scene::spheres_over_floor;

    type Trace = Vec<(u32, u64)>;

    fn grid_trace(grid: &Grid, el: &SceneElements, ray: &HalfLine, stop_after: usize) -> Trace {
        let mut out = Vec::new();
        grid.cast_with(&mut CastScratch::new(), el, ray, |h| {
            out.push((h.index, h.t.to_bits()));
            if out.len() >= stop_after {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        out
    }

    fn light_trace(lb: &LightBuffer, el: &SceneElements, ray: &HalfLine, stop_after: usize) -> Option<Trace> {
        let mut out = Vec::new();
        lb.try_cast_with(&mut LightScratch::default(), el, ray, |h| {
            out.push((h.index, h.t.to_bits()));
            if out.len() >= stop_after {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })?;
        Some(out)
    }

    /// Rays from the light to vertices, to random points, through the light from behind
    /// it (as the skeleton's casts start, one window back) and stopped early: the light
    /// buffer gives the grid's hits, keys and order, for lights inside the scene's box
    /// too, at several sides.
    #[test]
    fn light_buffer_casts_are_the_grid_casts() {
        let scene = spheres_over_floor(2_000);
        let el = SceneElements::new(&scene, 1e-3 * scene.diagonal());
        let grid = Grid::build(&el, GridSizing::default());
        let (lo, hi) = scene.bbox();
        let mut rng = SplitMix64(11);
        let mut compared = 0;
        let lights = [
            light_above_box(lo, hi),
            0.5 * (lo + hi),
            rng.in_box(lo, hi),
            scene.vertices()[7],
        ];
        for (li, &light) in lights.iter().enumerate() {
            for side in [None, Some(1), Some(37)] {
                let lb = LightBuffer::build_with_side(&el, light, side);
                for k in 0..400 {
                    let target = if k % 2 == 0 {
                        scene.vertices()[(k * 7919) % scene.vertex_count()]
                    } else {
                        rng.in_box(lo, hi)
                    };
                    let dir = target - light;
                    let w = [0.0, 0.5, 3.0][k % 3];
                    let ray = HalfLine::new(light - dir * w, dir, if k % 5 == 0 { f64::INFINITY } else { 1.0 + w });
                    let stop = if k % 4 == 0 { 3 } else { usize::MAX };
                    let want = grid_trace(&grid, &el, &ray, stop);
                    let got = light_trace(&lb, &el, &ray, stop);
                    assert_eq!(got.as_ref(), Some(&want), "light {li}, side {side:?}, ray {k}: {ray:?}");
                    compared += want.len();
                }
            }
        }
        assert!(compared > 10_000, "{compared} hits compared");
    }

    fn light_above_box(lo: DVec3, hi: DVec3) -> DVec3 {
        let mut p = 0.5 * (lo + hi);
        p.y = hi.y + 0.5 * (hi - lo).length();
        p
    }

    /// A ray whose line misses the light is refused, with nothing visited.
    #[test]
    fn rays_off_the_light_are_refused() {
        let scene = spheres_over_floor(500);
        let el = SceneElements::new(&scene, 1e-3 * scene.diagonal());
        let (lo, hi) = scene.bbox();
        let light = light_above_box(lo, hi);
        let lb = LightBuffer::build(&el, light);
        let off = HalfLine::new(
            light + DVec3::new(1e-6, 0.0, 0.0) * scene.diagonal(),
            DVec3::NEG_Y,
            10.0,
        );
        let mut visited = 0;
        let end = lb.try_cast_with(&mut LightScratch::default(), &el, &off, |_| {
            visited += 1;
            ControlFlow::Continue(())
        });
        assert_eq!((end, visited), (None, 0));
        assert!(lb.can_cast(&HalfLine::new(light, DVec3::NEG_Y, 10.0)));
        assert!(!lb.can_cast(&HalfLine::new(light, DVec3::ZERO, 10.0)));
    }

    /// Lights that are not numbers, infinite or far beyond the scene, on a vertex, and
    /// degenerate rays: no panic; every ray answered gives the grid's hits.
    #[test]
    fn odd_lights_and_rays_do_not_panic() {
        let scene = spheres_over_floor(200);
        let el = SceneElements::new(&scene, 1e-3 * scene.diagonal());
        let grid = Grid::build(&el, GridSizing::default());
        let lights = [
            DVec3::splat(f64::NAN),
            DVec3::new(f64::INFINITY, 0.0, 0.0),
            DVec3::splat(1e300),
            DVec3::new(-1e-300, 1e-300, 0.0),
            scene.vertices()[0],
        ];
        for light in lights {
            let lb = LightBuffer::build(&el, light);
            let dirs = [
                scene.vertices()[3] - light,
                DVec3::ZERO,
                DVec3::new(f64::NAN, 1.0, 0.0),
                DVec3::new(0.0, -1.0, 0.0),
                DVec3::new(1e-300, -1e-300, 0.0),
            ];
            for dir in dirs {
                for t_max in [1.0, f64::INFINITY, 0.0] {
                    let ray = HalfLine::new(light, dir, t_max);
                    if let Some(got) = light_trace(&lb, &el, &ray, usize::MAX) {
                        assert_eq!(got, grid_trace(&grid, &el, &ray, usize::MAX), "{light} {ray:?}");
                    }
                }
            }
        }
    }

    /// The projected rectangle of a box holds the direction of every point of it that
    /// its face sees (sampled points of random boxes).
    #[test]
    fn projections_hold_the_directions_of_the_box_points() {
        let mut rng = SplitMix64(5);
        for _ in 0..2_000 {
            let c = rng.in_box(DVec3::splat(-2.0), DVec3::splat(2.0));
            let h = rng.in_box(DVec3::ZERO, DVec3::splat(1.5));
            let (lo, hi) = (c - h, c + h);
            if lo.cmple(DVec3::ZERO).all() && hi.cmpge(DVec3::ZERO).all() {
                continue;
            }
            for _ in 0..50 {
                let p = rng.in_box(lo, hi);
                let Some((f, u, v)) = CubeFace::of(p) else { continue };
                let Some([u0, u1, v0, v1]) = CubeFace::ALL[f].project(lo, hi) else {
                    panic!("face {f} sees {p} of [{lo}, {hi}] but projects nothing");
                };
                assert!(
                    u0 <= u && u <= u1 && v0 <= v && v <= v1,
                    "{p} ({u}, {v}) of [{lo}, {hi}] on face {f}"
                );
            }
        }
    }
}
