//! The speed–accuracy chart (issue 6, item 4): the four ways of casting a ray that
//! the stability maps compare ([`StabilityMethod`](crate::StabilityMethod): naive
//! f64, the ε engine of §5.1 with plain f64 signs, the same with the filtered exact
//! signs — the production engine —, and the oracle's exact ε-casting in rationals),
//! run on the same queries, each timed and judged against the oracle.
//!
//! # Inputs
//! [`chart_inputs`]: eight families of generated degenerate scenes (`sliver`,
//! `tiny-triangle`, `t-junction`, `collinear-edges`, `coplanar-faces`, `box-contact`,
//! `closed-polyhedron`, `vertex-fan` of `epsvis-generators`, sampled with a fixed
//! seed, [`ChartSize::scenes_per_family`] each), the small shadow scenes of
//! `corpus/shadow/` (one input) and, in a full run, `corpus/real/cornell-box.obj` and
//! `corpus/real/stanford-bunny.obj`. Each scene has a light: its file's `# light`
//! header, the Cornell box's lamp, or a point light above the scene.
//!
//! # Queries
//! A fixed, deterministic set per scene, the same for every method ([`QueryKind`]);
//! up to `cap` of each kind ([`ChartSize::per_kind_small`], or
//! [`ChartSize::per_kind_large`] on scenes of more than [`LARGE_SCENE_FACES`] faces:
//! the bunny gets a fixed sample of vertices, edges and faces):
//! - *ray queries*: from a random source [`SOURCE_DISTANCE_DIAGONALS`] away, a ray
//!   through a vertex (twice: exactly, and [`VERTEX_NUDGE_ULPS`] ulps inside), through
//!   a rounded point of an edge, or through a random point of the scene's box, up to a
//!   target [`TARGET_PAST_DIAGONALS`] past that point. The answer: *blocked* when the
//!   first blocker (by itself or a closed BlockerFan) has its contact at or before the
//!   target, else *passes*.
//! - *ground-truth samples*: a random point on a random face (`surface`), or the point
//!   where the light's ray through a vertex lands on the first face behind it
//!   (`landing`: a point on the vertex's shadow line). The answer: *in shadow* when
//!   the cast of the segment from the light to the point has a first blocker that is
//!   not the point's face or one of its edges or vertices, with its contact farther
//!   than [`SHADE_END_MARGIN_EPS`](crate::SHADE_END_MARGIN_EPS)·ε before the point
//!   (strictly before it at ε = 0): the rule of [`point_shade`](crate::point_shade),
//!   without its test of the face's orientation.
//!
//! The engine methods cast through the sparse grid ([`GridHits`](crate::GridHits),
//! built for their ε); the oracle casts on the faces whose bounding sphere comes
//! within 2ε (plus 1e-9 of the diagonal) of the query's whole line, and every face
//! sharing a vertex with one of them: every face the line ε-hits, so every multiface
//! (§4.3) whole — it grows along the line past the target, and a multiface cut short
//! at the target may stop blocking — and every face around its edges.
//!
//! # Rates
//! - *Disagreement* ([`ChartRow::disagreement`]): over the ray queries, the fraction
//!   whose answer differs from the oracle's exact ε-casting at the same ε; naive
//!   (ε = 0) is judged against the oracle at ε = 0, the exact visibility of the
//!   infinitely thin ray (the oracle decides every contact exactly, so a ray through
//!   a vertex or an edge is decided by the faces around it).
//! - *Ground-truth mismatch* ([`ChartRow::ground_truth`]): over the ground-truth
//!   samples, none excluded, the fraction whose lit/shadow answer differs from the
//!   oracle's at ε = 0. It shows both the leaks of naive f64 and the cost of a large
//!   ε (a fat ray shadows points near an occluder's outline and closes gaps narrower
//!   than ε); the landing samples lie exactly on shadow lines, where the answer at
//!   ε = 0 depends on the rounding of the point, and every ε > 0 answers "lit" at a
//!   silhouette vertex: their part is counted apart
//!   ([`ChartRow::ground_truth_landing`]).
//!
//! The oracle is run at ε = 0 and at every ε of [`CHART_EPS_FRACTIONS`]: at ε = 0 it
//! is the reference of naive and the ground truth; at each ε it is the reference of
//! the two ε engines, and its own ground-truth mismatch is the cost of ε itself,
//! without rounding.
//!
//! # Times
//! Single-threaded, with [`std::time::Instant`] around whole batches: per scene and
//! method, the grid build and the batch of every query are each run
//! [`ChartSize::repeats`] times and the fastest kept. *Time per query* is the batch
//! time over the number of queries; *time per scene* adds the grid build. The oracle
//! is timed once (choosing the faces near each query included). No test asserts a
//! time.
//!
//! [`chart_rows`] runs everything; [`chart_csv`], [`chart_table`] and [`chart_svg`]
//! (plotters, SVG backend) present the rows.

mod chart_inputs;
mod chart_plot;
#[cfg(test)]
mod chart_regress;
mod chart_run;

pub use chart_inputs::{
    CORNELL_LIGHT, ChartInput, ChartScene, ChartSize, InputKind, LARGE_SCENE_FACES, Query, QueryKind,
    SOURCE_DISTANCE_DIAGONALS, TARGET_PAST_DIAGONALS, VERTEX_NUDGE_ULPS, chart_inputs, header_light,
};
pub use chart_plot::{ZERO_RATE_FLOOR, chart_csv, chart_svg, chart_table};
pub use chart_run::{Answer, CHART_EPS_FRACTIONS, ChartRow, Tally, chart_rows, pooled};
