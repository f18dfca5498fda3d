//! Self-checks of a [`Scene`]: layer 1 against its invariants and every lazy layer
//! that exists against layer 1 (report §7). Always compiled, for tests and debugging.

use super::connectivity::EdgeLayer;
use super::error::SceneError;
use super::ids::{EdgeId, VertexId};
use super::scene_core::{Scene, bounding_box, check_face, check_objects};

fn corrupt(layer: &'static str, detail: String) -> SceneError {
    SceneError::Corrupt { layer, detail }
}

impl Scene {
    /// Checks every invariant of layer 1 and of the lazy layers that have been built
    /// (it builds none): the error names the first offending vertex, edge or face.
    ///
    /// # Errors
    /// The first violated invariant, usually as [`SceneError::Corrupt`].
    pub fn validate(&self) -> Result<(), SceneError> {
        self.validate_layer1()?;
        if let Some(layer) = self.edge_layer.get() {
            self.validate_edges(layer)?;
        }
        if self.layers_built().vertex_faces {
            self.validate_vertex_faces()?;
        }
        if self.layers_built().edge_faces {
            self.validate_edge_faces()?;
        }
        Ok(())
    }

    /// Panics with a clear message if [`Scene::validate`] finds a problem.
    ///
    /// # Panics
    /// When the scene is not well formed.
    #[track_caller]
    pub fn assert_well_formed(&self) {
        if let Err(e) = self.validate() {
            panic!("the scene is not well formed: {e}");
        }
    }

    fn validate_layer1(&self) -> Result<(), SceneError> {
        super::scene_core::check_vertices(&self.vertices)?;
        if self.face_count() == 0 {
            return Err(SceneError::Empty {
                origin: "Scene".to_owned(),
            });
        }
        let monotone = self.face_starts.windows(2).all(|w| w[0] <= w[1]);
        if self.face_starts[0] != 0 || !monotone || *self.face_starts.last().unwrap() as usize != self.corners.len() {
            return Err(corrupt(
                "face table",
                "the face offsets are not a partition of the corners".into(),
            ));
        }
        for f in self.face_ids() {
            let raw: Vec<u32> = self.face(f).iter().map(|v| v.0).collect();
            check_face(f, &raw, self.vertex_count())?;
        }
        check_objects(&self.objects, self.face_count())?;
        if bounding_box(&self.vertices) != self.bbox {
            return Err(corrupt(
                "bounding box",
                format!("{:?} is not the vertices' box", self.bbox),
            ));
        }
        Ok(())
    }

    fn validate_edges(&self, layer: &EdgeLayer) -> Result<(), SceneError> {
        let n = self.vertex_count();
        if layer.neighbor_starts.len() != n + 1 || layer.edge_starts.len() != n + 1 {
            return Err(corrupt(
                "layer 2",
                "the offset tables do not have one entry per vertex".into(),
            ));
        }
        for v in (0..n as u32).map(VertexId) {
            let row = layer.neighbors(v);
            if !row.windows(2).all(|w| w[0] < w[1]) || row.contains(&v) {
                return Err(corrupt(
                    "layer 2",
                    format!("the neighbours of {v} are not increasing and distinct from it"),
                ));
            }
            if let Some(w) = row.iter().find(|&&w| layer.neighbors(w).binary_search(&v).is_err()) {
                return Err(corrupt(
                    "layer 2",
                    format!("{w} is a neighbour of {v} but not the reverse"),
                ));
            }
        }
        for (i, &[a, b]) in layer.edges.iter().enumerate() {
            let e = EdgeId(i as u32);
            if a >= b || layer.edge_between(a, b) != Some(e) {
                return Err(corrupt(
                    "layer 2",
                    format!("edge {e} ({a}, {b}) is not found back by its endpoints"),
                ));
            }
        }
        self.validate_edges_against_faces(layer)
    }

    /// Every face side is an edge, and every edge is the side of some face.
    fn validate_edges_against_faces(&self, layer: &EdgeLayer) -> Result<(), SceneError> {
        let mut used = vec![false; layer.edges.len()];
        for f in self.face_ids() {
            let face = self.face(f);
            for (i, &a) in face.iter().enumerate() {
                let b = face[(i + 1) % face.len()];
                let e = layer
                    .edge_between(a, b)
                    .ok_or_else(|| corrupt("layer 2", format!("the side ({a}, {b}) of face {f} is not an edge")))?;
                used[e.index()] = true;
            }
        }
        match used.iter().position(|&u| !u) {
            Some(e) => Err(corrupt("layer 2", format!("edge e{e} is on no face"))),
            None => Ok(()),
        }
    }

    fn validate_vertex_faces(&self) -> Result<(), SceneError> {
        let mut total = 0;
        for v in (0..self.vertex_count() as u32).map(VertexId) {
            let faces = self.vertex_faces(v);
            total += faces.len();
            if !faces.windows(2).all(|w| w[0] < w[1]) {
                return Err(corrupt("layer 3", format!("the faces of {v} are not increasing")));
            }
            if let Some(f) = faces.iter().find(|&&f| !self.face(f).contains(&v)) {
                return Err(corrupt(
                    "layer 3",
                    format!("face {f} is listed at {v} but does not use it"),
                ));
            }
        }
        self.check_total("vertex → faces", total)
    }

    fn validate_edge_faces(&self) -> Result<(), SceneError> {
        let mut total = 0;
        for e in self.edge_ids() {
            let faces = self.edge_faces(e);
            total += faces.len();
            if faces.is_empty() || !faces.windows(2).all(|w| w[0] < w[1]) {
                return Err(corrupt(
                    "layer 3",
                    format!("the faces of edge {e} are empty or not increasing"),
                ));
            }
            if let Some(&f) = faces.iter().find(|&&f| !self.face_edges(f).any(|x| x == e)) {
                return Err(corrupt(
                    "layer 3",
                    format!("face {f} is listed on edge {e} but does not have it"),
                ));
            }
        }
        self.check_total("edge → faces", total)
    }

    /// A layer-3 table has one entry per face corner.
    fn check_total(&self, what: &str, total: usize) -> Result<(), SceneError> {
        if total == self.corner_count() {
            return Ok(());
        }
        let detail = format!("{what} holds {total} entries for {} face corners", self.corner_count());
        Err(corrupt("layer 3", detail))
    }
}
