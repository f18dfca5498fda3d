//! The production kernel: filtered signs with exact fallback, counted.

use glam::DVec3;
use std::sync::atomic::{AtomicU64, Ordering};

use super::epsilon_f64::{edge_hit_f64, vertex_hit_f64};
use super::signs::{Resolution, collinear_filtered, orient_dirs_filtered, orient3d_filtered, proj_dot_dirs_filtered};
use super::{Direction, Kernel, Sign};
use crate::lines::Line;

/// The exact-sign predicate families whose resolutions are counted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PredicateFamily {
    /// Definition 1 (and the side operator, definitions 4–6, built on it).
    Orient3d,
    /// Definition 2.
    OrientDir,
    /// Definition 3.
    ProjDot,
    /// Exact collinearity.
    Collinear,
}

const FAMILIES: [PredicateFamily; 4] = [
    PredicateFamily::Orient3d,
    PredicateFamily::OrientDir,
    PredicateFamily::ProjDot,
    PredicateFamily::Collinear,
];

/// How many signs of one family the filter decided, and how many went exact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FilterStats {
    /// Decided by the f64 filter.
    pub filtered: u64,
    /// Handed to the exact evaluation.
    pub exact: u64,
}

/// Exact signs through an f64 filter with a proven error bound and an exact fallback
/// (Shewchuk's static bound and adaptive orient3d; a running error bound and exact
/// dyadic arithmetic for the other signs). ε-tests in f64, with the η of
/// [`super::EPS_TEST_ETA`].
#[derive(Debug, Default)]
pub struct FilteredKernel {
    counts: [[AtomicU64; 2]; 4],
}

impl FilteredKernel {
    /// A kernel with zeroed counters.
    #[must_use]
    pub fn new() -> FilteredKernel {
        FilteredKernel::default()
    }

    /// The counts for one family so far.
    #[must_use]
    pub fn stats(&self, family: PredicateFamily) -> FilterStats {
        let c = &self.counts[index(family)];
        FilterStats {
            filtered: c[0].load(Ordering::Relaxed),
            exact: c[1].load(Ordering::Relaxed),
        }
    }

    /// The counts of every family.
    #[must_use]
    pub fn all_stats(&self) -> Vec<(PredicateFamily, FilterStats)> {
        FAMILIES.iter().map(|&f| (f, self.stats(f))).collect()
    }

    #[inline]
    fn count<T>(&self, family: PredicateFamily, (value, res): (T, Resolution)) -> T {
        let slot = usize::from(res == Resolution::Exact);
        self.counts[index(family)][slot].fetch_add(1, Ordering::Relaxed);
        value
    }
}

fn index(family: PredicateFamily) -> usize {
    match family {
        PredicateFamily::Orient3d => 0,
        PredicateFamily::OrientDir => 1,
        PredicateFamily::ProjDot => 2,
        PredicateFamily::Collinear => 3,
    }
}

impl Kernel for FilteredKernel {
    fn name(&self) -> &'static str {
        "filtered"
    }
    fn orient3d(&self, a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
        self.count(PredicateFamily::Orient3d, orient3d_filtered(a, b, c, d))
    }
    fn orient_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign {
        self.count(PredicateFamily::OrientDir, orient_dirs_filtered(x, y, r))
    }
    fn proj_dot_dirs(&self, x: Direction, y: Direction, r: Direction) -> Sign {
        self.count(PredicateFamily::ProjDot, proj_dot_dirs_filtered(x, y, r))
    }
    fn collinear(&self, a: DVec3, b: DVec3, c: DVec3) -> bool {
        self.count(PredicateFamily::Collinear, collinear_filtered(a, b, c))
    }
    fn vertex_hit(&self, p: DVec3, line: Line, eps: f64) -> bool {
        vertex_hit_f64(p, line, eps)
    }
    fn edge_hit(&self, a: DVec3, b: DVec3, line: Line, eps: f64) -> bool {
        edge_hit_f64(a, b, line, eps)
    }
}
