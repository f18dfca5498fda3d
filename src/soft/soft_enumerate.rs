//! Enumeration of the ESLs with a generator on an area light (§6.4 "ESLs
//! enumeration", "pseudo-ESLs enumeration"): VsV and VsEE as the SV and SEE of a point
//! light at each light vertex, EsVE from the two-part polygon of a light edge and a
//! scene vertex, and the pseudo-ESLs of fig. 5.9.

use glam::DVec3;

use super::soft_graph::SoftNode;
use super::soft_light::AreaLight;
use super::soft_twoplane::TWO_PLANE_TILT_EPS;
use crate::casting::{CastMode, GridHits, HitSource, cast_esl};
use crate::kernel::Kernel;
use crate::lines::Line;
use crate::predicates::{Viewer, edge_silhouette};
use crate::scene::{EdgeId, Element, Scene, VertexId};
use crate::shadows::{
    Candidate, Outcome, cast_candidate_plain, edge_pair_candidates, edge_parameter, face_plane, silhouette_edges,
    silhouette_vertices, vertex_candidates,
};
use crate::stabbing::{EslKind, Generator, Light, Stabbing, vee};

/// Relative slack of the box tests against the two-part polygon of a light edge and a
/// vertex, in units of the scene's coordinate scale: as for the point light's wedge
/// (fig. 6.3), the tests only prune, so the slack is far above the rounding of the dot
/// products (a few ulps of the coordinate scale).
pub const POLYGON_BOX_SLACK_REL: f64 = 1e-9;

/// An ESL candidate of an area light.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftCandidate {
    /// Its kind.
    pub kind: EslKind,
    /// Its generators, sorted (the light's included).
    pub generators: Vec<Generator>,
    /// The scene generators the cast must meet, sorted.
    pub natives: Vec<Generator>,
    /// For a pseudo-ESL, the face whose plane it lies in.
    pub plane_face: Option<crate::scene::FaceId>,
    /// Which root, when one generator set gives two lines.
    pub root: u8,
    /// The line, from its point on the light.
    pub line: Line,
}

/// The point light standing for light vertex `i` (§6.4: VsV and VsEE are SV and SEE
/// from each vertex of the source).
#[must_use]
pub fn vertex_light(light: &AreaLight, i: usize) -> Light {
    Light::Point(light.vertex(i))
}

/// The silhouette edges seen from light vertex `i`, and its VsV and VsEE candidates
/// (the SV and SEE candidates of that point light, with the silhouette optimisation,
/// relabelled with the light-vertex generator), keeping the lines that leave the light
/// on its emitting side.
#[must_use]
pub fn light_vertex_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    i: usize,
    eps: f64,
) -> (Vec<EdgeId>, Vec<SoftCandidate>) {
    let scene = hits.scene();
    let point = vertex_light(light, i);
    let silhouettes = silhouette_edges(k, scene, point);
    let vertices = silhouette_vertices(scene, &silhouettes);
    let mut point_candidates = vertex_candidates(scene, point, &vertices);
    let mut pairs: Vec<Candidate> = silhouettes
        .iter()
        .flat_map(|&e| edge_pair_candidates(k, hits, point, e, eps))
        .collect();
    pairs.sort_by(|x, y| (&x.generators, x.root).cmp(&(&y.generators, y.root)));
    pairs.dedup_by(|x, y| x.generators == y.generators && x.root == y.root);
    point_candidates.extend(pairs);
    let light_generator = Generator::LightVertex(i as u32);
    let out = point_candidates
        .into_iter()
        .filter(|c| light.emits_along(c.line))
        .map(|c| {
            let kind = if c.generators.len() == 1 {
                EslKind::VsV
            } else {
                EslKind::VsEE
            };
            SoftCandidate {
                kind,
                generators: with_light(light_generator, &c.generators),
                natives: c.generators,
                plane_face: None,
                root: c.root,
                line: c.line,
            }
        })
        .collect();
    (silhouettes, out)
}

fn with_light(g: Generator, natives: &[Generator]) -> Vec<Generator> {
    let mut out = vec![g];
    out.extend_from_slice(natives);
    out.sort_unstable();
    out
}

/// Whether some edge at `v` may be a silhouette for some point of the segment `[p, q]`
/// (a cull, never wrong the other way): one is a silhouette from `p` or from `q`, or
/// the plane of a face at `v` separates `p` from `q` (within `eps`), where the
/// classification of its edges can change along the segment.
#[must_use]
pub fn may_be_silhouette<K: Kernel + ?Sized>(k: &K, scene: &Scene, v: VertexId, [p, q]: [DVec3; 2], eps: f64) -> bool {
    let seen = |x: DVec3| {
        scene
            .vertex_edges(v)
            .any(|e| edge_silhouette(k, scene, e, Viewer::Point(x)).is_silhouette())
    };
    seen(p)
        || seen(q)
        || scene.vertex_faces(v).iter().any(|&f| {
            let (p0, n) = face_plane(scene, f);
            let Some(u) = n.try_normalize() else { return true };
            let (dp, dq) = ((p - p0).dot(u), (q - p0).dot(u));
            dp.min(dq) <= eps && dp.max(dq) >= -eps
        })
}

/// The EsVE candidates of light edge `j` and scene vertex `v` (§6.4): the edges of the
/// grid cells meeting the two-part polygon of the lines through `v` and the points of
/// the light edge (the triangle between the edge and `v`, and the wedge beyond `v`),
/// each giving the line through `v` and the point where the plane of `v` and that edge
/// meets the light edge (the VEE construction, with the on-edge test on both edges),
/// cast from its point on the light edge.
#[must_use]
pub fn edge_vertex_candidates<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    (j, v): (usize, VertexId),
    eps: f64,
) -> Vec<SoftCandidate> {
    let scene = hits.scene();
    let es = light.edge(j);
    let apex = scene.vertex(v);
    let Some(polygon) = TwoPart::new(es, apex, scene) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for x in polygon.edges(hits, v) {
        if on_a_face_of(scene, x, v) {
            continue;
        }
        let Stabbing::Lines(lines) = vee(k, apex, es, scene.edge_points(x), eps) else {
            continue;
        };
        for (root, l) in lines.into_iter().enumerate() {
            let t = edge_parameter(l, es[0], es[1]);
            let line = Line::new(light.edge_point(j, t), apex);
            if !light.emits_along(line) || !k.edge_hit(es[0], es[1], line, eps) {
                continue;
            }
            let natives = vec![Generator::Vertex(v), Generator::Edge(x)];
            out.push(SoftCandidate {
                kind: EslKind::EsVE,
                generators: with_light(Generator::LightEdge(j as u32), &natives),
                natives,
                plane_face: None,
                root: root as u8,
                line,
            });
        }
    }
    out
}

/// Whether edge `x` lies on a face around vertex `v`. The plane of `v` and `x` is then
/// that face's plane, and the EsVE line through them is the pseudo-ESL of the face
/// (fig. 5.9, [`pseudo_candidates`]), which records the face and is cast as a line of
/// that plane. As an EsVE it would lie exactly in the face's plane, and whether `x`
/// generates or blocks it (definition 15) would follow the rounding of its point on
/// the light edge, so that exact symmetries of the scene could change the graph.
fn on_a_face_of(scene: &Scene, x: EdgeId, v: VertexId) -> bool {
    let around = scene.vertex_faces(v);
    scene.edge_faces(x).iter().any(|f| around.contains(f))
}

/// The pseudo-ESL candidates of vertex `v` (§6.4, fig. 5.9): for each plane of a face
/// around `v` crossing a light edge, the line from the crossing point through `v`. Of
/// crossings within `eps` of each other on the same light edge (coplanar faces), the
/// one of the lowest face is kept.
#[must_use]
pub fn pseudo_candidates(scene: &Scene, light: &AreaLight, v: VertexId, eps: f64) -> Vec<SoftCandidate> {
    let apex = scene.vertex(v);
    let mut faces = scene.vertex_faces(v).to_vec();
    faces.sort_unstable();
    let mut out: Vec<SoftCandidate> = Vec::new();
    for j in 0..light.len() {
        let [p, q] = light.edge(j);
        let mut kept: Vec<DVec3> = Vec::new();
        for &f in &faces {
            let Some(u) = face_plane(scene, f).1.try_normalize() else {
                continue;
            };
            let (dp, dq) = ((p - apex).dot(u), (q - apex).dot(u));
            if dp * dq >= 0.0 || !(dp * dq).is_finite() {
                continue;
            }
            let s = p + (q - p) * (dp / (dp - dq));
            if kept.iter().any(|k| k.distance(s) <= eps) {
                continue;
            }
            kept.push(s);
            let line = Line::new(s, apex);
            if light.emits_along(line) {
                out.push(SoftCandidate {
                    kind: EslKind::Pseudo,
                    generators: vec![Generator::LightEdge(j as u32), Generator::Vertex(v)],
                    natives: vec![Generator::Vertex(v)],
                    plane_face: Some(f),
                    root: 0,
                    line,
                });
            }
        }
    }
    out
}

/// Casts a candidate (§5.1) through `hits` (the light's support faces removed) and
/// makes it a node when it is valid or crossing ([`cast_candidate_plain`]). A pseudo-ESL lies
/// in the plane of its face, where exactly no face of that plane is crossed (definition
/// 5) and no edge of a face of that plane is `Block` (its σ is 0 there, definition 10);
/// the f64 line lies in it only up to rounding, whose signs alone can make such an
/// element block it (an edge-on quad's front edge stopping the line to its back
/// vertex). When the cast is invalid and its blocker lies within `eps` of the plane, the
/// line tilted off the plane by [`TWO_PLANE_TILT_EPS`] ε at its origin, about its
/// `through` point, to one side then the other, decides those signs; the first tilt that
/// gives a node is kept.
#[must_use]
pub fn cast_soft_candidate<K, H>(k: &K, scene: &Scene, hits: &H, c: &SoftCandidate, eps: f64) -> Option<SoftNode>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    if let Some(node) = cast_line(k, scene, hits, c, c.line, eps) {
        return Some(node);
    }
    let (EslKind::Pseudo, Some(f)) = (c.kind, c.plane_face) else {
        return None;
    };
    let (p0, n) = face_plane(scene, f);
    let u = n.try_normalize()?;
    let in_plane = |e: Element| element_points(scene, e).iter().all(|p| (*p - p0).dot(u).abs() <= eps);
    let cast = cast_esl(k, scene, hits, c.line, &c.natives, eps, CastMode::Epsilon);
    if !cast.blocker.is_some_and(|b| in_plane(b.element)) {
        return None;
    }
    [1.0, -1.0].into_iter().find_map(|side| {
        let line = Line::new(c.line.origin + u * (side * TWO_PLANE_TILT_EPS * eps), c.line.through);
        cast_line(k, scene, hits, c, line, eps)
    })
}

/// The points of an element (a vertex's, an edge's endpoints, a face's vertices).
fn element_points(scene: &Scene, e: Element) -> Vec<DVec3> {
    match e {
        Element::Vertex(v) => vec![scene.vertex(v)],
        Element::Edge(x) => scene.edge_points(x).to_vec(),
        Element::Face(f) => scene.face_points(f).collect(),
    }
}

/// The node of candidate `c` cast along `line`, if it is valid or crossing.
fn cast_line<K, H>(k: &K, scene: &Scene, hits: &H, c: &SoftCandidate, line: Line, eps: f64) -> Option<SoftNode>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let point = Candidate {
        kind: c.kind,
        generators: c.natives.clone(),
        root: c.root,
        line,
    };
    let (cast, crossing) = match cast_candidate_plain(k, scene, hits, &point, eps) {
        Outcome::Valid(cast) => (cast, false),
        Outcome::Crossing(cast) => (cast, true),
        Outcome::Invalid => return None,
    };
    Some(SoftNode {
        kind: c.kind,
        generators: c.generators.clone(),
        plane_face: c.plane_face,
        root: c.root,
        crossing,
        line,
        met: cast.generators,
        blocker: cast.blocker.as_ref().map(|b| b.element),
        receiver_point: cast.blocker.map(|b| b.point),
    })
}

/// The two-part polygon of a light edge `[p, q]` and a scene vertex `a` (§6.4): the
/// triangle `p q a` and the wedge of the lines beyond `a`, both in the plane π of the
/// three points.
struct TwoPart {
    apex: DVec3,
    ends: [DVec3; 2],
    normal: DVec3,
    /// In-plane normals of the lines `a p` and `a q`, positive towards the wedge's
    /// inside beyond `a`.
    sides: [DVec3; 2],
    /// In-plane normal of the light edge's line, positive towards `a`.
    base: DVec3,
    slack: f64,
}

impl TwoPart {
    fn new([p, q]: [DVec3; 2], apex: DVec3, scene: &Scene) -> Option<TwoPart> {
        let (dp, dq) = (apex - p, apex - q);
        let normal = dp.cross(dq).try_normalize()?;
        let orient = |m: DVec3, towards: DVec3| if m.dot(towards) < 0.0 { -m } else { m };
        let sa = orient(normal.cross(dp).try_normalize()?, dq);
        let sb = orient(normal.cross(dq).try_normalize()?, dp);
        let base = orient(normal.cross(q - p).try_normalize()?, apex - p);
        let (lo, hi) = scene.bbox();
        let scale = lo.abs().max(hi.abs()).max_element().max(scene.diagonal());
        Some(TwoPart {
            apex,
            ends: [p, q],
            normal,
            sides: [sa, sb],
            base,
            slack: POLYGON_BOX_SLACK_REL * scale,
        })
    }

    /// The edges of the grid cells that may meet the polygon, that come within ε of π,
    /// and that do not end at the apex vertex `v`, increasing.
    fn edges<K: Kernel + ?Sized>(&self, hits: &GridHits<'_, K>, v: VertexId) -> Vec<EdgeId> {
        let scene = hits.scene();
        let elements = hits.elements();
        let reach = elements.eps() + self.slack;
        let mut out = Vec::new();
        let within = self.bounds(hits.grid().bounds());
        hits.grid()
            .visit_region_within(within, &|lo, hi| self.meets_box(lo, hi), &mut |cell| {
                for &i in cell {
                    if let Element::Edge(x) = elements.element_of(i as usize)
                        && !scene.edge_vertices(x).contains(&v)
                        && self.plane_meets(scene.edge_points(x), reach)
                    {
                        out.push(x);
                    }
                }
            });
        out.sort_unstable();
        out.dedup();
        out
    }

    /// A box holding the part of the polygon inside `grid`: the triangle, and the
    /// wedge out to the farthest corner of `grid` (a point of the wedge at distance R
    /// from the apex lies at most R / d along a line's direction `a − s`, d the light
    /// edge's distance to the apex), clipped to `grid` and grown by the slack.
    fn bounds(&self, grid: (DVec3, DVec3)) -> (DVec3, DVec3) {
        let a = self.apex;
        let far = [grid.0, grid.1]
            .iter()
            .map(|c| (*c - a).abs())
            .fold(DVec3::ZERO, DVec3::max)
            .length();
        let [p, q] = self.ends;
        let near = crate::shadows::point_segment_distance(a, p, q).max(f64::MIN_POSITIVE);
        let t = (far / near).max(1.0);
        let pts = [p, q, a, a + (a - p) * t, a + (a - q) * t];
        let lo = pts.iter().fold(DVec3::INFINITY, |m, x| m.min(*x));
        let hi = pts.iter().fold(DVec3::NEG_INFINITY, |m, x| m.max(*x));
        let grow = DVec3::splat(self.slack);
        ((lo - grow).max(grid.0), (hi + grow).min(grid.1))
    }

    fn plane_meets(&self, [x, y]: [DVec3; 2], reach: f64) -> bool {
        let (dx, dy) = (self.normal.dot(x - self.apex), self.normal.dot(y - self.apex));
        dx.min(dy) <= reach && dx.max(dy) >= -reach
    }

    /// Whether the box may meet the polygon: it straddles π, and is not wholly outside
    /// the wedge beyond the apex or the triangle.
    fn meets_box(&self, lo: DVec3, hi: DVec3) -> bool {
        let (c, h) = ((lo + hi) * 0.5, (hi - lo) * 0.5);
        let reach = |n: DVec3| h.dot(n.abs()) + self.slack;
        let side = |n: DVec3, o: DVec3| n.dot(c - o) >= -reach(n);
        if self.normal.dot(c - self.apex).abs() > reach(self.normal) {
            return false;
        }
        let [sa, sb] = self.sides;
        let wedge = side(sa, self.apex) && side(sb, self.apex);
        let triangle = side(-sa, self.apex) && side(-sb, self.apex) && side(self.base, self.ends[0]);
        wedge || triangle
    }
}
