//! Wavefront OBJ loading through `tobj` (f64 coordinates, polygons kept, one index per
//! corner). The line validator ([`obj_scan`](super::obj_scan)) checks the text first and
//! locates errors by line; each OBJ object or group becomes a [`SceneObject`]; vertices
//! with bit-identical coordinates (−0 and +0 being the same point) are welded, across
//! objects too, so that connectivity is found; faces are repaired as described in
//! [`repair`](super::repair), and everything done is listed in a [`LoadReport`].
//! Nearly coincident vertices are left alone: the ε machinery handles them.

use super::error::{ObjErrorKind, SceneError};
use super::obj_scan::{Scan, scan};
use super::repair::{
    CONVEXITY_TOLERANCE, DEGENERATE_REL_TOLERANCE, NONPLANAR_REL_TOLERANCE, Repair, RepairKind, Tolerances, repair_face,
};
use super::scene_core::{Scene, SceneObject};
use glam::DVec3;
use serde::Serialize;
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// How [`Scene::load_obj`] and [`Scene::parse_obj`] treat their input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadOptions {
    /// Repair faces (see [`RepairKind`]); when false, faces go unchanged to
    /// [`Scene::from_objects`], which rejects faces that visit a vertex twice.
    pub repair: bool,
    /// Non-planarity that triggers triangulation, relative to the face's size
    /// (default [`NONPLANAR_REL_TOLERANCE`]).
    pub nonplanar_tolerance: f64,
    /// Twice the area below which a face is dropped, relative to its size squared
    /// (default [`DEGENERATE_REL_TOLERANCE`]).
    pub degenerate_tolerance: f64,
    /// Sine of the clockwise turn above which a corner is reflex (default
    /// [`CONVEXITY_TOLERANCE`]).
    pub convexity_tolerance: f64,
}

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions {
            repair: true,
            nonplanar_tolerance: NONPLANAR_REL_TOLERANCE,
            degenerate_tolerance: DEGENERATE_REL_TOLERANCE,
            convexity_tolerance: CONVEXITY_TOLERANCE,
        }
    }
}

/// What the loader found and did.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct LoadReport {
    /// The file (or the name given for messages).
    pub file: String,
    /// The number of `v` statements.
    pub vertex_records: usize,
    /// The number of `f` statements.
    pub face_records: usize,
    /// `v` statements used by no face (not in the scene).
    pub unreferenced_vertices: usize,
    /// Referenced `v` statements merged into another one with the same coordinates.
    pub welded_vertices: usize,
    /// Statements ignored, by keyword (`"other"` for unknown keywords).
    pub ignored_statements: BTreeMap<String, usize>,
    /// Every repair, in file order.
    pub repairs: Vec<Repair>,
}

impl LoadReport {
    /// The number of repairs of each kind.
    #[must_use]
    pub fn repair_counts(&self) -> BTreeMap<RepairKind, usize> {
        let mut counts = BTreeMap::new();
        for r in &self.repairs {
            *counts.entry(r.kind).or_insert(0) += 1;
        }
        counts
    }
}

/// The faces of the OBJ text, before repair, as the reader returned them.
struct RawScene {
    points: Vec<DVec3>,
    faces: Vec<Vec<u32>>,
    objects: Vec<(String, usize)>,
}

impl Scene {
    /// Loads an OBJ file (see [`Scene::parse_obj`]).
    ///
    /// # Errors
    /// [`SceneError::Io`] if the file cannot be read, [`SceneError::Parse`] with
    /// [`ObjErrorKind::InvalidUtf8`] if it is not UTF-8, and those of [`Scene::parse_obj`].
    pub fn load_obj(path: impl AsRef<Path>, options: &LoadOptions) -> Result<(Scene, LoadReport), SceneError> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|source| SceneError::Io {
            path: path.to_owned(),
            source,
        })?;
        let file = path.display().to_string();
        let text = std::str::from_utf8(&bytes).map_err(|e| {
            let line = 1 + bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count();
            SceneError::Parse {
                file: file.clone(),
                line,
                kind: ObjErrorKind::InvalidUtf8,
            }
        })?;
        Scene::parse_obj(text, &file, options)
    }

    /// Parses an OBJ text; `file` names it in messages and in the report.
    ///
    /// Vertex indices must name earlier `v` statements (negative ones count back from
    /// the last). Texture coordinates, normals, materials, lines and points are
    /// ignored (counted in [`LoadReport::ignored_statements`]); the `vt`/`vn` parts of
    /// face corners must be integers but are not range-checked.
    ///
    /// # Errors
    /// [`SceneError::Parse`] for the first malformed line (with its number),
    /// [`SceneError::Empty`] if no face remains, [`SceneError::InvalidTolerance`] for
    /// bad options, and those of [`Scene::from_objects`] when `repair` is off.
    pub fn parse_obj(text: &str, file: &str, options: &LoadOptions) -> Result<(Scene, LoadReport), SceneError> {
        let tolerances = check_options(options)?;
        let scan = scan(text, file)?;
        let raw = read_with_tobj(&scan, file)?;
        let (points, corners) = weld(&raw.points);
        let faces: Vec<Vec<u32>> = raw
            .faces
            .iter()
            .map(|f| f.iter().map(|&v| corners[v as usize]).collect())
            .collect();
        let mut report = LoadReport {
            file: file.to_owned(),
            vertex_records: scan.vertex_records,
            face_records: scan.face_lines.len(),
            unreferenced_vertices: scan.vertex_records - scan.referenced,
            welded_vertices: scan.referenced.saturating_sub(points.len()),
            ignored_statements: scan.ignored.clone(),
            repairs: Vec::new(),
        };
        let (faces, objects) = if options.repair {
            repair_all(
                &points,
                faces,
                &raw.objects,
                &scan.face_lines,
                tolerances,
                &mut report.repairs,
            )
        } else {
            (faces, object_table(&raw.objects))
        };
        if faces.is_empty() {
            return Err(SceneError::Empty {
                origin: file.to_owned(),
            });
        }
        Ok((Scene::from_objects(points, faces, objects)?, report))
    }
}

fn check_options(options: &LoadOptions) -> Result<Tolerances, SceneError> {
    let named = [
        ("nonplanar_tolerance", options.nonplanar_tolerance),
        ("degenerate_tolerance", options.degenerate_tolerance),
        ("convexity_tolerance", options.convexity_tolerance),
    ];
    if let Some(&(name, value)) = named.iter().find(|(_, v)| !(v.is_finite() && *v >= 0.0)) {
        return Err(SceneError::InvalidTolerance { name, value });
    }
    Ok(Tolerances {
        nonplanar: options.nonplanar_tolerance,
        degenerate: options.degenerate_tolerance,
        convexity: options.convexity_tolerance,
    })
}

/// Runs `tobj` on the validated text; faces keep the order of the `f` lines.
fn read_with_tobj(scan: &Scan, file: &str) -> Result<RawScene, SceneError> {
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = scan.sanitized.as_bytes();
    let (models, _materials) = tobj::load_obj_buf(&mut reader, &options, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| SceneError::Reader {
            file: file.to_owned(),
            message: e.to_string(),
        })?;
    let mut raw = RawScene {
        points: Vec::new(),
        faces: Vec::new(),
        objects: Vec::new(),
    };
    for model in models.iter().filter(|m| !m.mesh.indices.is_empty()) {
        let mesh = &model.mesh;
        let base = raw.points.len() as u32;
        raw.points
            .extend(mesh.positions.chunks_exact(3).map(|c| DVec3::new(c[0], c[1], c[2])));
        let before = raw.faces.len();
        let mut next = 0;
        let arities = mesh.face_arities.iter().map(|&a| a as usize);
        let arities: Box<dyn Iterator<Item = usize>> = if mesh.face_arities.is_empty() {
            Box::new(std::iter::repeat_n(3, mesh.indices.len() / 3))
        } else {
            Box::new(arities)
        };
        for arity in arities {
            raw.faces
                .push(mesh.indices[next..next + arity].iter().map(|&i| base + i).collect());
            next += arity;
        }
        raw.objects.push((model.name.clone(), raw.faces.len() - before));
    }
    if raw.faces.len() != scan.face_lines.len() {
        let message = format!("{} faces read for {} `f` lines", raw.faces.len(), scan.face_lines.len());
        return Err(SceneError::Reader {
            file: file.to_owned(),
            message,
        });
    }
    Ok(raw)
}

/// Welds bit-identical points (−0 = +0): the distinct points in order of first
/// appearance, and the new index of every input point.
fn weld(points: &[DVec3]) -> (Vec<DVec3>, Vec<u32>) {
    let key = |p: DVec3| p.to_array().map(|c| if c == 0.0 { 0u64 } else { c.to_bits() });
    let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(points.len());
    let mut unique = Vec::with_capacity(points.len());
    let remap = points
        .iter()
        .map(|&p| {
            *seen.entry(key(p)).or_insert_with(|| {
                unique.push(DVec3::from_array(p.to_array().map(|c| if c == 0.0 { 0.0 } else { c })));
                (unique.len() - 1) as u32
            })
        })
        .collect();
    (unique, remap)
}

/// Objects of consecutive faces, from `(name, face count)`.
fn object_table(objects: &[(String, usize)]) -> Vec<SceneObject> {
    let mut start = 0u32;
    objects
        .iter()
        .map(|(name, count)| {
            let faces = start..start + *count as u32;
            start = faces.end;
            SceneObject {
                name: name.clone(),
                faces,
            }
        })
        .collect()
}

/// Repairs every face; returns the new faces and object table.
fn repair_all(
    points: &[DVec3],
    faces: Vec<Vec<u32>>,
    objects: &[(String, usize)],
    face_lines: &[usize],
    tol: Tolerances,
    repairs: &mut Vec<Repair>,
) -> (Vec<Vec<u32>>, Vec<SceneObject>) {
    let mut out = Vec::with_capacity(faces.len());
    let mut counts = Vec::with_capacity(objects.len());
    let mut faces = faces.into_iter().zip(face_lines);
    let mut events = Vec::new();
    for (object, (name, count)) in objects.iter().enumerate() {
        let before = out.len();
        for (face, &line) in faces.by_ref().take(*count) {
            repair_face(points, &face, tol, &mut out, &mut events);
            repairs.extend(events.drain(..).map(|(kind, arity, measure, faces_out)| Repair {
                line,
                object,
                kind,
                arity,
                measure,
                faces_out,
            }));
        }
        counts.push((name.clone(), out.len() - before));
    }
    (out, object_table(&counts))
}
