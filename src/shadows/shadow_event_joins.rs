//! Events joined to the boundaries they end on (definition 18): the sub-swath of the
//! other silhouette edge an event's lines come within ε of is split at the event, or,
//! where none reaches it, the event is one more point of that edge's partition.

use super::shadow_events::{EVENT_BRACKET, Surface};
use super::shadow_graph::{Arc, Graph};
use super::shadow_receiver::arc_pieces;
use super::shadow_swath::{
    Coincident, Midlines, edge_parameter, edge_tol, nodes_by_generator, sorted_on_edge, validate_between,
};
use crate::casting::HitSource;
use crate::kernel::Kernel;
use crate::scene::{EdgeId, Element, Scene};
use crate::stabbing::{EslKind, Generator};
use std::collections::BTreeMap;

/// Joins each event to the boundary it ends on (definition 18). An event lies where
/// its swath's lines come within ε of another silhouette edge `g` (one of the
/// generators it met): past it the swath is received by `g`'s faces, and on the first
/// receiver the boundary ends on `g`'s boundary, a T as at an exact SEE node, whose
/// meeting point no node of `g`'s partition marks. The sub-swath of `g` that holds
/// the point of `g` nearest the event's line (farther than ε/8 from its ends) and
/// whose receiver surface holds the event's landing (on either side of the change,
/// [`lands_on`]) is split there into two
/// sub-swaths ending at the event, each validated by its own midline and kept if
/// valid ([`split_at_event`]). Where no sub-swath of `g` reaches the
/// event, the event is a point of `g`'s partition ([`fill_at_event`]). Returns how
/// many sub-swaths were split or added that the graph did not have.
pub(super) fn join_events<K, H>(k: &K, hits: &H, graph: &mut Graph, scene: &Scene) -> usize
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let events: Vec<usize> = (0..graph.nodes.len())
        .filter(|&i| matches!(graph.nodes[i].kind, EslKind::SE | EslKind::DE))
        .collect();
    let on = nodes_by_generator(&graph.nodes);
    let mut joined = 0;
    for i in events {
        let node = &graph.nodes[i];
        let own = node.generators.first().copied();
        let others: Vec<EdgeId> = node
            .met
            .iter()
            .filter_map(|g| match *g {
                Generator::Edge(g) if Some(Generator::Edge(g)) != own => Some(g),
                _ => None,
            })
            .filter(|g| graph.silhouettes.binary_search(g).is_ok())
            .collect();
        for g in others {
            if let Some((at, halves)) = split_at_event(k, hits, graph, scene, (i, g)) {
                joined += usize::from(halves.iter().any(|h| is_new(graph, h)));
                graph.arcs.splice(at..=at, halves);
            } else {
                let filled = fill_at_event(k, hits, graph, scene, (i, g), &on);
                joined += filled.iter().filter(|a| is_new(graph, a)).count();
                graph.arcs.extend(filled);
            }
        }
    }
    joined
}

/// Whether no arc of `graph` has the key of `arc`: a join in a later round of
/// [`place_events`](super::shadow_events) may give a sub-swath an earlier one gave,
/// which the arcs' deduplication removes and which is not counted again.
fn is_new(graph: &Graph, arc: &Arc) -> bool {
    let key = graph.arc_key(arc);
    // Equal keys have end nodes of equal keys, which are the same nodes (the nodes'
    // keys are distinct): the ends are compared first, without building keys.
    !graph.arcs.iter().any(|x| x.ends == arc.ends && graph.arc_key(x) == key)
}

/// Where no sub-swath of `g` reaches the point of event `i` ([`join_events`]): the
/// partition's sub-swath there was not valid at its midline (`g`'s lines are blocked
/// over part of it and valid past a change no catalogue node marks, which the event
/// marks). The event is one more point of `g`'s partition there: the sub-swaths
/// between it and its neighbours in the partition (farther than ε/8 along `g`) that no
/// sub-swath of `g` overlaps are validated, and each valid one whose receiver surface
/// holds the event's landing is returned.
fn fill_at_event<K, H>(
    k: &K,
    hits: &H,
    graph: &Graph,
    scene: &Scene,
    (i, g): (usize, EdgeId),
    on: &BTreeMap<Generator, Vec<usize>>,
) -> Vec<Arc>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let (s, margin) = event_parameter(scene, graph, (i, g));
    let of_g = || graph.arcs.iter().filter(|x| x.edge == g);
    if of_g().any(|x| x.span[0] - margin <= s && s <= x.span[1] + margin) {
        return Vec::new();
    }
    let placed = sorted_on_edge(scene, &graph.nodes, on, g, (graph.eps, Coincident::OnePoint));
    let prev = placed
        .iter()
        .rev()
        .find(|p| p.0 < s - margin)
        .map(|&(sp, ip)| [(sp, ip), (s, i)]);
    let next = placed
        .iter()
        .find(|p| p.0 > s + margin)
        .map(|&(sn, inext)| [(s, i), (sn, inext)]);
    let swath = (graph.light, g, graph.eps, Midlines::JoinedSilhouettes);
    let mut out = Vec::new();
    for ends in [prev, next].into_iter().flatten() {
        let [(s0, i0), (s1, i1)] = ends;
        if of_g().any(|x| x.span[0] < s1 && x.span[1] > s0) {
            continue;
        }
        let pair = [(s0, &graph.nodes[i0]), (s1, &graph.nodes[i1])];
        let Some(mut arc) = validate_between(k, scene, hits, swath, pair) else {
            continue;
        };
        if lands_on(scene, graph, &arc, i) {
            arc.ends = [i0, i1];
            out.push(arc);
        }
    }
    out
}

/// The parameter along `g` of its point nearest the line of event `i`, and ε/8 along
/// `g` as a parameter margin.
fn event_parameter(scene: &Scene, graph: &Graph, (i, g): (usize, EdgeId)) -> (f64, f64) {
    let [a, b] = scene.edge_points(g);
    let s = edge_parameter(graph.nodes[i].line, a, b);
    (s, EVENT_BRACKET * edge_tol(scene, g, graph.eps))
}

/// Whether event `i` lands on the receiver surface of `arc`: its own landing (the
/// last line on the searched sub-swath's surface), or where a sub-swath of its own
/// edge beyond the change ends at it (the first receiver past the change, where the
/// boundary may end on `arc`'s).
fn lands_on(scene: &Scene, graph: &Graph, arc: &Arc, i: usize) -> bool {
    let surface = Surface::new(scene, (graph.light, graph.eps, &graph.silhouettes), arc);
    let event = &graph.nodes[i];
    if surface.holds(event.blocker.zip(event.receiver_point)) {
        return true;
    }
    let own = event.generators.first().copied();
    graph
        .arcs
        .iter()
        .filter(|b| Some(Generator::Edge(b.edge)) == own && b.ends.contains(&i))
        .any(|b| {
            let pieces = arc_pieces(scene, graph, b);
            let at_event = if b.ends[0] == i { pieces.first() } else { pieces.last() };
            let end = usize::from(b.ends[0] != i);
            let toward = if end == 1 { 1.0 } else { -1.0 };
            at_event.is_some_and(|p| {
                (p.span[end] - b.span[end]) * toward >= 0.0
                    && surface.holds(Some((Element::Face(p.face), p.points[end])))
            })
        })
}

/// The sub-swath of `g` that event `i` lies on ([`join_events`]) and its halves split
/// at the event that are valid at their own midlines. A half that is not valid is
/// dropped: the event marks where `g`'s lines change, and the whole sub-swath's
/// midline, on the valid side, did not see the change (the bunny under a directional
/// light: `g`'s lines past the event are blocked by a face of the event's own edge).
/// If neither half is valid the sub-swath is kept whole. The split is made when the
/// whole sub-swath's receiver surface, or a half's, holds the event's landing
/// ([`lands_on`]): `g`'s receiver may change at the event too, where the whole's
/// midline, on one side, lands on another face than the half on the other.
fn split_at_event<K, H>(
    k: &K,
    hits: &H,
    graph: &Graph,
    scene: &Scene,
    (i, g): (usize, EdgeId),
) -> Option<(usize, Vec<Arc>)>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let event = &graph.nodes[i];
    let (s, margin) = event_parameter(scene, graph, (i, g));
    let at = graph
        .arcs
        .iter()
        .position(|x| x.edge == g && x.span[0] + margin < s && s < x.span[1] - margin && !x.ends.contains(&i))?;
    let arc = &graph.arcs[at];
    let whole = lands_on(scene, graph, arc, i);
    let swath = (graph.light, g, graph.eps, Midlines::JoinedSilhouettes);
    let [n0, n1] = arc.ends.map(|x| &graph.nodes[x]);
    let lo = validate_between(k, scene, hits, swath, [(arc.span[0], n0), (s, event)]);
    let hi = validate_between(k, scene, hits, swath, [(s, event), (arc.span[1], n1)]);
    let halves: Vec<Arc> = [(lo, [arc.ends[0], i]), (hi, [i, arc.ends[1]])]
        .into_iter()
        .filter_map(|(half, ends)| half.map(|h| Arc { ends, ..h }))
        .collect();
    if !whole && !halves.iter().any(|h| lands_on(scene, graph, h, i)) {
        return None;
    }
    (!halves.is_empty()).then_some((at, halves))
}
