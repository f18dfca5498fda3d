//! The shading of receiver regions and its leak diagnostic (§6.5). A region is bounded
//! by shadow boundaries, so its probes agree unless a boundary has a gap; only *clear*
//! shades are compared (the probe's fat ray meets no vertex or edge within ε other than
//! its own face's), since a point within the ε-band of a boundary may take either shade.
//!
//! - A gap planted in a graph (one arc on the receiver with the most arcs removed) makes a region leak, and the
//!   intact graph has none: the diagnostic still sees gaps.
//! - The audit of a run (`audit_shading`, every triangle cast from its incenter) finds
//!   nothing on the intact run of the two boxes, and exactly the clear triangles of a
//!   region whose shade is flipped; so does the soft audit under an area light.
//! - Literal regression of the spheres over a floor (`spheres_over_floor(100_000)`, the
//!   largest scene of `bench shadow --scaling`): near a sphere's terminator the ray to
//!   the centroid of a front face passes within ε of the neighbouring face's edge at a
//!   shared vertex, 0.021 (180 ε) before the point; that edge is `Block` and used to
//!   shade the point as umbra, which neither exact visibility (the sphere is convex) nor
//!   the graph's boundaries say. The face's edges are now the cast's native edges, so
//!   that edge passes as for an ESL (definition 15); and the one region of that scene
//!   counted as leaking (the floor, probed at thin triangles' incenters within the
//!   ε-band of a boundary) is no longer counted.

mod common;

use epsvis::{
    FaceId, FilteredKernel, GridHits, Light, Scene, Shade, audit_shading, check_graph, face_constraints, light_above,
    mesh_face, point_shade, shade_regions, sharp_shadows, skeleton, spheres_over_floor,
};
use glam::DVec3;

/// The corpus' two boxes with their light, and their ε.
fn two_boxes() -> (common::shadow::ShadowScene, f64) {
    let s = common::shadow::corpus_shadow_scenes(200)
        .into_iter()
        .find(|s| s.name == "shadow/two-boxes")
        .expect("the two boxes");
    let eps = s.scene.default_eps();
    (s, eps)
}

/// The leaking regions of every face of `scene` meshed along `graph`'s arcs.
fn leaks(scene: &Scene, light: Light, eps: f64, graph: &epsvis::Graph) -> usize {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    let constraints = face_constraints(graph, scene, &common::shadow::contacts(scene, eps));
    scene
        .face_ids()
        .map(|f| {
            let m = mesh_face(scene, f, constraints.get(&f).map_or(&[][..], Vec::as_slice), eps);
            shade_regions(&k, scene, &hits, light, &m, eps).1
        })
        .sum()
}

#[test]
fn a_gap_planted_in_the_boundary_is_found() {
    let (s, eps) = two_boxes();
    let k = FilteredKernel::new();
    let hits = GridHits::new(&s.scene, &k, eps);
    let (graph, _) = skeleton(&k, &hits, s.light, eps, &());
    assert!(check_graph(&s.scene, &graph).is_empty());
    assert_eq!(leaks(&s.scene, s.light, eps, &graph), 0, "the intact graph has no gap");
    let mut per_receiver: std::collections::BTreeMap<epsvis::Element, usize> = Default::default();
    for a in &graph.arcs {
        *per_receiver.entry(a.receiver).or_default() += 1;
    }
    let (&floor, _) = per_receiver.iter().max_by_key(|(_, n)| **n).expect("arcs");
    let on_floor: Vec<usize> = (0..graph.arcs.len())
        .filter(|&i| graph.arcs[i].receiver == floor)
        .collect();
    assert!(on_floor.len() >= 4, "the floor has a shadow outline");
    let found = on_floor
        .iter()
        .filter(|&&i| {
            let mut cut = graph.clone();
            cut.arcs.remove(i);
            leaks(&s.scene, s.light, eps, &cut) > 0
        })
        .count();
    println!(
        "{found} of {} floor arcs, removed one at a time, make a region leak",
        on_floor.len()
    );
    assert_eq!(found, on_floor.len(), "every planted gap is found");
}

#[test]
fn a_front_face_near_a_terminator_is_lit() {
    let scene = spheres_over_floor(100_000);
    let eps = scene.default_eps();
    let light = Light::Point(light_above(&scene));
    let k = FilteredKernel::new();
    let hits = GridHits::new(&scene, &k, eps);
    let cases = [
        (34869, [1.8212816576481454, 1.3571069455539702, -1.5292824919728567]),
        (35473, [1.4257164030355975, 1.296888314020503, -1.674688852944157]),
        (88827, [0.8971019978985612, 0.7088974818212522, 1.118569600592606]),
    ];
    for (f, p) in cases {
        let shade = point_shade(&k, &scene, &hits, light, FaceId(f), DVec3::from(p), eps);
        assert_eq!(shade, Shade::Lit, "face {f} at {p:?}");
    }
}

#[test]
fn the_audit_finds_a_region_shaded_against_its_triangles() {
    let (s, eps) = two_boxes();
    let k = FilteredKernel::new();
    let hits = GridHits::new(&s.scene, &k, eps);
    let contacts = common::shadow::contacts(&s.scene, eps);
    let mut run = sharp_shadows(&k, &hits, s.light, eps, &contacts, &());
    let intact = audit_shading(&k, &hits, s.light, eps, &run);
    assert_eq!(intact.misshaded, 0, "{intact:?}");
    assert!(intact.clear > intact.triangles / 2, "{intact:?}");
    // The umbra region with the most triangles, on a face turned to the light: flipped
    // to lit, each of its triangles whose own cast is clear is shaded against it.
    let (f, r, count) = (0..run.meshes.len())
        .flat_map(|f| {
            let m = &run.meshes[f];
            let shades = &run.shades[f];
            (0..shades.len()).map(move |r| {
                let n = m.triangle_region.iter().filter(|&&x| x as usize == r).count();
                (f, r, if shades[r] == Shade::Umbra { n } else { 0 })
            })
        })
        .filter(|&(f, _, _)| !epsvis::faces_away(&s.scene, FaceId(f as u32), s.light, eps))
        .max_by_key(|&(_, _, n)| n)
        .expect("a region");
    assert!(count >= 2, "an umbra region of several triangles");
    run.shades[f][r] = Shade::Lit;
    let flipped = audit_shading(&k, &hits, s.light, eps, &run);
    // The intact run had none misshaded, so every clear triangle of the region had its
    // own shade umbra: flipped, they all are, and no other.
    assert_eq!(flipped.clear, intact.clear);
    assert_eq!(flipped.regions, 1, "{flipped:?}");
    assert!(flipped.misshaded >= 1 && flipped.misshaded <= count, "{flipped:?}");
    assert!(flipped.misshaded_area > 0.0 && flipped.misshaded_fraction() < 1.0);
    run.shades[f][r] = Shade::Umbra;
    assert_eq!(audit_shading(&k, &hits, s.light, eps, &run), intact);
}

#[test]
fn the_soft_audit_finds_a_region_shaded_against_its_triangles() {
    let (s, eps) = two_boxes();
    let light = epsvis::AreaLight::new(vec![
        DVec3::new(-0.1, 6.0, -0.1),
        DVec3::new(0.1, 6.0, -0.1),
        DVec3::new(0.1, 6.0, 0.1),
    ])
    .expect("a light");
    let k = FilteredKernel::new();
    let hits = GridHits::new(&s.scene, &k, eps);
    let contacts = common::shadow::contacts(&s.scene, eps);
    let mut run = epsvis::soft_shadows(&k, &hits, &light, eps, &contacts, 2, &()).expect("a run");
    let intact = epsvis::audit_soft_shading(&k, &hits, &light, eps, &run).expect("an audit");
    assert_eq!(intact.misshaded, 0, "{intact:?}");
    // The region with the most triangles takes another shade: each of its triangles
    // is shaded against it, and no other.
    let (f, r, count) = (0..run.meshes.len())
        .flat_map(|f| {
            let m = &run.meshes[f];
            (0..run.shades[f].len())
                .map(move |r| (f, r, m.triangle_region.iter().filter(|&&x| x as usize == r).count()))
        })
        .max_by_key(|&(_, _, n)| n)
        .expect("a region");
    let was = run.shades[f][r];
    run.shades[f][r] = if was == Shade::Lit { Shade::Umbra } else { Shade::Lit };
    let flipped = epsvis::audit_soft_shading(&k, &hits, &light, eps, &run).expect("an audit");
    assert_eq!((flipped.misshaded, flipped.regions), (count, 1), "{flipped:?}");
    run.shades[f][r] = was;
    assert_eq!(
        epsvis::audit_soft_shading(&k, &hits, &light, eps, &run).expect("an audit"),
        intact
    );
}
