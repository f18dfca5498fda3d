//! Brute-force ESL candidate enumeration on small meshes.

use std::time::Instant;

use epsvis_oracle::{
    Degeneracy, Dir, EdgeMeet, EslKind, Generator, LightKind, Mesh, Sign, enumerate_candidates, mesh_edges, see,
};

use EslKind::{DEE, DV, E4, SEE, SV, VEE, VV};

/// The unit-corner tetrahedron.
fn tetrahedron() -> Mesh {
    Mesh {
        vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        faces: vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]],
    }
}

#[test]
fn tetrahedron_edges_are_sorted_pairs() {
    let e = mesh_edges(&tetrahedron()).expect("valid");
    assert_eq!(e, vec![(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
    let bad = Mesh {
        vertices: vec![[0.0; 3]],
        faces: vec![vec![0, 1, 2]],
    };
    assert!(mesh_edges(&bad).is_err());
}

#[test]
fn tetrahedron_counts_without_light() {
    let en = enumerate_candidates(&tetrahedron(), None).expect("valid");
    // VV: all 6 pairs. VEE: per vertex, the 3 pairs of edges of the opposite
    // face (a line along an edge, through its endpoints); the 12 pairs
    // with an edge through the vertex are degenerate.
    assert_eq!((en.count(VV), en.degenerate_count(VV)), (6, 0));
    assert_eq!((en.count(VEE), en.degenerate_count(VEE)), (12, 48));
    // E4: the 3 skew quadrilaterals give their 2 diagonals; the 12 sets
    // holding a face triangle are one-parameter families.
    assert_eq!((en.count(E4), en.degenerate_count(E4)), (6, 12));
    assert!(en.degenerate.iter().all(|d| match d.kind {
        VEE => d.reason == Degeneracy::PointOnEdgeLine,
        _ => d.reason == Degeneracy::LineFamily,
    }));
    for c in en.candidates.iter().filter(|c| c.kind != VV) {
        assert!(c.esl.through_endpoint(), "{:?}", c.generators);
        assert!(c.esl.line.is_rational());
    }
    // Order: kinds, then lexicographic generator sets.
    assert_eq!(
        en.candidates[0].generators,
        [Generator::Vertex(0), Generator::Vertex(1)]
    );
    let vee0 = &en.candidates[6];
    assert_eq!(
        vee0.generators,
        [Generator::Vertex(0), Generator::Edge(3), Generator::Edge(4)]
    );
    assert_eq!(vee0.esl.meets, [EdgeMeet::AtA, EdgeMeet::AtA]); // line 01 through vertex 1
    let e4s: Vec<_> = en
        .candidates
        .iter()
        .filter(|c| c.kind == E4)
        .map(|c| &c.generators)
        .collect();
    assert_eq!(*e4s[0], [0, 1, 4, 5].map(Generator::Edge)); // 01, 02, 13, 23
}

#[test]
fn enumeration_is_deterministic() {
    let a = enumerate_candidates(&tetrahedron(), None).expect("valid");
    let b = enumerate_candidates(&tetrahedron(), None).expect("valid");
    assert_eq!(a.candidates.len(), b.candidates.len());
    for (x, y) in a.candidates.iter().zip(&b.candidates) {
        assert_eq!(
            (x.kind, &x.generators, &x.esl.meets),
            (y.kind, &y.generators, &y.esl.meets)
        );
        assert_eq!(x.esl.line.to_f64_points(), y.esl.line.to_f64_points());
    }
    assert_eq!(a.degenerate, b.degenerate);
}

#[test]
fn tetrahedron_with_a_point_light() {
    let light = [1.0, 1.0, 1.0];
    let m = tetrahedron();
    let en = enumerate_candidates(&m, Some(LightKind::Point(light))).expect("valid");
    // SV: 4; SEE: 12 adjacent pairs through their shared vertex, the 3
    // opposite pairs are not met by a line from the light.
    assert_eq!((en.count(SV), en.count(SEE), en.degenerate.len()), (4, 12, 0));
    assert_eq!(en.count(VV) + en.count(VEE) + en.count(E4), 0);
    let edges = mesh_edges(&m).expect("valid");
    for c in &en.candidates {
        assert_eq!(c.generators[0], Generator::Light);
        assert_eq!(c.esl.line.contains(light), Ok(true));
        if let [_, Generator::Edge(i), Generator::Edge(j)] = c.generators[..] {
            let seg = |e: u32| {
                let (a, b) = edges[e as usize];
                [m.vertices[a as usize], m.vertices[b as usize]]
            };
            let single = see(light, seg(i), seg(j)).expect("finite");
            assert_eq!(single.lines()[0].meets, c.esl.meets);
        }
    }
}

#[test]
fn tetrahedron_with_a_directional_light() {
    let d = Dir::Vector([1.0, 1.0, 1.0]);
    let en = enumerate_candidates(&tetrahedron(), Some(LightKind::Directional(d))).expect("valid");
    assert_eq!((en.count(DV), en.count(DEE), en.degenerate.len()), (4, 12, 0));
    for c in &en.candidates {
        assert!(c.esl.line.u().iter().all(|x| x.sign() == Sign::Positive));
    }
    let along = Dir::Vector([1.0, 0.0, 0.0]); // edge 01 is along it
    let en = enumerate_candidates(&tetrahedron(), Some(LightKind::Directional(along))).expect("valid");
    assert_eq!(
        en.degenerate
            .iter()
            .filter(|d| d.reason == Degeneracy::EdgeAlongDirection)
            .count(),
        5
    );
}

/// A 30-edge icosahedron (f64 coordinates taken as exact).
fn icosahedron() -> Mesh {
    let p = (1.0 + 5f64.sqrt()) / 2.0;
    let mut vertices = Vec::new();
    for (a, b) in [(-1.0, p), (1.0, p), (-1.0, -p), (1.0, -p)] {
        vertices.push([a, b, 0.0]);
    }
    for (a, b) in [(-1.0, p), (1.0, p), (-1.0, -p), (1.0, -p)] {
        vertices.push([0.0, a, b]);
    }
    for (a, b) in [(-1.0, p), (1.0, p), (-1.0, -p), (1.0, -p)] {
        vertices.push([b, 0.0, a]);
    }
    let faces = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    Mesh {
        vertices,
        faces: faces.iter().map(|f| f.to_vec()).collect(),
    }
}

#[test]
fn icosahedron_enumeration_is_fast_and_exact() {
    let m = icosahedron();
    let edges = mesh_edges(&m).expect("valid");
    assert_eq!(edges.len(), 30);
    let start = Instant::now();
    let en = enumerate_candidates(&m, None).expect("valid");
    let secs = start.elapsed().as_secs_f64();
    assert!(secs < 20.0, "enumeration took {secs} s");
    assert_eq!(en.count(VV), 66);
    let seg = |e: &Generator| match *e {
        Generator::Edge(i) => {
            let (a, b) = edges[i as usize];
            [m.vertices[a as usize], m.vertices[b as usize]]
        }
        _ => unreachable!(),
    };
    for c in en.candidates.iter().filter(|c| c.kind == E4) {
        for (g, meet) in c.generators.iter().zip(&c.esl.meets) {
            let [a, b] = seg(g);
            assert_eq!(c.esl.line.side_segment(a, b), Ok(Sign::Zero));
            assert_eq!(c.esl.line.meets_segment(a, b), Ok(Some(*meet)));
        }
    }
    eprintln!(
        "icosahedron: {} candidates ({} E4, {} irrational), {} degenerate, {secs:.2} s",
        en.candidates.len(),
        en.count(E4),
        en.candidates.iter().filter(|c| !c.esl.line.is_rational()).count(),
        en.degenerate.len()
    );
}
