//! Where the sub-swaths meet their receivers (§6.5 "compute swath-face intersections"):
//! each arc's segment on its receiver face, between the points where the swath lines
//! through its two ends cross the face's plane.

use glam::DVec3;

use super::shadow_graph::{Arc, Graph};
use crate::lines::Line;
use crate::scene::{EdgeId, Element, FaceId, Scene};
use crate::stabbing::{EslKind, Generator, Light};

/// The plane of a face: its first vertex and its Newell normal (computed relative to
/// the first vertex, for precision).
#[must_use]
pub fn face_plane(scene: &Scene, f: FaceId) -> (DVec3, DVec3) {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let p0 = pts.first().copied().unwrap_or(DVec3::ZERO);
    let mut n = DVec3::ZERO;
    for i in 0..pts.len() {
        let (a, b) = (pts[i] - p0, pts[(i + 1) % pts.len()] - p0);
        n += a.cross(b);
    }
    (p0, n)
}

/// Where `line` crosses the plane `(p0, n)`, if it is not parallel to it.
#[must_use]
pub fn line_plane(line: Line, (p0, n): (DVec3, DVec3)) -> Option<DVec3> {
    let den = n.dot(line.dir());
    if den == 0.0 || !den.is_finite() {
        return None;
    }
    let t = n.dot(p0 - line.origin) / den;
    let p = line.origin + line.dir() * t;
    p.is_finite().then_some(p)
}

/// The swath line of `arc` at parameter `s` along its edge.
#[must_use]
pub fn swath_line(scene: &Scene, light: Light, arc: &Arc, s: f64) -> Line {
    let [a, b] = scene.edge_points(arc.edge);
    light.ray_to(scene, a + (b - a) * s)
}

/// One face an arc lands on, with the part of the arc's span there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// The face.
    pub face: FaceId,
    /// The range of the swath's edge parameter landing on it, in the arc's order.
    pub span: [f64; 2],
    /// The segment on the face's plane.
    pub points: [DVec3; 2],
}

/// An arc crosses at most this many faces from its receiver before it is cut (the walk
/// only bridges receiver edges that no crossing node marks, a few faces at most).
pub const MAX_PIECE_FACES: usize = 64;

/// Where an arc lands on the receiver surface (§6.5 "swath-face intersections"): its
/// receiver face, and, where the swath leaves that face before one of the arc's ends
/// without a node marking the change of receiver (the crossing lies within ε of a
/// vertex at the occluder, where the fat ray touches the vertex's other edges), the
/// faces beyond, across edges that are not silhouettes seen from the light, while they
/// face it. A midline blocked by an edge or a vertex starts on the light-facing faces
/// around it, or, when none faces the light, on the faces it lies on within ε (the
/// arc's [`contact_faces`](Arc::contact_faces), §6.2). Pieces are in order along the arc; an end that no piece reaches leaves the
/// receiver surface at a border.
#[must_use]
pub fn arc_pieces(scene: &Scene, graph: &Graph, arc: &Arc) -> Vec<Piece> {
    let mut out = surface_pieces(scene, (graph.light, graph.eps, &graph.silhouettes), arc);
    at_nodes(scene, graph, arc, &mut out);
    to_event_borders(scene, graph, arc, &mut out);
    out
}

/// Where an arc ends at a swath event (definition 18) that met an edge of the face its
/// end piece lies on, the piece runs on to where the swath crosses that edge (its span
/// then reaches past the arc's). The receiver changed there because the fat ray came
/// within ε of the face's border, so the face is not received past the event, but the
/// swath's plane still crosses the face up to that edge: ended at the event, the
/// boundary would leave a gap to the border, by far more than ε where the swath meets
/// the edge at a small angle, and the regions on its two sides would join there.
fn to_event_borders(scene: &Scene, graph: &Graph, arc: &Arc, pieces: &mut [Piece]) {
    let n = pieces.len();
    for end in 0..2 {
        let Some(node) = graph
            .nodes
            .get(arc.ends[end])
            .filter(|x| matches!(x.kind, EslKind::SE | EslKind::DE))
        else {
            continue;
        };
        let at = if end == 0 { 0 } else { n.wrapping_sub(1) };
        let Some(p) = pieces.get_mut(at).filter(|p| p.span[end] == arc.span[end]) else {
            continue;
        };
        let toward = if end == 1 { 1.0 } else { -1.0 };
        let nearest = node
            .met
            .iter()
            .filter_map(|g| match *g {
                Generator::Edge(g) if scene.face_edges(p.face).any(|x| x == g) => Some(g),
                _ => None,
            })
            .filter_map(|g| swath_crossing(scene, graph.light, arc.edge, g))
            .filter(|&(s, _)| (s - p.span[end]) * toward > 0.0 && (0.0..=1.0).contains(&s))
            .min_by(|x, y| ((x.0 - p.span[end]).abs()).total_cmp(&(y.0 - p.span[end]).abs()));
        if let Some((s, x)) = nearest {
            p.span[end] = s;
            p.points[end] = x;
        }
    }
}

/// Where the swath of edge `e` crosses edge `g`: the parameter along `e` and the point
/// of `g`, if `g` crosses the swath's plane (the plane of `e` and the light's line
/// through its first endpoint).
fn swath_crossing(scene: &Scene, light: Light, e: EdgeId, g: EdgeId) -> Option<(f64, DVec3)> {
    let [a, b] = scene.edge_points(e);
    let n = (b - a).cross(light.ray_to(scene, a).dir());
    let [p, q] = scene.edge_points(g);
    let (dp, dq) = (n.dot(p - a), n.dot(q - a));
    if dp * dq > 0.0 || dp == dq {
        return None;
    }
    let x = p + (q - p) * (dp / (dp - dq));
    let s = super::shadow_swath::edge_parameter(light.ray_to(scene, x), a, b);
    s.is_finite().then_some((s, x))
}

/// The pieces of [`arc_pieces`] with the ends where the swath lines through the span's
/// ends cross the faces (not yet moved to the end nodes' own lines).
pub(crate) fn surface_pieces(
    scene: &Scene,
    (light, eps, silhouettes): (Light, f64, &[EdgeId]),
    arc: &Arc,
) -> Vec<Piece> {
    let starts: Vec<FaceId> = match arc.receiver {
        Element::Face(f) => vec![f],
        Element::Edge(e) => scene.edge_faces(e).to_vec(),
        Element::Vertex(v) => scene.vertex_faces(v).to_vec(),
    };
    let mut starts: Vec<FaceId> = starts
        .into_iter()
        .filter(|&f| !super::shadow_shade::faces_away(scene, f, light, eps))
        .collect();
    if starts.is_empty() {
        starts.clone_from(&arc.contact_faces);
    }
    let mid = 0.5 * (arc.span[0] + arc.span[1]);
    let half = |to: f64| {
        let walks = starts
            .iter()
            .map(|&f| walk(scene, light, (f, mid, to), arc, eps, silhouettes));
        let mut best = Vec::new();
        for w in walks {
            let progress = w.first().is_some_and(|p| p.span[1] != p.span[0]);
            if progress || best.is_empty() {
                best = w;
            }
            if progress {
                break;
            }
        }
        best
    };
    let mut back = half(arc.span[0]);
    let front = half(arc.span[1]);
    back.reverse();
    for p in &mut back {
        p.span.reverse();
        p.points.reverse();
    }
    let mut out = back;
    let mut front = front.into_iter();
    match (out.last_mut(), front.next()) {
        (Some(b), Some(f)) if b.face == f.face => {
            b.span[1] = f.span[1];
            b.points[1] = f.points[1];
        }
        (_, Some(f)) => out.push(f),
        (_, None) => {}
    }
    out.extend(front);
    out
}

/// Where a piece reaches one of the arc's end nodes, its end is the node's own line
/// crossed with the face's plane, so that every boundary ending at that node on that
/// face ends at the same point.
fn at_nodes(scene: &Scene, graph: &Graph, arc: &Arc, pieces: &mut [Piece]) {
    let node_point = |end: usize, f: FaceId| {
        let node = graph.nodes.get(arc.ends[end])?;
        line_plane(node.line, face_plane(scene, f))
    };
    if let Some(p) = pieces.first_mut().filter(|p| p.span[0] == arc.span[0])
        && let Some(x) = node_point(0, p.face)
    {
        p.points[0] = x;
    }
    if let Some(p) = pieces.last_mut().filter(|p| p.span[1] == arc.span[1])
        && let Some(x) = node_point(1, p.face)
    {
        p.points[1] = x;
    }
}

/// The pieces from parameter `from` towards `to`, starting on face `f`.
fn walk(
    scene: &Scene,
    light: Light,
    (mut f, mut from, to): (FaceId, f64, f64),
    arc: &Arc,
    eps: f64,
    silhouettes: &[EdgeId],
) -> Vec<Piece> {
    let mut out = Vec::new();
    let mut visited = vec![f];
    while out.len() < MAX_PIECE_FACES {
        let Some(Clip {
            reach,
            enter,
            exit,
            points,
        }) = clip_on_face(scene, light, arc, f, [from, to], eps)
        else {
            break;
        };
        out.push(Piece {
            face: f,
            span: [from, reach],
            points,
        });
        let Some(e) = exit else { break };
        let next = scene
            .edge_faces(e)
            .iter()
            .copied()
            .find(|g| !visited.contains(g) && !super::shadow_shade::faces_away(scene, *g, light, eps));
        let Some(g) = next else { break };
        if silhouettes.binary_search(&e).is_ok() {
            break;
        }
        visited.push(g);
        (f, from) = (g, enter);
    }
    out
}

/// Where a swath's span meets one face ([`clip_on_face`]).
struct Clip {
    /// The parameter reached on the face: where the swath leaves it by more than ε.
    reach: f64,
    /// The parameter where the swath crosses the exit edge itself (at most `reach`):
    /// the next face's piece starts there, at the shared edge, so that no gap opens
    /// between the two pieces when the swath meets the next face's plane at a grazing
    /// angle (where ε across the edge on one face is far more on the other).
    enter: f64,
    /// The edge the swath leaves through before the span's end, if any.
    exit: Option<EdgeId>,
    /// The segment on the face's plane.
    points: [DVec3; 2],
}

/// The part of `[s0, s1]` (from `s0`) whose swath lines land inside face `f`: the
/// parameter reached, the edge of `f` the swath leaves through before `s1` (if any),
/// where it crosses that edge, and the segment on `f`'s plane.
fn clip_on_face(scene: &Scene, light: Light, arc: &Arc, f: FaceId, [s0, s1]: [f64; 2], eps: f64) -> Option<Clip> {
    let plane = face_plane(scene, f);
    let p = line_plane(swath_line(scene, light, arc, s0), plane)?;
    let q = line_plane(swath_line(scene, light, arc, s1), plane)?;
    let exit = first_exit(scene, f, plane.1, [p, q], eps);
    if exit.2.is_none() {
        return Some(Clip {
            reach: s1,
            enter: s1,
            exit: None,
            points: [p, q],
        });
    }
    let [a, b] = scene.edge_points(arc.edge);
    let param = |u: f64| {
        let s = super::shadow_swath::edge_parameter(light.ray_to(scene, p + (q - p) * u), a, b);
        if (s1 - s0) * (s - s0) < 0.0 { s0 } else { s }
    };
    Some(Clip {
        reach: param(exit.0),
        enter: param(exit.1),
        exit: exit.2,
        points: [p, p + (q - p) * exit.0],
    })
}

/// The first edge of `f` that the segment `[p, q]` on its plane leaves through by more
/// than ε: the fraction of the segment where it is ε outside, the fraction where it
/// crosses the edge's line (0 if it starts outside it), and the edge (`None`, with
/// fractions 1, if it stays within ε of the face).
fn first_exit(scene: &Scene, f: FaceId, normal: DVec3, [p, q]: [DVec3; 2], eps: f64) -> (f64, f64, Option<EdgeId>) {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let ids = scene.face(f);
    let mut exit = (1.0, 1.0, None);
    for i in 0..pts.len() {
        let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
        let m = (b - a).cross(normal);
        let len = m.length();
        if len == 0.0 {
            continue;
        }
        let (g0, g1) = ((p - a).dot(m) / len, (q - a).dot(m) / len);
        if g1 > eps && g1 > g0 {
            let at = |g: f64| ((g.max(g0) - g0) / (g1 - g0)).clamp(0.0, 1.0);
            let u = at(eps);
            if u < exit.0 {
                exit = (u, at(0.0), scene.edge_between(ids[i], ids[(i + 1) % ids.len()]));
            }
        }
    }
    exit
}
