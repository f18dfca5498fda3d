//! Definitions 12 and 13 on small meshes: vertex block/generate, the
//! multiface construction and the multiface block/generate predicate.

use epsvis_oracle::{
    BlockOrGenerate, FaceHit, Line, Mesh, OracleError, P3, face_hit, multiface, multiface_block, vertex_block,
};

use BlockOrGenerate::{Block, Generate};

/// The closed unit-corner tetrahedron, scaled by `s`.
fn tetrahedron(s: f64) -> Mesh {
    Mesh {
        vertices: vec![[0.0; 3], [s, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, s]],
        faces: vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]],
    }
}

#[test]
fn tetrahedron_vertex_seen_through_the_interior_blocks() {
    let m = tetrahedron(1.0);
    let through = Line::new([0.0; 3], [0.25, 0.25, 0.25]);
    assert_eq!(vertex_block(&m, 0, through, 0.0), Ok(Block));
    assert_eq!(vertex_block(&m, 0, through, 0.1), Ok(Block));
    let shifted = Line::new([0.01, 0.0, 0.0], [0.26, 0.25, 0.25]);
    assert_eq!(vertex_block(&m, 0, shifted, 0.1), Ok(Block));
}

#[test]
fn tetrahedron_vertex_grazed_from_outside_generates() {
    let m = tetrahedron(1.0);
    let graze = Line::new([0.0; 3], [1.0, 1.0, -1.0]);
    assert_eq!(vertex_block(&m, 0, graze, 0.0), Ok(Generate));
    assert_eq!(vertex_block(&m, 0, graze, 0.1), Ok(Generate));
    // A vertex that is not ε-hit contributes no wedge.
    assert_eq!(vertex_block(&m, 3, graze, 0.1), Ok(Generate));
}

/// A flat hexagonal fan around vertex 0 at the origin, rim vertex 1 at `rim1`.
fn flat_fan(rim1: P3) -> Mesh {
    let mut vertices = vec![[0.0; 3], rim1];
    vertices.extend([
        [1.0, 2.0, 0.0],
        [-1.0, 2.0, 0.0],
        [-2.0, 0.0, 0.0],
        [-1.0, -2.0, 0.0],
        [1.0, -2.0, 0.0],
    ]);
    let faces = (1..=6u32).map(|k| vec![0, k, k % 6 + 1]).collect();
    Mesh { vertices, faces }
}

#[test]
fn special_hit_faces_are_left_out_of_the_vertex_wedges() {
    let vertical = Line::new([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]);
    assert_eq!(vertex_block(&flat_fan([2.0, 0.0, 0.0]), 0, vertical, 0.5), Ok(Block));
    // Rim vertex 1 within ε: its two faces are special hits and drop out.
    let m = flat_fan([0.25, 0.25, 0.0]);
    assert_eq!(
        face_hit(&[[0.0; 3], [0.25, 0.25, 0.0], [1.0, 2.0, 0.0]], vertical, 0.5),
        Ok(FaceHit::Special)
    );
    assert_eq!(vertex_block(&m, 0, vertical, 0.5), Ok(Generate));
    assert_eq!(vertex_block(&m, 0, vertical, 0.25), Ok(Block));
}

/// A flat `2n × 2n` grid of unit squares in z = 0, two triangles each; the
/// winding of every third triangle is flipped.
fn grid(n: i32) -> Mesh {
    let side = (2 * n + 1) as u32;
    let vertices = (-n..=n)
        .flat_map(|j| (-n..=n).map(move |i| [f64::from(i), f64::from(j), 0.0]))
        .collect();
    let mut faces = Vec::new();
    for j in 0..side - 1 {
        for i in 0..side - 1 {
            let v = |di: u32, dj: u32| (j + dj) * side + i + di;
            faces.push(vec![v(0, 0), v(1, 0), v(1, 1)]);
            faces.push(vec![v(0, 0), v(1, 1), v(0, 1)]);
        }
    }
    for (k, f) in faces.iter_mut().enumerate() {
        if k % 3 == 0 {
            f.reverse();
        }
    }
    Mesh { vertices, faces }
}

/// The id of a special-hit face.
fn special_face(m: &Mesh, l: Line, eps: f64) -> u32 {
    let points = |f: &Vec<u32>| f.iter().map(|&v| m.vertices[v as usize]).collect::<Vec<_>>();
    let k = m
        .faces
        .iter()
        .position(|f| face_hit(&points(f), l, eps) == Ok(FaceHit::Special));
    u32::try_from(k.expect("a special face")).expect("small mesh")
}

/// The ids of every face hit (face hit ≠ `No`).
fn hit_faces(m: &Mesh, l: Line, eps: f64) -> Vec<u32> {
    (0u32..)
        .zip(&m.faces)
        .filter(|(_, f)| {
            let pts: Vec<P3> = f.iter().map(|&v| m.vertices[v as usize]).collect();
            face_hit(&pts, l, eps) != Ok(FaceHit::No)
        })
        .map(|(k, _)| k)
        .collect()
}

#[test]
fn multiface_of_a_flat_grid_blocks_inside_and_generates_at_the_border() {
    let m = grid(4);
    for l in [
        Line::new([0.3, 0.2, -1.0], [0.3, 0.2, 1.0]),
        Line::new([0.3, 0.2, 0.0], [0.55, 0.7, 2.0]),
    ] {
        let f = special_face(&m, l, 1.5);
        let mf = multiface(&m, f, l, 1.5).expect("valid");
        assert_eq!(mf, hit_faces(&m, l, 1.5));
        assert!(mf.len() > 10);
        assert_eq!(multiface_block(&m, f, l, 1.5), Ok(Block));
    }
    let border = Line::new([3.9, 0.2, -1.0], [3.9, 0.2, 1.0]);
    let f = special_face(&m, border, 1.5);
    assert_eq!(multiface_block(&m, f, border, 1.5), Ok(Generate));
}

#[test]
fn small_tetrahedron_inside_the_cylinder_generates() {
    let m = tetrahedron(0.01);
    let l = Line::new([0.002, 0.003, -1.0], [0.003, 0.002, 1.0]);
    assert_eq!(multiface(&m, 0, l, 1.0).map(|mf| mf.len() >= 2), Ok(true));
    assert_eq!(multiface_block(&m, 0, l, 1.0), Ok(Generate));
}

/// A roof: ridge 0–1, eaves 2 (x < 0) and 3 (x > 0); `flip` breaks the winding.
fn roof(flip: bool) -> Mesh {
    let second = if flip { vec![0, 1, 3] } else { vec![1, 0, 3] };
    Mesh {
        vertices: vec![[0.0, 0.0, 1.0], [0.0, 4.0, 1.0], [-2.0, 2.0, 0.0], [2.0, 2.0, 0.0]],
        faces: vec![vec![0, 1, 2], second],
    }
}

#[test]
fn roof_multiface_from_above_and_along_the_ridge() {
    for flip in [false, true] {
        let m = roof(flip);
        let above = Line::new([0.05, 2.0, 3.0], [0.05, 2.0, 2.0]);
        assert_eq!(multiface(&m, 0, above, 0.1), Ok(vec![0, 1]));
        assert_eq!(multiface_block(&m, 0, above, 0.1), Ok(Block));
        // Across the ridge, horizontally: the ridge is a silhouette edge.
        let across = Line::new([-5.0, 2.0, 1.0], [5.0, 2.0, 1.0]);
        assert_eq!(multiface(&m, 0, across, 0.1), Ok(vec![0]));
        assert_eq!(multiface_block(&m, 0, across, 0.1), Ok(Generate));
    }
}

#[test]
fn non_manifold_fins_join_the_multiface() {
    let m = Mesh {
        vertices: vec![
            [0.0; 3],
            [1.0, 0.0, 0.0],
            [0.5, 1.0, 0.0],
            [0.5, -1.0, 0.0],
            [0.5, 0.0, 1.0],
        ],
        faces: vec![vec![0, 1, 2], vec![1, 0, 3], vec![0, 1, 4]],
    };
    let l = Line::new([0.5, 0.0, 3.0], [0.5, 0.0, 2.0]);
    assert_eq!(multiface(&m, 0, l, 0.1), Ok(vec![0, 1, 2]));
    assert_eq!(multiface_block(&m, 0, l, 0.1), Ok(Block));
}

#[test]
fn mesh_errors_name_the_offender() {
    let l = Line::new([0.0; 3], [0.0, 0.0, 1.0]);
    let m = tetrahedron(1.0);
    assert_eq!(
        vertex_block(&m, 4, l, 0.1),
        Err(OracleError::VertexOutOfRange { vertex: 4 })
    );
    assert_eq!(multiface(&m, 4, l, 0.1), Err(OracleError::FaceOutOfRange { face: 4 }));
    let mut bad = m.clone();
    bad.faces[2] = vec![0, 7, 1];
    let err = Err(OracleError::FaceVertexOutOfRange { face: 2, vertex: 7 });
    assert_eq!(multiface_block(&bad, 0, l, 0.1), err);
    bad.faces[2] = vec![0, 1];
    assert_eq!(
        vertex_block(&bad, 0, l, 0.1),
        Err(OracleError::FaceTooSmall { face: 2 })
    );
    assert_eq!(vertex_block(&m, 0, l, -1.0), Err(OracleError::NegativeEpsilon));
    assert_eq!(
        vertex_block(&m, 0, Line::new([1.0; 3], [1.0; 3]), 0.1),
        Err(OracleError::DegenerateLine)
    );
}
