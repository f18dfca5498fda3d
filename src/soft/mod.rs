//! Soft shadows of area lights (§6.4): the hourglass of a light edge and a scene edge,
//! the EsEEE events it bounds, and the EsEE quadric swaths.

mod soft_hourglass;
mod soft_quadric;

pub use soft_hourglass::{
    EseeeCandidate, EseeeError, HOURGLASS_CHUNKS, HOURGLASS_RANGE_REL, HOURGLASS_SLACK_REL, Hourglass, eseee_all,
    eseee_candidates, eseee_triple, hourglass_edges,
};
pub use soft_quadric::{
    ESEE_PARALLEL_REL, ESEE_SPAN_SAMPLES, ESEE_SPAN_TOL, QUADRIC_NOISE_REL, QuadricError, QuadricPolyline, esee_line,
    esee_span, esee_spans, is_planar, quadric_polyline,
};
