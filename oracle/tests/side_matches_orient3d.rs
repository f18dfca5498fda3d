//! Definition 4: the Plücker side operator equals `orient3d(p, q, r, s)` on
//! many inputs, including exactly degenerate and nearly degenerate ones.

use epsvis_oracle::{Line, OracleError, P3, Sign, orient3d, side};

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [-1, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    fn point(&mut self) -> P3 {
        match self.next() % 3 {
            0 => [0, 1, 2].map(|_| (self.next() % 5) as f64 - 2.0),
            1 => [0, 1, 2].map(|_| self.unit() * 2f64.powi((self.next() % 40) as i32 - 20)),
            _ => [0, 1, 2].map(|_| self.unit()),
        }
    }
}

/// A point near the plane of `a, b, c`, rounded in f64.
fn near_plane(rng: &mut Rng, a: P3, b: P3, c: P3) -> P3 {
    let (s, t) = (rng.unit(), rng.unit());
    [0, 1, 2].map(|i| a[i] + s * (b[i] - a[i]) + t * (c[i] - a[i]))
}

#[test]
fn side_equals_orient3d_on_random_inputs() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut seen = [0usize; 3];
    for i in 0..20_000 {
        let (p, q, r) = (rng.point(), rng.point(), rng.point());
        let s = if i % 4 == 0 {
            near_plane(&mut rng, p, q, r)
        } else {
            rng.point()
        };
        let expected = orient3d(p, q, r, s).expect("finite");
        match side(Line::new(p, q), Line::new(r, s)) {
            Ok(got) => assert_eq!(got, expected, "p={p:?} q={q:?} r={r:?} s={s:?}"),
            Err(e) => assert!(e == OracleError::DegenerateLine && (p == q || r == s)),
        }
        seen[(expected.as_i32() + 1) as usize] += 1;
    }
    // The sample must exercise all three signs.
    assert!(seen.iter().all(|&k| k > 100), "{seen:?}");
}

#[test]
fn side_is_antisymmetric_in_each_line() {
    let mut rng = Rng(7);
    for _ in 0..2_000 {
        let (p, q, r, s) = (rng.point(), rng.point(), rng.point(), rng.point());
        let (Ok(a), Ok(b)) = (
            side(Line::new(p, q), Line::new(r, s)),
            side(Line::new(q, p), Line::new(r, s)),
        ) else {
            continue;
        };
        assert_eq!(a.as_i32(), -b.as_i32());
        assert_eq!(Ok(a), side(Line::new(r, s), Line::new(p, q)));
    }
}

#[test]
fn side_of_a_hand_computed_pair() {
    // x axis against the line through (0,1,0) and (0,1,1): orient3d = +1.
    let l1 = Line::new([0.0; 3], [1.0, 0.0, 0.0]);
    let l2 = Line::new([0.0, 1.0, 0.0], [0.0, 1.0, 1.0]);
    assert_eq!(side(l1, l2), Ok(Sign::Positive));
    assert_eq!(side(l2, l1), Ok(Sign::Positive));
}
