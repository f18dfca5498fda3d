//! The faces that support a point light (§6.4): those whose polygon lies within ε of
//! it, exactly. They do not occlude the light (every ray from it would otherwise start
//! on them), so the casts from the light skip them ([`segment_blocked_from_light`]).

use rug::Rational;

use crate::cast_walk::segment_blocked_skipping;
use crate::error::OracleError;
use crate::exact_number::{P3, V3, cross, dot, eps_squared, newell, point, point_segment_dist2, sub};
use crate::mesh::{ExactMesh, Mesh};

/// The faces whose polygon is within ε of `p` (squared distance at most ε², exactly),
/// increasing.
pub fn light_support_faces(mesh: &Mesh, p: P3, eps: f64) -> Result<Vec<u32>, OracleError> {
    let em = ExactMesh::new(mesh)?;
    let (p, eps2) = (point(p)?, eps_squared(eps)?);
    Ok(em
        .faces()
        .filter(|(_, cycle)| polygon_dist2(&em.face_points(cycle), &p) <= eps2)
        .map(|(f, _)| f)
        .collect())
}

/// The exact lit test of [`segment_blocked`](crate::segment_blocked) for a segment from a
/// point light at `light` to `to`, the faces supporting the light
/// ([`light_support_faces`]) skipped.
pub fn segment_blocked_from_light(mesh: &Mesh, light: P3, to: P3, eps: f64) -> Result<bool, OracleError> {
    let skip = light_support_faces(mesh, light, eps)?;
    segment_blocked_skipping(mesh, light, to, eps, &skip)
}

/// The squared distance from `p` to the polygon `pts`: to its plane (Newell normal)
/// where `p` projects inside every side, else to its nearest side.
fn polygon_dist2(pts: &[&V3], p: &V3) -> Rational {
    let n = newell(pts);
    let n2 = dot(&n, &n);
    let count = pts.len();
    let side = |i: usize| (pts[i], pts[(i + 1) % count]);
    let inside = n2 > 0
        && (0..count).all(|i| {
            let (a, b) = side(i);
            dot(&cross(&sub(b, a), &n), &sub(p, a)) <= 0
        });
    if inside {
        let h = dot(&n, &sub(p, pts[0]));
        return Rational::from(&h * &h) / n2;
    }
    (0..count)
        .map(|i| {
            let (a, b) = side(i);
            point_segment_dist2(p, a, b)
        })
        .min()
        .unwrap_or_else(|| Rational::from(0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ceiling_with_lamp() -> Mesh {
        Mesh {
            vertices: vec![
                [0.0, 1.0, 0.0],
                [4.0, 1.0, 0.0],
                [4.0, 1.0, 4.0],
                [0.0, 1.0, 4.0],
                [0.0, 0.0, 0.0],
                [4.0, 0.0, 0.0],
                [4.0, 0.0, 4.0],
            ],
            faces: vec![vec![0, 3, 2, 1], vec![4, 5, 6]],
        }
    }

    #[test]
    fn a_light_within_eps_of_a_face_is_supported_by_it_only() {
        let m = ceiling_with_lamp();
        assert_eq!(light_support_faces(&m, [2.0, 0.75, 2.0], 0.25).unwrap(), vec![0]);
        assert_eq!(
            light_support_faces(&m, [2.0, 0.75, 2.0], 0.2499).unwrap(),
            Vec::<u32>::new()
        );
        // Off the polygon: the distance is to its nearest side.
        assert_eq!(light_support_faces(&m, [4.3, 1.0, 2.0], 0.3).unwrap(), vec![0]);
        assert_eq!(
            light_support_faces(&m, [4.3, 1.0, 2.0], 0.29).unwrap(),
            Vec::<u32>::new()
        );
    }

    #[test]
    fn the_supporting_ceiling_does_not_block_the_floor() {
        let m = ceiling_with_lamp();
        let (light, floor) = ([2.0, 0.99, 2.0], [3.0, 0.0, 1.0]);
        assert!(
            crate::segment_blocked(&m, light, floor, 0.05).unwrap(),
            "the ceiling blocks the plain cast"
        );
        assert!(!segment_blocked_from_light(&m, light, floor, 0.05).unwrap());
        // A light farther than ε from the ceiling is blocked by nothing either way.
        assert!(!crate::segment_blocked(&m, [2.0, 0.9, 2.0], floor, 0.05).unwrap());
    }
}
