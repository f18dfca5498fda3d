//! The final graph construction of fig. 6.4, for a point or directional light.

use std::time::{Duration, Instant};

use rayon::prelude::*;

use super::shadow_enumerate::viewer_of;
use super::shadow_enumerate::{
    Candidate, Outcome, cast_candidate, edge_pair_candidates, silhouette_edges, silhouette_vertices, vertex_candidates,
};
use super::shadow_events::place_events;
use super::shadow_graph::{Graph, Node};
use super::shadow_overlap::{Context, OverlapStats, merge_overlaps};
use super::shadow_swath::{Coincident, Midlines, edge_parameter, sub_swaths};
use super::shadow_vertex_merge::merge_at_vertices;
use crate::casting::{GridHits, LightHits};
use crate::kernel::Kernel;
use crate::predicates::{EdgeClass, edge_silhouette};
use crate::scene::EdgeId;
use crate::stabbing::{Generator, Light};

/// Reports progress of long phases (a progress bar, or nothing).
pub trait Progress: Sync {
    /// A phase of `total` steps starts.
    fn phase(&self, _name: &'static str, _total: u64) {}
    /// `n` more steps are done.
    fn tick(&self, _n: u64) {}
}

/// No progress report.
impl Progress for () {}

/// Wall-clock time of each phase.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct PhaseTimes {
    /// Silhouettes and candidate enumeration (with the swath-casting traversal).
    pub enumeration: Duration,
    /// ESL casting of the candidates.
    pub casting: Duration,
    /// Swath partitioning and midline casting.
    pub swaths: Duration,
}

/// Counts of one graph construction.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct SkeletonStats {
    /// Silhouette edges seen from the light.
    pub silhouette_edges: usize,
    /// Vertices on them.
    pub silhouette_vertices: usize,
    /// SV/DV candidates cast.
    pub vertex_candidates: usize,
    /// SEE/DEE candidates cast.
    pub edge_pair_candidates: usize,
    /// SEE/DEE candidates not cast: their non-silhouette edge comes first along the line
    /// and blocks it before the silhouette edge (definition 15).
    pub edge_pairs_blocked_in_front: usize,
    /// Valid ESLs (nodes not crossing a receiver edge).
    pub valid: usize,
    /// Receiver-crossing nodes.
    pub crossing: usize,
    /// Arcs (validated sub-swaths).
    pub arcs: usize,
    /// Events placed on the swaths where their receiver changes with no node there
    /// (definition 18, kind `SE` or `DE`), counted among the nodes.
    pub events: usize,
    /// Sub-swaths split at an event, or added between it and its neighbours, to join
    /// it to the boundary it ends on (definition 18).
    pub event_joins: usize,
    /// The merge of overlapping swaths of silhouette edges coplanar with the light
    /// (§5.2, fig. 5.8).
    pub overlaps: OverlapStats,
    /// Faces that support a point light (its polygon within ε of the light,
    /// [`Light::support_faces`]): they do not occlude it.
    pub support_faces: usize,
    /// Time per phase.
    pub times: PhaseTimes,
}

/// The sharp-shadow graph of `light` over the scene of `hits` at `eps` (fig. 6.4):
/// nested enumeration and casting of SV and SEE candidates from the silhouette, then
/// the silhouette edges' swaths partitioned and validated, and the overlapping swaths
/// of silhouette edges coplanar with the light merged per receiver (§5.2, fig. 5.8,
/// [`OverlapStats`]). The candidates are cast with the joined-silhouette rule of
/// definition 15 ([`cast_candidate`]), and an edge-pair node through a vertex whose
/// node stands for it is merged into that node (`merge_at_vertices`). Parallel over
/// candidates; the output is the same for any thread count.
pub fn skeleton<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: Light,
    eps: f64,
    progress: &dyn Progress,
) -> (Graph, SkeletonStats) {
    let scene = hits.scene();
    let mut stats = SkeletonStats::default();
    let start = Instant::now();
    if let Light::Point(l) = light {
        // Every cast of the skeleton runs along a line from the light.
        hits.prepare_point_light(l);
    }
    let support = light.support_faces(scene, eps);
    stats.support_faces = support.len();
    let casts = LightHits::new(hits, support);
    let silhouettes = silhouette_edges(k, scene, light);
    let candidates = enumerate(k, hits, light, &silhouettes, eps, progress, &mut stats);
    stats.times.enumeration = start.elapsed();

    let start = Instant::now();
    progress.phase("cast", candidates.len() as u64);
    let mut nodes: Vec<Node> = candidates
        .par_iter()
        .filter_map(|c| {
            progress.tick(1);
            node_of(c, cast_candidate(k, scene, &casts, c, eps))
        })
        .collect();
    nodes.sort_by_cached_key(Node::key);
    nodes.dedup_by_key(|n| n.key());
    let nodes = merge_at_vertices(k, scene, nodes, eps);
    stats.valid = nodes.iter().filter(|n| !n.crossing).count();
    stats.crossing = nodes.len() - stats.valid;
    stats.times.casting = start.elapsed();

    let start = Instant::now();
    progress.phase("swaths", silhouettes.len() as u64);
    let mut graph = Graph {
        light,
        eps,
        silhouettes,
        nodes,
        arcs: Vec::new(),
    };
    let arcs = sub_swaths(
        k,
        scene,
        &casts,
        light,
        &graph.nodes,
        &graph.silhouettes,
        eps,
        (Coincident::OnePoint, Midlines::JoinedSilhouettes),
    );
    let context = Context {
        k,
        scene,
        hits: &casts,
        light,
        nodes: &graph.nodes,
        silhouettes: &graph.silhouettes,
        eps,
    };
    let (mut arcs, overlaps) = merge_overlaps(&context, arcs);
    stats.overlaps = overlaps;
    arcs.sort_by_cached_key(|a| graph.arc_key(a));
    // Swaths of edges within ε of each other (seen from the light) are enriched with
    // each other's edge and give the same sub-swath twice: keep one.
    arcs.dedup_by(|x, y| graph.arc_key(x) == graph.arc_key(y));
    graph.arcs = arcs;
    (stats.events, stats.event_joins) = place_events(k, &casts, &mut graph, scene);
    stats.arcs = graph.arcs.len();
    stats.silhouette_edges = graph.silhouettes.len();
    stats.times.swaths = start.elapsed();
    (graph, stats)
}

/// The candidates of fig. 6.4: SV (DV) for the silhouette vertices, then the SEE (DEE)
/// of each silhouette edge's swath, each generator set once, without those certainly
/// blocked in front ([`blocked_in_front`]).
fn enumerate<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: Light,
    silhouettes: &[EdgeId],
    eps: f64,
    progress: &dyn Progress,
    stats: &mut SkeletonStats,
) -> Vec<Candidate> {
    let scene = hits.scene();
    let vertices = silhouette_vertices(scene, silhouettes);
    stats.silhouette_vertices = vertices.len();
    let mut candidates = vertex_candidates(scene, light, &vertices);
    stats.vertex_candidates = candidates.len();
    progress.phase("enumerate", silhouettes.len() as u64);
    let pairs: Vec<Vec<Candidate>> = silhouettes
        .par_iter()
        .map(|&e| {
            progress.tick(1);
            edge_pair_candidates(k, hits, light, e, eps)
        })
        .collect();
    let pairs = unique_pairs(pairs.into_iter().flatten().collect());
    let before = pairs.len();
    let pairs: Vec<Candidate> = pairs
        .into_par_iter()
        .filter(|c| !blocked_in_front(k, scene, silhouettes, (light, c), eps))
        .collect();
    stats.edge_pairs_blocked_in_front = before - pairs.len();
    stats.edge_pair_candidates = pairs.len();
    candidates.extend(pairs);
    candidates
}

/// Whether an edge-pair candidate is certainly invalid without casting: one of its edges
/// is `Block` as seen from the light (fig. 4.9; the line passes through the light, so it
/// finds the same class, and such an edge blocks by itself, definition 15), neither of that edge's
/// endpoints is within ε of the line (an endpoint would stand for it), and it comes
/// before the other edge along the line by more than the depth pad. Such a line is
/// blocked before its other native generator, so it is neither valid nor crossing.
fn blocked_in_front<K: Kernel + ?Sized>(
    k: &K,
    scene: &crate::scene::Scene,
    silhouettes: &[EdgeId],
    (light, c): (Light, &Candidate),
    eps: f64,
) -> bool {
    let [Generator::Edge(a), Generator::Edge(b)] = c.generators[..] else {
        return false;
    };
    let (sa, sb) = (
        silhouettes.binary_search(&a).is_ok(),
        silhouettes.binary_search(&b).is_ok(),
    );
    let (front, back) = match (sa, sb) {
        (true, false) => (b, a),
        (false, true) => (a, b),
        _ => return false,
    };
    if edge_silhouette(k, scene, front, viewer_of(light)) != EdgeClass::Block {
        return false;
    }
    let [p, q] = scene.edge_points(front);
    if k.vertex_hit(p, c.line, eps) || k.vertex_hit(q, c.line, eps) {
        return false;
    }
    let depth = |e: EdgeId| {
        let [u, v] = scene.edge_points(e);
        let s = edge_parameter(c.line, u, v);
        let x = u + (v - u) * s;
        (x - c.line.origin).dot(c.line.dir()) / c.line.dir().length_squared()
    };
    let pad = BLOCKED_IN_FRONT_PADS * eps / c.line.dir().length();
    depth(front) + pad < depth(back)
}

/// The depth margin of [`blocked_in_front`], in depth pads (definition 14): depths
/// closer than this are left to the cast, whose tie rules decide them.
const BLOCKED_IN_FRONT_PADS: f64 = 4.0;

/// The edge-pair candidates, each generator set and root once (a pair of silhouette
/// edges is found from both swaths), in key order.
fn unique_pairs(mut c: Vec<Candidate>) -> Vec<Candidate> {
    c.sort_by(|x, y| (&x.generators, x.root).cmp(&(&y.generators, y.root)));
    c.dedup_by(|x, y| x.generators == y.generators && x.root == y.root);
    c
}

fn node_of(c: &Candidate, outcome: Outcome) -> Option<Node> {
    let (cast, crossing) = match outcome {
        Outcome::Valid(cast) => (cast, false),
        Outcome::Crossing(cast) => (cast, true),
        Outcome::Invalid => return None,
    };
    let (blocker, closing, receiver_point) = match cast.blocker {
        Some(b) => (Some(b.element), b.closing, Some(b.point)),
        None => (None, Vec::new(), None),
    };
    Some(Node {
        kind: c.kind,
        generators: c.generators.clone(),
        root: c.root,
        crossing,
        line: c.line,
        met: cast.generators,
        blocker,
        closing,
        receiver_point,
    })
}
