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

#[cfg(feature = "harness")]
mod campaign;
mod casting;
#[cfg(feature = "harness")]
mod chart;
mod grid;
mod imesh;
mod kernel;
mod lines;
mod meshing;
pub mod predicates;
mod render;
mod scene;
mod shadows;
mod soft;
mod stabbing;
mod stability;

#[cfg(feature = "harness")]
pub use campaign::{
    Agreement, ArcIds, CHECK_PREFIX, CampaignCase, CampaignCheck, CampaignFailure, CampaignFamily, CampaignOptions,
    CampaignProgress, CampaignSummary, CaseResult, CheckFailure, CheckOutcome, DESC_EPS_REL, FoundCase, LIGHT_ABOVE,
    MAX_ESL_EDGES, MAX_EXACT_SIGNS, MAX_MINIMIZE_STEPS, MAX_TRUTH_FACES, MAX_TRUTH_SAMPLES, MERGE_FACTORS,
    MERGE_MAX_REL, NodeIds, PLANTED_MIN_FACES, PairCounts, SNAP_BITS, TRUTH_SAMPLES, ambiguous, arc_id, arc_ids,
    campaign_case, campaign_table, case_scene, case_seed, corpus_header, drop_unreferenced, esl_certified, fnv1a,
    found_text, map_light_exact, map_scene_exact, metamorphic_symmetries, minimize, near_feature, node_id, node_ids,
    oracle_line, oracle_mesh, raw_scene, read_found, run_campaign, same_graph_ids, scene_desc, scene_line_agreement,
    significant_bits, snap_bits, write_atomic, write_found,
};
pub use casting::{
    Blocker, BlockerFan, BruteHits, CastMode, DEPTH_TIE_ULPS, EslCast, GridHits, Hit, HitSource, LightHits, Slice,
    cast_esl, cast_joined, cast_swath_midline, hit_of,
};
#[cfg(feature = "harness")]
pub use chart::{
    Answer, CHART_EPS_FRACTIONS, CORNELL_LIGHT, ChartInput, ChartRow, ChartScene, ChartSize, InputKind,
    LARGE_SCENE_FACES, Query, QueryKind, SOURCE_DISTANCE_DIAGONALS, TARGET_PAST_DIAGONALS, Tally, VERTEX_NUDGE_ULPS,
    ZERO_RATE_FLOOR, chart_csv, chart_inputs, chart_rows, chart_svg, chart_table, header_light, pooled,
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
    grid_light::{
        LIGHT_BUFFER_MARGIN_REL, LIGHT_BUFFER_MAX_SIDE, LIGHT_BUFFER_WIDE_CELLS, LightBuffer, LightBufferStats,
        LightCastStats, LightScratch,
    },
    grid_sizing::{
        DEFAULT_TARGET_PER_CELL, GridSizing, MAX_AXIS_BITS, MAX_GRID_BITS, MEDIUM_LIMIT, REPORT_FACTOR, SizeClass,
        TINY_LIMIT, distribute_bits, report_bits,
    },
    grid_sparse::{CellIndexKind, RANK_BITMAP_MAX_BITS},
    grid_traversal::{CastScratch, CastStats, RELEASE_MARGIN_REL, clip_to_box},
    homogeneous::RayParam,
    ray_cylinder::{CylinderEnd, CylinderHit, CylinderPart, ParamSpan, ray_capsule, ray_cylinder},
    ray_sets::{
        BatchOutcome, BruteCaster, BvhCaster, FatCaster, GridCaster, LIGHT_HEIGHT_FRACTION, LIGHT_UP_AXIS, LightCaster,
        SplitMix64, cast_all_hits, cast_light_to_vertices, light_above, light_to_vertex_rays, random_lines,
        stand_in_blocker,
    },
    ray_sphere::{ClosestApproach, SphereHit, ray_point_closest, ray_sphere},
    scene_elements::{INFLATION_EPS_REL, INFLATION_SCENE_REL, SceneElements},
};
pub use imesh::{
    IEdge, IEdgeKind, IMESH_DEGENERATE_FACE_REL, IMESH_GRID_EXTRA_BITS, IMesh, IMeshStats, IVertex, IVertexKind,
};
#[cfg(feature = "harness")]
pub use kernel::ExactKernel;
pub use kernel::{
    Direction, EPS_TEST_ETA, EPS_TEST_MIN_RELATIVE_EPS, FilterStats, FilteredKernel, Kernel, PlainKernel,
    PredicateFamily, Resolution, Sign,
};
pub use lines::{Line, Plane, PluckerLine};
pub use meshing::{
    COLOUR_DECIMALS, Constraint, ConstraintKind, FLAT_FACE_REL, FRACTION_RAMP_AMBIENT, FaceMesh, FaceMeshReport,
    InsertedConstraint, MAX_ARRANGEMENT_ROUNDS, MeshSummary, OFF_PLANE_FACTOR, Region, SNAP_EPS_FACTOR,
    SNAP_MAGNITUDE_FLOOR_REL, SNAP_SIZE_FLOOR_REL, Shade, fraction_colour, mesh_face, mesh_faces, snap_tolerance,
    write_mtl, write_obj, write_obj_coloured, write_obj_with_mtllib,
};
pub use render::{
    AMBIENT, COORDINATE_DECIMALS, DEFAULT_FOV_Y_DEGREES, DEFAULT_HEIGHT, DEFAULT_WIDTH, FRAME_MARGIN, NEAR_FRACTION,
    Projection, SHADING_LEVELS, Stroke, VIEW_AZIMUTH_OFFSET_DEGREES, VIEW_ELEVATION_DEGREES, View, render_svg,
};
pub use scene::{
    CONVEXITY_TOLERANCE, Category, Components, DEFAULT_EPS_FRACTION, DEGENERATE_REL_TOLERANCE, DegeneracyReport,
    EdgeId, Element, FLOOR_HALF_SIZE, FLOOR_OBJECT, FaceId, LayerMemory, LayersBuilt, LoadOptions, LoadReport,
    MAX_ABS_COORDINATE, MAX_RING_SEGMENTS, MAX_TARGET_TRIANGLES, MIN_RING_SEGMENTS, MIN_SPHERE_STACKS,
    NONPLANAR_REL_TOLERANCE, ObjErrorKind, Repair, RepairKind, SAMPLE_LIMIT, SPHERES_OVER_FLOOR, Scene, SceneError,
    SceneObject, TJunction, VertexId, floor_quad, spheres_over_floor, torus, uv_sphere, with_floor,
};
pub use shadows::{
    Arc, ArcKey, CONTACT_DEPTH_EPS, COORDINATE_ROUNDING_EPS, Candidate, Coincident, Graph, LEAK_PROBES,
    MAX_EVENT_ROUNDS, MAX_PIECE_FACES, MAX_SWATH_EVENTS, Midlines, Node, NodeKey, Outcome, OverlapStats, PhaseTimes,
    Piece, Progress, SHADE_END_MARGIN_EPS, ShadingAudit, ShadowRun, SkeletonStats, Violation, arc_pieces,
    assert_well_formed, audit_shading, cast_candidate, cast_candidate_plain, check_graph, edge_pair_candidates,
    edge_parameter, element_name, face_constraints, face_plane, faces_away, generator_name, line_plane,
    midline_natives, nodes_by_generator, point_shade, readable, rounded_point, shade_regions, sharp_shadows,
    silhouette_edges, silhouette_vertices, skeleton, sub_swaths, swath_edges, swath_line, to_json, vertex_candidates,
    viewer_of, was_met,
};
pub use soft::{
    AREA_LIGHT_PLANAR_REL, AREA_LIGHT_SIDE_REL, AREA_LIGHT_TURN_REL, AreaLight, AreaLightError, BOUNDARY_FRACTION_TOL,
    BOUNDARY_PROBE_LIGHT_REL, Boundary, ContactArc, DEFAULT_SAMPLES_PER_SIDE, Discontinuity, ESEE_MAX_TRACE_POINTS,
    ESEE_PARALLEL_REL, ESEE_SPAN_SAMPLES, ESEE_SPAN_TOL, ESEE_TRACE_TOL_EPS, EseeeCandidate, EseeeError,
    HOURGLASS_CHUNKS, HOURGLASS_RANGE_REL, HOURGLASS_SLACK_REL, Hourglass, LIGHT_CONVEXITY_SIN, LIGHT_PLANARITY_REL,
    LightError, LightObject, LightSamples, POLYGON_BOX_SLACK_REL, QUADRIC_FRACTION_STEP, QUADRIC_NOISE_REL,
    QuadricError, QuadricPolyline, SILHOUETTE_FILTER_SLACK_REL, SQUARE_LIGHT_SIDE_DIAGONALS, SoftArc, SoftArcKey,
    SoftCandidate, SoftGraph, SoftNode, SoftNodeKey, SoftRun, SoftStats, SwathKind, TRACE_WALK_FACES,
    TWO_PLANE_TILT_EPS, TwoPlaneSwath, VERTEX_SAMPLES_PER_SIDE, assert_soft_well_formed, audit_soft_shading,
    cast_soft_candidate, check_soft_graph, coplanar_edges, edge_vertex_candidates, ee_swath, esee_line, esee_span,
    esee_spans, eseee_all, eseee_candidates, eseee_silhouettes, eseee_soft_candidates, eseee_triple, hourglass_edges,
    is_planar, light_edge_swaths, light_fully_visible, light_fully_visible_ignoring, light_partly_visible,
    light_vertex_candidates, light_vertex_swaths, may_be_silhouette, may_be_silhouette_from, pseudo_candidates,
    quadric_polyline, quadric_pseudo_candidates, quadric_swaths, receiver_faces, refine_by_value, refine_inner_traces,
    shade_of_fraction, soft_arc_pieces, soft_constraints, soft_face_constraints, soft_readable, soft_shadows,
    soft_skeleton, soft_to_json, square_light_above, support_faces, tag_boundaries, two_plane_candidates,
    two_plane_pairs, two_plane_swaths, vertex_light, visible_fraction,
};
pub use stabbing::{
    Degeneracy, E4_RANK_TOLERANCE_FACTOR, Esl, EslKind, Generator, Light, Stabbing, dee, e4, light_esls, vee,
};
pub use stability::{
    COLOUR_BLOCKED, COLOUR_FALSE_BLOCK, COLOUR_GENERATOR, COLOUR_LEAK, COLOUR_PASSES, COLOUR_UNDECIDED,
    EPS_MAP_HALF_WIDTH, Panel, PanelCounts, PerturbationUnit, RayOutcome, STABILITY_EPS, STABILITY_SIZES,
    StabilityConfig, StabilityMap, StabilityMethod, Verdict, lat_long_sphere, sliver_pyramid, stability_configs,
    stability_csv, stability_map, stability_map_with, stability_png, stability_table, step_ulps,
};
