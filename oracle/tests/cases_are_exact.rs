//! The `cases` module builds configurations at exactly distance ε.

use epsvis_oracle::cases::{DIRECTION_COUNT, edge_at_eps, edge_endpoint_at_eps, vertex_at_eps};
use epsvis_oracle::{Rational, edge_hit, point_line_dist2, segment_line_dist2, vertex_hit, within_band};

const OFFSETS: [[f64; 3]; 3] = [[0.0, 0.0, 0.0], [0.5, -1.25, 3.0], [-64.0, 17.75, 0.125]];
const KS: [i32; 4] = [0, 3, 10, 30];
const SS: [i32; 3] = [-2, 0, 5];

fn eps2(eps: f64) -> Rational {
    let e = Rational::from_f64(eps).expect("finite");
    Rational::from(&e * &e)
}

/// ε shrunk by one part in 2^20, exactly representable for these ε.
fn shrunk(eps: f64) -> f64 {
    eps - eps / 1_048_576.0
}

fn for_each_request(mut check: impl FnMut(usize, i32, [f64; 3], i32)) {
    for q in 0..DIRECTION_COUNT {
        for &k in &KS {
            for &o in &OFFSETS {
                for &s in &SS {
                    check(q, k, o, s);
                }
            }
        }
    }
}

#[test]
fn vertex_cases_are_exactly_at_eps() {
    for_each_request(|q, k, o, s| {
        let c = vertex_at_eps(q, k, o, s).expect("exact for these requests");
        assert_eq!(c.a, c.b);
        let d2 = point_line_dist2(c.a, c.line).expect("valid");
        assert_eq!(d2, eps2(c.eps), "{q} {k} {o:?} {s}");
        assert!(within_band(&d2, c.eps, 0.0));
        assert_eq!(vertex_hit(c.a, c.line, c.eps), Ok(true));
        assert_eq!(vertex_hit(c.a, c.line, shrunk(c.eps)), Ok(false));
    });
}

#[test]
fn crossing_edge_cases_are_exactly_at_eps() {
    for_each_request(|q, k, o, s| {
        let c = edge_at_eps(q, k, o, s).expect("exact for these requests");
        let d2 = segment_line_dist2(c.a, c.b, c.line).expect("valid");
        assert_eq!(d2, eps2(c.eps), "{q} {k} {o:?} {s}");
        // The nearest point is interior: both endpoints are farther.
        assert!(point_line_dist2(c.a, c.line).expect("valid") > d2);
        assert!(point_line_dist2(c.b, c.line).expect("valid") > d2);
        assert_eq!(edge_hit(c.a, c.b, c.line, c.eps), Ok(true));
        assert_eq!(edge_hit(c.a, c.b, c.line, shrunk(c.eps)), Ok(false));
    });
}

#[test]
fn endpoint_edge_cases_are_exactly_at_eps() {
    for_each_request(|q, k, o, s| {
        let c = edge_endpoint_at_eps(q, k, o, s).expect("exact for these requests");
        let d2 = segment_line_dist2(c.a, c.b, c.line).expect("valid");
        assert_eq!(d2, eps2(c.eps), "{q} {k} {o:?} {s}");
        assert_eq!(point_line_dist2(c.a, c.line), Ok(d2.clone()));
        assert!(point_line_dist2(c.b, c.line).expect("valid") > d2);
        assert_eq!(edge_hit(c.a, c.b, c.line, shrunk(c.eps)), Ok(false));
    });
}

#[test]
fn cases_are_deterministic_and_vary_in_orientation() {
    let a = vertex_at_eps(5, 4, [1.0, 2.0, 3.0], 1);
    assert_eq!(a, vertex_at_eps(5, 4, [1.0, 2.0, 3.0], 1));
    let dirs: std::collections::BTreeSet<[u64; 3]> = (0..DIRECTION_COUNT)
        .filter_map(|q| vertex_at_eps(q, 0, [0.0; 3], 0))
        .map(|c| c.line.through.map(f64::to_bits))
        .collect();
    // (1,2,2), (4,4,7) and (6,6,7) repeat a component, so three of their six
    // permutations coincide: 288 − 3 × 3 × 8 = 216 distinct directions.
    assert_eq!(dirs.len(), 216);
}
