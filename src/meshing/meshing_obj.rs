//! The subdivided mesh as Wavefront OBJ (§6.5: "the output of the algorithm is a
//! subdivided mesh"): every face's triangles, one material per [`Shade`], and a summary
//! of what meshing did.

use super::meshing_cdt::FaceMesh;
use super::meshing_shade::Shade;
use crate::scene::FaceId;
use serde::Serialize;
use std::io::{self, Write};

/// The shades in the order their groups are written.
const SHADE_ORDER: [Shade; 3] = [Shade::Lit, Shade::Penumbra, Shade::Umbra];

/// Writes the meshes as one OBJ (§6.5): all vertices (f64 written so that they read back
/// exactly), then the triangles grouped by material, `usemtl lit` / `usemtl penumbra` /
/// `usemtl umbra` ([`Shade::material`]) before each group. `shades[m][r]` is the shade of
/// region `r` of mesh `m`.
///
/// # Errors
/// [`io::ErrorKind::InvalidInput`] if a mesh has no shade list or a region no shade, a
/// triangle names a missing vertex or region, or a vertex is not finite (nothing is
/// written then); otherwise the writer's errors.
pub fn write_obj(w: &mut impl Write, meshes: &[FaceMesh], shades: &[Vec<Shade>]) -> io::Result<()> {
    write_obj_with_mtllib(w, meshes, shades, None)
}

/// [`write_obj`] with an optional `mtllib` line naming the material library (see
/// [`write_mtl`]).
///
/// # Errors
/// Those of [`write_obj`].
pub fn write_obj_with_mtllib(
    w: &mut impl Write,
    meshes: &[FaceMesh],
    shades: &[Vec<Shade>],
    mtllib: Option<&str>,
) -> io::Result<()> {
    check_obj_input(meshes, shades)?;
    write_checked(w, meshes, shades, None, mtllib)
}

/// The vertex-colour ramp of [`write_obj_coloured`]: a vertex that sees none of the
/// light gets this grey level, one that sees all of it white, linearly in between
/// (grey = `FRACTION_RAMP_AMBIENT + (1 − FRACTION_RAMP_AMBIENT)·fraction`). Not black:
/// an umbra keeps the ambient light of the scene, so its shape stays readable.
pub const FRACTION_RAMP_AMBIENT: f64 = 0.15;

/// The decimals of the colour components [`write_obj_coloured`] writes: a grey level
/// reads back within `0.5·10⁻⁶` of [`fraction_colour`], below any visible step.
pub const COLOUR_DECIMALS: usize = 6;

/// The colour of a vertex that sees `fraction` of the light (§6.4), on the grey ramp
/// of [`FRACTION_RAMP_AMBIENT`]; the fraction is clamped to `[0, 1]`.
#[must_use]
pub fn fraction_colour(fraction: f64) -> [f64; 3] {
    let g = FRACTION_RAMP_AMBIENT + (1.0 - FRACTION_RAMP_AMBIENT) * fraction.clamp(0.0, 1.0);
    [g; 3]
}

/// [`write_obj_with_mtllib`] with a colour per vertex (§6.4 soft shadows): each vertex
/// line is `v x y z r g b` (the vertex-colour extension MeshLab, Blender and tobj
/// read), the colour [`fraction_colour`] of the vertex's visible fraction, written with
/// [`COLOUR_DECIMALS`] decimals; the triangles are grouped by shade as in
/// [`write_obj`]. `fractions[m][i]` is the visible fraction at vertex `i` of mesh `m`;
/// viewers interpolate the colours linearly across each triangle, as §6.4 lights a
/// sampled mesh.
///
/// # Errors
/// Those of [`write_obj`], and [`io::ErrorKind::InvalidInput`] if a mesh has no
/// fraction list, a list's length differs from the mesh's vertex count, or a fraction
/// is NaN (nothing is written then).
pub fn write_obj_coloured(
    w: &mut impl Write,
    meshes: &[FaceMesh],
    shades: &[Vec<Shade>],
    fractions: &[Vec<f64>],
    mtllib: Option<&str>,
) -> io::Result<()> {
    check_obj_input(meshes, shades)?;
    check_fractions(meshes, fractions)?;
    write_checked(w, meshes, shades, Some(fractions), mtllib)
}

/// Checks one fraction per vertex of every mesh, none NaN.
fn check_fractions(meshes: &[FaceMesh], fractions: &[Vec<f64>]) -> io::Result<()> {
    let invalid = |what: String| Err(io::Error::new(io::ErrorKind::InvalidInput, what));
    if fractions.len() < meshes.len() {
        return invalid(format!(
            "{} meshes but {} fraction lists",
            meshes.len(),
            fractions.len()
        ));
    }
    for (mesh, list) in meshes.iter().zip(fractions) {
        let f = mesh.face;
        if list.len() != mesh.vertices.len() {
            return invalid(format!(
                "face {f}: {} vertices, {} fractions",
                mesh.vertices.len(),
                list.len()
            ));
        }
        if let Some(i) = list.iter().position(|x| x.is_nan()) {
            return invalid(format!("face {f}: the fraction of vertex {i} is NaN"));
        }
    }
    Ok(())
}

/// Writes checked meshes, with vertex colours when `fractions` is given.
fn write_checked(
    w: &mut impl Write,
    meshes: &[FaceMesh],
    shades: &[Vec<Shade>],
    fractions: Option<&[Vec<f64>]>,
    mtllib: Option<&str>,
) -> io::Result<()> {
    let vertices: usize = meshes.iter().map(|m| m.vertices.len()).sum();
    let triangles: usize = meshes.iter().map(|m| m.triangles.len()).sum();
    writeln!(w, "# epsvis subdivided mesh (report section 6.5)")?;
    writeln!(
        w,
        "# {} faces, {vertices} vertices, {triangles} triangles",
        meshes.len()
    )?;
    if let Some(name) = mtllib {
        writeln!(w, "mtllib {name}")?;
    }
    let mut offsets = Vec::with_capacity(meshes.len());
    let mut next = 1usize;
    for (m, mesh) in meshes.iter().enumerate() {
        offsets.push(next);
        next += mesh.vertices.len();
        for (i, v) in mesh.vertices.iter().enumerate() {
            write!(w, "v {:?} {:?} {:?}", v.x, v.y, v.z)?;
            if let Some(list) = fractions {
                let [r, g, b] = fraction_colour(list[m][i]);
                write!(w, " {r:.d$} {g:.d$} {b:.d$}", d = COLOUR_DECIMALS)?;
            }
            writeln!(w)?;
        }
    }
    for shade in SHADE_ORDER {
        write_group(w, meshes, shades, &offsets, shade)?;
    }
    Ok(())
}

/// Writes the triangles of one shade, preceded by its `usemtl` (nothing if it has none).
fn write_group(
    w: &mut impl Write,
    meshes: &[FaceMesh],
    shades: &[Vec<Shade>],
    offsets: &[usize],
    shade: Shade,
) -> io::Result<()> {
    let mut started = false;
    for ((mesh, mesh_shades), &offset) in meshes.iter().zip(shades).zip(offsets) {
        for (t, region) in mesh.triangles.iter().zip(&mesh.triangle_region) {
            if mesh_shades.get(*region as usize) != Some(&shade) {
                continue;
            }
            if !started {
                writeln!(w, "usemtl {}", shade.material())?;
                started = true;
            }
            let [a, b, c] = t.map(|i| i as usize + offset);
            writeln!(w, "f {a} {b} {c}")?;
        }
    }
    Ok(())
}

/// Checks that every triangle has vertices and a shaded region, and that vertices are finite.
fn check_obj_input(meshes: &[FaceMesh], shades: &[Vec<Shade>]) -> io::Result<()> {
    let invalid = |what: String| Err(io::Error::new(io::ErrorKind::InvalidInput, what));
    if shades.len() < meshes.len() {
        return invalid(format!("{} meshes but {} shade lists", meshes.len(), shades.len()));
    }
    for (mesh, mesh_shades) in meshes.iter().zip(shades) {
        let f = mesh.face;
        if mesh.triangle_region.len() != mesh.triangles.len() {
            return invalid(format!(
                "face {f}: {} triangles, {} labels",
                mesh.triangles.len(),
                mesh.triangle_region.len()
            ));
        }
        if mesh_shades.len() < mesh.regions.len() {
            return invalid(format!(
                "face {f}: {} regions, {} shades",
                mesh.regions.len(),
                mesh_shades.len()
            ));
        }
        if mesh.triangle_region.iter().any(|&r| r as usize >= mesh.regions.len()) {
            return invalid(format!("face {f}: a triangle names a missing region"));
        }
        if mesh
            .triangles
            .iter()
            .flatten()
            .any(|&i| i as usize >= mesh.vertices.len())
        {
            return invalid(format!("face {f}: a triangle names a missing vertex"));
        }
        if !mesh.vertices.iter().all(|v| v.is_finite()) {
            return invalid(format!("face {f}: a vertex is not finite"));
        }
    }
    Ok(())
}

/// Writes the material library of [`write_obj`]: the three shades with distinct diffuse
/// colours (lit warm white, penumbra grey, umbra dark blue).
///
/// # Errors
/// The writer's errors.
pub fn write_mtl(w: &mut impl Write) -> io::Result<()> {
    writeln!(w, "# epsvis shades (report section 6.5)")?;
    for shade in SHADE_ORDER {
        let kd = match shade {
            Shade::Lit => [1.0, 0.93, 0.75],
            Shade::Penumbra => [0.55, 0.55, 0.6],
            Shade::Umbra => [0.1, 0.1, 0.25],
        };
        writeln!(w, "newmtl {}", shade.material())?;
        writeln!(w, "Ka 0 0 0")?;
        writeln!(w, "Kd {:?} {:?} {:?}", kd[0], kd[1], kd[2])?;
        writeln!(w, "illum 1")?;
    }
    Ok(())
}

/// The reports of a meshing run added up (§6.5).
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct MeshSummary {
    /// Faces meshed.
    pub faces: usize,
    /// Faces without area at f64 precision (fan-triangulated, constraints not inserted).
    pub flat_faces: usize,
    /// Triangles.
    pub triangles: usize,
    /// Triangles of lit regions.
    pub triangles_lit: usize,
    /// Triangles of penumbra regions.
    pub triangles_penumbra: usize,
    /// Triangles of umbra regions.
    pub triangles_umbra: usize,
    /// Triangles whose region has no shade.
    pub triangles_unshaded: usize,
    /// Regions.
    pub regions: usize,
    /// Constraints given.
    pub constraints_given: usize,
    /// Constraints inserted.
    pub constraints_inserted: usize,
    /// Constraints refused by the triangulation, over all faces.
    pub constraints_refused: usize,
    /// Constraints dropped for a stated reason (non-finite, off the plane, outside the
    /// face, shorter than the tolerance, on a flat face).
    pub constraints_dropped: usize,
    /// Crossings resolved.
    pub crossings: usize,
    /// The faces where a constraint was refused, in order.
    pub faces_with_refusals: Vec<FaceId>,
}

impl MeshSummary {
    /// Adds up the meshes' reports; `shades` as for [`write_obj`] (missing shades count
    /// as unshaded).
    #[must_use]
    pub fn new(meshes: &[FaceMesh], shades: &[Vec<Shade>]) -> MeshSummary {
        let mut s = MeshSummary::default();
        for (m, mesh) in meshes.iter().enumerate() {
            let r = &mesh.report;
            s.faces += 1;
            s.flat_faces += usize::from(r.flat_face);
            s.triangles += mesh.triangles.len();
            s.regions += mesh.regions.len();
            s.constraints_given += r.constraints_given;
            s.constraints_inserted += r.constraints_inserted;
            s.constraints_refused += r.constraints_refused;
            s.constraints_dropped += r
                .accounted()
                .saturating_sub(r.constraints_inserted + r.constraints_refused);
            s.crossings += r.crossings;
            if r.constraints_refused > 0 {
                s.faces_with_refusals.push(mesh.face);
            }
            for &region in &mesh.triangle_region {
                match shades.get(m).and_then(|list| list.get(region as usize)) {
                    Some(Shade::Lit) => s.triangles_lit += 1,
                    Some(Shade::Penumbra) => s.triangles_penumbra += 1,
                    Some(Shade::Umbra) => s.triangles_umbra += 1,
                    None => s.triangles_unshaded += 1,
                }
            }
        }
        s
    }
}
