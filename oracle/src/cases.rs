//! Configurations whose exact distance is exactly a chosen ε, for the ε-tests
//! of definitions 7 and 8.
//!
//! Directions come from Pythagorean quadruples `|d| = n` with integer `n`; a
//! perpendicular integer vector `w` (`w·d = 0`, `|w| = m` integer) carries the
//! offset `2^-k · w`, so the distance is exactly `ε = m · 2^-k` and every
//! coordinate is a dyadic f64. A function returns `None` whenever some value
//! would not be exactly representable.

use rug::Rational;

use crate::exact_number::P3;
use crate::line::Line;

/// A line and a vertex (`a == b`) or an edge `[a, b]` at exact distance `eps`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EpsCase {
    /// The query line.
    pub line: Line,
    /// The vertex, or the first edge endpoint.
    pub a: P3,
    /// Equal to `a` for a vertex case, else the second edge endpoint.
    pub b: P3,
    /// The exact distance between the line and the vertex or edge.
    pub eps: f64,
}

/// The base quadruples `(d, n)` with `|d| = n`.
const QUADRUPLES: [([i64; 3], i64); 6] = [
    ([1, 2, 2], 3),
    ([2, 3, 6], 7),
    ([1, 4, 8], 9),
    ([4, 4, 7], 9),
    ([2, 6, 9], 11),
    ([6, 6, 7], 11),
];

/// The six permutations of three coordinates.
const PERMUTATIONS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// The number of distinct directions addressed by `quad_index`
/// (6 quadruples × 6 permutations × 8 sign patterns); larger indices wrap.
/// Quadruples with a repeated component give some coinciding directions
/// (216 distinct ones).
pub const DIRECTION_COUNT: usize = 6 * 6 * 8;

/// The largest `|k|` accepted (keeps every shift small).
const MAX_SHIFT: i32 = 1000;

/// A vertex at exact distance `ε = m · 2^-k` from the line through `offset`
/// with direction `d` (the quadruple direction `quad_index`): the point
/// `offset + s·d + 2^-k·w`.
pub fn vertex_at_eps(quad_index: usize, k: i32, offset: P3, s: i32) -> Option<EpsCase> {
    let f = Frame::new(quad_index, k)?;
    let foot = f.foot(offset, s);
    let p = add(&foot, &f.offset_w());
    f.case(offset, &p, &p)
}

/// An edge crossing the line's neighbourhood at exact distance `ε = m · 2^-k`,
/// offset along the common perpendicular `w`: its nearest point is its
/// midpoint `offset + s·d + 2^-k·w`, and its direction `d × w + d` is neither
/// parallel nor orthogonal to the line.
pub fn edge_at_eps(quad_index: usize, k: i32, offset: P3, s: i32) -> Option<EpsCase> {
    let f = Frame::new(quad_index, k)?;
    let mid = add(&f.foot(offset, s), &f.offset_w());
    let e = add(&f.d_cross_w(), &f.d);
    f.case(offset, &sub(&mid, &e), &add(&mid, &e))
}

/// An edge whose nearest point to the line is its endpoint `a`, at exact
/// distance `ε = m · 2^-k`: `a` is the vertex of [`vertex_at_eps`] and the
/// edge leaves it along `w + d × w + d`, moving away from the line.
pub fn edge_endpoint_at_eps(quad_index: usize, k: i32, offset: P3, s: i32) -> Option<EpsCase> {
    let f = Frame::new(quad_index, k)?;
    let a = add(&f.foot(offset, s), &f.offset_w());
    let g = add(&add(&f.w, &f.d_cross_w()), &f.d);
    f.case(offset, &a, &add(&a, &g))
}

/// An exact vector.
type Q3 = [Rational; 3];

/// The exact frame of one case: direction `d`, perpendicular `w` of norm `m`,
/// and the scale `2^-k`.
struct Frame {
    d: Q3,
    w: Q3,
    m: i64,
    scale: Rational,
}

impl Frame {
    fn new(quad_index: usize, k: i32) -> Option<Self> {
        if k.abs() > MAX_SHIFT {
            return None;
        }
        let d = direction(quad_index);
        let (w, m) = perpendicular(d)?;
        let one = Rational::from(1);
        let scale = if k >= 0 {
            one >> k.unsigned_abs()
        } else {
            one << k.unsigned_abs()
        };
        Some(Self {
            d: d.map(Rational::from),
            w: w.map(Rational::from),
            m,
            scale,
        })
    }

    fn foot(&self, offset: P3, s: i32) -> Q3 {
        let o = exact3(offset);
        add(&o, &self.d.clone().map(|x| x * s))
    }

    fn offset_w(&self) -> Q3 {
        self.w.clone().map(|x| x * &self.scale)
    }

    fn d_cross_w(&self) -> Q3 {
        let (d, w) = (&self.d, &self.w);
        [
            Rational::from(&d[1] * &w[2]) - Rational::from(&d[2] * &w[1]),
            Rational::from(&d[2] * &w[0]) - Rational::from(&d[0] * &w[2]),
            Rational::from(&d[0] * &w[1]) - Rational::from(&d[1] * &w[0]),
        ]
    }

    /// The case, if every value is an exact f64.
    fn case(&self, offset: P3, a: &Q3, b: &Q3) -> Option<EpsCase> {
        if offset.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let through = to_f64s(&add(&exact3(offset), &self.d))?;
        let eps = to_f64(&(Rational::from(self.m) * &self.scale))?;
        let line = Line::new(offset, through);
        Some(EpsCase {
            line,
            a: to_f64s(a)?,
            b: to_f64s(b)?,
            eps,
        })
    }
}

/// The direction `quad_index`: a permuted, sign-changed base quadruple.
fn direction(quad_index: usize) -> [i64; 3] {
    let i = quad_index % DIRECTION_COUNT;
    let (base, _) = QUADRUPLES[i % 6];
    let perm = PERMUTATIONS[(i / 6) % 6];
    let signs = i / 36;
    std::array::from_fn(|j| {
        let v = base[perm[j]];
        if signs >> j & 1 == 1 { -v } else { v }
    })
}

/// The smallest integer `w ≠ 0` (by `|w|²`, then lexicographically) with
/// `w·d = 0` and `|w|` an integer, searched over `[-12, 12]³`.
fn perpendicular(d: [i64; 3]) -> Option<([i64; 3], i64)> {
    let range = -12i64..=12;
    let mut best: Option<(i64, [i64; 3])> = None;
    for x in range.clone() {
        for y in range.clone() {
            for z in range.clone() {
                let n2 = x * x + y * y + z * z;
                let w = [x, y, z];
                let better = best.is_none_or(|(b, bw)| (n2, w) < (b, bw));
                if n2 > 0 && x * d[0] + y * d[1] + z * d[2] == 0 && better && isqrt(n2).is_some() {
                    best = Some((n2, w));
                }
            }
        }
    }
    best.and_then(|(n2, w)| Some((w, isqrt(n2)?)))
}

/// The integer square root of `n`, if `n` is a perfect square.
fn isqrt(n: i64) -> Option<i64> {
    (0..=n).take_while(|r| r * r <= n).find(|r| r * r == n)
}

fn exact3(p: P3) -> Q3 {
    p.map(|x| Rational::from_f64(x).unwrap_or_default())
}

fn add(a: &Q3, b: &Q3) -> Q3 {
    std::array::from_fn(|i| Rational::from(&a[i] + &b[i]))
}

fn sub(a: &Q3, b: &Q3) -> Q3 {
    std::array::from_fn(|i| Rational::from(&a[i] - &b[i]))
}

/// `r` as an f64, if exactly representable.
fn to_f64(r: &Rational) -> Option<f64> {
    let f = r.to_f64();
    (Rational::from_f64(f).as_ref() == Some(r)).then_some(f)
}

fn to_f64s(a: &Q3) -> Option<P3> {
    Some([to_f64(&a[0])?, to_f64(&a[1])?, to_f64(&a[2])?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_direction_is_a_quadruple_with_an_integer_perpendicular() {
        for i in 0..DIRECTION_COUNT {
            let d = direction(i);
            let n = QUADRUPLES[i % 6].1;
            assert_eq!(d.iter().map(|x| x * x).sum::<i64>(), n * n);
            let (w, m) = perpendicular(d).expect("a perpendicular exists");
            assert_eq!(w.iter().zip(d).map(|(a, b)| a * b).sum::<i64>(), 0);
            assert_eq!(w.iter().map(|x| x * x).sum::<i64>(), m * m);
        }
        assert_eq!(perpendicular([1, 2, 2]), Some(([-2, -1, 2], 3)));
    }

    #[test]
    fn inexact_requests_give_none() {
        assert_eq!(vertex_at_eps(0, 2000, [0.0; 3], 0), None);
        // A huge offset swallows the 2^-60 shift.
        assert_eq!(vertex_at_eps(0, 60, [1.0e6, 0.0, 0.0], 0), None);
        assert_eq!(vertex_at_eps(0, 3, [f64::NAN, 0.0, 0.0], 0), None);
    }
}
