//! How many cells (report §7.1, "Simple Grid"): the number of significant bits `k` of the
//! grid, and their distribution over the axes.
//!
//! The report classifies the input by its number `n` of elements — TINY (`n < 1000`),
//! MEDIUM (`1000 ≤ n ≤ 10⁶`; printed "SMALL" in the formula list), BIG (`n > 10⁶`) — and
//! takes
//!
//! * TINY: `k = 2.17 ln n`,
//! * MEDIUM: `k = 2.17 (ln n + ln ln n)`,
//! * BIG: `k = 2.17 (ln n + √(ln n))`,
//!
//! truncated to an integer. The cells per axis are powers of two whose exponents add up
//! to `k`; the bits are handed out one at a time to the axis whose current cell extent is
//! the largest, halving it ("in order to have cubic-shaped cells").
//!
//! Measured on the bunny (69451 faces, `epsvis bench cast`) the rule gives `k = 29`: a
//! 2¹⁰×2¹⁰×2⁹ grid of 3.6M occupied cells whose cells (~1.5e-4) are ten times smaller
//! than a triangle's side, so that a face occupies 84 cells (176 MB in all, 2.7 s to
//! build) and a ray crosses 431 cells (light to vertex) to 1421 (random lines) for 2.3
//! references per occupied cell; past ~2·10⁵ elements it exceeds the report's own limit
//! of 32 bits (4G cells). [`GridSizing::TargetPerCell`] instead picks the finest grid
//! whose occupied cells still hold a target number of element references on average, and
//! is the default: `k = 18` on the bunny (target 20: 2.8 cells per face, 9.2 MB with
//! the boxes of the cell lists, 0.26 s; the walk enters 8 and 27 cells per ray, light to
//! vertex and random, jumping over the empty bricks), 3.7 and 4.2 times faster to cast
//! through than the report's grid (light-to-vertex and random rays, `epsvis bench
//! cast`, timed in turn).

use glam::DVec3;

/// The cap on the total number of bits of a grid: the report's "we do not allow grids of
/// more than 4G cells, so the number of the cell is a 32 bits number". Codes are `u64`,
/// so the cap is about memory (cells per element grow like `2^(2k/3)`), not encoding.
pub const MAX_GRID_BITS: u32 = 32;

/// The cap on the bits of one axis (three of them fit a `u64` code).
pub const MAX_AXIS_BITS: u32 = 21;

/// The report's empirical factor, 2.17.
pub const REPORT_FACTOR: f64 = 2.17;

/// The upper bound of TINY inputs (exclusive).
pub const TINY_LIMIT: usize = 1000;

/// The upper bound of MEDIUM inputs (inclusive).
pub const MEDIUM_LIMIT: usize = 1_000_000;

/// The default target of [`GridSizing::TargetPerCell`]: mean element references (all
/// vertices, edges and faces) per occupied cell. Chosen by measuring light-to-vertex and
/// random fat rays on the bunny over targets 4–24 (`epsvis bench cast --target T`): the
/// throughput is flat within ~10% for targets 8–24 (`k` = 21…19) and falls off for finer
/// grids (targets 6 and 4, `k` = 23 and 26: −25% and −50%), where the walk's cell steps
/// dominate. Measured again once the walk jumps over empty bricks (`grid_skip`): target
/// 5 (`k` = 24) probes half as many elements and executes 12% fewer instructions per
/// light-to-vertex ray, but is no faster (306k against 340k light-to-vertex and 95k
/// against 153k random rays/s side by side, on a loaded machine) with three times the
/// memory, so the target stayed. Once the cell lists carry their elements' quantized
/// boxes and the gathering is branch-free (`cell_entry`), a coarser grid rejects most of
/// its longer lists at the box test: on an idle machine, six runs of `bench cast` on the
/// bunny alternating the targets gave random lines 1.44–1.71 times the BVH (median 1.52)
/// at target 10 (`k` = 21) and 1.63–1.74 (median 1.68) at target 20 (`k` = 18), the
/// light-to-vertex rays the same within noise (1.51–1.62 and 1.47–1.69), with 9.2 MB of
/// grid instead of 16.1 and a build of 0.26 s instead of 0.40; targets 16 and 30 were
/// between or below. With the methods timed in turn (three runs each) random lines gave
/// 1.46–1.48 at 10 and 1.61–1.72 at 20. So the target is 20.
pub const DEFAULT_TARGET_PER_CELL: f64 = 20.0;

/// How the number of cells of a grid is chosen (report §7.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GridSizing {
    /// The report's rule, exactly as printed, capped at [`MAX_GRID_BITS`].
    Report,
    /// The largest `k ≤ MAX_GRID_BITS` whose mean number of element references per
    /// occupied cell (estimated from the element boxes) is still at least this target.
    TargetPerCell(f64),
    /// A given total number of bits (capped at [`MAX_GRID_BITS`]).
    Bits(u32),
}

impl Default for GridSizing {
    /// [`GridSizing::TargetPerCell`] with [`DEFAULT_TARGET_PER_CELL`]: faster than the
    /// report's rule on every scene measured.
    fn default() -> Self {
        GridSizing::TargetPerCell(DEFAULT_TARGET_PER_CELL)
    }
}

/// The report's three size classes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeClass {
    /// `n < 1000`.
    Tiny,
    /// `1000 ≤ n ≤ 10⁶`.
    Medium,
    /// `n > 10⁶`.
    Big,
}

/// The report's rule for `n` elements: the class, the real `k` as printed, and the
/// truncated, capped number of bits. `n ≤ 1` gives 0 bits.
#[must_use]
pub fn report_bits(n: usize) -> (SizeClass, f64, u32) {
    let class = if n < TINY_LIMIT {
        SizeClass::Tiny
    } else if n <= MEDIUM_LIMIT {
        SizeClass::Medium
    } else {
        SizeClass::Big
    };
    if n <= 1 {
        return (class, 0.0, 0);
    }
    let l = (n as f64).ln();
    let k = REPORT_FACTOR
        * match class {
            SizeClass::Tiny => l,
            SizeClass::Medium => l + l.ln(),
            SizeClass::Big => l + l.sqrt(),
        };
    (class, k, (k.max(0.0) as u32).min(MAX_GRID_BITS))
}

/// Distributes `k` bits over the axes of a box of extents `extent` (report §7.1): one at
/// a time to the axis with the largest current cell extent (ties to the lowest axis),
/// whose extent is then halved; an axis at [`MAX_AXIS_BITS`] takes no more.
#[must_use]
pub fn distribute_bits(k: u32, extent: DVec3) -> [u32; 3] {
    let mut bits = [0u32; 3];
    let mut l = extent.to_array();
    for _ in 0..k.min(3 * MAX_AXIS_BITS) {
        let mut axis = None;
        for a in 0..3 {
            if bits[a] < MAX_AXIS_BITS && axis.is_none_or(|b: usize| l[a] > l[b]) {
                axis = Some(a);
            }
        }
        let a = axis.expect("some axis has bits left");
        bits[a] += 1;
        l[a] *= 0.5;
    }
    bits
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_go_to_the_longest_cell_extent() {
        assert_eq!(distribute_bits(3, DVec3::new(1.0, 1.0, 1.0)), [1, 1, 1]);
        assert_eq!(distribute_bits(3, DVec3::new(4.0, 1.0, 1.0)), [3, 0, 0]);
        assert_eq!(distribute_bits(4, DVec3::new(4.0, 2.0, 1.0)), [3, 1, 0]);
        assert_eq!(distribute_bits(5, DVec3::new(4.0, 2.0, 1.0)), [3, 2, 0]);
        assert_eq!(distribute_bits(5, DVec3::new(1.0, 0.0, 0.0)), [5, 0, 0]);
        assert_eq!(distribute_bits(70, DVec3::new(1.0, 0.0, 0.0)), [21, 21, 21]);
    }
}
