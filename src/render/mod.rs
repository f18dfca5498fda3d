//! Pictures of the shadow boundaries.

mod render_svg;
mod render_view;

pub use render_svg::{AMBIENT, COORDINATE_DECIMALS, SHADING_LEVELS, Stroke, render_svg};
pub use render_view::{
    DEFAULT_FOV_Y_DEGREES, DEFAULT_HEIGHT, DEFAULT_WIDTH, FRAME_MARGIN, NEAR_FRACTION, Projection,
    VIEW_AZIMUTH_OFFSET_DEGREES, VIEW_ELEVATION_DEGREES, View,
};
