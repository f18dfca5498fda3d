//! Sharp shadows end to end (§6.3, §6.5): the graph, each arc's segment on its
//! receiver, the contacts' i-edges, every face meshed along them, and each region
//! shaded (a leaking region per part, [`split_leaking`]).

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use glam::DVec3;
use rayon::prelude::*;

use super::shadow_build::{Progress, SkeletonStats, skeleton};
use super::shadow_graph::Graph;
use super::shadow_receiver::arc_pieces;
use super::shadow_regions::shade_regions_judged;
use super::shadow_shade::judged_shade;
use super::shadow_split::split_leaking;
use crate::casting::{GridHits, LightHits};
use crate::kernel::Kernel;
use crate::meshing::{Constraint, ConstraintKind, FaceMesh, Shade, mesh_face};
use crate::scene::FaceId;
use crate::stabbing::Light;

/// The result of one sharp-shadow run.
#[derive(Clone, Debug)]
pub struct ShadowRun {
    /// The graph.
    pub graph: Graph,
    /// Its construction counts and times.
    pub stats: SkeletonStats,
    /// Every face of the scene, meshed (in face order).
    pub meshes: Vec<FaceMesh>,
    /// The shade of each region of each mesh.
    pub shades: Vec<Vec<Shade>>,
    /// Time spent meshing and shading.
    pub meshing: Duration,
    /// Regions whose probes disagreed, counted before they are split: a boundary
    /// around them has a gap ([`shade_regions`](super::shade_regions)).
    pub leaking_regions: usize,
    /// The regions of each face (in face order, indices increasing) that are leaking
    /// regions or parts of one: a leaking region is shaded per part, split where the
    /// shades at its triangles' incenters differ (the gap stays; `leaking_regions`
    /// counts the regions before the split).
    pub leaking: Vec<Vec<u32>>,
}

impl ShadowRun {
    /// Constraints refused by the triangulation, over all faces.
    #[must_use]
    pub fn constraints_refused(&self) -> usize {
        self.meshes.iter().map(|m| m.report.constraints_refused).sum()
    }

    /// The shade of the point `p` of face `f`: the shade of the region of the mesh
    /// triangle that holds it (the nearest triangle when rounding puts it outside all).
    #[must_use]
    pub fn shade_at(&self, f: FaceId, p: DVec3) -> Option<Shade> {
        let r = self.region_at(f, p)?;
        self.shades.get(f.index())?.get(r).copied()
    }

    /// The region of face `f`'s mesh that holds the point `p`: that of the mesh triangle
    /// holding it (the nearest triangle when rounding puts it outside all).
    #[must_use]
    pub fn region_at(&self, f: FaceId, p: DVec3) -> Option<usize> {
        let m = self.meshes.get(f.index())?;
        let t = nearest_triangle(m, p)?;
        m.triangle_region.get(t).map(|&r| r as usize)
    }
}

/// The index of the triangle of `m` nearest `p` (0 distance inside).
pub(crate) fn nearest_triangle(m: &FaceMesh, p: DVec3) -> Option<usize> {
    let dist = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| m.vertices[i as usize]);
        triangle_distance(p, a, b, c)
    };
    (0..m.triangles.len()).min_by(|&i, &j| dist(&m.triangles[i]).total_cmp(&dist(&m.triangles[j])))
}

/// Distance from `p` to the triangle's plane region (by barycentric clamping to edges).
fn triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let n = (b - a).cross(c - a);
    let inside = [(a, b), (b, c), (c, a)]
        .iter()
        .all(|&(u, v)| (v - u).cross(p - u).dot(n) >= 0.0);
    if inside {
        return (p - a).dot(n).abs() / n.length().max(f64::MIN_POSITIVE);
    }
    [(a, b), (b, c), (c, a)]
        .iter()
        .map(|&(u, v)| {
            let w = v - u;
            let s = ((p - u).dot(w) / w.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            (u + w * s).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The constraints of each face: the arcs' pieces on the receiver surface (shadow
/// boundaries, [`arc_pieces`]) and the given contact segments (§6.2 i-edges).
#[must_use]
pub fn face_constraints(
    graph: &Graph,
    scene: &crate::scene::Scene,
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
) -> BTreeMap<FaceId, Vec<Constraint>> {
    let mut out: BTreeMap<FaceId, Vec<Constraint>> = BTreeMap::new();
    for arc in &graph.arcs {
        for p in arc_pieces(scene, graph, arc) {
            out.entry(p.face).or_default().push(Constraint {
                a: p.points[0],
                b: p.points[1],
                kind: ConstraintKind::Shadow,
            });
        }
    }
    for (f, segs) in contacts {
        let list = out.entry(*f).or_default();
        list.extend(segs.iter().map(|&[a, b]| Constraint {
            a,
            b,
            kind: ConstraintKind::Contact,
        }));
    }
    out
}

/// Runs the sharp-shadow pipeline for `light` at `eps` over the scene of `hits`, with
/// the contact segments of each face (the i-mesh, §6.2). Each region is shaded from its
/// sample and probed for leaks ([`shade_regions`](super::shade_regions)); a leaking
/// region is split into the parts over which its triangles' shades agree.
pub fn sharp_shadows<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: Light,
    eps: f64,
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
    progress: &dyn Progress,
) -> ShadowRun {
    let scene = hits.scene();
    let (graph, stats) = skeleton(k, hits, light, eps, progress);
    let start = Instant::now();
    let constraints = face_constraints(&graph, scene, contacts);
    progress.phase("mesh", scene.face_count() as u64);
    let empty = Vec::new();
    let faces: Vec<FaceId> = scene.face_ids().collect();
    let casts = LightHits::new(hits, light.support_faces(scene, eps));
    let shaded: Vec<ShadedFace> = faces
        .par_iter()
        .map(|&f| {
            progress.tick(1);
            let m = mesh_face(scene, f, constraints.get(&f).unwrap_or(&empty), eps);
            shade_face(m, &|p| judged_shade(k, scene, &casts, light, (f, p), eps))
        })
        .collect();
    let leaking_regions = shaded.iter().map(|s| s.leaks).sum();
    let mut meshes = Vec::with_capacity(shaded.len());
    let (mut shades, mut leaking) = (Vec::with_capacity(shaded.len()), Vec::with_capacity(shaded.len()));
    for s in shaded {
        meshes.push(s.mesh);
        shades.push(s.shades);
        leaking.push(s.parts);
    }
    ShadowRun {
        graph,
        stats,
        meshes,
        shades,
        meshing: start.elapsed(),
        leaking_regions,
        leaking,
    }
}

/// A meshed face with its regions shaded.
pub(crate) struct ShadedFace {
    /// The mesh, its leaking regions split into parts.
    pub mesh: FaceMesh,
    /// The shade of each region.
    pub shades: Vec<Shade>,
    /// How many regions leaked before the split.
    pub leaks: usize,
    /// The regions that are leaking regions or parts of one.
    pub parts: Vec<u32>,
}

/// Shades the regions of `m` by `shade` and splits its leaking ones into parts.
pub(crate) fn shade_face(mut m: FaceMesh, shade: &dyn Fn(DVec3) -> (Shade, bool)) -> ShadedFace {
    let (mut shades, leaking) = shade_regions_judged(&m, shade);
    let parts = split_leaking(&mut m, &mut shades, &leaking, shade);
    ShadedFace {
        mesh: m,
        shades,
        leaks: leaking.len(),
        parts,
    }
}
