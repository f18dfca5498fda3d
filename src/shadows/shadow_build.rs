//! The final graph construction of fig. 6.4, for a point or directional light.

use std::time::{Duration, Instant};

use rayon::prelude::*;

use super::shadow_enumerate::{
    Candidate, Outcome, cast_candidate, edge_pair_candidates, silhouette_edges, silhouette_vertices, vertex_candidates,
};
use super::shadow_graph::{Graph, Node};
use super::shadow_swath::sub_swaths;
use crate::casting::GridHits;
use crate::kernel::Kernel;
use crate::stabbing::Light;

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
    /// Valid ESLs (nodes not crossing a receiver edge).
    pub valid: usize,
    /// Receiver-crossing nodes.
    pub crossing: usize,
    /// Arcs (validated sub-swaths).
    pub arcs: usize,
    /// Time per phase.
    pub times: PhaseTimes,
}

/// The sharp-shadow graph of `light` over the scene of `hits` at `eps` (fig. 6.4):
/// nested enumeration and casting of SV and SEE candidates from the silhouette, then
/// the silhouette edges' swaths partitioned and validated. Parallel over candidates;
/// the output is the same for any thread count.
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
    let silhouettes = silhouette_edges(k, scene, light);
    let vertices = silhouette_vertices(scene, &silhouettes);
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
    candidates.extend(unique_pairs(pairs.into_iter().flatten().collect()));
    stats.edge_pair_candidates = candidates.len() - stats.vertex_candidates;
    stats.times.enumeration = start.elapsed();

    let start = Instant::now();
    progress.phase("cast", candidates.len() as u64);
    let mut nodes: Vec<Node> = candidates
        .par_iter()
        .filter_map(|c| {
            progress.tick(1);
            node_of(c, cast_candidate(k, scene, hits, c, eps))
        })
        .collect();
    nodes.sort_by_cached_key(Node::key);
    nodes.dedup_by_key(|n| n.key());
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
    let mut arcs = sub_swaths(k, scene, hits, light, &graph.nodes, &graph.silhouettes, eps);
    arcs.sort_by_cached_key(|a| graph.arc_key(a));
    // Swaths of edges within ε of each other (seen from the light) are enriched with
    // each other's edge and give the same sub-swath twice: keep one.
    arcs.dedup_by(|x, y| graph.arc_key(x) == graph.arc_key(y));
    graph.arcs = arcs;
    stats.arcs = graph.arcs.len();
    stats.silhouette_edges = graph.silhouettes.len();
    stats.silhouette_vertices = vertices.len();
    stats.times.swaths = start.elapsed();
    (graph, stats)
}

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
