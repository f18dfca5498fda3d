//! The orientation grids of Kettner, Mehlhorn, Pion, Schirra and Yap, *Classroom
//! examples of robustness problems in geometric computations* (2008): a point `p` is
//! stepped over 256 × 256 representable values near a line through `q` and `r`, where
//! the naive f64 `orient2d` gives a chaotic sign pattern.

use crate::types::OrientCase;
use crate::ulps::ulps;

/// Number of ulp steps on each axis of a grid.
pub const GRID_SIDE: usize = 256;

/// One of the three configurations of the paper.
#[derive(Clone, Debug, PartialEq)]
pub struct KettnerGrid {
    /// `"kettner_a"`, `"kettner_b"` or `"kettner_c"`.
    pub name: &'static str,
    /// The base point, stepped in ulps.
    pub p: [f64; 2],
    /// The first point of the line.
    pub q: [f64; 2],
    /// The second point of the line.
    pub r: [f64; 2],
}

/// The base point of configuration (b), as printed in the paper.
#[allow(clippy::excessive_precision)]
const B_P: [f64; 2] = [0.50000000000002531, 0.5000000000000171];
/// The second line point of configuration (b), as printed in the paper.
#[allow(clippy::excessive_precision)]
const B_R: [f64; 2] = [24.00000000000005, 24.0000000000000517765];
/// The line point of configuration (c), as printed in the paper.
#[allow(clippy::excessive_precision)]
const C_Q: [f64; 2] = [8.8000000000000007, 8.8000000000000007];

/// The three configurations: (a) p ≈ (0.5, 0.5), q = (12, 12), r = (24, 24);
/// (b) p ≈ (0.50000000000002531, 0.5000000000000171), q = (17.3, 17.3),
/// r = (24.00000000000005, 24.0000000000000517765); (c) p ≈ (0.5, 0.5),
/// q = (8.8000000000000007, 8.8000000000000007), r = (12.1, 12.1).
pub fn kettner_grids() -> Vec<KettnerGrid> {
    vec![
        KettnerGrid {
            name: "kettner_a",
            p: [0.5, 0.5],
            q: [12.0, 12.0],
            r: [24.0, 24.0],
        },
        KettnerGrid {
            name: "kettner_b",
            p: B_P,
            q: [17.3, 17.3],
            r: B_R,
        },
        KettnerGrid {
            name: "kettner_c",
            p: [0.5, 0.5],
            q: C_Q,
            r: [12.1, 12.1],
        },
    ]
}

impl KettnerGrid {
    /// `p_ij = (ulps(p.x, i), ulps(p.y, j))`: p.x advanced by `i` ulps, p.y by `j`.
    pub fn point(&self, i: usize, j: usize) -> [f64; 2] {
        [ulps(self.p[0], i as i64), ulps(self.p[1], j as i64)]
    }

    /// All `GRID_SIDE²` = 65,536 points as `(i, j, p_ij)`, `j` varying fastest.
    pub fn points(&self) -> impl Iterator<Item = (usize, usize, [f64; 2])> + '_ {
        (0..GRID_SIDE).flat_map(move |i| (0..GRID_SIDE).map(move |j| (i, j, self.point(i, j))))
    }

    /// The grid point lifted to an `orient3d` case: `(p_ij, 0), (q, 0), (r, 0)` and
    /// `d = (0, 0, 1)`, whose exact sign is that of `orient2d(p_ij, q, r)`.
    pub fn orient_case(&self, i: usize, j: usize) -> OrientCase {
        let p = self.point(i % GRID_SIDE, j % GRID_SIDE);
        OrientCase {
            a: [p[0], p[1], 0.0],
            b: [self.q[0], self.q[1], 0.0],
            c: [self.r[0], self.r[1], 0.0],
            d: [0.0, 0.0, 1.0],
            family: self.name,
        }
    }
}
