//! Vertex block/generate (§4.2, figs. 4.7–4.8; definition 12).

use glam::DVec3;

use super::coverage::covers;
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

/// Definition 12: the projected neighbourhood of `v` covers the whole angle around it
/// (fig. 4.7), counting only the faces that are vertex-hit at `v` itself (the
/// special-hit filter of fig. 4.8). `v` is assumed ε-hit by the line.
#[must_use]
pub fn vertex_block<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    v: VertexId,
    line: Line,
    eps: f64,
) -> BlockOrGenerate {
    let wedges: Vec<(DVec3, DVec3)> = scene
        .vertex_faces(v)
        .iter()
        .filter_map(|&f| {
            let ids = scene.face(f);
            let i = ids.iter().position(|&w| w == v)?;
            (face_hit(k, scene, f, line, eps) == FaceHit::Vertex(i)).then(|| {
                let n = ids.len();
                (scene.vertex(ids[(i + n - 1) % n]), scene.vertex(ids[(i + 1) % n]))
            })
        })
        .collect();
    if covers(k, scene.vertex(v), &wedges, Direction::of_line(line)) {
        BlockOrGenerate::Block
    } else {
        BlockOrGenerate::Generate
    }
}
