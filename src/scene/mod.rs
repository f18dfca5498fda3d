//! The scene: vertices, faces and objects with the multi-layer connectivity of report
//! §7 ("Mesh Data Structures", "Our Structure: Multi layer connectivity information"),
//! the OBJ loader with its documented repairs, and the census of ε-degeneracies.
//!
//! * layer 1 ([`Scene`], always present): coordinate table and indexed face set;
//! * layer 2 (lazy): vertex adjacency whose entries are half-edges, and the edge table;
//! * layer 3 (lazy): the faces around each vertex and on each edge.

mod connectivity;
mod degeneracy;
mod degeneracy_grid;
mod disjoint_sets;
mod error;
mod geometry;
pub(crate) use geometry::{newell_normal, polygon_distance, segment_distance, sides_distance};
mod ids;
mod obj;
mod obj_scan;
mod repair;
mod scene_builders;
mod scene_core;
mod validate;

pub use connectivity::{Components, LayerMemory};
pub use degeneracy::{Category, DegeneracyReport, SAMPLE_LIMIT, TJunction};
pub(crate) use disjoint_sets::DisjointSets;
pub use error::{ObjErrorKind, SceneError};
pub use ids::{EdgeId, Element, FaceId, VertexId};
pub use obj::{LoadOptions, LoadReport};
pub use repair::{CONVEXITY_TOLERANCE, DEGENERATE_REL_TOLERANCE, NONPLANAR_REL_TOLERANCE, Repair, RepairKind};
pub use scene_builders::{
    FLOOR_HALF_SIZE, FLOOR_OBJECT, MAX_RING_SEGMENTS, MAX_TARGET_TRIANGLES, MIN_RING_SEGMENTS, MIN_SPHERE_STACKS,
    SPHERES_OVER_FLOOR, floor_quad, spheres_over_floor, torus, uv_sphere, with_floor,
};
pub use scene_core::{DEFAULT_EPS_FRACTION, LayersBuilt, MAX_ABS_COORDINATE, Scene, SceneObject};
