//! Procedural benchmark scenes: closed, outward-oriented triangle meshes (UV spheres
//! and tori), an upward-facing floor quad, the `spheres_over_floor` family for scaling
//! studies, and [`with_floor`] to stand a loaded model on a floor.
//!
//! The up axis is y (as for the default light of the ray sets): floors are horizontal
//! planes `y = const` facing +y. Faces are counter-clockwise seen from the outside.

use super::error::SceneError;
use super::scene_core::{Scene, SceneObject};
use glam::{DVec2, DVec3};
use std::f64::consts::TAU;

/// The fewest stacks (latitude bands) of a [`uv_sphere`]: two caps and no band between.
pub const MIN_SPHERE_STACKS: u32 = 2;

/// The fewest slices (longitude sectors) of a [`uv_sphere`], and the fewest rings and
/// sides of a [`torus`]: a triangle is the smallest closed polygon.
pub const MIN_RING_SEGMENTS: u32 = 3;

/// The most stacks, slices, rings or sides a builder uses; larger requests are clamped
/// so that the vertex count stays far below the 32-bit id limit (4096² ≈ 1.7 · 10⁷).
pub const MAX_RING_SEGMENTS: u32 = 4096;

/// The largest triangle budget [`spheres_over_floor`] honours; larger targets are
/// clamped to it (about 1 GB of mesh).
pub const MAX_TARGET_TRIANGLES: usize = 10_000_000;

/// The name given to the floor object by [`with_floor`] and [`spheres_over_floor`].
pub const FLOOR_OBJECT: &str = "floor";

/// A mesh as vertex table and faces (indices into the table), the input of
/// [`Scene::from_faces`].
type Mesh = (Vec<DVec3>, Vec<Vec<u32>>);

/// A UV sphere of `stacks` latitude bands and `slices` longitude sectors around the
/// y axis: one vertex at each pole, `stacks − 1` rings of `slices` vertices (no
/// duplicate on the seam), caps of `slices` triangles and bands of `2 · slices`
/// triangles, so `2 · slices · (stacks − 1)` triangles in all, closed and oriented
/// outward. Counts are clamped to [`MIN_SPHERE_STACKS`] / [`MIN_RING_SEGMENTS`] ..
/// [`MAX_RING_SEGMENTS`]; the radius is used as given (a negative one turns the
/// sphere inside out, a zero one collapses it to a point).
#[must_use]
pub fn uv_sphere(center: DVec3, radius: f64, stacks: u32, slices: u32) -> (Vec<DVec3>, Vec<Vec<u32>>) {
    let stacks = stacks.clamp(MIN_SPHERE_STACKS, MAX_RING_SEGMENTS);
    let slices = slices.clamp(MIN_RING_SEGMENTS, MAX_RING_SEGMENTS);
    let rings = stacks - 1;
    let mut vertices = Vec::with_capacity((rings * slices + 2) as usize);
    vertices.push(center + DVec3::new(0.0, radius, 0.0));
    for i in 1..stacks {
        let theta = std::f64::consts::PI * f64::from(i) / f64::from(stacks);
        let (sin_t, cos_t) = theta.sin_cos();
        for j in 0..slices {
            let (sin_p, cos_p) = (TAU * f64::from(j) / f64::from(slices)).sin_cos();
            vertices.push(center + radius * DVec3::new(sin_t * cos_p, cos_t, sin_t * sin_p));
        }
    }
    vertices.push(center - DVec3::new(0.0, radius, 0.0));
    (vertices, sphere_faces(rings, slices))
}

/// The faces of [`uv_sphere`]: vertex 0 is the north pole, ring `r` (0-based, from the
/// north) holds vertices `1 + r · slices ..`, the last vertex is the south pole.
fn sphere_faces(rings: u32, slices: u32) -> Vec<Vec<u32>> {
    let south = 1 + rings * slices;
    let at = |ring: u32, j: u32| 1 + ring * slices + j % slices;
    let mut faces = Vec::with_capacity((2 * slices * rings) as usize);
    for j in 0..slices {
        faces.push(vec![0, at(0, j + 1), at(0, j)]);
    }
    for r in 0..rings - 1 {
        for j in 0..slices {
            let (a, b, c, d) = (at(r, j), at(r, j + 1), at(r + 1, j + 1), at(r + 1, j));
            faces.push(vec![a, b, c]);
            faces.push(vec![a, c, d]);
        }
    }
    for j in 0..slices {
        faces.push(vec![at(rings - 1, j), at(rings - 1, j + 1), south]);
    }
    faces
}

/// A torus around the y axis through `center`: the tube's centre line is the circle of
/// radius `major` in the plane `y = center.y`, the tube has radius `minor`. `rings`
/// sections around the axis times `sides` vertices around the tube, each cell split
/// into two triangles: `2 · rings · sides` triangles, closed (Euler characteristic 0)
/// and oriented outward. Counts are clamped to [`MIN_RING_SEGMENTS`] ..
/// [`MAX_RING_SEGMENTS`]; the surface intersects itself when `minor ≥ major`.
#[must_use]
pub fn torus(center: DVec3, major: f64, minor: f64, rings: u32, sides: u32) -> (Vec<DVec3>, Vec<Vec<u32>>) {
    let rings = rings.clamp(MIN_RING_SEGMENTS, MAX_RING_SEGMENTS);
    let sides = sides.clamp(MIN_RING_SEGMENTS, MAX_RING_SEGMENTS);
    let mut vertices = Vec::with_capacity((rings * sides) as usize);
    for i in 0..rings {
        let (sin_u, cos_u) = (TAU * f64::from(i) / f64::from(rings)).sin_cos();
        for j in 0..sides {
            let (sin_v, cos_v) = (TAU * f64::from(j) / f64::from(sides)).sin_cos();
            let spoke = major + minor * cos_v;
            vertices.push(center + DVec3::new(spoke * cos_u, minor * sin_v, spoke * sin_u));
        }
    }
    let at = |i: u32, j: u32| (i % rings) * sides + j % sides;
    let mut faces = Vec::with_capacity((2 * rings * sides) as usize);
    for i in 0..rings {
        for j in 0..sides {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            faces.push(vec![a, b, c]);
            faces.push(vec![a, c, d]);
        }
    }
    (vertices, faces)
}

/// A horizontal quad at height `y` spanning `min_xz ..= max_xz` (x in the first
/// component, z in the second), counter-clockwise seen from above: its normal is +y
/// when `min_xz < max_xz` componentwise.
#[must_use]
pub fn floor_quad(min_xz: DVec2, max_xz: DVec2, y: f64) -> (Vec<DVec3>, Vec<Vec<u32>>) {
    let vertices = vec![
        DVec3::new(min_xz.x, y, min_xz.y),
        DVec3::new(min_xz.x, y, max_xz.y),
        DVec3::new(max_xz.x, y, max_xz.y),
        DVec3::new(max_xz.x, y, min_xz.y),
    ];
    (vertices, vec![vec![0, 1, 2, 3]])
}

/// The spheres of [`spheres_over_floor`]: `(centre, radius)`, all clear of the floor
/// (each lowest point is 0.3 above it) and of each other.
pub const SPHERES_OVER_FLOOR: [([f64; 3], f64); 4] = [
    ([-1.5, 1.3, -1.0], 1.0),
    ([1.4, 1.1, -0.9], 0.8),
    ([-0.9, 0.9, 1.5], 0.6),
    ([1.3, 0.8, 1.4], 0.5),
];

/// The floor of [`spheres_over_floor`]: the square `[-FLOOR_HALF_SIZE, FLOOR_HALF_SIZE]²`
/// of the plane `y = 0`.
pub const FLOOR_HALF_SIZE: f64 = 4.0;

/// The benchmark family for scaling studies: the four spheres of [`SPHERES_OVER_FLOOR`]
/// floating above the floor quad of [`FLOOR_HALF_SIZE`], objects `sphere0` ..
/// `sphere3` then [`FLOOR_OBJECT`].
///
/// All spheres share one tessellation, [`uv_sphere`] with `s` stacks and `k` slices,
/// so the scene has `8 · k · (s − 1) + 1` faces (the floor is one quad). For a target
/// `T` (clamped to [`MAX_TARGET_TRIANGLES`]): `s − 1 = max(2, round(√(T / 16)))`
/// (slices about twice the stacks, so cells are roughly square) and
/// `k = max(3, round((T − 1) / (8 · (s − 1))))`. The count is then within
/// `4 · (s − 1) ≈ √T` of `T`, about 3 % at `T = 1000` and 0.3 % at `T = 100 000`
/// (targets below 49 give 49 faces).
#[must_use]
pub fn spheres_over_floor(target_triangles: usize) -> Scene {
    let (stacks, slices) = sphere_tessellation(target_triangles);
    let mut parts: Vec<(String, Mesh)> = SPHERES_OVER_FLOOR
        .iter()
        .enumerate()
        .map(|(i, &(c, r))| (format!("sphere{i}"), uv_sphere(DVec3::from(c), r, stacks, slices)))
        .collect();
    let half = DVec2::splat(FLOOR_HALF_SIZE);
    parts.push((FLOOR_OBJECT.to_owned(), floor_quad(-half, half, 0.0)));
    let (vertices, faces, objects) = merge_objects(parts);
    Scene::from_objects(vertices, faces, objects).expect("the builders' meshes are valid scenes")
}

/// The `(stacks, slices)` of [`spheres_over_floor`] for a target triangle count.
fn sphere_tessellation(target_triangles: usize) -> (u32, u32) {
    /// Triangles per unit of `(s − 1)²` for the four spheres at `k = 2 (s − 1)`.
    const TRIANGLES_PER_BAND_SQUARED: f64 = 16.0;
    /// Triangles per unit of `k · (s − 1)` for the four spheres.
    const TRIANGLES_PER_CELL: f64 = 8.0;
    let target = target_triangles.min(MAX_TARGET_TRIANGLES) as f64;
    let bands = (target / TRIANGLES_PER_BAND_SQUARED).sqrt().round().max(2.0);
    let slices = ((target - 1.0) / (TRIANGLES_PER_CELL * bands)).round();
    let slices = slices.clamp(f64::from(MIN_RING_SEGMENTS), f64::from(MAX_RING_SEGMENTS));
    (bands as u32 + 1, slices as u32)
}

/// Concatenates named meshes into one vertex table, one face list and the object table.
fn merge_objects(parts: Vec<(String, Mesh)>) -> (Vec<DVec3>, Vec<Vec<u32>>, Vec<SceneObject>) {
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    let mut objects = Vec::with_capacity(parts.len());
    for (name, part) in parts {
        append_object((&mut vertices, &mut faces, &mut objects), name, part);
    }
    (vertices, faces, objects)
}

/// Appends one named object (its points and faces, indices local to it) to a scene
/// description.
fn append_object(
    (vertices, faces, objects): (&mut Vec<DVec3>, &mut Vec<Vec<u32>>, &mut Vec<SceneObject>),
    name: String,
    (points, part_faces): Mesh,
) {
    let base = vertices.len() as u32;
    let start = faces.len() as u32;
    vertices.extend(points);
    faces.extend(
        part_faces
            .into_iter()
            .map(|f| f.into_iter().map(|v| v.saturating_add(base)).collect::<Vec<_>>()),
    );
    objects.push(SceneObject {
        name,
        faces: start..faces.len() as u32,
    });
}

/// The scene with one more object, [`FLOOR_OBJECT`]: an upward-facing quad in the plane
/// `y = bbox min y` (so it touches the scene's lowest points) covering the bounding
/// box's x–z footprint enlarged by `margin` times the scene's diagonal on every side.
/// The scene's vertices, faces and objects are kept as they are, the floor's four
/// vertices and one face come last.
///
/// # Errors
/// [`SceneError::InvalidTolerance`] if `margin` is negative or not finite, and those of
/// [`Scene::from_objects`] (for instance [`SceneError::CoordinateOutOfRange`] when the
/// margin puts the floor beyond the coordinate range).
pub fn with_floor(scene: &Scene, margin: f64) -> Result<Scene, SceneError> {
    if !margin.is_finite() || margin < 0.0 {
        return Err(SceneError::InvalidTolerance {
            name: "floor margin",
            value: margin,
        });
    }
    let (lo, hi) = scene.bbox();
    let pad = DVec2::splat(margin * scene.diagonal());
    let (floor_vertices, floor_faces) = floor_quad(DVec2::new(lo.x, lo.z) - pad, DVec2::new(hi.x, hi.z) + pad, lo.y);
    let mut vertices = scene.vertices().to_vec();
    let mut faces: Vec<Vec<u32>> = scene
        .face_ids()
        .map(|f| scene.face(f).iter().map(|v| v.0).collect())
        .collect();
    let mut objects = scene.objects().to_vec();
    append_object(
        (&mut vertices, &mut faces, &mut objects),
        FLOOR_OBJECT.to_owned(),
        (floor_vertices, floor_faces),
    );
    Scene::from_objects(vertices, faces, objects)
}
