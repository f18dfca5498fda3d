//! Closed polyhedra and fans of faces around a vertex, in coarse integer coordinates.
//! Fans are the neighbourhood of the vertex block/generate test (§4.2, fig. 4.7–4.8);
//! flipped faces give the inconsistent normal orientation of fig. 4.9a; flat fans make
//! every face coplanar (the planar hit of fig. 4.5).

use crate::draft::Draft;
use crate::frame::{Placed, plan};
use crate::lattice::I3;
use crate::types::SceneDesc;
use proptest::prelude::*;
use std::f64::consts::TAU;

/// Number of kinds of closed polyhedra.
pub(crate) const POLYHEDRON_KINDS: usize = 5;
/// Half-size of the polyhedra, in coarse units.
pub const POLY_RADIUS: i64 = 128;
/// Fewest and most sides of a fan, prism or sphere band.
pub const FAN_SIDES: std::ops::RangeInclusive<usize> = 3..=12;
/// Fewest and most latitude bands of a tessellated sphere.
pub const SPHERE_BANDS: std::ops::RangeInclusive<usize> = 2..=6;
/// Radius of a fan's ring, in coarse units.
pub const FAN_RADIUS: i64 = 256;
/// Apex heights of fans, flat (all faces coplanar) first.
pub const FAN_HEIGHTS: [i64; 5] = [0, 1, 16, 256, 1024];
/// Largest vertical wave of a fan's ring (a saddle vertex when non-zero).
pub const FAN_WAVE: i64 = 64;
/// Most faces of a fan flipped in winding.
pub const MAX_FLIPPED: usize = 3;

/// The ring point `k` of `n` at radius `radius`, rounded to integers.
fn ring_point(k: usize, n: usize, radius: i64, z: i64) -> I3 {
    let angle = TAU * k as f64 / n as f64;
    let r = radius as f64;
    [(r * angle.cos()).round() as i64, (r * angle.sin()).round() as i64, z]
}

/// A regular tetrahedron (alternate corners of a cube).
pub(crate) fn tetrahedron(s: i64) -> Draft {
    let v: [I3; 4] = [[s, s, s], [s, -s, -s], [-s, s, -s], [-s, -s, s]];
    let mut d = Draft {
        vertices: v.to_vec(),
        faces: vec![vec![0, 1, 2], vec![0, 3, 1], vec![0, 2, 3], vec![1, 3, 2]],
    };
    d.orient_outward([0, 0, 0]);
    d
}

/// An axis-aligned cube `[lo, hi]³` as six quads.
pub(crate) fn cuboid(lo: I3, hi: I3) -> Draft {
    let corner = |k: usize| {
        [
            if k & 1 == 0 { lo[0] } else { hi[0] },
            if k & 2 == 0 { lo[1] } else { hi[1] },
            if k & 4 == 0 { lo[2] } else { hi[2] },
        ]
    };
    let faces = vec![
        vec![0, 2, 3, 1],
        vec![4, 5, 7, 6],
        vec![0, 1, 5, 4],
        vec![2, 6, 7, 3],
        vec![0, 4, 6, 2],
        vec![1, 3, 7, 5],
    ];
    let mut d = Draft {
        vertices: (0..8).map(corner).collect(),
        faces,
    };
    let centre = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2);
    d.orient_outward(centre);
    d
}

/// A regular octahedron.
pub(crate) fn octahedron(s: i64) -> Draft {
    let v: Vec<I3> = vec![[s, 0, 0], [-s, 0, 0], [0, s, 0], [0, -s, 0], [0, 0, s], [0, 0, -s]];
    let mut faces = Vec::new();
    for x in [0u32, 1] {
        for y in [2u32, 3] {
            for z in [4u32, 5] {
                faces.push(vec![x, y, z]);
            }
        }
    }
    let mut d = Draft { vertices: v, faces };
    d.orient_outward([0, 0, 0]);
    d
}

/// A prism over a regular `n`-gon: two `n`-gon caps and `n` rectangles.
pub(crate) fn prism(n: usize, radius: i64, half_height: i64) -> Draft {
    let mut d = Draft::default();
    for z in [-half_height, half_height] {
        for k in 0..n {
            d.vertex(ring_point(k, n, radius, z));
        }
    }
    let n32 = n as u32;
    d.faces.push((0..n32).collect());
    d.faces.push((n32..2 * n32).collect());
    for k in 0..n32 {
        let k1 = (k + 1) % n32;
        d.faces.push(vec![k, k1, k1 + n32, k + n32]);
    }
    d.orient_outward([0, 0, 0]);
    d
}

/// A latitude–longitude sphere of triangles (`bands` latitude bands, `n` meridians).
pub(crate) fn sphere(n: usize, bands: usize, radius: i64) -> Draft {
    let mut d = Draft::default();
    let south = d.vertex([0, 0, -radius]);
    let mut rings = Vec::new();
    for b in 1..bands {
        let phi = std::f64::consts::PI * b as f64 / bands as f64;
        let (r, z) = (radius as f64 * phi.sin(), -radius as f64 * phi.cos());
        let ring: Vec<u32> = (0..n)
            .map(|k| d.vertex(ring_point(k, n, r.round() as i64, z.round() as i64)))
            .collect();
        rings.push(ring);
    }
    let north = d.vertex([0, 0, radius]);
    for k in 0..n {
        let k1 = (k + 1) % n;
        d.faces.push(vec![south, rings[0][k1], rings[0][k]]);
        for w in rings.windows(2) {
            d.faces.push(vec![w[0][k], w[0][k1], w[1][k1]]);
            d.faces.push(vec![w[0][k], w[1][k1], w[1][k]]);
        }
        let last = &rings[rings.len() - 1];
        d.faces.push(vec![north, last[k], last[k1]]);
    }
    d.orient_outward([0, 0, 0]);
    d
}

/// The closed polyhedra: tetrahedron, cube, octahedron, prism, sphere.
pub(crate) fn polyhedron_draft(kind: usize, n: usize, bands: usize) -> Draft {
    let s = POLY_RADIUS;
    match kind % POLYHEDRON_KINDS {
        0 => tetrahedron(s),
        1 => cuboid([-s; 3], [s; 3]),
        2 => octahedron(s),
        3 => prism(n, s, s / 2),
        _ => sphere(n, bands, s),
    }
}

/// A fan of triangles around the apex (vertex 0) over a ring of `n` points: closed
/// when `open` is 0, else missing `open` faces; the ring is waved up and down by
/// `wave` (a saddle vertex); faces listed in `flipped` have reversed winding.
pub(crate) fn fan_draft(n: usize, height: i64, open: usize, wave: i64, flipped: &[usize]) -> Draft {
    let mut d = Draft::default();
    d.vertex([0, 0, height]);
    for k in 0..n {
        let z = if k % 2 == 0 { wave } else { -wave };
        d.vertex(ring_point(k, n, FAN_RADIUS, z));
    }
    let faces = n - open.min(n - 1);
    for k in 0..faces {
        d.faces.push(vec![0, 1 + k as u32, 1 + ((k + 1) % n) as u32]);
    }
    for &f in flipped {
        d.flip_face(f % faces);
    }
    d
}

/// A closed polyhedron (tetrahedron, cube as six quads, octahedron, prism over an
/// `n`-gon, latitude–longitude sphere), faces counter-clockwise seen from outside,
/// placed by an exact symmetry. Shrinks to the tetrahedron.
pub fn closed_polyhedron() -> impl Strategy<Value = SceneDesc> {
    (plan(), 0..POLYHEDRON_KINDS, FAN_SIDES, SPHERE_BANDS).prop_map(|(plan, kind, n, bands)| {
        let d = polyhedron_draft(kind, n, bands);
        Placed::new(&plan, &d.vertices).scene(&d)
    })
}

/// The parameters of a fan: sides, apex height, missing faces, ring wave, flipped
/// faces; shrinks to a closed flat triangle fan with nothing flipped.
pub(crate) fn fan_params() -> impl Strategy<Value = (usize, i64, usize, i64, Vec<usize>)> {
    (
        FAN_SIDES,
        proptest::sample::select(FAN_HEIGHTS.to_vec()),
        0..FAN_SIDES.end() - 1,
        0..=FAN_WAVE,
        proptest::collection::vec(0..*FAN_SIDES.end(), 0..=MAX_FLIPPED),
    )
}

/// A fan of 3 to 12 triangles around vertex 0: closed (the tip of a pyramid or cone,
/// flat when its height is 0) or open, its ring optionally waved into a saddle, a few
/// faces optionally flipped (fig. 4.7–4.9a). Vertex 0 is the apex.
pub fn vertex_fan() -> impl Strategy<Value = SceneDesc> {
    (plan(), fan_params()).prop_map(|(plan, (n, h, open, wave, flipped))| {
        let d = fan_draft(n, h, open, wave, &flipped);
        Placed::new(&plan, &d.vertices).scene(&d)
    })
}

/// A coarse draft shifted to units, aimed at its face 0 (first vertex, first edge,
/// plane).
fn built_from(plan: &crate::frame::Plan, coarse: &Draft, family: &'static str) -> crate::draft::Built {
    let bits = plan.coarse_shift(&coarse.vertices);
    let d = coarse.shifted(bits);
    let f = d.face_points(0);
    let (p0, p1, p2) = (f[0], f[1 % f.len()], f[2 % f.len()]);
    let target = crate::draft::Built::target_with(p0, (p0, p1), Some([p0, p1, p2]), &d);
    crate::draft::Built {
        plan: plan.clone(),
        draft: d,
        target,
        family,
        vertex_ulps: None,
    }
}

/// A fan aimed at its apex (vertex 0 is the first vertex of face 0).
pub(crate) fn build_fan(plan: &crate::frame::Plan, p: &(usize, i64, usize, i64, Vec<usize>)) -> crate::draft::Built {
    // Flipped faces keep their first vertex first, so face 0 still starts at the apex.
    let coarse = fan_draft(p.0, p.1, p.2, p.3, &p.4);
    built_from(plan, &coarse, "fan")
}

/// A closed polyhedron aimed at the first vertex, edge and plane of its face 0.
pub(crate) fn build_polyhedron(plan: &crate::frame::Plan, kind: usize, n: usize, bands: usize) -> crate::draft::Built {
    built_from(plan, &polyhedron_draft(kind, n, bands), "polyhedron")
}
