//! Exact rational reference ("oracle") for the epsvis predicates.
//!
//! This crate implements the numbered definitions 1–13 of
//! `src/predicates/definitions.md` in exact arithmetic, after Duguet,
//! *Shadow Computations using Robust Epsilon Visibility*, INRIA RR-5167
//! (2004), chapter 4 and appendix A.
//!
//! Every f64 input is read as the exact dyadic rational it denotes (GMP
//! rationals through `rug`); ε is converted the same way and distances are
//! compared squared, so every decision is exact. Non-finite inputs are
//! rejected with [`OracleError::NonFinite`]. Floats appear only as inputs and
//! in the report of [`dist_ratio`].
//!
//! | Definition | Functions |
//! |---|---|
//! | 1–3 exact signs | [`orient3d`], [`orient_dir`], [`proj_dot`] |
//! | 4 Plücker side | [`side`] |
//! | 5–6 crossing | [`crosses_triangle`], [`crosses_polygon`] |
//! | 7–8 ε-tests | [`vertex_hit`], [`edge_hit`], [`point_line_dist2`], [`segment_line_dist2`] |
//! | 9 face hit | [`face_hit`] |
//! | 10 edge silhouette | [`edge_silhouette`] |
//! | 11 coverage | [`covers`] |
//! | 12 vertex block | [`vertex_block`] |
//! | 13 multiface | [`multiface`], [`multiface_block`] |
//!
//! Extremal stabbing lines (§3.2), exact over `Q` or `Q(√Δ)` ([`QSqrt`]):
//!
//! | Candidates | Functions |
//! |---|---|
//! | exact lines | [`ExactLine`], [`QRatio`], [`inflated_eps2`] |
//! | VV, VEE | [`vv`], [`vee`] |
//! | E4 | [`e4`], [`transversals4`] |
//! | point light SV, SEE | [`sv`], [`see`] |
//! | directional DV, DEE | [`dv`], [`dee`] |
//! | brute force on a mesh | [`enumerate_candidates`], [`mesh_edges`] |
//!
//! Soft shadows (§6.4): the exact visible fraction of an area light,
//! [`exact_visible_fraction`], and the ground truth's exclusion test,
//! [`near_light_boundary`].

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod cast_depth;
mod cast_fan;
mod cast_walk;
mod coverage;
mod crossing;
mod distance;
mod e4;
mod enumerate;
mod error;
mod esl;
mod exact_number;
mod face_hit;
mod fraction;
mod line;
mod mesh;
mod multiface;
mod orientation;
mod plucker;
mod qsqrt;
mod silhouette;
mod support;

pub mod cases;

pub use rug::Rational;

pub use cast_walk::{Elem, ExactBlocker, ExactCast, Gen, cast, cast_joined, segment_blocked, segment_blocked_skipping};
pub use coverage::covers;
pub use crossing::{crosses_polygon, crosses_triangle};
pub use distance::{dist_ratio, edge_hit, point_line_dist2, segment_line_dist2, vertex_hit, within_band};
pub use e4::{Transversals, e4, transversals4};
pub use enumerate::{
    Candidate, DegenerateSet, Enumeration, EslKind, Generator, LightKind, enumerate_candidates, mesh_edges,
};
pub use error::OracleError;
pub use esl::{Degeneracy, Esl, EslCandidate, Segment, dee, dv, see, sv, vee, vv};
pub use exact_number::{P3, Sign};
pub use face_hit::{FaceHit, face_hit};
pub use fraction::{FractionError, exact_visible_fraction, near_light_boundary};
pub use line::{Dir, Line};
pub use mesh::Mesh;
pub use multiface::{BlockOrGenerate, multiface, multiface_block, vertex_block};
pub use orientation::{orient_dir, orient_dirs, orient3d, proj_dot, proj_dot_dirs, side};
pub use plucker::{EdgeMeet, ExactLine, QRatio, inflated_eps2};
pub use qsqrt::QSqrt;
pub use silhouette::{AdjacentFace, EdgeClass, Viewer, edge_silhouette};
pub use support::{light_support_faces, segment_blocked_from_light};
