//! Empty-space skipping for the walk of report §7.1 ("Simple Grid"): the grid's cells
//! are grouped into bricks of 4×4×4 (fewer along an axis of fewer than 4 cells), and
//! every brick records its chessboard distance, in bricks, to the nearest brick holding
//! an occupied cell ("proximity clouds"). A walk standing in a brick of distance `d ≥ 1`
//! knows that the cube of `(2d − 1)³` bricks around it is empty and jumps to the cube's
//! exit in one step (for `d = 1`, the brick alone, by the plain steps without looking at
//! the cells; `Grid::skip_box` and `Grid::exit_brick_stepwise` in `grid_traversal`); the
//! cells it jumps over hold no element, so the walk still meets every occupied cell of
//! the plain 3D-DDA, in the same order.

/// The largest distance stored: a brick farther than this from every occupied brick
/// records `BRICK_SKIP_CAP + 1` (its cube of radius `BRICK_SKIP_CAP` is empty, which is
/// all a walk uses). It bounds the build to `3 · BRICK_SKIP_CAP` passes over the bricks.
pub const BRICK_SKIP_CAP: u8 = 31;

/// Bits of brick coordinates dropped per axis: 2 (bricks of 4 cells) or fewer.
pub(crate) fn brick_shifts(bits: [u32; 3]) -> [u32; 3] {
    bits.map(|b| b.min(2))
}

/// The bricks per axis of a grid of `bits` bits per axis.
pub(crate) fn brick_dims(bits: [u32; 3]) -> [usize; 3] {
    let s = brick_shifts(bits);
    [0, 1, 2].map(|a| 1usize << (bits[a] - s[a]))
}

/// The distance field of the bricks: `0` for a brick holding an occupied cell, else the
/// chessboard distance (in bricks) to the nearest such brick, at most
/// `BRICK_SKIP_CAP + 1`. `occupied` is indexed `x + nx (y + ny z)` over `dims`.
///
/// Computed by repeated dilation: after pass `r` the covered bricks are those within
/// distance `r` of an occupied one (a cube dilation is the three axis dilations in turn),
/// and a brick first covered at pass `r` is at distance `r` exactly.
#[must_use]
pub(crate) fn brick_distances(occupied: &[bool], dims: [usize; 3]) -> Vec<u8> {
    let mut dist: Vec<u8> = occupied
        .iter()
        .map(|&o| if o { 0 } else { BRICK_SKIP_CAP + 1 })
        .collect();
    let mut covered = occupied.to_vec();
    let mut next = covered.clone();
    let strides = [1, dims[0], dims[0] * dims[1]];
    for r in 1..=BRICK_SKIP_CAP {
        for (a, &stride) in strides.iter().enumerate() {
            dilate_axis(&covered, &mut next, dims, stride, a);
            std::mem::swap(&mut covered, &mut next);
        }
        let mut grew = false;
        for (d, &c) in dist.iter_mut().zip(&covered) {
            if c && *d > r {
                *d = r;
                grew = true;
            }
        }
        if !grew {
            break;
        }
    }
    dist
}

/// `out = in` dilated by one brick along axis `a` (of the given stride).
fn dilate_axis(src: &[bool], out: &mut [bool], dims: [usize; 3], stride: usize, a: usize) {
    let n = dims[a];
    for (i, o) in out.iter_mut().enumerate() {
        let q = (i / stride) % n;
        *o = src[i] || (q > 0 && src[i - stride]) || (q + 1 < n && src[i + stride]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The field against the definition, on a small box with two occupied bricks.
    #[test]
    fn distances_are_the_chessboard_distance_to_the_nearest_occupied_brick() {
        let dims = [9, 5, 7];
        let at = |x: usize, y: usize, z: usize| x + dims[0] * (y + dims[1] * z);
        let mut occupied = vec![false; 9 * 5 * 7];
        let seeds = [(1, 1, 1), (7, 4, 6)];
        for &(x, y, z) in &seeds {
            occupied[at(x, y, z)] = true;
        }
        let dist = brick_distances(&occupied, dims);
        for z in 0..dims[2] {
            for y in 0..dims[1] {
                for x in 0..dims[0] {
                    let want = seeds
                        .iter()
                        .map(|&(a, b, c)| x.abs_diff(a).max(y.abs_diff(b)).max(z.abs_diff(c)))
                        .min()
                        .unwrap_or(usize::MAX)
                        .min(usize::from(BRICK_SKIP_CAP) + 1);
                    assert_eq!(usize::from(dist[at(x, y, z)]), want, "brick ({x}, {y}, {z})");
                }
            }
        }
    }

    /// With no occupied brick every brick records the cap plus one.
    #[test]
    fn an_empty_grid_records_the_cap() {
        let dist = brick_distances(&[false; 8], [2, 2, 2]);
        assert!(dist.iter().all(|&d| d == BRICK_SKIP_CAP + 1));
    }
}
