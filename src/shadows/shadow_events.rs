//! ε-events along a swath (definition 18): where the receiver of a silhouette edge's
//! swath changes inside a sub-swath, with no ESL of the catalogue there.
//!
//! The catalogue's lines (§3.2, fig. 6.4) are those of exact visibility: the line
//! through the light, a point of the edge and another element. At ε > 0 a fat line
//! meets an element from the moment its distance to it is ε, which is another line:
//! the swath of an edge lying within ε of a `Block` edge for part of its length (a
//! line grazing the foot of a wall, crossing its face as a special hit, fig. 4.6) is
//! received beyond the wall there and by the wall past the point where that distance
//! reaches ε. No node marks that point, so the sub-swath's boundary runs on to the
//! next node, which lands elsewhere, and its end on the first receiver is open.
//!
//! An arc whose end is open (the invariant check, [`open_ends`]) and whose end node
//! does not land on the receiver surface of its midline is searched from the midline
//! towards that end, by bisection on whether the swath line's cast lands on that
//! surface; when the change lies farther than ε/8 along the edge from the node, a
//! node of kind `SE` (`DE`) is placed there, on the midline's side, and the rest of
//! the span is validated as a sub-swath of its own.
//! An event whose lines come within ε of another silhouette edge ends on that edge's
//! boundary, whose sub-swath is split there ([`join_events`]).

use glam::DVec3;

use super::shadow_event_joins::join_events;
use super::shadow_graph::{Arc, Graph, Node};
use super::shadow_grazing::grazed_receiver;
use super::shadow_receiver::{face_plane, surface_pieces};
use super::shadow_swath::{
    Coincident, Midlines, edge_tol, nodes_by_generator, sorted_on_edge, swath_cast, swath_natives, validate_between,
};
use super::shadow_validate::{Violation, open_ends};
use crate::casting::{EslCast, HitSource};
use crate::kernel::{EPS_TEST_ETA, Kernel};
use crate::lines::Line;
use crate::scene::{EdgeId, Element, FaceId, Scene, VertexId, newell_normal, polygon_distance, segment_distance};
use crate::stabbing::{EslKind, Generator, Light};
use std::collections::BTreeMap;

/// At most this many events are placed on either side of one sub-swath: each splits
/// off the part of the span beyond it, which is searched again (a swath grazing
/// several walls in a row); a bound against a search that would not end.
pub const MAX_SWATH_EVENTS: usize = 4;

/// At most this many rounds of event placement ([`place_events`]). On the bunny under
/// the directional lights of the README the rounds stop by themselves, the second,
/// third or fourth placing none; the bound keeps a chain of events, each opening an
/// end that the next round searches, from running on.
pub const MAX_EVENT_ROUNDS: usize = 6;

/// The bisection stops when the bracket is this fraction of ε along the edge: the
/// event is then within ε/8 of the change of receiver, far below the ε to which the
/// partition itself places nodes (nodes closer than ε are one point, §5.2).
pub(super) const EVENT_BRACKET: f64 = 0.125;

/// A swath line, its cast, and where it lands (element and point), if anywhere.
type Landing = (Line, EslCast, Option<(Element, DVec3)>);

/// An end of a sub-swath: a node of the catalogue or an event found on the swath.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum End {
    /// A node (index into the catalogue's nodes).
    Node(usize),
    /// An event (index into [`Refined::events`]).
    Event(usize),
}

/// The sub-swaths of a swath with their ends, and the events found on it.
#[derive(Debug, Default)]
pub(crate) struct Refined {
    /// The sub-swaths, in order along the edge, with their two ends.
    pub arcs: Vec<(Arc, [End; 2])>,
    /// The events.
    pub events: Vec<Node>,
}

/// What the search along one swath needs: the kernel, the scene and its hits, the
/// light, the edge, ε, how midlines are cast and the silhouette edges (increasing).
struct Swath<'a, K: ?Sized, H: ?Sized> {
    k: &'a K,
    scene: &'a Scene,
    hits: &'a H,
    light: Light,
    e: EdgeId,
    eps: f64,
    midlines: Midlines,
    silhouettes: &'a [EdgeId],
}

impl<'a, K: Kernel + ?Sized, H: HitSource + ?Sized> Swath<'a, K, H> {
    /// The swath of edge `e` in the sharp graph `graph`, its midlines cast with the
    /// joined silhouettes (definition 15).
    fn of_graph(k: &'a K, hits: &'a H, graph: &'a Graph, scene: &'a Scene, e: EdgeId) -> Self {
        Swath {
            k,
            scene,
            hits,
            light: graph.light,
            e,
            eps: graph.eps,
            midlines: Midlines::JoinedSilhouettes,
            silhouettes: &graph.silhouettes,
        }
    }

    /// Adds the validated sub-swath `arc` between the catalogue nodes `arc.ends` to
    /// `out`, split at the events found towards its ends `sides` (0 or 1).
    fn push_refined(&self, nodes: &[Node], arc: Arc, sides: &[usize], out: &mut Refined) {
        let [i0, i1] = arc.ends;
        let mut pieces = vec![(arc, [End::Node(i0), End::Node(i1)])];
        for &side in sides {
            for _ in 0..MAX_SWATH_EVENTS {
                let at = if side == 1 { pieces.len() - 1 } else { 0 };
                let ends = pieces[at].1.map(|x| node_at(nodes, &out.events, x).clone());
                let Some(event) = self.find_event(&pieces[at].0, [&ends[0], &ends[1]], side) else {
                    break;
                };
                let (s, node) = event;
                let beyond = self.beyond(&pieces[at].0, side, (s, &node), &ends[side]);
                let j = End::Event(out.events.len());
                out.events.push(node);
                let end = pieces[at].1[side];
                pieces[at].0.span[side] = s;
                pieces[at].1[side] = j;
                let Some(b) = beyond else { break };
                let mut b_ends = [j; 2];
                b_ends[side] = end;
                if side == 1 {
                    pieces.push((b, b_ends));
                } else {
                    pieces.insert(0, (b, b_ends));
                }
            }
        }
        out.arcs.extend(pieces);
    }

    /// The sub-swath from the event at `s` (node `event`) to the end `side` of `arc`
    /// (node `end`), if its midline is valid.
    fn beyond(&self, arc: &Arc, side: usize, (s, event): (f64, &Node), end: &Node) -> Option<Arc> {
        let swath = (self.light, self.e, self.eps, self.midlines);
        let ends = if side == 1 {
            [(s, event), (arc.span[1], end)]
        } else {
            [(arc.span[0], end), (s, event)]
        };
        validate_between(self.k, self.scene, self.hits, swath, ends)
    }

    /// The event between the midline of `arc` and its end `side` (end nodes `ends`):
    /// its parameter along the edge and its node, if that end's node does not land on
    /// the midline's receiver surface and the swath leaves it farther than ε along the
    /// edge from the node.
    fn find_event(&self, arc: &Arc, ends: [&Node; 2], side: usize) -> Option<(f64, Node)> {
        let surface = Surface::of(self, arc);
        let node = ends[side];
        if surface.holds(node.blocker.zip(node.receiver_point)) {
            return None;
        }
        let tol = edge_tol(self.scene, self.e, self.eps);
        let natives = swath_natives(self.k, self.scene, (self.light, self.e, self.midlines), ends);
        let mid = 0.5 * (arc.span[0] + arc.span[1]);
        let toward = if side == 1 { 1.0 } else { -1.0 };
        let inner = arc.span[side] - toward * EVENT_BRACKET * tol;
        if (inner - mid) * toward <= 0.0 {
            return None;
        }
        let at_end = self.landing(&natives, inner);
        if surface.holds(at_end.as_ref().and_then(|x| x.2)) {
            return None;
        }
        let last = self.landing(&natives, mid)?;
        let beyond = at_end.map(|x| x.1.generators).unwrap_or_default();
        let (lo, last, beyond) = self.bisect(&natives, &surface, (mid, last), (inner, beyond));
        Some((lo, self.event_node(last, &beyond)))
    }

    /// The change of receiver between `lo`, whose line lands on `surface` (its
    /// landing `last`), and `hi`, whose line does not (the generators it met,
    /// `beyond`), by bisection down to ε/8 along the edge: the last parameter on the
    /// surface, its landing, and what the first line past it met.
    fn bisect(
        &self,
        natives: &[Generator],
        surface: &Surface,
        (mut lo, mut last): (f64, Landing),
        (mut hi, mut beyond): (f64, Vec<Generator>),
    ) -> (f64, Landing, Vec<Generator>) {
        let tol = edge_tol(self.scene, self.e, self.eps);
        while (hi - lo).abs() > EVENT_BRACKET * tol {
            let m = 0.5 * (lo + hi);
            match self.landing(natives, m) {
                Some(x) if surface.holds(x.2) => (lo, last) = (m, x),
                x => (hi, beyond) = (m, x.map(|x| x.1.generators).unwrap_or_default()),
            }
        }
        (lo, last, beyond)
    }

    /// The event where the swath, from the node `from` towards the point `to` of its
    /// partition (parameters and node indices), stops landing on `surface`, and the
    /// sub-swath from the node to it, if the line just off the node lands on it, the
    /// line just before `to` does not, and the sub-swath's midline lands on it.
    fn seek_from_node(&self, nodes: &[Node], [from, to]: [(f64, usize); 2], surface: &Surface) -> Option<(Arc, Node)> {
        let tol = edge_tol(self.scene, self.e, self.eps);
        let toward = if to.0 > from.0 { 1.0 } else { -1.0 };
        let (inner, outer) = (
            from.0 + toward * EVENT_BRACKET * tol,
            to.0 - toward * EVENT_BRACKET * tol,
        );
        if (outer - inner) * toward <= 0.0 {
            return None;
        }
        let natives = swath_natives(
            self.k,
            self.scene,
            (self.light, self.e, self.midlines),
            [&nodes[from.1], &nodes[to.1]],
        );
        let last = self.landing(&natives, inner).filter(|x| surface.holds(x.2))?;
        let at_outer = self.landing(&natives, outer);
        if surface.holds(at_outer.as_ref().and_then(|x| x.2)) {
            return None;
        }
        let beyond = at_outer.map(|x| x.1.generators).unwrap_or_default();
        let (lo, last, beyond) = self.bisect(&natives, surface, (inner, last), (outer, beyond));
        let event = self.event_node(last, &beyond);
        let swath = (self.light, self.e, self.eps, self.midlines);
        let ends = if toward > 0.0 {
            [(from.0, &nodes[from.1]), (lo, &event)]
        } else {
            [(lo, &event), (from.0, &nodes[from.1])]
        };
        let arc = validate_between(self.k, self.scene, self.hits, swath, ends)?;
        surface
            .holds(Some((arc.receiver, arc.receiver_point)))
            .then_some((arc, event))
    }

    /// The swath line at `s`, its cast and where it lands (the blocker, or the face a
    /// valid unblocked line grazes, [`grazed_receiver`]), if the cast is valid.
    fn landing(&self, natives: &[Generator], s: f64) -> Option<Landing> {
        let swath = (self.light, self.e, self.eps, self.midlines);
        let (line, cast) = swath_cast(self.k, self.scene, self.hits, swath, natives, s)?;
        let lands = match &cast.blocker {
            Some(b) => Some((b.element, b.point)),
            None => grazed_receiver(self.scene, self.hits, self.light, line, self.e, self.eps)
                .map(|(f, x)| (Element::Face(f), x)),
        };
        Some((line, cast, lands))
    }

    /// The event node of a cast swath line, the last landing on the surface: its line,
    /// blocker and receiver point are that line's; the generators it met are that
    /// line's and then those the first line past the change met (`beyond`, within
    /// ε/8 along the edge): the event is the change between the two, and both sets
    /// are within ε of it. Its root is set when the graph's nodes are gathered
    /// ([`number_events`]).
    fn event_node(&self, (line, cast, _): Landing, beyond: &[Generator]) -> Node {
        let mut met = cast.generators;
        for g in beyond {
            if !met.contains(g) {
                met.push(*g);
            }
        }
        let (blocker, closing, receiver_point) = match cast.blocker {
            Some(b) => (Some(b.element), b.closing, Some(b.point)),
            None => (None, Vec::new(), None),
        };
        Node {
            kind: event_kind(self.light),
            generators: vec![Generator::Edge(self.e)],
            root: 0,
            crossing: false,
            line,
            met,
            blocker,
            closing,
            receiver_point,
        }
    }
}

/// The node an end names.
fn node_at<'a>(nodes: &'a [Node], events: &'a [Node], end: End) -> &'a Node {
    match end {
        End::Node(i) => &nodes[i],
        End::Event(j) => &events[j],
    }
}

/// The kind of the events of a light's swaths.
fn event_kind(light: Light) -> EslKind {
    match light {
        Light::Point(_) => EslKind::SE,
        Light::Directional(_) => EslKind::DE,
    }
}

/// The receiver surface of a sub-swath: its receiver (with its points: a face's
/// polygon, an edge's endpoints or a vertex) and the faces its pieces cross
/// ([`surface_pieces`]), with ε(1 + η).
pub(super) struct Surface {
    receiver: Element,
    receiver_points: Vec<DVec3>,
    faces: Vec<(Vec<DVec3>, DVec3)>,
    wide: f64,
}

impl Surface {
    fn of<K: ?Sized, H: ?Sized>(swath: &Swath<'_, K, H>, arc: &Arc) -> Surface {
        Surface::new(swath.scene, (swath.light, swath.eps, swath.silhouettes), arc)
    }

    pub(super) fn new(scene: &Scene, (light, eps, silhouettes): (Light, f64, &[EdgeId]), arc: &Arc) -> Surface {
        let pieces = surface_pieces(scene, (light, eps, silhouettes), arc);
        let mut ids: Vec<FaceId> = pieces.iter().map(|p| p.face).collect();
        ids.sort_unstable();
        ids.dedup();
        let faces = ids
            .into_iter()
            .map(|f| (scene.face_points(f).collect(), face_plane(scene, f).1))
            .collect();
        let receiver_points = match arc.receiver {
            Element::Face(f) => scene.face_points(f).collect(),
            Element::Edge(e) => scene.edge_points(e).to_vec(),
            Element::Vertex(v) => vec![scene.vertex(v)],
        };
        Surface {
            receiver: arc.receiver,
            receiver_points,
            faces,
            wide: eps * (1.0 + EPS_TEST_ETA),
        }
    }

    /// The surface of face `f` alone.
    fn of_face(scene: &Scene, f: FaceId, eps: f64) -> Surface {
        Surface {
            receiver: Element::Face(f),
            receiver_points: scene.face_points(f).collect(),
            faces: Vec::new(),
            wide: eps * (1.0 + EPS_TEST_ETA),
        }
    }

    /// Whether a line landing on `x` at point `p` lands on this surface: `x` is its
    /// receiver or `p` lies within ε(1 + η) of it or of one of its faces.
    pub(super) fn holds(&self, landing: Option<(Element, DVec3)>) -> bool {
        landing.is_some_and(|(x, p)| {
            x == self.receiver
                || self.near_receiver(p)
                || self
                    .faces
                    .iter()
                    .any(|(pts, n)| polygon_distance(pts, *n, p) <= self.wide)
        })
    }

    /// Whether `p` lies within ε(1 + η) of the receiver element.
    fn near_receiver(&self, p: DVec3) -> bool {
        let d = match self.receiver_points[..] {
            [q] => p.distance(q),
            [a, b] => segment_distance(p, a, b),
            ref pts => polygon_distance(pts, newell_normal(pts), p),
        };
        d <= self.wide
    }
}

/// Numbers the events that share a key otherwise (kind, generator, blocker) by their
/// order in `events` (swaths in edge order, then along each edge), as roots, after
/// those of the events already among `nodes` (placed by an earlier round).
pub(crate) fn number_events(nodes: &[Node], events: &mut [Node]) {
    let mut seen: BTreeMap<_, u8> = BTreeMap::new();
    for n in nodes.iter().filter(|n| matches!(n.kind, EslKind::SE | EslKind::DE)) {
        let count = seen.entry((n.kind, n.generators.clone(), n.blocker)).or_insert(0);
        *count = (*count).max(n.root.saturating_add(1));
    }
    for n in events.iter_mut() {
        let count = seen.entry((n.kind, n.generators.clone(), n.blocker)).or_insert(0);
        n.root = *count;
        *count = count.saturating_add(1);
    }
}

/// Places the events of the sharp graph (definition 18) at the arc ends that the
/// graph's invariants find open ([`open_ends`]): each such arc is searched towards that
/// end and split at the events found; the events join the nodes (in key order), each
/// event is joined to the boundary it ends on ([`join_events`]) and the arcs are sorted
/// again. Returns how many events were placed and how many sub-swaths were split to
/// join them. Only open ends are searched: where a boundary is closed, a change of
/// receiver inside a sub-swath that no node marks is within ε of the ones that close
/// it (a line grazing an occluder's silhouette near the node where the boundaries
/// meet), and the boundary drawn to the node is the one the shading needs. At an open
/// end at a vertex's node the arcs of the vertex's other silhouette edges towards it
/// are searched too, and at an edge pair's node those of the pair's other edge
/// ([`node_partners`]); the silhouette edges there with no sub-swath at the node
/// are searched from it ([`seek_partners`]); searching every other arc at an open
/// end's node closed more ends but made more regions leak.
///
/// The search runs in rounds, at most [`MAX_EVENT_ROUNDS`], until a round places no
/// event: an event is a new point of its edge's partition, so in the next round a
/// search from a vertex's node ([`seek_partners`]) runs towards it instead of towards
/// a farther node, with that nearer end's generators as its midline natives
/// (definition 15), and the sub-swaths split at it are searched from their own
/// midlines.
pub(crate) fn place_events<K, H>(k: &K, hits: &H, graph: &mut Graph, scene: &Scene) -> (usize, usize)
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let (mut placed, mut joined) = (0, 0);
    for _ in 0..MAX_EVENT_ROUNDS {
        let (p, j) = place_round(k, hits, graph, scene);
        placed += p;
        joined += j;
        if p == 0 {
            break;
        }
    }
    (placed, joined)
}

/// One round of [`place_events`]: the events of the arc ends open now.
fn place_round<K, H>(k: &K, hits: &H, graph: &mut Graph, scene: &Scene) -> (usize, usize)
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let open: Vec<(usize, usize, FaceId)> = open_ends(scene, graph)
        .into_iter()
        .filter_map(|v| match v {
            Violation::OpenEnd { arc, node, face } => {
                let side = graph.arcs[arc].ends.iter().position(|&n| n == node)?;
                Some((arc, side, face))
            }
            _ => None,
        })
        .collect();
    let mut sides: Vec<(usize, usize)> = open.iter().map(|&(arc, side, _)| (arc, side)).collect();
    let partners = node_partners(scene, graph, &sides);
    sides.extend(partners);
    sides.sort_unstable();
    sides.dedup();
    if sides.is_empty() {
        return (0, 0);
    }
    let mut out = Refined::default();
    seek_partners(k, hits, graph, scene, &open, &mut out);
    let mut replaced = vec![false; graph.arcs.len()];
    let mut at = 0;
    while at < sides.len() {
        let arc = sides[at].0;
        let these: Vec<usize> = sides[at..].iter().take_while(|x| x.0 == arc).map(|x| x.1).collect();
        at += these.len();
        let a = graph.arcs[arc].clone();
        let swath = Swath::of_graph(k, hits, graph, scene, a.edge);
        let before = out.events.len();
        let mut one = Refined {
            arcs: Vec::new(),
            events: std::mem::take(&mut out.events),
        };
        swath.push_refined(&graph.nodes, a, &these, &mut one);
        out.events = one.events;
        if out.events.len() > before {
            replaced[arc] = true;
            out.arcs.extend(one.arcs);
        }
    }
    let placed = out.events.len();
    let base = graph.nodes.len();
    let mut arcs: Vec<Arc> = std::mem::take(&mut graph.arcs)
        .into_iter()
        .zip(replaced)
        .filter_map(|(a, r)| (!r).then_some(a))
        .collect();
    arcs.extend(out.arcs.into_iter().map(|(mut a, ends)| {
        a.ends = ends.map(|x| match x {
            End::Node(i) => i,
            End::Event(j) => base + j,
        });
        a
    }));
    number_events(&graph.nodes, &mut out.events);
    insert_nodes(&mut graph.nodes, out.events, &mut arcs);
    graph.arcs = arcs;
    let joined = join_events(k, hits, graph, scene);
    let mut arcs = std::mem::take(&mut graph.arcs);
    arcs.sort_by_cached_key(|a| graph.arc_key(a));
    arcs.dedup_by(|x, y| graph.arc_key(x) == graph.arc_key(y));
    graph.arcs = arcs;
    (placed, joined)
}

/// Adds `extra` to the nodes (in key order) and renumbers the arcs' ends, which index
/// `nodes` followed by `extra`.
fn insert_nodes(nodes: &mut Vec<Node>, extra: Vec<Node>, arcs: &mut [Arc]) {
    let mut all = std::mem::take(nodes);
    all.extend(extra);
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by_cached_key(|&i| all[i].key());
    let mut new_index = vec![0; all.len()];
    for (at, &i) in order.iter().enumerate() {
        new_index[i] = at;
    }
    let mut slots: Vec<Option<Node>> = all.into_iter().map(Some).collect();
    *nodes = order.iter().filter_map(|&i| slots[i].take()).collect();
    for a in arcs {
        a.ends = a.ends.map(|i| new_index[i]);
    }
}

/// At an open end at a vertex's node or an edge pair's node on face `f` (`open`: arc,
/// end, face), each silhouette edge `g` of the vertex, or the pair's other edge, with
/// no sub-swath at the node is searched from the node: its sub-swath there was not
/// kept (its midline blocked, or landing nowhere or elsewhere), while its lines near
/// the node land on `f`, where the boundary continues. The change is found by
/// bisection from the node towards the next point of `g`'s partition, on both sides
/// for an edge pair's node ([`Swath::seek_from_node`]); the event and the sub-swath
/// from the node to it, validated by its own midline, are added to `out`. From a
/// vertex's node with no point of `g`'s partition inwards (the line of `g`'s other
/// endpoint is not valid), the search runs to that endpoint, with the node's natives,
/// and its event is kept only if it met another silhouette edge, whose boundary (or
/// the receiver's border, when that edge is one of the face's) the new one ends on:
/// elsewhere such a change is the edge's own faces closing the fan, and the sub-swath
/// would end at an event no boundary closes (on the bunny under three directional
/// lights, kept everywhere, it opened more ends than it closed).
fn seek_partners<K, H>(
    k: &K,
    hits: &H,
    graph: &Graph,
    scene: &Scene,
    open: &[(usize, usize, FaceId)],
    out: &mut Refined,
) where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let on = nodes_by_generator(&graph.nodes);
    for (n, g, f) in bare_partners(scene, graph, open) {
        let placed = sorted_on_edge(scene, &graph.nodes, &on, g, (graph.eps, Coincident::OnePoint));
        let Some(at) = placed.iter().position(|p| p.1 == n) else {
            continue;
        };
        let swath = Swath::of_graph(k, hits, graph, scene, g);
        let surface = Surface::of_face(scene, f, graph.eps);
        for (next, far_end) in partition_neighbours(&placed, at, vertex_of(&graph.nodes[n]).is_some()) {
            if let Some((arc, event)) = swath.seek_from_node(&graph.nodes, [placed[at], next], &surface) {
                if far_end && !meets_other_silhouette(graph, &event, g) {
                    continue;
                }
                let j = End::Event(out.events.len());
                out.events.push(event);
                let ends = if placed[at].0 < next.0 {
                    [End::Node(n), j]
                } else {
                    [j, End::Node(n)]
                };
                out.arcs.push((arc, ends));
            }
        }
    }
}

/// Whether the event met a silhouette edge other than `g`: one it can be joined to
/// ([`join_events`]), or an edge of the receiver, whose border it ends on.
fn meets_other_silhouette(graph: &Graph, event: &Node, g: EdgeId) -> bool {
    event
        .met
        .iter()
        .any(|x| matches!(*x, Generator::Edge(o) if o != g && graph.silhouettes.binary_search(&o).is_ok()))
}

/// The points of a partition `placed` to search towards from its point `at`: for a
/// vertex's node, the next one inwards (the node is at an end of its edge), or, if
/// there is none, the edge's far end (flagged `true`: its endpoint's line is not
/// valid, so no node marks it); otherwise the one before and the one after.
fn partition_neighbours(placed: &[(f64, usize)], at: usize, vertex: bool) -> Vec<((f64, usize), bool)> {
    let before = at.checked_sub(1).and_then(|i| placed.get(i)).copied();
    let after = placed.get(at + 1).copied();
    let (s, n) = placed[at];
    if !vertex {
        return [before, after].into_iter().flatten().map(|p| (p, false)).collect();
    }
    let (inward, far_end) = if s < 0.5 { (after, 1.0) } else { (before, 0.0) };
    vec![inward.map_or(((far_end, n), true), |p| (p, false))]
}

/// The (node, edge, face) of [`seek_partners`]: at each open end at a vertex's node on
/// a face, the vertex's silhouette edges with no sub-swath at the node; at an edge
/// pair's node (`SEE`, `DEE`), the pair's other edge if it is a silhouette edge with
/// none (in order, once).
fn bare_partners(scene: &Scene, graph: &Graph, open: &[(usize, usize, FaceId)]) -> Vec<(usize, EdgeId, FaceId)> {
    let mut seeds = Vec::new();
    for &(arc, side, f) in open {
        let n = graph.arcs[arc].ends[side];
        for g in partner_edges(scene, graph, arc, n) {
            let bare = !graph.arcs.iter().any(|a| a.edge == g && a.ends.contains(&n));
            if bare && graph.silhouettes.binary_search(&g).is_ok() {
                seeds.push((n, g, f));
            }
        }
    }
    seeds.sort_unstable();
    seeds.dedup();
    seeds
}

/// The edges whose boundaries may continue one of `arc` ending at its node `n`: a
/// vertex's edges at an `SV` or `DV` node, the pair's other edge at an `SEE` or `DEE`
/// node, none at other nodes.
fn partner_edges(scene: &Scene, graph: &Graph, arc: usize, n: usize) -> Vec<EdgeId> {
    let node = &graph.nodes[n];
    match (vertex_of(node), node.kind) {
        (Some(v), _) => scene.vertex_edges(v).collect(),
        (None, EslKind::SEE | EslKind::DEE) => node
            .generators
            .iter()
            .filter_map(|g| match *g {
                Generator::Edge(x) if x != graph.arcs[arc].edge => Some(x),
                _ => None,
            })
            .collect(),
        (None, _) => Vec::new(),
    }
}

/// The other ends at the nodes of `sides` (arc, end): at an open end at an `SV` or
/// `DV` node, the arcs of the vertex's other silhouette edges, towards that node; at
/// an `SEE` or `DEE` node, those of the pair's other edge ([`partner_edges`]). A
/// boundary that ends open at such a node continues on the other edge's swath, whose
/// midline may land elsewhere (on a face beyond the receiver's border, where its lines
/// pass within ε of that border): that sub-swath is the one to search for the change
/// of receiver.
fn node_partners(scene: &Scene, graph: &Graph, sides: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for &(arc, side) in sides {
        let n = graph.arcs[arc].ends[side];
        let edges = partner_edges(scene, graph, arc, n);
        for (j, b) in graph.arcs.iter().enumerate() {
            if j == arc || !edges.contains(&b.edge) {
                continue;
            }
            if let Some(end) = b.ends.iter().position(|&x| x == n) {
                out.push((j, end));
            }
        }
    }
    out
}

/// The vertex of an `SV` or `DV` node.
fn vertex_of(node: &Node) -> Option<VertexId> {
    match (node.kind, &node.generators[..]) {
        (EslKind::SV | EslKind::DV, [Generator::Vertex(v)]) => Some(*v),
        _ => None,
    }
}
