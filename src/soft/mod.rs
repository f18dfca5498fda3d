//! Soft shadows of convex polygonal area lights (§6.4): the light, how much of it each
//! receiver point sees, the ESLs with a generator on it (VsV, VsEE, EsVE, the pseudo-ESLs
//! of fig. 5.9, and the EsEEE events the hourglass of a light edge and a scene edge
//! bounds), the planar VsE, EsV and two-plane swaths and the EsEE quadric swaths
//! partitioned and validated into the soft skeleton, its invariants, receivers and
//! serialization; the pipeline that meshes and shades the receivers.

mod soft_build;
mod soft_enumerate;
mod soft_esee;
mod soft_fraction;
mod soft_graph;
mod soft_hourglass;
mod soft_light;
mod soft_pipeline;
mod soft_pyramid;
mod soft_quadric;
mod soft_receiver;
mod soft_serialize;
mod soft_swath;
mod soft_trace;
mod soft_twoplane;
mod soft_validate;

pub use soft_build::{BOUNDARY_FRACTION_TOL, BOUNDARY_PROBE_LIGHT_REL, SoftStats, soft_skeleton, tag_boundaries};
pub use soft_enumerate::{
    POLYGON_BOX_SLACK_REL, SoftCandidate, cast_soft_candidate, edge_vertex_candidates, light_vertex_candidates,
    may_be_silhouette, pseudo_candidates, vertex_light,
};
pub use soft_esee::{
    ESEE_MAX_TRACE_POINTS, ESEE_TRACE_TOL_EPS, ee_swath, eseee_soft_candidates, quadric_pseudo_candidates,
    quadric_swaths,
};
pub use soft_fraction::{
    DEFAULT_SAMPLES_PER_SIDE, LIGHT_CONVEXITY_SIN, LIGHT_PLANARITY_REL, LightError, LightSamples, light_partly_visible,
    shade_of_fraction, visible_fraction,
};
pub use soft_graph::{
    Boundary, ContactArc, Discontinuity, SoftArc, SoftArcKey, SoftGraph, SoftNode, SoftNodeKey, SwathKind,
};
pub use soft_hourglass::{
    EseeeCandidate, EseeeError, HOURGLASS_CHUNKS, HOURGLASS_RANGE_REL, HOURGLASS_SLACK_REL, Hourglass,
    SILHOUETTE_FILTER_SLACK_REL, eseee_all, eseee_candidates, eseee_silhouettes, eseee_triple, hourglass_edges,
    may_be_silhouette_from,
};
pub use soft_light::{
    AREA_LIGHT_PLANAR_REL, AREA_LIGHT_SIDE_REL, AREA_LIGHT_TURN_REL, AreaLight, AreaLightError, LightObject,
    support_faces,
};
pub use soft_pipeline::{
    SQUARE_LIGHT_SIDE_DIAGONALS, SoftRun, VERTEX_SAMPLES_PER_SIDE, audit_soft_shading, soft_face_constraints,
    soft_shadows, square_light_above,
};
pub use soft_pyramid::{light_fully_visible, light_fully_visible_ignoring};
pub use soft_quadric::{
    ESEE_PARALLEL_REL, ESEE_SPAN_SAMPLES, ESEE_SPAN_TOL, QUADRIC_NOISE_REL, QuadricError, QuadricPolyline, esee_line,
    esee_span, esee_spans, is_planar, quadric_polyline,
};
pub use soft_receiver::{TRACE_WALK_FACES, receiver_faces, soft_arc_pieces, soft_constraints};
pub use soft_serialize::{soft_readable, soft_to_json};
pub use soft_swath::{coplanar_edges, light_edge_swaths, light_vertex_swaths};
pub use soft_trace::{QUADRIC_FRACTION_STEP, refine_by_value, refine_inner_traces};
pub use soft_twoplane::{TWO_PLANE_TILT_EPS, TwoPlaneSwath, two_plane_candidates, two_plane_pairs, two_plane_swaths};
pub use soft_validate::{assert_soft_well_formed, check_soft_graph};
