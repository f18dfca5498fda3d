//! The probes of [`SceneElements`] (face records, pre-filters, the straight-line box test,
//! the batches of [`FatElements::probe_batch`])
//! give bit for bit the answers of the reference ε-tests of `fat_probe` on the plain
//! geometry (report §7.1): on random rays, and on rays placed at `ε (1 + δ)` from a
//! vertex, an edge, a side or the inside of a face, or ending there, for tiny `δ` of
//! both signs, where a filter whose margin were too thin would reject a hit.

use super::bounder::{Bounder, FatElements};
use super::fat_probe::{HalfLine, ProbeRay};
use super::ray_sets::SplitMix64;
use super::scene_elements::SceneElements;
use crate::scene::{Element, Scene};
use glam::DVec3;

/// The relative offsets `δ` of the grazing rays from the ε-neighbourhood's boundary.
const GRAZING_DELTAS: [f64; 11] = [
    -1e-6, -1e-9, -1e-12, -1e-14, -2e-16, 0.0, 2e-16, 1e-14, 1e-12, 1e-9, 1e-6,
];

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// Triangles of three sizes, slivers and needles, a quad, a pentagon and a triangle
/// with collinear corners (zero normal) in the unit cube.
fn mixed_scene(seed: u64) -> Scene {
    let mut rng = SplitMix64(seed);
    let (mut vertices, mut faces) = (Vec::new(), Vec::new());
    for i in 0..120u32 {
        let c = rng.in_box(DVec3::ZERO, DVec3::ONE);
        let size = [0.003, 0.05, 0.3][i as usize % 3];
        let mut p: Vec<DVec3> = (0..3)
            .map(|_| c + (rng.in_box(DVec3::ZERO, DVec3::ONE) - 0.5) * size)
            .collect();
        if i % 7 == 0 {
            // A sliver: the third corner nearly on the first side.
            p[2] = p[0].lerp(p[1], 0.4) + (rng.in_box(DVec3::ZERO, DVec3::ONE) - 0.5) * size * 1e-4;
        }
        let b = vertices.len() as u32;
        vertices.extend(p);
        faces.push(vec![b, b + 1, b + 2]);
    }
    let b = vertices.len() as u32;
    vertices.extend([v(0.1, 0.1, 0.5), v(0.6, 0.1, 0.5), v(0.6, 0.4, 0.5), v(0.1, 0.4, 0.5)]);
    faces.push(vec![b, b + 1, b + 2, b + 3]);
    let b = vertices.len() as u32;
    let pentagon = (0..5).map(|k| {
        let a = f64::from(k) * std::f64::consts::TAU / 5.0;
        v(0.7 + 0.2 * a.cos(), 0.3, 0.6 + 0.2 * a.sin())
    });
    vertices.extend(pentagon);
    faces.push((b..b + 5).collect());
    let b = vertices.len() as u32;
    vertices.extend([v(0.2, 0.8, 0.25), v(0.45, 0.8, 0.25), v(0.7, 0.8, 0.25)]);
    faces.push(vec![b, b + 1, b + 2]);
    Scene::from_faces(vertices, faces).expect("a valid scene")
}

/// A unit vector orthogonal to `u` (and to `e` when `e` is not parallel to it).
fn orthogonal(u: DVec3, e: DVec3) -> DVec3 {
    let w = u.cross(e);
    if w.length_squared() > 1e-20 * u.length_squared() * e.length_squared() {
        return w.normalize();
    }
    u.any_orthogonal_vector().normalize()
}

/// `+1` or `-1`, at random.
fn sign(rng: &mut SplitMix64) -> f64 {
    if rng.next_u64() & 1 == 0 { 1.0 } else { -1.0 }
}

/// A random direction scaled by a power of two from 2⁻⁸ to 2⁸.
fn direction(rng: &mut SplitMix64) -> DVec3 {
    let d = (rng.in_box(DVec3::NEG_ONE, DVec3::ONE)).normalize_or(DVec3::X);
    d * 2f64.powi((rng.next_u64() % 17) as i32 - 8)
}

/// A point of element `corners` and the direction of the side it lies on (zero inside
/// a face or at a vertex).
fn point_on(corners: &[DVec3], rng: &mut SplitMix64) -> (DVec3, DVec3) {
    let k = corners.len();
    let i = (rng.next_u64() % k as u64) as usize;
    let (a, b) = (corners[i], corners[(i + 1) % k]);
    match rng.next_u64() % 4 {
        0 => (a, DVec3::ZERO),
        1 | 2 if k > 1 => (a.lerp(b, rng.next_f64()), b - a),
        _ if k > 2 => {
            let (s, t) = (rng.next_f64(), rng.next_f64());
            let (s, t) = if s + t > 1.0 { (1.0 - s, 1.0 - t) } else { (s, t) };
            (
                corners[0] + (corners[1] - corners[0]) * s + (corners[2] - corners[0]) * t,
                DVec3::ZERO,
            )
        }
        _ => (a, DVec3::ZERO),
    }
}

/// A ray passing at `ε (1 + δ)` from a point of element `target`, or ending that far
/// before it.
struct Grazing {
    target: usize,
    delta: f64,
    ray: HalfLine,
}

fn grazing_rays(elements: &SceneElements, n: usize, rng: &mut SplitMix64) -> Vec<Grazing> {
    let eps = elements.eps();
    (0..n)
        .map(|k| {
            let target = (rng.next_u64() % elements.count() as u64) as usize;
            let corners = elements.corners(target);
            let (mut q, side) = point_on(&corners, rng);
            let delta = GRAZING_DELTAS[k % GRAZING_DELTAS.len()];
            let r = eps * (1.0 + delta);
            let (w, u) = offset(elements, target, side, k / GRAZING_DELTAS.len() % 4, rng);
            if let Some(w) = w.filter(|w| w.abs().max_element() == 1.0) {
                // Along an axis: from the extreme corner, on the face of the boxes.
                q = corners
                    .iter()
                    .copied()
                    .fold(q, |a, b| if b.dot(w) > a.dot(w) { b } else { a });
            }
            // q at distance 0.1 to 2.1 (> ε) along the ray.
            let s0 = (0.1 + rng.next_f64() * 2.0) / u.length();
            let ray = match w {
                None => HalfLine::new(q - u * s0, u, s0 - r / u.length()),
                Some(w) => HalfLine::new(q + w * r - u * s0, u, s0 * (1.0 + rng.next_f64())),
            };
            Grazing { target, delta, ray }
        })
        .collect()
}

/// The unit offset `w` from the grazed point and a direction `u ⊥ w`, by `kind`: `w ⊥
/// u` and the side; or, on a face, in its plane out of a side (the face's outer clip
/// decides) or along its normal (its slab decides); or along an axis (the boxes
/// decide); or no offset (the ray ends before the point).
fn offset(
    elements: &SceneElements,
    i: usize,
    side: DVec3,
    kind: usize,
    rng: &mut SplitMix64,
) -> (Option<DVec3>, DVec3) {
    let u = direction(rng);
    let normal = match elements.element(i) {
        Element::Face(f) => elements.face_normal(f),
        _ => DVec3::ZERO,
    };
    let w = match kind {
        0 => return (Some(orthogonal(u, side)), u),
        1 if normal != DVec3::ZERO && side != DVec3::ZERO => -normal.cross(side).normalize(),
        1 if normal != DVec3::ZERO => normal * sign(rng),
        2 => DVec3::AXES[(rng.next_u64() % 3) as usize] * sign(rng),
        _ => return (None, u),
    };
    let u = u - w * u.dot(w);
    let u = if u == DVec3::ZERO { w.any_orthogonal_vector() } else { u };
    // Tilted by 2⁻⁵⁰ (over the ray's length its height over the face of the boxes
    // changes by about 1e-15), so that the axis is not parallel: the boxes' slab test
    // without zero components decides.
    let tilt = sign(rng) * 2f64.powi(-50);
    (Some(w), u + w * (u.length() * tilt))
}

/// Random rays through the scene's box, half of them aimed within `3ε` per axis of a
/// point of an element, some with zero direction components.
fn random_rays(elements: &SceneElements, n: usize, rng: &mut SplitMix64) -> Vec<HalfLine> {
    let eps = elements.eps();
    (0..n)
        .map(|k| {
            let o = rng.in_box(DVec3::splat(-0.5), DVec3::splat(1.5));
            let mut u = if k % 2 == 0 {
                direction(rng)
            } else {
                let i = (rng.next_u64() % elements.count() as u64) as usize;
                let (q, _) = point_on(&elements.corners(i), rng);
                q + rng.in_box(DVec3::splat(-3.0 * eps), DVec3::splat(3.0 * eps)) - o
            };
            if k % 9 == 0 {
                u[k % 3] = 0.0;
            }
            HalfLine::new(o, u, rng.next_f64() * 4.0 / u.length())
        })
        .collect()
}

/// Compares every element's probe with the reference on each ray, and the batch probe
/// of all elements (in index order, and in two interleaved halves) with the single
/// probes; `(probes that hit, probes that missed)`.
fn compare(elements: &SceneElements, rays: &[HalfLine]) -> (usize, usize) {
    let (mut hits, mut misses) = (0, 0);
    let all: Vec<u32> = (0..elements.count() as u32).collect();
    let (even, odd): (Vec<u32>, Vec<u32>) = all.iter().partition(|&&i| i % 2 == 0);
    for ray in rays {
        let probe_ray = ProbeRay::new(*ray);
        let single: Vec<(u32, u64)> = all
            .iter()
            .filter_map(|&i| elements.probe(i as usize, &probe_ray).map(|t| (i, t.to_bits())))
            .collect();
        let mut batch = Vec::new();
        elements.probe_batch(&all, &probe_ray, &mut |i, t| batch.push((i, t.to_bits())));
        assert_eq!(batch, single, "ray {ray:?}");
        let mut halves = Vec::new();
        for ids in [&odd, &even] {
            elements.probe_batch(ids, &probe_ray, &mut |i, t| halves.push((i, t.to_bits())));
        }
        halves.sort_unstable();
        assert_eq!(halves, single, "ray {ray:?}");
        for i in 0..elements.count() {
            let got = elements.probe(i, &probe_ray).map(f64::to_bits);
            let want = elements.reference_probe(i, &probe_ray).map(f64::to_bits);
            assert_eq!(got, want, "element {i} {:?}, ray {ray:?}", elements.element(i));
            if let Element::Face(_) = elements.element(i) {
                let got = elements.closest_approach(elements.element(i), ray);
                let want = elements.reference_face_closest(i, ray);
                assert_eq!((got.0.to_bits(), got.1.to_bits()), (want.0.to_bits(), want.1.to_bits()));
            }
            if got.is_some() {
                hits += 1;
            } else {
                misses += 1;
            }
        }
    }
    (hits, misses)
}

#[test]
fn probes_equal_the_reference_tests_on_random_and_grazing_rays() {
    for (seed, eps) in [(1u64, 1e-4), (2, 1e-7), (3, 0.02)] {
        let scene = mixed_scene(seed);
        let elements = SceneElements::new(&scene, eps);
        let mut rng = SplitMix64(seed * 1000);
        let (h, m) = compare(&elements, &random_rays(&elements, 600, &mut rng));
        assert!(h > 100 && m > 100, "random rays: {h} hits, {m} misses");
        let grazing = grazing_rays(&elements, 3000, &mut rng);
        let rays: Vec<HalfLine> = grazing.iter().map(|g| g.ray).collect();
        compare(&elements, &rays);
        // The grazed elements themselves: hit just inside, missed just outside (unless
        // another part of them is nearer), so both sides of the margin are exercised.
        let (mut inside_hits, mut outside_misses) = (0, 0);
        for g in &grazing {
            let hit = elements.probe(g.target, &ProbeRay::new(g.ray)).is_some();
            inside_hits += usize::from(g.delta <= -1e-12 && hit);
            outside_misses += usize::from(g.delta >= 1e-12 && !hit);
        }
        assert!(
            inside_hits > 500 && outside_misses > 200,
            "{inside_hits} inside hits, {outside_misses} outside misses"
        );
    }
}
