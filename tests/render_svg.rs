//! The SVG pictures: well-formed, deterministic, painter-ordered, culled and clipped,
//! and robust to degenerate input.

use epsvis::{Projection, Shade, Stroke, View, render_svg};
use glam::DVec3;

/// A camera on the +z axis looking at the origin, y up.
fn front_view() -> View {
    View {
        eye: DVec3::new(0.0, 0.0, 10.0),
        target: DVec3::ZERO,
        up: DVec3::Y,
        projection: Projection::Perspective { fov_y_degrees: 40.0 },
        near: 0.01,
        width: 400,
        height: 300,
    }
}

/// A triangle facing +z, centred at (x, y) at depth z.
fn tri(x: f64, y: f64, z: f64, size: f64) -> [DVec3; 3] {
    [
        DVec3::new(x - size, y - size, z),
        DVec3::new(x + size, y - size, z),
        DVec3::new(x, y + size, z),
    ]
}

/// Checks that tags balance (a minimal XML well-formedness check) and returns the
/// names of the elements in document order.
fn elements(svg: &str) -> Vec<String> {
    assert!(svg.starts_with("<svg "), "starts with <svg");
    assert!(svg.trim_end().ends_with("</svg>"));
    let mut stack: Vec<String> = Vec::new();
    let mut names = Vec::new();
    let mut rest = svg;
    while let Some(open) = rest.find('<') {
        let close = rest[open..].find('>').expect("every tag is closed") + open;
        let tag = &rest[open + 1..close];
        assert!(!tag.contains('<'), "no '<' inside a tag: {tag}");
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(name), "balanced tags");
        } else {
            let name: String = tag.chars().take_while(|c| c.is_ascii_alphanumeric()).collect();
            assert!(!name.is_empty(), "an element name in <{tag}>");
            assert_eq!(tag.matches('"').count() % 2, 0, "quoted attributes in <{tag}>");
            names.push(name.clone());
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
        rest = &rest[close + 1..];
    }
    assert!(stack.is_empty(), "unclosed elements {stack:?}");
    names
}

fn paths(svg: &str) -> usize {
    elements(svg).iter().filter(|n| *n == "path").count()
}

#[test]
fn one_path_per_visible_triangle_in_well_formed_svg() {
    let triangles = vec![
        (tri(0.0, 0.0, 0.0, 1.0), Shade::Lit),
        (tri(1.0, 1.0, -1.0, 0.5), Shade::Penumbra),
        (tri(-1.0, 0.5, 1.0, 0.5), Shade::Umbra),
    ];
    let lines = vec![
        (
            [DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)],
            Stroke::ShadowBoundary,
        ),
        (
            [DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 0.0)],
            Stroke::ShadowBoundary,
        ),
        ([DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, 1.0, 0.0)], Stroke::Contact),
        (
            [DVec3::new(0.0, -1.0, 0.0), DVec3::new(1.0, -1.0, 0.0)],
            Stroke::FaceEdge,
        ),
    ];
    let svg = render_svg(&front_view(), &triangles, &lines, "three <triangles> & \"lines\"");
    assert_eq!(paths(&svg), 3);
    assert!(svg.contains("three &lt;triangles&gt; &amp; &quot;lines&quot;"));
    assert!(svg.contains("#d62728"), "red shadow boundaries");
    let polylines = elements(&svg).iter().filter(|n| *n == "polyline").count();
    assert_eq!(polylines, 3, "the two chained boundary segments make one polyline");
}

#[test]
fn output_is_deterministic() {
    let triangles: Vec<_> = (0..200)
        .map(|i| {
            let t = f64::from(i);
            let shade = [Shade::Lit, Shade::Penumbra, Shade::Umbra][i as usize % 3];
            (
                tri((t * 0.37).sin() * 2.0, (t * 0.11).cos() * 2.0, (t * 0.05).sin(), 0.3),
                shade,
            )
        })
        .collect();
    let view = View::looking_at_scene(DVec3::splat(-3.0), DVec3::splat(3.0), Some(DVec3::new(5.0, 10.0, 2.0)));
    let a = render_svg(&view, &triangles, &[], "same");
    let b = render_svg(&view, &triangles, &[], "same");
    assert_eq!(a, b);
    assert_eq!(paths(&a), 200);
}

#[test]
fn triangles_behind_the_camera_are_culled_and_crossing_ones_clipped() {
    let behind = (tri(0.0, 0.0, 20.0, 1.0), Shade::Lit);
    let svg = render_svg(&front_view(), &[behind], &[], "behind");
    assert_eq!(paths(&svg), 0);
    let crossing = (
        [
            DVec3::new(-1.0, -1.0, 0.0),
            DVec3::new(1.0, -1.0, 0.0),
            DVec3::new(0.0, -1.0, 20.0),
        ],
        Shade::Umbra,
    );
    let svg = render_svg(&front_view(), &[crossing], &[], "crossing");
    assert_eq!(paths(&svg), 1, "clipped to the near plane, not dropped");
    let off_screen = (tri(1000.0, 0.0, 0.0, 1.0), Shade::Lit);
    assert_eq!(paths(&render_svg(&front_view(), &[off_screen], &[], "off")), 0);
}

#[test]
fn nearer_triangles_are_drawn_after_farther_ones() {
    let near = (tri(0.0, 0.0, 2.0, 1.0), Shade::Umbra);
    let far = (tri(0.0, 0.0, -2.0, 1.0), Shade::Lit);
    for input in [vec![near, far], vec![far, near]] {
        let svg = render_svg(&front_view(), &input, &[], "order");
        let lit = svg.find("<path class=\"l").expect("the far triangle");
        let umbra = svg.find("<path class=\"u").expect("the near triangle");
        assert!(lit < umbra, "the far (lit) one first");
    }
}

/// Triangles with NaN, infinite, coincident, collinear and overflowing corners.
fn degenerate_triangles() -> Vec<([DVec3; 3], Shade)> {
    let nan = DVec3::splat(f64::NAN);
    let huge = [
        DVec3::splat(1e300),
        DVec3::splat(-1e300),
        DVec3::new(1e300, 0.0, -1e300),
    ];
    vec![
        ([nan, DVec3::ZERO, DVec3::X], Shade::Lit),
        ([DVec3::ZERO, DVec3::X, DVec3::X * 2.0], Shade::Lit),
        ([DVec3::ZERO; 3], Shade::Penumbra),
        ([DVec3::splat(f64::INFINITY), DVec3::ZERO, DVec3::Y], Shade::Umbra),
        (huge, Shade::Umbra),
    ]
}

fn assert_valid_and_finite(svg: &str) {
    let _ = elements(svg);
    assert!(!svg.contains("NaN") && !svg.contains("inf"));
}

#[test]
fn degenerate_triangles_and_lines_do_not_panic() {
    let nan = DVec3::splat(f64::NAN);
    let lines = vec![
        ([nan, DVec3::ZERO], Stroke::Contact),
        ([DVec3::ZERO, DVec3::ZERO], Stroke::FaceEdge),
        (
            [DVec3::new(0.0, 0.0, 20.0), DVec3::new(0.0, 0.0, 30.0)],
            Stroke::ShadowBoundary,
        ),
    ];
    let svg = render_svg(&front_view(), &degenerate_triangles(), &lines, "degenerate\u{0}");
    assert_valid_and_finite(&svg);
    assert_eq!(paths(&svg), 0, "none of them has a visible area");
    assert_eq!(
        elements(&svg).iter().filter(|n| *n == "polyline").count(),
        1,
        "only the point-like edge"
    );
    let empty = render_svg(&front_view(), &[], &[], "");
    assert_valid_and_finite(&empty);
    assert_eq!(paths(&empty), 0);
}

#[test]
fn degenerate_views_give_valid_svg() {
    let nan = DVec3::splat(f64::NAN);
    let mut triangles = degenerate_triangles();
    triangles.push((tri(0.0, 0.0, 0.0, 1.0), Shade::Lit));
    let views = [
        View::looking_at_scene(nan, nan, Some(nan)),
        View::top_view(DVec3::splat(f64::INFINITY), DVec3::ZERO),
        View {
            eye: nan,
            ..front_view()
        },
        View {
            near: f64::NAN,
            ..front_view()
        }
        .with_size(0, 0),
        View {
            projection: Projection::Perspective { fov_y_degrees: 0.0 },
            ..front_view()
        },
        View {
            projection: Projection::Orthographic { half_height: 0.0 },
            ..front_view()
        },
        View {
            up: DVec3::NEG_Z,
            ..front_view()
        },
    ];
    for view in views {
        let svg = render_svg(&view, &triangles, &[([nan, nan], Stroke::Contact)], "degenerate view");
        assert_valid_and_finite(&svg);
        assert!(paths(&svg) <= 1);
    }
}

#[test]
fn views_frame_the_scene_from_the_light_side() {
    let (lo, hi) = (DVec3::new(-2.0, 0.0, -1.0), DVec3::new(2.0, 1.0, 1.0));
    let light = DVec3::new(10.0, 8.0, 0.0);
    let v = View::looking_at_scene(lo, hi, Some(light));
    let center = (lo + hi) / 2.0;
    assert_eq!(v.target, center);
    assert!(v.eye.y > center.y, "looking from above");
    assert!((v.eye - center).dot(light - center) > 0.0, "from the light's side");
    assert!(
        (v.eye - center).length() > (hi - lo).length() / 2.0,
        "outside the scene"
    );
    // Every corner of the box projects inside the picture.
    let corners: Vec<_> = (0..8)
        .map(|i| {
            DVec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        })
        .collect();
    for view in [v, View::top_view(lo, hi)] {
        let tris: Vec<_> = corners.iter().map(|&c| (tri_at(c), Shade::Lit)).collect();
        assert_eq!(paths(&render_svg(&view, &tris, &[], "frame")), 8);
    }
    let top = View::top_view(lo, hi);
    assert!(top.eye.y > hi.y && matches!(top.projection, Projection::Orthographic { .. }));
}

/// A small triangle at a point, tilted so that no view sees it edge-on.
fn tri_at(c: DVec3) -> [DVec3; 3] {
    let s = 0.01;
    [c, c + DVec3::new(s, 0.3 * s, 0.0), c + DVec3::new(0.2 * s, s, 0.7 * s)]
}
