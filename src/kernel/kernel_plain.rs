//! The plain f64 kernel: every sign from one f64 evaluation, no filter.

use glam::DVec3;

use super::epsilon_f64::{edge_hit_f64, vertex_hit_f64};
use super::signs::{collinear_plain, orient_dirs_plain, orient3d_plain, proj_dot_dirs_plain};
use super::{Direction, Kernel, Sign};
use crate::lines::Line;

/// Signs in plain f64 arithmetic, as a naive implementation computes them. With ε = 0
/// it is the naive method of the speed–accuracy comparisons; with ε > 0 it is the ε
/// engine without exact signs.
#[derive(Clone, Copy, Debug, Default)]
pub struct PlainKernel;

impl Kernel for PlainKernel {
    fn name(&self) -> &'static str {
        "plain"
    }
    fn exact_signs(&self) -> bool {
        false
    }
    fn orient3d(&self, a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
        orient3d_plain(a, b, c, d)
    }
    fn orient_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign {
        orient_dirs_plain(x, y, r)
    }
    fn proj_dot_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign {
        proj_dot_dirs_plain(x, y, r)
    }
    fn collinear(&self, a: DVec3, b: DVec3, c: DVec3) -> bool {
        collinear_plain(a, b, c)
    }
    fn vertex_hit(&self, p: DVec3, line: Line, eps: f64) -> bool {
        vertex_hit_f64(p, line, eps)
    }
    fn edge_hit(&self, a: DVec3, b: DVec3, line: Line, eps: f64) -> bool {
        edge_hit_f64(a, b, line, eps)
    }
}
