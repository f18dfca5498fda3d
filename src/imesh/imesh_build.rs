//! Building the i-mesh (report §6.2): candidate face pairs from the grid, the pairs that
//! share a vertex set aside (connectivity, not contact), every remaining pair tested in
//! parallel, and the findings merged into sorted, deduplicated i-vertices and i-edges.

use super::imesh_candidates::candidate_pairs;
use super::imesh_geometry::FaceTable;
use super::imesh_keys::{Ctx, Key, edge_kind, vertex_kind, vertex_point};
use super::imesh_pair::{EdgeRecord, Found, process_pair};
use super::imesh_types::{IEdge, IEdgeKind, IMesh, IMeshStats, IVertex, IVertexKind, faces_of};
use crate::scene::{Element, FaceId, Scene};
use rayon::prelude::*;
use std::cmp::Ordering;

/// Face pairs tested by one parallel task.
const PAIRS_PER_TASK: usize = 4096;

impl IMesh {
    /// The i-mesh of `scene` at `eps` (report §6.2): every contact and intersection
    /// between faces, edges and vertices that share no vertex, at the same ε as the
    /// visibility predicates. Deterministic: the same scene and ε give the same mesh,
    /// its elements sorted by their element pairs.
    ///
    /// Vertices used by no face take no part. A negative or non-finite `eps` gives an
    /// empty mesh. Builds layer 2 of the scene (the edges).
    #[must_use]
    pub fn build(scene: &Scene, eps: f64) -> IMesh {
        if !(eps.is_finite() && eps >= 0.0) {
            return IMesh::empty(eps, scene.face_count());
        }
        let faces = FaceTable::new(scene, eps);
        let ctx = Ctx {
            faces: &faces,
            eps,
            eps2: eps * eps,
        };
        let candidates = candidate_pairs(&faces);
        let tested: Vec<(u32, u32)> = candidates
            .par_iter()
            .copied()
            .filter(|&(f, g)| !faces.share_vertex(FaceId(f), FaceId(g)))
            .collect();
        let found = tested
            .par_chunks(PAIRS_PER_TASK)
            .map(|chunk| {
                let mut out = Found::default();
                for &(f, g) in chunk {
                    process_pair(&ctx, FaceId(f), FaceId(g), &mut out);
                }
                out
            })
            .reduce(Found::default, |mut a, b| {
                a.append(b);
                a
            });
        let mut mesh = assemble(scene, &faces, found, eps);
        mesh.stats.candidate_pairs = candidates.len();
        mesh.stats.tested_pairs = tested.len();
        mesh
    }

    /// The mesh of no contact.
    fn empty(eps: f64, faces: usize) -> IMesh {
        IMesh {
            eps,
            vertices: Vec::new(),
            edges: Vec::new(),
            by_face: Vec::new(),
            stats: IMeshStats {
                faces,
                ..IMeshStats::default()
            },
        }
    }
}

/// The sorted, deduplicated i-vertices and i-edges of the findings.
fn assemble(scene: &Scene, faces: &FaceTable, mut found: Found, eps: f64) -> IMesh {
    found.vertices.par_sort_unstable();
    found.vertices.dedup();
    let vertices: Vec<IVertex> = found
        .vertices
        .iter()
        .map(|key| IVertex {
            kind: vertex_kind(key),
            elements: *key,
            point: vertex_point(scene, faces, key),
        })
        .collect();
    found.edges.par_sort_unstable_by(record_order);
    found.edges.dedup_by(|a, b| a.elements == b.elements);
    let index = |key: &Key| found.vertices.binary_search(key).map_or(u32::MAX, |i| i as u32);
    let edges: Vec<IEdge> = found
        .edges
        .iter()
        .map(|r| IEdge {
            kind: edge_kind(&r.elements),
            elements: r.elements,
            ends: r.ends.map(|k| index(&k)),
            points: r.points,
        })
        .collect();
    let mut by_face: Vec<(FaceId, u32)> = edges
        .iter()
        .enumerate()
        .flat_map(|(i, e)| faces_of(e).map(move |f| (f, i as u32)))
        .collect();
    by_face.sort_unstable();
    let stats = count(scene.face_count(), &vertices, &edges, &found);
    IMesh {
        eps,
        vertices,
        edges,
        by_face,
        stats,
    }
}

/// A total order of candidate i-edges: by elements, then ends, then the points' bits, so
/// that the one kept for an element pair never depends on the order of the findings.
fn record_order(a: &EdgeRecord, b: &EdgeRecord) -> Ordering {
    let bits = |r: &EdgeRecord| r.points.map(|p| p.to_array().map(f64::to_bits));
    (a.elements, a.ends)
        .cmp(&(b.elements, b.ends))
        .then_with(|| bits(a).cmp(&bits(b)))
}

/// The counts of a mesh.
fn count(faces: usize, vertices: &[IVertex], edges: &[IEdge], found: &Found) -> IMeshStats {
    let contact_vertices = vertices.iter().filter(|v| v.kind == IVertexKind::Contact).count();
    let on_faces = |e: &&IEdge| e.kind == IEdgeKind::Contact && matches!(e.elements[1], Element::Face(_));
    let contact_edges_on_faces = edges.iter().filter(on_faces).count();
    let intersection_edges = edges.iter().filter(|e| e.kind == IEdgeKind::Intersection).count();
    IMeshStats {
        faces,
        candidate_pairs: 0,
        tested_pairs: 0,
        contact_vertices,
        intersection_vertices: vertices.len() - contact_vertices,
        contact_edges_on_faces,
        contact_edges_along_edges: edges.len() - contact_edges_on_faces - intersection_edges,
        intersection_edges,
        unresolved_ends: found.unresolved_ends,
        exact_signs: found.exact_signs,
    }
}
