//! Region queries on the grid: every stored element whose cell meets a region given by
//! a conservative box test, found by recursive halving of the cell range (the octree
//! enumeration of report fig. 6.3, run on the uniform grid's index space).

use glam::DVec3;

use super::grid_build::Grid;

impl Grid {
    /// Calls `visit` with the elements of every occupied cell whose box `keep` accepts,
    /// in a deterministic order. `keep(lo, hi)` must accept every box that meets the
    /// region (it may accept more); a box it rejects is skipped with all its cells.
    /// An element stored in several accepted cells is visited once per cell.
    pub fn visit_region(&self, keep: &dyn Fn(DVec3, DVec3) -> bool, visit: &mut dyn FnMut(&[u32])) {
        self.visit_region_within((self.bounds.0, self.bounds.1), keep, visit);
    }

    /// [`Grid::visit_region`] for a region known to lie inside the box `within`: the
    /// cells outside it are not looked at.
    pub fn visit_region_within(
        &self,
        within: (DVec3, DVec3),
        keep: &dyn Fn(DVec3, DVec3) -> bool,
        visit: &mut dyn FnMut(&[u32]),
    ) {
        if self.count == 0 {
            return;
        }
        let dims = self.dims.map(|d| d as u64);
        let cell_of = |x: f64, a: usize| {
            let q = ((x - self.lo[a]) * self.inv_cell[a]).floor();
            if q.is_nan() {
                0
            } else {
                q.clamp(0.0, (dims[a] - 1) as f64) as u64
            }
        };
        let lo = [0, 1, 2].map(|a| cell_of(within.0[a], a));
        let hi = [0, 1, 2].map(|a| cell_of(within.1[a], a) + 1);
        if (0..3).any(|a| within.0[a] > self.bounds.1[a] || within.1[a] < self.bounds.0[a]) {
            return;
        }
        self.visit_range(lo, hi, keep, visit);
    }

    fn visit_range(
        &self,
        lo: [u64; 3],
        hi: [u64; 3],
        keep: &dyn Fn(DVec3, DVec3) -> bool,
        visit: &mut dyn FnMut(&[u32]),
    ) {
        let (blo, bhi) = self.range_box(lo, hi);
        if !keep(blo, bhi) || self.range_in_empty_brick(lo, hi) {
            return;
        }
        let sizes = [0, 1, 2].map(|a| hi[a] - lo[a]);
        if sizes == [1, 1, 1] {
            let cell = self.cell_elements(lo);
            if !cell.is_empty() {
                visit(cell);
            }
            return;
        }
        let axis = (0..3).max_by_key(|&a| (sizes[a], 3 - a)).unwrap_or(0);
        let mid = lo[axis] + sizes[axis] / 2;
        let (mut left_hi, mut right_lo) = (hi, lo);
        left_hi[axis] = mid;
        right_lo[axis] = mid;
        self.visit_range(lo, left_hi, keep, visit);
        self.visit_range(right_lo, hi, keep, visit);
    }

    /// The box covering the cells `lo..hi`.
    fn range_box(&self, lo: [u64; 3], hi: [u64; 3]) -> (DVec3, DVec3) {
        let f = |q: [u64; 3]| DVec3::new(q[0] as f64, q[1] as f64, q[2] as f64);
        (self.lo + f(lo) * self.cell, self.lo + f(hi) * self.cell)
    }

    /// Whether the range lies in one brick and that brick is empty.
    fn range_in_empty_brick(&self, lo: [u64; 3], hi: [u64; 3]) -> bool {
        let one_brick = (0..3).all(|a| lo[a] >> self.brick_shift[a] == (hi[a] - 1) >> self.brick_shift[a]);
        if !one_brick {
            return false;
        }
        let b: u64 = (0..3)
            .map(|a| (lo[a] >> self.brick_shift[a]) * self.brick_strides[a])
            .sum();
        self.brick_skip[b as usize] != 0
    }
}
