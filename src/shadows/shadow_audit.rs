//! An audit of a sharp-shadow run's shading (§6.5): every triangle of every receiver
//! mesh cast from its own incenter and compared with the shade of its region.
//!
//! A region is shaded from one sample point, probed at up to
//! [`LEAK_PROBES`](super::LEAK_PROBES) of its triangles, and split into parts when the
//! probes disagree. A gap in the boundaries that the probes miss leaves part of a
//! region with the wrong shade; the audit finds it, triangle by triangle, at the cost
//! of one cast per triangle. Only *clear* shades count (the cast met no vertex or edge
//! within ε other than the face's own, [`point_shade`](super::point_shade)): a
//! triangle whose incenter lies in the ε-band of a boundary may take either shade.

use rayon::prelude::*;

use super::shadow_pipeline::ShadowRun;
use super::shadow_regions::incenter;
use super::shadow_shade::judged_shade;
use crate::casting::{GridHits, LightHits};
use crate::kernel::Kernel;
use crate::meshing::FaceMesh;
use crate::scene::FaceId;
use crate::stabbing::Light;

/// What [`audit_shading`] found.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShadingAudit {
    /// The triangles of all meshes.
    pub triangles: usize,
    /// Those whose own shade is clear.
    pub clear: usize,
    /// Those, among the clear ones, whose own shade is not their region's.
    pub misshaded: usize,
    /// The regions holding at least one such triangle.
    pub regions: usize,
    /// The area of the clear triangles.
    pub clear_area: f64,
    /// The area of the misshaded triangles.
    pub misshaded_area: f64,
}

impl ShadingAudit {
    /// The misshaded fraction of the clear area (0 when there is none).
    #[must_use]
    pub fn misshaded_fraction(&self) -> f64 {
        if self.clear_area > 0.0 {
            self.misshaded_area / self.clear_area
        } else {
            0.0
        }
    }

    /// The sum of two audits (of disjoint sets of faces).
    #[must_use]
    fn plus(self, o: ShadingAudit) -> ShadingAudit {
        ShadingAudit {
            triangles: self.triangles + o.triangles,
            clear: self.clear + o.clear,
            misshaded: self.misshaded + o.misshaded,
            regions: self.regions + o.regions,
            clear_area: self.clear_area + o.clear_area,
            misshaded_area: self.misshaded_area + o.misshaded_area,
        }
    }
}

/// Audits the shading of `run` (lit by `light` at `eps` over the scene of `hits`): each
/// triangle is cast from its incenter as the pipeline casts a region's sample, and
/// compared with its region's shade. Faces are audited in parallel and summed in face
/// order, so the result is the same for any thread count.
pub fn audit_shading<K: Kernel + ?Sized>(
    k: &K,
    hits: &GridHits<'_, K>,
    light: Light,
    eps: f64,
    run: &ShadowRun,
) -> ShadingAudit {
    let scene = hits.scene();
    let casts = LightHits::new(hits, light.support_faces(scene, eps));
    let per_face: Vec<ShadingAudit> = run
        .meshes
        .par_iter()
        .zip(&run.shades)
        .map(|(m, shades)| audit_face(m, shades, &|f, p| judged_shade(k, scene, &casts, light, (f, p), eps)))
        .collect();
    sum(per_face)
}

/// The sum of per-face audits, in face order.
pub(crate) fn sum(per_face: Vec<ShadingAudit>) -> ShadingAudit {
    per_face.into_iter().fold(ShadingAudit::default(), ShadingAudit::plus)
}

/// The audit of one mesh whose regions have the shades `shades`, each triangle's own
/// shade (and whether it is clear) given by `shade`.
pub(crate) fn audit_face(
    m: &FaceMesh,
    shades: &[crate::meshing::Shade],
    shade: &dyn Fn(FaceId, glam::DVec3) -> (crate::meshing::Shade, bool),
) -> ShadingAudit {
    let mut out = ShadingAudit {
        triangles: m.triangles.len(),
        ..ShadingAudit::default()
    };
    let mut wrong_regions = Vec::new();
    for (t, tri) in m.triangles.iter().enumerate() {
        let (s, clear) = shade(m.face, incenter(m, t as u32));
        if !clear {
            continue;
        }
        let [a, b, c] = tri.map(|i| m.vertices[i as usize]);
        let area = 0.5 * (b - a).cross(c - a).length();
        out.clear += 1;
        out.clear_area += area;
        let r = m.triangle_region.get(t).copied();
        let region_shade = r.and_then(|r| shades.get(r as usize)).copied();
        if region_shade.is_some_and(|x| x != s) {
            out.misshaded += 1;
            out.misshaded_area += area;
            wrong_regions.extend(r);
        }
    }
    wrong_regions.sort_unstable();
    wrong_regions.dedup();
    out.regions = wrong_regions.len();
    out
}
