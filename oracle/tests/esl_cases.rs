//! Hand-made VV, VEE, E4 and directional configurations (§3.2), including
//! the degenerate and "report is wrong" cases of the E4 pencil.

use epsvis_oracle::{
    Degeneracy, Dir, EdgeMeet, EslCandidate, P3, QSqrt, Rational, Segment, Sign, Transversals, dee, dv, e4, see, sv,
    transversals4, vee, vv,
};

use EdgeMeet::{AtA, AtB, Interior};

/// The segment `p ± t d`.
fn seg(p: P3, d: P3, t: f64) -> Segment {
    let at = |s: f64| [0, 1, 2].map(|i| p[i] + s * d[i]);
    [at(-t), at(t)]
}

fn lines_of(t: Transversals) -> Vec<epsvis_oracle::ExactLine> {
    match t {
        Transversals::Lines(l) => l,
        Transversals::Degenerate(d) => panic!("unexpected degeneracy {d:?}"),
    }
}

fn degeneracy(c: EslCandidate) -> Degeneracy {
    match c {
        EslCandidate::Degenerate(d) => d,
        other => panic!("expected a degeneracy, got {other:?}"),
    }
}

/// Every line of an E4 answer is real, has side exactly 0 with each segment
/// and its flags agree with the public on-edge test.
fn check_e4(edges: [Segment; 4], c: &EslCandidate) {
    for esl in c.lines() {
        let l = &esl.line;
        let uv = (0..3).fold(QSqrt::rational(Rational::new()), |s, i| &s + &(&l.u()[i] * &l.v()[i]));
        assert_eq!(uv.sign(), Sign::Zero, "imaginary line");
        for (e, m) in edges.iter().zip(&esl.meets) {
            assert_eq!(l.side_segment(e[0], e[1]), Ok(Sign::Zero));
            assert_eq!(l.meets_segment(e[0], e[1]), Ok(Some(*m)));
            assert!(
                l.segment_dist2(e[0], e[1])
                    .expect("finite")
                    .is_at_most(&Rational::new())
            );
        }
    }
}

/// The three lines of one ruling of `x² + y² − z² = 1` at θ = 0°, 90°, 180°.
fn three_ruling_lines() -> [Segment; 3] {
    [
        seg([1.0, 0.0, 0.0], [0.0, 1.0, 1.0], 10.0),
        seg([0.0, 1.0, 0.0], [-1.0, 0.0, 1.0], 10.0),
        seg([-1.0, 0.0, 0.0], [0.0, -1.0, 1.0], 10.0),
    ]
}

fn with_fourth(s: Segment) -> [Segment; 4] {
    let [a, b, c] = three_ruling_lines();
    [a, b, c, s]
}

#[test]
fn e4_with_two_known_rational_transversals() {
    // Segments joining (p,0,0) on the x-axis to (0,q,1), extended a third
    // beyond each end: the transversals are the x-axis and y ↦ (0, y, 1).
    let mk = |p: f64, q: f64| -> Segment {
        let (a, b) = ([p, 0.0, 0.0], [0.0, q, 1.0]);
        let ext = |x: P3, y: P3| [0, 1, 2].map(|i| 2.0 * x[i] - y[i]);
        [ext(a, b), ext(b, a)]
    };
    let edges = [mk(1.0, 1.0), mk(2.0, -1.0), mk(-1.0, 3.0), mk(3.0, 2.0)];
    let c = e4(edges).expect("finite");
    check_e4(edges, &c);
    let lines = c.lines();
    assert_eq!(lines.len(), 2);
    assert!(lines.iter().all(|e| e.line.is_rational() && e.meets == [Interior; 4]));
    let on = |e: &epsvis_oracle::Esl, p: P3| e.line.contains(p).expect("finite");
    let x_axis = lines
        .iter()
        .filter(|e| on(e, [0.0; 3]) && on(e, [5.0, 0.0, 0.0]))
        .count();
    let upper = lines
        .iter()
        .filter(|e| on(e, [0.0, 0.0, 1.0]) && on(e, [0.0, -3.0, 1.0]))
        .count();
    assert_eq!((x_axis, upper), (1, 1));
}

#[test]
fn e4_negative_discriminant_has_no_real_transversal() {
    // The z-axis misses the hyperboloid: no line of the other ruling meets it.
    let edges = with_fourth([[0.0, 0.0, -10.0], [0.0, 0.0, 10.0]]);
    assert!(lines_of(transversals4(edges).expect("finite")).is_empty());
    assert!(matches!(e4(edges), Ok(EslCandidate::None)));
}

#[test]
fn e4_zero_discriminant_gives_one_rational_line() {
    // Tangent to the hyperboloid at (2, 1, 2): the only transversal is the
    // other-ruling line (t, 1, t) through the tangency point.
    let edges = with_fourth(seg([2.0, 1.0, 2.0], [4.0, 2.0, 5.0], 2.0));
    let c = e4(edges).expect("finite");
    check_e4(edges, &c);
    let [esl] = c.lines() else {
        panic!("one line expected: {c:?}")
    };
    assert!(esl.line.is_rational());
    assert_eq!(esl.line.contains([0.0, 1.0, 0.0]), Ok(true));
    assert_eq!(esl.line.contains([2.0, 1.0, 2.0]), Ok(true));
    assert!(!esl.through_endpoint());
}

/// The x of a line's point at z = 1/2 (from its f64 points); y must be ≈ 0.
fn x_at_half(l: &epsvis_oracle::ExactLine) -> f64 {
    let (p, q) = l.to_f64_points();
    let t = (0.5 - p[2]) / (q[2] - p[2]);
    let at = [0, 1, 2].map(|i| p[i] + t * (q[i] - p[i]));
    assert!(at[1].abs() < 1e-12, "{at:?}");
    at[0]
}

#[test]
fn e4_irrational_pair_in_q_sqrt_5() {
    // y = 0, z = 1/2 cuts the hyperboloid at x = ±√5/2.
    let edges = with_fourth([[-2.0, 0.0, 0.5], [2.0, 0.0, 0.5]]);
    let c = e4(edges).expect("finite");
    check_e4(edges, &c);
    let h = 5f64.sqrt() / 2.0;
    let mut xs: Vec<f64> = c.lines().iter().map(|e| x_at_half(&e.line)).collect();
    xs.sort_by(f64::total_cmp);
    assert!((xs[0] + h).abs() < 1e-12 && (xs[1] - h).abs() < 1e-12, "{xs:?}");
    for e in c.lines() {
        let d = e.line.radicand().expect("irrational");
        let r = Rational::from(d / 5u32);
        assert!(
            r.numer().is_perfect_square() && r.denom().is_perfect_square(),
            "Δ ∈ 5·Q²: {d}"
        );
        // Exact distance to the f64 rounding of its crossing point: tiny, not 0.
        let near = [x_at_half(&e.line).signum() * h, 0.0, 0.5];
        let d2 = e.line.point_dist2(near).expect("finite");
        assert!(d2.cmp_rational(&Rational::new()).is_gt());
        assert!(d2.is_at_most(&Rational::from((1, 1u64 << 60))));
        assert!(d2.within(1e-9, 0.0).expect("finite"));
        let far = [-near[0], 0.0, 0.5];
        assert!(
            !e.line
                .point_dist2(far)
                .expect("finite")
                .within(0.5, 0.0)
                .expect("finite")
        );
    }
    // A fourth segment on x ≥ 0 keeps only the +√5/2 conjugate.
    let half = with_fourth([[0.0, 0.0, 0.5], [2.0, 0.0, 0.5]]);
    let c = e4(half).expect("finite");
    check_e4(half, &c);
    let [esl] = c.lines() else { panic!("one line expected") };
    assert!((x_at_half(&esl.line) - h).abs() < 1e-12);
    assert_eq!(lines_of(transversals4(half).expect("finite")).len(), 2);
}

#[test]
fn e4_transversals_parallel_to_edges_miss_them() {
    // A secant meeting the hyperboloid at (1,−1,1) and (−2,−1,2): both
    // other-ruling lines there are parallel to one of the three ruling lines.
    let edges = with_fourth(seg([1.0, -1.0, 1.0], [-3.0, 0.0, 1.0], 3.0));
    let t = lines_of(transversals4(edges).expect("finite"));
    assert_eq!(t.len(), 2);
    assert!(t.iter().all(|l| l.is_rational()));
    assert!(matches!(e4(edges), Ok(EslCandidate::None)));
    for l in &t {
        let misses = edges.iter().filter(|e| l.meets_segment(e[0], e[1]) == Ok(None)).count();
        assert_eq!(misses, 1);
    }
}

#[test]
fn e4_with_two_parallel_edges() {
    // E1 ∥ E2 in z = 0: one transversal in their plane, one parallel to them.
    let edges = [
        [[-10.0, 0.0, 0.0], [10.0, 0.0, 0.0]],
        [[-10.0, 1.0, 0.0], [10.0, 1.0, 0.0]],
        [[1.0, 0.0, -1.0], [1.0, 1.0, 1.0]],
        [[-2.0, -1.0, -1.0], [-2.0, 1.5, 1.0]],
    ];
    let t = lines_of(transversals4(edges).expect("finite"));
    assert_eq!(t.len(), 2);
    let c = e4(edges).expect("finite");
    check_e4(edges, &c);
    let [esl] = c.lines() else { panic!("one line expected") };
    assert_eq!(esl.meets, [Interior; 4]);
    assert_eq!(esl.line.contains([-5.0, 0.0, 0.0]), Ok(true));
    assert_eq!(esl.line.contains([7.0, 1.0, 0.0]), Ok(true));
    // The other one is (t, 2/3, 1/3): direction x, missing E1 and E2.
    let parallel = t
        .iter()
        .find(|l| l.u()[1].is_zero() && l.u()[2].is_zero())
        .expect("∥ x");
    let (p, _) = parallel.to_f64_points();
    assert!((p[1] - 2.0 / 3.0).abs() < 1e-15 && (p[2] - 1.0 / 3.0).abs() < 1e-15);
    assert_eq!(parallel.meets_segment(edges[0][0], edges[0][1]), Ok(None));
    assert_eq!(parallel.side_segment(edges[0][0], edges[0][1]), Ok(Sign::Zero));
}

#[test]
fn e4_discards_the_line_at_infinity() {
    // Four horizontal skew lines: the line at infinity of horizontal planes
    // meets them all; the one finite transversal is (t, 0, t + 1).
    let edges = [
        seg([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], 10.0),
        seg([0.0, 0.0, 1.0], [0.0, 1.0, 0.0], 10.0),
        seg([1.0, 0.0, 2.0], [1.0, 1.0, 0.0], 10.0),
        seg([0.0, 2.0, 3.0], [1.0, -1.0, 0.0], 10.0),
    ];
    let t = lines_of(transversals4(edges).expect("finite"));
    let [l] = t.as_slice() else {
        panic!("one finite line expected: {t:?}")
    };
    assert_eq!(l.contains([-1.0, 0.0, 0.0]), Ok(true));
    assert_eq!(l.contains([2.0, 0.0, 3.0]), Ok(true));
    let c = e4(edges).expect("finite");
    check_e4(edges, &c);
    assert_eq!(c.lines().len(), 1);
}

#[test]
fn e4_degenerate_configurations() {
    let star = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
    let through_origin = star.map(|d| seg([0.0; 3], d, 1.0));
    assert_eq!(
        degeneracy(e4(through_origin).expect("finite")),
        Degeneracy::KernelDimension(3)
    );
    let coplanar = [
        seg([0.0; 3], [1.0, 0.0, 0.0], 1.0),
        seg([0.0, 1.0, 0.0], [1.0, 2.0, 0.0], 1.0),
        seg([3.0, 0.0, 0.0], [-1.0, 5.0, 0.0], 1.0),
        seg([0.0, -2.0, 0.0], [7.0, 1.0, 0.0], 1.0),
    ];
    assert_eq!(
        degeneracy(e4(coplanar).expect("finite")),
        Degeneracy::KernelDimension(3)
    );
    // A fourth line of the same ruling (θ = 270°): infinitely many transversals.
    let regulus = with_fourth(seg([0.0, -1.0, 0.0], [1.0, 0.0, 1.0], 10.0));
    assert_eq!(degeneracy(e4(regulus).expect("finite")), Degeneracy::KernelDimension(3));
    // Three sides of a triangle and an edge piercing its plane: the kernel
    // is the pencil through the piercing point, all real (q ≡ 0).
    let triangle = [
        [[0.0, 0.0, 0.0], [4.0, 0.0, 0.0]],
        [[4.0, 0.0, 0.0], [0.0, 4.0, 0.0]],
        [[0.0, 4.0, 0.0], [0.0, 0.0, 0.0]],
        [[1.0, 1.0, -1.0], [1.0, 1.0, 1.0]],
    ];
    assert_eq!(degeneracy(e4(triangle).expect("finite")), Degeneracy::LineFamily);
    let doubled = [triangle[0], triangle[0], triangle[1], triangle[3]];
    assert_eq!(degeneracy(e4(doubled).expect("finite")), Degeneracy::KernelDimension(3));
    let point = [triangle[0], triangle[1], triangle[2], [[1.0; 3], [1.0; 3]]];
    assert_eq!(degeneracy(e4(point).expect("finite")), Degeneracy::ZeroLengthEdge);
    let nan = [triangle[0], triangle[1], triangle[2], [[f64::NAN; 3], [1.0; 3]]];
    assert!(e4(nan).is_err());
}

#[test]
fn e4_through_endpoints_is_flagged() {
    // The skew quadrilateral 0-1-2-3 of a tetrahedron: transversals are the
    // diagonals 02 and 13, through the endpoints.
    let p: [P3; 4] = [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let edges = [[p[0], p[1]], [p[1], p[2]], [p[2], p[3]], [p[3], p[0]]];
    let c = e4(edges).expect("finite");
    check_e4(edges, &c);
    assert_eq!(c.lines().len(), 2);
    assert!(c.lines().iter().all(|e| e.through_endpoint()));
    let d02 = c
        .lines()
        .iter()
        .find(|e| e.line.contains(p[0]) == Ok(true))
        .expect("02");
    assert_eq!(d02.meets, [AtA, AtB, AtA, AtB]);
}

#[test]
fn vv_and_point_light_forms() {
    let [e] = vv([0.0; 3], [1.0, 2.0, 3.0])
        .expect("finite")
        .lines()
        .to_vec()
        .try_into()
        .expect("one");
    assert_eq!(e.line.contains([2.0, 4.0, 6.0]), Ok(true));
    assert!(e.meets.is_empty() && !e.through_endpoint());
    assert_eq!(e.line.to_f64_points(), ([0.0; 3], [1.0, 2.0, 3.0]));
    assert_eq!(
        degeneracy(vv([1.0; 3], [1.0; 3]).expect("finite")),
        Degeneracy::CoincidentPoints
    );
    assert_eq!(
        degeneracy(sv([1.0; 3], [1.0; 3]).expect("finite")),
        Degeneracy::CoincidentPoints
    );
    assert!(vv([f64::INFINITY, 0.0, 0.0], [1.0; 3]).is_err());
}

/// V = 0 and two skew edges crossing the diagonal (1,1,1) at (1,1,1) and (2,2,2).
const E1: Segment = [[0.0, 1.0, 1.0], [2.0, 1.0, 1.0]];
const E2: Segment = [[2.0, 1.0, 3.0], [2.0, 3.0, 1.0]];

#[test]
fn vee_apparent_intersection() {
    let c = vee([0.0; 3], E1, E2).expect("finite");
    let [e] = c.lines() else { panic!("one line") };
    assert_eq!(e.meets, [Interior, Interior]);
    assert_eq!(e.line.contains([3.0, 3.0, 3.0]), Ok(true));
    for (s, m) in [E1, E2].iter().zip(&e.meets) {
        assert_eq!(e.line.meets_segment(s[0], s[1]), Ok(Some(*m)));
    }
    // The same from a point light.
    assert_eq!(see([0.0; 3], E1, E2).expect("finite").lines().len(), 1);
    // An edge stopping short of the line: no VEE.
    let short = [[2.0, 1.0, 1.0], [3.0, 1.0, 1.0]];
    assert!(matches!(vee([0.0; 3], short, E2), Ok(EslCandidate::None)));
}

#[test]
fn vee_through_an_endpoint_is_flagged() {
    let e2 = [[2.0, 2.0, 2.0], [2.0, 3.0, 1.0]];
    let c = vee([0.0; 3], E1, e2).expect("finite");
    let [e] = c.lines() else { panic!("one line") };
    assert_eq!(e.meets, [Interior, AtA]);
    assert!(e.through_endpoint());
    let e1 = [[3.0, 1.0, 1.0], [1.0, 1.0, 1.0]];
    assert_eq!(vee([0.0; 3], e1, e2).expect("finite").lines()[0].meets, [AtB, AtA]);
}

#[test]
fn vee_degenerate_and_parallel() {
    let coplanar = vee(
        [0.0; 3],
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        [[2.0, 0.0, 0.0], [0.0, 3.0, 0.0]],
    );
    assert_eq!(degeneracy(coplanar.expect("finite")), Degeneracy::Coplanar);
    let on_line = vee([4.0, 1.0, 1.0], E1, E2);
    assert_eq!(degeneracy(on_line.expect("finite")), Degeneracy::PointOnEdgeLine);
    let zero = vee([0.0; 3], [[1.0; 3], [1.0; 3]], E2);
    assert_eq!(degeneracy(zero.expect("finite")), Degeneracy::ZeroLengthEdge);
    // E2 parallel to the apparent line (1,1,1): it meets E2's line only at
    // infinity, so no VEE although the planes are transverse.
    let parallel = [[0.0, 1.0, 0.0], [1.0, 2.0, 1.0]];
    assert!(matches!(vee([0.0; 3], E1, parallel), Ok(EslCandidate::None)));
}

#[test]
fn directional_forms() {
    let up = Dir::Vector([0.0, 0.0, 2.0]);
    let [e] = dv(up, [1.0, 2.0, 3.0])
        .expect("finite")
        .lines()
        .to_vec()
        .try_into()
        .expect("one");
    assert_eq!(e.line.contains([1.0, 2.0, -9.0]), Ok(true));
    let e1 = [[-1.0, 0.0, 5.0], [1.0, 0.0, 7.0]];
    let e2 = [[0.0, -1.0, 0.0], [0.0, 1.0, 3.0]];
    let c = dee(up, e1, e2).expect("finite");
    let [e] = c.lines() else { panic!("one line") };
    assert_eq!(e.meets, [Interior, Interior]);
    assert!(e.line.contains([0.0, 0.0, 0.0]) == Ok(true) && e.line.u()[2].sign() == Sign::Positive);
    let down = dee(Dir::Points([0.0; 3], [0.0, 0.0, -1.0]), e1, e2).expect("finite");
    assert_eq!(down.lines()[0].line.u()[2].sign(), Sign::Negative);
    let along = dee(up, [[0.0; 3], [0.0, 0.0, 1.0]], e2).expect("finite");
    assert_eq!(degeneracy(along), Degeneracy::EdgeAlongDirection);
    let same_proj = dee(up, [[0.0; 3], [1.0, 0.0, 0.0]], [[2.0, 0.0, 4.0], [3.0, 0.0, 1.0]]);
    assert_eq!(degeneracy(same_proj.expect("finite")), Degeneracy::Coplanar);
    let apart = dee(up, [[0.0; 3], [1.0, 0.0, 0.0]], [[2.0, 1.0, 4.0], [3.0, 1.0, 1.0]]);
    assert!(matches!(apart, Ok(EslCandidate::None)));
    let short = dee(up, [[0.5, 0.0, 5.0], [1.0, 0.0, 7.0]], e2).expect("finite");
    assert!(matches!(short, EslCandidate::None));
    assert!(dv(Dir::Vector([0.0; 3]), [0.0; 3]).is_err());
}
