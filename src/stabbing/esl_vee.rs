//! VEE (and SEE, a point light as the vertex) and DEE (§3.2, fig. 3.3).

use glam::DVec3;

use super::esl_types::{Degeneracy, Stabbing};
use crate::kernel::Kernel;
use crate::lines::{Line, dot_canonical, normalize_canonical};

/// VEE: the line through `v` meeting the segments `e1` and `e2`, as the intersection of
/// the planes `(v, e1)` and `(v, e2)` (fig. 3.3). The line keeps `v` exactly as its
/// origin; the second point is rounded once. It is reported when it passes within ε
/// of both segments (the on-edge test of fig. 3.4, in its ε form).
///
/// Planes through `v` are undefined when `v` is collinear with an edge
/// ([`Degeneracy::PointOnLine`]) and coincide when `v` and both edges are coplanar
/// ([`Degeneracy::Coplanar`]): both decided exactly by the kernel.
#[must_use]
pub fn vee<K: Kernel + ?Sized>(k: &K, v: DVec3, e1: [DVec3; 2], e2: [DVec3; 2], eps: f64) -> Stabbing {
    if k.collinear(v, e1[0], e1[1]) || k.collinear(v, e2[0], e2[1]) {
        return Stabbing::Degenerate(Degeneracy::PointOnLine);
    }
    let coplanar = k.orient3d(v, e1[0], e1[1], e2[0]) == crate::kernel::Sign::Zero
        && k.orient3d(v, e1[0], e1[1], e2[1]) == crate::kernel::Sign::Zero;
    if coplanar {
        return Stabbing::Degenerate(Degeneracy::Coplanar);
    }
    let n1 = (e1[0] - v).cross(e1[1] - v);
    let n2 = (e2[0] - v).cross(e2[1] - v);
    let u = n1.cross(n2);
    // Cross products commute exactly with axis permutations and sign flips (each
    // component is the same two products of the mapped components, the difference
    // negated when the map reverses orientation);
    // the sums of the norm and of the reach are taken in canonical order, so that the
    // line of an exactly symmetric scene is the exact image of this one.
    let Some(dir) = normalize_canonical(u) else {
        return Stabbing::Lines(Vec::new());
    };
    // The second point at the distance of the farther edge, so that both generators
    // lie between or near the two defining points.
    let reach = [e1[0], e1[1], e2[0], e2[1]]
        .iter()
        .map(|p| dot_canonical(*p - v, dir))
        .fold(0.0, |m: f64, t| if t.abs() > m.abs() { t } else { m });
    let reach = if reach == 0.0 { 1.0 } else { reach };
    let line = Line::new(v, v + reach * dir);
    finish(k, line, &[e1, e2], eps)
}

/// DEE: the line of direction `d` meeting the segments `e1` and `e2` (a directional
/// light's SEE): the point of `e1` whose line of direction `d` meets `e2`'s supporting
/// line, `t = −det(a1 − a2, b2 − a2, d) / det(b1 − a1, b2 − a2, d)`.
#[must_use]
pub fn dee<K: Kernel + ?Sized>(k: &K, d: DVec3, e1: [DVec3; 2], e2: [DVec3; 2], eps: f64) -> Stabbing {
    let (w1, w2) = (e1[1] - e1[0], e2[1] - e2[0]);
    // Sums in canonical order, as in `vee`: the same line in an exactly symmetric frame.
    let den = dot_canonical(w1.cross(w2), d);
    if den == 0.0 || !den.is_finite() {
        return Stabbing::Degenerate(Degeneracy::Coplanar);
    }
    let t = -dot_canonical((e1[0] - e2[0]).cross(w2), d) / den;
    let p = e1[0] + t * w1;
    finish(k, Line::new(p, p + d), &[e1, e2], eps)
}

fn finish<K: Kernel + ?Sized>(k: &K, line: Line, edges: &[[DVec3; 2]], eps: f64) -> Stabbing {
    let meets = line.is_valid() && edges.iter().all(|e| k.edge_hit(e[0], e[1], line, eps));
    Stabbing::Lines(if meets { vec![line] } else { Vec::new() })
}
