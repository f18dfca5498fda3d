//! Query lines built against a target feature, in integer units: through a vertex,
//! along an edge, inside a face plane (all exact), a few ulps off those, grazing a
//! vertex or an edge at a multiple of ε (exact at the boundary ε itself), parallel to
//! an edge, and random (§4.2, fig. 4.3–4.5; §5.1, fig. 5.2).

use crate::frame::{Placed, Plan};
use crate::lattice::{I3, add, is_zero, lattice_point, lattice_vector, mul, neg, orthogonal_to, shl, sub, to_f64};
use crate::types::{Line, P3};
use crate::ulps::{eps_factor, ulp_offset, ulps};
use proptest::prelude::*;
use proptest::sample::select;

/// Dyadic line parameters are `j / 2^FRAC_BITS`.
pub(crate) const FRAC_BITS: u32 = 4;
/// `2^FRAC_BITS`.
const FRAC_ONE: i64 = 1 << FRAC_BITS;
/// Largest |component| of the helper direction of a line.
const DIR_MAX: i64 = 8;
/// Largest |component| of the random points, in eighths of the scene size.
const RANDOM_MAX: i64 = 8;
/// Random points are placed in units of the scene size / 2^RANDOM_BITS.
const RANDOM_BITS: i32 = 3;
/// Largest magnitude, in bits, of a scaled line direction (units stay exact in f64).
const MAX_UNIT_BITS: f64 = 52.0;
/// Lines are at least the scene size / MIN_LINE_FRACTION long.
const MIN_LINE_FRACTION: f64 = 4.0;
/// Most doublings applied to a short line.
const MAX_LENGTHENING: u32 = 48;
/// Range of the parameter of the rounded family.
const ROUNDED_PARAM: std::ops::Range<f64> = 0.5..2.0;

/// How a line relates to its target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LineKind {
    ThroughVertex,
    ThroughVertexUlps,
    RoundedThroughVertex,
    GrazeVertex,
    Random,
    AlongEdge,
    AlongEdgeUlps,
    ThroughEdgePoint,
    GrazeEdge,
    GrazeEndpoint,
    ParallelEdge,
    InPlane,
    InPlaneUlps,
}

/// Kinds that need only a vertex.
pub(crate) const VERTEX_KINDS: [LineKind; 5] = [
    LineKind::ThroughVertex,
    LineKind::ThroughVertexUlps,
    LineKind::RoundedThroughVertex,
    LineKind::GrazeVertex,
    LineKind::Random,
];

/// Kinds that need a vertex and an edge.
pub(crate) const EDGE_KINDS: [LineKind; 11] = [
    LineKind::AlongEdge,
    LineKind::ThroughVertex,
    LineKind::AlongEdgeUlps,
    LineKind::ThroughEdgePoint,
    LineKind::GrazeEdge,
    LineKind::GrazeEndpoint,
    LineKind::ParallelEdge,
    LineKind::GrazeVertex,
    LineKind::ThroughVertexUlps,
    LineKind::RoundedThroughVertex,
    LineKind::Random,
];

/// Every kind (needs a vertex, an edge and a plane).
pub(crate) const ALL_KINDS: [LineKind; 13] = [
    LineKind::InPlane,
    LineKind::ThroughVertex,
    LineKind::AlongEdge,
    LineKind::InPlaneUlps,
    LineKind::ThroughVertexUlps,
    LineKind::RoundedThroughVertex,
    LineKind::GrazeVertex,
    LineKind::AlongEdgeUlps,
    LineKind::ThroughEdgePoint,
    LineKind::GrazeEdge,
    LineKind::GrazeEndpoint,
    LineKind::ParallelEdge,
    LineKind::Random,
];

/// The random choices of one line.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LineSpec {
    pub(crate) kind: LineKind,
    dir: I3,
    fracs: [i64; 4],
    pub(crate) factor: f64,
    ulps: i64,
    axis: usize,
    on_origin: bool,
    flip: bool,
    s: f64,
    random: [I3; 2],
}

/// A line spec whose kind is drawn from `kinds` (shrinking to the first).
pub(crate) fn line_spec(kinds: &[LineKind]) -> impl Strategy<Value = LineSpec> + use<> {
    let frac = || -FRAC_ONE..=2 * FRAC_ONE;
    (
        (
            select(kinds.to_vec()),
            lattice_vector(DIR_MAX),
            [frac(), frac(), frac(), frac()],
        ),
        (eps_factor(), ulp_offset(), 0..3usize, any::<bool>(), any::<bool>()),
        (ROUNDED_PARAM, [lattice_point(RANDOM_MAX), lattice_point(RANDOM_MAX)]),
    )
        .prop_map(
            |((kind, dir, fracs), (factor, ulps, axis, on_origin, flip), (s, random))| LineSpec {
                kind,
                dir,
                fracs,
                factor,
                ulps,
                axis,
                on_origin,
                flip,
                s,
                random,
            },
        )
}

/// What a line is built against, in units.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Target {
    pub(crate) v: I3,
    pub(crate) edge: (I3, I3),
    pub(crate) plane: Option<[I3; 3]>,
    pub(crate) size: f64,
}

/// Work left for after placement.
#[derive(Clone, Debug, PartialEq)]
enum Post {
    None,
    Ulps { on_origin: bool, axis: usize, n: i64 },
    Rounded { s: f64, v: I3 },
}

/// A line in units, with its post-placement step.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LineDraft {
    pub(crate) origin: I3,
    pub(crate) through: I3,
    post: Post,
}

/// `u` multiplied by the power of two that brings its length near `size`.
fn scale_dir(u: I3, size: f64) -> I3 {
    let len = to_f64(u).iter().map(|x| x * x).sum::<f64>().sqrt();
    if len == 0.0 {
        return [1, 0, 0];
    }
    let room = (MAX_UNIT_BITS - len.log2().ceil()).max(0.0);
    let bits = (size / len).log2().floor().clamp(0.0, room) as u32;
    shl(u, bits)
}

/// `a + (b − a) j / 2^FRAC_BITS`, exact; when `b − a` is not divisible the
/// parameter is rounded down to an integer.
fn frac_point(a: I3, b: I3, j: i64) -> I3 {
    let e = sub(b, a);
    if e.iter().all(|x| x % FRAC_ONE == 0) {
        add(a, mul(e.map(|x| x / FRAC_ONE), j))
    } else {
        add(a, mul(e, j.div_euclid(FRAC_ONE)))
    }
}

/// An offset of length `len` (rounded to whole units) orthogonal to `e` and to `u`,
/// or to `e` and an axis when `u` is parallel to `e`.
fn rounded_normal(e: I3, u: I3, len: f64) -> I3 {
    let e = to_f64(e);
    let cross = |u: P3| {
        [
            e[1] * u[2] - e[2] * u[1],
            e[2] * u[0] - e[0] * u[2],
            e[0] * u[1] - e[1] * u[0],
        ]
    };
    let norm = |n: P3| n.iter().map(|x| x * x).sum::<f64>().sqrt();
    let candidates = [to_f64(u), [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let n = candidates
        .iter()
        .map(|&c| cross(c))
        .find(|&n| norm(n) > 0.0)
        .unwrap_or([1.0, 0.0, 0.0]);
    let l = norm(n);
    if l == 0.0 {
        return [len.round() as i64, 0, 0];
    }
    n.map(|x| (x / l * len).round() as i64)
}

impl LineSpec {
    /// The ε offset along the exact-length direction, signed by `flip`.
    fn eps_offset(&self, plan: &Plan) -> I3 {
        let off = plan.eps_offset(self.factor);
        if self.flip { neg(off) } else { off }
    }

    fn ulps_post(&self) -> Post {
        Post::Ulps {
            on_origin: self.on_origin,
            axis: self.axis,
            n: self.ulps,
        }
    }

    /// The line against `t`.
    pub(crate) fn build(&self, t: &Target, plan: &Plan) -> LineDraft {
        let (origin, through, post) = match self.kind {
            LineKind::ThroughVertex => self.through_vertex(t, Post::None),
            LineKind::ThroughVertexUlps => self.through_vertex(t, self.ulps_post()),
            LineKind::RoundedThroughVertex => {
                let d = scale_dir(self.dir, t.size);
                (sub(t.v, d), add(t.v, d), Post::Rounded { s: self.s, v: t.v })
            }
            LineKind::GrazeVertex => self.graze_vertex(t, plan),
            LineKind::Random => self.random(t),
            LineKind::AlongEdge => self.along_edge(t, Post::None),
            LineKind::AlongEdgeUlps => self.along_edge(t, self.ulps_post()),
            LineKind::ThroughEdgePoint => self.through_edge_point(t),
            LineKind::GrazeEdge => self.graze_edge(t, plan),
            LineKind::GrazeEndpoint => self.graze_endpoint(t, plan),
            LineKind::ParallelEdge => self.parallel_edge(t, plan),
            LineKind::InPlane => self.in_plane(t, Post::None),
            LineKind::InPlaneUlps => self.in_plane(t, self.ulps_post()),
        };
        let through = if origin == through {
            add(origin, scale_dir(self.dir, t.size))
        } else {
            through
        };
        LineDraft {
            origin,
            through: lengthened(origin, through, t.size),
            post,
        }
    }

    fn through_vertex(&self, t: &Target, post: Post) -> (I3, I3, Post) {
        let d = scale_dir(self.dir, t.size);
        let beyond = frac_point([0; 3], d, self.fracs[0].max(0));
        (sub(t.v, d), add(t.v, beyond), post)
    }

    fn graze_vertex(&self, t: &Target, plan: &Plan) -> (I3, I3, Post) {
        let u = scale_dir(orthogonal_to(plan.pyth().0, self.dir), t.size);
        let origin = add(t.v, self.eps_offset(plan));
        (origin, add(origin, u), Post::None)
    }

    fn random(&self, t: &Target) -> (I3, I3, Post) {
        let unit = (t.size.max(1.0).log2().floor() as i32 - RANDOM_BITS).max(0) as u32;
        let p = |k: usize| add(t.v, shl(self.random[k], unit));
        (p(0), p(1), Post::None)
    }

    fn along_edge(&self, t: &Target, post: Post) -> (I3, I3, Post) {
        let (a, b) = t.edge;
        let o = frac_point(a, b, self.fracs[0]);
        let mut th = frac_point(a, b, self.fracs[1] + FRAC_ONE);
        if th == o {
            th = if o == b { a } else { b };
        }
        (o, th, post)
    }

    fn through_edge_point(&self, t: &Target) -> (I3, I3, Post) {
        let (a, b) = t.edge;
        let m = frac_point(a, b, 1 + self.fracs[0].rem_euclid(FRAC_ONE - 1));
        (sub(m, scale_dir(self.dir, t.size)), m, Post::None)
    }

    /// The midpoint of the edge when exact, else its first endpoint.
    fn edge_mid(t: &Target) -> I3 {
        let (a, b) = t.edge;
        let s = add(a, b);
        if s.iter().all(|x| x % 2 == 0) {
            s.map(|x| x / 2)
        } else {
            frac_point(a, b, FRAC_ONE / 2)
        }
    }

    fn graze_edge(&self, t: &Target, plan: &Plan) -> (I3, I3, Post) {
        let (a, b) = t.edge;
        let e = sub(b, a);
        let m = Self::edge_mid(t);
        let w = plan.pyth().0;
        if dot128(e, w) == 0 {
            let u = scale_dir(transversal(w, self.dir, e), t.size);
            let origin = add(m, self.eps_offset(plan));
            return (origin, add(origin, u), Post::None);
        }
        let u = scale_dir(self.dir, t.size);
        let len = self.factor * plan.eps_units() as f64;
        let off = rounded_normal(e, u, if self.flip { -len } else { len });
        let origin = add(m, off);
        (origin, add(origin, u), Post::None)
    }

    fn graze_endpoint(&self, t: &Target, plan: &Plan) -> (I3, I3, Post) {
        let (a, b) = t.edge;
        let w = plan.pyth().0;
        let off = plan.eps_offset(self.factor);
        let off = if dot128(sub(b, a), w) > 0 { neg(off) } else { off };
        let u = scale_dir(transversal(w, self.dir, sub(b, a)), t.size);
        let origin = add(a, off);
        (origin, add(origin, u), Post::None)
    }

    fn parallel_edge(&self, t: &Target, plan: &Plan) -> (I3, I3, Post) {
        let (a, b) = t.edge;
        let e = sub(b, a);
        let off = if dot128(e, plan.pyth().0) == 0 {
            self.eps_offset(plan)
        } else {
            let len = self.factor * plan.eps_units() as f64;
            rounded_normal(e, self.dir, if self.flip { -len } else { len })
        };
        let origin = add(a, off);
        let e = if is_zero(e) { scale_dir(self.dir, t.size) } else { e };
        (origin, add(origin, e), Post::None)
    }

    fn in_plane(&self, t: &Target, post: Post) -> (I3, I3, Post) {
        let Some([p0, p1, p2]) = t.plane else {
            return self.along_edge(t, post);
        };
        let at = |i: i64, j: i64| add(frac_point(p0, p1, i), sub(frac_point(p0, p2, j), p0));
        let o = at(self.fracs[0], self.fracs[1]);
        let th = at(self.fracs[2] + FRAC_ONE, self.fracs[3]);
        let th = if th == o { p1 } else { th };
        (o, th, post)
    }
}

/// `through` moved along the line, away from `origin`, by doubling `through − origin`
/// until the line is at least a quarter of the scene size long (keeps the line).
fn lengthened(origin: I3, through: I3, size: f64) -> I3 {
    let mut d = sub(through, origin);
    let len = |d: I3| to_f64(d).iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut k = 0;
    while len(d) < size / MIN_LINE_FRACTION && k < MAX_LENGTHENING {
        d = shl(d, 1);
        k += 1;
    }
    add(origin, d)
}

/// A small vector orthogonal to `w`, built from `k`, and not parallel to `e`.
fn transversal(w: I3, k: I3, e: I3) -> I3 {
    let u = orthogonal_to(w, k);
    let wide = |v: I3| v.map(|x| x as i128);
    let (u128, e128) = (wide(u), wide(e));
    let parallel = (0..3).all(|i| {
        let (j, l) = ((i + 1) % 3, (i + 2) % 3);
        u128[j] * e128[l] == u128[l] * e128[j]
    });
    if parallel { orthogonal_to(w, u) } else { u }
}

/// `u · v` in i128 (unit coordinates may be near 2^52).
fn dot128(u: I3, v: I3) -> i128 {
    (0..3).map(|k| u[k] as i128 * v[k] as i128).sum()
}

impl LineDraft {
    /// The placed line, after its ulps or rounding step.
    pub(crate) fn finish(&self, placed: &Placed) -> Line {
        let (mut o, mut t) = (placed.p(self.origin), placed.p(self.through));
        match &self.post {
            Post::None => {}
            Post::Ulps { on_origin, axis, n } => {
                let p: &mut P3 = if *on_origin { &mut o } else { &mut t };
                p[*axis % 3] = ulps(p[*axis % 3], *n);
            }
            Post::Rounded { s, v } => {
                let v = placed.p(*v);
                t = [0, 1, 2].map(|k| o[k] + s * (v[k] - o[k]));
            }
        }
        if o == t {
            t[0] = ulps(t[0], 1);
        }
        Line { origin: o, through: t }
    }
}

/// A random line: two distinct points with full f64 mantissas, of magnitude about
/// 1e-3 to 1e3, sometimes translated to about 1e4.
pub fn random_line() -> impl Strategy<Value = Line> {
    let c = || crate::segment::UNIT_COORD;
    (crate::frame::plan(), [c(), c(), c()], [c(), c(), c()]).prop_map(|(plan, o, t)| {
        let sym = plan.symmetry_for(&[[0; 3], [1, 1, 1]]);
        let (origin, mut through) = (sym.apply(o), sym.apply(t));
        if origin == through {
            through[0] = ulps(through[0], 1);
        }
        Line { origin, through }
    })
}
