//! The oracle's own mesh connectivity, built by brute force from indices.

use crate::error::OracleError;
use crate::exact_number::{P3, V3, points};
use crate::silhouette::edge_follower;

/// An indexed polygon mesh: vertex positions and faces as vertex-id cycles.
///
/// Every face needs at least three vertices and in-range ids; winding may be
/// inconsistent and edges may have any number of faces (non-manifold).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<P3>,
    /// Faces, each a cycle of vertex ids.
    pub faces: Vec<Vec<u32>>,
}

/// One occurrence of an undirected edge in a face: the face id and the
/// positions of the edge's two endpoints (smaller id first) in its cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct EdgeUse {
    pub(crate) face: u32,
    pub(crate) a_pos: usize,
    pub(crate) b_pos: usize,
}

/// A validated mesh with exact vertex positions.
pub(crate) struct ExactMesh<'m> {
    pub(crate) mesh: &'m Mesh,
    pub(crate) points: Vec<V3>,
}

impl<'m> ExactMesh<'m> {
    /// Checks every face and converts every vertex exactly.
    pub(crate) fn new(mesh: &'m Mesh) -> Result<Self, OracleError> {
        let nv = mesh.vertices.len();
        for (face, cycle) in (0u32..).zip(&mesh.faces) {
            if cycle.len() < 3 {
                return Err(OracleError::FaceTooSmall { face });
            }
            if let Some(&vertex) = cycle.iter().find(|&&v| v as usize >= nv) {
                return Err(OracleError::FaceVertexOutOfRange { face, vertex });
            }
        }
        Ok(Self {
            mesh,
            points: points(&mesh.vertices)?,
        })
    }

    /// The vertex-id cycle of face `f`, or an error if out of range.
    pub(crate) fn face(&self, f: u32) -> Result<&'m [u32], OracleError> {
        self.mesh
            .faces
            .get(f as usize)
            .map(Vec::as_slice)
            .ok_or(OracleError::FaceOutOfRange { face: f })
    }

    /// Checks a vertex id.
    pub(crate) fn check_vertex(&self, v: u32) -> Result<(), OracleError> {
        if (v as usize) < self.points.len() {
            Ok(())
        } else {
            Err(OracleError::VertexOutOfRange { vertex: v })
        }
    }

    /// The exact points of a validated face cycle, in cycle order.
    pub(crate) fn face_points(&self, cycle: &[u32]) -> Vec<&V3> {
        cycle.iter().map(|&v| &self.points[v as usize]).collect()
    }

    /// The exact point of vertex `v` (`v` must be valid).
    pub(crate) fn point(&self, v: u32) -> &V3 {
        &self.points[v as usize]
    }

    /// Every face, as `(id, cycle)`.
    pub(crate) fn faces(&self) -> impl Iterator<Item = (u32, &'m [u32])> + '_ {
        (0u32..).zip(self.mesh.faces.iter().map(Vec::as_slice))
    }

    /// Every face containing the undirected edge `{a, b}` (`a < b`) as two
    /// consecutive vertices, with the first such position in its cycle.
    pub(crate) fn edge_uses(&self, a: u32, b: u32) -> Vec<EdgeUse> {
        self.faces()
            .filter_map(|(face, cycle)| {
                let (a_pos, b_pos) = edge_positions(cycle, a, b)?;
                Some(EdgeUse { face, a_pos, b_pos })
            })
            .collect()
    }
}

/// The edges of a cycle as ordered pairs `(min id, max id)`, one per cycle position.
pub(crate) fn cycle_edges(cycle: &[u32]) -> impl Iterator<Item = (u32, u32)> + '_ {
    let n = cycle.len();
    (0..n).map(move |i| {
        let (u, v) = (cycle[i], cycle[(i + 1) % n]);
        (u.min(v), u.max(v))
    })
}

/// The first positions of `a` and `b` as consecutive vertices of `cycle`.
fn edge_positions(cycle: &[u32], a: u32, b: u32) -> Option<(usize, usize)> {
    let n = cycle.len();
    (0..n).find_map(|i| {
        let j = (i + 1) % n;
        match (cycle[i], cycle[j]) {
            (u, v) if u == a && v == b => Some((i, j)),
            (u, v) if u == b && v == a => Some((j, i)),
            _ => None,
        }
    })
}

/// The position following the edge at `(a_pos, b_pos)` in an `n`-cycle.
pub(crate) fn use_follower(n: usize, u: &EdgeUse) -> usize {
    edge_follower(n, u.a_pos, u.b_pos).unwrap_or((u.b_pos + 1) % n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad_pair() -> Mesh {
        Mesh {
            vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
            faces: vec![vec![0, 1, 2], vec![0, 2, 3], vec![2, 0, 1]],
        }
    }

    #[test]
    fn edge_uses_in_both_windings() {
        let m = quad_pair();
        let em = ExactMesh::new(&m).expect("valid");
        let uses = em.edge_uses(0, 2);
        let faces: Vec<u32> = uses.iter().map(|u| u.face).collect();
        assert_eq!(faces, vec![0, 1, 2]);
        assert_eq!((uses[0].a_pos, uses[0].b_pos), (0, 2));
        assert_eq!((uses[2].a_pos, uses[2].b_pos), (1, 0));
        assert_eq!(
            cycle_edges(&[3, 1, 2]).collect::<Vec<_>>(),
            vec![(1, 3), (1, 2), (2, 3)]
        );
    }

    #[test]
    fn invalid_meshes() {
        let mut m = quad_pair();
        m.faces.push(vec![0, 1]);
        assert_eq!(ExactMesh::new(&m).err(), Some(OracleError::FaceTooSmall { face: 3 }));
        m.faces[3] = vec![0, 1, 9];
        let err = ExactMesh::new(&m).err();
        assert_eq!(err, Some(OracleError::FaceVertexOutOfRange { face: 3, vertex: 9 }));
        m.faces.pop();
        m.vertices[1][2] = f64::INFINITY;
        assert_eq!(ExactMesh::new(&m).err(), Some(OracleError::NonFinite));
    }
}
