//! The regions of a meshed face (§6.5): the triangles inside the face, grouped into
//! connected components across edges that are neither constraints nor border, each with
//! a sample point well inside it (where the radiance of the region can be evaluated).

use super::meshing_arrange::{Arrangement, orient};
use super::meshing_cdt::Region;
use super::meshing_plane::FacePlane;
use super::meshing_triangulate::Cdt;
use glam::DVec2;
use spade::Triangulation;
use spade::handles::FixedFaceHandle;
use spade::handles::InnerTag;
use std::collections::VecDeque;

/// A region in the face's scaled frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RawRegion {
    /// The triangle (output index) of largest inradius.
    pub best: u32,
    /// Its incenter.
    pub incenter: DVec2,
    /// Its inradius.
    pub inradius: f64,
    /// Triangles in the region.
    pub count: usize,
    /// Area (scaled units).
    pub area: f64,
}

impl RawRegion {
    /// The region in 3D units.
    pub fn to_region(self, plane: &FacePlane) -> Region {
        Region {
            sample: plane.lift(self.incenter),
            inradius: self.inradius / plane.scale,
            triangles: self.count,
            sample_triangle: self.best,
            area: self.area / (plane.scale * plane.scale),
        }
    }
}

/// The triangles inside the face (spade handle indices, counter-clockwise), their regions
/// and the regions.
#[derive(Clone, Debug, Default)]
pub(crate) struct RegionsBuilt {
    /// Triangles, in spade's face order.
    pub triangles: Vec<[u32; 3]>,
    /// Region of each triangle.
    pub triangle_region: Vec<u32>,
    /// The regions, in the order of their first triangle.
    pub regions: Vec<RawRegion>,
}

/// Finds the triangles inside the face and their regions. Inside means not reachable
/// from the outer face without crossing a constraint edge (the border is made of
/// constraint edges); when a border piece was refused (`by_position`), a triangle is
/// inside if its centroid is inside the face polygon instead.
pub(crate) fn regions_of(cdt: &Cdt, arr: &Arrangement, by_position: bool) -> RegionsBuilt {
    let inside = if by_position {
        inside_by_position(cdt, arr)
    } else {
        inside_by_flood(cdt)
    };
    let mut out = RegionsBuilt::default();
    let mut triangle_of_face = vec![u32::MAX; cdt.num_all_faces()];
    for face in cdt.inner_faces().filter(|f| inside[f.fix().index()]) {
        triangle_of_face[face.fix().index()] = out.triangles.len() as u32;
        out.triangles.push(face.vertices().map(|v| v.fix().index() as u32));
    }
    out.triangle_region = vec![u32::MAX; out.triangles.len()];
    for face in cdt.inner_faces() {
        let t = triangle_of_face[face.fix().index()];
        if t != u32::MAX && out.triangle_region[t as usize] == u32::MAX {
            let region = flood_region(
                cdt,
                face.fix(),
                &triangle_of_face,
                &mut out.triangle_region,
                out.regions.len(),
            );
            out.regions.push(region);
        }
    }
    out
}

/// Marks the triangles reachable from the outer face across non-constraint edges as
/// outside; the others are inside. Indexed by spade face index.
fn inside_by_flood(cdt: &Cdt) -> Vec<bool> {
    let mut outside = vec![false; cdt.num_all_faces()];
    let mut queue = VecDeque::new();
    for face in cdt.inner_faces() {
        let open_to_outer = face
            .adjacent_edges()
            .iter()
            .any(|e| !e.is_constraint_edge() && e.rev().face().is_outer());
        if open_to_outer {
            outside[face.fix().index()] = true;
            queue.push_back(face.fix());
        }
    }
    while let Some(f) = queue.pop_front() {
        for e in cdt.face(f).adjacent_edges() {
            let Some(next) = e.rev().face().as_inner() else {
                continue;
            };
            if !e.is_constraint_edge() && !outside[next.fix().index()] {
                outside[next.fix().index()] = true;
                queue.push_back(next.fix());
            }
        }
    }
    outside.iter().map(|&o| !o).collect()
}

/// Inside when the triangle's centroid is inside the face polygon.
fn inside_by_position(cdt: &Cdt, arr: &Arrangement) -> Vec<bool> {
    let mut inside = vec![false; cdt.num_all_faces()];
    let n = arr.polygon.len();
    for face in cdt.inner_faces() {
        let [a, b, c] = face.positions().map(|p| DVec2::new(p.x, p.y));
        let g = (a + b + c) / 3.0;
        inside[face.fix().index()] = (0..n).all(|i| orient(arr.polygon[i], arr.polygon[(i + 1) % n], g) >= 0.0);
    }
    inside
}

/// Floods one region from `start` across non-constraint edges between inside triangles,
/// labelling its triangles `label`, and measures it.
fn flood_region(
    cdt: &Cdt,
    start: FixedFaceHandle<InnerTag>,
    triangle_of_face: &[u32],
    triangle_region: &mut [u32],
    label: usize,
) -> RawRegion {
    let label = label as u32;
    let mut region = RawRegion {
        best: triangle_of_face[start.index()],
        incenter: DVec2::ZERO,
        inradius: -1.0,
        count: 0,
        area: 0.0,
    };
    let mut queue = VecDeque::from([start]);
    triangle_region[triangle_of_face[start.index()] as usize] = label;
    while let Some(f) = queue.pop_front() {
        let face = cdt.face(f);
        let t = triangle_of_face[f.index()];
        let [a, b, c] = face.positions().map(|p| DVec2::new(p.x, p.y));
        let (incenter, inradius, area) = incircle(a, b, c);
        region.count += 1;
        region.area += area;
        if inradius > region.inradius || (inradius == region.inradius && t < region.best) {
            (region.best, region.incenter, region.inradius) = (t, incenter, inradius);
        }
        for e in face.adjacent_edges() {
            let Some(next) = e.rev().face().as_inner() else {
                continue;
            };
            let nt = triangle_of_face[next.fix().index()];
            if !e.is_constraint_edge() && nt != u32::MAX && triangle_region[nt as usize] == u32::MAX {
                triangle_region[nt as usize] = label;
                queue.push_back(next.fix());
            }
        }
    }
    region.inradius = region.inradius.max(0.0);
    region
}

/// Incenter, inradius and area of a triangle (the incenter is the mean of the corners
/// weighted by the lengths of the opposite sides; a degenerate triangle gives its
/// centroid and radius 0).
pub(crate) fn incircle(a: DVec2, b: DVec2, c: DVec2) -> (DVec2, f64, f64) {
    let (la, lb, lc) = (b.distance(c), c.distance(a), a.distance(b));
    let perimeter = la + lb + lc;
    let area = 0.5 * (b - a).perp_dot(c - a).abs();
    if !(perimeter > 0.0 && area > 0.0) {
        return ((a + b + c) / 3.0, 0.0, area);
    }
    let incenter = (a * la + b * lb + c * lc) / perimeter;
    (incenter, 2.0 * area / perimeter, area)
}
