//! Constrained Delaunay meshing of one receiver face (§6.5, "Constrained Delaunay
//! Triangulation Approach"): the segments where swaths meet the face (shadow boundaries)
//! and the i-edges of contacts and intersections (§6.2, D0 discontinuities) become
//! constraints of a CDT of the face; the sub-faces they cut out are the *regions* on which
//! the radiance is smooth.
//!
//! The report names the weak point of the approach: "such algorithms suffer from
//! robustness issues especially when constraints intersect". Here the face and its
//! constraints are projected to the face plane, clipped, snapped and split at their
//! crossings under one ε rule ([`snap_tolerance`]) before spade sees them, and spade is
//! only called through `try_add_constraint`, which leaves the triangulation unchanged
//! and says so when it cannot insert a segment. What it refuses is counted.

use super::meshing_arrange::{Arrangement, VertexKind, clip_to_polygon};
use super::meshing_plane::FacePlane;
use super::meshing_regions::{RegionsBuilt, regions_of};
use super::meshing_triangulate::{Triangulated, triangulate};
use crate::scene::{FaceId, Scene};
use glam::{DVec2, DVec3};
use serde::Serialize;

/// The snapping tolerance as a multiple of ε: points closer than ε are the same point at
/// this ε. A fat ray of radius ε (§4) cannot pass between them, so no ε-visibility event
/// can separate them either; a constraint shorter than ε is no discontinuity at this ε.
pub const SNAP_EPS_FACTOR: f64 = 1.0;

/// The smallest snapping tolerance, relative to the face's diameter. Projection to the
/// plane, clipping and crossing points carry a rounding error of a few ulps of the face's
/// size (≈ 10⁻¹⁵); 10⁻¹² leaves three orders of magnitude above it, so that points equal
/// up to rounding are merged even when ε is zero or far below the face's precision.
pub const SNAP_SIZE_FLOOR_REL: f64 = 1e-12;

/// The smallest snapping tolerance, relative to the largest coordinate magnitude of the
/// face's corners. A face far from the origin has its points (and its constraints') given
/// to an ulp of their magnitude (1.1·10⁻¹⁶ relative), and lifting a point back to 3D
/// rounds it to that ulp again; 10⁻¹³ is about 450 such ulps, so that two points distinct
/// only through that rounding are merged, and two distinct mesh vertices stay distinct
/// once written in 3D.
pub const SNAP_MAGNITUDE_FLOOR_REL: f64 = 1e-13;

/// A constraint endpoint farther from the face's plane than this many snapping
/// tolerances (plus the face's own deviation from its best-fit plane) does not lie on the
/// face: the constraint is rejected. Constraints are computed on the face's plane, so
/// their endpoints are off it by a few ε at most ("a few ε" is 16 here, generous so that
/// only constraints meant for another face are rejected).
pub const OFF_PLANE_FACTOR: f64 = 16.0;

/// What a constraint stands for (§6.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum ConstraintKind {
    /// A shadow boundary: where a sub-swath meets the receiver (a D1/D2 discontinuity).
    Shadow,
    /// An i-edge of the contacts and intersections (§6.2): a D0 discontinuity. Where a
    /// mesh edge carries both kinds, it is reported as `Contact`, the stronger one.
    Contact,
}

/// A segment on a receiver face along which the radiance is discontinuous (§6.5). Its
/// endpoints lie on the face's plane up to a few ε ([`OFF_PLANE_FACTOR`]); they are
/// projected onto it. They may lie outside the face: the segment is clipped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Constraint {
    /// First endpoint.
    pub a: DVec3,
    /// Second endpoint.
    pub b: DVec3,
    /// What the discontinuity is.
    pub kind: ConstraintKind,
}

/// A region of a meshed face (§6.5): a connected set of triangles bounded by constraint
/// edges and the face's border, on which the radiance is smooth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Region {
    /// A point well inside the region: the incenter of its triangle of largest inradius.
    pub sample: DVec3,
    /// That triangle's inradius: the sample is at least this far from every edge of the
    /// triangle, hence from the region's boundary.
    pub inradius: f64,
    /// The number of triangles of the region.
    pub triangles: usize,
    /// The triangle (index into [`FaceMesh::triangles`]) that holds the sample.
    pub sample_triangle: u32,
    /// The region's area.
    pub area: f64,
}

/// A constraint that went into the mesh, as it was inserted: clipped to the face and with
/// its endpoints snapped (3D, on the face). Every point of it lies within a few snapping
/// tolerances of the mesh's constraint or border edges.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct InsertedConstraint {
    /// Its index in the list given to [`mesh_face`].
    pub index: usize,
    /// First endpoint (snapped).
    pub a: DVec3,
    /// Second endpoint (snapped).
    pub b: DVec3,
}

/// What meshing one face did with its constraints (§6.5). Every constraint given is
/// counted in exactly one of the `constraints_*` outcomes ([`FaceMeshReport::accounted`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct FaceMeshReport {
    /// The face.
    pub face: FaceId,
    /// The snapping tolerance used ([`snap_tolerance`], 3D units).
    pub snap_tolerance: f64,
    /// Whether the face has no area at f64 precision (it is fan-triangulated, one region,
    /// and its constraints are not inserted).
    pub flat_face: bool,
    /// Constraints given.
    pub constraints_given: usize,
    /// Rejected: a non-finite coordinate (before or after projection).
    pub constraints_non_finite: usize,
    /// Rejected: an endpoint off the face's plane by more than [`OFF_PLANE_FACTOR`] tolerances.
    pub constraints_off_plane: usize,
    /// Entirely outside the face (grown by the tolerance).
    pub constraints_clipped_away: usize,
    /// Shorter than the tolerance once clipped and snapped.
    pub constraints_snapped_short: usize,
    /// Inserted: every piece of it is made of constraint or border edges.
    pub constraints_inserted: usize,
    /// Refused by the triangulation (at least one of its pieces); listed in `refused`.
    pub constraints_refused: usize,
    /// Not inserted because the face is flat.
    pub constraints_on_flat_face: usize,
    /// The indices of the refused constraints.
    pub refused: Vec<usize>,
    /// Crossings between constraints (and with the border) resolved by a shared vertex.
    pub crossings: usize,
    /// Points merged with an existing vertex or moved onto the border.
    pub snapped_points: usize,
    /// Extra rounds of crossing resolution that found something.
    pub arrangement_rounds: usize,
    /// Crossings left after the last round (their pieces are refused).
    pub unresolved_crossings: usize,
    /// Pieces (non-crossing segments between vertices) inserted.
    pub pieces_inserted: usize,
    /// Pieces refused by the triangulation.
    pub pieces_refused: usize,
    /// Border pieces refused (regions are then told inside from outside by position).
    pub border_pieces_refused: usize,
    /// Vertices the triangulation refused (coordinates out of its range).
    pub vertices_refused: usize,
}

impl FaceMeshReport {
    /// The number of constraints with an outcome; equals `constraints_given`.
    #[must_use]
    pub fn accounted(&self) -> usize {
        self.constraints_non_finite
            + self.constraints_off_plane
            + self.constraints_clipped_away
            + self.constraints_snapped_short
            + self.constraints_inserted
            + self.constraints_refused
            + self.constraints_on_flat_face
    }
}

/// One receiver face subdivided along its constraints (§6.5).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct FaceMesh {
    /// The face.
    pub face: FaceId,
    /// The face's unit normal (Newell), zero for a flat face.
    pub normal: DVec3,
    /// Vertices on the face: its corners exactly, border points on its sides, inner points
    /// lifted onto its plane.
    pub vertices: Vec<DVec3>,
    /// Triangles, oriented like the face's own vertex order.
    pub triangles: Vec<[u32; 3]>,
    /// The region of each triangle.
    pub triangle_region: Vec<u32>,
    /// The regions, numbered in the order of their first triangle.
    pub regions: Vec<Region>,
    /// The constraint edges inside the face (not on its border), smaller vertex first, sorted.
    pub constraint_edges: Vec<[u32; 2]>,
    /// The kind of each constraint edge.
    pub constraint_edge_kinds: Vec<ConstraintKind>,
    /// The border edges, smaller vertex first, sorted.
    pub border_edges: Vec<[u32; 2]>,
    /// The constraints inserted, as inserted.
    pub inserted: Vec<InsertedConstraint>,
    /// What was done with the constraints.
    pub report: FaceMeshReport,
}

/// The snapping tolerance at this ε for a face of diameter `face_size` whose corners have
/// coordinates of magnitude up to `magnitude`: `max(SNAP_EPS_FACTOR·ε,
/// SNAP_SIZE_FLOOR_REL·face_size, SNAP_MAGNITUDE_FLOOR_REL·magnitude)` (a non-finite or
/// negative argument counts as zero).
#[must_use]
pub fn snap_tolerance(eps: f64, face_size: f64, magnitude: f64) -> f64 {
    let clean = |x: f64| if x.is_finite() && x > 0.0 { x } else { 0.0 };
    let tol = (SNAP_EPS_FACTOR * clean(eps))
        .max(SNAP_SIZE_FLOOR_REL * clean(face_size))
        .max(SNAP_MAGNITUDE_FLOOR_REL * clean(magnitude));
    if tol > 0.0 { tol } else { f64::MIN_POSITIVE }
}

/// Meshes face `f` along `constraints` (§6.5): projection to the face plane, clipping,
/// snapping at [`snap_tolerance`], crossings split, constrained Delaunay triangulation of
/// the border and the pieces (spade, checked insertion only), then the regions. Never
/// panics; a face id out of range gives an empty mesh with every constraint counted as on
/// a flat face.
#[must_use]
pub fn mesh_face(scene: &Scene, f: FaceId, constraints: &[Constraint], eps: f64) -> FaceMesh {
    let corners: Vec<DVec3> = if f.index() < scene.face_count() {
        scene.face_points(f).collect()
    } else {
        Vec::new()
    };
    let plane = FacePlane::new(corners);
    let mut report = FaceMeshReport {
        face: f,
        snap_tolerance: snap_tolerance(eps, plane.diameter, plane.magnitude),
        constraints_given: constraints.len(),
        ..FaceMeshReport::default()
    };
    if plane.flat {
        return flat_mesh(&plane, report);
    }
    let segments = prepare(&plane, constraints, &mut report);
    let mut arr = Arrangement::new(&plane.corners2, report.snap_tolerance * plane.scale);
    let fates = arr.build(&segments);
    record_arrangement(&arr, &mut report);
    let kinds: Vec<ConstraintKind> = constraints.iter().map(|c| c.kind).collect();
    let Some(tri) = triangulate(&arr, &kinds) else {
        report.flat_face = true;
        report.constraints_on_flat_face = constraints.len();
        report.constraints_non_finite = 0;
        report.constraints_off_plane = 0;
        report.constraints_clipped_away = 0;
        return flat_mesh(&plane, report);
    };
    let built = regions_of(&tri.cdt, &arr, tri.border_pieces_refused > 0);
    assemble(&plane, &arr, &segments, &fates, tri, built, report)
}

/// Validates, projects and clips the constraints: `(index, p, q)` in the face's frame.
fn prepare(plane: &FacePlane, constraints: &[Constraint], report: &mut FaceMeshReport) -> Vec<(usize, DVec2, DVec2)> {
    let tol = report.snap_tolerance;
    let max_height = OFF_PLANE_FACTOR * tol + plane.deviation;
    let mut out = Vec::with_capacity(constraints.len());
    for (i, c) in constraints.iter().enumerate() {
        let (p, q) = (plane.project(c.a), plane.project(c.b));
        if !(c.a.is_finite() && c.b.is_finite() && p.is_finite() && q.is_finite()) {
            report.constraints_non_finite += 1;
        } else if !(plane.height(c.a) <= max_height && plane.height(c.b) <= max_height) {
            report.constraints_off_plane += 1;
        } else if let Some((p, q)) = clip_to_polygon(&plane.corners2, p, q, tol * plane.scale) {
            out.push((i, p, q));
        } else {
            report.constraints_clipped_away += 1;
        }
    }
    out
}

/// Copies the arrangement's counts into the report.
fn record_arrangement(arr: &Arrangement, report: &mut FaceMeshReport) {
    report.crossings = arr.stats.crossings;
    report.snapped_points = arr.stats.snapped_points;
    report.arrangement_rounds = arr.stats.rounds;
    report.unresolved_crossings = arr.stats.unresolved;
}

/// The mesh of a flat face (or one with fewer than three corners): a fan of its corners,
/// one region, no constraint inserted.
fn flat_mesh(plane: &FacePlane, mut report: FaceMeshReport) -> FaceMesh {
    report.flat_face = true;
    report.constraints_on_flat_face = report.constraints_given;
    let n = plane.corners3.len() as u32;
    let triangles: Vec<[u32; 3]> = (1..n.saturating_sub(1)).map(|i| [0, i, i + 1]).collect();
    let count = plane.corners3.len().max(1) as f64;
    let centroid = plane.corners3.iter().copied().sum::<DVec3>() / count;
    let regions = if triangles.is_empty() {
        Vec::new()
    } else {
        vec![Region {
            sample: centroid,
            inradius: 0.0,
            triangles: triangles.len(),
            sample_triangle: 0,
            area: super::meshing_plane::newell_normal(&plane.corners3).length() * 0.5,
        }]
    };
    FaceMesh {
        face: report.face,
        normal: plane.normal,
        vertices: plane.corners3.clone(),
        triangle_region: vec![0; triangles.len()],
        triangles,
        regions,
        report,
        ..FaceMesh::default()
    }
}

/// The 3D position of an arrangement vertex: a corner exactly, a side point on the
/// scene's edge, an inner point on the plane.
fn lift_vertex(plane: &FacePlane, arr: &Arrangement, id: u32) -> DVec3 {
    let i = id as usize;
    match arr.kinds.get(i) {
        Some(VertexKind::Corner(c)) => plane.corners3.get(*c).copied().unwrap_or(plane.origin),
        Some(VertexKind::Side { edge, t }) => plane.lift_on_side(*edge, *t),
        _ => plane.lift(arr.points.get(i).copied().unwrap_or(DVec2::ZERO)),
    }
}

/// Puts the mesh together and settles each constraint's outcome.
fn assemble(
    plane: &FacePlane,
    arr: &Arrangement,
    segments: &[(usize, DVec2, DVec2)],
    fates: &[Option<(u32, u32)>],
    tri: Triangulated,
    built: RegionsBuilt,
    mut report: FaceMeshReport,
) -> FaceMesh {
    report.pieces_inserted = tri.pieces_inserted;
    report.pieces_refused = tri.refused_pieces.len();
    report.border_pieces_refused = tri.border_pieces_refused;
    report.vertices_refused = tri.vertices_refused;
    let mut refused: Vec<usize> = tri
        .refused_pieces
        .iter()
        .filter_map(|key| arr.pieces.get(key))
        .flat_map(|piece| piece.sources.iter().copied())
        .collect();
    refused.sort_unstable();
    refused.dedup();
    report.refused = refused;
    let inserted = settle(plane, arr, segments, fates, &mut report);
    let vertices = tri
        .vertex_of_handle
        .iter()
        .map(|&id| lift_vertex(plane, arr, id))
        .collect();
    FaceMesh {
        face: report.face,
        normal: plane.normal,
        vertices,
        triangles: built.triangles,
        triangle_region: built.triangle_region,
        regions: built.regions.iter().map(|r| r.to_region(plane)).collect(),
        constraint_edges: tri.constraint_edges,
        constraint_edge_kinds: tri.constraint_edge_kinds,
        border_edges: tri.border_edges,
        inserted,
        report,
    }
}

/// Counts each clipped constraint as snapped short, refused (listed in
/// `report.refused`, sorted) or inserted, and returns the inserted ones as inserted.
fn settle(
    plane: &FacePlane,
    arr: &Arrangement,
    segments: &[(usize, DVec2, DVec2)],
    fates: &[Option<(u32, u32)>],
    report: &mut FaceMeshReport,
) -> Vec<InsertedConstraint> {
    let mut inserted = Vec::new();
    for (&(index, _, _), fate) in segments.iter().zip(fates) {
        match fate {
            None => report.constraints_snapped_short += 1,
            Some(_) if report.refused.binary_search(&index).is_ok() => report.constraints_refused += 1,
            Some((a, b)) => {
                report.constraints_inserted += 1;
                let (a, b) = (lift_vertex(plane, arr, *a), lift_vertex(plane, arr, *b));
                inserted.push(InsertedConstraint { index, a, b });
            }
        }
    }
    inserted
}

/// Meshes every face of the scene (§6.5); `constraints[i]` are the constraints of face
/// `i` (faces beyond the list have none). Faces are meshed in parallel; the output is in
/// face order and does not depend on the number of threads.
#[must_use]
pub fn mesh_faces(scene: &Scene, constraints: &[Vec<Constraint>], eps: f64) -> Vec<FaceMesh> {
    use rayon::prelude::*;
    let faces: Vec<FaceId> = scene.face_ids().collect();
    faces
        .into_par_iter()
        .map(|f| {
            let list = constraints.get(f.index()).map_or(&[][..], Vec::as_slice);
            mesh_face(scene, f, list, eps)
        })
        .collect()
}
