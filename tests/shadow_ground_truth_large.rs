//! Ground truth on a real scene (design.md "Ground truth"): the Stanford bunny standing
//! on a floor, point light above. Sample points on random light-facing faces and on the
//! floor are judged by the oracle's exact ε-casting of their segment to the light, run
//! on the faces near that segment's line only (every face whose box, grown by 2ε, the
//! half-line from the light meets: the others are farther than ε and cannot take part
//! in the walk). A point is excluded when the segment passes within ε(1+η) of an edge
//! or a vertex, as in `shadow_ground_truth`. Each mismatch is classified by cause
//! ([`Cause`]) and the counts are printed with it. Slow (a release build takes about a
//! minute): `cargo test --release --test shadow_ground_truth_large -- --ignored --nocapture`.

mod common;

use common::Rng;
use common::shadow::run;
use epsvis::{
    FaceId, Light, LoadOptions, Scene, Shade, ShadowRun, Violation, check_graph, face_plane, faces_away,
    generator_name, light_above, line_plane, with_floor,
};
use epsvis_oracle as oracle;
use glam::DVec3;

/// Random light-facing faces sampled, one point each.
const FACE_SAMPLES: usize = 400;

/// Points on the floor (the last face), at random.
const FLOOR_SAMPLES: usize = 200;

/// The faces near the half-line from `o` through `p` (boxes grown by `grow`), their
/// vertices renumbered: the oracle's mesh and the same as a scene.
fn near_mesh(scene: &Scene, o: DVec3, p: DVec3, grow: f64) -> Option<(oracle::Mesh, Scene)> {
    let d = p - o;
    let mut ids: Vec<u32> = Vec::new();
    let mut faces: Vec<Vec<u32>> = Vec::new();
    for f in scene.face_ids() {
        let pts: Vec<DVec3> = scene.face_points(f).collect();
        let lo = pts.iter().fold(DVec3::INFINITY, |a, b| a.min(*b)) - DVec3::splat(grow);
        let hi = pts.iter().fold(DVec3::NEG_INFINITY, |a, b| a.max(*b)) + DVec3::splat(grow);
        if !half_line_meets_box(o, d, lo, hi) {
            continue;
        }
        let face = scene
            .face(f)
            .iter()
            .map(|v| match ids.iter().position(|w| *w == v.0) {
                Some(i) => i as u32,
                None => {
                    ids.push(v.0);
                    (ids.len() - 1) as u32
                }
            })
            .collect();
        faces.push(face);
    }
    let vertices: Vec<[f64; 3]> = ids.iter().map(|&v| scene.vertices()[v as usize].to_array()).collect();
    let sub = Scene::from_faces(vertices.iter().map(|p| DVec3::from_array(*p)).collect(), faces.clone()).ok()?;
    Some((oracle::Mesh { vertices, faces }, sub))
}

/// Slab test of the half-line `o + t d`, `t ≥ 0`, against a box.
fn half_line_meets_box(o: DVec3, d: DVec3, lo: DVec3, hi: DVec3) -> bool {
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    for a in 0..3 {
        if d[a] == 0.0 {
            if o[a] < lo[a] || o[a] > hi[a] {
                return false;
            }
            continue;
        }
        let (u, v) = ((lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]);
        t0 = t0.max(u.min(v));
        t1 = t1.min(u.max(v));
    }
    t0 <= t1
}

fn point_on(scene: &Scene, f: FaceId, rng: &mut Rng) -> DVec3 {
    let pts: Vec<DVec3> = scene.face_points(f).collect();
    let i = 1 + (rng.next_u64() as usize) % (pts.len() - 2);
    let (mut u, mut v) = (0.5 + 0.5 * rng.unit(), 0.5 + 0.5 * rng.unit());
    if u + v > 1.0 {
        (u, v) = (1.0 - u, 1.0 - v);
    }
    pts[0] + (pts[i] - pts[0]) * u + (pts[i + 1] - pts[0]) * v
}

/// Triangles of a mismatched point's region whose incenters the oracle judges, to tell
/// whether the region holds both shades.
const REGION_PROBES: usize = 16;

/// The oracle's verdict at a point of the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Verdict {
    /// Its segment to the light passes within ε(1+η) of an edge or a vertex.
    Excluded,
    /// The exact ε-casting's shade.
    Judged(Shade),
}

/// The oracle's verdict at `p` (`None` when the faces near its segment make no scene).
fn oracle_verdict(scene: &Scene, light: Light, p: DVec3, eps: f64) -> Option<Verdict> {
    let o = light.ray_to(scene, p).origin;
    let (mesh, sub) = near_mesh(scene, o, p, 2.0 * eps)?;
    if common::shadow::near_feature(&sub, o, p, eps) {
        return Some(Verdict::Excluded);
    }
    let blocked = match light {
        Light::Point(l) => oracle::segment_blocked_from_light(&mesh, l.to_array(), p.to_array(), eps),
        Light::Directional(_) => oracle::segment_blocked(&mesh, o.to_array(), p.to_array(), eps),
    }
    .expect("finite");
    Some(Verdict::Judged(if blocked { Shade::Umbra } else { Shade::Lit }))
}

/// Why the engine's shade at a judged point differs from the oracle's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Cause {
    /// The face turns away from the light for the engine (umbra by orientation).
    FacesAway,
    /// The point's region is one of the run's leaking regions (its probes disagree),
    /// or a part of one (`ShadowRun::leaking`): it lies around a gap in the
    /// boundaries, where a triangle straddling the missing boundary has one shade.
    LeakingRegion,
    /// The region is shaded from a sample point in the ε-band of a boundary (the
    /// oracle excludes it), where either shade is admissible.
    SampleInBand,
    /// The region's sample is clear but the engine's shade there is not the oracle's
    /// (a blocker or receiver decided differently).
    SampleShade,
    /// The region's sample agrees with the oracle and the region is not flagged, yet
    /// the oracle finds the other shade in it: a boundary missing or misplaced where
    /// the probes did not look.
    UnflaggedGap,
}

/// A mismatch with what explains it.
struct Mismatch {
    face: FaceId,
    point: DVec3,
    got: Option<Shade>,
    truth: Shade,
    region: Option<usize>,
    cause: Cause,
    /// The oracle at the region's triangles: (lit, umbra, excluded).
    region_truth: [usize; 3],
    /// The nearest open arc end on the face: its node and distance.
    open_end: Option<(String, f64)>,
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (f, p, got, truth) = (self.face.0, self.point, self.got, self.truth);
        write!(out, "f{f} at {p}: mesh {got:?}, oracle {truth:?}; {:?}", self.cause)?;
        let [lit, umbra, excluded] = self.region_truth;
        if let Some(r) = self.region {
            write!(
                out,
                ", region {r} (oracle at its triangles: {lit} lit, {umbra} umbra, {excluded} excluded)"
            )?;
        }
        match &self.open_end {
            Some((node, d)) => write!(out, ", nearest open end {node} at {d:.4}"),
            None => write!(out, ", no open end on the face"),
        }
    }
}

/// The node of each open arc end on face `f`, named by its key, and its point there.
fn open_ends_on(scene: &Scene, run: &ShadowRun, open: &[Violation], f: FaceId) -> Vec<(String, DVec3)> {
    open.iter()
        .filter_map(|v| match *v {
            Violation::OpenEnd { node, face, .. } if face == f => run.graph.nodes.get(node),
            _ => None,
        })
        .filter_map(|n| {
            let gens: Vec<String> = n.generators.iter().map(|g| generator_name(*g)).collect();
            let crossing = if n.crossing { " crossing" } else { "" };
            let at = line_plane(n.line, face_plane(scene, f)).or(n.receiver_point)?;
            Some((format!("{:?}({}){crossing}", n.kind, gens.join(" ")), at))
        })
        .collect()
}

/// The oracle's verdicts at up to [`REGION_PROBES`] triangles of region `r` of face
/// `f` (their incenters, spread over the region), as (lit, umbra, excluded).
fn region_truth(scene: &Scene, run: &ShadowRun, light: Light, (f, r): (FaceId, usize), eps: f64) -> [usize; 3] {
    let m = &run.meshes[f.index()];
    let members: Vec<usize> = (0..m.triangles.len())
        .filter(|&t| m.triangle_region[t] as usize == r)
        .collect();
    let n = members.len().min(REGION_PROBES);
    let mut counts = [0; 3];
    for i in 0..n {
        let [a, b, c] = m.triangles[members[i * members.len() / n]].map(|v| m.vertices[v as usize]);
        let (la, lb, lc) = ((b - c).length(), (c - a).length(), (a - b).length());
        let p = (a * la + b * lb + c * lc) / (la + lb + lc).max(f64::MIN_POSITIVE);
        match oracle_verdict(scene, light, p, eps) {
            Some(Verdict::Judged(Shade::Lit)) => counts[0] += 1,
            Some(Verdict::Judged(_)) => counts[1] += 1,
            _ => counts[2] += 1,
        }
    }
    counts
}

/// What explains the engine's shade `got` at the point of region `r` of face `f`.
fn cause_of(scene: &Scene, run: &ShadowRun, light: Light, (f, r): (FaceId, Option<usize>), eps: f64) -> Cause {
    if faces_away(scene, f, light, eps) {
        return Cause::FacesAway;
    }
    let Some(r) = r else {
        return Cause::UnflaggedGap;
    };
    if run.leaking[f.index()].binary_search(&(r as u32)).is_ok() {
        return Cause::LeakingRegion;
    }
    let sample = run.meshes[f.index()].regions[r].sample;
    match oracle_verdict(scene, light, sample, eps) {
        Some(Verdict::Judged(s)) if Some(s) == run.shades[f.index()].get(r).copied() => Cause::UnflaggedGap,
        Some(Verdict::Judged(_)) => Cause::SampleShade,
        _ => Cause::SampleInBand,
    }
}

/// Classifies the engine's mismatch at `p` of face `f` (oracle: `truth`).
fn classify(
    scene: &Scene,
    run: &ShadowRun,
    light: Light,
    open: &[Violation],
    (f, p, truth): (FaceId, DVec3, Shade),
) -> Mismatch {
    let eps = run.graph.eps;
    let region = run.region_at(f, p);
    let open_end = open_ends_on(scene, run, open, f)
        .into_iter()
        .map(|(node, at)| (node, at.distance(p)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    Mismatch {
        face: f,
        point: p,
        got: run.shade_at(f, p),
        truth,
        region,
        cause: cause_of(scene, run, light, (f, region), eps),
        region_truth: region.map_or([0; 3], |r| region_truth(scene, run, light, (f, r), eps)),
        open_end,
    }
}

/// The mismatches counted by cause, and the distinct (face, region) pairs they fall in.
fn summary(mismatches: &[Mismatch]) -> String {
    let mut causes: std::collections::BTreeMap<Cause, usize> = std::collections::BTreeMap::new();
    for m in mismatches {
        *causes.entry(m.cause).or_default() += 1;
    }
    let mut regions: Vec<(u32, Option<usize>)> = mismatches.iter().map(|m| (m.face.0, m.region)).collect();
    regions.sort_unstable();
    regions.dedup();
    let counts: Vec<String> = causes.iter().map(|(c, n)| format!("{c:?} {n}")).collect();
    format!("by cause: {}; in {} region(s)", counts.join(", "), regions.len())
}

#[test]
#[ignore = "slow: run in release with --ignored"]
fn bunny_on_a_floor_agrees_with_exact_casting() {
    let path = common::corpus_dir().join("real/stanford-bunny.obj");
    let (bunny, _) = Scene::load_obj(&path, &LoadOptions::default()).expect("the bunny loads");
    let scene = with_floor(&bunny, 0.5).expect("a floor");
    let eps = scene.default_eps();
    let light = Light::Point(light_above(&scene));
    let shadows = run(&scene, light, eps);
    let open = check_graph(&scene, &shadows.graph);
    let floor = FaceId(scene.face_count() as u32 - 1);
    let mut rng = Rng(0x5eed_0b0b);
    let mut picks: Vec<(FaceId, DVec3)> = Vec::new();
    while picks.len() < FACE_SAMPLES {
        let f = FaceId((rng.next_u64() % (scene.face_count() as u64 - 1)) as u32);
        if !faces_away(&scene, f, light, eps) {
            picks.push((f, point_on(&scene, f, &mut rng)));
        }
    }
    picks.extend((0..FLOOR_SAMPLES).map(|_| (floor, point_on(&scene, floor, &mut rng))));
    let (mut judged, mut excluded, mut mismatches) = (0, 0, Vec::new());
    for &(f, p) in &picks {
        let truth = match oracle_verdict(&scene, light, p, eps) {
            None => continue,
            Some(Verdict::Excluded) => {
                excluded += 1;
                continue;
            }
            Some(Verdict::Judged(s)) => s,
        };
        judged += 1;
        if shadows.shade_at(f, p) != Some(truth) {
            mismatches.push(classify(&scene, &shadows, light, &open, (f, p, truth)));
        }
    }
    println!(
        "bunny on a floor: {} samples, {judged} judged, {excluded} excluded ({:.1}%), {} mismatches ({:.2}% of judged); \
         leaking regions {}, open arc ends {}",
        picks.len(),
        100.0 * excluded as f64 / picks.len() as f64,
        mismatches.len(),
        100.0 * mismatches.len() as f64 / judged.max(1) as f64,
        shadows.leaking_regions,
        open.iter().filter(|v| matches!(v, Violation::OpenEnd { .. })).count(),
    );
    if !mismatches.is_empty() {
        println!("mismatches {}", summary(&mismatches));
    }
    for m in &mismatches {
        println!("  {m}");
    }
    assert!(judged >= picks.len() / 2, "most samples are judged");
    assert!(mismatches.is_empty(), "{} mismatches with the oracle", mismatches.len());
}
