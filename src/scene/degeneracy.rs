//! The census of ε-degeneracies of a scene (the configurations that report §4's fat
//! rays of thickness ε must decide consistently): sliver and tiny faces, collinear and
//! overlapping edges, coplanar adjacent faces, T-junctions and close vertices. The
//! neighbourhood searches use the sparse grid of [`degeneracy_grid`](super::degeneracy_grid)
//! with cells of size max(ε, mean edge length).

use super::degeneracy_grid::{Grid, MAX_GRID_RESOLUTION};
use super::error::SceneError;
use super::geometry::{Plane, diameter, width};
use super::ids::{EdgeId, FaceId, VertexId};
use super::scene_core::Scene;
use glam::DVec3;
use serde::Serialize;

/// How many offending ids each [`Category`] keeps.
pub const SAMPLE_LIMIT: usize = 8;

/// One kind of degeneracy: how many were found and the first few (in increasing
/// order of their first id).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Category<T> {
    /// The number found.
    pub count: usize,
    /// The first [`SAMPLE_LIMIT`] of them.
    pub first: Vec<T>,
}

impl<T> Default for Category<T> {
    fn default() -> Self {
        Category {
            count: 0,
            first: Vec::new(),
        }
    }
}

impl<T> FromIterator<T> for Category<T> {
    fn from_iter<I: IntoIterator<Item = T>>(items: I) -> Self {
        let mut c = Category::default();
        items.into_iter().for_each(|x| c.push(x));
        c
    }
}

impl<T> Category<T> {
    fn push(&mut self, item: T) {
        self.count += 1;
        if self.first.len() < SAMPLE_LIMIT {
            self.first.push(item);
        }
    }
}

/// A vertex within ε of the interior of an edge it is not an endpoint of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TJunction {
    /// The vertex.
    pub vertex: VertexId,
    /// The edge.
    pub edge: EdgeId,
}

/// The degeneracies of a scene at a given ε.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DegeneracyReport {
    /// The ε used.
    pub eps: f64,
    /// The side of the grid's cells.
    pub cell_size: f64,
    /// Faces not smaller than ε whose width (smallest height, for a triangle) is below ε.
    pub sliver_faces: Category<FaceId>,
    /// Faces whose diameter is below ε.
    pub tiny_faces: Category<FaceId>,
    /// Pairs of edges at a common vertex whose three endpoints lie within ε of one
    /// line (the triangle they span has a height below ε over its longest side).
    pub collinear_edges: Category<[EdgeId; 2]>,
    /// Pairs of edges such that the shorter lies within ε of the longer one's line and
    /// their projections on it share more than ε.
    pub overlapping_edges: Category<[EdgeId; 2]>,
    /// Pairs of faces sharing an edge, each within ε of the other's best-fit plane.
    pub coplanar_faces: Category<[FaceId; 2]>,
    /// Vertices within ε of an edge, farther than ε from its endpoints.
    pub t_junctions: Category<TJunction>,
    /// Pairs of distinct vertices closer than ε.
    pub close_vertices: Category<[VertexId; 2]>,
}

impl Scene {
    /// The census of degeneracies at `eps` (> 0, finite). Builds layers 2 and 3.
    ///
    /// # Errors
    /// [`SceneError::InvalidTolerance`] if `eps` is not positive and finite.
    pub fn degeneracies(&self, eps: f64) -> Result<DegeneracyReport, SceneError> {
        if !(eps.is_finite() && eps > 0.0) {
            return Err(SceneError::InvalidTolerance {
                name: "eps",
                value: eps,
            });
        }
        let cell = (self.mean_edge_length())
            .max(eps)
            .max(self.diagonal() / MAX_GRID_RESOLUTION);
        let mut report = DegeneracyReport {
            eps,
            cell_size: cell,
            sliver_faces: Category::default(),
            tiny_faces: Category::default(),
            collinear_edges: Category::default(),
            overlapping_edges: Category::default(),
            coplanar_faces: Category::default(),
            t_junctions: Category::default(),
            close_vertices: Category::default(),
        };
        self.thin_faces(eps, &mut report);
        report.collinear_edges = self.collinear_edges(eps);
        report.coplanar_faces = self.coplanar_faces(eps);
        let edges = self.edge_grid(cell);
        report.overlapping_edges = self.overlapping_edges(eps, &edges);
        report.t_junctions = self.t_junctions(eps, &edges);
        report.close_vertices = self.close_vertices(eps, cell);
        Ok(report)
    }

    /// The mean length of the edges (builds layer 2).
    #[must_use]
    pub fn mean_edge_length(&self) -> f64 {
        let total: f64 = self.edge_ids().map(|e| self.edge_length(e)).sum();
        total / self.edge_count().max(1) as f64
    }

    /// The length of an edge (builds layer 2).
    #[must_use]
    pub fn edge_length(&self, e: EdgeId) -> f64 {
        let [a, b] = self.edge_points(e);
        a.distance(b)
    }

    fn thin_faces(&self, eps: f64, report: &mut DegeneracyReport) {
        let mut pts = Vec::new();
        for f in self.face_ids() {
            pts.clear();
            pts.extend(self.face_points(f));
            if diameter(&pts) < eps {
                report.tiny_faces.push(f);
            } else if width(&pts) < eps {
                report.sliver_faces.push(f);
            }
        }
    }

    fn collinear_edges(&self, eps: f64) -> Category<[EdgeId; 2]> {
        let mut found = Category::default();
        for v in (0..self.vertex_count() as u32).map(VertexId) {
            let p = self.vertex(v);
            let around: Vec<(VertexId, EdgeId)> = self
                .vertex_neighbors(v)
                .iter()
                .copied()
                .zip(self.vertex_edges(v))
                .collect();
            for (i, &(a, ea)) in around.iter().enumerate() {
                for &(b, eb) in &around[i + 1..] {
                    if triangle_width(p, self.vertex(a), self.vertex(b)) < eps {
                        found.push([ea.min(eb), ea.max(eb)]);
                    }
                }
            }
        }
        found
    }

    fn coplanar_faces(&self, eps: f64) -> Category<[FaceId; 2]> {
        let planes: Vec<Plane> = self
            .face_ids()
            .map(|f| Plane::of_polygon(&self.face_points(f).collect::<Vec<_>>()))
            .collect();
        let near = |f: FaceId, g: FaceId| {
            let (pf, pg) = (planes[f.index()], planes[g.index()]);
            pf.normal != DVec3::ZERO
                && pg.normal != DVec3::ZERO
                && self.face_points(g).all(|p| pf.distance(p) < eps)
                && self.face_points(f).all(|p| pg.distance(p) < eps)
        };
        let mut pairs = Vec::new();
        for e in self.edge_ids() {
            let faces = self.edge_faces(e);
            for (i, &f) in faces.iter().enumerate() {
                pairs.extend(faces[i + 1..].iter().filter(|&&g| near(f, g)).map(|&g| [f, g]));
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        pairs.into_iter().collect()
    }

    fn edge_grid(&self, cell: f64) -> Grid {
        let mut grid = Grid::new(cell, self.bbox().0);
        for e in self.edge_ids() {
            let [a, b] = self.edge_points(e);
            grid.insert_segment(a, b, e.0);
        }
        grid
    }

    fn overlapping_edges(&self, eps: f64, grid: &Grid) -> Category<[EdgeId; 2]> {
        let mut found = Category::default();
        let mut near = Vec::new();
        for e in self.edge_ids() {
            let [a, b] = self.edge_points(e);
            grid.query_segment(a, b, eps, &mut near);
            for &g in near.iter().filter(|&&g| g > e.0) {
                let [c, d] = self.edge_points(EdgeId(g));
                if segments_overlap(a, b, c, d, eps) {
                    found.push([e, EdgeId(g)]);
                }
            }
        }
        found
    }

    fn t_junctions(&self, eps: f64, grid: &Grid) -> Category<TJunction> {
        let mut found = Category::default();
        let mut near = Vec::new();
        for v in (0..self.vertex_count() as u32).map(VertexId) {
            let p = self.vertex(v);
            grid.query_point(p, eps, &mut near);
            for edge in near.iter().map(|&e| EdgeId(e)) {
                let ends = self.edge_vertices(edge);
                let [a, b] = self.edge_points(edge);
                if !ends.contains(&v) && p.distance(a) >= eps && p.distance(b) >= eps && segment_distance(p, a, b) < eps
                {
                    found.push(TJunction { vertex: v, edge });
                }
            }
        }
        found
    }

    fn close_vertices(&self, eps: f64, cell: f64) -> Category<[VertexId; 2]> {
        let mut grid = Grid::new(cell, self.bbox().0);
        for (i, &p) in self.vertices().iter().enumerate() {
            grid.insert_box(p, p, i as u32);
        }
        let mut found = Category::default();
        let mut near = Vec::new();
        for (i, &p) in self.vertices().iter().enumerate() {
            grid.query_point(p, eps, &mut near);
            for &j in near.iter().filter(|&&j| j as usize > i) {
                if p.distance(self.vertex(VertexId(j))) < eps {
                    found.push([VertexId(i as u32), VertexId(j)]);
                }
            }
        }
        found
    }
}

/// The height of a triangle over its longest side (0 if all three points coincide).
fn triangle_width(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let longest = a.distance(b).max(b.distance(c)).max(c.distance(a));
    if longest == 0.0 {
        0.0
    } else {
        (b - a).cross(c - a).length() / longest
    }
}

/// The distance from `p` to the segment `ab`.
fn segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let d = b - a;
    let len2 = d.length_squared();
    let t = if len2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    };
    p.distance(a + t * d)
}

/// Whether the shorter of `ab`, `cd` lies within `eps` of the longer one's line and
/// their projections on it share more than `eps`.
fn segments_overlap(a: DVec3, b: DVec3, c: DVec3, d: DVec3, eps: f64) -> bool {
    let ((a, b), (c, d)) = if a.distance_squared(b) >= c.distance_squared(d) {
        ((a, b), (c, d))
    } else {
        ((c, d), (a, b))
    };
    let len = a.distance(b);
    if len == 0.0 {
        return false;
    }
    let u = (b - a) / len;
    let off_line = |p: DVec3| (p - a).cross(u).length();
    if off_line(c) >= eps || off_line(d) >= eps {
        return false;
    }
    let (tc, td) = ((c - a).dot(u), (d - a).dot(u));
    tc.max(td).min(len) - tc.min(td).max(0.0) > eps
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_tests() {
        let p = |x: f64, y: f64| DVec3::new(x, y, 0.0);
        assert!(segments_overlap(p(0., 0.), p(2., 0.), p(1., 1e-9), p(3., 0.), 1e-6));
        assert!(!segments_overlap(p(0., 0.), p(1., 0.), p(1., 0.), p(2., 0.), 1e-6));
        assert!(!segments_overlap(p(0., 0.), p(2., 0.), p(1., 1e-3), p(3., 0.), 1e-6));
        assert!((segment_distance(p(1., 1.), p(0., 0.), p(2., 0.)) - 1.0).abs() < 1e-15);
        assert!(triangle_width(p(0., 0.), p(1., 1e-9), p(2., 0.)) < 1e-8);
    }
}
