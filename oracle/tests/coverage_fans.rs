//! Definition 11: angular coverage of fans of wedges.

use epsvis_oracle::{Dir, P3, covers};

/// The rim of a regular fan of `n` wedges around `c`, in the plane spanned by
/// `u` and `v`, lifted by `h` along `axis` (a cone).
fn fan(c: P3, u: P3, v: P3, axis: P3, h: f64, n: usize) -> Vec<(P3, P3)> {
    let rim: Vec<P3> = (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            [0, 1, 2].map(|i| c[i] + t.cos() * u[i] + t.sin() * v[i] + h * axis[i])
        })
        .collect();
    (0..n).map(|k| (rim[k], rim[(k + 1) % n])).collect()
}

const Z: P3 = [0.0, 0.0, 1.0];

fn z_fan(n: usize) -> Vec<(P3, P3)> {
    fan([0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], Z, 0.3, n)
}

#[test]
fn regular_fans_cover_along_their_axis() {
    for n in [3, 4, 5, 6, 8, 13] {
        let w = z_fan(n);
        assert_eq!(covers([0.0; 3], &w, Dir::Vector(Z)), Ok(true), "n = {n}");
        assert_eq!(covers([0.0; 3], &w, Dir::Vector([0.0, 0.0, -2.0])), Ok(true));
        let reversed: Vec<(P3, P3)> = w.iter().map(|&(p, q)| (q, p)).collect();
        assert_eq!(covers([0.0; 3], &reversed, Dir::Vector(Z)), Ok(true));
    }
}

#[test]
fn oblique_fan_covers_along_its_axis_only() {
    let c = [0.5, -1.0, 2.0];
    let (axis, u, v) = ([1.0, 2.0, 2.0], [2.0, 1.0, -2.0], [2.0, -2.0, 1.0]);
    let w = fan(c, u, v, axis, -0.25, 7);
    let tip = [c[0] + 1.0, c[1] + 2.0, c[2] + 2.0];
    assert_eq!(covers(c, &w, Dir::Points(c, tip)), Ok(true));
    assert_eq!(covers(c, &w, Dir::Vector(axis)), Ok(true));
    // Seen from the side the cone projects into a sector smaller than π.
    assert_eq!(covers(c, &w, Dir::Vector(u)), Ok(false));
}

#[test]
fn removing_one_wedge_uncovers() {
    for n in [3, 4, 6, 13] {
        let mut w = z_fan(n);
        w.remove(n / 2);
        assert_eq!(covers([0.0; 3], &w, Dir::Vector(Z)), Ok(false), "n = {n}");
    }
}

#[test]
fn degenerate_wedges_cover_nothing() {
    let x: P3 = [1.0, 0.0, 0.0];
    let mx: P3 = [-1.0, 0.0, 0.0];
    let o: P3 = [0.0; 3];
    let up = Dir::Vector(Z);
    assert_eq!(covers(o, &[], up), Ok(false));
    // Half-planes exactly π wide have zero orientation.
    assert_eq!(covers(o, &[(x, mx), (mx, x)], up), Ok(false));
    // Collinear with the centre, or a point at the centre.
    assert_eq!(covers(o, &[(x, [2.0, 0.0, 5.0]), (o, x)], up), Ok(false));
    // A fan seen edge-on: every wedge projects to a segment.
    assert_eq!(covers(o, &z_fan(6), Dir::Vector([0.0, 1.0, 0.0])), Ok(false));
    // Degenerate wedges neither help nor hurt a covering fan.
    let mut w = z_fan(5);
    w.extend([(x, mx), (o, x), (x, [3.0, 0.0, 0.0])]);
    assert_eq!(covers(o, &w, up), Ok(true));
}

#[test]
fn quadrants_cover_with_shared_boundary_rays() {
    let (x, y): (P3, P3) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    let (mx, my): (P3, P3) = ([-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]);
    let o = [0.0; 3];
    let up = Dir::Vector(Z);
    let quads = [(x, y), (y, mx), (mx, my), (my, x)];
    assert_eq!(covers(o, &quads, up), Ok(true));
    assert_eq!(covers(o, &quads[..3], up), Ok(false));
    // Overlapping wedges and several wedges sharing one ray.
    let overlap = [(x, y), ([1.0, 1.0, 0.0], mx), (mx, my), ([-1.0, -1.0, 0.0], x), (my, x)];
    assert_eq!(covers(o, &overlap, up), Ok(true));
}

#[test]
fn non_finite_inputs_are_rejected() {
    let w = [([f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0])];
    assert!(covers([0.0; 3], &w, Dir::Vector(Z)).is_err());
    assert!(covers([0.0; 3], &[], Dir::Vector([0.0; 3])).is_err());
}
