//! The simple grid of report §7.1: built once from a [`Bounder`] ("we give as input of
//! the simple grid construction the set of objects, as well as a bounder"), sized by
//! [`GridSizing`], its occupied cells stored in the hollow array of
//! `grid_sparse`.
//!
//! Each element is inserted into every cell of its box's cell range that the bounder's
//! box test accepts ("we then insert the elements into each cell which hits the
//! element"); an element whose box lies in one cell skips the test.

use super::bounder::Bounder;
use super::grid_sizing::{GridSizing, MAX_GRID_BITS, SizeClass, distribute_bits, report_bits};
use super::grid_skip::{brick_dims, brick_distances, brick_shifts};
use super::grid_sparse::{CellIndexKind, SparseCells};
use glam::DVec3;
use std::time::Instant;

/// Slack, in cells, when the cell range of a box is computed: a box ending within this
/// fraction of a cell from a cell boundary also covers the next cell.
pub const CELL_RANGE_SLACK: f64 = 1e-9;

/// [`GridSizing::TargetPerCell`] stops refining once the references would exceed this
/// many per element.
pub const TARGET_SIZING_MAX_REFS_PER_ELEMENT: usize = 64;

/// Options of [`Grid::build_with`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GridOptions {
    /// The number of cells.
    pub sizing: GridSizing,
    /// The cell index of the hollow array.
    pub index: CellIndexKind,
}

/// What a grid is made of (report §7.1 sizing measurements).
#[derive(Clone, Debug, PartialEq)]
pub struct GridStats {
    /// The sizing asked for.
    pub sizing: GridSizing,
    /// The number of elements the sizing counted ([`Bounder::sizing_count`]).
    pub sizing_count: usize,
    /// The report's class of that count.
    pub size_class: SizeClass,
    /// The report's `k` for that count, before truncation and cap.
    pub report_k: f64,
    /// Bits per axis.
    pub bits: [u32; 3],
    /// Their sum `k`.
    pub total_bits: u32,
    /// `2^k`.
    pub cells: u64,
    /// Cells holding at least one element (the stored ones).
    pub occupied_cells: usize,
    /// Element references in the cells.
    pub references: usize,
    /// Elements by [`Bounder::class`].
    pub count_by_class: [usize; 4],
    /// References by [`Bounder::class`].
    pub references_by_class: [usize; 4],
    /// The cell index in use.
    pub index: CellIndexKind,
    /// Bytes held by the grid.
    pub memory_bytes: usize,
    /// Build time, seconds.
    pub build_seconds: f64,
}

impl GridStats {
    /// Mean references per occupied cell.
    #[must_use]
    pub fn refs_per_occupied_cell(&self) -> f64 {
        self.references as f64 / self.occupied_cells.max(1) as f64
    }

    /// Mean cells per element of a class (e.g. 2: the faces of
    /// [`SceneElements`](crate::SceneElements)).
    #[must_use]
    pub fn cells_per_element(&self, class: usize) -> f64 {
        self.references_by_class[class] as f64 / self.count_by_class[class].max(1) as f64
    }
}

/// A uniform grid over the union of the elements' (inflated) boxes, storing only its
/// occupied cells (report §7.1, "Simple Grid").
#[derive(Debug)]
pub struct Grid {
    /// The union of the element boxes ([`Bounder::bounds`]), which clips every cast.
    pub(crate) bounds: (DVec3, DVec3),
    /// The lower corner of the cells.
    pub(crate) lo: DVec3,
    pub(crate) cell: DVec3,
    pub(crate) inv_cell: DVec3,
    pub(crate) dims: [i64; 3],
    pub(crate) strides: [u64; 3],
    pub(crate) cells: SparseCells,
    /// Per 4×4×4 brick of cells (fewer along an axis of fewer than 4 cells), its
    /// chessboard distance in bricks to the nearest brick holding an occupied cell
    /// (`grid_skip`): `0` for such a brick, so that the walk skips empty space without
    /// reading the hollow array.
    pub(crate) brick_skip: Vec<u8>,
    pub(crate) brick_shift: [u32; 3],
    pub(crate) brick_strides: [u64; 3],
    /// The scale of the coordinates (for the release margin).
    pub(crate) scale: f64,
    pub(crate) count: usize,
    stats: GridStats,
}

impl Grid {
    /// Builds the grid of the bounder's elements with the given sizing.
    #[must_use]
    pub fn build<B: Bounder + ?Sized>(elements: &B, sizing: GridSizing) -> Grid {
        Grid::build_with(
            elements,
            &GridOptions {
                sizing,
                ..GridOptions::default()
            },
        )
    }

    /// Builds the grid with explicit options.
    #[must_use]
    pub fn build_with<B: Bounder + ?Sized>(elements: &B, options: &GridOptions) -> Grid {
        let start = Instant::now();
        let n = elements.count();
        let bounds = if n == 0 {
            (DVec3::ZERO, DVec3::ZERO)
        } else {
            elements.bounds()
        };
        let lo = bounds.0;
        let extent = (bounds.1 - bounds.0).max(DVec3::splat(f64::MIN_POSITIVE));
        let boxes: Vec<(DVec3, DVec3)> = (0..n).map(|i| elements.bbox(i)).collect();
        let sizing_count = elements.sizing_count();
        let (size_class, report_k, report_k_int) = report_bits(sizing_count);
        let total_bits = match options.sizing {
            GridSizing::Report => report_k_int,
            GridSizing::Bits(k) => k.min(MAX_GRID_BITS),
            GridSizing::TargetPerCell(target) => target_bits(&boxes, lo, extent, target),
        };
        let bits = distribute_bits(total_bits, extent);
        let layout = Layout::new(lo, extent, bits);
        let pairs = insert_all(elements, &boxes, &layout);
        let total_bits = bits.iter().sum();
        let cells = SparseCells::from_sorted_pairs(&pairs, total_bits, options.index, &boxes);
        let mut count_by_class = [0usize; 4];
        let mut references_by_class = [0usize; 4];
        for i in 0..n {
            count_by_class[elements.class(i).min(3)] += 1;
        }
        for &(_, e) in &pairs {
            references_by_class[elements.class(e as usize).min(3)] += 1;
        }
        let stats = GridStats {
            sizing: options.sizing,
            sizing_count,
            size_class,
            report_k,
            bits,
            total_bits,
            cells: 1u64 << total_bits,
            occupied_cells: cells.occupied(),
            references: cells.references(),
            count_by_class,
            references_by_class,
            index: cells.index_kind(),
            memory_bytes: cells.memory() + std::mem::size_of::<Grid>() + brick_bytes(bits),
            build_seconds: 0.0,
        };
        let scale = bounds
            .0
            .abs()
            .max(bounds.1.abs())
            .max_element()
            .max(extent.max_element());
        let (brick_skip, brick_shift, brick_strides) = brick_field(&pairs, &layout, bits);
        let mut grid = Grid {
            brick_skip,
            brick_shift,
            brick_strides,
            bounds,
            lo,
            cell: layout.cell,
            inv_cell: layout.inv_cell,
            dims: layout.dims,
            strides: layout.strides,
            cells,
            scale,
            count: n,
            stats,
        };
        grid.stats.build_seconds = start.elapsed().as_secs_f64();
        grid
    }

    /// The statistics of the grid.
    #[must_use]
    pub fn stats(&self) -> &GridStats {
        &self.stats
    }

    /// The box the cells tile, `(lo, hi)`: the union of the element boxes.
    #[must_use]
    pub fn bounds(&self) -> (DVec3, DVec3) {
        self.bounds
    }

    /// The extent of one cell.
    #[must_use]
    pub fn cell_size(&self) -> DVec3 {
        self.cell
    }

    /// The number of cells along each axis.
    #[must_use]
    pub fn dims(&self) -> [u64; 3] {
        self.dims.map(|d| d as u64)
    }

    /// The code of the cell of quantized coordinates `q` (report §7.1: "we can naturally
    /// encode a cell number with the value of its quantized positions").
    #[must_use]
    pub fn cell_code(&self, q: [u64; 3]) -> u64 {
        q[0] * self.strides[0] + q[1] * self.strides[1] + q[2] * self.strides[2]
    }

    /// The elements stored in cell `q` (empty for an unoccupied cell).
    #[must_use]
    pub fn cell_elements(&self, q: [u64; 3]) -> &[u32] {
        self.cells.cell(self.cell_code(q))
    }

    /// The codes of the stored (occupied) cells, increasing.
    #[must_use]
    pub fn occupied_codes(&self) -> &[u64] {
        self.cells.codes()
    }

    /// The box of cell `q`.
    #[must_use]
    pub fn cell_box(&self, q: [u64; 3]) -> (DVec3, DVec3) {
        let q = DVec3::new(q[0] as f64, q[1] as f64, q[2] as f64);
        (self.lo + q * self.cell, self.lo + (q + DVec3::ONE) * self.cell)
    }
}

/// The geometry of the cells.
struct Layout {
    lo: DVec3,
    cell: DVec3,
    inv_cell: DVec3,
    dims: [i64; 3],
    strides: [u64; 3],
}

impl Layout {
    fn new(lo: DVec3, extent: DVec3, bits: [u32; 3]) -> Layout {
        let dims = bits.map(|b| 1i64 << b);
        let d = DVec3::new(dims[0] as f64, dims[1] as f64, dims[2] as f64);
        Layout {
            lo,
            cell: extent / d,
            inv_cell: d / extent,
            dims,
            strides: [1, 1u64 << bits[0], 1u64 << (bits[0] + bits[1])],
        }
    }

    /// The cell range `[lo, hi]` of a box, widened by [`CELL_RANGE_SLACK`].
    fn range(&self, blo: DVec3, bhi: DVec3) -> ([i64; 3], [i64; 3]) {
        let f0 = (blo - self.lo) * self.inv_cell - DVec3::splat(CELL_RANGE_SLACK);
        let f1 = (bhi - self.lo) * self.inv_cell + DVec3::splat(CELL_RANGE_SLACK);
        let clamp = |x: f64, a: usize| (x.floor() as i64).clamp(0, self.dims[a] - 1);
        ([0, 1, 2].map(|a| clamp(f0[a], a)), [0, 1, 2].map(|a| clamp(f1[a], a)))
    }

    fn code(&self, q: [i64; 3]) -> u64 {
        q[0] as u64 * self.strides[0] + q[1] as u64 * self.strides[1] + q[2] as u64 * self.strides[2]
    }

    fn cell_box(&self, q: [i64; 3]) -> (DVec3, DVec3) {
        let q = DVec3::new(q[0] as f64, q[1] as f64, q[2] as f64);
        (self.lo + q * self.cell, self.lo + (q + DVec3::ONE) * self.cell)
    }
}

/// All `(cell code, element)` pairs, sorted.
fn insert_all<B: Bounder + ?Sized>(elements: &B, boxes: &[(DVec3, DVec3)], layout: &Layout) -> Vec<(u64, u32)> {
    let mut pairs = Vec::with_capacity(boxes.len() * 2);
    for (i, &(blo, bhi)) in boxes.iter().enumerate() {
        let (a, b) = layout.range(blo, bhi);
        if a == b {
            pairs.push((layout.code(a), i as u32));
            continue;
        }
        for z in a[2]..=b[2] {
            for y in a[1]..=b[1] {
                for x in a[0]..=b[0] {
                    let (clo, chi) = layout.cell_box([x, y, z]);
                    if elements.intersects_box(i, clo, chi) {
                        pairs.push((layout.code([x, y, z]), i as u32));
                    }
                }
            }
        }
    }
    pairs.sort_unstable();
    pairs
}

/// Bytes of the brick distance field.
fn brick_bytes(bits: [u32; 3]) -> usize {
    brick_dims(bits).iter().product()
}

/// The brick distance field of the occupied cells, its shifts and strides.
fn brick_field(pairs: &[(u64, u32)], layout: &Layout, bits: [u32; 3]) -> (Vec<u8>, [u32; 3], [u64; 3]) {
    let shift = brick_shifts(bits);
    let dims = brick_dims(bits);
    let strides = [1, dims[0] as u64, (dims[0] * dims[1]) as u64];
    let mut occupied = vec![false; brick_bytes(bits)];
    for &(code, _) in pairs {
        let q = [0, 1, 2].map(|a| (code / layout.strides[a]) & ((1u64 << bits[a]) - 1));
        let b: u64 = (0..3).map(|a| (q[a] >> shift[a]) * strides[a]).sum();
        occupied[b as usize] = true;
    }
    (brick_distances(&occupied, dims), shift, strides)
}

/// [`GridSizing::TargetPerCell`]: the largest `k` whose mean references per occupied
/// cell, counting every cell of each element's box range, is at least `target` (the
/// first `k` that falls below it, less one). The scan starts near the estimate
/// `log2(n / target)` and walks up or down from there, so that it evaluates a few sizes
/// instead of every one from 1; it gives the linear scan's answer where the mean falls
/// monotonically with `k`, as it does for boxes of similar size.
fn target_bits(boxes: &[(DVec3, DVec3)], lo: DVec3, extent: DVec3, target: f64) -> u32 {
    let guess = ((boxes.len().max(1) as f64 / target.max(1.0)).log2().floor() as i64)
        .saturating_sub(TARGET_SIZING_GUESS_BELOW)
        .clamp(1, i64::from(MAX_GRID_BITS)) as u32;
    if meets_target(boxes, lo, extent, target, guess) {
        let mut k = guess;
        while k < MAX_GRID_BITS && meets_target(boxes, lo, extent, target, k + 1) {
            k += 1;
        }
        k
    } else {
        let mut k = guess - 1;
        while k > 0 && !meets_target(boxes, lo, extent, target, k) {
            k -= 1;
        }
        k
    }
}

/// How many bits below the estimate `log2(n / target)` [`target_bits`] starts: the
/// estimate ignores that boxes span several cells, which makes the answer larger.
const TARGET_SIZING_GUESS_BELOW: i64 = 1;

/// Whether `k` bits keep the mean references per occupied cell at `target` or above,
/// within the reference budget.
fn meets_target(boxes: &[(DVec3, DVec3)], lo: DVec3, extent: DVec3, target: f64, k: u32) -> bool {
    let budget = TARGET_SIZING_MAX_REFS_PER_ELEMENT * boxes.len().max(1);
    let layout = Layout::new(lo, extent, distribute_bits(k, extent));
    let mut codes = Vec::new();
    for &(blo, bhi) in boxes {
        let (a, b) = layout.range(blo, bhi);
        for z in a[2]..=b[2] {
            for y in a[1]..=b[1] {
                for x in a[0]..=b[0] {
                    codes.push(layout.code([x, y, z]));
                }
            }
        }
        if codes.len() > budget {
            return false;
        }
    }
    let refs = codes.len();
    codes.sort_unstable();
    codes.dedup();
    refs as f64 >= target * codes.len() as f64
}
