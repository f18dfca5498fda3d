//! Soft shadows from a convex polygonal area light (§6.4): how much of the light each
//! receiver point sees.

mod soft_fraction;

pub use soft_fraction::{
    DEFAULT_SAMPLES_PER_SIDE, LIGHT_CONVEXITY_SIN, LIGHT_PLANARITY_REL, LightError, LightSamples, light_fully_visible,
    shade_of_fraction, visible_fraction,
};
