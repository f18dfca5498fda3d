//! The two-plane swaths of an area light (§5.2 "Two-planes swaths", fig. 5.9): where the
//! plane of a face crosses a light edge, the lines from that crossing point through an
//! edge of the face form a planar pencil, bounded by the pseudo-ESLs at the edge's two
//! ends, and cut where it crosses other edges, as the swath of a point light at the
//! crossing point (§6.3).

use std::collections::BTreeMap;

use glam::DVec3;

use super::soft_enumerate::SoftCandidate;
use super::soft_graph::{SoftArc, SoftNode, SwathKind};
use super::soft_light::AreaLight;
use super::soft_swath::{SubSwath, validated};
use crate::casting::{GridHits, HitSource};
use crate::kernel::{Direction, Kernel};
use crate::lines::Line;
use crate::predicates::{EdgeClass, Viewer, edge_silhouette};
use crate::scene::{EdgeId, Element, FaceId, Scene, VertexId};
use crate::shadows::{edge_pair_candidates, edge_parameter, face_plane};
use crate::stabbing::{EslKind, Generator, Light};

/// One two-plane swath: light edge `j`, the face edge `e` (its endpoints in the order
/// of [`Scene::edge_vertices`]), the pseudo-ESLs at those endpoints, the crossing point
/// on the light edge and the plane's face (the lower of the two pseudo-ESLs' faces).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoPlaneSwath {
    /// The light edge.
    pub light_edge: usize,
    /// The face edge.
    pub edge: EdgeId,
    /// The pseudo-ESL nodes at its two endpoints; `None` where the pseudo-ESL of that
    /// endpoint is not a node (its line is blocked before the vertex).
    pub ends: [Option<usize>; 2],
    /// Where the plane crosses the light edge (the pencil's apex).
    pub apex: DVec3,
    /// The plane's face.
    pub face: FaceId,
}

/// The two-plane swaths of the pseudo-ESL nodes: pseudo-ESLs of the same light edge from
/// the same point of it (within `eps`) at the two endpoints of a scene edge lying
/// (within `eps`) in both their planes; and, where only one endpoint's pseudo-ESL is a
/// node, the swath from that one (§5.2: the pencil exists whatever blocks the other
/// end's line; its sub-swaths then run between the nodes on it, the cuts of
/// [`two_plane_candidates`], and the part reaching the blocked end has no end node).
#[must_use]
pub fn two_plane_pairs(scene: &Scene, nodes: &[SoftNode], eps: f64) -> Vec<TwoPlaneSwath> {
    let mut at: BTreeMap<(u32, VertexId), Vec<(usize, FaceId)>> = BTreeMap::new();
    for (i, n) in nodes.iter().enumerate() {
        if let (EslKind::Pseudo, Some(f), [Generator::LightEdge(j), Generator::Vertex(v)]) =
            (n.kind, n.plane_face, n.generators.as_slice())
        {
            at.entry((*j, *v)).or_default().push((i, f));
        }
    }
    let in_plane = |e: EdgeId, f: FaceId| edge_in_plane(scene, e, f, eps);
    let mut out = Vec::new();
    for (&(j, a), list) in &at {
        for e in scene.vertex_edges(a) {
            let [first, second] = scene.edge_vertices(e);
            let b = if first == a { second } else { first };
            let others = at.get(&(j, b)).map_or(&[][..], Vec::as_slice);
            for &(ia, fa) in list.iter().filter(|x| in_plane(e, x.1)) {
                let origin = nodes[ia].line.origin;
                let partners: Vec<&(usize, FaceId)> = others
                    .iter()
                    .filter(|(ib, fb)| in_plane(e, *fb) && nodes[*ib].line.origin.distance(origin) <= eps)
                    .collect();
                let swath = |ends, apex, face| TwoPlaneSwath {
                    light_edge: j as usize,
                    edge: e,
                    ends,
                    apex,
                    face,
                };
                if partners.is_empty() {
                    let ends = if first == a { [Some(ia), None] } else { [None, Some(ia)] };
                    out.push(swath(ends, origin, fa));
                } else if first == a {
                    for &&(ib, fb) in &partners {
                        let apex = 0.5 * (origin + nodes[ib].line.origin);
                        out.push(swath([Some(ia), Some(ib)], apex, fa.min(fb)));
                    }
                }
            }
        }
    }
    out
}

/// Whether both endpoints of edge `e` lie within `eps` of the plane of face `f`.
fn edge_in_plane(scene: &Scene, e: EdgeId, f: FaceId, eps: f64) -> bool {
    let (p0, n) = face_plane(scene, f);
    n.try_normalize()
        .is_some_and(|u| scene.edge_points(e).iter().all(|p| (*p - p0).dot(u).abs() <= eps))
}

/// The pseudo-ESLs that cut the two-plane swaths: the SEE candidates of the point light
/// at each swath's apex and its face edge (the swath-casting traversal of fig. 6.3),
/// relabelled with the light edge and the plane's face, leaving on the emitting side.
/// A candidate whose other edge lies (within `eps`) in the swath's plane is dropped:
/// every line of the pencil meets such an edge's line, so the point where the edge
/// crosses the plane of the apex and the swath's edge is not defined, and the f64
/// construction gives one by rounding alone (the Cornell box's short block, whose face
/// 7 has its bottom edge on the floor, got such a node under the mirror x → −x and not
/// in the original); the pencil's changes along that edge are at its endpoints, the
/// pseudo-ESLs through the plane's vertices.
#[must_use]
pub fn two_plane_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    nodes: &[SoftNode],
    eps: f64,
) -> Vec<SoftCandidate> {
    let scene = hits.scene();
    let mut out = Vec::new();
    for w in two_plane_pairs(scene, nodes, eps) {
        for c in edge_pair_candidates(k, hits, Light::Point(w.apex), w.edge, eps) {
            let in_plane = c.generators.iter().any(|g| match g {
                Generator::Edge(x) => *x != w.edge && edge_in_plane(scene, *x, w.face, eps),
                _ => false,
            });
            if !in_plane && light.emits_along(c.line) {
                let mut generators = vec![Generator::LightEdge(w.light_edge as u32)];
                generators.extend(&c.generators);
                out.push(SoftCandidate {
                    kind: EslKind::Pseudo,
                    generators,
                    natives: c.generators,
                    plane_face: Some(w.face),
                    root: c.root,
                    line: c.line,
                });
            }
        }
    }
    out
}

/// The tilt of a line lying in a face's plane (a two-plane swath's midline, a
/// pseudo-ESL candidate, §5.2) out of that plane, in ε at its origin on the light edge,
/// when rounding decides its cast: far above the rounding of the origin and of the
/// point it passes through, which alone puts the f64 line off the plane (a few ulps of
/// the coordinates, about 1e-16 of the diagonal, against the smallest ε used, 1e-7 of
/// it in the ε sweeps), and far below ε, so that the cast's ε-tests do not see it (the
/// line moves by at most 1e-3 ε per origin-to-through distance travelled).
pub const TWO_PLANE_TILT_EPS: f64 = 1e-3;

/// The midline of a two-plane sub-swath from the swath's apex through `through` on its
/// edge (§5.2, fig. 5.9). The swath lies in the plane of its face, so exactly a face of
/// the edge (or both, when they are coplanar) is edge-on from the line and the edge is
/// a flat silhouette (fig. 4.9); the f64 line lies in that plane only up to rounding,
/// whose sign alone could make the edge `Block` and the swath block itself. When it
/// does, the apex is moved [`TWO_PLANE_TILT_EPS`] ε along the face's normal, to the
/// side where the edge is not `Block` (the class the exact plane gives); an edge that
/// blocks from both sides is left as it is.
fn two_plane_midline<K: Kernel + ?Sized>(k: &K, scene: &Scene, w: &TwoPlaneSwath, through: DVec3, eps: f64) -> Line {
    let blocks = |l: Line| edge_silhouette(k, scene, w.edge, Viewer::Dir(Direction::of_line(l))) == EdgeClass::Block;
    let line = Line::new(w.apex, through);
    if !blocks(line) {
        return line;
    }
    tilted_midlines(scene, w, through, eps)
        .into_iter()
        .find(|&l| !blocks(l))
        .unwrap_or(line)
}

/// The midlines from the apex moved [`TWO_PLANE_TILT_EPS`] ε along the normal of the
/// swath's face, to its positive side then its negative side, through `through`
/// (none for a degenerate face).
fn tilted_midlines(scene: &Scene, w: &TwoPlaneSwath, through: DVec3, eps: f64) -> Vec<Line> {
    let Some(n) = face_plane(scene, w.face).1.try_normalize() else {
        return Vec::new();
    };
    [1.0, -1.0]
        .into_iter()
        .map(|side| Line::new(w.apex + n * (side * TWO_PLANE_TILT_EPS * eps), through))
        .collect()
}

/// Whether every vertex of face `f` lies within `eps` of the plane of face `plane`.
fn face_in_plane(scene: &Scene, f: FaceId, plane: FaceId, eps: f64) -> bool {
    let (p0, n) = face_plane(scene, plane);
    n.try_normalize()
        .is_some_and(|u| scene.face_points(f).all(|p| (p - p0).dot(u).abs() <= eps))
}

/// Whether node `n` cuts the two-plane swath `w` (§5.2, fig. 5.9): a pseudo-ESL from
/// the swath's apex (its origin within `eps` of it) in the swath's plane, either
/// through the swath's edge and another edge (a cut of [`two_plane_candidates`], in
/// the plane of the swath's face) or through a vertex of the plane other than the
/// edge's endpoints (the pseudo-ESL of that vertex, within `eps` of the plane) whose
/// line passes within `eps` of the edge (the edge need not be a generator of it: seen
/// edge-on, it is joined to the vertex by the faces between them, definition 15). The second kind is where the lines of the pencil, which
/// cross the edge-on faces of the plane from the edge, stop leaving them through one
/// edge and leave through another (a quad of a tessellated surface seen edge-on: the
/// lines through its front edge leave through one back edge or the other of the
/// vertex between them), so the sub-swaths on either side have different receivers.
fn cuts_swath<K: Kernel + ?Sized>(k: &K, scene: &Scene, w: &TwoPlaneSwath, n: &SoftNode, eps: f64) -> bool {
    let (le, ge) = (Generator::LightEdge(w.light_edge as u32), Generator::Edge(w.edge));
    if n.kind != EslKind::Pseudo || n.line.origin.distance(w.apex) > eps {
        return false;
    }
    match n.generators.as_slice() {
        [Generator::LightEdge(j), Generator::Vertex(x)] => {
            let (p0, normal) = face_plane(scene, w.face);
            *j as usize == w.light_edge
                && !scene.edge_vertices(w.edge).contains(x)
                && {
                    let [a, b] = scene.edge_points(w.edge);
                    k.edge_hit(a, b, n.line, eps)
                }
                && normal
                    .try_normalize()
                    .is_some_and(|u| (scene.vertex(*x) - p0).dot(u).abs() <= eps)
        }
        g => n.plane_face == Some(w.face) && g.len() == 3 && g.contains(&le) && g.contains(&ge),
    }
}

/// The validated sub-swaths of the two-plane swaths (§5.2): each swath's nodes (its
/// pseudo-ESL ends and the pseudo-ESLs cutting it, `cuts_swath`) sorted along
/// its edge and taken pairwise, each pair validated by casting the line from the apex
/// through the middle of their span on the edge. Parallel over the swaths, whose
/// sub-swaths are returned in the swaths' order, so for any thread count the same.
pub fn two_plane_swaths<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: &AreaLight,
    nodes: &[SoftNode],
    eps: f64,
) -> Vec<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + Sync + ?Sized,
{
    use rayon::prelude::*;
    let per: Vec<Vec<SoftArc>> = two_plane_pairs(scene, nodes, eps)
        .par_iter()
        .map(|w| two_plane_sub_swaths(k, scene, hits, (light, nodes), w, eps))
        .collect();
    per.into_iter().flatten().collect()
}

/// The validated sub-swaths of one two-plane swath `w` ([`two_plane_swaths`]), along
/// its edge.
fn two_plane_sub_swaths<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (light, nodes): (&AreaLight, &[SoftNode]),
    w: &TwoPlaneSwath,
    eps: f64,
) -> Vec<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let [pa, pb] = scene.edge_points(w.edge);
    let mut placed: Vec<(f64, usize)> = [0.0, 1.0]
        .into_iter()
        .zip(w.ends)
        .filter_map(|(t, n)| Some((t, n?)))
        .collect();
    placed.extend(
        nodes
            .iter()
            .enumerate()
            .filter(|(_, n)| cuts_swath(k, scene, w, n, eps))
            .map(|(i, n)| (edge_parameter(n.line, pa, pb), i)),
    );
    placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    placed.dedup_by_key(|x| x.1);
    crate::shadows::order_coincident(&mut placed, eps / (pb - pa).length().max(f64::MIN_POSITIVE));
    placed
        .windows(2)
        .filter_map(|pair| sub_swath(k, scene, hits, (light, nodes), w, [pair[0], pair[1]], eps))
        .collect()
}

/// The two-plane sub-swath of `w` between two consecutive nodes (parameter along the
/// edge, node), if its midline is valid and blocked. A receiver in the swath's own plane
/// is one the exact lines of the swath cannot have (definition 5: a line in a face's
/// plane does not cross it; the swath would meet it along its whole plane, drawing no
/// curve): rounding of the f64 line crossed it, or closed the fan with the flat sectors
/// of the edge-on faces. The midline tilted off the plane then decides those signs; so
/// it does when the midline is not valid, which rounding alone can also cause (an edge
/// of a face of that plane blocking it, exactly not `Block`, definition 10: the Cornell
/// box's short block, whose face 7 has its bottom edge on the floor, lost that edge's
/// swath in the original scene and kept it under the mirror x → −x). An element off the
/// plane blocks the tilted lines as it does the midline, the tilt being far below ε.
fn sub_swath<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (light, nodes): (&AreaLight, &[SoftNode]),
    w: &TwoPlaneSwath,
    [(s0, i0), (s1, i1)]: [(f64, usize); 2],
    eps: f64,
) -> Option<SoftArc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let (le, ge) = (Generator::LightEdge(w.light_edge as u32), Generator::Edge(w.edge));
    let sub = |midline: Line| SubSwath {
        kind: SwathKind::TwoPlane,
        swath: vec![le, ge],
        natives: vec![ge],
        light_edges: vec![w.light_edge],
        apex_edges: Vec::new(),
        ends: [i0, i1],
        span: [s0, s1],
        midline,
    };
    let [pa, pb] = scene.edge_points(w.edge);
    let through = pa + (pb - pa) * (0.5 * (s0 + s1));
    let first = two_plane_midline(k, scene, w, through, eps);
    let arc = validated(k, scene, hits, light, nodes, sub(first), eps);
    let in_plane = |a: &SoftArc| matches!(a.receiver, Element::Face(f) if face_in_plane(scene, f, w.face, eps));
    if arc.as_ref().is_some_and(|a| !in_plane(a)) {
        return arc;
    }
    let retry = tilted_midlines(scene, w, through, eps)
        .into_iter()
        .filter(|&l| l != first)
        .filter_map(|l| validated(k, scene, hits, light, nodes, sub(l), eps))
        .find(|a| !in_plane(a));
    retry.or(arc)
}
