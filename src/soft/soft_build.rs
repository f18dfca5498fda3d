//! The soft-shadow skeleton of an area light (§6.4): its ESLs enumerated and cast, its
//! swaths partitioned and validated, and the arcs tagged with the shadow boundary they
//! are.

use std::time::Instant;

use glam::DVec3;
use rayon::prelude::*;

use super::soft_enumerate::{
    SoftCandidate, cast_soft_candidate, edge_vertex_candidates, light_vertex_candidates, may_be_silhouette,
    pseudo_candidates,
};
use super::soft_esee::{eseee_soft_candidates, quadric_pseudo_candidates, quadric_swaths};
use super::soft_graph::{Boundary, ContactArc, SoftArc, SoftGraph, SoftNode};
use super::soft_light::{AreaLight, support_faces};
use super::soft_receiver::in_face;
use super::soft_swath::{light_edge_swaths, light_vertex_swaths};
use super::soft_twoplane::{two_plane_candidates, two_plane_swaths};
use crate::casting::GridHits;
use crate::casting::LightHits;
use crate::kernel::Kernel;
use crate::scene::{EdgeId, Element, FaceId, Scene, VertexId};
use crate::shadows::{PhaseTimes, Progress, face_plane};

/// Counts of one soft skeleton construction.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct SoftStats {
    /// Faces supporting the light (ignored by the casts).
    pub support_faces: usize,
    /// Silhouette edges seen from the light vertices, summed over the vertices.
    pub silhouette_edges: usize,
    /// Scene vertices that may be silhouettes for some point of some light edge.
    pub candidate_vertices: usize,
    /// VsV and VsEE candidates cast.
    pub vertex_candidates: usize,
    /// EsVE candidates cast.
    pub edge_vertex_candidates: usize,
    /// Pseudo-ESL candidates cast.
    pub pseudo_candidates: usize,
    /// EsEEE candidates cast (the hourglass enumeration).
    pub eseee_candidates: usize,
    /// Pseudo-ESL candidates of the EsEE swaths cast (where a face plane at one of
    /// their edges crosses the light edge).
    pub quadric_pseudo_candidates: usize,
    /// Pseudo-ESL candidates cutting the two-plane swaths (from each swath's apex
    /// through its edge and another edge) cast.
    pub two_plane_candidates: usize,
    /// Light edges the EsEEE enumeration refused (a degenerate edge, or an ε the grid
    /// cannot serve).
    pub eseee_refused_edges: usize,
    /// Nodes (valid or crossing).
    pub nodes: usize,
    /// Arcs (validated sub-swaths).
    pub arcs: usize,
    /// Time per phase.
    pub times: PhaseTimes,
}

/// The soft-shadow skeleton of `light` over the scene of `hits` at `eps` (§6.4): the
/// VsV, VsEE, EsVE, EsEEE and pseudo-ESL candidates cast through the scene without the
/// faces supporting the light ([`support_faces`]), then the VsE, EsV, two-plane and
/// EsEE swaths partitioned by their nodes and validated. Arcs carry their order of discontinuity; their
/// boundary is left unknown ([`tag_boundaries`] sets it). Parallel; the output is the
/// same for any thread count.
pub fn soft_skeleton<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    eps: f64,
    progress: &dyn Progress,
) -> (SoftGraph, SoftStats) {
    let scene = hits.scene();
    let mut stats = SoftStats::default();
    // The skeletons of the light's vertices (VsV, VsEE) and the lit and umbra tests
    // cast along lines from those vertices.
    hits.prepare_point_lights(light.vertices());
    let support = support_faces(scene, light, eps);
    stats.support_faces = support.len();
    let lhits = LightHits::new(hits, support.clone());

    let start = Instant::now();
    let (per_vertex, candidates) = enumerate_candidates(k, hits, light, eps, progress, &mut stats);
    stats.times.enumeration = start.elapsed();

    let start = Instant::now();
    let nodes = cast_candidates(k, (hits, &lhits), light, &candidates, eps, progress, &mut stats);
    stats.nodes = nodes.len();
    stats.times.casting = start.elapsed();

    let start = Instant::now();
    progress.phase("swaths", light.len() as u64);
    let vs: Vec<Vec<SoftArc>> = per_vertex
        .par_iter()
        .enumerate()
        .map(|(i, silhouettes)| {
            progress.tick(1);
            light_vertex_swaths(k, scene, &lhits, light, (i, silhouettes), &nodes, eps)
        })
        .collect();
    let mut arcs: Vec<SoftArc> = vs.into_iter().flatten().collect();
    arcs.extend(light_edge_swaths(k, scene, &lhits, light, &nodes, eps));
    arcs.extend(two_plane_swaths(k, scene, &lhits, light, &nodes, eps));
    arcs.extend(quadric_swaths(k, scene, &lhits, light, &nodes, eps));
    let mut graph = SoftGraph {
        light: light.clone(),
        eps,
        support,
        nodes,
        arcs: Vec::new(),
        contacts: Vec::new(),
    };
    arcs.sort_by_cached_key(|a| graph.arc_key(a));
    arcs.dedup_by(|x, y| graph.arc_key(x) == graph.arc_key(y));
    graph.arcs = arcs;
    stats.arcs = graph.arcs.len();
    stats.times.swaths = start.elapsed();
    (graph, stats)
}

/// The enumeration phase: the silhouette edges of each light vertex, and every
/// candidate (VsV and VsEE of the light's vertices, EsVE, pseudo-ESLs, EsEEE).
fn enumerate_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    eps: f64,
    progress: &dyn Progress,
    stats: &mut SoftStats,
) -> (Vec<Vec<EdgeId>>, Vec<SoftCandidate>) {
    progress.phase("enumerate", light.len() as u64);
    let per_vertex: Vec<(Vec<EdgeId>, Vec<SoftCandidate>)> = (0..light.len())
        .into_par_iter()
        .map(|i| {
            progress.tick(1);
            light_vertex_candidates(k, hits, light, i, eps)
        })
        .collect();
    stats.silhouette_edges = per_vertex.iter().map(|(s, _)| s.len()).sum();
    let (silhouettes, vertex_candidates): (Vec<_>, Vec<_>) = per_vertex.into_iter().unzip();
    let mut candidates: Vec<SoftCandidate> = vertex_candidates.into_iter().flatten().collect();
    stats.vertex_candidates = candidates.len();
    let (ev, pseudo) = edge_candidates(k, hits, light, eps, stats);
    candidates.extend(ev);
    candidates.extend(pseudo);
    let (eseee, refused) = eseee_soft_candidates(k, hits, light, eps);
    stats.eseee_candidates = eseee.len();
    stats.eseee_refused_edges = refused;
    candidates.extend(eseee);
    (silhouettes, candidates)
}

/// The casting phase: the candidates cast, then the pseudo-ESLs of the quadric swaths
/// and the two-plane cuts found from the nodes, cast too; the nodes in key order, one
/// per key.
fn cast_candidates<K: Kernel + ?Sized>(
    k: &K,
    (hits, lhits): (&GridHits<'_, K>, &LightHits<'_, GridHits<'_, K>>),
    light: &AreaLight,
    candidates: &[SoftCandidate],
    eps: f64,
    progress: &dyn Progress,
    stats: &mut SoftStats,
) -> Vec<SoftNode> {
    let scene = hits.scene();
    progress.phase("cast", candidates.len() as u64);
    let mut nodes: Vec<SoftNode> = candidates
        .par_iter()
        .filter_map(|c| {
            progress.tick(1);
            cast_soft_candidate(k, scene, lhits, c, eps)
        })
        .collect();
    let mut pseudo = quadric_pseudo_candidates(scene, light, &nodes, eps);
    stats.quadric_pseudo_candidates = pseudo.len();
    let cuts = two_plane_candidates(k, hits, light, &nodes, eps);
    stats.two_plane_candidates = cuts.len();
    pseudo.extend(cuts);
    // A pseudo-ESL of a quadric swath in a face's plane and the cut of that plane's
    // two-plane swath through the same two edges are one line: keep the first.
    let mut seen = std::collections::BTreeSet::new();
    pseudo.retain(|c| seen.insert((c.generators.clone(), c.plane_face)));
    nodes.extend(
        pseudo
            .par_iter()
            .filter_map(|c| cast_soft_candidate(k, scene, lhits, c, eps))
            .collect::<Vec<_>>(),
    );
    nodes.sort_by_cached_key(SoftNode::key);
    nodes.dedup_by_key(|n| n.key());
    nodes
}

/// The EsVE and pseudo-ESL candidates of the scene vertices in front of the light that
/// may be silhouettes for some point of a light edge ([`may_be_silhouette`]).
fn edge_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    eps: f64,
    stats: &mut SoftStats,
) -> (Vec<SoftCandidate>, Vec<SoftCandidate>) {
    let scene = hits.scene();
    let n = light.len();
    let front: Vec<VertexId> = (0..scene.vertex_count() as u32)
        .map(VertexId)
        .filter(|&v| (scene.vertex(v) - light.centroid()).dot(light.normal()) > eps)
        .collect();
    let pairs: Vec<(usize, VertexId)> = front
        .par_iter()
        .flat_map_iter(|&v| {
            (0..n)
                .filter(move |&j| may_be_silhouette(k, scene, v, light.edge(j), eps))
                .map(move |j| (j, v))
        })
        .collect();
    let mut vertices: Vec<VertexId> = pairs.iter().map(|p| p.1).collect();
    vertices.dedup();
    stats.candidate_vertices = vertices.len();
    let ev: Vec<SoftCandidate> = pairs
        .par_iter()
        .flat_map_iter(|&p| edge_vertex_candidates(k, hits, light, p, eps))
        .collect();
    let pseudo: Vec<SoftCandidate> = vertices
        .par_iter()
        .flat_map_iter(|&v| pseudo_candidates(scene, light, v, eps))
        .collect();
    stats.edge_vertex_candidates = ev.len();
    stats.pseudo_candidates = pseudo.len();
    (ev, pseudo)
}

/// The probe distance of [`tag_boundaries`], relative to the light's diagonal: the
/// penumbra around an occluder's shadow is about the light's size times the ratio of
/// the occluder–receiver and light–occluder distances wide, so probes 1% of the light's
/// size from an arc stay in the regions next to it unless the occluder is within about
/// 1% of that ratio of its receiver (a contact, where the regions are D0-bounded).
pub const BOUNDARY_PROBE_LIGHT_REL: f64 = 1e-2;

/// A visible fraction within this of 1 counts as the whole light seen, within this of
/// 0 as nothing seen: the fraction functions sum or integrate per-sample visibility,
/// whose rounding is far below it.
pub const BOUNDARY_FRACTION_TOL: f64 = 1e-9;

/// Tags each arc on a receiver face with the boundary it is (§6.4), from
/// `fraction(face, point)`, the visible fraction of the light at a point of a face,
/// evaluated [`BOUNDARY_PROBE_LIGHT_REL`] light diagonals on each side of the arc's
/// receiver point, across the arc within its receiver face: the whole light on one
/// side and not on the other is the penumbra boundary, nothing on one side and some
/// on the other the umbra boundary, some but not all on both sides inner, and nothing
/// (everything) on both sides inside the umbra (the lit region). Arcs received by an edge or a
/// vertex, or whose probes leave the face, keep `None`. The contact arcs are tagged the
/// same way, probed across their segment at its middle. Parallel over arcs.
pub fn tag_boundaries(scene: &Scene, graph: &mut SoftGraph, fraction: &(dyn Fn(FaceId, DVec3) -> f64 + Sync)) {
    let delta = BOUNDARY_PROBE_LIGHT_REL * graph.light.diagonal();
    let tags: Vec<Option<Boundary>> = graph
        .arcs
        .par_iter()
        .map(|a| arc_boundary(scene, &graph.light, a, delta, fraction))
        .collect();
    for (a, t) in graph.arcs.iter_mut().zip(tags) {
        a.boundary = t;
    }
    let tags: Vec<Option<Boundary>> = graph
        .contacts
        .par_iter()
        .map(|c| contact_boundary(scene, c, delta, fraction))
        .collect();
    for (c, t) in graph.contacts.iter_mut().zip(tags) {
        c.boundary = t;
    }
}

/// The boundary a contact segment is, from probes across it at its middle, in its
/// receiver's plane.
fn contact_boundary(
    scene: &Scene,
    c: &ContactArc,
    delta: f64,
    fraction: &(dyn Fn(FaceId, DVec3) -> f64 + Sync),
) -> Option<Boundary> {
    let n = face_plane(scene, c.receiver).1.try_normalize()?;
    let [a, b] = c.segment;
    let across = n.cross(b - a).try_normalize()?;
    boundary_across(scene, c.receiver, 0.5 * (a + b), across, delta, fraction)
}

fn arc_boundary(
    scene: &Scene,
    light: &AreaLight,
    arc: &SoftArc,
    delta: f64,
    fraction: &(dyn Fn(FaceId, DVec3) -> f64 + Sync),
) -> Option<Boundary> {
    let Element::Face(f) = arc.receiver else {
        return None;
    };
    let (p0, n) = face_plane(scene, f);
    let n = n.try_normalize()?;
    let swath = swath_normal(scene, light, arc)?;
    let across = (swath - n * swath.dot(n)).try_normalize()?;
    let r = arc.receiver_point - n * (arc.receiver_point - p0).dot(n);
    boundary_across(scene, f, r, across, delta, fraction)
}

/// The boundary at `r` on face `f` from the fractions `delta` away on each side along
/// `across`; `None` when a probe leaves the face.
fn boundary_across(
    scene: &Scene,
    f: FaceId,
    r: DVec3,
    across: DVec3,
    delta: f64,
    fraction: &(dyn Fn(FaceId, DVec3) -> f64 + Sync),
) -> Option<Boundary> {
    let n = face_plane(scene, f).1.try_normalize()?;
    let (a, b) = (r + across * delta, r - across * delta);
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    if !in_face(&pts, n, a) || !in_face(&pts, n, b) {
        return None;
    }
    let (fa, fb) = (fraction(f, a), fraction(f, b));
    let lit = |x: f64| x >= 1.0 - BOUNDARY_FRACTION_TOL;
    let dark = |x: f64| x <= BOUNDARY_FRACTION_TOL;
    Some(if lit(fa) != lit(fb) {
        Boundary::Penumbra
    } else if dark(fa) != dark(fb) {
        Boundary::Umbra
    } else if dark(fa) {
        Boundary::InUmbra
    } else if lit(fa) {
        Boundary::InLit
    } else {
        Boundary::Inner
    })
}

/// The normal of the swath's surface at the arc's midline: the plane of the midline
/// and, for VsE and TwoPlane, the scene edge; for EsV, the light edge; for a quadric
/// swath, the chord of its samples.
fn swath_normal(scene: &Scene, light: &AreaLight, arc: &SoftArc) -> Option<DVec3> {
    use super::soft_graph::SwathKind;
    use crate::stabbing::Generator;
    let d = arc.midline.dir();
    let along = match (arc.kind, arc.swath.as_slice()) {
        (SwathKind::VsE | SwathKind::TwoPlane, [_, Generator::Edge(e)]) => {
            let [a, b] = scene.edge_points(*e);
            b - a
        }
        (SwathKind::EsV, [Generator::LightEdge(j), ..]) => {
            let [p, q] = light.edge(*j as usize);
            q - p
        }
        (SwathKind::EsEE, _) => {
            let [a, b] = [arc.samples.first()?, arc.samples.last()?];
            *b - *a
        }
        _ => return None,
    };
    d.cross(along).try_normalize()
}
