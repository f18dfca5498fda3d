//! Soft shadows end to end (§6.4, §6.5): the soft skeleton, its boundaries tagged by
//! the visible fraction on both sides, every receiver face meshed along the arcs and
//! the contacts' i-edges, each region shaded lit, penumbra or umbra, and the visible
//! fraction of the light at every output vertex.
//!
//! **Where the light comes from.** A region is *lit* when the light is entirely visible
//! from its sample point, decided without sampling ([`light_fully_visible_ignoring`]:
//! nothing within ε of the pyramid from the point to the light); otherwise *umbra* when
//! no sample of the light is visible and *penumbra* when some is
//! ([`light_partly_visible`], the rule of [`shade_of_fraction`] without the sum). The visible fraction at an output vertex is 1 when every
//! triangle around it is lit, 0 when every one is umbra, and otherwise the sampled
//! fraction ([`visible_fraction`], [`LightSamples`]): the skeleton bounds the regions
//! but does not give the fraction inside the penumbra, so it is always sampled there.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use glam::DVec3;
use rayon::prelude::*;

use super::soft_build::{SoftStats, soft_skeleton, tag_boundaries};
#[cfg(doc)]
use super::soft_fraction::shade_of_fraction;
use super::soft_fraction::{LightError, LightSamples, light_partly_visible, visible_fraction};
use super::soft_graph::{ContactArc, Discontinuity, SoftGraph};
use super::soft_light::{AreaLight, AreaLightError};
use super::soft_pyramid::light_fully_visible_ignoring;
use super::soft_receiver::soft_constraints;
use super::soft_trace::refine_inner_traces;
use crate::casting::GridHits;
use crate::casting::LightHits;
use crate::kernel::Kernel;
use crate::meshing::{Constraint, ConstraintKind, FaceMesh, Shade, mesh_face};
use crate::scene::{FaceId, Scene};
use crate::shadows::{Progress, ShadingAudit};

/// The side of [`square_light_above`]'s light, in scene diagonals: a lamp a tenth of the
/// scene across, large enough for wide penumbrae.
pub const SQUARE_LIGHT_SIDE_DIAGONALS: f64 = 0.1;

/// A square area light of side `side_diagonals` scene diagonals, horizontal (normal
/// along −[`LIGHT_UP_AXIS`](crate::LIGHT_UP_AXIS)), centred where
/// [`light_above`](crate::light_above) puts the point light, emitting down.
///
/// # Errors
/// [`AreaLightError`] if the square is degenerate (a non-finite or empty scene).
pub fn square_light_above(scene: &Scene, side_diagonals: f64) -> Result<AreaLight, AreaLightError> {
    let c = crate::light_above(scene);
    let h = 0.5 * side_diagonals * scene.diagonal();
    let corner = |x: f64, z: f64| DVec3::new(c.x + x * h, c.y, c.z + z * h);
    AreaLight::new(vec![
        corner(-1.0, -1.0),
        corner(1.0, -1.0),
        corner(1.0, 1.0),
        corner(-1.0, 1.0),
    ])
}

/// The default density of the light samples for the vertices' visible fractions
/// ([`LightSamples::new`]): 4² sub-triangles per triangle of the light's fan, 32
/// samples for a quad, each fraction within the weight of the cells the shadow's
/// boundary crosses ([`LightSamples::error_bound`]). The shading of the regions uses the
/// finer [`DEFAULT_SAMPLES_PER_SIDE`](super::DEFAULT_SAMPLES_PER_SIDE) (it stops at the
/// first visible sample); vertex colours are smooth, and 4× fewer casts per vertex keep
/// large scenes (the bunny under a square light) within seconds.
pub const VERTEX_SAMPLES_PER_SIDE: u32 = 4;

/// The result of one soft-shadow run.
#[derive(Clone, Debug)]
pub struct SoftRun {
    /// The skeleton, its arcs tagged umbra, penumbra or inner.
    pub graph: SoftGraph,
    /// Its construction counts and times.
    pub stats: SoftStats,
    /// Every face of the scene, meshed (in face order).
    pub meshes: Vec<FaceMesh>,
    /// The shade of each region of each mesh.
    pub shades: Vec<Vec<Shade>>,
    /// The visible fraction of the light at each vertex of each mesh.
    pub fractions: Vec<Vec<f64>>,
    /// Time spent tagging the arcs' boundaries and refining the inner quadric arcs'
    /// traces by the change of visible light ([`refine_inner_traces`]).
    pub tagging: Duration,
    /// Points added to inner quadric arcs' traces by that refinement.
    pub trace_points_added: usize,
    /// Time spent meshing and shading the regions.
    pub meshing: Duration,
    /// Time spent on the vertices' visible fractions.
    pub lighting: Duration,
    /// Regions whose probes disagreed (a gap in a boundary around them), counted before
    /// they are split: a leaking region is shaded per part, split where the shades at
    /// its triangles' incenters differ, as for sharp shadows (§6.5).
    pub leaking_regions: usize,
    /// Output vertices whose fraction was sampled (the others are 0 or 1 from their
    /// regions).
    pub sampled_vertices: usize,
    /// Light samples per vertex fraction.
    pub samples: usize,
}

impl SoftRun {
    /// Constraints refused by the triangulation, over all faces.
    #[must_use]
    pub fn constraints_refused(&self) -> usize {
        self.meshes.iter().map(|m| m.report.constraints_refused).sum()
    }

    /// The shade of the point `p` of face `f`: the shade of the region of the mesh
    /// triangle holding it (the nearest one when rounding puts it outside all).
    #[must_use]
    pub fn shade_at(&self, f: FaceId, p: DVec3) -> Option<Shade> {
        let m = self.meshes.get(f.index())?;
        let t = crate::shadows::nearest_triangle(m, p)?;
        let r = *m.triangle_region.get(t)? as usize;
        self.shades.get(f.index())?.get(r).copied()
    }
}

/// The constraints of each face: the soft arcs' pieces on their receivers and the
/// contact segments (§6.2 i-edges, the D0 discontinuities).
#[must_use]
pub fn soft_face_constraints(
    scene: &Scene,
    graph: &SoftGraph,
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
) -> BTreeMap<FaceId, Vec<Constraint>> {
    let mut out = soft_constraints(scene, graph);
    for (f, segs) in contacts {
        out.entry(*f).or_default().extend(segs.iter().map(|&[a, b]| Constraint {
            a,
            b,
            kind: ConstraintKind::Contact,
        }));
    }
    out
}

/// What shades a point: the scene, its hits without the light's support faces, the
/// light and its samples.
struct Shader<'a, K: Kernel + ?Sized> {
    k: &'a K,
    scene: &'a Scene,
    hits: &'a GridHits<'a, K>,
    lhits: LightHits<'a, GridHits<'a, K>>,
    light: &'a AreaLight,
    /// For the shades (umbra or penumbra).
    samples: &'a LightSamples,
    /// For the vertices' fractions.
    vertex_samples: &'a LightSamples,
    eps: f64,
}

impl<'a, K: Kernel + ?Sized> Shader<'a, K> {
    /// The shader of `light` over the scene of `hits`, without the faces `support`
    /// (those holding the light), with the samples for the shades and for the
    /// vertices' fractions.
    fn new(
        k: &'a K,
        hits: &'a GridHits<'a, K>,
        light: &'a AreaLight,
        support: &[FaceId],
        [samples, vertex_samples]: [&'a LightSamples; 2],
        eps: f64,
    ) -> Self {
        Shader {
            k,
            scene: hits.scene(),
            hits,
            lhits: LightHits::new(hits, support.to_vec()),
            light,
            samples,
            vertex_samples,
            eps,
        }
    }

    fn fraction(&self, f: FaceId, p: DVec3) -> f64 {
        visible_fraction(self.k, self.scene, &self.lhits, self.vertex_samples, f, p, self.eps)
    }

    fn shade(&self, f: FaceId, p: DVec3) -> Shade {
        let full = light_fully_visible_ignoring(
            self.k,
            self.scene,
            self.hits,
            self.light.vertices(),
            f,
            p,
            self.eps,
            self.lhits.support(),
        )
        .unwrap_or(false);
        if full {
            Shade::Lit
        } else if light_partly_visible(self.k, self.scene, &self.lhits, self.samples, f, p, self.eps) {
            Shade::Penumbra
        } else {
            Shade::Umbra
        }
    }

    /// The shade as a fraction for [`tag_boundaries`]: 1 lit, 0 umbra, ½ penumbra (the
    /// tags only ask whether the whole light or none of it is seen).
    fn shade_value(&self, f: FaceId, p: DVec3) -> f64 {
        match self.shade(f, p) {
            Shade::Lit => 1.0,
            Shade::Penumbra => 0.5,
            Shade::Umbra => 0.0,
        }
    }
}

/// Runs the soft-shadow pipeline for `light` at `eps` over the scene of `hits` (which
/// must not hold the light itself), with the contact segments of each face (the
/// graph's contact arcs, D0, and constraints of the receivers) and
/// `per_side` light samples per side of each triangle of the light for the vertices'
/// fractions ([`LightSamples::new`]; [`VERTEX_SAMPLES_PER_SIDE`] by default). Parallel over faces; the output is the same for any thread
/// count.
///
/// # Errors
/// [`LightError`] if the light cannot be sampled.
pub fn soft_shadows<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    eps: f64,
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
    per_side: u32,
    progress: &dyn Progress,
) -> Result<SoftRun, LightError> {
    let scene = hits.scene();
    let samples = LightSamples::new(light.vertices(), super::DEFAULT_SAMPLES_PER_SIDE)?;
    let vertex_samples = LightSamples::new(light.vertices(), per_side)?;
    let (mut graph, stats) = soft_skeleton(k, hits, light, eps, progress);
    graph.contacts = contact_arcs(contacts);
    let shader = Shader::new(k, hits, light, &graph.support, [&samples, &vertex_samples], eps);
    let start = Instant::now();
    tag_boundaries(scene, &mut graph, &|f, p| shader.shade_value(f, p));
    let trace_points_added = refine_inner_traces(scene, light, &mut graph, eps, &|f, p| shader.fraction(f, p));
    let tagging = start.elapsed();
    let start = Instant::now();
    let constraints = soft_face_constraints(scene, &graph, contacts);
    progress.phase("mesh", scene.face_count() as u64);
    let empty = Vec::new();
    let faces: Vec<FaceId> = scene.face_ids().collect();
    let shaded: Vec<(FaceMesh, Vec<Shade>, usize)> = faces
        .par_iter()
        .map(|&f| {
            progress.tick(1);
            let m = mesh_face(scene, f, constraints.get(&f).unwrap_or(&empty), eps);
            let s = crate::shadows::shade_face(m, &|p| (shader.shade(f, p), true));
            (s.mesh, s.shades, s.leaks)
        })
        .collect();
    let meshing = start.elapsed();
    let start = Instant::now();
    progress.phase("light", shaded.len() as u64);
    let lit: Vec<(Vec<f64>, usize)> = shaded
        .par_iter()
        .map(|(m, shades, _)| {
            progress.tick(1);
            vertex_fractions(&shader, m, shades)
        })
        .collect();
    let lighting = start.elapsed();
    let leaking_regions = shaded.iter().map(|s| s.2).sum();
    let sampled_vertices = lit.iter().map(|l| l.1).sum();
    let (meshes, shades): (Vec<FaceMesh>, Vec<Vec<Shade>>) = shaded.into_iter().map(|(m, s, _)| (m, s)).unzip();
    Ok(SoftRun {
        graph,
        stats,
        meshes,
        shades,
        fractions: lit.into_iter().map(|l| l.0).collect(),
        tagging,
        trace_points_added,
        meshing,
        lighting,
        leaking_regions,
        sampled_vertices,
        samples: vertex_samples.len(),
    })
}

/// Audits the shading of the soft run `run` (lit by `light` at `eps` over the scene of
/// `hits`) as [`audit_shading`](crate::shadows::audit_shading) does for sharp shadows:
/// each triangle is shaded from its incenter as a region's sample is (lit, penumbra or
/// umbra) and compared with its region's shade. Every such shade counts as clear: the
/// soft shading has no ε-band test. Faces are audited in parallel and summed in face
/// order.
///
/// # Errors
/// [`LightError`] if the light cannot be sampled.
pub fn audit_soft_shading<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: &AreaLight,
    eps: f64,
    run: &SoftRun,
) -> Result<ShadingAudit, LightError> {
    let samples = LightSamples::new(light.vertices(), super::DEFAULT_SAMPLES_PER_SIDE)?;
    let shader = Shader::new(k, hits, light, &run.graph.support, [&samples, &samples], eps);
    let per_face: Vec<ShadingAudit> = run
        .meshes
        .par_iter()
        .zip(&run.shades)
        .map(|(m, shades)| crate::shadows::audit_face(m, shades, &|f, p| (shader.shade(f, p), true)))
        .collect();
    Ok(crate::shadows::sum_audits(per_face))
}

/// The contact arcs (D0) of the segments of each face, in face order.
fn contact_arcs(contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>) -> Vec<ContactArc> {
    contacts
        .iter()
        .flat_map(|(&receiver, segs)| {
            segs.iter().map(move |&segment| ContactArc {
                receiver,
                segment,
                discontinuity: Discontinuity::D0,
                boundary: None,
            })
        })
        .collect()
}

/// The visible fraction at each vertex of `m`: 1 (0) when every triangle around it is
/// in a lit (umbra) region, else sampled; and how many were sampled.
fn vertex_fractions<K: Kernel + ?Sized>(shader: &Shader<'_, K>, m: &FaceMesh, shades: &[Shade]) -> (Vec<f64>, usize) {
    let mut around: Vec<[bool; 3]> = vec![[false; 3]; m.vertices.len()];
    for (t, &r) in m.triangles.iter().zip(&m.triangle_region) {
        let s = shades.get(r as usize).copied().unwrap_or(Shade::Umbra);
        for &v in t {
            if let Some(a) = around.get_mut(v as usize) {
                a[shade_slot(s)] = true;
            }
        }
    }
    let mut sampled = 0;
    let fractions = m
        .vertices
        .iter()
        .zip(&around)
        .map(|(&p, a)| match a {
            [true, false, false] => 1.0,
            [false, false, true] => 0.0,
            _ => {
                sampled += 1;
                shader.fraction(m.face, p)
            }
        })
        .collect();
    (fractions, sampled)
}

/// The slot of a shade in [`vertex_fractions`]' flags.
fn shade_slot(s: Shade) -> usize {
    match s {
        Shade::Lit => 0,
        Shade::Penumbra => 1,
        Shade::Umbra => 2,
    }
}
