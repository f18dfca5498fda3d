//! Swath partitioning and validation (§5.2, fig. 6.4 "swath"): the ESLs lying on the
//! swath of the light and a silhouette edge, sorted along the edge, taken pairwise;
//! each sub-swath validated by casting its midline.

use std::collections::BTreeMap;

use glam::DVec3;
use rayon::prelude::*;

use super::shadow_contact::contact_faces;
use super::shadow_enumerate::was_met;
use super::shadow_graph::{Arc, Node};
use super::shadow_grazing::grazed_receiver;
use crate::casting::{CastMode, EslCast, HitSource, cast_esl, cast_joined};
use crate::kernel::Kernel;
use crate::lines::{Line, dot_canonical};
use crate::predicates::edge_silhouette;
use crate::scene::{DisjointSets, EdgeId, Element, Scene, VertexId};
use crate::stabbing::{Generator, Light};

/// The nodes on each generator: a node lies on the swath of edge `e` when it met `e`
/// or one of its endpoints, or has one of them as a native generator.
#[must_use]
pub fn nodes_by_generator(nodes: &[Node]) -> BTreeMap<Generator, Vec<usize>> {
    let mut map: BTreeMap<Generator, Vec<usize>> = BTreeMap::new();
    for (i, n) in nodes.iter().enumerate() {
        for g in n.generators.iter().chain(&n.met) {
            map.entry(*g).or_default().push(i);
        }
    }
    for list in map.values_mut() {
        list.sort_unstable();
        list.dedup();
    }
    map
}

/// The parameter along `[a, b]` (0 at `a`) of the segment's point nearest `line`.
/// Its dot products are summed in canonical order ([`dot_canonical`]; the cross
/// products permute with the axes exactly, up to sign): the same f64 in every exactly
/// symmetric frame, so that a sub-swath's midline (at the mean of its ends'
/// parameters) is the exact image of the original frame's (design.md "Metamorphic").
#[must_use]
pub fn edge_parameter(line: Line, a: DVec3, b: DVec3) -> f64 {
    let (d, w) = (line.dir(), b - a);
    let n = d.cross(w);
    let nn = dot_canonical(n, n);
    if nn <= f64::MIN_POSITIVE {
        return 0.0;
    }
    // The connecting vector a + s w − o − t d is parallel to n = d × w; its dot product
    // with n × d (orthogonal to d and n) vanishes: s = n·((a − o) × d) / n·n.
    let s = dot_canonical((a - line.origin).cross(d), n) / nn;
    s.clamp(0.0, 1.0)
}

/// How a swath partition treats a run of nodes closer than ε along the edge (§5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coincident {
    /// The run ordered by node key at its first position, with zero-length sub-swaths
    /// between its nodes (`order_coincident`; the soft pipeline's SE swaths).
    OrderedByKey,
    /// The run one point of the partition, its first node in key order
    /// (`coincident_as_one`; the sharp graph).
    OnePoint,
}

/// How a sub-swath's midline is cast (§5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Midlines {
    /// As an ESL of the reference edge ([`cast_esl`]; the soft pipeline's VsE swaths).
    Plain,
    /// With the joined-silhouette rule ([`cast_joined`]; the sharp graph), the reference
    /// edge and the silhouette edges nearly coincident with it along the sub-swath
    /// the natives ([`midline_natives`]).
    JoinedSilhouettes,
}

/// Every validated sub-swath of the silhouette edges, in edge order, then along each,
/// runs of coincident nodes treated as `runs` says, midlines cast as `midlines` says.
#[allow(clippy::too_many_arguments)]
pub fn sub_swaths<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: Light,
    nodes: &[Node],
    edges: &[EdgeId],
    eps: f64,
    (runs, midlines): (Coincident, Midlines),
) -> Vec<Arc>
where
    K: Kernel + ?Sized,
    H: HitSource + Sync + ?Sized,
{
    let on = nodes_by_generator(nodes);
    let per_edge: Vec<Vec<Arc>> = edges
        .par_iter()
        .map(|&e| edge_sub_swaths(k, scene, hits, light, nodes, &on, e, (eps, runs, midlines)))
        .collect();
    per_edge.into_iter().flatten().collect()
}

/// The nodes on the swath of `e` (parameter along `e`, node), sorted along it (ties by
/// node order), each node once.
fn placed_on_edge(scene: &Scene, nodes: &[Node], on: &BTreeMap<Generator, Vec<usize>>, e: EdgeId) -> Vec<(f64, usize)> {
    let [va, vb] = scene.edge_vertices(e);
    let [a, b] = scene.edge_points(e);
    let mut list: Vec<usize> = [Generator::Edge(e), Generator::Vertex(va), Generator::Vertex(vb)]
        .iter()
        .filter_map(|g| on.get(g))
        .flatten()
        .copied()
        .collect();
    list.sort_unstable();
    list.dedup();
    let mut placed: Vec<(f64, usize)> = list
        .into_iter()
        .map(|i| {
            let s = match nodes[i].generators.as_slice() {
                [Generator::Vertex(v)] if *v == va => 0.0,
                [Generator::Vertex(v)] if *v == vb => 1.0,
                _ => edge_parameter(nodes[i].line, a, b),
            };
            (s, i)
        })
        .collect();
    placed.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    placed
}

/// ε along edge `e` as a parameter tolerance along it.
pub(crate) fn edge_tol(scene: &Scene, e: EdgeId, eps: f64) -> f64 {
    let [a, b] = scene.edge_points(e);
    eps / (b - a).length().max(f64::MIN_POSITIVE)
}

/// The points partitioning the swath of `e` (§5.2): its nodes sorted along it, each
/// run of nodes closer than ε along the edge one point ([`coincident_as_one`]) or
/// ordered by key ([`order_coincident`]).
pub(crate) fn sorted_on_edge(
    scene: &Scene,
    nodes: &[Node],
    on: &BTreeMap<Generator, Vec<usize>>,
    e: EdgeId,
    (eps, runs): (f64, Coincident),
) -> Vec<(f64, usize)> {
    let mut placed = placed_on_edge(scene, nodes, on, e);
    let tol = edge_tol(scene, e, eps);
    match runs {
        Coincident::OnePoint => coincident_as_one(&placed, tol),
        Coincident::OrderedByKey => {
            order_coincident(&mut placed, tol);
            placed
        }
    }
}

/// The runs of nodes sorted by parameter (parameter, node) whose consecutive gaps are
/// at most `tol` in parameter: the nodes closer than ε along the reference element,
/// one event at this ε (§5.2).
fn coincident_runs(placed: &[(f64, usize)], tol: f64) -> Vec<&[(f64, usize)]> {
    let mut runs = Vec::new();
    let mut start = 0;
    while start < placed.len() {
        let mut end = start + 1;
        while end < placed.len() && placed[end].0 - placed[end - 1].0 <= tol {
            end += 1;
        }
        runs.push(&placed[start..end]);
        start = end;
    }
    runs
}

/// The points of a swath partition from its nodes sorted by parameter (parameter,
/// node): each run of nodes closer than `tol` in parameter (consecutive gaps at most
/// `tol`, ε along the reference element) is one event at this ε (§5.2), kept as its
/// first node in key order at that node's parameter. No zero-length sub-swath is made
/// between coincident nodes, and which node ends the sub-swaths on either side of such
/// a point does not depend on the direction in which the reference element is
/// traversed (a mirror reverses the light's vertex order, hence each light edge's
/// direction), which ordering a run by key would.
#[must_use]
pub(crate) fn coincident_as_one(placed: &[(f64, usize)], tol: f64) -> Vec<(f64, usize)> {
    coincident_runs(placed, tol)
        .into_iter()
        .filter_map(|run| run.iter().min_by_key(|x| x.1).copied())
        .collect()
}

/// For each node, the node standing for it in the partitions of the silhouette edges'
/// swaths ([`sorted_on_edge`]): nodes in one run on some swath are one point of that
/// swath at this ε, and the relation is closed transitively (a node in runs on two
/// swaths joins both). Each class is named by its first node in key order, the one the
/// partition keeps.
#[must_use]
pub(crate) fn coincident_classes(scene: &Scene, nodes: &[Node], silhouettes: &[EdgeId], eps: f64) -> Vec<usize> {
    let on = nodes_by_generator(nodes);
    let mut sets = DisjointSets::new(nodes.len());
    for &e in silhouettes {
        let placed = placed_on_edge(scene, nodes, &on, e);
        for run in coincident_runs(&placed, edge_tol(scene, e, eps)) {
            for pair in run.windows(2) {
                sets.union(pair[0].1, pair[1].1);
            }
        }
    }
    (0..nodes.len()).map(|i| sets.find(i)).collect()
}

/// Nodes closer than ε along the edge are one event at this ε: within each run of
/// such nodes (consecutive gaps at most `tol` in edge parameter), order them by node
/// key instead of by their rounded positions, so that rounding (which differs under
/// exact symmetries of the scene) does not reorder them.
pub(crate) fn order_coincident(placed: &mut [(f64, usize)], tol: f64) {
    let mut start = 0;
    while start < placed.len() {
        let mut end = start + 1;
        while end < placed.len() && placed[end].0 - placed[end - 1].0 <= tol {
            end += 1;
        }
        let run = &mut placed[start..end];
        let s0 = run[0].0;
        run.sort_by_key(|x| x.1);
        for x in run.iter_mut() {
            x.0 = s0;
        }
        start = end;
    }
}

#[allow(clippy::too_many_arguments)]
fn edge_sub_swaths<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    light: Light,
    nodes: &[Node],
    on: &BTreeMap<Generator, Vec<usize>>,
    e: EdgeId,
    (eps, runs, midlines): (f64, Coincident, Midlines),
) -> Vec<Arc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let placed = sorted_on_edge(scene, nodes, on, e, (eps, runs));
    placed
        .windows(2)
        .filter_map(|pair| validate(k, scene, hits, (light, e, eps, midlines), nodes, [pair[0], pair[1]]))
        .collect()
}

/// The sub-swath of `e` between two consecutive nodes (position along the edge, node
/// index), if its midline is valid (§5.2): its generators (the edge, enriched with the
/// generators the midline and both end nodes meet) and receiver.
pub(crate) fn validate<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    swath: (Light, EdgeId, f64, Midlines),
    nodes: &[Node],
    [(s0, i0), (s1, i1)]: [(f64, usize); 2],
) -> Option<Arc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let mut arc = validate_between(k, scene, hits, swath, [(s0, &nodes[i0]), (s1, &nodes[i1])])?;
    arc.ends = [i0, i1];
    Some(arc)
}

/// [`validate`] between two end nodes given by value; the arc's `ends` are left 0 for
/// the caller to set.
pub(crate) fn validate_between<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (light, e, eps, midlines): (Light, EdgeId, f64, Midlines),
    [(s0, n0), (s1, n1)]: [(f64, &Node); 2],
) -> Option<Arc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let natives = swath_natives(k, scene, (light, e, midlines), [n0, n1]);
    let (midline, cast) = swath_cast(k, scene, hits, (light, e, eps, midlines), &natives, 0.5 * (s0 + s1))?;
    let (receiver, receiver_point, contact_faces) = match &cast.blocker {
        Some(b) => (b.element, b.point, contact_faces(scene, hits, light, midline, b, eps)),
        None => {
            let (f, x) = grazed_receiver(scene, hits, light, midline, e, eps)?;
            (Element::Face(f), x, Vec::new())
        }
    };
    let mut generators = vec![Generator::Edge(e)];
    generators.extend(
        cast.generators
            .iter()
            .copied()
            .filter(|g| *g != Generator::Edge(e) && [n0, n1].iter().all(|n| was_met(scene, &n.met, *g))),
    );
    generators.sort_unstable();
    generators.dedup();
    Some(Arc {
        edge: e,
        generators,
        ends: [0, 0],
        span: [s0, s1],
        receiver,
        midline,
        receiver_point,
        contact_faces,
    })
}

/// The natives a sub-swath of `e` between the end nodes `ends` casts its lines with:
/// `e` alone ([`Midlines::Plain`]), or [`midline_natives`].
pub(crate) fn swath_natives<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    (light, e, midlines): (Light, EdgeId, Midlines),
    ends: [&Node; 2],
) -> Vec<Generator> {
    match midlines {
        Midlines::Plain => vec![Generator::Edge(e)],
        Midlines::JoinedSilhouettes => midline_natives(k, scene, light, e, ends),
    }
}

/// The swath line of `e` at parameter `s` along it and its cast with `natives`
/// ([`Midlines`]), if the line is defined and the cast valid (only `e` need be met
/// with the joined rule, definition 17, an edge also through an endpoint).
pub(crate) fn swath_cast<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    (light, e, eps, midlines): (Light, EdgeId, f64, Midlines),
    natives: &[Generator],
    s: f64,
) -> Option<(Line, EslCast)>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let [a, b] = scene.edge_points(e);
    let line = light.ray_to(scene, a + (b - a) * s);
    if !line.is_valid() {
        return None;
    }
    let cast = match midlines {
        Midlines::Plain => cast_esl(k, scene, hits, line, natives, eps, CastMode::Epsilon),
        Midlines::JoinedSilhouettes => {
            let cast = cast_joined(k, scene, hits, line, natives, eps);
            let valid = was_met(scene, &cast.generators, Generator::Edge(e));
            EslCast { valid, ..cast }
        }
    };
    cast.valid.then_some((line, cast))
}

/// The natives of the midline of a sub-swath of `e` between the nodes `ends`, cast
/// with the joined-silhouette rule (definition 15, [`cast_joined`]): `e`, then, in
/// increasing order, the other silhouette edges (seen from the light) that both end
/// nodes met, directly or through an endpoint, and that share no endpoint with `e`.
/// Along the sub-swath such an edge is within ε of the lines at both ends without
/// meeting `e`: a nearly coincident silhouette, one silhouette with `e` at this ε (§5.2,
/// the degenerate swaths whose arcs are enriched with it). An edge joined to it by a
/// multiface (faces seen edge-on within ε between them) then does not block the
/// midline, as it does not block that silhouette's own lines; only `e` need be met
/// ([`validate`]). An edge at an endpoint of `e` is near the ends' lines through that
/// vertex only (it stands for both there, fig. 4.6), so it is left out.
#[must_use]
pub fn midline_natives<K: Kernel + ?Sized>(
    k: &K,
    scene: &Scene,
    light: Light,
    e: EdgeId,
    ends: [&Node; 2],
) -> Vec<Generator> {
    let viewer = super::shadow_enumerate::viewer_of(light);
    let mut near = edges_met_by_all(scene, &[&ends[0].met, &ends[1].met], &scene.edge_vertices(e));
    near.retain(|&x| edge_silhouette(k, scene, x, viewer).is_silhouette());
    let mut natives = vec![Generator::Edge(e)];
    natives.extend(near.into_iter().map(Generator::Edge));
    natives
}

/// The edges that the first of the `met` lists met (directly or through an endpoint)
/// and that every other list met too, none with an endpoint in `own`, increasing: the
/// edges within ε of the lines at every end of a sub-swath (the candidates for its
/// midline natives, definition 15).
pub(crate) fn edges_met_by_all(scene: &Scene, met: &[&[Generator]], own: &[VertexId]) -> Vec<EdgeId> {
    let [first, rest @ ..] = met else {
        return Vec::new();
    };
    let mut near: Vec<EdgeId> = first
        .iter()
        .flat_map(|g| match *g {
            Generator::Edge(x) => vec![x],
            Generator::Vertex(v) => scene.vertex_edges(v).collect(),
            Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => Vec::new(),
        })
        .filter(|&x| scene.edge_vertices(x).iter().all(|v| !own.contains(v)))
        .filter(|&x| rest.iter().all(|m| was_met(scene, m, Generator::Edge(x))))
        .collect();
    near.sort_unstable();
    near.dedup();
    near
}
