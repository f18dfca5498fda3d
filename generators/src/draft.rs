//! Scenes under construction, in integer lattice units, before placement.

use crate::exact_int::orient3d_int;
use crate::lattice::{I3, shl, to_f64};
use crate::types::{P3, SceneDesc, bbox_diagonal};

/// A scene in integer units: faces are cycles of vertex indices.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Draft {
    pub(crate) vertices: Vec<I3>,
    pub(crate) faces: Vec<Vec<u32>>,
}

impl Draft {
    /// Adds a vertex and returns its index.
    pub(crate) fn vertex(&mut self, v: I3) -> u32 {
        self.vertices.push(v);
        (self.vertices.len() - 1) as u32
    }

    /// Adds a face given by its points (new vertices, shared with no other face).
    pub(crate) fn face_of(&mut self, points: &[I3]) -> usize {
        let face = points.iter().map(|&p| self.vertex(p)).collect();
        self.faces.push(face);
        self.faces.len() - 1
    }

    /// Appends another object (no shared vertex index).
    pub(crate) fn append(&mut self, other: &Draft) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.faces
            .extend(other.faces.iter().map(|f| f.iter().map(|i| i + base).collect()));
    }

    /// Every coordinate multiplied by `2^bits`.
    pub(crate) fn shifted(&self, bits: u32) -> Draft {
        Draft {
            vertices: self.vertices.iter().map(|&v| shl(v, bits)).collect(),
            faces: self.faces.clone(),
        }
    }

    /// The points of face `f`.
    pub(crate) fn face_points(&self, f: usize) -> Vec<I3> {
        self.faces
            .get(f)
            .map(|face| {
                face.iter()
                    .filter_map(|&i| self.vertices.get(i as usize).copied())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Reverses face `f` (keeping its first vertex first).
    pub(crate) fn flip_face(&mut self, f: usize) {
        if let Some(face) = self.faces.get_mut(f).filter(|face| face.len() > 1) {
            face[1..].reverse();
        }
    }

    /// Orients every face so that `interior` lies behind it (convex objects).
    pub(crate) fn orient_outward(&mut self, interior: I3) {
        for f in 0..self.faces.len() {
            let p = self.face_points(f);
            if p.len() >= 3 && orient3d_int(p[0], p[1], p[2], interior) > 0 {
                self.flip_face(f);
            }
        }
    }

    /// The bounding-box diagonal of the vertices, in units.
    pub(crate) fn size(&self) -> f64 {
        let pts: Vec<P3> = self.vertices.iter().map(|&v| to_f64(v)).collect();
        bbox_diagonal(&pts)
    }

    /// The placed scene.
    pub(crate) fn place(&self, map: impl Fn(I3) -> P3) -> SceneDesc {
        SceneDesc {
            vertices: self.vertices.iter().map(|&v| map(v)).collect(),
            faces: self.faces.clone(),
        }
    }
}

/// A built degenerate configuration: the scene in units, the feature that lines are
/// aimed at, and the ulps step applied to one vertex after placement.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Built {
    pub(crate) plan: crate::frame::Plan,
    pub(crate) draft: Draft,
    pub(crate) target: crate::lines::Target,
    pub(crate) family: &'static str,
    pub(crate) vertex_ulps: Option<(u32, usize, i64)>,
}

impl Built {
    /// The target for lines, with the size of the scene.
    pub(crate) fn target_with(v: I3, edge: (I3, I3), plane: Option<[I3; 3]>, draft: &Draft) -> crate::lines::Target {
        crate::lines::Target {
            v,
            edge,
            plane,
            size: draft.size(),
        }
    }

    /// The placed scene (`extra` points, such as the line's, take part in the fit of
    /// the placement) and the placement.
    pub(crate) fn place(&self, extra: &[I3]) -> (crate::frame::Placed, SceneDesc) {
        let mut all = self.draft.vertices.clone();
        all.extend_from_slice(extra);
        let placed = crate::frame::Placed::new(&self.plan, &all);
        let mut scene = placed.scene(&self.draft);
        let moved = self
            .vertex_ulps
            .and_then(|(v, axis, n)| Some((scene.vertices.get_mut(v as usize)?, axis, n)));
        if let Some((p, axis, n)) = moved {
            p[axis % 3] = crate::ulps::ulps(p[axis % 3], n);
        }
        (placed, scene)
    }

    /// The scene alone as a [`crate::types::SceneCase`].
    pub(crate) fn scene_case(&self) -> crate::types::SceneCase {
        let (placed, scene) = self.place(&[]);
        crate::types::SceneCase {
            scale: bbox_diagonal(&scene.vertices),
            scene,
            eps: placed.eps,
            family: self.family,
        }
    }
}
