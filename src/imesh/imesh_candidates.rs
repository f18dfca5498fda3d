//! Candidate face pairs (report §6.2: "using an acceleration structure ... to only test
//! elements which can be at distance below ε"): the faces, inflated by ε, go into the
//! sparse uniform grid of §7.1 ([`Grid`]); two faces sharing a cell whose inflated boxes
//! overlap are a candidate pair.

use super::imesh_geometry::{FaceTable, boxes_overlap};
use crate::grid::bounder::Bounder;
use crate::grid::box_overlap::polygon_overlaps_box;
use crate::grid::grid_build::Grid;
use crate::grid::grid_sizing::GridSizing;
use glam::DVec3;
use rayon::prelude::*;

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

/// Every pair `(f, g)`, `f < g`, of faces sharing a grid cell with overlapping inflated
/// boxes, sorted and without repeats.
pub(super) fn candidate_pairs(faces: &FaceTable) -> Vec<(u32, u32)> {
    if faces.len() < 2 {
        return Vec::new();
    }
    let grid = Grid::build(&FaceBoxes(faces), GridSizing::default());
    let codes = grid.cells.codes();
    let mut pairs: Vec<(u32, u32)> = codes
        .par_iter()
        .flat_map_iter(|&code| {
            let cell = grid.cells.cell(code);
            let mut here = Vec::new();
            for (k, &f) in cell.iter().enumerate() {
                for &g in &cell[k + 1..] {
                    if boxes_overlap(faces.bbox(f as usize), faces.bbox(g as usize)) {
                        here.push((f.min(g), f.max(g)));
                    }
                }
            }
            here
        })
        .collect();
    pairs.par_sort_unstable();
    pairs.dedup();
    pairs
}
