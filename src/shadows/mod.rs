//! Sharp shadows (§6.3): the light's ESLs from the silhouette (fig. 6.4), the swaths
//! partitioned and validated into the graph, its invariants and serialization, and the
//! receivers' constraints and shades.

mod shadow_audit;
mod shadow_build;
mod shadow_contact;
mod shadow_enumerate;
mod shadow_event_joins;
mod shadow_events;
mod shadow_graph;
mod shadow_grazing;
mod shadow_overlap;
mod shadow_pipeline;
mod shadow_receiver;
mod shadow_regions;
mod shadow_serialize;
mod shadow_shade;
mod shadow_split;
mod shadow_swath;
mod shadow_validate;
mod shadow_vertex_merge;

pub use shadow_audit::{ShadingAudit, audit_shading};
pub(crate) use shadow_audit::{audit_face, sum as sum_audits};
pub use shadow_build::{PhaseTimes, Progress, SkeletonStats, skeleton};
pub use shadow_contact::CONTACT_DEPTH_EPS;
pub(crate) use shadow_enumerate::point_segment_distance;
pub use shadow_enumerate::{
    Candidate, Outcome, cast_candidate, cast_candidate_plain, edge_pair_candidates, silhouette_edges,
    silhouette_vertices, swath_edges, vertex_candidates, viewer_of, was_met,
};
pub use shadow_events::{MAX_EVENT_ROUNDS, MAX_SWATH_EVENTS};
pub use shadow_graph::{Arc, ArcKey, Graph, Node, NodeKey};
pub use shadow_overlap::OverlapStats;
pub use shadow_pipeline::{ShadowRun, face_constraints, sharp_shadows};
pub(crate) use shadow_pipeline::{nearest_triangle, shade_face};
pub use shadow_receiver::{MAX_PIECE_FACES, Piece, arc_pieces, face_plane, line_plane, swath_line};
pub use shadow_regions::{LEAK_PROBES, shade_regions};
pub(crate) use shadow_serialize::ending_text;
pub use shadow_serialize::{COORDINATE_ROUNDING_EPS, element_name, generator_name, readable, rounded_point, to_json};
pub(crate) use shadow_shade::part_of;
pub use shadow_shade::{SHADE_END_MARGIN_EPS, faces_away, point_shade};
pub use shadow_swath::{Coincident, Midlines, edge_parameter, midline_natives, nodes_by_generator, sub_swaths};
pub(crate) use shadow_swath::{coincident_as_one, edges_met_by_all, order_coincident};
pub(crate) use shadow_validate::structure;
pub use shadow_validate::{Violation, assert_well_formed, check_graph};
