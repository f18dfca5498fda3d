//! The fat-ray traversal of the grid (report §7.1, "Simple Grid": "for the traversal
//! algorithm, we used the algorithm defined by [AW87] … going from one cell to another is
//! simply an increment or decrement of the cell's quantized coordinate").
//!
//! The cells hold the ε-inflated elements, so a *thin* ray walked by the Amanatides–Woo
//! 3D-DDA meets the cells of every element within ε of it. The hits are reported in
//! increasing key order ([`FatElements::probe`]) and lazily: found candidates wait in a
//! min-heap, and one is released only once the walk has entered a cell whose entry
//! parameter exceeds its key (plus a margin). By then every element with a smaller key
//! has been found: such an element's inflated region contains the ray point at its key,
//! whose cell has already been visited. A visitor can thus stop at the first blocker
//! without the rest of the ray being walked.
//!
//! Empty space is jumped over (`grid_skip`): in a brick of cells with no occupied
//! neighbour within `d − 1` bricks (`d ≥ 2`), the walk moves at once to the state in
//! which the cell-by-cell walk leaves that empty cube; an empty brick next to an
//! occupied one (`d = 1`) is left by the plain steps, without looking at its cells. The
//! cells it does not look at hold nothing, so the cells probed, the keys and the order
//! of the hits are those of the plain walk; the release merely happens at the next cell
//! looked at, with a larger limit.

use super::bounder::{CastEnd, FatElements, RayHit};
use super::box_overlap::ray_box_span;
use super::cell_entry::{CellEntry, QuantRay};
use super::fat_probe::{HalfLine, ProbeRay};
use super::grid_build::Grid;
use glam::DVec3;
use std::cell::RefCell;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::ops::ControlFlow;

/// The release margin, relative to the scale of the coordinates, divided by `|dir|` to
/// become a parameter: a candidate is released once the walk has entered a cell whose
/// entry exceeds its key by this much (2⁻³⁰ ≈ 9.3e-10, thousands of times the rounding of
/// the cell boundaries and far below the inflation slack of the elements).
pub const RELEASE_MARGIN_REL: f64 = 1.0 / (1u64 << 30) as f64;

/// The new elements of a cell probed as one batch ([`FatElements::probe_batch`]).
const FRESH_BATCH: usize = 64;

/// The references of a cell's list whose boxes are tested at a time, the kept ones
/// written without a branch.
const KEPT_CHUNK: usize = 64;

/// Counters of the casts done with one scratch (report §7.1 measurements).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CastStats {
    /// Casts.
    pub rays: u64,
    /// Cells entered by the walk (empty or not), not counting those jumped over.
    pub cells: u64,
    /// Jumps over empty bricks (`grid_skip`).
    pub skips: u64,
    /// Occupied cells entered.
    pub occupied: u64,
    /// Element references read in those cells.
    pub references: u64,
    /// Distinct elements probed (the precise ε-test).
    pub probes: u64,
    /// Probes that hit.
    pub hits: u64,
    /// Hits handed to the visitor.
    pub reported: u64,
}

/// Per-thread working memory of a cast: the mailbox of seen elements (per element the
/// number of the last cast that saw it), the heap and the counters.
#[derive(Debug)]
pub struct CastScratch {
    stamps: Vec<u32>,
    stamp: u32,
    /// The new elements of a cell, probed once all are found.
    fresh: [u32; FRESH_BATCH],
    /// The elements of a chunk of a cell's list whose boxes the line meets.
    kept: [u32; KEPT_CHUNK],
    heap: HitQueue,
    /// The counters, accumulated over the casts.
    pub stats: CastStats,
}

impl Default for CastScratch {
    fn default() -> Self {
        CastScratch {
            stamps: Vec::new(),
            stamp: 0,
            fresh: [0; FRESH_BATCH],
            kept: [0; KEPT_CHUNK],
            heap: BinaryHeap::new(),
            stats: CastStats::default(),
        }
    }
}

impl CastScratch {
    /// Empty scratch (sized on first use).
    #[must_use]
    pub fn new() -> CastScratch {
        CastScratch::default()
    }

    /// Starts a cast over `count` elements: a fresh stamp, an empty heap.
    fn begin(&mut self, count: usize) {
        if self.stamps.len() != count {
            self.stamps = vec![0; count];
            self.stamp = 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.stamps.fill(0);
            self.stamp = 1;
        }
        self.heap.clear();
        self.stats.rays += 1;
    }

    /// Marks element `e` seen; whether it was new. An index past the elements (which
    /// the grid never stores) counts as seen.
    #[inline(always)]
    fn mark_seen(&mut self, e: u32) -> bool {
        match self.stamps.get_mut(e as usize) {
            Some(s) => {
                let new = *s != self.stamp;
                *s = self.stamp;
                new
            }
            None => false,
        }
    }
}

thread_local! {
    static SCRATCH: RefCell<CastScratch> = RefCell::new(CastScratch::new());
}

/// The part `[t0, t1]` of the ray within the box, intersected with `[0, t_max]`.
#[inline]
#[must_use]
pub fn clip_to_box(ray: &HalfLine, lo: DVec3, hi: DVec3) -> Option<(f64, f64)> {
    let (t0, t1) = ray_box_span(ray.origin, ray.dir, lo, hi)?;
    let (t0, t1) = (t0.max(0.0), t1.min(ray.t_max));
    (t0 <= t1).then_some((t0, t1))
}

/// The state of the 3D-DDA: the cell, its code, and per axis the step, the number of
/// boundaries crossed and the parameters of the first crossing and between crossings.
struct Walk {
    q: [i64; 3],
    step: [i64; 3],
    crossed: [i64; 3],
    t_first: [f64; 3],
    t_delta: [f64; 3],
    t_next: [f64; 3],
    code: u64,
    /// The change of the code by a step along each axis (`±stride`, wrapping).
    code_step: [u64; 3],
    /// Per axis the cells of a brick less one (a mask of the low bits).
    brick_mask: [i64; 3],
    /// The index of the cell's brick in the skip field, kept up with the steps.
    brick: u64,
    /// The change of `brick` by a step into the next brick along each axis.
    brick_step: [u64; 3],
    /// Per axis the low bits of the coordinate of a cell entered from the previous
    /// brick (`0` going up, the mask going down, `−1`, never met, without steps).
    brick_entry: [i64; 3],
}

impl Walk {
    /// Makes along axis `b` every crossing that comes before `exit` in `(parameter,
    /// axis)` order, knowing that there are fewer than `span` of them: the first count
    /// `m` whose crossing does not come before, searched upwards (from the estimate
    /// `(t − t_first) / t_delta`, truncated, when the span is long; the search makes it
    /// exact).
    #[inline]
    fn catch_up(&mut self, b: usize, span: i64, (t, a): (f64, usize)) {
        let (first, delta) = (self.t_first[b], self.t_delta[b]);
        let before = |m: i64| {
            let tb = first + m as f64 * delta;
            tb < t || (tb == t && b < a)
        };
        let lo = self.crossed[b];
        let hi = lo + span - 1;
        let mut m = lo;
        if span > CATCH_UP_LINEAR {
            m = (((t - first) / delta) as i64).clamp(lo, hi);
            while m > lo && !before(m - 1) {
                m -= 1;
            }
        }
        while m < hi && before(m) {
            m += 1;
        }
        self.q[b] += self.step[b] * (m - lo);
        self.crossed[b] = m;
        self.t_next[b] = first + m as f64 * delta;
    }

    /// The parameter of the crossing along axis `a` after `m` of them (`t_first` for the
    /// first; [`Grid::start`] keeps `t_delta` finite, so that `m = 0` gives `t_first`).
    #[inline]
    fn crossing(&self, a: usize, m: i64) -> f64 {
        self.t_first[a] + m as f64 * self.t_delta[a]
    }
}

/// [`Walk::catch_up`] searches a span of at most this many crossings linearly.
const CATCH_UP_LINEAR: i64 = 6;

/// The outcome of [`Grid::skip_box`].
enum Skip {
    /// The walk stands in the cell after the empty cube, entered at this parameter.
    To(f64),
    /// The walk ends in the cube (past `t1` or out of the grid).
    End,
    /// A parameter is not a number: take one plain step instead.
    Step,
}

impl Grid {
    /// Casts the half-line `origin + t dir`, `0 ≤ t ≤ t_max` (`t_max` may be `+∞`)
    /// against `elements` (those the grid was built from), calling `visit` with every
    /// element within ε of it in increasing `(t, index)` until it breaks. Uses a
    /// per-thread scratch (or a fresh one when called from inside a visitor).
    pub fn cast<E, F>(&self, elements: &E, origin: DVec3, dir: DVec3, t_max: f64, visit: F) -> CastEnd
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
    {
        let ray = HalfLine::new(origin, dir, t_max);
        SCRATCH.with(|s| match s.try_borrow_mut() {
            Ok(mut scratch) => self.cast_with(&mut scratch, elements, &ray, visit),
            Err(_) => self.cast_with(&mut CastScratch::new(), elements, &ray, visit),
        })
    }

    /// [`Grid::cast`] with an explicit scratch (and its counters).
    pub fn cast_with<E, F>(&self, scratch: &mut CastScratch, elements: &E, ray: &HalfLine, mut visit: F) -> CastEnd
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
    {
        debug_assert_eq!(
            elements.count(),
            self.count,
            "cast against the elements the grid was built from"
        );
        scratch.begin(self.count);
        let Some((t0, t1)) = clip_to_box(ray, self.bounds.0, self.bounds.1) else {
            return CastEnd::Exhausted;
        };
        let probe_ray = ProbeRay::new(HalfLine { t_max: t1, ..*ray });
        let quant = self.cells.quant_ray(&probe_ray);
        let margin = RELEASE_MARGIN_REL * self.scale / ray.dir.length();
        let mut walk = self.start(ray, t0);
        let mut t_cell = t0;
        let (mut cells, mut skips) = (0u64, 0u64);
        loop {
            if !scratch.heap.is_empty()
                && release(
                    &mut scratch.heap,
                    &mut scratch.stats.reported,
                    elements,
                    t_cell - margin,
                    &mut visit,
                )
                .is_break()
            {
                scratch.stats.cells += cells;
                scratch.stats.skips += skips;
                return CastEnd::Stopped;
            }
            let distance = self.brick_distance(&walk);
            let next = if distance == 0 {
                cells += 1;
                let list = self.cells.cell_entries(walk.code);
                if !list.is_empty() {
                    self.gather(scratch, elements, list, &probe_ray, quant.as_ref());
                }
                self.advance(&mut walk, t1)
            } else {
                skips += 1;
                self.jump(&mut walk, distance, t1)
            };
            let Some(t) = next else {
                break;
            };
            t_cell = t;
        }
        scratch.stats.cells += cells;
        scratch.stats.skips += skips;
        match release(
            &mut scratch.heap,
            &mut scratch.stats.reported,
            elements,
            f64::INFINITY,
            &mut visit,
        ) {
            ControlFlow::Break(()) => CastEnd::Stopped,
            ControlFlow::Continue(()) => CastEnd::Exhausted,
        }
    }

    /// The walk's first cell (containing the ray point at `t0`) and crossing parameters:
    /// the `n`-th boundary crossed along axis `a` is at `t_first[a] + n · t_delta[a]`,
    /// the parameter of the plane `lo + (q ± …) · cell` (no accumulated rounding).
    fn start(&self, ray: &HalfLine, t0: f64) -> Walk {
        let p = ray.at(t0);
        let f = (p - self.lo) * self.inv_cell;
        let q = [0, 1, 2].map(|a| floor_i64(f[a]).clamp(0, self.dims[a] - 1));
        let mut walk = Walk {
            q,
            step: [0; 3],
            crossed: [0; 3],
            t_first: [f64::INFINITY; 3],
            t_delta: [0.0; 3],
            t_next: [f64::INFINITY; 3],
            code: (0..3).map(|a| q[a] as u64 * self.strides[a]).sum(),
            code_step: [0; 3],
            brick_mask: self.brick_shift.map(|s| (1i64 << s) - 1),
            brick: self.brick_of(&q),
            brick_step: [0; 3],
            brick_entry: [-1; 3],
        };
        for (a, &qa) in q.iter().enumerate() {
            let u = ray.dir[a];
            if u == 0.0 {
                continue;
            }
            let inv = 1.0 / u;
            let t_delta = self.cell[a] * inv.abs();
            if !t_delta.is_finite() {
                // A component so small that `1/u` overflows: its crossing parameters
                // would be infinite or NaN; the line is taken as parallel to the
                // axis's planes.
                continue;
            }
            let (step, boundary) = if u > 0.0 { (1, qa + 1) } else { (-1, qa) };
            walk.step[a] = step;
            walk.code_step[a] = if step > 0 {
                self.strides[a]
            } else {
                self.strides[a].wrapping_neg()
            };
            walk.brick_step[a] = if step > 0 {
                self.brick_strides[a]
            } else {
                self.brick_strides[a].wrapping_neg()
            };
            walk.brick_entry[a] = if step > 0 { 0 } else { walk.brick_mask[a] };
            walk.t_first[a] = (self.lo[a] + boundary as f64 * self.cell[a] - ray.origin[a]) * inv;
            walk.t_delta[a] = t_delta;
            walk.t_next[a] = walk.t_first[a];
        }
        walk
    }

    /// The index in the skip field of the brick of cell `q`.
    #[inline]
    fn brick_of(&self, q: &[i64; 3]) -> u64 {
        (0..3)
            .map(|a| ((q[a] as u64) >> self.brick_shift[a]) * self.brick_strides[a])
            .sum::<u64>()
    }

    /// The skip distance of the brick of the walk's cell (`grid_skip`): `0` when the
    /// brick holds an occupied cell.
    #[inline(always)]
    fn brick_distance(&self, walk: &Walk) -> u8 {
        self.brick_skip[walk.brick as usize]
    }

    /// Leaves the walk's cell, whose brick has skip distance `distance`: one step
    /// ([`Grid::advance`]), or for an empty brick the jump over the empty cube around it
    /// ([`Grid::skip_box`]); the entry parameter of the next cell, or `None` at the end.
    #[cfg(test)]
    fn leave(&self, walk: &mut Walk, distance: u8, t1: f64) -> Option<f64> {
        if distance == 0 {
            return self.advance(walk, t1);
        }
        self.jump(walk, distance, t1)
    }

    /// Leaves an empty brick (`distance ≥ 1`): by plain steps when its neighbours may
    /// be occupied (`distance = 1`, [`Grid::exit_brick_stepwise`]), else by the jump of
    /// [`Grid::skip_box`] out of the empty cube around it; the entry parameter of the next cell, or `None` at the end.
    #[inline(always)]
    fn jump(&self, walk: &mut Walk, distance: u8, t1: f64) -> Option<f64> {
        if distance == 1 {
            return self.exit_brick_stepwise(walk, t1);
        }
        match self.skip_box(walk, distance, t1) {
            Skip::To(t) => Some(t),
            Skip::End => None,
            Skip::Step => self.advance(walk, t1),
        }
    }

    /// Jumps over the empty cube of bricks of radius `distance − 1` around the walk's
    /// brick: to the state the cell-by-cell walk reaches when it leaves the cube (the
    /// cells in between are empty). The walk's crossings, merged in increasing
    /// `(parameter, axis)`, are those of [`Grid::advance`]; the one leaving the cube is
    /// the least over the axes of the crossing that leaves its side, and every other
    /// axis has made the crossings before it, found by a search from an estimate
    /// with the very parameters [`Grid::advance`] computes.
    #[inline(never)]
    fn skip_box(&self, walk: &mut Walk, distance: u8, t1: f64) -> Skip {
        let r = i64::from(distance) - 1;
        // Per axis the crossings left in the cube, and the parameter of the one leaving
        // it (none for an axis without steps).
        let mut span = [0i64; 3];
        let mut exit = [f64::INFINITY; 3];
        for i in 0..3 {
            let (q, s) = (walk.q[i], self.brick_shift[i]);
            let b = q >> s;
            span[i] = match walk.step[i] {
                1 => ((b + r + 1) << s).min(self.dims[i]) - q,
                -1 => q - ((b - r) << s).max(0) + 1,
                _ => continue,
            };
            exit[i] = walk.crossing(i, walk.crossed[i] + span[i] - 1);
        }
        if exit.iter().any(|t| t.is_nan()) {
            return Skip::Step;
        }
        // The least `(parameter, axis)`; an axis without steps comes first only when no
        // crossing is finite.
        let a = next_axis(&exit);
        let t = exit[a];
        if t > t1 || walk.step[a] == 0 {
            return Skip::End;
        }
        let qa = walk.q[a] + walk.step[a] * span[a];
        if qa < 0 || qa >= self.dims[a] {
            return Skip::End;
        }
        for (b, &span_b) in span.iter().enumerate() {
            if b != a && span_b > 1 {
                walk.catch_up(b, span_b, (t, a));
            }
        }
        walk.q[a] = qa;
        walk.crossed[a] += span[a];
        walk.t_next[a] = walk.crossing(a, walk.crossed[a]);
        walk.code = (0..3).map(|i| walk.q[i] as u64 * self.strides[i]).sum();
        walk.brick = self.brick_of(&walk.q);
        Skip::To(t)
    }

    /// Leaves the walk's brick, empty, by the plain steps of [`Grid::advance`] (so
    /// through the very same states), without looking at the cells on the way: the walk
    /// stops in the first cell outside the brick; its entry parameter, or `None` when
    /// the walk ends first (past `t1` or out of the grid, as [`Grid::advance`] would).
    #[inline(always)]
    fn exit_brick_stepwise(&self, walk: &mut Walk, t1: f64) -> Option<f64> {
        // Per axis the coordinate just past the brick in the walk's direction: the
        // brick's last coordinate plus one, or its first minus one (bricks tile the grid,
        // so that coordinate is at most one past the grid). An axis without steps is
        // never stepped along.
        let mut exit = [0i64; 3];
        for (i, e) in exit.iter_mut().enumerate() {
            let flip = walk.step[i] >> 1;
            *e = (((walk.q[i] ^ flip) | walk.brick_mask[i]) ^ flip) + walk.step[i];
        }
        loop {
            let a = next_axis(&walk.t_next);
            let t = walk.t_next[a];
            // An axis without steps comes first only when no crossing is finite: the
            // plain walk would stand still; this one ends.
            if t > t1 || walk.step[a] == 0 {
                return None;
            }
            walk.q[a] += walk.step[a];
            walk.crossed[a] += 1;
            walk.t_next[a] = walk.crossing(a, walk.crossed[a]);
            if walk.q[a] == exit[a] {
                if walk.q[a] < 0 || walk.q[a] >= self.dims[a] {
                    return None;
                }
                walk.code = (0..3).map(|i| walk.q[i] as u64 * self.strides[i]).sum();
                walk.brick = walk.brick.wrapping_add(walk.brick_step[a]);
                return Some(t);
            }
        }
    }

    /// Steps into the next cell; its entry parameter, or `None` past `t1` or the grid.
    #[inline(always)]
    fn advance(&self, walk: &mut Walk, t1: f64) -> Option<f64> {
        let a = next_axis(&walk.t_next);
        let t = walk.t_next[a];
        // An axis without steps comes first only when no crossing is finite (every
        // component of the direction zero or so small that its crossings overflow):
        // the walk would stand still in its cell, and with an unbounded ray (`t1`
        // infinite) never end.
        if t > t1 || walk.step[a] == 0 {
            return None;
        }
        let q = walk.q[a] + walk.step[a];
        if q < 0 || q >= self.dims[a] {
            return None;
        }
        walk.q[a] = q;
        walk.code = walk.code.wrapping_add(walk.code_step[a]);
        if q & walk.brick_mask[a] == walk.brick_entry[a] {
            walk.brick = walk.brick.wrapping_add(walk.brick_step[a]);
        }
        walk.crossed[a] += 1;
        walk.t_next[a] = walk.crossing(a, walk.crossed[a]);
        Some(t)
    }

    /// Probes the not yet seen elements of an occupied cell's `list`, queueing the hits:
    /// the new elements (through the mailbox) whose box the ray's line meets, then their
    /// probes as one batch. The box test, on the entry's quantized box widened by the
    /// bound of the rounding of the line's frame ([`CellEntry::line_meets`]), rejects
    /// only elements that have no hit on the ray, in any cell, so the elements probed
    /// that hit, the cells they are probed in and the order of the releases are
    /// unchanged; it is made when `quant`, the line in the boxes' frame, is given
    /// ([`CellFrame::ray`](super::cell_entry::CellFrame::ray): lines without a zero or
    /// overflowing direction component, [`ProbeRay::is_regular`], from within some 2²³
    /// grid extents; the others probe every new element, as before). The list is read
    /// in chunks: each reference written to the chunk's buffer and kept by the box
    /// test's outcome, then each kept element to the batch and kept by the mailbox's,
    /// without a branch on either (both are unpredictable). Inlined
    /// into the walk, with the batch's loop, so that the set-up of the probes (the
    /// ray's numbers as the tests use them) is made once per cast rather than once per
    /// occupied cell (15,650 to 15,060 instructions per random line).
    #[inline(always)]
    fn gather<E: FatElements + ?Sized>(
        &self,
        scratch: &mut CastScratch,
        elements: &E,
        list: &[CellEntry],
        ray: &ProbeRay,
        quant: Option<&QuantRay>,
    ) {
        scratch.stats.occupied += 1;
        scratch.stats.references += list.len() as u64;
        let (filter, line) = match quant {
            Some(q) => (true, *q),
            None => (false, QuantRay::default()),
        };
        let mut n = 0;
        for chunk in list.chunks(KEPT_CHUNK) {
            let mut m = 0;
            for b in chunk {
                scratch.kept[m] = b.e;
                m += usize::from(!filter || b.line_meets(&line));
            }
            if n + m > FRESH_BATCH {
                self.probe_fresh_early(scratch, elements, n, ray);
                n = 0;
            }
            for i in 0..m {
                let e = scratch.kept[i];
                scratch.fresh[n] = e;
                n += usize::from(scratch.mark_seen(e));
            }
        }
        self.probe_fresh(scratch, elements, n, ray);
    }

    /// [`Grid::probe_fresh`] before the batch could overflow (for the rare cell with
    /// more new elements than a batch holds: out of line, so that the gathering stays
    /// short).
    #[cold]
    #[inline(never)]
    fn probe_fresh_early<E: FatElements + ?Sized>(
        &self,
        scratch: &mut CastScratch,
        elements: &E,
        n: usize,
        ray: &ProbeRay,
    ) {
        self.probe_fresh(scratch, elements, n, ray);
    }

    /// Probes the first `n` elements of the scratch's batch, queueing the hits.
    #[inline(always)]
    fn probe_fresh<E: FatElements + ?Sized>(&self, scratch: &mut CastScratch, elements: &E, n: usize, ray: &ProbeRay) {
        scratch.stats.probes += n as u64;
        let (heap, hits) = (&mut scratch.heap, &mut scratch.stats.hits);
        elements.probe_batch(&scratch.fresh[..n], ray, &mut |e, t| {
            *hits += 1;
            heap.push(Reverse((t.to_bits(), e)));
        });
    }
}

/// The axis of the walk's next crossing: the least parameter, ties to the lower axis.
#[inline(always)]
fn next_axis(tn: &[f64; 3]) -> usize {
    if tn[0] <= tn[1] {
        if tn[0] <= tn[2] { 0 } else { 2 }
    } else if tn[1] <= tn[2] {
        1
    } else {
        2
    }
}

/// `x.floor() as i64` without the library call (`as` truncates toward zero and
/// saturates; NaN gives 0 either way).
#[inline]
#[must_use]
pub(crate) fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_sub(i64::from((t as f64) > x))
}

/// The queue of found hits, keyed by the bits of their (non-negative) key, then index.
pub(crate) type HitQueue = BinaryHeap<Reverse<(u64, u32)>>;

/// Hands the queued hits with a key below `limit` to the visitor, in order, counting
/// them in `reported` (shared by the grid walk and the BVH baseline).
#[inline]
pub(crate) fn release<E, F>(
    queue: &mut HitQueue,
    reported: &mut u64,
    elements: &E,
    limit: f64,
    visit: &mut F,
) -> ControlFlow<()>
where
    E: FatElements + ?Sized,
    F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
{
    while let Some(&Reverse((bits, e))) = queue.peek() {
        let t = f64::from_bits(bits);
        if t >= limit {
            break;
        }
        queue.pop();
        *reported += 1;
        visit(RayHit {
            element: elements.element(e as usize),
            index: e,
            t,
        })?;
    }
    ControlFlow::Continue(())
}

#[cfg(test)]
impl Grid {
    /// The cells of non-empty bricks that the walk enters, with their entry parameters,
    /// with or without the skipping of empty bricks.
    fn walk_trace(&self, ray: &HalfLine, skipping: bool) -> Vec<(u64, [i64; 3], u64)> {
        let Some((t0, t1)) = clip_to_box(ray, self.bounds.0, self.bounds.1) else {
            return Vec::new();
        };
        let mut walk = self.start(ray, t0);
        let (mut t, mut out) = (t0, Vec::new());
        loop {
            assert_eq!(walk.brick, self.brick_of(&walk.q), "the brick kept up with the steps");
            let distance = self.brick_distance(&walk);
            if distance == 0 {
                out.push((walk.code, walk.q, t.to_bits()));
            }
            let Some(next) = self.leave(&mut walk, if skipping { distance } else { 0 }, t1) else {
                break;
            };
            t = next;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::floor_i64;
    use crate::grid::bounder::Bounder;
    use crate::grid::box_overlap::boxes_overlap;
    use crate::grid::fat_probe::HalfLine;
    use crate::grid::grid_build::Grid;
    use crate::grid::grid_sizing::GridSizing;
    use crate::grid::ray_sets::SplitMix64;
    use glam::DVec3;

    /// Boxes as elements.
    struct Boxes(Vec<(DVec3, DVec3)>);

    impl Bounder for Boxes {
        fn count(&self) -> usize {
            self.0.len()
        }

        fn bbox(&self, i: usize) -> (DVec3, DVec3) {
            self.0[i]
        }

        fn intersects_box(&self, i: usize, lo: DVec3, hi: DVec3) -> bool {
            boxes_overlap(self.0[i].0, self.0[i].1, lo, hi)
        }
    }

    /// The walk that jumps over empty bricks (plain steps out of a brick of distance 1,
    /// the jump out of the empty cube around a farther one) enters exactly the cells of
    /// non-empty bricks that the cell-by-cell walk enters, in the same order and at the
    /// same parameters, on rays of every kind (axis-parallel ones, sources inside the
    /// grid, through the clusters and the space between them).
    #[test]
    fn skipping_enters_the_cells_of_the_plain_walk() {
        let nonempty = skipping_against_plain_walk(GridSizing::Bits(18), 7);
        assert!(nonempty > 1000, "{nonempty} rays met a non-empty brick");
    }

    /// [`skipping_enters_the_cells_of_the_plain_walk`] on coarse grids, a few bricks
    /// wide (7 bits: 2×1×1 bricks, 9 and 12 bits: 2 and 4 per axis), where most jumps
    /// and brick exits end at the grid's faces.
    #[test]
    fn skipping_enters_the_cells_of_the_plain_walk_on_coarse_grids() {
        for (bits, seed) in [(7, 11), (9, 12), (12, 13)] {
            let nonempty = skipping_against_plain_walk(GridSizing::Bits(bits), seed);
            assert!(nonempty > 1000, "{bits} bits: {nonempty} rays met a non-empty brick");
        }
    }

    /// Compares the two walks on 3000 rays through clusters of small boxes; the number of
    /// rays that met a non-empty brick.
    fn skipping_against_plain_walk(sizing: GridSizing, seed: u64) -> usize {
        let mut rng = SplitMix64(seed);
        let (lo, hi) = (DVec3::splat(-1.0), DVec3::splat(1.0));
        let mut boxes = Vec::new();
        for _ in 0..6 {
            let centre = rng.in_box(lo * 0.8, hi * 0.8);
            for _ in 0..40 {
                let c = centre + (rng.in_box(lo, hi) * 0.15);
                boxes.push((c - DVec3::splat(0.01), c + DVec3::splat(0.01)));
            }
        }
        boxes.push((lo, lo + DVec3::splat(0.01)));
        boxes.push((hi - DVec3::splat(0.01), hi));
        let targets: Vec<DVec3> = boxes.iter().map(|b| 0.5 * (b.0 + b.1)).collect();
        let grid = Grid::build(&Boxes(boxes), sizing);
        let mut nonempty = 0;
        for i in 0..3000 {
            let a = rng.in_box(lo * 1.5, hi * 1.5);
            let mut dir = if i % 2 == 0 {
                targets[i % targets.len()] - a
            } else {
                rng.in_box(lo, hi)
            };
            for axis in 0..3 {
                if i % 2 == 1 && (i / 2 + axis) % 4 == 0 {
                    dir[axis] = 0.0;
                }
            }
            let ray = HalfLine::new(a, dir, 0.5 + rng.next_f64() * 1.5);
            let plain = grid.walk_trace(&ray, false);
            assert_eq!(grid.walk_trace(&ray, true), plain, "{sizing:?}, ray {i}: {ray:?}");
            nonempty += usize::from(!plain.is_empty());
        }
        nonempty
    }

    /// A ray whose direction has no component large enough to cross a cell (a
    /// subnormal one: `1/u` overflows) stays in its first cell; walked without bound
    /// (`t_max` infinite) it enters that cell and ends. It walked in place forever
    /// before (`epsvis campaign --cases 100 --seed 21`: a point light a subnormal
    /// distance from a scene vertex, the ray to that vertex).
    #[test]
    fn a_ray_too_short_to_cross_a_cell_ends_in_its_first_cell() {
        let boxes = Boxes(vec![
            (DVec3::splat(-1.0), DVec3::splat(-0.9)),
            (DVec3::splat(0.9), DVec3::splat(1.0)),
        ]);
        let grid = Grid::build(&boxes, GridSizing::Bits(12));
        for dir in [DVec3::new(0.0, 0.0, 6.3e-322), DVec3::new(-5e-324, 0.0, 6.3e-322)] {
            let ray = HalfLine::new(DVec3::splat(-0.95), dir, f64::INFINITY);
            for skipping in [false, true] {
                assert_eq!(grid.walk_trace(&ray, skipping).len(), 1, "{dir:?}");
            }
        }
    }

    #[test]
    fn floor_i64_is_the_library_floor() {
        let xs = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            2.7,
            -2.7,
            1e-300,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
            9.3e18,
            -9.3e18,
            1e30,
            -1e30,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MAX,
            f64::MIN,
        ];
        for x in xs {
            assert_eq!(floor_i64(x), x.floor() as i64, "{x}");
        }
    }
}
