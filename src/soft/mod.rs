//! Soft shadows from a convex polygonal area light (§6.4): how much of the light each
//! receiver point sees; the hourglass of a light edge and a scene edge, the EsEEE
//! events it bounds, and the EsEE quadric swaths.

mod soft_fraction;
mod soft_hourglass;
mod soft_quadric;

pub use soft_fraction::{
    DEFAULT_SAMPLES_PER_SIDE, LIGHT_CONVEXITY_SIN, LIGHT_PLANARITY_REL, LightError, LightSamples, light_fully_visible,
    shade_of_fraction, visible_fraction,
};
pub use soft_hourglass::{
    EseeeCandidate, EseeeError, HOURGLASS_CHUNKS, HOURGLASS_RANGE_REL, HOURGLASS_SLACK_REL, Hourglass, eseee_all,
    eseee_candidates, eseee_triple, hourglass_edges,
};
pub use soft_quadric::{
    ESEE_PARALLEL_REL, ESEE_SPAN_SAMPLES, ESEE_SPAN_TOL, QUADRIC_NOISE_REL, QuadricError, QuadricPolyline, esee_line,
    esee_span, esee_spans, is_planar, quadric_polyline,
};
