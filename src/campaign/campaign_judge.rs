//! The judgements the differential checks share, engine against oracle: the composite
//! ε-predicates on a line (definitions 9, 12, 13, with the η contract of definitions
//! 7–8), the certificate of an ESL's generators (§3.2), the ground truth's exclusion
//! rule (design.md "Ground truth"), and the generator-id form of a graph compared
//! under exact symmetries (design.md "Metamorphic").

use std::collections::BTreeSet;

use epsvis_generators::{SceneDesc, Symmetry};
use epsvis_oracle as oracle;
use glam::DVec3;

use crate::kernel::{EPS_TEST_ETA, FilteredKernel};
use crate::lines::Line;
use crate::predicates::{FaceHit, face_hit, multiface_block, vertex_block};
use crate::scene::{Element, FaceId, Scene, VertexId};
use crate::shadows::Graph;
use crate::stabbing::{EslKind, Generator, Light};

/// The outcome of comparing the composite ε-predicates of one scene and line.
#[derive(Clone, Debug, Default)]
pub struct Agreement {
    /// Predicate answers compared and judged.
    pub judged: usize,
    /// Disagreements where a distance lies within η·ε of ε (both answers admissible).
    pub admissible: usize,
    /// Judged disagreements: (what, engine, oracle).
    pub failures: Vec<(String, String, String)>,
}

/// The oracle's form of a line.
#[must_use]
pub fn oracle_line(line: Line) -> oracle::Line {
    oracle::Line::new(line.origin.to_array(), line.through.to_array())
}

/// The oracle's mesh of a scene (same vertex indices, same face cycles).
#[must_use]
pub fn oracle_mesh(scene: &Scene) -> oracle::Mesh {
    oracle::Mesh {
        vertices: scene.vertices().iter().map(|p| p.to_array()).collect(),
        faces: scene
            .face_ids()
            .map(|f| scene.face(f).iter().map(|v| v.0).collect())
            .collect(),
    }
}

/// Whether any vertex or edge of the polygons lies within η·ε of ε from the line
/// (exactly, by the oracle): there both answers of an ε-test are admissible.
#[must_use]
pub fn ambiguous(polys: &[Vec<[f64; 3]>], line: oracle::Line, eps: f64) -> bool {
    let near = |d: oracle::Rational| oracle::within_band(&d, eps, EPS_TEST_ETA);
    polys.iter().any(|p| {
        (0..p.len()).any(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            oracle::point_line_dist2(a, line).is_ok_and(near) || oracle::segment_line_dist2(a, b, line).is_ok_and(near)
        })
    })
}

/// Every face hit (definition 9), the multiface block/generate of every special-hit
/// face (13) and the vertex block/generate of every ε-hit vertex (12), by the
/// production kernel and by the oracle. `faces` limits the faces looked at (all when
/// `None`); vertices are those of the faces looked at.
#[must_use]
pub fn scene_line_agreement(
    k: &FilteredKernel,
    scene: &Scene,
    mesh: &oracle::Mesh,
    line: Line,
    eps: f64,
    faces: Option<&[u32]>,
) -> Agreement {
    let ol = oracle_line(line);
    let all: Vec<u32> = (0..scene.face_count() as u32).collect();
    let faces = faces.unwrap_or(&all);
    let poly = |f: u32| -> Vec<[f64; 3]> {
        mesh.faces[f as usize]
            .iter()
            .map(|&i| mesh.vertices[i as usize])
            .collect()
    };
    let polys: Vec<Vec<[f64; 3]>> = faces.iter().map(|&f| poly(f)).collect();
    let amb = ambiguous(&polys, ol, eps);
    let mut out = Agreement::default();
    let mut judge = |what: String, got: String, want: String| {
        if got == want {
            out.judged += 1;
        } else if amb {
            out.admissible += 1;
        } else {
            out.judged += 1;
            out.failures.push((what, got, want));
        }
    };
    let mut vertices = BTreeSet::new();
    for &f in faces {
        vertices.extend(mesh.faces[f as usize].iter().copied());
        let got = face_hit(k, scene, FaceId(f), line, eps);
        let Ok(want) = oracle::face_hit(&poly(f), ol, eps) else {
            continue;
        };
        judge(format!("face_hit {f}"), format!("{got:?}"), format!("{want:?}"));
        if got == FaceHit::Special {
            let got = multiface_block(k, scene, FaceId(f), line, eps);
            if let Ok(want) = oracle::multiface_block(mesh, f, ol, eps) {
                judge(format!("multiface {f}"), format!("{got:?}"), format!("{want:?}"));
            }
        }
    }
    for i in vertices {
        if !oracle::vertex_hit(mesh.vertices[i as usize], ol, eps).unwrap_or(false) {
            continue;
        }
        let got = vertex_block(k, scene, VertexId(i), line, eps);
        if let Ok(want) = oracle::vertex_block(mesh, i, ol, eps) {
            judge(format!("vertex_block {i}"), format!("{got:?}"), format!("{want:?}"));
        }
    }
    out
}

/// Whether the f64 line passes exactly within ε(1 + η) of the generator (the
/// certificate of an ESL, §3.2; the light itself is always met, and so are an area
/// light's vertices and edges, which are not scene elements: the line starts on them).
#[must_use]
pub fn esl_certified(scene: &Scene, line: Line, g: Generator, eps: f64) -> bool {
    let ol = oracle_line(line);
    let d2 = match g {
        Generator::Light | Generator::LightVertex(_) | Generator::LightEdge(_) => return true,
        Generator::Vertex(v) => oracle::point_line_dist2(scene.vertex(v).to_array(), ol),
        Generator::Edge(e) => {
            let [a, b] = scene.edge_points(e);
            oracle::segment_line_dist2(a.to_array(), b.to_array(), ol)
        }
    };
    let (Some(e), Some(s)) = (
        oracle::Rational::from_f64(eps),
        oracle::Rational::from_f64(1.0 + EPS_TEST_ETA),
    ) else {
        return false;
    };
    let bound = e * s;
    d2.is_ok_and(|d2| d2 <= bound.square())
}

/// Whether the segment `[o, p]` passes within ε(1+η) of a vertex or an edge of the
/// scene, exactly (the oracle decides; the parameter range along the segment is taken
/// with a margin): the ground truth's exclusion rule.
#[must_use]
pub fn near_feature(scene: &Scene, o: DVec3, p: DVec3, eps: f64) -> bool {
    let line = oracle::Line {
        origin: o.to_array(),
        through: p.to_array(),
    };
    let wide = eps * (1.0 + EPS_TEST_ETA);
    let r = p - o;
    let margin = 2.0 * wide / r.length();
    let in_range = |t: f64| (-margin..=1.0 + margin).contains(&t);
    let param = |q: DVec3| (q - o).dot(r) / r.length_squared();
    let vertex = scene
        .vertices()
        .iter()
        .any(|&q| in_range(param(q)) && oracle::vertex_hit(q.to_array(), line, wide).unwrap_or(true));
    vertex
        || scene.edge_ids().any(|e| {
            let [a, b] = scene.edge_points(e);
            let (ta, tb) = (param(a), param(b));
            ta.min(tb) <= 1.0 + margin
                && ta.max(tb) >= -margin
                && oracle::edge_hit(a.to_array(), b.to_array(), line, wide).unwrap_or(true)
        })
}

/// A node by generator ids: kind, generators, crossing, blocker (the root index of a
/// two-line generator set is left out: a symmetry may swap the two lines).
pub type NodeIds = (EslKind, Vec<Generator>, bool, Option<Element>);

/// An arc by generator ids: its generators, its two end nodes (sorted), its receiver.
pub type ArcIds = (Vec<Generator>, Vec<NodeIds>, Element);

/// The nodes of a graph by generator ids, sorted.
#[must_use]
pub fn node_ids(g: &Graph) -> Vec<NodeIds> {
    let mut v: Vec<NodeIds> = (0..g.nodes.len()).map(|i| node_id(g, i)).collect();
    v.sort();
    v
}

/// Node `i` of a graph by generator ids.
#[must_use]
pub fn node_id(g: &Graph, i: usize) -> NodeIds {
    let n = &g.nodes[i];
    (n.kind, n.generators.clone(), n.crossing, n.blocker)
}

/// Arc `i` of a graph by generator ids.
#[must_use]
pub fn arc_id(g: &Graph, i: usize) -> ArcIds {
    let a = &g.arcs[i];
    let mut ends = vec![node_id(g, a.ends[0]), node_id(g, a.ends[1])];
    ends.sort();
    (a.generators.clone(), ends, a.receiver)
}

/// The arcs of a graph by generator ids.
#[must_use]
pub fn arc_ids(g: &Graph) -> BTreeSet<ArcIds> {
    (0..g.arcs.len()).map(|i| arc_id(g, i)).collect()
}

/// Whether two graphs are isomorphic by generator ids (same nodes, same arcs).
#[must_use]
pub fn same_graph_ids(a: &Graph, b: &Graph) -> bool {
    node_ids(a) == node_ids(b) && arc_ids(a) == arc_ids(b)
}

/// The exact symmetries of the metamorphic checks: a cyclic axis permutation, a
/// mirror, a permutation with a flip and a scaling by 8, all flips with a scaling by
/// 1/4 (no translation, so that directional lights map too).
#[must_use]
pub fn metamorphic_symmetries() -> Vec<Symmetry> {
    let s = |perm, flips, scale_exp| Symmetry {
        perm,
        flips,
        scale_exp,
        translate: [0.0; 3],
    };
    vec![
        s([2, 0, 1], [false; 3], 0),
        s([0, 1, 2], [true, false, false], 0),
        s([1, 0, 2], [false, false, true], 3),
        s([0, 2, 1], [true, true, true], -2),
    ]
}

/// The plain description of a scene.
#[must_use]
pub fn scene_desc(scene: &Scene) -> SceneDesc {
    let mesh = oracle_mesh(scene);
    SceneDesc {
        vertices: mesh.vertices,
        faces: mesh.faces,
    }
}

/// A scene under an exact symmetry (a reflection reverses the faces' winding), or
/// `None` when the map is not exact in f64 or the result is not a valid scene.
#[must_use]
pub fn map_scene_exact(sym: &Symmetry, scene: &Scene) -> Option<Scene> {
    let out = sym.apply_scene_exact(&scene_desc(scene))?;
    Scene::from_faces(out.vertices.iter().map(|p| DVec3::from_array(*p)).collect(), out.faces).ok()
}

/// A light under an exact symmetry, or `None` when the map is not exact in f64.
#[must_use]
pub fn map_light_exact(sym: &Symmetry, light: Light) -> Option<Light> {
    let map = |p: DVec3| sym.apply_exact(p.to_array()).map(DVec3::from_array);
    Some(match light {
        Light::Point(p) => Light::Point(map(p)?),
        Light::Directional(d) => Light::Directional(map(d)?),
    })
}
