//! Brute-force enumeration of the ESL candidates of a small mesh (§3.2),
//! without occlusion: every VV, VEE and E4 generator set, or with a light
//! every SV/SEE (point) or DV/DEE (directional) set.

use crate::e4::{E4Edge, e4_exact};
use crate::error::OracleError;
use crate::esl::{Degeneracy, Esl, EslCandidate, ExactSegment, dee_exact, dv_exact, vee_exact, vv_exact};
use crate::exact_number::{P3, V3, point};
use crate::line::{Dir, exact_dir};
use crate::mesh::{ExactMesh, Mesh, cycle_edges};

/// One generator of a candidate. The derived order (light first, then
/// vertices, then edges, each by id) is the order of a generator set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Generator {
    /// The light (a point or a direction).
    Light,
    /// A mesh vertex, by index in `Mesh::vertices`.
    Vertex(u32),
    /// A mesh edge, by index in [`mesh_edges`].
    Edge(u32),
}

/// The type of a candidate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum EslKind {
    /// Two vertices.
    VV,
    /// A vertex and two edges.
    VEE,
    /// Four edges.
    E4,
    /// A point light and a vertex.
    SV,
    /// A point light and two edges.
    SEE,
    /// A light direction and a vertex.
    DV,
    /// A light direction and two edges.
    DEE,
}

/// The light of [`enumerate_candidates`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// A point light.
    Point(P3),
    /// A directional light.
    Directional(Dir),
}

/// One candidate line with its sorted generator set.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// The candidate type.
    pub kind: EslKind,
    /// The generators, sorted.
    pub generators: Vec<Generator>,
    /// The line; `esl.meets` follows the edges of `generators` in order.
    pub esl: Esl,
}

/// A skipped degenerate generator set.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DegenerateSet {
    /// The candidate type.
    pub kind: EslKind,
    /// The generators, sorted.
    pub generators: Vec<Generator>,
    /// Why it was skipped.
    pub reason: Degeneracy,
}

/// The result of [`enumerate_candidates`], in a deterministic order.
#[derive(Clone, Debug, Default)]
pub struct Enumeration {
    /// Every candidate line, by kind, then generator set (lexicographic), then
    /// root order (E4: `+√Δ` before `−√Δ`, a finite root before ∞).
    pub candidates: Vec<Candidate>,
    /// Every degenerate generator set, in the same order.
    pub degenerate: Vec<DegenerateSet>,
}

impl Enumeration {
    /// The number of candidate lines of a kind.
    pub fn count(&self, kind: EslKind) -> usize {
        self.candidates.iter().filter(|c| c.kind == kind).count()
    }

    /// The number of degenerate sets of a kind.
    pub fn degenerate_count(&self, kind: EslKind) -> usize {
        self.degenerate.iter().filter(|d| d.kind == kind).count()
    }

    fn push(&mut self, kind: EslKind, generators: Vec<Generator>, c: EslCandidate) {
        match c {
            EslCandidate::Lines(lines) => self.candidates.extend(lines.into_iter().map(|esl| {
                let generators = generators.clone();
                Candidate { kind, generators, esl }
            })),
            EslCandidate::None => {}
            EslCandidate::Degenerate(reason) => self.degenerate.push(DegenerateSet {
                kind,
                generators,
                reason,
            }),
        }
    }
}

/// The mesh's unique undirected edges as `(min id, max id)`, sorted; an
/// edge id is an index into this list.
pub fn mesh_edges(mesh: &Mesh) -> Result<Vec<(u32, u32)>, OracleError> {
    ExactMesh::new(mesh)?;
    let mut edges: Vec<(u32, u32)> = mesh.faces.iter().flat_map(|c| cycle_edges(c)).collect();
    edges.sort_unstable();
    edges.dedup();
    Ok(edges)
}

/// Every ESL candidate of `mesh`, ignoring occlusion.
///
/// Without a light: VV over vertex pairs `i < j`, VEE over vertex × edge
/// pairs `e1 < e2`, E4 over 4-subsets of edges (ids of [`mesh_edges`]). With
/// a point light: SV over vertices and SEE over edge pairs; with a
/// directional light DV and DEE. Degenerate sets are skipped but listed.
/// Cost: `O(E⁴)` exact 4×6 eliminations (1–2 s in release for 30 edges).
pub fn enumerate_candidates(mesh: &Mesh, light: Option<LightKind>) -> Result<Enumeration, OracleError> {
    let em = ExactMesh::new(mesh)?;
    let ids = mesh_edges(mesh)?;
    let edges: Vec<ExactSegment> = ids
        .iter()
        .map(|&(a, b)| [em.point(a).clone(), em.point(b).clone()])
        .collect();
    let scene = Scene {
        points: &em.points,
        edges: &edges,
    };
    let mut out = Enumeration::default();
    match light {
        None => {
            scene.vv(&mut out);
            scene.vee(&mut out);
            scene.e4(&mut out);
        }
        Some(LightKind::Point(l)) => scene.point_light(&point(l)?, &mut out),
        Some(LightKind::Directional(d)) => scene.directional(&exact_dir(d)?, &mut out),
    }
    Ok(out)
}

/// The exact vertices and edges of a mesh.
struct Scene<'s> {
    points: &'s [V3],
    edges: &'s [ExactSegment],
}

impl Scene<'_> {
    /// Every pair of edge ids `e1 < e2`.
    fn edge_pairs(&self) -> impl Iterator<Item = (u32, u32)> + use<> {
        let n = self.edges.len() as u32;
        (0..n).flat_map(move |i| (i + 1..n).map(move |j| (i, j)))
    }

    fn vv(&self, out: &mut Enumeration) {
        let n = self.points.len() as u32;
        for i in 0..n {
            for j in i + 1..n {
                let c = vv_exact(&self.points[i as usize], &self.points[j as usize]);
                out.push(EslKind::VV, vec![Generator::Vertex(i), Generator::Vertex(j)], c);
            }
        }
    }

    fn vee(&self, out: &mut Enumeration) {
        for (v, p) in (0u32..).zip(self.points) {
            for (i, j) in self.edge_pairs() {
                let c = vee_exact(p, &self.edges[i as usize], &self.edges[j as usize]);
                let g = vec![Generator::Vertex(v), Generator::Edge(i), Generator::Edge(j)];
                out.push(EslKind::VEE, g, c);
            }
        }
    }

    fn e4(&self, out: &mut Enumeration) {
        let rows: Vec<E4Edge> = self.edges.iter().cloned().map(E4Edge::new).collect();
        let n = rows.len();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    for l in k + 1..n {
                        let set = [i, j, k, l].map(|e| &rows[e]);
                        let g = [i, j, k, l].map(|e| Generator::Edge(e as u32)).to_vec();
                        out.push(EslKind::E4, g, e4_exact(set));
                    }
                }
            }
        }
    }

    fn point_light(&self, l: &V3, out: &mut Enumeration) {
        for (v, p) in (0u32..).zip(self.points) {
            out.push(
                EslKind::SV,
                vec![Generator::Light, Generator::Vertex(v)],
                vv_exact(l, p),
            );
        }
        for (i, j) in self.edge_pairs() {
            let c = vee_exact(l, &self.edges[i as usize], &self.edges[j as usize]);
            let g = vec![Generator::Light, Generator::Edge(i), Generator::Edge(j)];
            out.push(EslKind::SEE, g, c);
        }
    }

    fn directional(&self, d: &V3, out: &mut Enumeration) {
        for (v, p) in (0u32..).zip(self.points) {
            out.push(
                EslKind::DV,
                vec![Generator::Light, Generator::Vertex(v)],
                dv_exact(d, p),
            );
        }
        for (i, j) in self.edge_pairs() {
            let c = dee_exact(d, &self.edges[i as usize], &self.edges[j as usize]);
            let g = vec![Generator::Light, Generator::Edge(i), Generator::Edge(j)];
            out.push(EslKind::DEE, g, c);
        }
    }
}
