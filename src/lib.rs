//! # epsvis
//!
//! Robust ε-visibility after Duguet, *Shadow Computations using Robust Epsilon
//! Visibility* (INRIA RR-5167, 2004): every visibility predicate is defined for rays
//! of thickness ε, so that degenerate configurations (collinear edges, coplanar faces,
//! slivers, vertices shared by many faces) are decided consistently instead of by the
//! accidents of floating-point rounding.
//!
//! The modules follow the data flow: [`Scene`] (multi-layer connectivity, §7) →
//! Plücker lines (appendix A) → predicates (§4) → the extremal stabbing lines,
//! casting, swaths, the graph and the shadows built on them.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod kernel;
mod lines;
pub mod predicates;
mod casting;
mod scene;
mod stabbing;

pub use casting::{Blocker, BlockerFan, BruteHits, CastMode, EslCast, Hit, HitSource, Slice, cast_esl, hit_of};
pub use kernel::{
    Direction, EPS_TEST_ETA, EPS_TEST_MIN_RELATIVE_EPS, FilterStats, FilteredKernel, Kernel,
    PlainKernel, PredicateFamily, Resolution, Sign,
};
#[cfg(feature = "harness")]
pub use kernel::ExactKernel;
pub use lines::{Line, Plane, PluckerLine};
pub use stabbing::{
    Degeneracy, E4_RANK_TOLERANCE_FACTOR, Esl, EslKind, Generator, Light, Stabbing, dee, e4, light_esls, vee,
};
pub use scene::{
    Category, Components, DegeneracyReport, EdgeId, Element, FaceId, LayerMemory, LayersBuilt, LoadOptions, LoadReport,
    ObjErrorKind, Repair, RepairKind, Scene, SceneError, SceneObject, TJunction, VertexId, CONVEXITY_TOLERANCE,
    DEFAULT_EPS_FRACTION, DEGENERATE_REL_TOLERANCE, MAX_ABS_COORDINATE, NONPLANAR_REL_TOLERANCE, SAMPLE_LIMIT,
};
