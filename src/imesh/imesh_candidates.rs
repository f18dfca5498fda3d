//! Candidate face pairs (report §6.2: "using an acceleration structure ... to only test
//! elements which can be at distance below ε"): the faces, inflated by ε, go into the
//! sparse uniform grid of §7.1 ([`Grid`]); each face then meets the faces stored in the
//! cells of its inflated box, and those whose inflated boxes overlap its own are its
//! candidates.
//!
//! Two faces within ε of each other are always found: a point of the one within ε of the
//! other lies in the other's inflated box, and the cell holding that point holds the
//! first face.

use super::imesh_geometry::{FaceTable, boxes_overlap};
use crate::grid::bounder::Bounder;
use crate::grid::box_overlap::polygon_overlaps_box;
use crate::grid::grid_build::{CELL_RANGE_SLACK, Grid};
use crate::grid::grid_sizing::GridSizing;
use glam::DVec3;
use rayon::prelude::*;

/// The grid has `2^(⌈log₂ n⌉ + IMESH_GRID_EXTRA_BITS)` cells for `n` faces, about two cells
/// per face: on the bunny the 18 bits that the default sizing of §7.1 picks after its
/// search, found here at once.
pub const IMESH_GRID_EXTRA_BITS: u32 = 1;

/// The faces of a [`FaceTable`] seen by the grid, each inflated by its radius (ε plus the
/// rounding slack and its non-planarity).
struct FaceBoxes<'a>(&'a FaceTable);

impl Bounder for FaceBoxes<'_> {
    fn count(&self) -> usize {
        self.0.len()
    }

    fn bbox(&self, i: usize) -> (DVec3, DVec3) {
        self.0.bbox(i)
    }

    fn intersects_box(&self, i: usize, lo: DVec3, hi: DVec3) -> bool {
        let r = DVec3::splat(self.0.radius(i));
        polygon_overlaps_box(self.0.points(i), self.0.normal(i), lo - r, hi + r)
    }
}

/// Every pair `(f, g)`, `f < g`, of faces with overlapping inflated boxes that share a
/// grid cell, sorted and without repeats.
pub(super) fn candidate_pairs(faces: &FaceTable) -> Vec<(u32, u32)> {
    let n = faces.len();
    if n < 2 {
        return Vec::new();
    }
    let bits = usize::BITS - (n - 1).leading_zeros() + IMESH_GRID_EXTRA_BITS;
    let grid = Grid::build(&FaceBoxes(faces), GridSizing::Bits(bits));
    (0..n as u32)
        .into_par_iter()
        .flat_map_iter(|f| partners(faces, &grid, f).into_iter().map(move |g| (f, g)))
        .collect()
}

/// The faces `g > f` sharing a cell of `f`'s box range, with overlapping boxes, sorted.
fn partners(faces: &FaceTable, grid: &Grid, f: u32) -> Vec<u32> {
    let (lo, hi) = faces.bbox(f as usize);
    let (a, b) = cell_range(grid, lo, hi);
    let mut out = Vec::new();
    for z in a[2]..=b[2] {
        for y in a[1]..=b[1] {
            for x in a[0]..=b[0] {
                out.extend(grid.cell_elements([x, y, z]).iter().filter(|&&g| g > f));
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out.retain(|&g| boxes_overlap(faces.bbox(f as usize), faces.bbox(g as usize)));
    out
}

/// The cells of the grid that a box overlaps, widened by [`CELL_RANGE_SLACK`] as the
/// grid does when it inserts the faces.
fn cell_range(grid: &Grid, lo: DVec3, hi: DVec3) -> ([u64; 3], [u64; 3]) {
    let f0 = (lo - grid.lo) * grid.inv_cell - DVec3::splat(CELL_RANGE_SLACK);
    let f1 = (hi - grid.lo) * grid.inv_cell + DVec3::splat(CELL_RANGE_SLACK);
    let clamp = |x: f64, a: usize| (x.floor() as i64).clamp(0, grid.dims[a] - 1) as u64;
    ([0, 1, 2].map(|a| clamp(f0[a], a)), [0, 1, 2].map(|a| clamp(f1[a], a)))
}
