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

mod casting;
mod grid;
mod kernel;
mod lines;
pub mod predicates;
mod scene;
mod stabbing;

pub use casting::{
    Blocker, BlockerFan, BruteHits, CastMode, EslCast, GridHits, Hit, HitSource, Slice, cast_esl, hit_of,
};
pub use grid::{
    bounder::{Bounder, CastEnd, FatElements, RayHit},
    box_overlap::{polygon_overlaps_box, ray_box_span, segment_overlaps_box},
    cast_brute::{brute_hits, cast_brute},
    fat_probe::{
        HalfLine, ProbeRay, point_closest, point_key, polygon_closest, polygon_key, segment_closest, segment_key,
    },
    grid_build::{CELL_RANGE_SLACK, Grid, GridOptions, GridStats, TARGET_SIZING_MAX_REFS_PER_ELEMENT},
    grid_bvh::{BvhBaseline, BvhScratch, BvhStats},
    grid_sizing::{
        DEFAULT_TARGET_PER_CELL, GridSizing, MAX_AXIS_BITS, MAX_GRID_BITS, MEDIUM_LIMIT, REPORT_FACTOR, SizeClass,
        TINY_LIMIT, distribute_bits, report_bits,
    },
    grid_sparse::{CellIndexKind, RANK_BITMAP_MAX_BITS},
    grid_traversal::{CastScratch, CastStats, RELEASE_MARGIN_REL, clip_to_box},
    homogeneous::RayParam,
    ray_cylinder::{CylinderEnd, CylinderHit, CylinderPart, ParamSpan, ray_capsule, ray_cylinder},
    ray_sets::{
        BatchOutcome, BruteCaster, BvhCaster, FatCaster, GridCaster, LIGHT_HEIGHT_FRACTION, LIGHT_UP_AXIS, SplitMix64,
        cast_all_hits, cast_light_to_vertices, light_above, light_to_vertex_rays, random_lines, stand_in_blocker,
    },
    ray_sphere::{ClosestApproach, SphereHit, ray_point_closest, ray_sphere},
    scene_elements::{INFLATION_EPS_REL, INFLATION_SCENE_REL, SceneElements},
};
#[cfg(feature = "harness")]
pub use kernel::ExactKernel;
pub use kernel::{
    Direction, EPS_TEST_ETA, EPS_TEST_MIN_RELATIVE_EPS, FilterStats, FilteredKernel, Kernel, PlainKernel,
    PredicateFamily, Resolution, Sign,
};
pub use lines::{Line, Plane, PluckerLine};
pub use scene::{
    CONVEXITY_TOLERANCE, Category, Components, DEFAULT_EPS_FRACTION, DEGENERATE_REL_TOLERANCE, DegeneracyReport,
    EdgeId, Element, FaceId, LayerMemory, LayersBuilt, LoadOptions, LoadReport, MAX_ABS_COORDINATE,
    NONPLANAR_REL_TOLERANCE, ObjErrorKind, Repair, RepairKind, SAMPLE_LIMIT, Scene, SceneError, SceneObject, TJunction,
    VertexId,
};
pub use stabbing::{
    Degeneracy, E4_RANK_TOLERANCE_FACTOR, Esl, EslKind, Generator, Light, Stabbing, dee, e4, light_esls, vee,
};
