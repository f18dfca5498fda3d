//! Line algebra (appendix A): query lines given by two points, Plücker coordinates,
//! and the distances the ε-tests measure.

mod canonical_sum;
mod line_distance;
mod plucker;

pub use canonical_sum::{dot_canonical, normalize_canonical};
pub use line_distance::{point_line_dist2_scaled, segment_line_dist2_scaled};
pub use plucker::{Line, Plane, PluckerLine};
