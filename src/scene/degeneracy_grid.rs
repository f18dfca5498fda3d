//! A sparse spatial hash grid for the ε-degeneracy census: cubic cells of a fixed
//! size, only the occupied ones stored. Points and segments are registered in every
//! cell their bounding box meets (segments cut into pieces no longer than a cell, so a
//! long oblique edge does not fill its whole box); a query gathers the items of the
//! cells met by a box.

use glam::DVec3;
use std::collections::HashMap;

/// The finest grid allowed: cells per axis across the scene's bounding box, so that
/// cell coordinates stay small integers whatever the ε asked for.
pub(super) const MAX_GRID_RESOLUTION: f64 = (1u64 << 20) as f64;

/// The grid.
pub(super) struct Grid {
    cell: f64,
    origin: DVec3,
    cells: HashMap<[i64; 3], Vec<u32>>,
}

impl Grid {
    /// An empty grid of cubic cells of side `cell` (> 0), anchored at `origin`.
    pub fn new(cell: f64, origin: DVec3) -> Grid {
        Grid {
            cell,
            origin,
            cells: HashMap::new(),
        }
    }

    fn key(&self, p: DVec3) -> [i64; 3] {
        ((p - self.origin) / self.cell).floor().to_array().map(|c| c as i64)
    }

    /// The keys of the cells met by a box.
    fn keys(&self, lo: DVec3, hi: DVec3) -> impl Iterator<Item = [i64; 3]> + use<> {
        let (a, b) = (self.key(lo), self.key(hi));
        (a[0]..=b[0]).flat_map(move |x| (a[1]..=b[1]).flat_map(move |y| (a[2]..=b[2]).map(move |z| [x, y, z])))
    }

    /// Registers an item in every cell met by a box.
    pub fn insert_box(&mut self, lo: DVec3, hi: DVec3, item: u32) {
        for k in self.keys(lo, hi) {
            self.cells.entry(k).or_default().push(item);
        }
    }

    /// Registers a segment, piece by piece.
    pub fn insert_segment(&mut self, a: DVec3, b: DVec3, item: u32) {
        for (p, q) in self.pieces(a, b) {
            self.insert_box(p.min(q), p.max(q), item);
        }
    }

    /// The segment cut into pieces no longer than a cell.
    fn pieces(&self, a: DVec3, b: DVec3) -> impl Iterator<Item = (DVec3, DVec3)> + use<> {
        let n = ((a.distance(b) / self.cell).ceil() as usize).max(1);
        (0..n).map(move |i| (a.lerp(b, i as f64 / n as f64), a.lerp(b, (i + 1) as f64 / n as f64)))
    }

    /// Appends the items of the cells met by a box (with repetitions).
    pub fn query_box(&self, lo: DVec3, hi: DVec3, out: &mut Vec<u32>) {
        for k in self.keys(lo, hi) {
            if let Some(items) = self.cells.get(&k) {
                out.extend_from_slice(items);
            }
        }
    }

    /// Sorted, distinct items of the cells met by a segment grown by `margin`.
    pub fn query_segment(&self, a: DVec3, b: DVec3, margin: f64, out: &mut Vec<u32>) {
        out.clear();
        let m = DVec3::splat(margin);
        for (p, q) in self.pieces(a, b) {
            self.query_box(p.min(q) - m, p.max(q) + m, out);
        }
        out.sort_unstable();
        out.dedup();
    }

    /// Sorted, distinct items of the cells within `margin` of a point.
    pub fn query_point(&self, p: DVec3, margin: f64, out: &mut Vec<u32>) {
        out.clear();
        self.query_box(p - DVec3::splat(margin), p + DVec3::splat(margin), out);
        out.sort_unstable();
        out.dedup();
    }
}
