//! Layers 2 and 3 of the multi-layer structure (report §7, "Our Structure: Multi layer
//! connectivity information"), built lazily on first use.
//!
//! Layer 2 is a double-entry (CSR) vertex adjacency table: the sub-array of a vertex
//! lists its neighbours in increasing order, and every entry is a half-edge (its
//! index in the big table is a unique half-edge id). Undirected edges get dense ids
//! ordered by (smaller endpoint, larger endpoint), so the edge of a half-edge
//! `lo → hi` is found from its rank among the upper neighbours of `lo`, without a
//! per-half-edge table. Layer 3 stores, in the same CSR form, the faces around each
//! vertex and the faces on each edge.

use super::disjoint_sets::DisjointSets;
use super::ids::{EdgeId, FaceId, VertexId};
use super::scene_core::Scene;
use glam::DVec3;
use serde::Serialize;

/// Layer 2: vertex adjacency (half-edges) and the edge table.
#[derive(Clone, Debug)]
pub(crate) struct EdgeLayer {
    /// `neighbor_starts[v] .. neighbor_starts[v + 1]` index the neighbours of `v`.
    pub(super) neighbor_starts: Vec<u32>,
    /// The half-edges: the neighbours of each vertex, increasing.
    pub(super) neighbors: Vec<VertexId>,
    /// `edge_starts[v] .. edge_starts[v + 1]` are the edges whose smaller endpoint is `v`.
    pub(super) edge_starts: Vec<u32>,
    /// The endpoints of each edge, smaller id first.
    pub(super) edges: Vec<[VertexId; 2]>,
}

/// Layer 3, vertex half: the faces around each vertex (CSR, faces increasing).
#[derive(Clone, Debug)]
pub(crate) struct VertexFaces {
    pub(super) starts: Vec<u32>,
    pub(super) faces: Vec<FaceId>,
}

/// Layer 3, edge half: the faces on each edge (CSR, faces increasing).
#[derive(Clone, Debug)]
pub(crate) struct EdgeFaces {
    pub(super) starts: Vec<u32>,
    pub(super) faces: Vec<FaceId>,
}

/// The memory held by each layer, in bytes (compare report §7's bunny figures).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct LayerMemory {
    /// Layer 1: coordinates, face table and its offsets.
    pub layer1: usize,
    /// Layer 2, if built: adjacency offsets and half-edges, edge offsets and endpoints.
    pub layer2: usize,
    /// Layer 3, if built: vertex → faces and edge → faces tables.
    pub layer3: usize,
}

/// The connected components of a scene: faces sharing a vertex are connected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Components {
    /// The number of components.
    pub count: usize,
    /// The component of each face, `0..count`, numbered in order of first face.
    pub face_component: Vec<u32>,
}

/// Offsets of a CSR table from per-row counts (`counts.len()` = rows + 1, last unused).
fn prefix_sums(counts: &mut [u32]) {
    let mut total = 0u32;
    for c in counts.iter_mut() {
        let here = *c;
        *c = total;
        total += here;
    }
}

/// A CSR table of `rows` rows from `(row, value)` pairs produced twice by `pairs`.
fn csr<T: Copy + Default>(rows: usize, pairs: impl Fn(&mut dyn FnMut(usize, T))) -> (Vec<u32>, Vec<T>) {
    let mut starts = vec![0u32; rows + 1];
    pairs(&mut |r, _| starts[r] += 1);
    prefix_sums(&mut starts);
    let mut data = vec![T::default(); starts[rows] as usize];
    let mut next = starts.clone();
    pairs(&mut |r, x| {
        data[next[r] as usize] = x;
        next[r] += 1;
    });
    (starts, data)
}

impl EdgeLayer {
    fn build(scene: &Scene) -> EdgeLayer {
        let n = scene.vertex_count();
        let (starts, mut raw) = csr(n, |push: &mut dyn FnMut(usize, VertexId)| {
            for f in scene.face_ids() {
                let face = scene.face(f);
                for (i, &a) in face.iter().enumerate() {
                    let b = face[(i + 1) % face.len()];
                    push(a.index(), b);
                    push(b.index(), a);
                }
            }
        });
        let neighbor_starts = sort_dedup_rows(&starts, &mut raw);
        let neighbors = raw;
        let mut edge_starts = Vec::with_capacity(n + 1);
        let mut edges = Vec::with_capacity(neighbors.len() / 2);
        for v in 0..n {
            edge_starts.push(edges.len() as u32);
            let row = &neighbors[neighbor_starts[v] as usize..neighbor_starts[v + 1] as usize];
            let lo = VertexId(v as u32);
            edges.extend(row.iter().filter(|&&w| w > lo).map(|&w| [lo, w]));
        }
        edge_starts.push(edges.len() as u32);
        EdgeLayer {
            neighbor_starts,
            neighbors,
            edge_starts,
            edges,
        }
    }

    pub(super) fn neighbors(&self, v: VertexId) -> &[VertexId] {
        let i = v.index();
        &self.neighbors[self.neighbor_starts[i] as usize..self.neighbor_starts[i + 1] as usize]
    }

    pub(super) fn edge_between(&self, a: VertexId, b: VertexId) -> Option<EdgeId> {
        let (lo, hi) = match a.cmp(&b) {
            std::cmp::Ordering::Less => (a, b),
            std::cmp::Ordering::Greater => (b, a),
            std::cmp::Ordering::Equal => return None,
        };
        let row = self.neighbors(lo);
        let k = row.binary_search(&hi).ok()?;
        let first = self.edge_starts[lo.index()];
        let upper = (self.edge_starts[lo.index() + 1] - first) as usize;
        Some(EdgeId(first + (k - (row.len() - upper)) as u32))
    }
}

/// Sorts and deduplicates every row of a CSR table in place; returns the new offsets.
fn sort_dedup_rows<T: Ord + Copy>(starts: &[u32], data: &mut Vec<T>) -> Vec<u32> {
    let rows = starts.len() - 1;
    let mut new_starts = Vec::with_capacity(starts.len());
    let mut write = 0usize;
    for r in 0..rows {
        let (s, e) = (starts[r] as usize, starts[r + 1] as usize);
        data[s..e].sort_unstable();
        new_starts.push(write as u32);
        for k in s..e {
            if k == s || data[k] != data[k - 1] {
                data[write] = data[k];
                write += 1;
            }
        }
    }
    new_starts.push(write as u32);
    data.truncate(write);
    data.shrink_to_fit();
    new_starts
}

impl Scene {
    pub(super) fn edge_layer(&self) -> &EdgeLayer {
        self.edge_layer.get_or_init(|| EdgeLayer::build(self))
    }

    fn vertex_face_layer(&self) -> &VertexFaces {
        self.vertex_face_layer.get_or_init(|| {
            let (starts, faces) = csr(self.vertex_count(), |push: &mut dyn FnMut(usize, FaceId)| {
                for f in self.face_ids() {
                    self.face(f).iter().for_each(|v| push(v.index(), f));
                }
            });
            VertexFaces { starts, faces }
        })
    }

    fn edge_face_layer(&self) -> &EdgeFaces {
        self.edge_face_layer.get_or_init(|| {
            let corner_edges: Vec<EdgeId> = self.face_ids().flat_map(|f| self.face_edges(f)).collect();
            let (starts, faces) = csr(self.edge_count(), |push: &mut dyn FnMut(usize, FaceId)| {
                let mut k = 0;
                for f in self.face_ids() {
                    for _ in 0..self.face(f).len() {
                        push(corner_edges[k].index(), f);
                        k += 1;
                    }
                }
            });
            EdgeFaces { starts, faces }
        })
    }

    /// Builds every lazy layer now (layers 2 and 3).
    pub fn build_layers(&self) {
        self.vertex_face_layer();
        self.edge_face_layer();
    }

    /// The number of undirected edges (builds layer 2).
    #[must_use]
    pub fn edge_count(&self) -> usize {
        self.edge_layer().edges.len()
    }

    /// All edge ids, in order (builds layer 2).
    pub fn edge_ids(&self) -> impl Iterator<Item = EdgeId> + use<> {
        (0..self.edge_count() as u32).map(EdgeId)
    }

    /// The endpoints of an edge, smaller id first (builds layer 2).
    #[must_use]
    pub fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        self.edge_layer().edges[e.index()]
    }

    /// The endpoints' coordinates of an edge, in the order of [`Scene::edge_vertices`].
    #[must_use]
    pub fn edge_points(&self, e: EdgeId) -> [DVec3; 2] {
        self.edge_vertices(e).map(|v| self.vertex(v))
    }

    /// The edge joining two vertices, if some face has them consecutive (builds layer 2).
    #[must_use]
    pub fn edge_between(&self, a: VertexId, b: VertexId) -> Option<EdgeId> {
        self.edge_layer().edge_between(a, b)
    }

    /// The neighbours of a vertex, increasing; each one is a half-edge of layer 2.
    #[must_use]
    pub fn vertex_neighbors(&self, v: VertexId) -> &[VertexId] {
        self.edge_layer().neighbors(v)
    }

    /// The edges at a vertex, in the order of [`Scene::vertex_neighbors`].
    pub fn vertex_edges(&self, v: VertexId) -> impl Iterator<Item = EdgeId> + '_ {
        let layer = self.edge_layer();
        layer
            .neighbors(v)
            .iter()
            .map(move |&w| layer.edge_between(v, w).expect("adjacency is symmetric"))
    }

    /// The edges of a face: edge `i` joins face vertex `i` and `i + 1` (cyclically).
    pub fn face_edges(&self, f: FaceId) -> impl Iterator<Item = EdgeId> + '_ {
        let layer = self.edge_layer();
        let face = self.face(f);
        (0..face.len()).map(move |i| {
            layer
                .edge_between(face[i], face[(i + 1) % face.len()])
                .expect("every face side is an edge")
        })
    }

    /// The faces around a vertex, increasing (builds the vertex half of layer 3 only).
    #[must_use]
    pub fn vertex_faces(&self, v: VertexId) -> &[FaceId] {
        let l = self.vertex_face_layer();
        &l.faces[l.starts[v.index()] as usize..l.starts[v.index() + 1] as usize]
    }

    /// The faces on an edge, increasing (builds layer 2 and the edge half of layer 3).
    #[must_use]
    pub fn edge_faces(&self, e: EdgeId) -> &[FaceId] {
        let l = self.edge_face_layer();
        &l.faces[l.starts[e.index()] as usize..l.starts[e.index() + 1] as usize]
    }

    /// The boundary edges: edges on exactly one face.
    pub fn boundary_edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        self.edge_ids().filter(|&e| self.edge_faces(e).len() == 1)
    }

    /// The non-manifold edges: edges on three faces or more.
    pub fn non_manifold_edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        self.edge_ids().filter(|&e| self.edge_faces(e).len() >= 3)
    }

    /// The manifold edges whose two faces run along them in the same direction, i.e.
    /// whose faces are oriented inconsistently.
    pub fn inconsistently_oriented_edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        self.edge_ids().filter(|&e| match self.edge_faces(e) {
            &[f, g] => {
                let [a, b] = self.edge_vertices(e);
                self.face_runs_forward(f, a, b) == self.face_runs_forward(g, a, b)
            }
            _ => false,
        })
    }

    /// Whether face `f` has `b` right after `a` (cyclically).
    fn face_runs_forward(&self, f: FaceId, a: VertexId, b: VertexId) -> bool {
        let face = self.face(f);
        let i = face.iter().position(|&v| v == a).expect("the edge is on the face");
        face[(i + 1) % face.len()] == b
    }

    /// The connected components (faces sharing a vertex are connected); needs no layer.
    #[must_use]
    pub fn components(&self) -> Components {
        let mut sets = DisjointSets::new(self.vertex_count());
        for f in self.face_ids() {
            let face = self.face(f);
            for w in face.windows(2) {
                sets.union(w[0].0 as usize, w[1].0 as usize);
            }
        }
        let mut label = vec![u32::MAX; self.vertex_count()];
        let mut count = 0u32;
        let face_component = self
            .face_ids()
            .map(|f| {
                let root = sets.find(self.face(f)[0].0 as usize);
                if label[root] == u32::MAX {
                    label[root] = count;
                    count += 1;
                }
                label[root]
            })
            .collect();
        Components {
            count: count as usize,
            face_component,
        }
    }

    /// The memory held by each layer now, in bytes.
    #[must_use]
    pub fn layer_memory(&self) -> LayerMemory {
        use std::mem::size_of;
        let layer1 = self.vertices.len() * size_of::<DVec3>() + (self.face_starts.len() + self.corners.len()) * 4;
        let layer2 = self.edge_layer.get().map_or(0, |l| {
            (l.neighbor_starts.len() + l.neighbors.len() + l.edge_starts.len() + 2 * l.edges.len()) * 4
        });
        let vf = self
            .vertex_face_layer
            .get()
            .map_or(0, |l| (l.starts.len() + l.faces.len()) * 4);
        let ef = self
            .edge_face_layer
            .get()
            .map_or(0, |l| (l.starts.len() + l.faces.len()) * 4);
        LayerMemory {
            layer1,
            layer2,
            layer3: vf + ef,
        }
    }
}
