//! The hollow array of report §7.1 ("Simple Grid": "a structure which only stores
//! non-empty cells, a quick query is achieved to test if a cell … is stored"): the
//! occupied cells' codes sorted, their element lists in one CSR array (beside it the
//! same lists with the elements' boxes, [`CellEntry`], which the walk reads), and an
//! index answering "which slot holds this code, if any".
//!
//! A cell code packs the quantized coordinates, `x | y << bx | z << (bx + by)`, in a
//! `u64` (the report's 32-bit numbers, widened). Three indexes are provided and measured
//! (`epsvis bench cast --index …`, bunny, the grid of `k = 21`, light-to-vertex / random
//! rays per second: rank 368k / 114k, hash 323k / 82k, sorted 297k / 75k; the grid's
//! brick field (`grid_skip`) already spares the index every cell of an empty 4×4×4 brick;
//! measured before the walk jumped over empty bricks):
//!
//! * [`CellIndexKind::RankBitmap`]: one bit per cell of the full grid and, per 64-bit
//!   word, the number of occupied cells before it; a lookup is one word, a mask and a
//!   popcount. `2^k / 4` bytes: the fastest, used up to [`RANK_BITMAP_MAX_BITS`].
//! * [`CellIndexKind::Hash`]: open addressing (linear probing, Fibonacci hashing) over
//!   the occupied cells only, load ≤ 1/2; for the finer grids.
//! * [`CellIndexKind::Sorted`]: binary search in the sorted codes; no extra memory,
//!   the slowest (for comparison).

use super::cell_entry::{CellEntry, CellFrame, QuantRay};
use super::fat_probe::ProbeRay;
use glam::DVec3;

/// The largest total number of bits for which [`CellIndexKind::Auto`] uses the rank
/// bitmap (2²⁶ cells: 16 MiB of bitmap and ranks).
pub const RANK_BITMAP_MAX_BITS: u32 = 26;

/// Which index finds a cell's slot from its code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CellIndexKind {
    /// [`CellIndexKind::RankBitmap`] up to [`RANK_BITMAP_MAX_BITS`], else
    /// [`CellIndexKind::Hash`].
    #[default]
    Auto,
    /// A bitmap over all cells with per-word ranks.
    RankBitmap,
    /// A hash table over the occupied cells.
    Hash,
    /// Binary search in the sorted codes.
    Sorted,
}

/// A word of the rank bitmap: 64 cells' occupancy and the occupied cells before them.
#[derive(Clone, Copy, Debug, Default)]
struct RankWord {
    bits: u64,
    rank: u32,
}

/// The index proper.
#[derive(Debug)]
enum CellIndex {
    Rank(Vec<RankWord>),
    Hash {
        keys: Vec<u64>,
        slots: Vec<u32>,
        shift: u32,
    },
    Sorted,
}

/// The empty key of the hash table (no cell code reaches it: codes have ≤ 63 bits).
const EMPTY: u64 = u64::MAX;

/// Fibonacci hashing multiplier (2⁶⁴ / φ).
const FIB: u64 = 0x9E37_79B9_7F4A_7C15;

/// The occupied cells of a grid and their element lists, as indices and, for the walk,
/// as [`CellEntry`]s with the elements' boxes quantized in the frame of the union of
/// the boxes (the same order; without a frame, none is tested).
#[derive(Debug)]
pub(crate) struct SparseCells {
    codes: Vec<u64>,
    offsets: Vec<u32>,
    elements: Vec<u32>,
    entries: Vec<CellEntry>,
    frame: Option<CellFrame>,
    index: CellIndex,
}

impl SparseCells {
    /// From `(code, element)` pairs, sorted and without duplicates, over a grid of
    /// `total_bits` bits; `boxes` holds every element's box.
    pub(crate) fn from_sorted_pairs(
        pairs: &[(u64, u32)],
        total_bits: u32,
        kind: CellIndexKind,
        boxes: &[(DVec3, DVec3)],
    ) -> SparseCells {
        let mut codes = Vec::new();
        let mut offsets = Vec::new();
        let elements = pairs.iter().map(|&(_, e)| e).collect();
        let (frame, entries) = quantized_entries(pairs, boxes);
        for (i, &(c, _)) in pairs.iter().enumerate() {
            if codes.last() != Some(&c) {
                codes.push(c);
                offsets.push(i as u32);
            }
        }
        offsets.push(pairs.len() as u32);
        let kind = match kind {
            CellIndexKind::Auto if total_bits <= RANK_BITMAP_MAX_BITS => CellIndexKind::RankBitmap,
            CellIndexKind::Auto => CellIndexKind::Hash,
            k => k,
        };
        let index = match kind {
            CellIndexKind::RankBitmap => CellIndex::Rank(rank_bitmap(&codes, total_bits)),
            CellIndexKind::Hash => hash_index(&codes),
            _ => CellIndex::Sorted,
        };
        SparseCells {
            codes,
            offsets,
            elements,
            entries,
            frame,
            index,
        }
    }

    /// The line of `ray` in the frame of the entries' boxes, `None` when the walk may
    /// not test them ([`CellFrame::ray`], or no frame).
    #[inline]
    pub(crate) fn quant_ray(&self, ray: &ProbeRay) -> Option<QuantRay> {
        self.frame.as_ref()?.ray(ray)
    }

    /// The elements of the cell `code`, empty when the cell is not stored.
    #[inline(always)]
    pub(crate) fn cell(&self, code: u64) -> &[u32] {
        match self.slot(code) {
            Some(s) => &self.elements[self.offsets[s] as usize..self.offsets[s + 1] as usize],
            None => &[],
        }
    }

    /// The entries of the cell `code` (its elements with their boxes), empty when the
    /// cell is not stored.
    #[inline(always)]
    pub(crate) fn cell_entries(&self, code: u64) -> &[CellEntry] {
        match self.slot(code) {
            Some(s) => &self.entries[self.offsets[s] as usize..self.offsets[s + 1] as usize],
            None => &[],
        }
    }

    /// The slot of `code` among the occupied cells.
    #[inline(always)]
    fn slot(&self, code: u64) -> Option<usize> {
        match &self.index {
            CellIndex::Rank(words) => {
                let w = words[(code >> 6) as usize];
                let bit = 1u64 << (code & 63);
                (w.bits & bit != 0).then(|| (w.rank + (w.bits & (bit - 1)).count_ones()) as usize)
            }
            CellIndex::Hash { keys, slots, shift } => {
                let mask = keys.len() - 1;
                let mut h = (code.wrapping_mul(FIB) >> shift) as usize;
                loop {
                    match keys[h] {
                        k if k == code => return Some(slots[h] as usize),
                        EMPTY => return None,
                        _ => h = (h + 1) & mask,
                    }
                }
            }
            CellIndex::Sorted => self.codes.binary_search(&code).ok(),
        }
    }

    /// The number of occupied cells.
    pub(crate) fn occupied(&self) -> usize {
        self.codes.len()
    }

    /// The number of element references.
    pub(crate) fn references(&self) -> usize {
        self.elements.len()
    }

    /// The sorted codes of the occupied cells.
    pub(crate) fn codes(&self) -> &[u64] {
        &self.codes
    }

    /// Which index is in use.
    pub(crate) fn index_kind(&self) -> CellIndexKind {
        match self.index {
            CellIndex::Rank(_) => CellIndexKind::RankBitmap,
            CellIndex::Hash { .. } => CellIndexKind::Hash,
            CellIndex::Sorted => CellIndexKind::Sorted,
        }
    }

    /// Bytes held: codes, offsets, element lists, entries and index.
    pub(crate) fn memory(&self) -> usize {
        let index = match &self.index {
            CellIndex::Rank(w) => w.len() * std::mem::size_of::<RankWord>(),
            CellIndex::Hash { keys, slots, .. } => keys.len() * 8 + slots.len() * 4,
            CellIndex::Sorted => 0,
        };
        self.codes.len() * 8
            + self.offsets.len() * 4
            + self.elements.len() * (4 + std::mem::size_of::<CellEntry>())
            + index
    }
}

/// The frame of the union of `boxes` and the entries of `pairs` with their elements'
/// boxes quantized in it; no frame (and unbounded entries) when a box does not fit.
fn quantized_entries(pairs: &[(u64, u32)], boxes: &[(DVec3, DVec3)]) -> (Option<CellFrame>, Vec<CellEntry>) {
    let (lo, hi) = boxes
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &(a, b)| {
            (lo.min(a), hi.max(b))
        });
    let quantized = CellFrame::new(lo, hi).and_then(|frame| {
        let entries: Option<Vec<CellEntry>> = pairs
            .iter()
            .map(|&(_, e)| {
                let (lo, hi) = boxes[e as usize];
                CellEntry::quantized(&frame, e, lo, hi)
            })
            .collect();
        Some((Some(frame), entries?))
    });
    quantized.unwrap_or_else(|| (None, pairs.iter().map(|&(_, e)| CellEntry::unbounded(e)).collect()))
}

/// The bitmap over `2^total_bits` cells with the rank of each word.
fn rank_bitmap(codes: &[u64], total_bits: u32) -> Vec<RankWord> {
    let words = (1usize << total_bits).div_ceil(64);
    let mut bitmap = vec![RankWord::default(); words];
    for &c in codes {
        bitmap[(c >> 6) as usize].bits |= 1u64 << (c & 63);
    }
    let mut rank = 0u32;
    for w in &mut bitmap {
        w.rank = rank;
        rank += w.bits.count_ones();
    }
    bitmap
}

/// The open-addressing table, capacity the power of two ≥ twice the occupied cells.
fn hash_index(codes: &[u64]) -> CellIndex {
    let capacity = (2 * codes.len()).next_power_of_two().max(2);
    let shift = 64 - capacity.trailing_zeros();
    let mut keys = vec![EMPTY; capacity];
    let mut slots = vec![0u32; capacity];
    for (slot, &c) in codes.iter().enumerate() {
        let mut h = (c.wrapping_mul(FIB) >> shift) as usize;
        while keys[h] != EMPTY {
            h = (h + 1) & (capacity - 1);
        }
        keys[h] = c;
        slots[h] = slot as u32;
    }
    CellIndex::Hash { keys, slots, shift }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_indexes_agree_and_store_only_occupied_cells() {
        let pairs = [(3u64, 7u32), (3, 9), (64, 1), (65, 2), (1000, 5)];
        for kind in [CellIndexKind::RankBitmap, CellIndexKind::Hash, CellIndexKind::Sorted] {
            let boxes = vec![(DVec3::ZERO, DVec3::ONE); 10];
            let s = SparseCells::from_sorted_pairs(&pairs, 10, kind, &boxes);
            assert_eq!(s.occupied(), 4);
            assert_eq!(s.cell(3), &[7, 9]);
            assert_eq!(s.cell(64), &[1]);
            assert_eq!(s.cell(65), &[2]);
            assert_eq!(s.cell(1000), &[5]);
            for empty in [0, 4, 63, 66, 999, 1023] {
                assert!(s.cell(empty).is_empty(), "{kind:?} {empty}");
                assert!(s.cell_entries(empty).is_empty(), "{kind:?} {empty}");
            }
            for code in [3, 64, 65, 1000] {
                let listed: Vec<u32> = s.cell_entries(code).iter().map(|x| x.e).collect();
                assert_eq!(listed, s.cell(code), "{kind:?} {code}");
            }
        }
    }
}
