//! The configurations of the stability maps (issue 6, item 5): scenes in which a ray
//! passes through a degenerate spot (a vertex or an edge shared by faces of a closed
//! mesh, a sliver thinner than ε, a T-junction, a gap between coplanar faces narrower
//! than ε), and the grids of perturbations of that ray, in ulps and in units of ε.
//!
//! Every configuration is laid out so that the coordinates of the degenerate spot are
//! far from zero (an ulp of zero is a subnormal, so a perturbation "in ulps" of a zero
//! coordinate would not move the ray at all), and so that the target of the ray lies
//! well past the surface, far from every other element.

use glam::DVec3;

use crate::lines::Line;
use crate::scene::{Scene, SceneError, VertexId};

/// ε of every configuration, in scene units (the scenes are about 2 units across):
/// the ε of the casting-stability tests.
pub const STABILITY_EPS: f64 = 1e-6;

/// The smallest and the largest side of a map, in perturbations: below 16 a map says
/// nothing, above 1024 the exact panel takes hours.
pub const STABILITY_SIZES: std::ops::RangeInclusive<usize> = 16..=1024;

/// The half-width of a map in units of ε: the ε map spans ±2ε around the degenerate
/// ray, so it shows the ray leaving the ε-neighbourhood of the spot.
pub const EPS_MAP_HALF_WIDTH: f64 = 2.0;

/// Bands and sectors of the latitude–longitude sphere of the closed-mesh
/// configurations (the sphere of the casting-stability tests).
const SPHERE_BANDS: u32 = 5;
/// See [`SPHERE_BANDS`].
const SPHERE_SECTORS: u32 = 7;
/// The sphere vertex the shared-vertex ray goes through: ring 2, sector 3, whose three
/// coordinates are all far from zero.
const SPHERE_VERTEX: u32 = 1 + SPHERE_SECTORS + 3;
/// The second endpoint of the shared edge: ring 2, sector 4, beside [`SPHERE_VERTEX`]
/// on the same latitude.
const SPHERE_EDGE_END: u32 = SPHERE_VERTEX + 1;
/// Where along the shared edge the ray enters (the point is rounded to f64, so it
/// lies only nearly on the edge).
const EDGE_ENTRY_FRACTION: f64 = 0.7;
/// The offset of the ray sources from the radial direction: the rays are not radial,
/// so no symmetry of the sphere helps any method.
const SOURCE_OFFSET: DVec3 = DVec3::new(0.31, -0.23, 0.17);
/// The translation of the floor configurations: exact in f64 for their coordinates,
/// and it moves the degenerate spots away from zero.
const FLOOR_SHIFT: DVec3 = DVec3::new(0.5, 0.25, 0.125);
/// The height of the floor sources above the floor, and how far past the floor (in
/// line parameters) the floor targets lie.
const FLOOR_SOURCE_HEIGHT: f64 = 3.0;
/// See [`FLOOR_SOURCE_HEIGHT`]: the target is half the source height below the floor.
const FLOOR_TARGET_PARAMETER: f64 = 1.5;
/// The sliver's hair: how far its vertex lies off the diagonal it splits (well below ε).
const SLIVER_HAIR: f64 = 0.1 * STABILITY_EPS;
/// Where along the pyramid's base diagonal the sliver ray enters.
const SLIVER_ENTRY_FRACTION: f64 = 0.7;
/// The height inside the pyramid (above its base) of the sliver ray's target.
const SLIVER_TARGET_HEIGHT: f64 = 0.1;
/// The width of the coplanar gap, in units of ε (narrower than ε).
const GAP_WIDTH_EPS: f64 = 0.25;

/// A scene and a ray through one of its degenerate spots (issue 6, item 5).
#[derive(Clone, Debug)]
pub struct StabilityConfig {
    /// A short name, used in file names: `vertex`, `edge`, `sliver`, `t-junction`, `gap`.
    pub name: &'static str,
    /// What the configuration is, in a few words (the picture's title).
    pub title: &'static str,
    /// The scene.
    pub scene: Scene,
    /// The ray's source, outside the surface.
    pub origin: DVec3,
    /// The degenerate spot the unperturbed ray goes through (line parameter 1).
    pub through: DVec3,
    /// The line parameter of the ray's target: past the surface, far from every other
    /// element. A ray *passes* when nothing blocks it before this parameter.
    pub t_end: f64,
    /// The two coordinate axes (0 = x, 1 = y, 2 = z) along which the through-point is
    /// perturbed: those most nearly perpendicular to the ray.
    pub axes: [usize; 2],
    /// ε of the ε methods.
    pub eps: f64,
}

/// The unit of a map's perturbations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum PerturbationUnit {
    /// The through-point's coordinates along the two axes moved by whole ulps, across
    /// ±N/2 ulps.
    Ulps,
    /// The through-point moved perpendicularly to the ray across ±2ε
    /// ([`EPS_MAP_HALF_WIDTH`]), in steps of 4ε/N.
    Eps,
}

impl PerturbationUnit {
    /// Both units, in the order of the pictures.
    pub const ALL: [PerturbationUnit; 2] = [PerturbationUnit::Ulps, PerturbationUnit::Eps];

    /// The name used in file names and tables: `ulps` or `eps`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            PerturbationUnit::Ulps => "ulps",
            PerturbationUnit::Eps => "eps",
        }
    }
}

/// The five configurations where methods fail, in a fixed order.
///
/// # Errors
/// None in practice: the scenes are fixed; a [`SceneError`] would mean a scene of
/// this module is malformed.
pub fn stability_configs() -> Result<Vec<StabilityConfig>, SceneError> {
    let sphere = lat_long_sphere(SPHERE_BANDS, SPHERE_SECTORS)?;
    Ok(vec![
        shared_vertex(sphere.clone()),
        shared_edge(sphere),
        sliver()?,
        t_junction()?,
        coplanar_gap()?,
    ])
}

/// A closed latitude–longitude sphere of radius 1 centred at the origin, its poles on
/// the z axis: [`uv_sphere`](crate::uv_sphere) (poles on y) with y and z swapped, so
/// vertex 0 is the north pole and ring `i` (from 1) holds vertices
/// `1 + (i − 1)·sectors ..`. The degenerate configurations of the stability maps and
/// of the casting-stability tests are placed on it.
pub fn lat_long_sphere(bands: u32, sectors: u32) -> Result<Scene, SceneError> {
    let (v, f) = crate::scene::uv_sphere(DVec3::ZERO, 1.0, bands, sectors);
    Scene::from_faces(v.into_iter().map(|p| DVec3::new(p.x, p.z, p.y)).collect(), f)
}

/// The line parameter of the point of the line `origin → through` nearest `c`.
fn nearest_parameter(origin: DVec3, through: DVec3, c: DVec3) -> f64 {
    let r = through - origin;
    (c - origin).dot(r) / r.length_squared()
}

/// The two coordinate axes most nearly perpendicular to `dir`, in increasing order.
fn perpendicular_axes(dir: DVec3) -> [usize; 2] {
    let a = dir.abs();
    let along = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    match along {
        0 => [1, 2],
        1 => [0, 2],
        _ => [0, 1],
    }
}

fn config(
    name: &'static str,
    title: &'static str,
    scene: Scene,
    origin: DVec3,
    through: DVec3,
    t_end: f64,
) -> StabilityConfig {
    StabilityConfig {
        name,
        title,
        scene,
        origin,
        through,
        t_end,
        axes: perpendicular_axes(through - origin),
        eps: STABILITY_EPS,
    }
}

/// A ray from far outside through a vertex of the closed sphere (shared by six faces),
/// towards the sphere's centre.
fn shared_vertex(sphere: Scene) -> StabilityConfig {
    let p = sphere.vertex(VertexId(SPHERE_VERTEX));
    let origin = p * 5.0 + SOURCE_OFFSET;
    let t_end = nearest_parameter(origin, p, DVec3::ZERO);
    config(
        "vertex",
        "ray through a shared vertex of a closed mesh",
        sphere,
        origin,
        p,
        t_end,
    )
}

/// A ray from outside through a rounded point of an edge shared by two faces of the
/// closed sphere, towards the sphere's centre.
fn shared_edge(sphere: Scene) -> StabilityConfig {
    let a = sphere.vertex(VertexId(SPHERE_VERTEX));
    let b = sphere.vertex(VertexId(SPHERE_EDGE_END));
    let p = a + EDGE_ENTRY_FRACTION * (b - a);
    let origin = (a + b) * 3.0 + SOURCE_OFFSET;
    let t_end = nearest_parameter(origin, p, DVec3::ZERO);
    config(
        "edge",
        "ray along an edge shared by two faces",
        sphere,
        origin,
        p,
        t_end,
    )
}

/// A closed square pyramid (base (±1, ±1, 0), apex (0, 0, 1)) whose base is split
/// along its diagonal from vertex 0 to vertex 2 by vertex 5, `hair` off the diagonal:
/// the last face is a sliver thinner than `hair` and the one before its complement.
pub fn sliver_pyramid(hair: f64) -> Result<Scene, SceneError> {
    let v = vec![
        DVec3::new(-1., -1., 0.),
        DVec3::new(1., -1., 0.),
        DVec3::new(1., 1., 0.),
        DVec3::new(-1., 1., 0.),
        DVec3::new(0., 0., 1.),
        DVec3::new(hair, -hair, 0.),
    ];
    let f = vec![
        vec![0, 1, 4],
        vec![1, 2, 4],
        vec![2, 3, 4],
        vec![3, 0, 4],
        vec![0, 5, 1],
        vec![1, 5, 2],
        vec![0, 3, 2],
        vec![0, 2, 5],
    ];
    Scene::from_faces(v, f)
}

/// The sliver pyramid ([`sliver_pyramid`]); the ray enters the base from below at a
/// rounded point of the diagonal.
fn sliver() -> Result<StabilityConfig, SceneError> {
    let scene = sliver_pyramid(SLIVER_HAIR)?;
    let p = DVec3::new(-1., -1., 0.) + SLIVER_ENTRY_FRACTION * DVec3::new(2., 2., 0.);
    let origin = DVec3::new(0.1, 0.05, -FLOOR_SOURCE_HEIGHT);
    let t_end = 1.0 + SLIVER_TARGET_HEIGHT / FLOOR_SOURCE_HEIGHT;
    Ok(config(
        "sliver",
        "ray grazing a sliver thinner than eps",
        scene,
        origin,
        p,
        t_end,
    ))
}

/// A floor of one big triangle and three small ones whose shared vertex lies on the
/// big triangle's edge (a T-junction, no connectivity across it); the ray goes
/// through the junction from above.
fn t_junction() -> Result<StabilityConfig, SceneError> {
    let v: Vec<DVec3> = [
        [0., 0., 0.],
        [2., 0., 0.],
        [1., 2., 0.],
        [1., 0., 0.], // on the edge (0, 1): the T-junction
        [0., -2., 0.],
        [2., -2., 0.],
    ]
    .iter()
    .map(|&p| DVec3::from_array(p) + FLOOR_SHIFT)
    .collect();
    let p = v[3];
    let f = vec![vec![0, 1, 2], vec![0, 4, 3], vec![3, 4, 5], vec![3, 5, 1]];
    let scene = Scene::from_faces(v, f)?;
    let origin = p + DVec3::new(0.37, 0.21, FLOOR_SOURCE_HEIGHT);
    Ok(config(
        "t-junction",
        "ray through a T-junction",
        scene,
        origin,
        p,
        FLOOR_TARGET_PARAMETER,
    ))
}

/// Two coplanar squares, unconnected, with a gap narrower than ε between them; the
/// ray goes from above through the edge of the left square that borders the gap.
fn coplanar_gap() -> Result<StabilityConfig, SceneError> {
    let g = GAP_WIDTH_EPS * STABILITY_EPS;
    let v: Vec<DVec3> = [
        [-0.5, -0.25, 0.],
        [0.5, -0.25, 0.],
        [0.5, 0.75, 0.],
        [-0.5, 0.75, 0.],
        [0.5 + g, -0.25, 0.],
        [1.5, -0.25, 0.],
        [1.5, 0.75, 0.],
        [0.5 + g, 0.75, 0.],
    ]
    .iter()
    .map(|&p| DVec3::from_array(p) + FLOOR_SHIFT)
    .collect();
    let scene = Scene::from_faces(v, vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]])?;
    let p = DVec3::new(0.5, 0.125, 0.) + FLOOR_SHIFT;
    let origin = p + DVec3::new(-0.29, 0.19, FLOOR_SOURCE_HEIGHT);
    Ok(config(
        "gap",
        "ray through a coplanar gap narrower than eps",
        scene,
        origin,
        p,
        FLOOR_TARGET_PARAMETER,
    ))
}

/// The representable value `n` steps (ulps) from `x`, across zero if need be,
/// saturating at the largest finite values; NaN stays NaN.
#[must_use]
pub fn step_ulps(x: f64, n: i64) -> f64 {
    const SIGN: u64 = 1 << 63;
    if x.is_nan() {
        return x;
    }
    let max_key = i64::try_from(f64::MAX.to_bits()).unwrap_or(i64::MAX);
    let bits = x.to_bits();
    let magnitude = i64::try_from(bits & !SIGN).unwrap_or(max_key).min(max_key);
    let key = if bits & SIGN == 0 { magnitude } else { -magnitude };
    let k = key.saturating_add(n).clamp(-max_key, max_key);
    let out = if k < 0 {
        SIGN | k.unsigned_abs()
    } else {
        k.unsigned_abs()
    };
    f64::from_bits(out)
}

/// `p` with coordinate `axis` (0, 1 or 2) replaced by `f` of it; any other axis
/// leaves `p` as it is.
fn map_coordinate(p: DVec3, axis: usize, f: impl Fn(f64) -> f64) -> DVec3 {
    match axis {
        0 => DVec3::new(f(p.x), p.y, p.z),
        1 => DVec3::new(p.x, f(p.y), p.z),
        2 => DVec3::new(p.x, p.y, f(p.z)),
        _ => p,
    }
}

impl StabilityConfig {
    /// The unperturbed ray.
    #[must_use]
    pub fn ray(&self) -> Line {
        Line::new(self.origin, self.through)
    }

    /// The offsets of a map of side `n` at pixel column `i` (left to right) and row `j`
    /// (top to bottom): `(i − n/2, n − 1 − j − n/2)`, so the degenerate ray is at
    /// column n/2 and the second axis grows upwards.
    #[must_use]
    pub fn offsets(n: usize, i: usize, j: usize) -> (i64, i64) {
        let half = i64::try_from(n / 2).unwrap_or(0);
        let col = i64::try_from(i).unwrap_or(0);
        let row = i64::try_from(n.saturating_sub(1).saturating_sub(j)).unwrap_or(0);
        (col - half, row - half)
    }

    /// The ray of pixel `(i, j)` of a map of side `n` in `unit`: the source is fixed,
    /// the through-point is moved (see [`PerturbationUnit`]).
    #[must_use]
    pub fn perturbed(&self, unit: PerturbationUnit, n: usize, i: usize, j: usize) -> Line {
        let (di, dj) = Self::offsets(n, i, j);
        let mut p = self.through;
        match unit {
            PerturbationUnit::Ulps => {
                let [a, b] = self.axes;
                p = map_coordinate(p, a, |x| step_ulps(x, di));
                p = map_coordinate(p, b, |x| step_ulps(x, dj));
            }
            PerturbationUnit::Eps => {
                let [u, v] = self.eps_basis();
                let step = 2.0 * EPS_MAP_HALF_WIDTH * self.eps / n.max(1) as f64;
                p += (di as f64 * step) * u + (dj as f64 * step) * v;
            }
        }
        Line::new(self.origin, p)
    }

    /// The directions of the ε map: the two perturbation axes made perpendicular to
    /// the ray and to each other (Gram–Schmidt), so the map shows the ray's distance
    /// from the spot in true units of ε.
    #[must_use]
    pub fn eps_basis(&self) -> [DVec3; 2] {
        let d = (self.through - self.origin).normalize_or_zero();
        let axis = |k: usize| DVec3::AXES.get(k).copied().unwrap_or(DVec3::ZERO);
        let u = (axis(self.axes[0]) - axis(self.axes[0]).dot(d) * d).normalize_or_zero();
        let w = axis(self.axes[1]);
        let v = (w - w.dot(d) * d - w.dot(u) * u).normalize_or_zero();
        [u, v]
    }

    /// The names of the two perturbation axes, e.g. `["x", "z"]`.
    #[must_use]
    pub fn axis_names(&self) -> [&'static str; 2] {
        const NAMES: [&str; 3] = ["x", "y", "z"];
        self.axes.map(|a| NAMES.get(a).copied().unwrap_or("?"))
    }
}
