//! Exact signs on integer lattice points (construction-time checks).

use crate::lattice::{I3, sub};

/// `sign det[b − a; c − a; d − a]` for coarse integer points (exact in i128 while
/// coordinates stay below 2^40).
pub(crate) fn orient3d_int(a: I3, b: I3, c: I3, d: I3) -> i32 {
    let wide = |v: I3| v.map(|x| x as i128);
    let (u, v, w) = (wide(sub(b, a)), wide(sub(c, a)), wide(sub(d, a)));
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let det = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
    det.signum() as i32
}
