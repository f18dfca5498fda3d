//! The constrained Delaunay triangulation of one face's arrangement (§6.5), with spade.
//!
//! Only spade's checked calls are used. `ConstrainedDelaunayTriangulation::insert`
//! validates coordinates and returns an error; `try_add_constraint` looks for conflicts
//! first and leaves the triangulation unchanged (returning no edge) when the segment
//! would cross an existing constraint. Not used, because they can panic on valid input:
//! `add_constraint`, `add_constraint_edge` and `add_constraint_edges` (panic on any
//! crossing), and `add_constraint_and_split` (asserts that the re-insertion after a split
//! succeeds, which rounding of the split point can defeat). Crossings are split before
//! spade sees them ([`Arrangement`]), so `try_add_constraint` suffices; what it refuses
//! is returned for the report.
//!
//! All vertices are inserted before any constraint, so no later insertion splits a
//! constraint edge and every constraint edge joins two of the arrangement's vertices.

use super::meshing_arrange::Arrangement;
use super::meshing_cdt::ConstraintKind;
use spade::handles::FixedVertexHandle;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};
use std::collections::BTreeMap;

/// The triangulation type: plain positions; the arrangement vertex of each spade vertex
/// is kept beside it ([`Triangulated::vertex_of_handle`]).
pub(crate) type Cdt = ConstrainedDelaunayTriangulation<Point2<f64>>;

/// A triangulated face and what insertion did.
pub(crate) struct Triangulated {
    /// The triangulation.
    pub cdt: Cdt,
    /// For each spade vertex (by handle index), the arrangement vertex that created it.
    pub vertex_of_handle: Vec<u32>,
    /// Pieces inserted.
    pub pieces_inserted: usize,
    /// Pieces refused (keys into the arrangement's pieces), in key order.
    pub refused_pieces: Vec<(u32, u32)>,
    /// How many of the refused pieces are border pieces.
    pub border_pieces_refused: usize,
    /// Arrangement vertices spade refused.
    pub vertices_refused: usize,
    /// Inner constraint edges (spade handle indices, smaller first), sorted.
    pub constraint_edges: Vec<[u32; 2]>,
    /// Their kinds.
    pub constraint_edge_kinds: Vec<ConstraintKind>,
    /// Border edges (smaller first), sorted.
    pub border_edges: Vec<[u32; 2]>,
}

/// What the pieces inserted along one spade edge were.
#[derive(Clone, Copy, Debug, Default)]
struct EdgeTag {
    border: bool,
    kind: Option<ConstraintKind>,
}

/// Triangulates the arrangement: vertices, then border pieces, then the other pieces, in
/// key order. `kinds[i]` is the kind of constraint `i`. `None` if the vertices span no
/// triangle (the face is flat at f64 precision).
pub(crate) fn triangulate(arr: &Arrangement, kinds: &[ConstraintKind]) -> Option<Triangulated> {
    let mut cdt = Cdt::new();
    let (handles, vertex_of_handle, vertices_refused) = insert_vertices(&mut cdt, arr);
    if cdt.num_inner_faces() == 0 {
        return None;
    }
    let mut tags: BTreeMap<usize, EdgeTag> = BTreeMap::new();
    let mut out = Triangulated {
        cdt,
        vertex_of_handle,
        pieces_inserted: 0,
        refused_pieces: Vec::new(),
        border_pieces_refused: 0,
        vertices_refused,
        constraint_edges: Vec::new(),
        constraint_edge_kinds: Vec::new(),
        border_edges: Vec::new(),
    };
    for border_pass in [true, false] {
        for (&key, piece) in arr.pieces.iter().filter(|(_, p)| p.is_border() == border_pass) {
            let kind = piece.sources.iter().filter_map(|&s| kinds.get(s).copied()).max();
            match insert_piece(&mut out.cdt, &handles, key) {
                Some(edges) => {
                    out.pieces_inserted += 1;
                    for e in edges {
                        let tag = tags.entry(e).or_default();
                        tag.border |= piece.is_border();
                        tag.kind = tag.kind.max(kind);
                    }
                }
                None => {
                    out.refused_pieces.push(key);
                    out.border_pieces_refused += usize::from(piece.is_border());
                }
            }
        }
    }
    out.refused_pieces.sort_unstable();
    collect_edges(&mut out, &tags);
    Some(out)
}

/// Inserts every arrangement vertex: per arrangement vertex its handle (`None` if spade
/// refused it), per handle the first arrangement vertex, and the number refused.
fn insert_vertices(cdt: &mut Cdt, arr: &Arrangement) -> (Vec<Option<FixedVertexHandle>>, Vec<u32>, usize) {
    let mut handles = Vec::with_capacity(arr.points.len());
    let mut vertex_of_handle = Vec::with_capacity(arr.points.len());
    let mut refused = 0;
    for (id, p) in arr.points.iter().enumerate() {
        match cdt.insert(Point2::new(p.x, p.y)) {
            Ok(h) => {
                if h.index() == vertex_of_handle.len() {
                    vertex_of_handle.push(id as u32);
                }
                handles.push(Some(h));
            }
            Err(_) => {
                refused += 1;
                handles.push(None);
            }
        }
    }
    (handles, vertex_of_handle, refused)
}

/// Inserts one piece with `try_add_constraint`: the undirected indices of the spade
/// edges that now carry it, or `None` if it was refused (an endpoint missing, or a
/// crossing with an existing constraint). A piece whose endpoints are one spade vertex
/// carries no edge.
fn insert_piece(cdt: &mut Cdt, handles: &[Option<FixedVertexHandle>], (a, b): (u32, u32)) -> Option<Vec<usize>> {
    let ha = handles.get(a as usize).copied().flatten()?;
    let hb = handles.get(b as usize).copied().flatten()?;
    if ha == hb {
        return Some(Vec::new());
    }
    let edges = cdt.try_add_constraint(ha, hb);
    if edges.is_empty() {
        return None;
    }
    Some(edges.iter().map(|e| e.as_undirected().index()).collect())
}

/// Lists the constraint edges of the triangulation, border and inner, with their kinds.
fn collect_edges(out: &mut Triangulated, tags: &BTreeMap<usize, EdgeTag>) {
    let mut inner: Vec<([u32; 2], ConstraintKind)> = Vec::new();
    for edge in out.cdt.undirected_edges() {
        if !edge.is_constraint_edge() {
            continue;
        }
        let [v0, v1] = edge.vertices().map(|v| v.fix().index() as u32);
        let pair = [v0.min(v1), v0.max(v1)];
        let tag = tags.get(&edge.fix().index()).copied().unwrap_or_default();
        if tag.border {
            out.border_edges.push(pair);
        } else {
            inner.push((pair, tag.kind.unwrap_or(ConstraintKind::Shadow)));
        }
    }
    out.border_edges.sort_unstable();
    inner.sort_unstable();
    out.constraint_edges = inner.iter().map(|e| e.0).collect();
    out.constraint_edge_kinds = inner.iter().map(|e| e.1).collect();
}
