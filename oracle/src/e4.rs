//! E4: the real transversals of four segments' supporting lines (§3.2,
//! after Teller), exactly.
//!
//! A line `X = (u, v)` meets (or is parallel to) the supporting line
//! `L_i = (u_i, v_i)` iff `side(X, L_i) = v_i·u + u_i·v = 0`: a 4×6 linear
//! system. Its rank is computed by exact Gaussian elimination; rank 4 leaves
//! a pencil `X1 + λ X2`, whose real members are the roots of the reality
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
use crate::exact_number::{V3, cross, dot, is_zero, sub};
use crate::plucker::{ExactLine, QV3};
use crate::qsqrt::{QSqrt, rational_sqrt};

/// A vector of the 6-dimensional Plücker space, `(u, v)`.
type V6 = [Rational; 6];

/// The real transversals of four supporting lines, before the on-edge tests.
#[derive(Clone, Debug)]
pub enum Transversals {
    /// Zero, one or two real lines (at finite distance) meeting or parallel
    /// to each of the four supporting lines.
    Lines(Vec<ExactLine>),
    /// A degenerate configuration (kernel dimension > 2 or `q ≡ 0`).
    Degenerate(Degeneracy),
}

/// A real member of the pencil: `alpha + beta √d` (rational when `beta` is
/// `None`).
#[derive(Clone, Debug)]
struct Root {
    alpha: V6,
    beta: Option<(V6, Rational)>,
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
    Ok(transversals_exact(&ex))
}

/// E4: the lines meeting all four closed segments, with how they meet each.
///
/// Lines through an endpoint are kept and flagged ([`Esl::through_endpoint`]).
pub fn e4(edges: [Segment; 4]) -> Result<EslCandidate, OracleError> {
    let ex = exact_edges(edges)?;
    Ok(e4_exact(&ex))
}

/// The four exact segments.
fn exact_edges(edges: [Segment; 4]) -> Result<[ExactSegment; 4], OracleError> {
    let [a, b, c, d] = edges;
    Ok([exact_segment(a)?, exact_segment(b)?, exact_segment(c)?, exact_segment(d)?])
}

/// Exact E4 on exact segments.
pub(crate) fn e4_exact(edges: &[ExactSegment; 4]) -> EslCandidate {
    let lines = match transversals_exact(edges) {
        Transversals::Degenerate(d) => return EslCandidate::Degenerate(d),
        Transversals::Lines(l) => l,
    };
    let esls = lines
        .into_iter()
        .filter_map(|line| {
            let meets: Option<Vec<_>> = edges.iter().map(|e| line.meet_exact(&e[0], &e[1])).collect();
            Some(Esl { line, meets: meets? })
        })
        .collect();
    EslCandidate::from_lines(esls)
}

/// Exact transversals of the supporting lines.
pub(crate) fn transversals_exact(edges: &[ExactSegment; 4]) -> Transversals {
    if edges.iter().any(|e| e[0] == e[1]) {
        return Transversals::Degenerate(Degeneracy::ZeroLengthEdge);
    }
    let rows: Vec<V6> = edges.iter().map(side_row).collect();
    let [x1, x2] = match kernel2(&rows) {
        Ok(basis) => basis,
        Err(dim) => return Transversals::Degenerate(Degeneracy::KernelDimension(dim)),
    };
    let anchors = [midpoint(&edges[0]), midpoint(&edges[3])];
    match real_members(&x1, &x2) {
        Pencil::Family => Transversals::Degenerate(Degeneracy::LineFamily),
        Pencil::Roots(roots) => Transversals::Lines(
            roots
                .iter()
                .filter_map(|r| root_line(r, &anchors))
                .collect(),
        ),
    }
}

/// The row `(v_i, u_i)` of `side(·, L_i)` for the supporting line of `e`.
fn side_row(e: &ExactSegment) -> V6 {
    let u = sub(&e[1], &e[0]);
    let v = cross(&e[0], &e[1]);
    let [v0, v1, v2] = v;
    let [u0, u1, u2] = u;
    [v0, v1, v2, u0, u1, u2]
}

/// An integer vector of the Plücker space.
type I6 = [Integer; 6];

/// `x` scaled by a positive rational to coprime integers (zero stays zero).
fn integral(x: &V6) -> I6 {
    let mut l = Integer::from(1);
    x.iter().for_each(|c| l.lcm_mut(c.denom()));
    let mut out: I6 = x.clone().map(|c| {
        let (n, d) = c.into_numer_denom();
        n * Integer::from(&l / &d)
    });
    let mut g = Integer::new();
    out.iter().for_each(|c| g.gcd_mut(c));
    if g > 1 {
        out.iter_mut().for_each(|c| c.div_exact_mut(&g));
    }
    out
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
fn kernel2(rows: &[V6]) -> Result<[V6; 2], u8> {
    let mut m: Vec<I6> = rows.iter().map(integral).collect();
    let pivots = bareiss(&mut m);
    if pivots.len() != 4 {
        return Err(6 - pivots.len() as u8);
    }
    let free: Vec<usize> = (0..6).filter(|c| !pivots.contains(c)).collect();
    let basis = |f: usize| -> V6 {
        // Back substitution on the echelon form, with x_f = 1, other free 0.
        let mut x: V6 = Default::default();
        x[f] = Rational::from(1);
        for (row, &p) in m.iter().zip(&pivots).rev() {
            let mut s = Rational::new();
            for j in p + 1..6 {
                if !row[j].is_zero() && !x[j].is_zero() {
                    s += Rational::from(&x[j] * &row[j]);
                }
            }
            x[p] = -s / &row[p];
        }
        integral(&x).map(Rational::from)
    };
    Ok([basis(free[0]), basis(free[1])])
}

/// `u·v` of a Plücker vector and the bilinear cross term `u1·v2 + u2·v1`.
fn reality(x: &V6, y: &V6) -> Rational {
    let (ux, vx) = split(x);
    let (uy, vy) = split(y);
    dot(&ux, &vy) + dot(&uy, &vx)
}

/// `(u, v)` of a Plücker vector.
fn split(x: &V6) -> (V3, V3) {
    let [a, b, c, d, e, f] = x.clone();
    ([a, b, c], [d, e, f])
}

/// `s x + t y`.
fn combine(s: &Rational, x: &V6, t: &Rational, y: &V6) -> V6 {
    [0, 1, 2, 3, 4, 5].map(|i| Rational::from(s * &x[i]) + Rational::from(t * &y[i]))
}

/// The real members of the pencil `X1 + λX2` (see the module doc).
fn real_members(x1: &V6, x2: &V6) -> Pencil {
    let a = reality(x2, x2) / 2u32;
    let b = reality(x1, x2);
    let c = reality(x1, x1) / 2u32;
    let one = Rational::from(1);
    let rational = |alpha: V6| Root { alpha, beta: None };
    if a.is_zero() {
        if b.is_zero() {
            // c = 0: every member real; c ≠ 0: only λ = ∞.
            return if c.is_zero() { Pencil::Family } else { Pencil::Roots(vec![rational(x2.clone())]) };
        }
        // λ = −c/b, scaled by b: b X1 − c X2; and λ = ∞ (X2 is real).
        let finite = combine(&b, x1, &Rational::from(-&c), x2);
        return Pencil::Roots(vec![rational(finite), rational(x2.clone())]);
    }
    let disc = Rational::from(b.square_ref()) - Rational::from(&a * &c) * 4u32;
    // λ = (−b ± √Δ)/(2a), scaled by 2a: (2a X1 − b X2) ± √Δ X2.
    let base = combine(&(Rational::from(&a * 2u32)), x1, &Rational::from(-&b), x2);
    if disc.is_negative() {
        return Pencil::Roots(Vec::new());
    }
    if disc.is_zero() {
        return Pencil::Roots(vec![rational(base)]);
    }
    if let Some(s) = rational_sqrt(&disc) {
        let plus = combine(&one, &base, &s, x2);
        let minus = combine(&one, &base, &Rational::from(-&s), x2);
        return Pencil::Roots(vec![rational(plus), rational(minus)]);
    }
    let neg = x2.clone().map(|c| -c);
    Pencil::Roots(vec![
        Root { alpha: base.clone(), beta: Some((x2.clone(), disc.clone())) },
        Root { alpha: base, beta: Some((neg, disc)) },
    ])
}

/// The line of a real root, or `None` for a line at infinity (`u = 0`).
fn root_line(r: &Root, anchors: &[V3; 2]) -> Option<ExactLine> {
    let (ua, va) = split(&r.alpha);
    let Some((beta, d)) = &r.beta else {
        return (!is_zero(&ua)).then(|| ExactLine::from_rational(&ua, &va, anchors.clone()));
    };
    let (ub, vb) = split(beta);
    if is_zero(&ua) && is_zero(&ub) {
        return None; // √d is irrational: u = 0 iff both parts vanish
    }
    let lift = |x: &V3, y: &V3| -> QV3 {
        [0, 1, 2].map(|i| QSqrt::new(x[i].clone(), y[i].clone(), d.clone()).expect("Δ > 0"))
    };
    Some(ExactLine::from_coords(lift(&ua, &ub), lift(&va, &vb), anchors.clone()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(x: i64) -> Rational {
        Rational::from(x)
    }

    /// The Plücker vector of the line through two integer points.
    fn line(p: [i64; 3], q: [i64; 3]) -> V6 {
        let (p, q) = (p.map(r), q.map(r));
        let u = sub(&q, &p);
        let [u0, u1, u2] = u;
        let [v0, v1, v2] = cross(&p, &q);
        [u0, u1, u2, v0, v1, v2]
    }

    /// An imaginary vector: u = (1, 0, 0), v = (1, 0, 0), u·v = 1.
    fn imaginary() -> V6 {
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
        // X2 real, X1 imaginary, b = side-like term ≠ 0.
        let x2 = line([0, 0, 0], [0, 1, 0]); // u = (0,1,0), v = 0
        let x1 = [1, 1, 0, 0, 1, 0].map(r); // u·v = 1, b = 0 + u2·v1 = 1
        let rs = roots(real_members(&x1, &x2));
        assert_eq!(rs.len(), 2);
        assert_eq!(rs[0].alpha, [1, 0, 0, 0, 1, 0].map(r)); // X1 − X2, real
        assert_eq!(reality(&rs[0].alpha, &rs[0].alpha), 0);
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
        assert!(rs.iter().all(|x| x.beta.is_none() && reality(&x.alpha, &x.alpha) == 0));
        let x2 = [0, 1, 0, 0, 1, 0].map(r); // a = 1, b = 0: Δ = −4
        assert!(roots(real_members(&imaginary(), &x2)).is_empty());
        let x2 = [0, 1, 0, 2, 1, 0].map(r); // a = 1, b = 2: Δ = 0, λ = −1
        let rs = roots(real_members(&imaginary(), &x2));
        assert_eq!(rs.len(), 1);
        assert_eq!(rs[0].alpha, [2, -2, 0, -2, -2, 0].map(r)); // 2(X1 − X2)
        let x2 = [0, 1, 0, 0, -2, 0].map(r); // a = −2, b = 0: Δ = 8, irrational
        let rs = roots(real_members(&imaginary(), &x2));
        assert_eq!(rs.len(), 2);
        assert!(rs.iter().all(|r| r.beta.as_ref().is_some_and(|(_, d)| *d == 8)));
    }

    #[test]
    fn rank_of_dependent_rows() {
        let rows = vec![[1, 2, 3, 4, 5, 6].map(r), [2, 4, 6, 8, 10, 12].map(r), [0, 0, 1, 0, 0, 0].map(r)];
        assert_eq!(kernel2(&rows).err(), Some(4));
        let id: Vec<V6> = (0..4).map(|i| [0, 1, 2, 3, 4, 5].map(|j| r(i64::from(i == j)))).collect();
        let [k1, k2] = kernel2(&id).expect("rank 4");
        assert_eq!(k1, [0, 0, 0, 0, 1, 0].map(r));
        assert_eq!(k2, [0, 0, 0, 0, 0, 1].map(r));
        // A full-rank system with fractions: the basis is integral and in the kernel.
        let h = |n: i64, d: i64| Rational::from((n, d));
        let rows: Vec<V6> = vec![
            [h(1, 2), h(3, 1), h(0, 1), h(-5, 4), h(7, 1), h(1, 8)],
            [h(0, 1), h(0, 1), h(2, 3), h(1, 1), h(-1, 1), h(0, 1)],
            [h(0, 1), h(0, 1), h(0, 1), h(0, 1), h(3, 7), h(9, 1)],
            [h(4, 1), h(6, 1), h(0, 1), h(1, 1), h(1, 1), h(1, 1)],
        ];
        let basis = kernel2(&rows).expect("rank 4");
        for k in &basis {
            assert!(k.iter().all(|c| c.is_integer()));
            for row in &rows {
                let dot = row.iter().zip(k).fold(Rational::new(), |s, (a, b)| s + Rational::from(a * b));
                assert_eq!(dot, 0);
            }
        }
        assert_eq!(kernel2(&rows[..3]).err(), Some(3));
    }
}
#[cfg(test)]
mod zz_bench {
    use super::*;
    use crate::exact_number::point;
    #[test]
    #[ignore]
    fn bench() {
        let p = (1.0 + 5f64.sqrt()) / 2.0;
        let mut v: Vec<[f64;3]> = Vec::new();
        for (a, b) in [(-1.0, p), (1.0, p), (-1.0, -p), (1.0, -p)] { v.push([a, b, 0.0]); v.push([0.0, a, b]); v.push([b, 0.0, a]); }
        let mut segs = Vec::new();
        for i in 0..12 { for j in i+1..12 { let d: f64 = (0..3).map(|k| (v[i][k]-v[j][k]).powi(2)).sum(); if (d - 4.0).abs() < 1e-9 { segs.push([point(v[i]).unwrap(), point(v[j]).unwrap()]); } } }
        assert_eq!(segs.len(), 30);
        let n = segs.len();
        let mut sets = Vec::new();
        for i in 0..n { for j in i+1..n { for k in j+1..n { for l in k+1..n { sets.push([i,j,k,l].map(|e| segs[e].clone())); }}}}
        let t = std::time::Instant::now();
        let rows: Vec<Vec<V6>> = sets.iter().map(|s| s.iter().map(side_row).collect()).collect();
        println!("rows {:?}", t.elapsed());
        let t = std::time::Instant::now();
        let ks: Vec<_> = rows.iter().map(|r| kernel2(r)).collect();
        println!("kernel {:?}", t.elapsed());
        let t = std::time::Instant::now();
        let mut nroots = 0; let mut irr = 0;
        let pens: Vec<_> = ks.iter().filter_map(|k| k.as_ref().ok()).map(|[a,b]| real_members(a,b)).collect();
        println!("pencil {:?}", t.elapsed());
        let t = std::time::Instant::now();
        let anchors = [midpoint(&segs[0]), midpoint(&segs[1])];
        let mut lines = Vec::new();
        for p in &pens { if let Pencil::Roots(r) = p { for x in r { nroots += 1; if x.beta.is_some() { irr += 1; } if let Some(l) = root_line(x, &anchors) { lines.push(l); } } } }
        println!("lines {:?} {nroots} {irr}", t.elapsed());
        let t = std::time::Instant::now();
        let mut m = 0;
        for l in &lines { for s in &segs[..4] { if l.meet_exact(&s[0], &s[1]).is_some() { m += 1; } } }
        println!("meets {:?} {m}", t.elapsed());
    }
}
