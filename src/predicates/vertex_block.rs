//! Vertex block/generate (§4.2, figs. 4.7–4.8; definition 12).

use glam::DVec3;

use super::coverage::{Sector, sectors_cover};
use super::face_hit::{FaceHit, face_hit};
use crate::kernel::{Direction, Kernel};
use crate::lines::Line;
use crate::scene::{Scene, VertexId};

/// Whether an element blocks a fat ray or lets it pass as a generator (§3.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum BlockOrGenerate {
    /// The ray is ε-blocked: no path around the element inside the ε-cylinder.
    Block,
    /// The ray grazes the element: it is tangent, the element generates the event.
    Generate,
}

/// The sectors of the faces around `v` that take part in its block/generate test:
/// those vertex-hit at `v` itself (fig. 4.8), each the projected angle of the face at
/// `v` (fig. 4.7).
#[must_use]
pub fn vertex_sectors<K: Kernel + ?Sized>(k: &K, scene: &Scene, v: VertexId, line: Line, eps: f64) -> Vec<Sector> {
    let r = Direction::of_line(line);
    let c = scene.vertex(v);
    scene
        .vertex_faces(v)
        .iter()
        .filter_map(|&f| {
            let ids = scene.face(f);
            let i = ids.iter().position(|&w| w == v)?;
            if face_hit(k, scene, f, line, eps) != FaceHit::Vertex(i) {
                return None;
            }
            let n = ids.len();
            let (p, q): (DVec3, DVec3) = (scene.vertex(ids[(i + n - 1) % n]), scene.vertex(ids[(i + 1) % n]));
            Sector::of_wedge(k, c, p, q, r)
        })
        .collect()
}

/// Definition 12: the projected neighbourhood of `v` covers the whole angle around it
/// (fig. 4.7), counting only the faces that are vertex-hit at `v` itself (the
/// special-hit filter of fig. 4.8). `v` is assumed ε-hit by the line.
#[must_use]
pub fn vertex_block<K: Kernel + ?Sized>(k: &K, scene: &Scene, v: VertexId, line: Line, eps: f64) -> BlockOrGenerate {
    if sectors_cover(k, &vertex_sectors(k, scene, v, line, eps), Direction::of_line(line)) {
        BlockOrGenerate::Block
    } else {
        BlockOrGenerate::Generate
    }
}
