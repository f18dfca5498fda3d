//! The BlockerFan (§5.1, figs. 5.2–5.5): partial blockers gathered along the ray until
//! their slices close the pie.

use glam::DVec3;

use crate::kernel::{Direction, Kernel};
use crate::predicates::{Sector, sectors_cover};
use crate::scene::Element;

/// A partial blocker: the angular sectors of the ε-cylinder it covers (seen along the
/// ray), over a depth interval of the ray. Vertices and edges give thin slices (depth
/// 2ε) with wide sectors; special-hit faces give thick intervals (their extent along
/// the ray, widened by ε) with the sectors of their unhit edges.
#[derive(Clone, Debug, PartialEq)]
pub struct Slice {
    /// Start of the depth interval.
    pub lo: f64,
    /// End of the depth interval.
    pub hi: f64,
    /// The sectors covered.
    pub sectors: Vec<Sector>,
    /// The elements whose contributions make up the slice.
    pub members: Vec<Element>,
}

/// The progressive BlockerFan: a pool of slices with pairwise disjoint depth intervals.
/// A new slice merges with every slice it overlaps in depth; when a merged slice's
/// sectors cover the whole pie, the ray is blocked by the element that closed it.
#[derive(Clone, Debug, Default)]
pub struct BlockerFan {
    pool: Vec<Slice>,
}

impl BlockerFan {
    /// An empty fan.
    #[must_use]
    pub fn new() -> BlockerFan {
        BlockerFan::default()
    }

    /// Adds a slice; elements arrive in increasing order of `lo`, so slices ending
    /// before it can merge with nothing later and are dropped (fig. 5.5, steps 2–3).
    /// Returns the elements of the closed slice when the pie is full.
    pub fn add<K: Kernel + ?Sized>(&mut self, k: &K, r: Direction, slice: Slice) -> Option<Vec<Element>> {
        self.add_slice(k, r, slice, false)
    }

    /// [`add`](Self::add) for a slice whose own sectors are known not to cover (those of
    /// a generator, or of a multiface that did not block: the walk has decided them):
    /// when it overlaps no slice of the pool, the coverage test is skipped, with the
    /// same answer.
    pub fn add_open<K: Kernel + ?Sized>(&mut self, k: &K, r: Direction, slice: Slice) -> Option<Vec<Element>> {
        self.add_slice(k, r, slice, true)
    }

    fn add_slice<K: Kernel + ?Sized>(
        &mut self,
        k: &K,
        r: Direction,
        mut slice: Slice,
        open: bool,
    ) -> Option<Vec<Element>> {
        self.pool.retain(|s| s.hi >= slice.lo);
        let mut merged = false;
        while let Some(i) = self.pool.iter().position(|s| s.lo <= slice.hi && s.hi >= slice.lo) {
            merged = true;
            let s = self.pool.swap_remove(i);
            slice.lo = slice.lo.min(s.lo);
            slice.hi = slice.hi.max(s.hi);
            slice.sectors.extend(s.sectors);
            let mut members = s.members;
            members.append(&mut slice.members);
            slice.members = members;
        }
        if merged {
            dedup_sectors(&mut slice.sectors);
        }
        if (merged || !open) && sectors_cover(k, &slice.sectors, r) {
            return Some(slice.members);
        }
        self.pool.push(slice);
        None
    }
}

/// Removes repeated sectors, keeping the first of each (the faces of one multiface all
/// bring its virtual sectors): coverage depends on the set alone, and its reference
/// direction, the first sector's, is kept.
fn dedup_sectors(sectors: &mut Vec<Sector>) {
    let mut seen = std::collections::HashSet::with_capacity(sectors.len());
    sectors.retain(|s| seen.insert(sector_bits(s)));
}

/// The exact bits of a sector's two directions (a tag, then the coordinates).
fn sector_bits(s: &Sector) -> [u64; 14] {
    let mut out = [0; 14];
    for (i, d) in [s.from, s.to].iter().enumerate() {
        let (tag, a, b) = match *d {
            Direction::Points(a, b) => (1, a, b),
            Direction::Vector(v) => (2, v, DVec3::ZERO),
        };
        out[7 * i] = tag;
        for (j, x) in a.to_array().into_iter().chain(b.to_array()).enumerate() {
            out[7 * i + 1 + j] = x.to_bits();
        }
    }
    out
}
