//! The camera of the SVG pictures: where the eye is, what it looks at, and how camera
//! space maps to the picture (perspective or orthographic).
//!
//! Camera space: x to the right of the picture, y up the picture, z the depth along the
//! viewing direction (positive in front of the eye). The picture has its origin at the
//! top-left corner, x to the right and y down, in pixels.

use glam::{DVec2, DVec3};

/// The default picture width, in pixels.
pub const DEFAULT_WIDTH: u32 = 960;

/// The default picture height, in pixels.
pub const DEFAULT_HEIGHT: u32 = 720;

/// The vertical field of view of [`View::looking_at_scene`], in degrees: a moderate
/// telephoto, so that perspective reads without distorting the scene.
pub const DEFAULT_FOV_Y_DEGREES: f64 = 40.0;

/// How far [`View::looking_at_scene`] turns the camera around the vertical axis away
/// from the light's azimuth, in degrees: looking from exactly where the light is would
/// hide every shadow behind what casts it.
pub const VIEW_AZIMUTH_OFFSET_DEGREES: f64 = 35.0;

/// The camera's elevation above the horizontal plane through the scene's centre in
/// [`View::looking_at_scene`], in degrees (below it when the light is below the centre).
pub const VIEW_ELEVATION_DEGREES: f64 = 30.0;

/// Room left around the scene's bounding sphere in the picture (1 = touching the edges).
pub const FRAME_MARGIN: f64 = 1.08;

/// The least distance from the eye to the scene's centre in [`View::looking_at_scene`],
/// in bounding-sphere radii: every point of the scene stays well in front of the eye.
const MIN_DISTANCE_RADII: f64 = 1.5;

/// The near clipping plane's distance, as a fraction of the eye's distance to the target.
pub const NEAR_FRACTION: f64 = 1e-3;

/// A horizontal light offset (relative to the scene's radius) below which the light
/// counts as straight above or below the scene, and the default azimuth is used.
const AZIMUTH_DEGENERACY: f64 = 1e-9;

/// The scene radius used when the bounding box is empty, flat to a point or not finite.
const FALLBACK_RADIUS: f64 = 1.0;

/// How the camera space is projected onto the picture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// A pinhole camera.
    Perspective {
        /// The vertical field of view, in degrees.
        fov_y_degrees: f64,
    },
    /// A parallel projection.
    Orthographic {
        /// Half the height of the picture, in scene units.
        half_height: f64,
    },
}

/// A camera and the picture size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The eye (for an orthographic view, the plane through it orthogonal to the viewing
    /// direction is the one depths are measured from).
    pub eye: DVec3,
    /// The point looked at (the centre of the picture).
    pub target: DVec3,
    /// The direction that points up the picture (need not be orthogonal to the viewing
    /// direction, nor unit; when parallel to it another axis is used).
    pub up: DVec3,
    /// Perspective or orthographic.
    pub projection: Projection,
    /// Depths below this are clipped away (the near plane), in scene units.
    pub near: f64,
    /// The picture width, in pixels.
    pub width: u32,
    /// The picture height, in pixels.
    pub height: u32,
}

/// The camera frame and scales derived from a [`View`], ready to map points.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Camera {
    eye: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    /// Pixels per unit of `x / z` (perspective) or of `x` (orthographic).
    scale: f64,
    perspective: bool,
    center: DVec2,
    /// The near plane's depth.
    pub near: f64,
}

impl View {
    /// A 3/4 view of the box `bbox_min ..= bbox_max` (y up) from the side the light is
    /// on, so that the lit parts face the camera: the camera's azimuth around the
    /// vertical axis through the box centre is the light's turned by
    /// [`VIEW_AZIMUTH_OFFSET_DEGREES`] (from +x +z without a light, or with one straight
    /// above), its elevation is [`VIEW_ELEVATION_DEGREES`] (negative when the light is
    /// below the centre), and it stands far enough for the box's corners to fit the
    /// picture with [`FRAME_MARGIN`] (and at least 1.5 bounding-sphere radii away). Perspective, [`DEFAULT_FOV_Y_DEGREES`],
    /// [`DEFAULT_WIDTH`] × [`DEFAULT_HEIGHT`]. For a directional light, pass a point far
    /// along the direction towards the light. Non-finite input gives a unit view of the
    /// origin.
    #[must_use]
    pub fn looking_at_scene(bbox_min: DVec3, bbox_max: DVec3, light_position: Option<DVec3>) -> View {
        let (center, radius) = bounding_sphere(bbox_min, bbox_max);
        let light = light_position.filter(|p| p.is_finite());
        let to_light = light.map_or(DVec3::ZERO, |p| p - center);
        let horizontal = DVec3::new(to_light.x, 0.0, to_light.z);
        let azimuth = if horizontal.length() > AZIMUTH_DEGENERACY * radius {
            horizontal.z.atan2(horizontal.x)
        } else {
            std::f64::consts::FRAC_PI_4
        };
        let azimuth = azimuth + VIEW_AZIMUTH_OFFSET_DEGREES.to_radians();
        let elevation = VIEW_ELEVATION_DEGREES.to_radians() * if to_light.y < 0.0 { -1.0 } else { 1.0 };
        View::orbit(bbox_min, bbox_max, azimuth, elevation)
    }

    /// A perspective view of the whole box from the direction of `azimuth` (radians,
    /// from +x towards +z) and `elevation` (radians above the horizontal plane through
    /// the centre), framed as in [`View::looking_at_scene`].
    #[must_use]
    pub fn orbit(bbox_min: DVec3, bbox_max: DVec3, azimuth: f64, elevation: f64) -> View {
        let (center, radius) = bounding_sphere(bbox_min, bbox_max);
        let direction = DVec3::new(
            elevation.cos() * azimuth.cos(),
            elevation.sin(),
            elevation.cos() * azimuth.sin(),
        );
        let distance = framing_distance(bbox_min, bbox_max, center, direction).max(MIN_DISTANCE_RADII * radius);
        View {
            eye: center + distance * direction,
            target: center,
            up: DVec3::Y,
            projection: Projection::Perspective {
                fov_y_degrees: DEFAULT_FOV_Y_DEGREES,
            },
            near: NEAR_FRACTION * distance,
            width: DEFAULT_WIDTH,
            height: DEFAULT_HEIGHT,
        }
    }

    /// An orthographic view straight down the y axis onto the box `bbox_min ..=
    /// bbox_max`: +x to the right, −z up the picture, the box's x–z footprint fitting the
    /// picture with [`FRAME_MARGIN`]; [`DEFAULT_WIDTH`] × [`DEFAULT_HEIGHT`].
    #[must_use]
    pub fn top_view(bbox_min: DVec3, bbox_max: DVec3) -> View {
        let (center, radius) = bounding_sphere(bbox_min, bbox_max);
        let extent = if bbox_min.is_finite() && bbox_max.is_finite() {
            (bbox_max - bbox_min).abs()
        } else {
            DVec3::splat(2.0 * radius)
        };
        let aspect = f64::from(DEFAULT_WIDTH) / f64::from(DEFAULT_HEIGHT);
        let half_height = FRAME_MARGIN * (extent.z / 2.0).max(extent.x / 2.0 / aspect);
        let half_height = if half_height > 0.0 { half_height } else { radius };
        let distance = 2.0 * radius;
        View {
            eye: center + DVec3::new(0.0, distance, 0.0),
            target: center,
            up: DVec3::NEG_Z,
            projection: Projection::Orthographic { half_height },
            near: NEAR_FRACTION * distance,
            width: DEFAULT_WIDTH,
            height: DEFAULT_HEIGHT,
        }
    }

    /// The same view with another picture size (each side at least one pixel).
    #[must_use]
    pub fn with_size(self, width: u32, height: u32) -> View {
        View {
            width: width.max(1),
            height: height.max(1),
            ..self
        }
    }

    /// The picture size as floats, each side at least one pixel.
    pub(crate) fn size(&self) -> DVec2 {
        DVec2::new(f64::from(self.width.max(1)), f64::from(self.height.max(1)))
    }

    /// The camera frame of this view (non-finite when the view is).
    pub(crate) fn camera(&self) -> Camera {
        let forward = (self.target - self.eye).normalize_or_zero();
        let right = camera_right(forward, self.up);
        let up = right.cross(forward);
        let size = self.size();
        let (scale, perspective) = match self.projection {
            Projection::Perspective { fov_y_degrees } => {
                let half = (fov_y_degrees.to_radians() / 2.0).tan();
                (size.y / 2.0 / half, true)
            }
            Projection::Orthographic { half_height } => (size.y / 2.0 / half_height, false),
        };
        Camera {
            eye: self.eye,
            right,
            up,
            forward,
            scale,
            perspective,
            center: size / 2.0,
            near: self.near,
        }
    }
}

/// The centre and radius of the box's bounding sphere, with fallbacks for empty,
/// point-like or non-finite boxes.
fn bounding_sphere(bbox_min: DVec3, bbox_max: DVec3) -> (DVec3, f64) {
    if !(bbox_min.is_finite() && bbox_max.is_finite()) {
        return (DVec3::ZERO, FALLBACK_RADIUS);
    }
    let center = (bbox_min + bbox_max) / 2.0;
    let radius = (bbox_max - bbox_min).length() / 2.0;
    let radius = if radius > 0.0 && radius.is_finite() {
        radius
    } else {
        FALLBACK_RADIUS
    };
    (center, radius)
}

/// The least distance from the box centre, along the unit `direction` (from the centre
/// to the eye), at which a camera looking back at the centre with the default field of
/// view and picture size sees all eight corners of the box with [`FRAME_MARGIN`]
/// (zero for a non-finite box).
fn framing_distance(bbox_min: DVec3, bbox_max: DVec3, center: DVec3, direction: DVec3) -> f64 {
    if !(bbox_min.is_finite() && bbox_max.is_finite()) {
        return 0.0;
    }
    let aspect = f64::from(DEFAULT_WIDTH) / f64::from(DEFAULT_HEIGHT);
    let tan_y = (DEFAULT_FOV_Y_DEGREES.to_radians() / 2.0).tan();
    let tan_x = tan_y * aspect;
    let forward = -direction;
    let right = camera_right(forward, DVec3::Y);
    let up = right.cross(forward);
    let mut distance = 0.0f64;
    for i in 0..8 {
        let pick = |bit: u32, lo: f64, hi: f64| if i & bit == 0 { lo } else { hi };
        let corner = DVec3::new(
            pick(1, bbox_min.x, bbox_max.x),
            pick(2, bbox_min.y, bbox_max.y),
            pick(4, bbox_min.z, bbox_max.z),
        );
        let r = corner - center;
        let spread = (r.dot(right).abs() / tan_x).max(r.dot(up).abs() / tan_y);
        distance = distance.max(r.dot(direction) + FRAME_MARGIN * spread);
    }
    distance
}

/// The unit vector to the right of the picture: `forward × up`, or with the coordinate
/// axis least aligned with `forward` when `up` is parallel to it (or zero).
fn camera_right(forward: DVec3, up: DVec3) -> DVec3 {
    let right = forward.cross(up).normalize_or_zero();
    if right != DVec3::ZERO || forward == DVec3::ZERO {
        return right;
    }
    let a = forward.abs();
    let axis = if a.x <= a.y && a.x <= a.z {
        DVec3::X
    } else if a.y <= a.z {
        DVec3::Y
    } else {
        DVec3::Z
    };
    forward.cross(axis).normalize_or_zero()
}

impl Camera {
    /// A point in camera space: `(x right, y up, z depth)`.
    pub fn camera_space(&self, p: DVec3) -> DVec3 {
        let d = p - self.eye;
        DVec3::new(d.dot(self.right), d.dot(self.up), d.dot(self.forward))
    }

    /// The unit viewing direction, in scene coordinates.
    pub fn forward(&self) -> DVec3 {
        self.forward
    }

    /// The picture position of a camera-space point in front of the near plane.
    pub fn picture_space(&self, c: DVec3) -> DVec2 {
        let (x, y) = if self.perspective {
            (c.x / c.z, c.y / c.z)
        } else {
            (c.x, c.y)
        };
        DVec2::new(self.center.x + self.scale * x, self.center.y - self.scale * y)
    }
}
