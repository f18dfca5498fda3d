//! Definitions 14–17: exact fat-ray casting with the BlockerFan (§5.1), on
//! hand cases with known answers and under exact symmetries.

use epsvis_oracle::{
    BlockOrGenerate, Elem, ExactBlocker, ExactCast, FaceHit, Gen, Line, Mesh, OracleError, P3, Rational, cast,
    face_hit, multiface_block, segment_blocked,
};

fn q(n: i64, d: u64) -> Rational {
    Rational::from((n, d))
}

fn blocker(element: Elem, closing: &[Elem], contact: Rational) -> Option<ExactBlocker> {
    Some(ExactBlocker {
        element,
        closing: closing.to_vec(),
        contact,
    })
}

fn cast_ok(m: &Mesh, l: Line, natives: &[Gen], eps: f64) -> ExactCast {
    cast(m, l, natives, eps).expect("valid input")
}

/// The closed unit-corner tetrahedron, and optionally a floor at z = −2.
fn tetrahedron(floor: bool) -> Mesh {
    let mut m = Mesh {
        vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        faces: vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]],
    };
    if floor {
        m.vertices
            .extend([[-10.0, -10.0, -2.0], [10.0, -10.0, -2.0], [0.0, 10.0, -2.0]]);
        m.faces.push(vec![4, 5, 6]);
    }
    m
}

#[test]
fn ray_into_the_solid_through_a_vertex_is_blocked_there() {
    let l = Line::new([-1.0, -1.0, -1.0], [0.0; 3]);
    for eps in [0.0, 0.125] {
        let c = cast_ok(&tetrahedron(false), l, &[Gen::Vertex(0)], eps);
        let v0 = Elem::Vertex(0);
        assert_eq!(c.blocker, blocker(v0, &[v0], q(1, 1)));
        assert_eq!(c.generators, vec![]);
        assert_eq!(c.walked[0], (v0, q(1, 1)));
        assert!(!c.valid, "a blocking native is not met");
    }
}

#[test]
fn ray_grazing_a_vertex_generates_and_hits_what_is_behind() {
    let l = Line::new([-1.0, -1.0, 1.0], [0.0; 3]);
    let free = cast_ok(&tetrahedron(false), l, &[Gen::Vertex(0)], 0.125);
    assert_eq!(free.blocker, None);
    assert_eq!(free.generators, vec![Gen::Vertex(0)]);
    assert!(free.valid);
    let c = cast_ok(&tetrahedron(true), l, &[Gen::Vertex(0)], 0.125);
    let floor = Elem::Face(4);
    assert_eq!(c.blocker, blocker(floor, &[floor], q(3, 1)));
    assert_eq!(c.generators, vec![Gen::Vertex(0)]);
    assert!(c.valid);
}

#[test]
fn validity_of_natives() {
    let m = tetrahedron(true);
    let graze = Line::new([-1.0, -1.0, 1.0], [0.0; 3]);
    let valid = |natives: &[Gen]| cast_ok(&m, graze, natives, 0.125).valid;
    assert!(valid(&[]));
    // A native edge is met through its endpoint.
    assert!(valid(&[Gen::Edge(0, 1)]));
    assert!(valid(&[Gen::Edge(1, 0), Gen::Vertex(0)]));
    assert!(!valid(&[Gen::Edge(1, 2)]));
    assert!(!valid(&[Gen::Vertex(0), Gen::Vertex(3)]));
    // From below: the floor blocks before the native vertex.
    let from_below = Line::new([3.0, 3.0, -3.0], [2.0, 2.0, -2.0]);
    let c = cast_ok(&m, from_below, &[Gen::Vertex(0)], 0.125);
    assert_eq!(c.blocker, blocker(Elem::Face(4), &[Elem::Face(4)], q(1, 1)));
    assert!(!c.valid);
    assert_eq!(
        cast(&m, graze, &[Gen::Edge(0, 9)], 0.125),
        Err(OracleError::VertexOutOfRange { vertex: 9 })
    );
}

/// The closed octahedron of the unit vectors.
fn octahedron() -> Mesh {
    let mut faces = Vec::new();
    for (x, y, z) in [(0, 2, 4), (0, 4, 3), (0, 3, 5), (0, 5, 2)] {
        faces.push(vec![x, y, z]);
        faces.push(vec![x + 1, z, y]);
    }
    Mesh {
        vertices: vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ],
        faces,
    }
}

#[test]
fn ray_through_a_shared_edge_midpoint_is_blocked_by_the_edge() {
    let l = Line::new([1.5, 1.5, 0.0], [0.5, 0.5, 0.0]);
    let c = cast_ok(&octahedron(), l, &[], 0.125);
    let e = Elem::Edge(0, 2);
    assert_eq!(c.blocker, blocker(e, &[e], q(1, 1)));
    assert_eq!(c.walked, vec![(e, q(1, 1))]);
    // Through a face: blocked by it at the crossing of its plane.
    let l = Line::new([2.0, 2.0, 2.0], [1.0, 1.0, 1.0]);
    let c = cast_ok(&octahedron(), l, &[], 0.125);
    let face = c.blocker.expect("blocked").element;
    assert_eq!(face, Elem::Face(0));
}

/// A big triangle with the vertex (1, 0, 0) of three small ones on its edge,
/// without connectivity across the crack.
fn t_junction() -> Mesh {
    Mesh {
        vertices: vec![
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.0, -2.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, -2.0, 0.0],
        ],
        faces: vec![vec![0, 1, 2], vec![0, 3, 4], vec![4, 3, 5], vec![4, 5, 1]],
    }
}

#[test]
fn t_junction_is_closed_by_the_fan() {
    let eps = 1.0 / 128.0;
    for y in [0.0, eps / 2.0] {
        let l = Line::new([1.0, y, 1.0], [1.0, y, -1.0]);
        let c = cast_ok(&t_junction(), l, &[Gen::Vertex(4)], eps);
        let (v, e) = (Elem::Vertex(4), Elem::Edge(0, 1));
        assert_eq!(c.blocker, blocker(e, &[v, e], q(1, 2)));
        assert_eq!(c.generators, vec![Gen::Vertex(4)]);
        assert!(c.valid);
    }
    // Along the crack, away from the vertex: two coincident boundary edges.
    let l = Line::new([1.5, 0.0, 1.0], [1.5, 0.0, -1.0]);
    let c = cast_ok(&t_junction(), l, &[], eps);
    let (e1, e2) = (Elem::Edge(0, 1), Elem::Edge(1, 4));
    assert_eq!(c.blocker, blocker(e2, &[e1, e2], q(1, 2)));
    // The big triangle alone: its edge generates, the ray escapes.
    let mut big = t_junction();
    big.faces.truncate(1);
    let c = cast_ok(&big, l, &[Gen::Edge(0, 1)], eps);
    assert_eq!((c.blocker, c.generators), (None, vec![Gen::Edge(0, 1)]));
}

/// Two unit squares in z = 0 and z = −drop, with a gap between them in x.
fn two_squares(gap: f64, drop: f64) -> Mesh {
    let x = 1.0 + gap;
    Mesh {
        vertices: vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [x, 0.0, -drop],
            [x + 1.0, 0.0, -drop],
            [x + 1.0, 1.0, -drop],
            [x, 1.0, -drop],
        ],
        faces: vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]],
    }
}

fn through_gap(gap: f64) -> Line {
    let x = 1.0 + gap / 2.0;
    Line::new([x, 0.5, 1.0], [x, 0.5, -1.0])
}

#[test]
fn narrow_gap_between_squares_is_closed_by_the_fan() {
    let eps = 0.25;
    let (a, b) = (Elem::Edge(1, 2), Elem::Edge(4, 7));
    // Gap ε/4, and 2ε (edges exactly at ε: a closed test).
    for gap in [eps / 4.0, 2.0 * eps] {
        let c = cast_ok(&two_squares(gap, 0.0), through_gap(gap), &[], eps);
        assert_eq!(c.blocker, blocker(b, &[a, b], q(1, 2)));
        assert_eq!(c.generators, vec![Gen::Edge(1, 2)]);
    }
    for gap in [4.0 * eps, 2.0 * eps + 1.0 / 1024.0] {
        let c = cast_ok(&two_squares(gap, 0.0), through_gap(gap), &[], eps);
        assert_eq!((c.blocker, c.walked), (None, vec![]));
    }
}

#[test]
fn slices_merge_within_two_eps_of_depth() {
    let eps = 0.25;
    let gap = eps / 4.0;
    let (a, b) = (Elem::Edge(1, 2), Elem::Edge(4, 7));
    // |r| = 2: depths 1/2 and (1 + drop)/2, pad π = 1/8.
    let c = cast_ok(&two_squares(gap, 2.0 * eps), through_gap(gap), &[], eps);
    assert_eq!(c.blocker, blocker(b, &[a, b], q(3, 4)));
    let drop = 2.0 * eps + 1.0 / 1024.0;
    let c = cast_ok(&two_squares(gap, drop), through_gap(gap), &[], eps);
    assert_eq!(c.blocker, None);
    assert_eq!(c.generators, vec![Gen::Edge(1, 2), Gen::Edge(4, 7)]);
}

/// Fig. 5.2: plate z = 0 (x ≤ 1/16), a wall down to x = `foot` at z = −1,
/// plate z = −1 (x ≥ `foot`); the wall is a special hit of the vertical ray.
fn step(foot: f64) -> Mesh {
    let top = 1.0 / 16.0;
    Mesh {
        vertices: vec![
            [-2.0, -1.0, 0.0],
            [top, -1.0, 0.0],
            [top, 1.0, 0.0],
            [-2.0, 1.0, 0.0],
            [foot, -1.0, -1.0],
            [foot, 1.0, -1.0],
            [2.0, -1.0, -1.0],
            [2.0, 1.0, -1.0],
        ],
        faces: vec![vec![0, 1, 2, 3], vec![1, 4, 5, 2], vec![4, 6, 7, 5]],
    }
}

#[test]
fn special_face_bridges_the_slices_of_a_step() {
    let l = Line::new([0.0, 0.0, 1.0], [0.0; 3]);
    let c = cast_ok(&step(1.0 / 32.0), l, &[], 0.125);
    let (e1, wall, e2) = (Elem::Edge(1, 2), Elem::Face(1), Elem::Edge(4, 5));
    assert_eq!(c.blocker, blocker(e2, &[e1, e2, wall], q(2, 1)));
    assert_eq!(c.generators, vec![Gen::Edge(1, 2)]);
    let order: Vec<Elem> = c.walked.iter().map(|w| w.0).collect();
    assert_eq!(order, vec![e1, Elem::Face(0), wall, e2]);
    assert_eq!(c.walked[2].1, q(1, 1));
}

#[test]
fn special_face_without_sectors_bridges_the_slices() {
    // A vertical wall (fig. 5.2): its unhit edges project to points, so it has no
    // virtual sector, but its depth interval joins the two edges' half-turns
    // (definition 16): the fan closes on the second edge.
    let l = Line::new([0.0, 0.0, 1.0], [0.0; 3]);
    let c = cast_ok(&step(1.0 / 16.0), l, &[], 0.125);
    let b = c.blocker.expect("blocked by the fan");
    assert_eq!(b.element, Elem::Edge(4, 5));
    assert!(
        b.closing.contains(&Elem::Edge(1, 2)) && b.closing.contains(&Elem::Edge(4, 5)),
        "{:?}",
        b.closing
    );
    assert_eq!(c.generators, vec![Gen::Edge(1, 2)]);
}

/// A flat grid of unit squares in z = 0, two triangles each.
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
    Mesh { vertices, faces }
}

fn grid_face_hit(m: &Mesh, e: Elem, l: Line, eps: f64) -> Option<FaceHit> {
    let Elem::Face(f) = e else { return None };
    let pts: Vec<P3> = m.faces[f as usize].iter().map(|&v| m.vertices[v as usize]).collect();
    face_hit(&pts, l, eps).ok()
}

#[test]
fn wide_rays_on_a_grid() {
    let m = grid(4);
    let eps = 1.5;
    // Tilted: faces with a plain vertex hit come first (no effect), then
    // the first special face, whose multiface blocks. Its vertices end
    // before the plane crossing (λ = 1/2): the contact is its λhi.
    let l = Line::new([0.25, 0.25, -1.0], [0.5, 0.75, 1.0]);
    let c = cast_ok(&m, l, &[], eps);
    let (last, before) = c.walked.split_last().expect("walked");
    let vertex_hit = |e: Elem| matches!(grid_face_hit(&m, e, l, eps), Some(FaceHit::Vertex(_)));
    assert!(before.len() >= 2 && before.iter().all(|w| vertex_hit(w.0)));
    assert_eq!(grid_face_hit(&m, last.0, l, eps), Some(FaceHit::Special));
    assert_eq!(c.blocker, blocker(last.0, &[last.0], q(29, 69)));
    let Elem::Face(f) = last.0 else { unreachable!() };
    assert_eq!(multiface_block(&m, f, l, eps), Ok(BlockOrGenerate::Block));
    // Vertical: every element at depth 1/2; the vertices come first and
    // their sectors (from the faces they alone hit) close the fan.
    let l = Line::new([0.3, 0.2, -1.0], [0.3, 0.2, 1.0]);
    let b = cast_ok(&m, l, &[], eps).blocker.expect("blocked");
    assert!(b.closing.len() > 1 && b.closing.iter().all(|e| matches!(e, Elem::Vertex(_))));
    assert_eq!(b.contact, q(1, 2));
}

#[test]
fn lit_test_of_points() {
    // A unit square at z = 1 over a floor at z = 0.
    let m = Mesh {
        vertices: vec![
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [0.0, 1.0, 1.0],
            [-9.0, -9.0, 0.0],
            [9.0, -9.0, 0.0],
            [0.0, 9.0, 0.0],
        ],
        faces: vec![vec![0, 1, 2, 3], vec![4, 5, 6]],
    };
    let light = [0.5, 0.5, 3.0];
    let eps = 0.125;
    assert_eq!(segment_blocked(&m, light, [0.5, 0.5, 0.0], eps), Ok(true));
    assert_eq!(segment_blocked(&m, light, [3.0, 0.5, 0.0], eps), Ok(false));
    // On the square itself, then ε and 2ε under it.
    let above = [0.25, 0.25, 3.0];
    assert_eq!(segment_blocked(&m, above, [0.25, 0.25, 1.0], eps), Ok(false));
    let under = |d: f64| segment_blocked(&m, above, [0.25, 0.25, 1.0 - d], eps);
    assert_eq!(under(eps), Ok(false));
    assert_eq!(under(2.0 * eps), Ok(true));
    assert_eq!(segment_blocked(&m, light, light, eps), Err(OracleError::DegenerateLine));
}

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    /// A multiple of 1/4 in `[−k/4, k/4]`.
    fn quarter(&mut self, k: i64) -> f64 {
        (self.below((2 * k + 1) as u64) as i64 - k) as f64 / 4.0
    }

    fn point(&mut self, k: i64) -> P3 {
        [self.quarter(k), self.quarter(k), self.quarter(k)]
    }
}

/// A random soup of triangles and quads sharing vertices of a coarse grid.
fn random_mesh(rng: &mut Rng) -> Mesh {
    let nv = 6 + rng.below(5) as u32;
    let vertices = (0..nv).map(|_| rng.point(6)).collect();
    let faces = (0..4 + rng.below(6))
        .map(|_| {
            let len = 3 + usize::from(rng.below(4) == 0);
            let mut f: Vec<u32> = Vec::new();
            while f.len() < len {
                let v = rng.below(u64::from(nv)) as u32;
                if !f.contains(&v) {
                    f.push(v);
                }
            }
            f
        })
        .collect();
    Mesh { vertices, faces }
}

/// A line aimed at a vertex, an edge midpoint or a random grid point.
fn random_line(rng: &mut Rng, m: &Mesh) -> Line {
    let o = rng.point(12);
    let f = &m.faces[rng.below(m.faces.len() as u64) as usize];
    let (a, b) = (m.vertices[f[0] as usize], m.vertices[f[1] as usize]);
    let t = match rng.below(3) {
        0 => a,
        1 => [0, 1, 2].map(|k| (a[k] + b[k]) / 2.0),
        _ => rng.point(6),
    };
    if o == t {
        Line::new(o, [t[0] + 1.0, t[1], t[2]])
    } else {
        Line::new(o, t)
    }
}

fn random_natives(rng: &mut Rng, m: &Mesh) -> Vec<Gen> {
    let f = &m.faces[rng.below(m.faces.len() as u64) as usize];
    let (a, b) = (f[0], f[1]);
    match rng.below(3) {
        0 => vec![],
        1 => vec![Gen::Vertex(a)],
        _ => vec![Gen::Edge(a.min(b), a.max(b))],
    }
}

/// `(x, y, z) → (2y, 2x, 2z)`: an exact similarity reversing orientation.
fn swap_scale(p: P3) -> P3 {
    [2.0 * p[1], 2.0 * p[0], 2.0 * p[2]]
}

#[test]
fn casting_is_invariant_under_exact_symmetries() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut blocked, mut fanned, mut generated) = (0, 0, 0);
    for _ in 0..100 {
        let m = random_mesh(&mut rng);
        let mut image = m.clone();
        image.vertices.iter_mut().for_each(|p| *p = swap_scale(*p));
        // Triangles rewound (the first vertex kept: same main frame).
        let mut reversed = m.clone();
        reversed
            .faces
            .iter_mut()
            .filter(|f| f.len() == 3)
            .for_each(|f| f.swap(1, 2));
        for _ in 0..4 {
            let l = random_line(&mut rng, &m);
            let natives = random_natives(&mut rng, &m);
            let eps = [0.0, 0.0625, 0.25, 0.5][rng.below(4) as usize];
            let c = cast_ok(&m, l, &natives, eps);
            let il = Line::new(swap_scale(l.origin), swap_scale(l.through));
            assert_eq!(c, cast_ok(&image, il, &natives, 2.0 * eps), "{m:?} {l:?}");
            assert_eq!(c, cast_ok(&reversed, l, &natives, eps), "{m:?} {l:?}");
            let lit = segment_blocked(&m, l.origin, l.through, eps);
            let ilit = segment_blocked(&image, il.origin, il.through, 2.0 * eps);
            assert_eq!(lit, ilit);
            blocked += usize::from(c.blocker.is_some());
            fanned += usize::from(c.blocker.as_ref().is_some_and(|b| b.closing.len() > 1));
            generated += usize::from(!c.generators.is_empty());
        }
    }
    // The sample exercises every branch.
    assert!(
        blocked > 60 && fanned > 8 && generated > 100,
        "{blocked} {fanned} {generated}"
    );
}
