//! The shade of each region of a subdivided receiver (§6.5): the sub-swaths bound the
//! regions, inside which visibility of the light is constant, so one fat-ray cast from
//! a point well inside each region to the light decides it.

use crate::casting::{CastMode, HitSource, cast_esl};
use crate::kernel::Kernel;
use crate::meshing::Shade;
use crate::scene::{Element, FaceId, Scene};
use crate::stabbing::{Generator, Light};
use glam::DVec3;

use super::shadow_receiver::face_plane;

/// A blocker within this many ε before the sample point (along the ray) does not shade
/// it: it touches the receiver there. The oracle's exact segment test uses the same
/// margin (a contact farther than ε before the end blocks).
pub const SHADE_END_MARGIN_EPS: f64 = 1.0;

/// Whether face `f` turns away from the light or contains it within ε (edge-on): such a
/// face receives no light ("a face turned away from the light is umbra").
#[must_use]
pub fn faces_away(scene: &Scene, f: FaceId, light: Light, eps: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    let len = n.length();
    if len == 0.0 || !len.is_finite() {
        return true;
    }
    match light {
        Light::Point(l) => n.dot(l - p0) / len <= eps,
        Light::Directional(d) => n.dot(d) >= 0.0,
    }
}

/// The shade at point `p` of face `f`: umbra if the face turns away from the light,
/// else lit unless the fat ray from the light to `p` is blocked farther than
/// [`SHADE_END_MARGIN_EPS`]·ε before `p` by an element that is not part of `f`.
/// The edges of `f` are the cast's native edges, so that, as for an ESL (definition
/// 15), a `Block` edge sharing an endpoint with one of them does not block: near a
/// tessellated surface's terminator, the ray to a point of a face seen almost edge-on
/// passes within ε of the neighbouring face's edge at a shared vertex, which the
/// graph's boundaries (and exact visibility) do not count as a blocker.
pub fn point_shade<K, H>(k: &K, scene: &Scene, hits: &H, light: Light, f: FaceId, p: DVec3, eps: f64) -> Shade
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    judged_shade(k, scene, hits, light, (f, p), eps).0
}

/// The shade of [`point_shade`], and whether it is *clear*: the ray met no vertex or
/// edge within ε other than those of `f`, and a blocker is a face crossed by itself.
/// Only then is the shade the same for every ε' near ε; otherwise the point lies within
/// the ε-band of a boundary (as the ground truth's exclusion rule says), where either
/// shade is admissible.
pub(crate) fn judged_shade<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: Light,
    (f, p): (FaceId, DVec3),
    eps: f64,
) -> (Shade, bool)
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    if faces_away(scene, f, light, eps) {
        return (Shade::Umbra, true);
    }
    let line = light.ray_to(scene, p);
    if !line.is_valid() {
        return (Shade::Lit, true);
    }
    let natives: Vec<Generator> = scene.face_edges(f).map(Generator::Edge).collect();
    let cast = cast_esl(k, scene, hits, line, &natives, eps, CastMode::Epsilon);
    let near = cast.generators.iter().any(|g| match *g {
        Generator::Vertex(v) => !part_of(scene, Element::Vertex(v), f),
        Generator::Edge(x) => !part_of(scene, Element::Edge(x), f),
        Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => false,
    });
    let Some(b) = cast.blocker else {
        return (Shade::Lit, !near);
    };
    let len = line.dir().length();
    let before = (1.0 - b.t) * len > SHADE_END_MARGIN_EPS * eps;
    if before && !part_of(scene, b.element, f) {
        let by_a_face = matches!(b.element, Element::Face(_)) && b.closing == [b.element];
        (Shade::Umbra, !near && by_a_face)
    } else {
        (Shade::Lit, !near)
    }
}

/// Whether element `e` is face `f` or one of its edges or vertices.
pub(crate) fn part_of(scene: &Scene, e: Element, f: FaceId) -> bool {
    let face = scene.face(f);
    match e {
        Element::Face(g) => g == f,
        Element::Vertex(v) => face.contains(&v),
        Element::Edge(x) => scene.edge_vertices(x).iter().all(|v| face.contains(v)),
    }
}
