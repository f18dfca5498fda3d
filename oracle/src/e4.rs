//! E4: the real transversals of four segments' supporting lines (§3.2,
//! after Teller), exactly.
//!
//! A line `X = (u, v)` meets (or is parallel to) the supporting line
//! `L_i = (u_i, v_i)` iff `side(X, L_i) = v_i·u + u_i·v = 0`: a 4×6 linear
//! system. Its rank is computed by exact (fraction-free) Gaussian
//! elimination; rank 4 leaves a pencil `X1 + λ X2` (coprime integer vectors
//! after scaling each row), whose real members are the roots of the reality
//! quadratic `q(λ) = (u1 + λu2)·(v1 + λv2) = aλ² + bλ + c`.
//!
//! Unlike the report's claims: `Δ = b² − 4ac` may be negative (no real
//! transversal); `X1` and `X2` may both be real, and then every combination
//! is real iff they meet (`q ≡ 0`, a one-parameter family, reported as
//! degenerate); `a = 0` gives a root at infinity (`X2` itself). Real members
//! with `u = 0` are lines at infinity and are discarded.

use rug::{Integer, Rational};

use crate::error::OracleError;
use crate::esl::{Degeneracy, Esl, EslCandidate, ExactSegment, Segment, exact_segment, midpoint};
use crate::exact_number::{V3, cross, sub};
use crate::plucker::{ExactLine, QV3};
use crate::qsqrt::QSqrt;

/// A rational vector of the 6-dimensional Plücker space, `(u, v)`.
type V6 = [Rational; 6];

/// An integer vector of the Plücker space.
type I6 = [Integer; 6];

/// The real transversals of four supporting lines, before the on-edge tests.
#[derive(Clone, Debug)]
pub enum Transversals {
    /// Zero, one or two real lines (at finite distance) meeting or parallel
    /// to each of the four supporting lines.
    Lines(Vec<ExactLine>),
    /// A degenerate configuration (kernel dimension > 2 or `q ≡ 0`).
    Degenerate(Degeneracy),
}

/// One edge of an E4 system: the segment and its side row `(v_i, u_i)`
/// scaled to coprime integers.
#[derive(Clone, Debug)]
pub(crate) struct E4Edge {
    seg: ExactSegment,
    row: I6,
}

impl E4Edge {
    /// The edge and its row.
    pub(crate) fn new(seg: ExactSegment) -> Self {
        let u = sub(&seg[1], &seg[0]);
        let [v0, v1, v2] = cross(&seg[0], &seg[1]);
        let [u0, u1, u2] = u;
        let row = integral(&[v0, v1, v2, u0, u1, u2]);
        Self { seg, row }
    }
}

/// A real member of the pencil: `alpha + beta √d` (rational when `beta` is
/// `None`).
#[derive(Clone, Debug)]
struct Root {
    alpha: I6,
    beta: Option<(I6, Integer)>,
}

/// The real members of the pencil `X1 + λX2`.
#[derive(Clone, Debug)]
enum Pencil {
    /// Every member is real.
    Family,
    /// The finite roots in order, then the root at infinity.
    Roots(Vec<Root>),
}

/// The real transversals of the supporting lines of four segments.
pub fn transversals4(edges: [Segment; 4]) -> Result<Transversals, OracleError> {
    let ex = exact_edges(edges)?;
    Ok(transversals_exact([&ex[0], &ex[1], &ex[2], &ex[3]]))
}

/// E4: the lines meeting all four closed segments, with how they meet each.
///
/// Lines through an endpoint are kept and flagged ([`Esl::through_endpoint`]).
pub fn e4(edges: [Segment; 4]) -> Result<EslCandidate, OracleError> {
    let ex = exact_edges(edges)?;
    Ok(e4_exact([&ex[0], &ex[1], &ex[2], &ex[3]]))
}

/// The four exact edges.
fn exact_edges(edges: [Segment; 4]) -> Result<[E4Edge; 4], OracleError> {
    let [a, b, c, d] = edges;
    let e = |s: Segment| Ok::<_, OracleError>(E4Edge::new(exact_segment(s)?));
    Ok([e(a)?, e(b)?, e(c)?, e(d)?])
}

/// Exact E4: the transversals, then the on-edge test of each edge (the side
/// is zero by construction).
pub(crate) fn e4_exact(edges: [&E4Edge; 4]) -> EslCandidate {
    let lines = match transversals_exact(edges) {
        Transversals::Degenerate(d) => return EslCandidate::Degenerate(d),
        Transversals::Lines(l) => l,
    };
    let esls = lines
        .into_iter()
        .filter_map(|line| {
            let meets = edges.iter().map(|e| line.meet_coplanar(&e.seg[0], &e.seg[1]));
            let meets: Option<Vec<_>> = meets.collect();
            Some(Esl { line, meets: meets? })
        })
        .collect();
    EslCandidate::from_lines(esls)
}

/// Exact transversals of the supporting lines.
pub(crate) fn transversals_exact(edges: [&E4Edge; 4]) -> Transversals {
    if edges.iter().any(|e| e.seg[0] == e.seg[1]) {
        return Transversals::Degenerate(Degeneracy::ZeroLengthEdge);
    }
    let [x1, x2] = match kernel2(edges.map(|e| e.row.clone()).to_vec()) {
        Ok(basis) => basis,
        Err(dim) => return Transversals::Degenerate(Degeneracy::KernelDimension(dim)),
    };
    let anchors = [midpoint(&edges[0].seg), midpoint(&edges[3].seg)];
    match real_members(&x1, &x2) {
        Pencil::Family => Transversals::Degenerate(Degeneracy::LineFamily),
        Pencil::Roots(roots) => Transversals::Lines(roots.iter().filter_map(|r| root_line(r, &anchors)).collect()),
    }
}

/// `x` scaled by a positive rational to coprime integers (zero stays zero).
fn integral(x: &V6) -> I6 {
    let mut l = Integer::from(1);
    x.iter().for_each(|c| l.lcm_mut(c.denom()));
    let out: I6 = x.clone().map(|c| {
        let (n, d) = c.into_numer_denom();
        n * Integer::from(&l / &d)
    });
    primitive(out)
}

/// `x` divided by the gcd of its entries.
fn primitive(mut x: I6) -> I6 {
    let mut g = Integer::new();
    x.iter().for_each(|c| g.gcd_mut(c));
    if g > 1 {
        x.iter_mut().for_each(|c| c.div_exact_mut(&g));
    }
    x
}

/// Fraction-free (Bareiss) forward elimination with row pivoting: `m`
/// becomes an integer echelon form with the same row space; returns the
/// pivot columns (their number is the rank).
fn bareiss(m: &mut [I6]) -> Vec<usize> {
    let mut pivots = Vec::new();
    let mut prev = Integer::from(1);
    for col in 0..6 {
        let r = pivots.len();
        if r == m.len() {
            break;
        }
        let Some(p) = (r..m.len()).find(|&i| !m[i][col].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        let (top, rest) = m.split_at_mut(r + 1);
        let pivot_row = &top[r];
        for row in rest.iter_mut() {
            for j in col + 1..6 {
                let x = Integer::from(&pivot_row[col] * &row[j]) - Integer::from(&row[col] * &pivot_row[j]);
                row[j] = x.div_exact(&prev);
            }
            row[col] = Integer::new();
        }
        prev = pivot_row[col].clone();
        pivots.push(col);
    }
    pivots
}

/// A basis of the kernel when it has dimension exactly 2 (rank 4), as
/// coprime integer vectors, else the kernel dimension.
fn kernel2(mut m: Vec<I6>) -> Result<[I6; 2], u8> {
    let pivots = bareiss(&mut m);
    if pivots.len() != 4 {
        return Err(6 - pivots.len() as u8);
    }
    let free: Vec<usize> = (0..6).filter(|c| !pivots.contains(c)).collect();
    // x_f = the last Bareiss pivot = ±det(M_P) makes the solution integral
    // (Cramer), so each back-substitution quotient is exact.
    let det = m[3][pivots[3]].clone();
    let basis = |f: usize| -> I6 {
        let mut x: I6 = Default::default();
        x[f] = det.clone();
        for (row, &p) in m.iter().zip(&pivots).rev() {
            let mut s = Integer::new();
            for j in (p + 1..6).filter(|&j| !row[j].is_zero() && !x[j].is_zero()) {
                s += Integer::from(&x[j] * &row[j]);
            }
            x[p] = (-s).div_exact(&row[p]);
        }
        primitive(x)
    };
    Ok([basis(free[0]), basis(free[1])])
}

/// `u_x · v_y`.
fn uv(x: &I6, y: &I6) -> Integer {
    let mut s = Integer::from(&x[0] * &y[3]);
    s += Integer::from(&x[1] * &y[4]);
    s += Integer::from(&x[2] * &y[5]);
    s
}

/// `s x + t y`.
fn combine(s: &Integer, x: &I6, t: &Integer, y: &I6) -> I6 {
    [0, 1, 2, 3, 4, 5].map(|i| Integer::from(s * &x[i]) + Integer::from(t * &y[i]))
}

/// The real members of the pencil `X1 + λX2` (see the module doc).
fn real_members(x1: &I6, x2: &I6) -> Pencil {
    let a = uv(x2, x2);
    let b = uv(x1, x2) + uv(x2, x1);
    let c = uv(x1, x1);
    let rational = |alpha: I6| Root {
        alpha: primitive(alpha),
        beta: None,
    };
    if a.is_zero() {
        if b.is_zero() {
            // c = 0: every member real; c ≠ 0: only λ = ∞.
            return if c.is_zero() {
                Pencil::Family
            } else {
                Pencil::Roots(vec![rational(x2.clone())])
            };
        }
        // λ = −c/b, scaled by b: b X1 − c X2; and λ = ∞ (X2 is real).
        let finite = combine(&b, x1, &Integer::from(-&c), x2);
        return Pencil::Roots(vec![rational(finite), rational(x2.clone())]);
    }
    let disc = Integer::from(b.square_ref()) - Integer::from(&a * &c) * 4u32;
    if disc.is_negative() {
        return Pencil::Roots(Vec::new());
    }
    // λ = (−b ± √Δ)/(2a), scaled by 2a: (2a X1 − b X2) ± √Δ X2.
    let base = combine(&Integer::from(&a * 2u32), x1, &Integer::from(-&b), x2);
    if disc.is_zero() {
        return Pencil::Roots(vec![rational(base)]);
    }
    if disc.is_perfect_square() {
        let s = disc.sqrt();
        let one = Integer::from(1);
        let plus = combine(&one, &base, &s, x2);
        let minus = combine(&one, &base, &Integer::from(-&s), x2);
        return Pencil::Roots(vec![rational(plus), rational(minus)]);
    }
    let neg = x2.clone().map(|c| -c);
    Pencil::Roots(vec![
        Root {
            alpha: base.clone(),
            beta: Some((x2.clone(), disc.clone())),
        },
        Root {
            alpha: base,
            beta: Some((neg, disc)),
        },
    ])
}

/// `(u, v)` of an integer Plücker vector, as rationals.
fn split(x: &I6) -> (V3, V3) {
    let [a, b, c, d, e, f] = x.clone().map(Rational::from);
    ([a, b, c], [d, e, f])
}

/// The line of a real root, or `None` for a line at infinity (`u = 0`).
fn root_line(r: &Root, anchors: &[V3; 2]) -> Option<ExactLine> {
    let u_zero = |x: &I6| x[..3].iter().all(Integer::is_zero);
    let Some((beta, d)) = &r.beta else {
        let (u, v) = split(&r.alpha);
        return (!u_zero(&r.alpha)).then(|| ExactLine::from_rational(&u, &v, anchors.clone()));
    };
    if u_zero(&r.alpha) && u_zero(beta) {
        return None; // √d is irrational: u = 0 iff both parts vanish
    }
    let ((ua, va), (ub, vb)) = (split(&r.alpha), split(beta));
    let d = Rational::from(d);
    let lift = |x: &V3, y: &V3| -> QV3 {
        [0, 1, 2].map(|i| QSqrt::new(x[i].clone(), y[i].clone(), d.clone()).expect("Δ > 0"))
    };
    Some(ExactLine::from_coords(lift(&ua, &ub), lift(&va, &vb), anchors.clone()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(x: i64) -> Integer {
        Integer::from(x)
    }

    /// The Plücker vector of the line through two integer points.
    fn line(p: [i64; 3], q: [i64; 3]) -> I6 {
        let u = [0, 1, 2].map(|i| q[i] - p[i]);
        let v = [
            p[1] * q[2] - p[2] * q[1],
            p[2] * q[0] - p[0] * q[2],
            p[0] * q[1] - p[1] * q[0],
        ];
        [u[0], u[1], u[2], v[0], v[1], v[2]].map(r)
    }

    /// An imaginary vector: u = (1, 0, 0), v = (1, 0, 0), u·v = 1.
    fn imaginary() -> I6 {
        [1, 0, 0, 1, 0, 0].map(r)
    }

    fn roots(p: Pencil) -> Vec<Root> {
        match p {
            Pencil::Roots(r) => r,
            Pencil::Family => panic!("unexpected family"),
        }
    }

    #[test]
    fn two_real_skew_lines_give_both_roots() {
        let x1 = line([0, 0, 0], [1, 0, 0]);
        let x2 = line([0, 0, 1], [0, 1, 1]);
        let rs = roots(real_members(&x1, &x2));
        assert_eq!(rs.len(), 2);
        // b X1 − c X2 with b = −1, c = 0 is −X1; the second is X2.
        assert_eq!(rs[0].alpha, x1.clone().map(|c| -c));
        assert_eq!(rs[1].alpha, x2);
    }

    #[test]
    fn two_real_meeting_lines_are_a_family() {
        let x1 = line([0, 0, 0], [1, 0, 0]);
        let x2 = line([0, 0, 0], [0, 1, 0]);
        assert!(matches!(real_members(&x1, &x2), Pencil::Family));
    }

    #[test]
    fn root_at_infinity_with_a_finite_one() {
        // X2 real, X1 imaginary, b = u1·v2 + u2·v1 = 1: a = 0.
        let x2 = line([0, 0, 0], [0, 1, 0]); // u = (0,1,0), v = 0
        let x1 = [1, 1, 0, 0, 1, 0].map(r); // u·v = 1
        let rs = roots(real_members(&x1, &x2));
        assert_eq!(rs.len(), 2);
        assert_eq!(rs[0].alpha, [1, 0, 0, 0, 1, 0].map(r)); // X1 − X2, real
        assert_eq!(uv(&rs[0].alpha, &rs[0].alpha), 0);
        assert_eq!(rs[1].alpha, x2);
    }

    #[test]
    fn only_the_root_at_infinity() {
        // X2 real, X1 imaginary with b = 0: u1·v2 + u2·v1 = 0.
        let x2 = line([0, 0, 0], [0, 1, 0]);
        let rs = roots(real_members(&imaginary(), &x2));
        assert_eq!(rs.len(), 1);
        assert_eq!(rs[0].alpha, x2);
    }

    #[test]
    fn negative_zero_and_irrational_discriminants() {
        // X1 = (e1, e1) is imaginary: c = 1.
        let x2 = [0, 1, 0, 0, -1, 0].map(r); // a = −1, b = 0: Δ = 4, a square
        let rs = roots(real_members(&imaginary(), &x2));
        assert_eq!(rs.len(), 2);
        assert!(rs.iter().all(|x| x.beta.is_none() && uv(&x.alpha, &x.alpha) == 0));
        let x2 = [0, 1, 0, 0, 1, 0].map(r); // a = 1, b = 0: Δ = −4
        assert!(roots(real_members(&imaginary(), &x2)).is_empty());
        let x2 = [0, 1, 0, 2, 1, 0].map(r); // a = 1, b = 2: Δ = 0, λ = −1
        let rs = roots(real_members(&imaginary(), &x2));
        assert_eq!(rs.len(), 1);
        assert_eq!(rs[0].alpha, [1, -1, 0, -1, -1, 0].map(r)); // X1 − X2
        let x2 = [0, 1, 0, 0, -2, 0].map(r); // a = −2, b = 0: Δ = 8, irrational
        let rs = roots(real_members(&imaginary(), &x2));
        assert_eq!(rs.len(), 2);
        assert!(rs.iter().all(|r| r.beta.as_ref().is_some_and(|(_, d)| *d == 8)));
        // Its lines are real in Q(√8) and conjugate.
        let o = [0, 0, 0].map(Rational::from);
        let lines: Vec<_> = rs
            .iter()
            .filter_map(|x| root_line(x, &[o.clone(), o.clone()]))
            .collect();
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].u()[1], lines[1].u()[1].conjugate());
    }

    #[test]
    fn kernel_of_small_systems() {
        let rows = vec![
            [1, 2, 3, 4, 5, 6].map(r),
            [2, 4, 6, 8, 10, 12].map(r),
            [0, 0, 1, 0, 0, 0].map(r),
        ];
        assert_eq!(kernel2(rows).err(), Some(4));
        let id: Vec<I6> = (0..4)
            .map(|i| [0, 1, 2, 3, 4, 5].map(|j| r(i64::from(i == j))))
            .collect();
        let [k1, k2] = kernel2(id).expect("rank 4");
        assert_eq!(k1, [0, 0, 0, 0, 1, 0].map(r));
        assert_eq!(k2, [0, 0, 0, 0, 0, 1].map(r));
        // A full-rank system with fractions and a zero leading column block.
        let h = |n: i64, d: i64| Rational::from((n, d));
        let rows: Vec<V6> = vec![
            [h(0, 1), h(3, 1), h(0, 1), h(-5, 4), h(7, 1), h(1, 8)],
            [h(0, 1), h(6, 1), h(2, 3), h(1, 1), h(-1, 1), h(0, 1)],
            [h(0, 1), h(0, 1), h(0, 1), h(0, 1), h(3, 7), h(9, 1)],
            [h(0, 1), h(9, 1), h(0, 1), h(1, 1), h(1, 1), h(1, 1)],
        ];
        let ints: Vec<I6> = rows.iter().map(integral).collect();
        let basis = kernel2(ints.clone()).expect("rank 4");
        for k in &basis {
            for row in &rows {
                let dot = row
                    .iter()
                    .zip(k)
                    .fold(Rational::new(), |s, (a, b)| s + Rational::from(a * b));
                assert_eq!(dot, 0);
            }
        }
        assert_eq!(basis[0], [1, 0, 0, 0, 0, 0].map(r));
        assert_eq!(kernel2(ints[..3].to_vec()).err(), Some(3));
        assert_eq!(
            integral(&[h(1, 2), h(-3, 4), h(0, 1), h(0, 1), h(0, 1), h(5, 2)]),
            [2, -3, 0, 0, 0, 10].map(r)
        );
    }
}
