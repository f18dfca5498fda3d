//! The visible fraction of an area light (§6.4 soft shadows): the engine's sampled
//! estimate and full-visibility test against the oracle's exact fraction, on seeded
//! random small scenes (a horizontal convex light, one to four occluder triangles, a
//! floor receiving the points), and the vertex-coloured OBJ read back by tobj.

mod common;

use common::Rng;
use epsvis::{
    BruteHits, DEFAULT_SAMPLES_PER_SIDE, EPS_TEST_ETA, FaceId, FilteredKernel, GridHits, LightSamples, Scene, Shade,
    fraction_colour, light_fully_visible, mesh_faces, oracle_mesh, visible_fraction, write_obj_coloured,
};
use epsvis_oracle as oracle;
use glam::DVec3;

/// Random scenes judged.
const SCENES: usize = 30;

/// Receiver points per scene.
const POINTS_PER_SCENE: usize = 10;

/// The light's height; the occluders lie between [`OCCLUDER_LOW`] and
/// [`OCCLUDER_HIGH`], the floor (and every receiver point) at height 0.
const LIGHT_HEIGHT: f64 = 3.0;
const OCCLUDER_LOW: f64 = 1.0;
const OCCLUDER_HIGH: f64 = 2.2;

/// The weights are rounded f64 quotients: their sums may differ from the exact ones by
/// this much (a few ulps per sample, for at most a few hundred samples).
const WEIGHT_ROUNDING: f64 = 1e-12;

/// ε relative to the scene's diagonal: a tenth of the default, so that the ε-fuzz of
/// the fat rays projected on the light stays below the sub-triangles' inradius, as the
/// documented error bound requires (asserted for every point).
const EPS_FRACTION: f64 = 1e-6;

/// The floor's face id (the first face of every scene).
const FLOOR: FaceId = FaceId(0);

/// One random scene: the light polygon and the scene (floor first, then occluders).
struct SoftScene {
    light: Vec<DVec3>,
    scene: Scene,
}

/// Uniform in [0, 1).
fn u01(rng: &mut Rng) -> f64 {
    0.5 * rng.unit() + 0.5
}

/// A convex light: 3 or 4 points on a circle at sorted random angles, at height
/// [`LIGHT_HEIGHT`] (exactly), ordered to emit downwards; some triangles tilted.
fn random_light(rng: &mut Rng) -> Vec<DVec3> {
    let k = 3 + (rng.next_u64() % 2) as usize;
    let radius = 0.4 + 0.4 * u01(rng);
    let (cx, cz) = (0.4 * u01(rng) - 0.2, 0.4 * u01(rng) - 0.2);
    let mut angles: Vec<f64> = (0..k)
        .map(|i| (i as f64 + 0.3 + 0.4 * u01(rng)) * std::f64::consts::TAU / k as f64)
        .collect();
    angles.sort_by(f64::total_cmp);
    // Increasing angle in the (x, z) plane turns from +x towards +z: seen from below
    // (−y) that is counter-clockwise, the right-hand normal −y.
    let flat = angles
        .iter()
        .map(|a| DVec3::new(cx + radius * a.cos(), LIGHT_HEIGHT, cz + radius * a.sin()));
    // Half of the triangles are tilted by up to MAX_TILT_DEGREES about a horizontal axis
    // through their centre (three points are exactly planar; a tilted quad would not be).
    let tilt = if k == 3 && rng.next_u64() & 1 == 0 {
        MAX_TILT_DEGREES.to_radians() * rng.unit()
    } else {
        0.0
    };
    let axis = DVec3::new(u01(rng), 0.0, u01(rng)).normalize_or(DVec3::X);
    let turn = glam::DMat3::from_axis_angle(axis, tilt);
    let centre = DVec3::new(cx, LIGHT_HEIGHT, cz);
    flat.map(|q| if tilt == 0.0 { q } else { centre + turn * (q - centre) })
        .collect()
}

/// The largest tilt of a triangular light: its plane stays above the occluders over
/// their whole range (0.8 + 1.4 from the centre at most, `tan 20° · 2.2 < 0.8`).
const MAX_TILT_DEGREES: f64 = 20.0;

fn random_scene(rng: &mut Rng) -> SoftScene {
    let light = random_light(rng);
    let mut vertices = vec![
        DVec3::new(-3.0, 0.0, -3.0),
        DVec3::new(-3.0, 0.0, 3.0),
        DVec3::new(3.0, 0.0, 3.0),
        DVec3::new(3.0, 0.0, -3.0),
    ];
    let mut faces = vec![vec![0, 1, 2, 3]];
    let occluders = 1 + (rng.next_u64() % 4) as usize;
    for _ in 0..occluders {
        let base = vertices.len() as u32;
        let centre = DVec3::new(1.6 * u01(rng) - 0.8, 0.0, 1.6 * u01(rng) - 0.8);
        for _ in 0..3 {
            let y = OCCLUDER_LOW + (OCCLUDER_HIGH - OCCLUDER_LOW) * u01(rng);
            vertices.push(centre + DVec3::new(1.2 * u01(rng) - 0.6, y, 1.2 * u01(rng) - 0.6));
        }
        faces.push(vec![base, base + 1, base + 2]);
    }
    let scene = Scene::from_faces(vertices, faces).expect("a valid scene");
    SoftScene { light, scene }
}

/// A random receiver point on the floor.
fn floor_point(rng: &mut Rng) -> DVec3 {
    DVec3::new(4.0 * u01(rng) - 2.0, 0.0, 4.0 * u01(rng) - 2.0)
}

fn exact_f64(r: &oracle::Rational) -> f64 {
    r.to_f64()
}

/// The inradius of a triangle.
fn inradius([a, b, c]: [DVec3; 3]) -> f64 {
    let area = 0.5 * (b - a).cross(c - a).length();
    2.0 * area / ((b - a).length() + (c - b).length() + (a - c).length())
}

/// The largest distance, on the light's plane, between a light point and the light
/// point whose segment to `p` passes within ε′ of the same scene point: the shadow of
/// an ε′-ball at height ≥ [`OCCLUDER_LOW`] seen from `p` grows by the ratio of the
/// distances to `p` (at most `|q − p| / OCCLUDER_LOW`) and by the slant of the plane
/// (`|q − p|` over the distance from `p` to the light's plane).
fn fuzz_on_light(light: &[DVec3], p: DVec3, eps_wide: f64) -> f64 {
    let far = light.iter().map(|q| (*q - p).length()).fold(0.0, f64::max);
    let n = (light[1] - light[0]).cross(light[2] - light[0]).normalize();
    let height = n.dot(p - light[0]).abs();
    // Twice for the first-order approximation of the tangent cone.
    2.0 * eps_wide * (far / OCCLUDER_LOW) * (far / height)
}

/// The tally of one run of the comparison.
#[derive(Debug, Default)]
struct Tally {
    judged: usize,
    excluded: usize,
    full: usize,
    partial: usize,
    mismatches: Vec<String>,
    max_error: f64,
    max_bound: f64,
    bound_sum: f64,
}

/// The weight of the samples whose sub-triangle the visible part's boundary crosses:
/// those whose cell, as a light of its own, is neither wholly visible nor wholly hidden
/// (exactly). The documented bound of the estimate's error. (A tilted light's cell
/// corners are rounded off its plane by about an ulp; each cell is then judged as a
/// light of its own, which can differ only for a boundary grazing a cell within that.)
fn crossed_weight(mesh: &oracle::Mesh, samples: &LightSamples, p: DVec3) -> f64 {
    samples
        .cells()
        .iter()
        .zip(samples.weights())
        .filter(|(cell, _)| {
            let cell = cell.map(|q| q.to_array());
            let f = oracle::exact_visible_fraction(mesh, &cell, &p.to_array(), &[FLOOR.0]).expect("a valid cell");
            f != 0 && f != 1
        })
        .map(|(_, w)| *w)
        .sum()
}

fn judge(s: &SoftScene, rng: &mut Rng, tally: &mut Tally) {
    let k = FilteredKernel::new();
    let eps = EPS_FRACTION * s.scene.diagonal();
    let hits = GridHits::new(&s.scene, &k, eps);
    let mesh = oracle_mesh(&s.scene);
    let light: Vec<[f64; 3]> = s.light.iter().map(|q| q.to_array()).collect();
    let samples = LightSamples::new(&s.light, DEFAULT_SAMPLES_PER_SIDE).expect("a valid light");
    let min_inradius = samples
        .cells()
        .iter()
        .map(|c| inradius(*c))
        .fold(f64::INFINITY, f64::min);
    let wide = eps * (1.0 + EPS_TEST_ETA);
    for _ in 0..POINTS_PER_SCENE {
        let p = floor_point(rng);
        let fuzz = fuzz_on_light(&s.light, p, wide);
        assert!(
            fuzz < min_inradius,
            "the ε-fuzz {fuzz} stays inside the cells (inradius {min_inradius})"
        );
        tally.judged += 1;
        let exact = oracle::exact_visible_fraction(&mesh, &light, &p.to_array(), &[FLOOR.0]).expect("finite");
        let est = visible_fraction(&k, &s.scene, &hits, &samples, FLOOR, p, eps);
        let brute = BruteHits {
            scene: &s.scene,
            kernel: &k,
        };
        let est_brute = visible_fraction(&k, &s.scene, &brute, &samples, FLOOR, p, eps);
        if est_brute != est {
            tally
                .mismatches
                .push(format!("fraction at {p}: grid {est}, brute force {est_brute}"));
        }
        let bound = crossed_weight(&mesh, &samples, p);
        // Each occluder triangle's shadow is bounded by its three projected sides (the
        // occluders stay below the light's plane): the documented formula's pieces.
        let pieces = 3 * (s.scene.face_count() - 1);
        if bound > samples.error_bound(pieces) + WEIGHT_ROUNDING {
            tally
                .mismatches
                .push(format!("crossed weight {bound} above the formula for {pieces} pieces"));
        }
        let error = (est - exact_f64(&exact)).abs();
        tally.max_error = tally.max_error.max(error);
        tally.max_bound = tally.max_bound.max(bound);
        tally.bound_sum += bound;
        if error > bound + WEIGHT_ROUNDING {
            tally
                .mismatches
                .push(format!("fraction at {p}: sampled {est}, exact {exact}, bound {bound}"));
        }
        // A partly hidden light always has occluder edges crossing the pyramid's
        // boundary: the exclusion concerns the fully visible points only, where an
        // element within ε of that boundary may or may not count.
        let full_exact = exact == 1;
        if full_exact && oracle::near_light_boundary(&mesh, &light, &p.to_array(), &[FLOOR.0], wide).expect("finite") {
            tally.excluded += 1;
            continue;
        }
        let full = light_fully_visible(&k, &s.scene, &hits, &s.light, FLOOR, p, eps).expect("a valid light");
        if full_exact {
            tally.full += 1;
        } else {
            tally.partial += 1;
        }
        if full != full_exact {
            tally
                .mismatches
                .push(format!("full visibility at {p}: engine {full}, exact fraction {exact}"));
        }
    }
}

#[test]
fn sampled_fraction_and_full_visibility_agree_with_the_exact_fraction() {
    let mut rng = Rng(0x50f7_11de);
    let mut tally = Tally::default();
    let mut tilted = 0;
    for _ in 0..SCENES {
        let s = random_scene(&mut rng);
        tilted += usize::from(s.light.iter().any(|q| q.y != LIGHT_HEIGHT));
        judge(&s, &mut rng, &mut tally);
    }
    assert!(tilted > 0 && tilted < SCENES, "{tilted} of {SCENES} lights are tilted");
    println!(
        "lights tilted {tilted}  points {}  excluded from the full-visibility check {}  fully visible {}  partly hidden {}  max |error| {:.4}  max bound {:.4}  mean bound {:.4}",
        tally.judged,
        tally.excluded,
        tally.full,
        tally.partial,
        tally.max_error,
        tally.max_bound,
        tally.bound_sum / tally.judged.max(1) as f64
    );
    assert!(tally.excluded * 4 <= tally.judged, "few points are excluded: {tally:?}");
    assert!(tally.full > 0 && tally.partial > 0, "both outcomes occur: {tally:?}");
    assert!(tally.mismatches.is_empty(), "mismatches: {:#?}", tally.mismatches);
}

#[test]
fn the_sampled_fraction_sees_a_known_half_shadow() {
    // A square light over a square occluder hiding exactly its half x < 0.5 from the
    // point below the centre (the occluder at height 1.5 projects ×2 around p): the
    // sample centroids never lie on the line x = 0.5, so the estimate is exactly 1/2
    // up to the weights' rounding, and the light is not fully visible.
    let light = [
        DVec3::new(0.0, 3.0, 0.0),
        DVec3::new(1.0, 3.0, 0.0),
        DVec3::new(1.0, 3.0, 1.0),
        DVec3::new(0.0, 3.0, 1.0),
    ];
    let vertices = vec![
        DVec3::new(-3.0, 0.0, -3.0),
        DVec3::new(-3.0, 0.0, 3.0),
        DVec3::new(3.0, 0.0, 3.0),
        DVec3::new(3.0, 0.0, -3.0),
        DVec3::new(-1.0, 1.5, -1.0),
        DVec3::new(0.5, 1.5, -1.0),
        DVec3::new(0.5, 1.5, 2.0),
        DVec3::new(-1.0, 1.5, 2.0),
    ];
    let scene = Scene::from_faces(vertices, vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]]).expect("valid");
    let k = FilteredKernel::new();
    let eps = scene.default_eps();
    let hits = GridHits::new(&scene, &k, eps);
    let p = DVec3::new(0.5, 0.0, 0.5);
    let samples = LightSamples::new(&light, DEFAULT_SAMPLES_PER_SIDE).expect("valid");
    let est = visible_fraction(&k, &scene, &hits, &samples, FLOOR, p, eps);
    assert!((est - 0.5).abs() < WEIGHT_ROUNDING, "estimate {est}");
    assert_eq!(light_fully_visible(&k, &scene, &hits, &light, FLOOR, p, eps), Ok(false));
    let aside = DVec3::new(2.5, 0.0, 0.5);
    assert_eq!(
        light_fully_visible(&k, &scene, &hits, &light, FLOOR, aside, eps),
        Ok(true)
    );
    assert_eq!(visible_fraction(&k, &scene, &hits, &samples, FLOOR, aside, eps), 1.0);
    // The light turned upwards emits away from the floor: nothing is visible.
    let up: Vec<DVec3> = light.iter().rev().copied().collect();
    let samples_up = LightSamples::new(&up, DEFAULT_SAMPLES_PER_SIDE).expect("valid");
    assert_eq!(visible_fraction(&k, &scene, &hits, &samples_up, FLOOR, aside, eps), 0.0);
    assert_eq!(
        light_fully_visible(&k, &scene, &hits, &up, FLOOR, aside, eps),
        Ok(false)
    );
}

#[test]
fn coloured_obj_reads_back_with_the_ramp() {
    let mut rng = Rng(0xc010_0be5);
    let s = random_scene(&mut rng);
    let k = FilteredKernel::new();
    let eps = s.scene.default_eps();
    let hits = GridHits::new(&s.scene, &k, eps);
    let samples = LightSamples::new(&s.light, DEFAULT_SAMPLES_PER_SIDE).expect("valid");
    let meshes = mesh_faces(&s.scene, &[], eps);
    let fractions: Vec<Vec<f64>> = meshes
        .iter()
        .map(|m| {
            m.vertices
                .iter()
                .map(|&p| visible_fraction(&k, &s.scene, &hits, &samples, m.face, p, eps))
                .collect()
        })
        .collect();
    let shades: Vec<Vec<Shade>> = meshes.iter().map(|m| vec![Shade::Penumbra; m.regions.len()]).collect();
    let mut out = Vec::new();
    write_obj_coloured(&mut out, &meshes, &shades, &fractions, None).expect("written");
    let text = String::from_utf8(out).expect("utf-8");
    assert!(text.contains("usemtl penumbra"));
    // Every written vertex with the colour its fraction should get.
    let expected: Vec<(DVec3, [f64; 3])> = meshes
        .iter()
        .zip(&fractions)
        .flat_map(|(m, f)| m.vertices.iter().zip(f).map(|(v, x)| (*v, fraction_colour(*x))))
        .collect();
    assert!(expected.iter().any(|(_, c)| c[0] < 1.0), "some vertex is shadowed");
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &tobj::LoadOptions::default(), |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .expect("tobj reads the OBJ");
    let mut checked = 0;
    for model in &models {
        let m = &model.mesh;
        assert_eq!(m.vertex_color.len(), m.positions.len(), "a colour per position");
        for (pos, col) in m.positions.chunks(3).zip(m.vertex_color.chunks(3)) {
            let p = DVec3::new(pos[0], pos[1], pos[2]);
            let ok = expected
                .iter()
                .any(|(v, c)| *v == p && (0..3).all(|i| (c[i] - col[i]).abs() <= 0.5e-6 + 1e-12));
            assert!(ok, "vertex {p} read back with colour {col:?}");
            checked += 1;
        }
    }
    assert!(
        checked >= meshes.len() * 3,
        "every face's vertices were read back ({checked})"
    );
}

/// The cost of the sampled fraction on the bunny (run with `--ignored --nocapture`;
/// no timing is asserted).
#[test]
#[ignore = "a measurement"]
fn bunny_cost_per_point() {
    let path = common::corpus_dir().join("real/stanford-bunny.obj");
    let (scene, _) = Scene::load_obj(&path, &epsvis::LoadOptions::default()).expect("the bunny loads");
    let k = FilteredKernel::new();
    let eps = scene.default_eps();
    let start = std::time::Instant::now();
    let hits = GridHits::new(&scene, &k, eps);
    let build = start.elapsed();
    let (lo, hi) = scene.bbox();
    let size = (hi - lo).max_element();
    let c = 0.5 * (lo + hi);
    let (y, r) = (hi.y + 0.5 * size, 0.25 * size);
    let light = [
        DVec3::new(c.x - r, y, c.z - r),
        DVec3::new(c.x + r, y, c.z - r),
        DVec3::new(c.x + r, y, c.z + r),
        DVec3::new(c.x - r, y, c.z + r),
    ];
    let samples = LightSamples::new(&light, DEFAULT_SAMPLES_PER_SIDE).expect("valid");
    let faces: Vec<FaceId> = scene.face_ids().step_by((scene.face_count() / 200).max(1)).collect();
    let points: Vec<(FaceId, DVec3)> = faces
        .iter()
        .map(|&f| (f, scene.face_points(f).sum::<DVec3>() / scene.face(f).len() as f64))
        .collect();
    let start = std::time::Instant::now();
    let fractions: Vec<f64> = points
        .iter()
        .map(|&(f, p)| visible_fraction(&k, &scene, &hits, &samples, f, p, eps))
        .collect();
    let sampled = start.elapsed();
    let sum: f64 = fractions.iter().sum();
    let start = std::time::Instant::now();
    let fulls: Vec<bool> = points
        .iter()
        .map(|&(f, p)| light_fully_visible(&k, &scene, &hits, &light, f, p, eps) == Ok(true))
        .collect();
    let decided = start.elapsed();
    let full = fulls.iter().filter(|&&b| b).count();
    let full_but_hidden_sample = fulls.iter().zip(&fractions).filter(|(b, x)| **b && **x < 1.0).count();
    let all_samples_but_not_full = fulls.iter().zip(&fractions).filter(|(b, x)| !**b && **x >= 1.0).count();
    println!(
        "bunny: fully visible but a sample hidden {full_but_hidden_sample}; every sample visible but not fully visible {all_samples_but_not_full}"
    );
    println!(
        "bunny: {} faces, grid {:?}; {} points, {} samples each: visible_fraction {:.1} µs/point (mean fraction {:.3}); light_fully_visible {:.1} µs/point ({} fully lit)",
        scene.face_count(),
        build,
        points.len(),
        samples.len(),
        sampled.as_secs_f64() * 1e6 / points.len() as f64,
        sum / points.len() as f64,
        decided.as_secs_f64() * 1e6 / points.len() as f64,
        full
    );
}
