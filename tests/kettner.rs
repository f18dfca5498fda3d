//! Kettner, Mehlhorn, Pion, Schirra and Yap, *Classroom examples of robustness problems
//! in geometric computations* (2008): the three orientation grids, carried into 3D as
//! the side operator of the line through `p` and `r` against the vertical line through
//! `q`: `orient3d(p, r, q, q + (0, 0, 1))` is exactly the 2D orientation of `(p, r, q)`.
//!
//! The naive f64 predicate must show failures on every grid (so the input really is
//! hard); the filtered predicate must show none.

use epsvis::{FilteredKernel, Kernel, PlainKernel, PredicateFamily, Sign};
use epsvis_generators::kettner_grids;
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;

#[test]
fn kettner_grids_naive_fails_filtered_never() {
    let filtered = FilteredKernel::new();
    for grid in kettner_grids() {
        let (q, r) = (
            DVec3::new(grid.q[0], grid.q[1], 0.0),
            DVec3::new(grid.r[0], grid.r[1], 0.0),
        );
        let up = DVec3::new(q.x, q.y, 1.0);
        let (mut naive_wrong, mut naive_false_zero, mut filtered_wrong, mut n) = (0, 0, 0, 0);
        for (_, _, p) in grid.points() {
            let p = DVec3::new(p[0], p[1], 0.0);
            let exact =
                common::sign(oracle::orient3d(p.to_array(), r.to_array(), q.to_array(), up.to_array()).unwrap());
            let naive = PlainKernel.orient3d(p, r, q, up);
            if naive != exact {
                naive_wrong += 1;
                if naive == Sign::Zero {
                    naive_false_zero += 1;
                }
            }
            if filtered.orient3d(p, r, q, up) != exact {
                filtered_wrong += 1;
            }
            n += 1;
        }
        println!(
            "{}: {n} points, naive f64 wrong on {naive_wrong} ({naive_false_zero} false zeros), filtered wrong on {filtered_wrong}",
            grid.name
        );
        assert_eq!(n, 256 * 256);
        assert!(
            naive_wrong > 0,
            "{}: the naive predicate never failed: the grid is not hard",
            grid.name
        );
        assert_eq!(
            filtered_wrong, 0,
            "{}: the filtered predicate disagrees with the oracle",
            grid.name
        );
    }
    let s = filtered.stats(PredicateFamily::Orient3d);
    println!(
        "filtered orient3d: {} decided by the filter, {} exact",
        s.filtered, s.exact
    );
    assert!(s.exact > 0);
}
