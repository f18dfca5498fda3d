//! The ESLs with a generator on a point or directional light (§3.4, §6.3), enumerated
//! by brute force over the scene's vertices and edge pairs and validated by casting
//! (§5.1). This is the reference enumeration for small scenes; the shadow pipeline
//! restricts it to silhouette elements (fig. 6.4).

use glam::DVec3;

use super::esl_types::{EslKind, Generator, Stabbing};
use super::esl_vee::{dee, vee};
use crate::casting::{CastMode, EslCast, HitSource, cast_esl};
use crate::kernel::Kernel;
use crate::lines::Line;
use crate::scene::{EdgeId, FaceId, Scene, VertexId, newell_normal, polygon_distance};

/// A light that a skeleton is computed for.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Light {
    /// A point light at this position.
    Point(DVec3),
    /// A directional light: parallel rays travelling along this direction.
    Directional(DVec3),
}

/// A validated extremal stabbing line.
#[derive(Clone, Debug, PartialEq)]
pub struct Esl {
    /// Its catalogue type.
    pub kind: EslKind,
    /// Its native generators, sorted.
    pub generators: Vec<Generator>,
    /// Which root, when one generator set gives two lines (0 otherwise).
    pub root: u8,
    /// The line, from the light's side.
    pub line: Line,
    /// What casting it found.
    pub cast: EslCast,
}

/// The source of the rays of a directional light: the line through `p` with
/// direction `d` starts this far before `p`, in scene diagonals, outside the scene.
const DIRECTIONAL_SOURCE_DIAGONALS: f64 = 2.0;

impl Light {
    /// The ray of this light that reaches `p`: from the point light, or, for a
    /// directional light, from the point `p − 2^m d`, with `2^m` the smallest power of
    /// two putting it at least `DIRECTIONAL_SOURCE_DIAGONALS` scene sizes before `p`
    /// (outside the scene; the size is the larger of the diagonal and the largest
    /// coordinate, so that the rounding of the source point stays relative to the
    /// offset and the direction is exact to about one ulp). The offset is a power-of-two multiple of `d`, so the
    /// construction commutes exactly with axis permutations, sign flips and
    /// power-of-two scalings of the scene and the light.
    #[must_use]
    pub fn ray_to(self, scene: &Scene, p: DVec3) -> Line {
        match self {
            Light::Point(l) => Line::new(l, p),
            Light::Directional(d) => {
                let (lo, hi) = scene.bbox();
                let size = scene.diagonal().max(lo.abs().max(hi.abs()).max_element());
                let reach = DIRECTIONAL_SOURCE_DIAGONALS * size.max(f64::MIN_POSITIVE);
                let m = d.abs().max_element();
                if !(m > 0.0 && m.is_finite()) {
                    return Line::new(p, p);
                }
                let scale = 2f64.powi((reach / m).log2().ceil().clamp(-1000.0, 1000.0) as i32);
                Line::new(p - d * scale, p)
            }
        }
    }

    /// The faces that support this light (§6.4): for a point light, those whose
    /// polygon lies within ε of it (a lamp set on a ceiling). They do not occlude it:
    /// every ray from the light would otherwise start on them, as for an area light in
    /// its ceiling ([`support_faces`](crate::support_faces)). None for a directional
    /// light. Increasing.
    #[must_use]
    pub fn support_faces(self, scene: &Scene, eps: f64) -> Vec<FaceId> {
        let Light::Point(l) = self else {
            return Vec::new();
        };
        let near_box = |f: FaceId| {
            let (lo, hi) = scene
                .face_points(f)
                .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p), hi.max(p))
                });
            (l.cmpge(lo - eps) & l.cmple(hi + eps)).all()
        };
        scene
            .face_ids()
            .filter(|&f| near_box(f))
            .filter(|&f| {
                let pts: Vec<DVec3> = scene.face_points(f).collect();
                polygon_distance(&pts, newell_normal(&pts), l) <= eps
            })
            .collect()
    }
}

/// Every SV (DV) and SEE (DEE) candidate of the scene, cast, keeping the valid ones,
/// in a deterministic order (vertices, then edge pairs by id).
pub fn light_esls<K, H>(k: &K, scene: &Scene, hits: &H, light: Light, eps: f64) -> Vec<Esl>
where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let (kv, kee) = match light {
        Light::Point(_) => (EslKind::SV, EslKind::SEE),
        Light::Directional(_) => (EslKind::DV, EslKind::DEE),
    };
    let mut out = Vec::new();
    for v in (0..scene.vertex_count() as u32).map(VertexId) {
        let line = light.ray_to(scene, scene.vertex(v));
        if line.is_valid() {
            push_if_valid(k, scene, hits, &mut out, (kv, vec![Generator::Vertex(v)], 0, line), eps);
        }
    }
    let m = scene.edge_count() as u32;
    for i in 0..m {
        for j in i + 1..m {
            let (e1, e2) = (scene.edge_points(EdgeId(i)), scene.edge_points(EdgeId(j)));
            let lines = match light {
                Light::Point(l) => vee(k, l, e1, e2, eps),
                Light::Directional(d) => dee(k, d, e1, e2, eps),
            };
            let Stabbing::Lines(lines) = lines else { continue };
            for (root, line) in lines.into_iter().enumerate() {
                let line = light.ray_to(scene, line.through);
                let gens = vec![Generator::Edge(EdgeId(i)), Generator::Edge(EdgeId(j))];
                push_if_valid(k, scene, hits, &mut out, (kee, gens, root as u8, line), eps);
            }
        }
    }
    out
}

fn push_if_valid<K, H>(
    k: &K,
    scene: &Scene,
    hits: &H,
    out: &mut Vec<Esl>,
    (kind, generators, root, line): (EslKind, Vec<Generator>, u8, Line),
    eps: f64,
) where
    K: Kernel + ?Sized,
    H: HitSource + ?Sized,
{
    let cast = cast_esl(k, scene, hits, line, &generators, eps, CastMode::Epsilon);
    if cast.valid {
        out.push(Esl {
            kind,
            generators,
            root,
            line,
            cast,
        });
    }
}
