//! The face-hit classification of fig. 4.6 (definition 9).

use glam::DVec3;

use crate::kernel::Kernel;
use crate::lines::Line;
use crate::scene::{FaceId, Scene};

/// How a fat line meets a face (§4.2, figs. 4.4–4.6). Indices are positions in the
/// face's vertex cycle; edge `i` joins vertices `i` and `i + 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum FaceHit {
    /// No vertex, no edge within ε, and the line misses the face.
    No,
    /// The line crosses the face's main frame, farther than ε from its boundary.
    Full,
    /// Exactly one vertex within ε, and no edge other than the two at that vertex.
    Vertex(usize),
    /// Exactly one edge within ε, and none of its vertices.
    Edge(usize),
    /// Anything else (several vertices, several edges, a vertex and a far edge):
    /// decided by the multiface (§4.3).
    Special,
}

impl FaceHit {
    /// Whether the line ε-hits the face at all.
    #[inline]
    #[must_use]
    pub fn is_hit(self) -> bool {
        self != FaceHit::No
    }
}

/// Fig. 4.6 on a face given by its vertex cycle.
#[must_use]
pub fn face_hit_points<K: Kernel + ?Sized>(k: &K, poly: &[DVec3], line: Line, eps: f64) -> FaceHit {
    let n = poly.len();
    let mut stack = [false; 16];
    let mut heap = Vec::new();
    let hits: &mut [bool] = if n <= stack.len() {
        &mut stack[..n]
    } else {
        heap.resize(n, false);
        &mut heap
    };
    let (mut hit_vertices, mut vertex) = (0, 0);
    for (i, p) in poly.iter().enumerate() {
        hits[i] = k.vertex_hit(*p, line, eps);
        if hits[i] {
            hit_vertices += 1;
            vertex = i;
        }
    }
    let (mut hit_edges, mut edge) = (0, 0);
    for i in 0..n {
        let j = (i + 1) % n;
        if !hits[i] && !hits[j] && k.edge_hit(poly[i], poly[j], line, eps) {
            hit_edges += 1;
            edge = i;
        }
    }
    match (hit_vertices, hit_edges) {
        (0, 0) if k.crosses_polygon(line, poly) => FaceHit::Full,
        (0, 0) => FaceHit::No,
        (1, 0) => FaceHit::Vertex(vertex),
        (0, 1) => FaceHit::Edge(edge),
        _ => FaceHit::Special,
    }
}

/// Fig. 4.6 on a face of the scene.
#[must_use]
pub fn face_hit<K: Kernel + ?Sized>(k: &K, scene: &Scene, f: FaceId, line: Line, eps: f64) -> FaceHit {
    let ids = scene.face(f);
    let mut stack = [DVec3::ZERO; STACK_POLYGON];
    if ids.len() <= STACK_POLYGON {
        for (slot, v) in stack.iter_mut().zip(ids) {
            *slot = scene.vertex(*v);
        }
        return face_hit_points(k, &stack[..ids.len()], line, eps);
    }
    let poly: Vec<DVec3> = scene.face_points(f).collect();
    face_hit_points(k, &poly, line, eps)
}

/// Faces of up to this many corners are tested from a stack buffer (the casting
/// decides face hits for every candidate face, mostly triangles and quads).
const STACK_POLYGON: usize = 16;
