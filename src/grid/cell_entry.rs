//! The references of the hollow array's cell lists (report §7.1, "Simple Grid") as the
//! walk reads them: each element with its inflated box quantized to 16 bits per
//! coordinate in a frame over the grid's box ([`CellFrame`]), rounded outward, so that
//! the walk rejects an element whose box the ray's line misses from the list itself,
//! read in sequence, without reading the element's records elsewhere in memory.
//!
//! The line is transformed once per cast into the frame ([`CellFrame::ray`]); the
//! rounding of that transformation and of the slab test is covered by widening every
//! quantized box by [`QUANT_MARGIN`] quanta, and a cast whose error bound exceeds that
//! margin (an origin very far from the grid) makes no box test.

use super::fat_probe::ProbeRay;
use glam::DVec3;

/// The quanta of a frame's axis: its coordinates `0..=QUANT_MAX` are `u16`s.
const QUANT_MAX: f64 = 65_535.0;

/// The margin, in quanta, by which every quantized box is widened beyond the element's
/// box, on each side. It must exceed the per-cast error bound of [`CellFrame::ray`]
/// (some `2⁻³¹` quanta for a line through the grid from a few grid diagonals away), and
/// it costs a box at most that much in tightness; `2⁻¹⁰` leaves the filter on for
/// origins up to some `2²³` grid extents away. A power of two, so that the corners
/// `L + (q ± μ) s` of the construction are exact.
pub(crate) const QUANT_MARGIN: f64 = 1.0 / 1024.0;

/// A bound on the unit roundoff of `f64` used in the per-cast error bound: `2⁻⁵²`, twice
/// the true `2⁻⁵³`, which also covers the few roundings of evaluating the bound itself.
const ROUNDOFF: f64 = f64::EPSILON;

/// An absolute slack, in quanta, for the underflows of the transformation and of the
/// slab products (each at most `2⁻¹⁰⁷⁴` in `t`, times `|dir|` in quanta at most `2⁹⁰⁰`:
/// below `2⁻¹⁷⁴`), generously rounded up.
const UNDERFLOW_SLACK: f64 = 1.0 / (1u128 << 100) as f64;

/// The largest magnitude of the quantized origin for which the filter is used: with
/// [`QUANT_MARGIN`] it is never reached by the error bound first, and it keeps the slab
/// numerators below `2⁴¹` (no overflow with [`INV_BOUND`]).
const ORIGIN_BOUND: f64 = (1u64 << 40) as f64;

/// The range `[1/INV_BOUND, INV_BOUND]` of the quantized reciprocal direction's
/// components for which the filter is used: the scaling by the step is then exact and
/// no slab product overflows (`2⁴¹ · 2⁹⁰⁰`).
const INV_BOUND: f64 = f64::from_bits((1023 + 900) << 52);

/// The largest `|L / s|` of a frame: the corners `L + (q ± μ) s`, multiples of `μ s`
/// with `|L / (μ s)| + 2¹⁶ / μ < 2⁵³`, are then exact.
const FRAME_ORIGIN_STEPS: f64 = (1u64 << 40) as f64;

/// The range `[1/STEP_BOUND, STEP_BOUND]` of a frame's steps (so that `μ s`, `1 / s`
/// and the scalings by them stay normal).
const STEP_BOUND: f64 = f64::from_bits((1023 + 1000) << 52);

/// The power of two not above the positive finite `x`.
fn pow2_floor(x: f64) -> f64 {
    f64::from_bits(x.to_bits() & 0xFFF0_0000_0000_0000)
}

/// The quantized frame of a grid's box: along each axis the coordinate `x` is
/// `(x − L) / s`, `L` a multiple of the power of two `s`, the box's `[lo, hi]` within
/// `[L + μ s, L + (65,535 − μ) s]` (`μ` = [`QUANT_MARGIN`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct CellFrame {
    origin: DVec3,
    step: DVec3,
    inv_step: DVec3,
    /// `max(|lo|, |hi|) / s` of the grid's box, per axis: the largest magnitude, in
    /// quanta, of a point in it.
    reach: DVec3,
}

/// A line in a [`CellFrame`]: its origin and reciprocal direction there.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct QuantRay {
    origin: DVec3,
    inv: DVec3,
}

/// One axis of a frame over `[lo, hi]`: `(L, s)`, the least power of two `s` that fits.
fn axis_frame(lo: f64, hi: f64) -> Option<(f64, f64)> {
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return None;
    }
    let start = ((hi - lo) / QUANT_MAX).max(lo.abs().max(hi.abs()) / FRAME_ORIGIN_STEPS);
    let mut s = pow2_floor(start.max(1.0 / STEP_BOUND));
    while s <= STEP_BOUND {
        let l = (lo / s).floor() * s - s;
        if (l / s).abs() <= FRAME_ORIGIN_STEPS && l + QUANT_MARGIN * s <= lo && hi <= l + (QUANT_MAX - QUANT_MARGIN) * s
        {
            return Some((l, s));
        }
        s *= 2.0;
    }
    None
}

impl CellFrame {
    /// The frame of the box `[lo, hi]` (the grid's), if its coordinates allow one.
    pub(crate) fn new(lo: DVec3, hi: DVec3) -> Option<CellFrame> {
        let (x, y, z) = (
            axis_frame(lo.x, hi.x)?,
            axis_frame(lo.y, hi.y)?,
            axis_frame(lo.z, hi.z)?,
        );
        let step = DVec3::new(x.1, y.1, z.1);
        Some(CellFrame {
            origin: DVec3::new(x.0, y.0, z.0),
            step,
            inv_step: DVec3::ONE / step,
            reach: lo.abs().max(hi.abs()) / step,
        })
    }

    /// The quantized box of `[lo, hi]` (inside the frame's box), widened by
    /// [`QUANT_MARGIN`]: the largest `q` with `L + (q + μ) s ≤ lo` and the least `r`
    /// with `L + (r − μ) s ≥ hi`, each checked in exact arithmetic; `None` for a box that
    /// does not fit.
    fn quantize(&self, lo: DVec3, hi: DVec3) -> Option<([u16; 3], [u16; 3])> {
        let (mut qlo, mut qhi) = ([0u16; 3], [0u16; 3]);
        for a in 0..3 {
            let (l, s) = (self.origin[a], self.step[a]);
            if !(lo[a].is_finite() && hi[a].is_finite()) {
                return None;
            }
            let mut q = ((lo[a] - l) * self.inv_step[a] - QUANT_MARGIN).floor();
            while q >= 0.0 && l + (q + QUANT_MARGIN) * s > lo[a] {
                q -= 1.0;
            }
            let mut r = ((hi[a] - l) * self.inv_step[a] + QUANT_MARGIN).ceil();
            while r <= QUANT_MAX && l + (r - QUANT_MARGIN) * s < hi[a] {
                r += 1.0;
            }
            if !(q >= 0.0 && r <= QUANT_MAX && q <= r) {
                return None;
            }
            (qlo[a], qhi[a]) = (q as u16, r as u16);
        }
        Some((qlo, qhi))
    }

    /// The line of `ray` in the frame, for the box test of [`CellEntry::line_meets`];
    /// `None` when the test may not be made: a ray that is not
    /// [`ProbeRay::is_regular`], or whose error bound (below) exceeds [`QUANT_MARGIN`].
    ///
    /// The bound, per axis, in quanta, `u = 2⁻⁵³` (each term derived for the line of an
    /// element with a hit, or kept by the `f64` slab test of its own box
    /// [`ray_box_meets_inv`](super::box_overlap::ray_box_meets_inv), a quantized box
    /// `[Q, R]` widened by `μ`, and `ξ` the exact coordinates in the frame):
    ///
    /// * the line passes within `3.01 u (S + |o|)` of the element's box, `S` the grid box's
    ///   largest coordinate magnitude: a key's point `o + t d`, computed, lies in it, two
    ///   roundings of at most `u (|o| + 2 |t d|)` off the line; the `f64` slab test's
    ///   parameters carry a relative error of `3.01 u` (difference, reciprocal,
    ///   product), at most `3.01 u |c − o|` along each axis at the accepted parameter;
    /// * the origin's transformation, `(o − L) · s⁻¹` (the scaling exact), is off by
    ///   `u |ξ(o)|`;
    /// * each slab parameter `((Q − o′) · inv′)` (`inv′ = inv · s` exact) carries the
    ///   difference's rounding and a relative `2.01 u` (reciprocal and product), which,
    ///   moved back to the numerator `Q − ξ(o)` bounded by `2¹⁶ + |ξ(o)|`, is at most
    ///   `u (4.02 |ξ(o)| + 3.02 · 2¹⁶)` in quanta;
    ///
    /// plus [`UNDERFLOW_SLACK`]. If the sum is at most `μ`, the line meets the exact
    /// quantized box shrunk by what the test's rounding can lose, so each axis' computed
    /// entry is at most, and its exit at least, a parameter where the line is inside the
    /// (shrunk) box, and the test keeps it. Evaluated with [`ROUNDOFF`] `= 2u`, the
    /// coefficients `2 (S + |o|) / s + 3 |o′| + 2 · 2¹⁶` cover those above.
    #[inline]
    pub(crate) fn ray(&self, ray: &ProbeRay) -> Option<QuantRay> {
        if !ray.is_regular() {
            return None;
        }
        let o = ray.line.origin;
        let origin = (o - self.origin) * self.inv_step;
        let inv = ray.inv_dir * self.step;
        let bound = ROUNDOFF * (2.0 * (self.reach + o.abs() * self.inv_step) + 3.0 * origin.abs() + 2.0 * 65_536.0)
            + DVec3::splat(UNDERFLOW_SLACK);
        let ok = origin.abs().cmple(DVec3::splat(ORIGIN_BOUND)).all()
            && inv.abs().cmple(DVec3::splat(INV_BOUND)).all()
            && inv.abs().cmpge(DVec3::splat(1.0 / INV_BOUND)).all()
            && bound.cmple(DVec3::splat(QUANT_MARGIN)).all();
        ok.then_some(QuantRay { origin, inv })
    }
}

/// One reference of a cell's list as the walk reads it: the element and its box
/// quantized in the grid's [`CellFrame`] (16 bytes; 28 with `f32` corners), so that the
/// walk rejects an element whose box the ray's line misses from the list itself, read
/// in sequence, without reading the element's records (on the bunny's random lines,
/// 54.3 elements probed per line become 11.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct CellEntry {
    lo: [u16; 3],
    hi: [u16; 3],
    /// The element.
    pub(crate) e: u32,
}

impl CellEntry {
    /// Element `e` with the box `[lo, hi]` quantized outward in `frame`; `None` when the
    /// box does not fit the frame (or holds a NaN or an infinite corner).
    pub(crate) fn quantized(frame: &CellFrame, e: u32, lo: DVec3, hi: DVec3) -> Option<CellEntry> {
        let (lo, hi) = frame.quantize(lo, hi)?;
        Some(CellEntry { lo, hi, e })
    }

    /// Element `e` with the whole frame as its box (when the grid has no frame: the
    /// walk then makes no box test).
    pub(crate) fn unbounded(e: u32) -> CellEntry {
        CellEntry {
            lo: [0; 3],
            hi: [u16::MAX; 3],
            e,
        }
    }

    /// Whether the line `ray` ([`CellFrame::ray`]) meets the quantized box: never
    /// `false` for an element with a hit on it, nor for one whose own box the `f64` slab
    /// test keeps (the bound of [`CellFrame::ray`]). The slab parameters are never
    /// NaNs: the corners and origin are finite, the reciprocal finite and non-zero.
    #[inline(always)]
    pub(crate) fn line_meets(&self, ray: &QuantRay) -> bool {
        let slab = |a: usize| {
            let x = (f64::from(self.lo[a]) - ray.origin[a]) * ray.inv[a];
            let y = (f64::from(self.hi[a]) - ray.origin[a]) * ray.inv[a];
            if x < y { (x, y) } else { (y, x) }
        };
        let ((x0, x1), (y0, y1), (z0, z1)) = (slab(0), slab(1), slab(2));
        let t0 = if x0 > y0 { x0 } else { y0 };
        let t0 = if t0 > z0 { t0 } else { z0 };
        let t1 = if x1 < y1 { x1 } else { y1 };
        let t1 = if t1 < z1 { t1 } else { z1 };
        t0 <= t1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::fat_probe::HalfLine;

    #[test]
    fn frames_hold_their_boxes_exactly() {
        for (lo, hi) in [
            (DVec3::ZERO, DVec3::ZERO),
            (DVec3::splat(-0.1), DVec3::new(0.06, 0.2, 1e-12)),
            (DVec3::splat(1e6), DVec3::splat(1e6 + 1.0)),
            (DVec3::splat(-3e-300), DVec3::splat(5e-300)),
        ] {
            let f = CellFrame::new(lo, hi).expect("a frame");
            let (q, r) = f.quantize(lo, hi).expect("the box fits");
            for a in 0..3 {
                let (l, s) = (f.origin[a], f.step[a]);
                assert!(l + f64::from(q[a]) * s < lo[a] && l + f64::from(r[a]) * s > hi[a]);
            }
        }
        assert!(CellFrame::new(DVec3::ZERO, DVec3::new(1.0, f64::INFINITY, 1.0)).is_none());
        assert!(CellFrame::new(DVec3::ZERO, DVec3::new(1.0, f64::NAN, 1.0)).is_none());
    }

    /// The quantized box of an entry, in a frame of one to a hundred times the box, meets
    /// every regular line whose slab test ([`ray_box_meets_inv`]) meets the f64 box, on
    /// lines aimed at the boxes' corners, edges and faces, and just beside them (a few
    /// ulps, where the test's rounding decides), among 200,000; and it rejects the lines
    /// passing well beside the box.
    #[test]
    fn entry_boxes_keep_every_line_meeting_the_box() {
        use crate::grid::box_overlap::ray_box_meets_inv;
        use crate::grid::ray_sets::SplitMix64;
        let mut rng = SplitMix64(31);
        let (mut met, mut rejected, mut tested) = (0, 0, 0);
        for i in 0..200_000u32 {
            let c = rng.in_box(DVec3::splat(-1.0), DVec3::splat(1.0)) * 0.37;
            let r = rng.in_box(DVec3::ZERO, DVec3::ONE) * 1e-3 + DVec3::splat(1e-9);
            let (lo, hi) = (c - r, c + r);
            let k = [1.0, 1.0 + 1e-12, 3.0, 100.0][(i % 4) as usize];
            let frame = CellFrame::new(c - r * k, c + r * k).expect("a frame");
            let entry = CellEntry::quantized(&frame, i, lo, hi).expect("the box fits");
            let pick = |k: u32, a: f64, b: f64| if (i >> k) & 1 == 0 { a } else { b };
            let mut target = DVec3::new(pick(0, lo.x, hi.x), pick(1, lo.y, hi.y), pick(2, lo.z, hi.z));
            if i % 3 == 1 {
                target.x = c.x;
            }
            if i % 5 == 0 {
                // Lines passing beside the box.
                target += r * 3.0 * rng.in_box(DVec3::splat(-1.0), DVec3::ONE).signum();
            }
            let nudge = f64::from(i % 7) - 3.0;
            target += DVec3::splat(nudge * f64::EPSILON * c.abs().max_element().max(1e-300));
            let origin = rng.in_box(DVec3::splat(-2.0), DVec3::splat(2.0));
            let dir = target - origin;
            let ray = ProbeRay::new(HalfLine::new(origin, dir, 1.0));
            let Some(q) = frame.ray(&ray) else {
                continue;
            };
            let meets = ray_box_meets_inv(origin, dir, ray.inv_dir, lo, hi);
            let kept = entry.line_meets(&q);
            assert!(kept || !meets, "{lo:?} {hi:?} {origin:?} {dir:?}");
            met += usize::from(meets);
            rejected += usize::from(!kept);
            tested += 1;
        }
        assert!(
            tested > 190_000 && met > 50_000 && rejected > 30_000,
            "{tested} lines tested, {met} met, {rejected} rejected"
        );
    }
}
