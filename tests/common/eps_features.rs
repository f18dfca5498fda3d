//! Generated scenes with one feature around ε (slivers, gaps, nearly coincident
//! silhouettes, tiny triangles), swept over ε by the sharp and the soft sweeps.

use epsvis::Scene;
use glam::DVec3;

/// Appends the axis-aligned box from `lo` to `hi`, its faces turned outwards.
pub fn push_box(v: &mut Vec<DVec3>, f: &mut Vec<Vec<u32>>, lo: DVec3, hi: DVec3) {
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

/// The number of loops of a graph of `nodes` nodes whose arcs join `ends`: connected
/// components of the arcs (through shared nodes).
pub fn loops(nodes: usize, ends: &[[usize; 2]]) -> usize {
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while p[r] != r {
            r = p[r];
        }
        p[x] = r;
        r
    }
    let mut parent: Vec<usize> = (0..nodes).collect();
    for &[a, b] in ends {
        let (x, y) = (find(&mut parent, a), find(&mut parent, b));
        parent[x] = y;
    }
    let used: std::collections::BTreeSet<usize> = ends.iter().flatten().copied().collect();
    used.iter()
        .map(|&n| find(&mut parent, n))
        .collect::<std::collections::BTreeSet<_>>()
        .len()
}

/// The names of the counts (nodes, arcs, loops) that grow from `before` to `after`.
pub fn grown(before: &[usize; 3], after: &[usize; 3]) -> Vec<&'static str> {
    ["nodes", "arcs", "loops"]
        .iter()
        .zip(before.iter().zip(after))
        .filter(|(_, (a, b))| b > a)
        .map(|(n, _)| *n)
        .collect()
}

/// Keeps a generated scene that grows as `corpus/found/<file>` (unless it is there),
/// with the `header` lines (the check, the light, the events) as comments, written
/// atomically.
pub fn keep_case(file: &str, header: &[String], scene: &Scene) {
    let path = super::corpus_dir().join("found").join(file);
    if path.exists() {
        return;
    }
    let mut text = String::new();
    for h in header {
        text.push_str(&format!("# {h}\n"));
    }
    for p in scene.vertices() {
        text.push_str(&format!("v {:?} {:?} {:?}\n", p.x, p.y, p.z));
    }
    for f in scene.face_ids() {
        let idx: Vec<String> = scene.face(f).iter().map(|v| (v.0 + 1).to_string()).collect();
        text.push_str(&format!("f {}\n", idx.join(" ")));
    }
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text)
        .and_then(|()| std::fs::rename(&tmp, &path))
        .expect("corpus is writable");
}

/// Prints the growth events and checks the (scene, ε) pairs with violations against
/// the list `corpus/<known>`: an unlisted pair breaking an invariant, or a listed one
/// consistent now, fails.
pub fn check_sweep(
    events: &std::collections::BTreeMap<String, Vec<String>>,
    violations: Vec<(String, String)>,
    known: &str,
) {
    let total: usize = events.values().map(Vec::len).sum();
    println!("{total} growth events:");
    for e in events.values().flatten() {
        println!("  {e}");
    }
    let listed = super::known_list(known);
    let failing: std::collections::BTreeMap<String, String> = violations.into_iter().collect();
    let unlisted: Vec<_> = failing.iter().filter(|(k, _)| !listed.contains_key(*k)).collect();
    let fixed: Vec<_> = listed.keys().filter(|k| !failing.contains_key(*k)).collect();
    println!(
        "{} (scene, ε) pairs with violations, {} of them listed as known",
        failing.len(),
        failing.len() - unlisted.len()
    );
    assert!(
        unlisted.is_empty(),
        "invariant violations not in corpus/{known}: {unlisted:#?}"
    );
    assert!(
        fixed.is_empty(),
        "listed in corpus/{known} but consistent now (take them off): {fixed:?}"
    );
}
