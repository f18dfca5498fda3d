//! Ground truth for soft shadows (design.md "Ground truth", §6.4): points sampled on
//! every receiver face, stratified, get the exact visible fraction F of the area light
//! from the oracle (central projection of the occluders on the light, exact union area),
//! independently of the engine; the truth is `lit` when F = 1, `umbra` when F = 0 and
//! `penumbra` in between, and the subdivided mesh's shade at the point must agree.
//!
//! **Exclusions** (each counted and printed):
//! - F ∈ {0, 1} and some segment from the point to the light's boundary passes within ε
//!   of an edge or a vertex (the oracle's `near_light_boundary`, exact): an ε-thick
//!   decision may differ from the exact one there (the rule);
//! - 0 < F < 1 and the exact class changes within [`PERTURB_EPS`]·ε of the point on its
//!   face (eight exact fractions around it): the point is that close to an umbra or
//!   penumbra boundary, which the engine places within ε of the exact one (on the
//!   receiver, ε times the ratio of the distances from the light, below [`PERTURB_EPS`]
//!   for these scenes). Near the boundary every segment to the light's boundary passes
//!   within ε of an occluder edge, so the rule alone would exclude all of the
//!   penumbra.
//! - The light straddles the receiver face's plane (part of it is behind the face) and
//!   0 < F < 1 ignoring that: the true fraction is the visible part of the front piece
//!   of the light, which the oracle does not clip.
//!
//! Scenes with a single occluder must have zero mismatches. With several occluders the
//! method only computes events touching the light's boundary (§6.4: the EEE events of
//! three occluder edges inside the light are not computed), so the mismatched area
//! fraction is reported.

mod common;

use common::Rng;
use epsvis::{
    AreaLight, FaceId, FilteredKernel, GridHits, IMesh, Scene, Shade, SoftRun, VERTEX_SAMPLES_PER_SIDE,
    check_soft_graph, soft_shadows,
};
use epsvis_oracle as oracle;
use glam::DVec3;
use oracle::Rational;

/// Samples per scene, at least (an n × n stratification of each fan triangle of each
/// face, jittered, n the smallest reaching this count).
const MIN_SAMPLES_PER_SCENE: usize = 1500;

/// The coarsest stratification of a triangle.
const MIN_STRATA: usize = 4;

/// The floor's half-size: the shadows cover a good part of it.
const FLOOR_HALF: f64 = 2.5;

/// How far around a penumbra point the exact class is checked, in ε.
const PERTURB_EPS: f64 = 16.0;

/// A scene with its light.
struct SoftScene {
    name: &'static str,
    scene: Scene,
    light: AreaLight,
    /// Whether one object occludes (the bar is then zero mismatches).
    single: bool,
}

fn quad(v: &mut Vec<DVec3>, f: &mut Vec<Vec<u32>>, corners: [DVec3; 4]) {
    let base = v.len() as u32;
    v.extend(corners);
    f.push(vec![base, base + 1, base + 2, base + 3]);
}

/// A floor quad of half-size [`FLOOR_HALF`] at height 0, facing up.
fn floor(v: &mut Vec<DVec3>, f: &mut Vec<Vec<u32>>) {
    let c = |x: f64, z: f64| DVec3::new(x, 0.0, z);
    let h = FLOOR_HALF;
    quad(v, f, [c(-h, -h), c(-h, h), c(h, h), c(h, -h)]);
}

/// A horizontal square light of half-size `h` at height `y` centred at (x, z),
/// emitting down.
fn square_light(x: f64, y: f64, z: f64, h: f64) -> AreaLight {
    let c = |dx: f64, dz: f64| DVec3::new(x + dx * h, y, z + dz * h);
    AreaLight::new(vec![c(-1.0, -1.0), c(1.0, -1.0), c(1.0, 1.0), c(-1.0, 1.0)]).expect("a valid square light")
}

/// A floating square plate over the floor.
fn plate() -> SoftScene {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    floor(&mut v, &mut f);
    let c = |x: f64, z: f64| DVec3::new(x, 1.5, z);
    quad(&mut v, &mut f, [c(-0.5, -0.5), c(-0.5, 0.5), c(0.5, 0.5), c(0.5, -0.5)]);
    SoftScene {
        name: "plate over a floor",
        scene: Scene::from_faces(v, f).expect("a valid scene"),
        light: square_light(0.3, 4.0, 0.2, 0.5),
        single: true,
    }
}

/// A closed box floating over the floor (outward faces).
fn floating_box() -> SoftScene {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    floor(&mut v, &mut f);
    let base = v.len() as u32;
    for i in 0..8u32 {
        let bit = |b: u32| if i & b != 0 { 0.5 } else { -0.5 };
        v.push(DVec3::new(bit(1), 1.5 + bit(2), bit(4)));
    }
    let faces: [[u32; 4]; 6] = [
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 2, 3, 1],
        [4, 5, 7, 6],
    ];
    f.extend(faces.iter().map(|q| q.iter().map(|i| base + i).collect()));
    SoftScene {
        name: "box over a floor",
        scene: Scene::from_faces(v, f).expect("a valid scene"),
        light: square_light(0.3, 4.0, 0.2, 0.4),
        single: true,
    }
}

/// A tilted triangle under a triangular light.
fn tilted_triangle() -> SoftScene {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    floor(&mut v, &mut f);
    let base = v.len() as u32;
    v.extend([
        DVec3::new(-0.8, 1.0, -0.6),
        DVec3::new(0.2, 1.9, 0.9),
        DVec3::new(0.9, 1.3, -0.4),
    ]);
    f.push(vec![base, base + 1, base + 2]);
    let light = AreaLight::new(vec![
        DVec3::new(-0.4, 4.0, -0.3),
        DVec3::new(0.6, 4.0, -0.2),
        DVec3::new(0.1, 4.0, 0.7),
    ])
    .expect("a valid triangle light");
    SoftScene {
        name: "tilted triangle",
        scene: Scene::from_faces(v, f).expect("a valid scene"),
        light,
        single: true,
    }
}

/// Two plates at different heights whose shadows overlap.
fn two_plates() -> SoftScene {
    let (mut v, mut f) = (Vec::new(), Vec::new());
    floor(&mut v, &mut f);
    let c = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
    quad(
        &mut v,
        &mut f,
        [
            c(-0.9, 1.2, -0.5),
            c(-0.9, 1.2, 0.5),
            c(0.1, 1.2, 0.5),
            c(0.1, 1.2, -0.5),
        ],
    );
    quad(
        &mut v,
        &mut f,
        [
            c(-0.2, 2.2, -0.3),
            c(-0.2, 2.2, 0.7),
            c(0.6, 2.2, 0.7),
            c(0.6, 2.2, -0.3),
        ],
    );
    SoftScene {
        name: "two plates",
        scene: Scene::from_faces(v, f).expect("a valid scene"),
        light: square_light(0.0, 4.0, 0.0, 0.5),
        single: false,
    }
}

/// The Cornell box lit by its own lamp (the object `light`, taken out of the scene).
fn cornell() -> SoftScene {
    let path = common::corpus_dir().join("real/cornell-box.obj");
    let (scene, _) = Scene::load_obj(&path, &epsvis::LoadOptions::default()).expect("the Cornell box loads");
    let object = AreaLight::from_object(&scene, "light").expect("the Cornell box has its lamp");
    SoftScene {
        name: "Cornell box",
        scene: object.scene,
        light: object.light,
        single: false,
    }
}

fn run(s: &SoftScene) -> SoftRun {
    let eps = s.scene.default_eps();
    let k = FilteredKernel::new();
    let hits = GridHits::new(&s.scene, &k, eps);
    let contacts = IMesh::build(&s.scene, eps).segments_by_face();
    soft_shadows(&k, &hits, &s.light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &()).expect("a valid light")
}

fn strata(scene: &Scene) -> usize {
    let triangles: usize = scene.face_ids().map(|f| scene.face(f).len().saturating_sub(2)).sum();
    let per = MIN_SAMPLES_PER_SCENE.div_ceil(triangles.max(1)) as f64;
    (per.sqrt().ceil() as usize).max(MIN_STRATA)
}

/// Stratified points on face `f`, with the triangle's area each stands for.
fn samples(scene: &Scene, f: FaceId, n: usize, rng: &mut Rng) -> Vec<(DVec3, f64)> {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let mut out = Vec::new();
    for i in 1..pts.len().saturating_sub(1) {
        let (a, b, c) = (pts[0], pts[i], pts[i + 1]);
        let area = 0.5 * (b - a).cross(c - a).length() / (n * n) as f64;
        for sx in 0..n {
            for sy in 0..n {
                let mut u = (sx as f64 + 0.5 + 0.5 * rng.unit()) / n as f64;
                let mut w = (sy as f64 + 0.5 + 0.5 * rng.unit()) / n as f64;
                if u + w > 1.0 {
                    (u, w) = (1.0 - u, 1.0 - w);
                }
                out.push((a + (b - a) * u + (c - a) * w, area));
            }
        }
    }
    out
}

/// The exact class of a fraction.
fn class(x: &Rational) -> Shade {
    if *x == 1 {
        Shade::Lit
    } else if *x == 0 {
        Shade::Umbra
    } else {
        Shade::Penumbra
    }
}

/// Where the light lies from face `f`'s plane: +1 all in front, −1 none strictly in
/// front, 0 straddling (exact orientations).
fn light_side(scene: &Scene, f: FaceId, light: &AreaLight) -> i32 {
    let p: Vec<DVec3> = scene.face_points(f).take(3).collect();
    let n = (p[1] - p[0]).cross(p[2] - p[0]);
    let orient = |q: DVec3| {
        oracle::orient3d(p[0].to_array(), p[1].to_array(), p[2].to_array(), q.to_array()).expect("finite points")
    };
    let front = orient(p[0] + n);
    let signs: Vec<oracle::Sign> = light.vertices().iter().map(|&q| orient(q)).collect();
    if signs.iter().all(|&s| s == front) {
        1
    } else if signs.iter().all(|&s| s != front) {
        -1
    } else {
        0
    }
}

#[derive(Default, Debug)]
struct Tally {
    samples: usize,
    judged: usize,
    excluded_boundary: usize,
    excluded_near: usize,
    excluded_straddle: usize,
    area: f64,
    mismatched_area: f64,
    by_truth: [usize; 3],
    mismatches: Vec<String>,
}

/// The exact fraction seen from `p`, face `f` not occluding.
fn exact(s: &SoftScene, mesh: &oracle::Mesh, f: FaceId, p: DVec3) -> Rational {
    let light: Vec<[f64; 3]> = s.light.vertices().iter().map(|v| v.to_array()).collect();
    oracle::exact_visible_fraction(mesh, &light, &p.to_array(), &[f.0]).expect("a valid light and scene")
}

/// Whether the exact class changes within `r` of `p` on face `f` (eight directions).
fn class_changes(s: &SoftScene, mesh: &oracle::Mesh, f: FaceId, p: DVec3, r: f64, truth: Shade) -> bool {
    let pts: Vec<DVec3> = s.scene.face_points(f).take(3).collect();
    let n = (pts[1] - pts[0]).cross(pts[2] - pts[0]).normalize();
    let u = (pts[1] - pts[0]).normalize();
    let w = n.cross(u);
    (0..8).any(|i| {
        let a = std::f64::consts::TAU * i as f64 / 8.0;
        class(&exact(s, mesh, f, p + r * (a.cos() * u + a.sin() * w))) != truth
    })
}

/// The truth at `p` of face `f`, or why it is excluded.
fn truth_at(s: &SoftScene, mesh: &oracle::Mesh, f: FaceId, p: DVec3, side: i32, eps: f64) -> Result<Shade, usize> {
    if side < 0 {
        return Ok(Shade::Umbra);
    }
    let t = class(&exact(s, mesh, f, p));
    if side == 0 {
        return match t {
            Shade::Lit => Ok(Shade::Penumbra),
            Shade::Umbra => Ok(Shade::Umbra),
            Shade::Penumbra => Err(2),
        };
    }
    if t != Shade::Penumbra {
        let light: Vec<[f64; 3]> = s.light.vertices().iter().map(|v| v.to_array()).collect();
        let near = oracle::near_light_boundary(mesh, &light, &p.to_array(), &[f.0], eps).expect("valid inputs");
        return if near { Err(0) } else { Ok(t) };
    }
    if class_changes(s, mesh, f, p, PERTURB_EPS * eps, t) {
        return Err(1);
    }
    Ok(t)
}

fn judge(s: &SoftScene) -> Tally {
    let eps = s.scene.default_eps();
    let r = run(s);
    assert!(
        check_soft_graph(&s.scene, &r.graph).is_empty(),
        "{}: invariant violations {:?}",
        s.name,
        check_soft_graph(&s.scene, &r.graph)
    );
    let mesh = common::mesh_of(&s.scene);
    let mut rng = Rng(0x50f7_0001);
    let n = strata(&s.scene);
    let mut t = Tally::default();
    for f in s.scene.face_ids() {
        let side = light_side(&s.scene, f, &s.light);
        for (p, area) in samples(&s.scene, f, n, &mut rng) {
            t.samples += 1;
            let truth = match truth_at(s, &mesh, f, p, side, eps) {
                Ok(truth) => truth,
                Err(0) => {
                    t.excluded_boundary += 1;
                    continue;
                }
                Err(1) => {
                    t.excluded_near += 1;
                    continue;
                }
                Err(_) => {
                    t.excluded_straddle += 1;
                    continue;
                }
            };
            t.judged += 1;
            t.area += area;
            t.by_truth[truth as usize] += 1;
            let got = r.shade_at(f, p);
            if got != Some(truth) {
                t.mismatched_area += area;
                let x = exact(s, &mesh, f, p).to_f64();
                t.mismatches.push(format!(
                    "{}: f{} at {p}: mesh {got:?}, exact {truth:?} (fraction {x:.6}); {} leaking region(s)",
                    s.name, f.0, r.leaking_regions
                ));
            }
        }
    }
    t
}

fn report(s: &SoftScene, t: &Tally) {
    println!(
        "{:20} samples {:4} judged {:4} (lit {}, penumbra {}, umbra {}) excluded: near the light's boundary {}, \
         near a boundary {}, straddling {}; mismatches {} ({:.2}% of the judged area)",
        s.name,
        t.samples,
        t.judged,
        t.by_truth[0],
        t.by_truth[1],
        t.by_truth[2],
        t.excluded_boundary,
        t.excluded_near,
        t.excluded_straddle,
        t.mismatches.len(),
        100.0 * t.mismatched_area / t.area.max(f64::MIN_POSITIVE)
    );
    for m in t.mismatches.iter().take(10) {
        println!("  {m}");
    }
}

#[test]
fn single_occluders_agree_with_the_exact_fraction() {
    for s in [plate(), floating_box(), tilted_triangle()] {
        let t = judge(&s);
        report(&s, &t);
        assert!(t.samples >= MIN_SAMPLES_PER_SCENE, "{}: a few hundred samples", s.name);
        assert!(
            t.by_truth.iter().all(|&c| c > 0),
            "{}: lit, penumbra and umbra points are all judged: {:?}",
            s.name,
            t.by_truth
        );
        assert!(t.mismatches.is_empty(), "{}: {} mismatches", s.name, t.mismatches.len());
    }
}

#[test]
fn several_occluders_report_the_mismatched_area() {
    for s in [two_plates(), cornell()] {
        assert!(!s.single);
        let t = judge(&s);
        report(&s, &t);
        assert!(t.judged * 2 >= t.samples, "{}: most points are judged", s.name);
        assert!(
            t.by_truth.iter().all(|&c| c > 0),
            "{}: all three classes occur: {:?}",
            s.name,
            t.by_truth
        );
    }
}
