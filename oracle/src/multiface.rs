//! Definitions 12 and 13: vertex block/generate (fig. 4.7–4.8) and the
//! multiface construction and block/generate predicate (§4.3, fig. 4.11–4.14).

use std::collections::{BTreeMap, BTreeSet};

use rug::Rational;

use crate::coverage::covers_exact;
use crate::distance::segment_line_dist2_exact;
use crate::error::OracleError;
use crate::exact_number::{Sign, V3, eps_squared};
use crate::face_hit::{FaceHit, face_hit_exact};
use crate::line::{ExactLine, Line};
use crate::mesh::{ExactMesh, Mesh, cycle_edges, use_follower};
use crate::silhouette::{EdgeClass, ExactViewer, classify, face_side};

/// The answer of a block/generate predicate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockOrGenerate {
    /// The object ε-blocks the line: no free path around it in the ε-cylinder.
    Block,
    /// The line grazes the object: it is a generator (silhouette).
    Generate,
}

impl BlockOrGenerate {
    fn from_cover(covered: bool) -> Self {
        if covered { Self::Block } else { Self::Generate }
    }
}

/// Definition 12: vertex `v` (assumed ε-hit) is `Block` iff the wedges
/// `(prev, next)` of its incident faces whose face hit is exactly
/// `Vertex(v)` cover (definition 11) around `v` along the line direction.
///
/// Faces with any other hit are left out (fig. 4.8). If `v` is not ε-hit no
/// face is `Vertex(v)`, so the answer is `Generate`.
pub fn vertex_block(mesh: &Mesh, v: u32, l: Line, eps: f64) -> Result<BlockOrGenerate, OracleError> {
    let query = Query::new(mesh, l, eps)?;
    query.em.check_vertex(v)?;
    let em = &query.em;
    let mut wedges: Vec<(&V3, &V3)> = Vec::new();
    for (_, cycle) in em.faces().filter(|(_, c)| c.contains(&v)) {
        let pts = em.face_points(cycle);
        if let FaceHit::Vertex(i) = face_hit_exact(&pts, &query.line, &query.eps2) {
            let n = cycle.len();
            if cycle[i] == v {
                wedges.push((pts[(i + n - 1) % n], pts[(i + 1) % n]));
            }
        }
    }
    let covered = covers_exact(em.point(v), &wedges, &query.line.r);
    Ok(BlockOrGenerate::from_cover(covered))
}

/// Definition 13, construction (fig. 4.12): the multiface grown from face `f`
/// (normally a special-hit face), as sorted face ids.
///
/// Faces are connected through a shared edge (two consecutive vertices,
/// either order); `g*` is the set of faces connected to `g` through a
/// non-silhouette edge (definition 10 along the line direction). A face
/// enters when it is hit (face hit ≠ `No`).
pub fn multiface(mesh: &Mesh, f: u32, l: Line, eps: f64) -> Result<Vec<u32>, OracleError> {
    let mut query = Query::new(mesh, l, eps)?;
    query.em.face(f)?;
    Ok(query.multiface(f).into_iter().collect())
}

/// Definition 13, predicate (fig. 4.13–4.14): each boundary edge of the
/// multiface of `f` that is not ε-hit gives the virtual wedge `(a, b)`
/// around the line origin; `Block` iff these wedges cover (definition 11)
/// along the line direction.
///
/// The boundary is the set of edges of multiface faces that belong to
/// exactly one multiface face, or that are silhouette or silhouette-flat.
pub fn multiface_block(mesh: &Mesh, f: u32, l: Line, eps: f64) -> Result<BlockOrGenerate, OracleError> {
    let mut query = Query::new(mesh, l, eps)?;
    query.em.face(f)?;
    let mf = query.multiface(f);
    let boundary = query.boundary(&mf);
    let em = &query.em;
    let wedges: Vec<(&V3, &V3)> = boundary
        .iter()
        .map(|&(a, b)| (em.point(a), em.point(b)))
        .filter(|(pa, pb)| segment_line_dist2_exact(pa, pb, &query.line) > query.eps2)
        .collect();
    Ok(BlockOrGenerate::from_cover(covers_exact(
        &query.line.o,
        &wedges,
        &query.line.r,
    )))
}

/// One query line at one ε on one mesh, with memoised edge classes.
pub(crate) struct Query<'m> {
    pub(crate) em: ExactMesh<'m>,
    pub(crate) line: ExactLine,
    pub(crate) eps2: Rational,
    classes: BTreeMap<(u32, u32), EdgeClass>,
    /// The candidate's native edges (smaller id first) and their endpoints: a `Block`
    /// edge sharing an endpoint with a native edge does not block (definition 15).
    pub(crate) native_edges: Vec<(u32, u32)>,
    pub(crate) native_ends: Vec<u32>,
    /// The candidate's native vertices: a `Block` edge joined to a face of a native
    /// edge or vertex by a multiface does not block either (definition 15).
    pub(crate) native_vertices: Vec<u32>,
    /// Whether a silhouette edge joined to a native generator by a multiface is met
    /// without a slice (definition 15's joined-silhouette rule, [`cast_joined`](crate::cast_joined)).
    pub(crate) join_silhouettes: bool,
    /// Faces the walk skips: those supporting the light the line starts at
    /// ([`light_support_faces`](crate::light_support_faces)), increasing.
    pub(crate) skip_faces: Vec<u32>,
}

impl<'m> Query<'m> {
    pub(crate) fn new(mesh: &'m Mesh, l: Line, eps: f64) -> Result<Self, OracleError> {
        Ok(Self {
            em: ExactMesh::new(mesh)?,
            line: ExactLine::new(l)?,
            eps2: eps_squared(eps)?,
            classes: BTreeMap::new(),
            native_edges: Vec::new(),
            native_ends: Vec::new(),
            native_vertices: Vec::new(),
            join_silhouettes: false,
            skip_faces: Vec::new(),
        })
    }

    /// Definition 10 along the line direction for the mesh edge `(a, b)`,
    /// `a ≤ b`, with every face of the mesh that contains it.
    pub(crate) fn edge_class(&mut self, a: u32, b: u32) -> EdgeClass {
        if let Some(&c) = self.classes.get(&(a, b)) {
            return c;
        }
        let em = &self.em;
        let viewer = ExactViewer::Dir(self.line.r.clone());
        let sigmas: Vec<Sign> = em
            .edge_uses(a, b)
            .iter()
            .map(|u| {
                let cycle = &em.mesh.faces[u.face as usize];
                let pts = em.face_points(cycle);
                let start = use_follower(cycle.len(), u);
                face_side(em.point(a), em.point(b), &pts, start, &viewer)
            })
            .collect();
        let class = classify(&sigmas);
        self.classes.insert((a, b), class);
        class
    }

    /// Whether face `g` (valid id) is hit by the line at ε.
    fn is_hit(&self, g: u32) -> bool {
        let pts = self.em.face_points(&self.em.mesh.faces[g as usize]);
        face_hit_exact(&pts, &self.line, &self.eps2) != FaceHit::No
    }

    /// `g*`: the faces other than `g` sharing a non-silhouette edge with `g`.
    fn star(&mut self, g: u32) -> BTreeSet<u32> {
        let mesh = self.em.mesh;
        let mut out = BTreeSet::new();
        for (a, b) in cycle_edges(&mesh.faces[g as usize]) {
            if self.edge_class(a, b).is_silhouette() {
                continue;
            }
            out.extend(self.em.edge_uses(a, b).iter().map(|u| u.face).filter(|&h| h != g));
        }
        out
    }

    /// The construction of fig. 4.12, smallest candidate id first.
    pub(crate) fn multiface(&mut self, f: u32) -> BTreeSet<u32> {
        let mut mf = BTreeSet::from([f]);
        let mut done = BTreeSet::from([f]);
        let mut candidates = self.star(f);
        while let Some(g) = candidates.pop_first() {
            if !done.insert(g) || !self.is_hit(g) {
                continue;
            }
            mf.insert(g);
            let next = self.star(g);
            candidates.extend(next.difference(&done));
        }
        mf
    }

    /// The boundary edges `(a, b)`, `a ≤ b`, of a multiface.
    pub(crate) fn boundary(&mut self, mf: &BTreeSet<u32>) -> BTreeSet<(u32, u32)> {
        let mesh = self.em.mesh;
        let mut count: BTreeMap<(u32, u32), usize> = BTreeMap::new();
        for &g in mf {
            let edges: BTreeSet<(u32, u32)> = cycle_edges(&mesh.faces[g as usize]).collect();
            for e in edges {
                *count.entry(e).or_insert(0) += 1;
            }
        }
        count
            .into_iter()
            .filter(|&((a, b), k)| k == 1 || self.edge_class(a, b).is_silhouette())
            .map(|(e, _)| e)
            .collect()
    }
}
