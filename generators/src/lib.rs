//! Proptest strategies for the degenerate inputs of robust ε-visibility (Duguet,
//! *Shadow Computations using Robust Epsilon Visibility*, INRIA RR-5167, chapters 4
//! and 5.1): slivers, tiny faces, shared vertices, lines along edges or inside face
//! planes, coplanar faces, T-junctions and unconnected geometry in contact, together
//! with the orientation cases (exactly coplanar, a few ulps off, rounded) on which a
//! naive f64 evaluation of the predicates of `src/predicates/definitions.md` fails.
//!
//! The crate produces plain data ([`OrientCase`], [`DirCase`], [`PointLineCase`],
//! [`SegmentLineCase`], [`FaceLineCase`], [`SceneLineCase`], [`SceneCase`],
//! [`SceneDesc`]) and depends on neither the engine nor the oracle.
//!
//! Exact families are built from integers and moved by exact [`Symmetry`] maps, so
//! their degeneracy holds exactly in the dyadic rationals the f64 values denote. Every
//! perturbation (ulps, ε multiples, offsets) shrinks towards the exact degeneracy.
//! Unless a family says otherwise, `eps / scale` lies in [1e-9, 1e-2] and the scene
//! size is about 1e-3 to 1e3, some cases translated to about 1e4.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod cases;
mod contact;
mod direction;
mod draft;
mod exact;
mod exact_int;
mod frame;
mod kettner;
mod lattice;
mod lines;
mod names;
mod orient;
mod polyhedra;
mod segment;
mod slivers;
mod symmetry;
mod types;
mod ulps;
mod wide;

pub use cases::{face_line_case, point_line_case, scene_line_case, segment_line_case};
pub use contact::{box_contact, collinear_edges, coplanar_faces};
pub use direction::{dir_along_edge, dir_case, dir_in_plane, dir_in_plane_rounded, proj_orthogonal, proj_parallel};
pub use exact::{
    exact_collinear, exact_on_segment, exact_orient_dir, exact_orient3d, exact_point_line_cmp, exact_proj_dot,
};
pub use frame::{FAR_TRANSLATION, MAGNITUDE_EXPS, RATIO_EXPS};
pub use kettner::{GRID_SIDE, KettnerGrid, kettner_grids};
pub use lines::random_line;
pub use orient::{collinear_points, exact_coplanar, kettner_orient, nearly_coplanar, orient_case, rounded_coplanar};
pub use polyhedra::{closed_polyhedron, vertex_fan};
pub use segment::{exact_segment_point, rounded_segment_point, segment_point};
pub use slivers::{sliver, t_junction, tiny_triangle};
pub use symmetry::{PERMUTATIONS, Symmetry, symmetry};
pub use types::{
    DirCase, DirDesc, FaceLineCase, Line, OrientCase, P3, PointLineCase, SceneCase, SceneDesc, SceneLineCase,
    SegmentLineCase, SegmentPointCase, bbox_diagonal,
};
pub use ulps::{
    EPS_FACTORS, MAX_ULPS, Offset, SLIVER_FACTORS, TINY_FACTORS, eps_factor, offset, sliver_factor, tiny_factor,
    ulp_distance, ulp_offset, ulps,
};

use proptest::prelude::*;

/// Any ε-degenerate scene: sliver, tiny triangle, T-junction, collinear edges,
/// coplanar faces, boxes in contact (§4.3 fig. 4.10, §5.1 fig. 5.2, §6.2).
pub fn degenerate_scene() -> impl Strategy<Value = SceneCase> {
    prop_oneof![
        sliver(),
        tiny_triangle(),
        t_junction(),
        collinear_edges(),
        coplanar_faces(),
        box_contact()
    ]
}

#[cfg(test)]
mod tests;
