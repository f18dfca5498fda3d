//! The multiface (§4.3, figs. 4.11–4.14; definition 13): the connected group of faces
//! a special hit must be judged with.

use std::collections::{BTreeMap, BTreeSet};

use super::coverage::{Sector, sectors_cover};
use super::face_hit::face_hit;
use super::silhouette::{Viewer, edge_silhouette};
use super::vertex_block::BlockOrGenerate;
use crate::kernel::{Direction, Kernel};
use crate::lines::Line;
use crate::scene::{EdgeId, FaceId, Scene};

/// The faces connected to `g` through a non-silhouette edge (the set `g*`).
fn star<K: Kernel + ?Sized>(k: &K, scene: &Scene, g: FaceId, viewer: Viewer) -> Vec<FaceId> {
    scene
        .face_edges(g)
        .filter(|&e| !edge_silhouette(k, scene, e, viewer).is_silhouette())
        .flat_map(|e| scene.edge_faces(e).iter().copied())
        .filter(|&h| h != g)
        .collect()
}

/// The multiface of the special-hit face `f` (fig. 4.12), as sorted face ids.
#[must_use]
pub fn multiface<K: Kernel + ?Sized>(k: &K, scene: &Scene, f: FaceId, line: Line, eps: f64) -> Vec<FaceId> {
    let viewer = Viewer::Dir(Direction::of_line(line));
    let mut mf = BTreeSet::from([f]);
    let mut done = BTreeSet::from([f]);
    let mut todo: BTreeSet<FaceId> = star(k, scene, f, viewer).into_iter().collect();
    while let Some(g) = todo.pop_first() {
        if !done.insert(g) {
            continue;
        }
        if face_hit(k, scene, g, line, eps).is_hit() {
            mf.insert(g);
            todo.extend(star(k, scene, g, viewer).into_iter().filter(|h| !done.contains(h)));
        }
    }
    mf.into_iter().collect()
}

/// The boundary edges of a multiface: edges in exactly one of its faces, or
/// silhouette (definition 13).
fn boundary<K: Kernel + ?Sized>(k: &K, scene: &Scene, mf: &[FaceId], viewer: Viewer) -> Vec<EdgeId> {
    let mut count: BTreeMap<EdgeId, usize> = BTreeMap::new();
    for &g in mf {
        for e in scene.face_edges(g) {
            *count.entry(e).or_default() += 1;
        }
    }
    count
        .into_iter()
        .filter(|&(e, c)| c == 1 || edge_silhouette(k, scene, e, viewer).is_silhouette())
        .map(|(e, _)| e)
        .collect()
}

/// The virtual sectors of a multiface (fig. 4.13): from the projected line to each
/// boundary edge that is not ε-hit, with the multiface's faces.
#[must_use]
pub fn multiface_sectors<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    f: FaceId,
    line: Line,
    eps: f64,
) -> (Vec<Sector>, Vec<FaceId>) {
    let r = Direction::of_line(line);
    let mf = multiface(k, scene, f, line, eps);
    let sectors = boundary(k, scene, &mf, Viewer::Dir(r))
        .into_iter()
        .map(|e| scene.edge_vertices(e).map(|v| scene.vertex(v)))
        .filter(|&[a, b]| !k.edge_hit(a, b, line, eps))
        .filter_map(|[a, b]| Sector::of_wedge(k, line.origin, a, b, r))
        .collect();
    (sectors, mf)
}

/// The multiface block/generate predicate (figs. 4.13–4.14): the virtual faces from
/// the projected line to each boundary edge that is not ε-hit must cover the angle
/// around the line.
#[must_use]
pub fn multiface_block<K: Kernel + ?Sized>(k: &K, scene: &Scene, f: FaceId, line: Line, eps: f64) -> BlockOrGenerate {
    let (sectors, _) = multiface_sectors(k, scene, f, line, eps);
    if sectors_cover(k, &sectors, Direction::of_line(line)) {
        BlockOrGenerate::Block
    } else {
        BlockOrGenerate::Generate
    }
}
