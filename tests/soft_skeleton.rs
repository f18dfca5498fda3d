//! The soft-shadow skeleton of area lights (§6.4) on small scenes built here, whose
//! events can be derived by hand, and on the Cornell box with its own lamp.

mod common;

use common::soft_scenes::{
    Builder, crossing_bars, floor, print_kinds, skeleton, square_light, three_bars, turned_box, v,
};

use epsvis::{
    AreaLight, AreaLightError, Boundary, Discontinuity, EslKind, FaceId, FilteredKernel, Generator, GridHits,
    LoadOptions, Scene, SoftGraph, SwathKind, Violation, check_soft_graph, soft_constraints, soft_readable,
    soft_to_json, tag_boundaries,
};
use glam::DVec3;

/// A box turned by 0.3 rad floating over a floor, under a unit square light.
fn box_scene() -> (Scene, AreaLight) {
    let (bv, bf) = turned_box(v(0.1, 1.5, 0.05), v(0.5, 0.25, 0.4), 0.3);
    let (fv, ff) = floor(6.0);
    let scene = Builder::default()
        .object("box", &bv, &bf)
        .object("floor", &fv, &ff)
        .build();
    (scene, square_light(1.0, 3.0))
}

/// The fraction of the light seen from `x`, by `n × n` samples on the light (its border
/// included, so that a corner or a side peeking past an occluder is seen at once),
/// each tested against the convex `occluders` faces of the scene.
fn sampled_fraction(scene: &Scene, light: &AreaLight, occluders: &[FaceId], x: DVec3, n: usize) -> f64 {
    let [a, b, _, d] = [light.vertex(0), light.vertex(1), light.vertex(2), light.vertex(3)];
    let mut seen = 0;
    for i in 0..n {
        for j in 0..n {
            let (u, w) = (i as f64 / (n - 1) as f64, j as f64 / (n - 1) as f64);
            let s = a + (b - a) * u + (d - a) * w;
            if !occluders.iter().any(|&f| segment_crosses_face(scene, f, x, s)) {
                seen += 1;
            }
        }
    }
    seen as f64 / (n * n) as f64
}

/// Whether the open segment `(x, s)` crosses the convex face `f`.
fn segment_crosses_face(scene: &Scene, f: FaceId, x: DVec3, s: DVec3) -> bool {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let n = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
    let (dx, ds) = ((x - pts[0]).dot(n), (s - pts[0]).dot(n));
    if dx * ds >= 0.0 {
        return false;
    }
    let p = x + (s - x) * (dx / (dx - ds));
    (0..pts.len()).all(|i| (pts[(i + 1) % pts.len()] - pts[i]).cross(p - pts[i]).dot(n) >= 0.0)
}

/// The 2D convex hull (x, z) of points, counter-clockwise.
fn hull(mut p: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut h: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let pts: Vec<[f64; 2]> = if pass == 0 {
            p.clone()
        } else {
            p.iter().rev().copied().collect()
        };
        for q in pts {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// Signed distance of `p` to the convex polygon's border: negative inside.
fn signed_distance(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let mut inside = true;
    let mut best = f64::INFINITY;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (wx, wy) = (b[0] - a[0], b[1] - a[1]);
        let t = (((p[0] - a[0]) * wx + (p[1] - a[1]) * wy) / (wx * wx + wy * wy)).clamp(0.0, 1.0);
        let (cx, cy) = (a[0] + wx * t - p[0], a[1] + wy * t - p[1]);
        best = best.min((cx * cx + cy * cy).sqrt());
        if wx * (p[1] - a[1]) - wy * (p[0] - a[0]) < 0.0 {
            inside = false;
        }
    }
    if inside { -best } else { best }
}

/// The shadow on the floor (y = 0) of the occluder's vertices seen from `l`, as a 2D
/// convex polygon.
fn shadow_from(scene: &Scene, vertices: std::ops::Range<usize>, l: DVec3) -> Vec<[f64; 2]> {
    hull(
        vertices
            .map(|i| {
                let p = scene.vertices()[i];
                let q = l + (p - l) * (l.y / (l.y - p.y));
                [q.x, q.z]
            })
            .collect(),
    )
}

fn light_vertex_silhouette_vertices(scene: &Scene, light: &AreaLight, i: usize) -> Vec<epsvis::VertexId> {
    let k = FilteredKernel::new();
    let sil = epsvis::silhouette_edges(&k, scene, epsvis::Light::Point(light.vertex(i)));
    epsvis::silhouette_vertices(scene, &sil)
}

fn has_node(g: &SoftGraph, kind: EslKind, generators: &[Generator]) -> bool {
    g.nodes.iter().any(|n| n.kind == kind && n.generators == generators)
}

#[test]
fn a_box_under_a_square_light_has_its_events() {
    let (scene, light) = box_scene();
    let (g, stats) = skeleton(&scene, &light);
    let violations = check_soft_graph(&scene, &g);
    assert!(violations.is_empty(), "{violations:?}\n{}", soft_readable(&g));
    println!("{stats:?}");
    print_kinds(&g);
    for i in 0..4 {
        let box_vertices: Vec<_> = light_vertex_silhouette_vertices(&scene, &light, i)
            .into_iter()
            .filter(|v| v.0 < 8)
            .collect();
        // A box seen from a point above it: a hexagon of silhouette edges.
        assert_eq!(box_vertices.len(), 6, "light vertex {i}");
        for v in box_vertices {
            let gens = [Generator::LightVertex(i as u32), Generator::Vertex(v)];
            assert!(has_node(&g, EslKind::VsV, &gens), "no VsV {gens:?}");
        }
    }
    // Each of the six outline edges seen from each light vertex casts one whole VsE
    // sub-swath on the floor, between the VsV nodes of its endpoints.
    let k = FilteredKernel::new();
    for i in 0..4u32 {
        let sil = epsvis::silhouette_edges(&k, &scene, epsvis::Light::Point(light.vertex(i as usize)));
        for e in sil.into_iter().filter(|e| scene.edge_vertices(*e)[0].0 < 8) {
            let arcs: Vec<_> = g
                .arcs
                .iter()
                .filter(|a| a.kind == SwathKind::VsE && a.swath == [Generator::LightVertex(i), Generator::Edge(e)])
                .collect();
            assert_eq!(arcs.len(), 1, "lv{i} e{}", e.0);
            let ends = arcs[0].ends.map(|n| g.nodes[n].generators.clone());
            let want = scene
                .edge_vertices(e)
                .map(|v| vec![Generator::LightVertex(i), Generator::Vertex(v)]);
            assert_eq!(ends, want, "lv{i} e{}", e.0);
            assert_eq!(arcs[0].receiver, epsvis::Element::Face(FaceId(6)));
        }
    }
    // Every box vertex on the outline from some light point gives VsV nodes with a
    // light vertex and pseudo-ESLs with a light edge in the planes of its faces, and
    // EsV arcs through it. On a single convex box a valid EsVE line through a vertex
    // and an edge would lie in the plane of a face holding both: that event is the
    // face's pseudo-ESL, so there is no EsVE node.
    let kinds: Vec<EslKind> = g.nodes.iter().map(|n| n.kind).collect();
    for kind in [EslKind::VsV, EslKind::Pseudo] {
        assert!(kinds.contains(&kind), "no {kind:?}");
    }
    assert!(!kinds.contains(&EslKind::EsVE), "an EsVE on a single box");
    assert!(g.arcs.iter().any(|a| a.kind == SwathKind::EsV));
}

#[test]
fn the_penumbra_and_umbra_of_a_box_are_bounded_by_tagged_arcs() {
    let (scene, light) = box_scene();
    let (mut g, _) = skeleton(&scene, &light);
    let occluders: Vec<FaceId> = (0..6).map(FaceId).collect();
    let fraction = |f: FaceId, x: DVec3| {
        if f == FaceId(6) {
            sampled_fraction(&scene, &light, &occluders, x, 33)
        } else {
            1.0
        }
    };
    tag_boundaries(&scene, &mut g, &fraction);
    let shadows: Vec<Vec<[f64; 2]>> = (0..4).map(|i| shadow_from(&scene, 0..8, light.vertex(i))).collect();
    let outer = hull(shadows.iter().flatten().copied().collect());
    let tol = 1e-7;
    let (mut penumbra, mut umbra) = (0, 0);
    for a in &g.arcs {
        let p = [a.receiver_point.x, a.receiver_point.z];
        match a.boundary {
            Some(Boundary::Penumbra) => {
                penumbra += 1;
                assert!(
                    signed_distance(&outer, p).abs() <= tol,
                    "penumbra arc off the outer hull: {a:?}"
                );
            }
            Some(Boundary::Umbra) => {
                umbra += 1;
                let d: Vec<f64> = shadows.iter().map(|s| signed_distance(s, p)).collect();
                assert!(d.iter().all(|x| *x <= tol), "umbra arc outside a vertex shadow: {a:?}");
                assert!(d.iter().any(|x| x.abs() <= tol), "umbra arc inside the umbra: {a:?}");
            }
            Some(Boundary::Inner) if a.receiver == epsvis::Element::Face(FaceId(6)) => {
                assert!(signed_distance(&outer, p) < -tol, "inner arc on the outer hull: {a:?}");
            }
            _ => {}
        }
    }
    // The outer hull and the umbra of a turned box under a square light: at least a
    // triangle each.
    assert!(penumbra >= 3 && umbra >= 3, "penumbra {penumbra}, umbra {umbra}");
    // Every arc on the outer hull is a penumbra boundary.
    for a in &g.arcs {
        let p = [a.receiver_point.x, a.receiver_point.z];
        if a.receiver == epsvis::Element::Face(FaceId(6)) && signed_distance(&outer, p).abs() <= tol {
            assert_eq!(a.boundary, Some(Boundary::Penumbra), "{a:?}");
        }
    }
}

/// A triangle floating under the light, its first edge parallel to the light's first
/// (and third) edge: coplanar with them, a D1 configuration (§6.1).
fn triangle_scene() -> Scene {
    let tri = [v(-0.4, 1.5, -0.2), v(0.5, 1.5, -0.2), v(0.1, 1.6, 0.6)];
    let (fv, ff) = floor(6.0);
    Builder::default()
        .object("triangle", &tri, &[vec![0, 2, 1]])
        .object("floor", &fv, &ff)
        .build()
}

#[test]
fn an_edge_parallel_to_a_light_edge_gives_d1_arcs() {
    let scene = triangle_scene();
    let light = square_light(1.0, 3.0);
    let (g, _) = skeleton(&scene, &light);
    let violations = check_soft_graph(&scene, &g);
    assert!(violations.is_empty(), "{violations:?}\n{}", soft_readable(&g));
    let parallel = scene
        .edge_between(epsvis::VertexId(0), epsvis::VertexId(1))
        .expect("the edge");
    let mut d1 = 0;
    for a in g.arcs.iter().filter(|a| a.kind == SwathKind::VsE) {
        let Generator::Edge(e) = a.swath[1] else {
            panic!("{a:?}")
        };
        let want = if e == parallel {
            Discontinuity::D1
        } else {
            Discontinuity::D2
        };
        assert_eq!(a.discontinuity, want, "{a:?}");
        d1 += usize::from(e == parallel);
    }
    assert_eq!(d1, 4, "one VsE arc of the parallel edge from each light vertex");
    for a in g.arcs.iter().filter(|a| a.kind == SwathKind::EsV) {
        let (Generator::LightEdge(j), Generator::Vertex(v)) = (a.swath[0], a.swath[1]) else {
            panic!("{a:?}")
        };
        let on_parallel = v.0 < 2 && j % 2 == 0;
        let want = if on_parallel {
            Discontinuity::D1
        } else {
            Discontinuity::D2
        };
        assert_eq!(a.discontinuity, want, "{a:?}");
    }
}

/// The JSON of the soft graph computed on a pool of `threads` threads.
fn json_on(threads: usize, scene: &Scene, light: &AreaLight) -> String {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a pool");
    pool.install(|| soft_to_json(&skeleton(scene, light).0).to_string())
}

#[test]
fn the_output_is_the_same_for_one_and_two_threads() {
    let (scene, light) = box_scene();
    assert!(json_on(1, &scene, &light) == json_on(2, &scene, &light));
    let (scene, light) = cornell();
    assert!(json_on(1, &scene, &light) == json_on(2, &scene, &light));
    let light = square_light(1.0, 3.0);
    for scene in [three_bars(), crossing_bars()] {
        assert!(json_on(1, &scene, &light) == json_on(2, &scene, &light));
    }
}

fn cornell() -> (Scene, AreaLight) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/real/cornell-box.obj");
    let (scene, _) = Scene::load_obj(path, &LoadOptions::default()).expect("the Cornell box");
    let lo = AreaLight::from_object(&scene, "light").expect("its lamp");
    assert_eq!(lo.removed, vec![FaceId(0)]);
    assert_eq!(lo.scene.face_count(), scene.face_count() - 1);
    assert!(lo.scene.objects().iter().all(|o| o.name != "light"));
    assert_eq!(lo.light.normal(), v(0., -1., 0.));
    (lo.scene, lo.light)
}

#[test]
fn the_cornell_box_under_its_lamp_is_well_formed() {
    let (scene, light) = cornell();
    let eps = scene.default_eps();
    let support = epsvis::support_faces(&scene, &light, eps);
    let ceiling = scene.objects().iter().find(|o| o.name == "ceiling").expect("a ceiling");
    assert_eq!(support, (ceiling.faces.clone()).map(FaceId).collect::<Vec<_>>());
    let (g, stats) = skeleton(&scene, &light);
    println!("{stats:?}");
    print_kinds(&g);
    let violations = check_soft_graph(&scene, &g);
    assert!(violations.is_empty(), "{violations:?}\n{}", soft_readable(&g));
    let constraints = soft_constraints(&scene, &g);
    let on_faces = g
        .arcs
        .iter()
        .filter(|a| matches!(a.receiver, epsvis::Element::Face(_)))
        .count();
    assert!(constraints.values().map(Vec::len).sum::<usize>() >= on_faces);
    println!(
        "nodes {} arcs {} constrained faces {}",
        g.nodes.len(),
        g.arcs.len(),
        constraints.len()
    );
    insta::assert_snapshot!("soft-cornell-lamp", soft_readable(&g));
}

#[test]
fn a_light_object_of_two_coplanar_triangles_is_their_hull() {
    let quad = [v(0., 2., 0.), v(1., 2., 0.), v(1., 2., 1.), v(0., 2., 1.)];
    let (fv, ff) = floor(3.0);
    let scene = Builder::default()
        .object("floor", &fv, &ff)
        .object("light", &quad, &[vec![0, 1, 2], vec![0, 2, 3]])
        .build();
    let lo = AreaLight::from_object(&scene, "light").expect("a light");
    assert_eq!(lo.light.len(), 4);
    assert!((lo.light.area() - 1.0).abs() < 1e-12);
    assert_eq!(lo.light.normal(), v(0., -1., 0.));
    assert_eq!(lo.removed, vec![FaceId(1), FaceId(2)]);
    assert_eq!(lo.scene.vertex_count(), 4);
    assert!(matches!(
        AreaLight::from_object(&scene, "lamp"),
        Err(AreaLightError::NoObject { name }) if name == "lamp"
    ));
    let bent = [v(0., 2., 0.), v(1., 2., 0.), v(1., 2., 1.), v(0., 2.5, 1.)];
    let scene = Builder::default()
        .object("floor", &fv, &ff)
        .object("light", &bent, &[vec![0, 1, 2], vec![0, 2, 3]])
        .build();
    assert!(matches!(
        AreaLight::from_object(&scene, "light"),
        Err(AreaLightError::FaceOffPlane { face }) if face == FaceId(2)
    ));
    let scene = Builder::default().object("light", &quad, &[vec![0, 1, 2, 3]]).build();
    assert!(matches!(
        AreaLight::from_object(&scene, "light"),
        Err(AreaLightError::Scene(_))
    ));
}

#[test]
fn the_check_finds_open_ends_missing_nodes_and_disorder() {
    let (scene, light) = box_scene();
    let (g, _) = skeleton(&scene, &light);
    assert!(check_soft_graph(&scene, &g).is_empty());
    // Leave one boundary at a VsV node whose floor point no other node shares: it is
    // open (a pseudo-ESL's point may lie on the boundary of the next plane).
    let floor = epsvis::Element::Face(FaceId(6));
    let mut tried = 0;
    for (n, node) in g.nodes.iter().enumerate().filter(|(_, x)| x.kind == EslKind::VsV) {
        let Some(p) = node.receiver_point.filter(|_| node.blocker == Some(floor)) else {
            continue;
        };
        let alone = g
            .nodes
            .iter()
            .enumerate()
            .all(|(m, o)| m == n || o.receiver_point.is_none_or(|q| q.distance(p) > 1e-6));
        let at: Vec<usize> = (0..g.arcs.len()).filter(|&a| g.arcs[a].ends.contains(&n)).collect();
        if !alone || at.len() < 2 {
            continue;
        }
        let mut cut = g.clone();
        let keep = at[0];
        cut.arcs = (0..g.arcs.len())
            .filter(|a| *a == keep || !at.contains(a))
            .map(|a| g.arcs[a].clone())
            .collect();
        let v = check_soft_graph(&scene, &cut);
        assert!(
            v.iter()
                .any(|x| matches!(x, Violation::OpenEnd { node, .. } if *node == n)),
            "n{n}: {v:?}"
        );
        tried += 1;
    }
    assert!(tried >= 5, "{tried} nodes tried");
    let mut bad = g.clone();
    bad.arcs[0].ends[1] = bad.nodes.len();
    assert!(check_soft_graph(&scene, &bad).contains(&Violation::MissingEnd {
        arc: 0,
        node: g.nodes.len()
    }));
    let mut bad = g.clone();
    bad.nodes.swap(0, 1);
    assert!(check_soft_graph(&scene, &bad).contains(&Violation::NodeOrder { node: 1 }));
}

#[test]
fn rays_from_the_lamp_pass_the_ceiling_only_without_its_support_faces() {
    let (scene, light) = cornell();
    let eps = scene.default_eps();
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, eps);
    let floor = scene
        .objects()
        .iter()
        .find(|o| o.name == "floor")
        .expect("a floor")
        .faces
        .start;
    // A floor point clear of both blocks, seen from the first lamp corner.
    let down = epsvis::Line::new(light.vertex(0), v(450.0, 0.0, 100.0));
    let cast = |h: &dyn epsvis::HitSource| {
        epsvis::cast_esl(&k, &scene, h, down, &[], eps, epsvis::CastMode::Epsilon)
            .blocker
            .map(|b| b.element)
    };
    // The ray starts on the ceiling: the ceiling blocks it at once...
    let ceiling = epsvis::support_faces(&scene, &light, eps);
    assert_eq!(cast(&hits), Some(epsvis::Element::Face(ceiling[0])));
    // ...unless the faces supporting the light are ignored: it reaches the floor.
    let lhits = epsvis::LightHits::new(&hits, ceiling);
    assert_eq!(cast(&lhits), Some(epsvis::Element::Face(FaceId(floor))));
}

/// The intervals of segments along `dir` from `o`, each sorted.
fn intervals(segs: &[[DVec3; 2]], o: DVec3, dir: DVec3) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = segs
        .iter()
        .map(|[a, b]| {
            let (u, w) = ((*a - o).dot(dir), (*b - o).dot(dir));
            [u.min(w), u.max(w)]
        })
        .collect();
    out.sort_by(|x, y| x[0].total_cmp(&y[0]));
    out
}

/// The length covered by sorted intervals.
fn covered(iv: &[[f64; 2]]) -> f64 {
    let (mut total, mut end) = (0.0, f64::NEG_INFINITY);
    for &[a, b] in iv {
        total += (b - a.max(end)).max(0.0);
        end = end.max(b);
    }
    total
}

#[test]
fn overlapping_d1_boundaries_become_one_polyline_on_the_receiver() {
    let scene = triangle_scene();
    let light = square_light(1.0, 3.0);
    let (g, _) = skeleton(&scene, &light);
    let floor = FaceId(1);
    let d1: Vec<[DVec3; 2]> = g
        .arcs
        .iter()
        .filter(|a| a.discontinuity == Discontinuity::D1)
        .flat_map(|a| epsvis::soft_arc_pieces(&scene, &g, a))
        .filter(|p| p.face == floor)
        .map(|p| p.points)
        .collect();
    let constraints: Vec<[DVec3; 2]> = soft_constraints(&scene, &g)[&floor]
        .iter()
        .map(|c| [c.a, c.b])
        .collect();
    let on_line = |[a, b]: [DVec3; 2], [p, q]: [DVec3; 2]| {
        let d = (q - p).normalize();
        [a, b].iter().all(|x| (*x - p).cross(d).length() <= 1e-9)
    };
    let mut lines = 0;
    for s in &d1 {
        let group: Vec<[DVec3; 2]> = d1.iter().copied().filter(|x| on_line(*x, *s)).collect();
        if group.len() < 2 {
            continue;
        }
        let (o, dir) = (s[0], (s[1] - s[0]).normalize());
        let raw = intervals(&group, o, dir);
        // The swaths overlap: the arcs alone would give the mesher the same stretch twice.
        assert!(raw.windows(2).any(|w| w[1][0] < w[0][1] - 1e-9), "{raw:?}");
        let merged: Vec<[DVec3; 2]> = constraints.iter().copied().filter(|x| on_line(*x, *s)).collect();
        let m = intervals(&merged, o, dir);
        assert!(
            m.windows(2).all(|w| w[1][0] >= w[0][1] - 1e-9),
            "overlapping constraints {m:?}"
        );
        assert!((covered(&m) - covered(&raw)).abs() <= 1e-9, "{m:?} vs {raw:?}");
        lines += 1;
    }
    assert!(lines > 0, "no overlapping D1 boundaries");
}

#[test]
fn the_cornell_box_arcs_are_tagged_by_the_sampled_visible_fraction() {
    let (scene, light) = cornell();
    let (mut g, _) = skeleton(&scene, &light);
    let eps = g.eps;
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, eps);
    let lhits = epsvis::LightHits::new(&hits, g.support.clone());
    let samples = epsvis::LightSamples::new(light.vertices(), 16).expect("samples of the lamp");
    let fraction = |f: FaceId, p: DVec3| epsvis::visible_fraction(&k, &scene, &lhits, &samples, f, p, eps);
    tag_boundaries(&scene, &mut g, &fraction);
    let mut tags = std::collections::BTreeMap::new();
    for a in &g.arcs {
        *tags.entry(format!("{:?}", a.boundary)).or_insert(0) += 1;
    }
    println!("{tags:?}");
    // The blocks stand on the floor under the lamp: their shadows have a penumbra
    // boundary, and an umbra next to their bases.
    for b in [Boundary::Penumbra, Boundary::Umbra] {
        assert!(g.arcs.iter().any(|a| a.boundary == Some(b)), "no {b:?} arc: {tags:?}");
    }
}

#[test]
fn the_box_graph_is_stable() {
    let (scene, light) = box_scene();
    let (g, _) = skeleton(&scene, &light);
    insta::assert_snapshot!("soft-box", soft_readable(&g));
    let (g, _) = skeleton(&three_bars(), &square_light(1.0, 3.0));
    insta::assert_snapshot!("soft-three-bars", soft_readable(&g));
}

#[test]
fn corpus_scenes_under_a_square_light_are_well_formed() {
    let scenes = common::shadow::corpus_shadow_scenes(3000);
    assert!(scenes.len() >= 6);
    for common::shadow::ShadowScene { name, scene, .. } in scenes {
        // A square light a fifth of the scene's size, above it, facing down.
        let light = epsvis::square_light_above(&scene, 0.2).expect("a square light");
        let (g, _) = skeleton(&scene, &light);
        let violations = check_soft_graph(&scene, &g);
        println!(
            "{name:50} faces {:5} nodes {:5} arcs {:5}",
            scene.face_count(),
            g.nodes.len(),
            g.arcs.len()
        );
        assert!(violations.is_empty(), "{name}: {violations:?}");
        insta::assert_snapshot!(format!("soft-corpus-{}", name.replace('/', "__")), soft_readable(&g));
    }
}
