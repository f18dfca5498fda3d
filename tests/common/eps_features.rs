//! Generated scenes with one feature around ε (slivers, gaps, nearly coincident
//! silhouettes, tiny triangles), swept over ε by the sharp and the soft sweeps.

use epsvis::Scene;
use glam::DVec3;

fn push_box(v: &mut Vec<DVec3>, f: &mut Vec<Vec<u32>>, lo: DVec3, hi: DVec3) {
    let o = v.len() as u32;
    for i in 0..8 {
        let pick = |bit: u32, a: f64, b: f64| if i & bit == 0 { a } else { b };
        v.push(DVec3::new(
            pick(1, lo.x, hi.x),
            pick(2, lo.y, hi.y),
            pick(4, lo.z, hi.z),
        ));
    }
    for q in [
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [0, 2, 3, 1],
        [4, 5, 7, 6],
    ] {
        f.push(q.iter().map(|i| o + i).collect());
    }
}

fn floor(v: &mut Vec<DVec3>, f: &mut Vec<Vec<u32>>) {
    let o = v.len() as u32;
    v.extend([(-3.0, -3.0), (3.0, -3.0), (3.0, 3.0), (-3.0, 3.0)].map(|(x, z)| DVec3::new(x, 0.0, z)));
    f.push(vec![o, o + 3, o + 2, o + 1]);
}

/// Generated scenes with one feature of size `s` (1e-4 and 1e-3, about 1e-5 to 1e-4 of
/// the diagonal) over a floor: a sliver triangle, a gap between two boxes, two boxes
/// with nearly coincident silhouettes seen from above, a tiny triangle.
pub fn feature_scenes() -> Vec<(String, Scene)> {
    let mut out = Vec::new();
    for s in [1e-4, 1e-3] {
        let (mut v, mut f) = (Vec::new(), Vec::new());
        floor(&mut v, &mut f);
        let o = v.len() as u32;
        v.extend([
            DVec3::new(-1.0, 1.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, s),
        ]);
        f.push(vec![o, o + 2, o + 1]);
        out.push((format!("sliver-{s:e}"), Scene::from_faces(v, f).expect("valid")));

        let (mut v, mut f) = (Vec::new(), Vec::new());
        floor(&mut v, &mut f);
        push_box(&mut v, &mut f, DVec3::new(-1.0, 1.0, -0.5), DVec3::new(0.0, 1.5, 0.5));
        push_box(&mut v, &mut f, DVec3::new(s, 1.0, -0.5), DVec3::new(1.0, 1.5, 0.5));
        out.push((format!("gap-{s:e}"), Scene::from_faces(v, f).expect("valid")));

        let (mut v, mut f) = (Vec::new(), Vec::new());
        floor(&mut v, &mut f);
        push_box(&mut v, &mut f, DVec3::new(-0.5, 1.0, -0.5), DVec3::new(0.5, 1.5, 0.5));
        push_box(
            &mut v,
            &mut f,
            DVec3::new(-0.5 + s, 1.6, -0.5 + s),
            DVec3::new(0.5 + s, 2.0, 0.5),
        );
        out.push((
            format!("coincident-silhouettes-{s:e}"),
            Scene::from_faces(v, f).expect("valid"),
        ));

        let (mut v, mut f) = (Vec::new(), Vec::new());
        floor(&mut v, &mut f);
        let o = v.len() as u32;
        v.extend([
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(s, 1.0, 0.0),
            DVec3::new(0.0, 1.0, s),
        ]);
        f.push(vec![o, o + 2, o + 1]);
        out.push((format!("tiny-triangle-{s:e}"), Scene::from_faces(v, f).expect("valid")));
    }
    out
}
