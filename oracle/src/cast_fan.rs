//! Definition 16: the BlockerFan (§5.1, "BlockerFan", figs. 5.2–5.5).
//!
//! A pool of slices, each a padded depth interval with the angular sectors
//! it covers around the ray and its member elements. Elements arrive in
//! increasing `λlo`, so a slice that ends before a new one starts can never
//! meet a later one and is dropped (fig. 5.5, steps 2–3).

use rug::Rational;

use crate::cast_depth::{Elem, Pad};
use crate::coverage::{DirSector, sectors_cover};
use crate::exact_number::V3;

/// A slice: the padded interval `[lo − π, hi + π]`, its sectors and members.
#[derive(Clone, Debug)]
pub(crate) struct Slice {
    pub(crate) lo: Rational,
    pub(crate) hi: Rational,
    pub(crate) sectors: Vec<DirSector>,
    pub(crate) members: Vec<Elem>,
}

impl Slice {
    /// Neither interval ends before the other starts.
    fn overlaps(&self, other: &Slice, pad: &Pad) -> bool {
        !pad.ends_before(&self.hi, &other.lo) && !pad.ends_before(&other.hi, &self.lo)
    }

    fn absorb(&mut self, other: Slice) {
        if other.lo < self.lo {
            self.lo = other.lo;
        }
        if other.hi > self.hi {
            self.hi = other.hi;
        }
        self.sectors.extend(other.sectors);
        self.members.extend(other.members);
        self.members.sort_unstable();
        self.members.dedup();
    }
}

/// The progressive BlockerFan of one line.
pub(crate) struct Fan {
    pad: Pad,
    r: V3,
    pool: Vec<Slice>,
}

impl Fan {
    pub(crate) fn new(pad: Pad, r: V3) -> Self {
        Self {
            pad,
            r,
            pool: Vec::new(),
        }
    }

    /// Definition 16: adds a slice (its `lo` not below any earlier one).
    /// Returns the closing set (the merged slice's members, sorted) when the
    /// merged sectors cover (definition 11 along `r`).
    pub(crate) fn add(&mut self, mut slice: Slice) -> Option<Vec<Elem>> {
        let pad = &self.pad;
        self.pool.retain(|s| !pad.ends_before(&s.hi, &slice.lo));
        while let Some(i) = self.pool.iter().position(|s| s.overlaps(&slice, pad)) {
            let s = self.pool.swap_remove(i);
            slice.absorb(s);
        }
        if sectors_cover(&slice.sectors, &self.r) {
            return Some(slice.members);
        }
        self.pool.push(slice);
        None
    }

    /// The number of slices in the pool.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.pool.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::line::{ExactLine, Line};

    fn v(x: i32, y: i32) -> V3 {
        [Rational::from(x), Rational::from(y), Rational::from(0)]
    }

    fn slice(lo: i32, hi: i32, dir: V3, id: u32) -> Slice {
        Slice {
            lo: Rational::from(lo),
            hi: Rational::from(hi),
            sectors: vec![DirSector::half_turn(dir)],
            members: vec![Elem::Vertex(id)],
        }
    }

    /// A vertical line with `|r| = 1` and ε = 1: π = 1.
    fn fan() -> Fan {
        let l = ExactLine::new(Line::new([0.0; 3], [0.0, 0.0, 1.0])).expect("valid");
        let r = l.r.clone();
        Fan::new(Pad::new(&l, &Rational::from(1)), r)
    }

    #[test]
    fn opposite_half_turns_close_only_when_near_in_depth() {
        let mut f = fan();
        assert_eq!(f.add(slice(0, 0, v(1, 0), 0)), None);
        // Starts 2π after the first ends: still touching, closes the pie.
        assert_eq!(
            f.add(slice(2, 2, v(-1, 0), 1)),
            Some(vec![Elem::Vertex(0), Elem::Vertex(1)])
        );
        let mut f = fan();
        assert_eq!(f.add(slice(0, 0, v(1, 0), 0)), None);
        assert_eq!(f.add(slice(3, 3, v(-1, 0), 1)), None);
        assert_eq!(f.len(), 1);
    }

    #[test]
    fn a_thick_slice_bridges_thin_ones() {
        let mut f = fan();
        assert_eq!(f.add(slice(0, 0, v(1, 0), 0)), None);
        assert_eq!(f.add(slice(1, 9, v(1, 1), 1)), None);
        assert_eq!(f.len(), 1);
        let closed = f.add(slice(10, 10, v(-1, 0), 2));
        assert_eq!(closed.map(|m| m.len()), Some(3));
    }
}
