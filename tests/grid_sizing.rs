//! The sizing rule of report §7.1 and the hollow array: hand-computed `k`, the bit
//! distribution, and a grid that stores exactly its non-empty cells.

use epsvis::{
    Bounder, CellIndexKind, Grid, GridOptions, GridSizing, MAX_GRID_BITS, Scene, SceneElements, SizeClass, SplitMix64,
    distribute_bits, report_bits,
};
use glam::DVec3;

#[test]
fn report_rule_values() {
    // n = 100, TINY: 2.17 · ln 100 = 2.17 · 4.605170 = 9.993219 → 9.
    let (c, k, bits) = report_bits(100);
    assert_eq!((c, bits), (SizeClass::Tiny, 9));
    assert!((k - 9.993219).abs() < 1e-6, "{k}");
    // n = 10⁴, MEDIUM: 2.17 · (9.210340 + ln 9.210340 = 2.220327) = 2.17 · 11.430667 = 24.804548 → 24.
    let (c, k, bits) = report_bits(10_000);
    assert_eq!((c, bits), (SizeClass::Medium, 24));
    assert!((k - 24.804548).abs() < 1e-5, "{k}");
    // n = 69451 (the bunny's faces), MEDIUM: 2.17 · (11.148377 + 2.411294) = 29.424485 → 29.
    let (c, k, bits) = report_bits(69_451);
    assert_eq!((c, bits), (SizeClass::Medium, 29));
    assert!((k - 29.424485).abs() < 1e-5, "{k}");
    // n = 2·10⁶, BIG: 2.17 · (14.508658 + √14.508658 = 3.809023) = 39.749368 → capped at 32.
    let (c, k, bits) = report_bits(2_000_000);
    assert_eq!((c, bits), (SizeClass::Big, MAX_GRID_BITS));
    assert!((k - 39.749368).abs() < 1e-5, "{k}");
    // The class boundaries.
    assert_eq!(report_bits(999).0, SizeClass::Tiny);
    assert_eq!(report_bits(1000).0, SizeClass::Medium);
    assert_eq!(report_bits(1_000_000).0, SizeClass::Medium);
    assert_eq!(report_bits(1_000_001).0, SizeClass::Big);
    assert_eq!(report_bits(1).2, 0);
    // The bunny's box (0.1557 × 0.1543 × 0.1207): 10, 10 and 9 bits.
    assert_eq!(distribute_bits(29, DVec3::new(0.1557, 0.1543, 0.1207)), [10, 10, 9]);
}

fn soup(n: usize) -> Scene {
    let mut rng = SplitMix64(11);
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for i in 0..n as u32 {
        let c = rng.in_box(DVec3::ZERO, DVec3::new(2.0, 1.0, 0.5));
        for _ in 0..3 {
            vertices.push(c + (rng.in_box(DVec3::ZERO, DVec3::ONE) - 0.5) * 0.1);
        }
        faces.push(vec![3 * i, 3 * i + 1, 3 * i + 2]);
    }
    Scene::from_faces(vertices, faces).unwrap()
}

#[test]
fn the_hollow_array_holds_exactly_the_non_empty_cells() {
    let scene = soup(60);
    let elements = SceneElements::new(&scene, 1e-3);
    for index in [CellIndexKind::RankBitmap, CellIndexKind::Hash, CellIndexKind::Sorted] {
        let grid = Grid::build_with(
            &elements,
            &GridOptions {
                sizing: GridSizing::Bits(10),
                index,
            },
        );
        let d = grid.dims();
        assert_eq!(d[0] * d[1] * d[2], 1 << 10);
        let mut occupied = Vec::new();
        for z in 0..d[2] {
            for y in 0..d[1] {
                for x in 0..d[0] {
                    let q = [x, y, z];
                    let (lo, hi) = grid.cell_box(q);
                    let expect: Vec<u32> = (0..elements.count() as u32)
                        .filter(|&i| {
                            let (blo, bhi) = elements.bbox(i as usize);
                            blo.cmple(hi).all() && lo.cmple(bhi).all() && elements.intersects_box(i as usize, lo, hi)
                        })
                        .collect();
                    let got = grid.cell_elements(q);
                    // Every element meeting the cell is listed (the range slack may add a
                    // neighbour whose box ends within 1e-9 cells).
                    assert!(expect.iter().all(|e| got.contains(e)), "{q:?}");
                    if !got.is_empty() {
                        occupied.push(grid.cell_code(q));
                    }
                }
            }
        }
        occupied.sort_unstable();
        assert_eq!(
            grid.occupied_codes(),
            occupied.as_slice(),
            "only non-empty cells are stored"
        );
        assert_eq!(grid.stats().occupied_cells, occupied.len());
        assert!(occupied.len() < 1 << 10, "some cells are empty and not stored");
    }
}

#[test]
fn target_sizing_is_coarser_than_the_report_rule() {
    let scene = soup(3000);
    let elements = SceneElements::new(&scene, 1e-4);
    let report = Grid::build(&elements, GridSizing::Report);
    let target = Grid::build(&elements, GridSizing::TargetPerCell(8.0));
    // 3000 faces: MEDIUM, 2.17 · (8.006368 + 2.080237) = 21.88826 → 21 bits.
    assert_eq!(report.stats().total_bits, 21);
    assert_eq!(report.stats().sizing_count, 3000);
    assert!(target.stats().total_bits < report.stats().total_bits);
    assert!(target.stats().refs_per_occupied_cell() > report.stats().refs_per_occupied_cell());
    // One more bit would have dropped below the target (estimated on the element boxes).
    let finer = Grid::build(&elements, GridSizing::Bits(target.stats().total_bits + 1));
    assert!(finer.stats().refs_per_occupied_cell() < 8.0 * 1.5);
    // Bits go to the longest cell extent: the box is about 2 × 1 × 0.5.
    let b = report.stats().bits;
    assert!(b[0] > b[1] && b[1] > b[2], "{b:?}");
}
