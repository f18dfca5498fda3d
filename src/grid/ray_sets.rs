//! The ray sets and cast loops of the benchmarks (`epsvis bench cast`, `cargo bench
//! --bench cast`), shared by the grid, the BVH baseline and brute force through
//! [`FatCaster`].
//!
//! * light-to-vertex: a point light above the scene ([`light_above`]), one ray per
//!   vertex from the light to the vertex (`t ∈ [0, 1]`), stopped at the first hit that
//!   the caller's classification calls a blocker ([`cast_light_to_vertices`]; the
//!   engine's ESL casting plugs its own in, [`stand_in_blocker`] stands in until then);
//! * random: incoherent lines through the bounding box, every hit reported.

use super::bounder::{CastEnd, FatElements, RayHit};
use super::cast_brute::cast_brute;
use super::fat_probe::HalfLine;
use super::grid_build::Grid;
use super::grid_bvh::{BvhBaseline, BvhScratch};
use super::grid_light::{LightBuffer, LightScratch};
use super::grid_traversal::CastScratch;
use super::scene_elements::SceneElements;
use crate::scene::Element;
use crate::scene::Scene;
use glam::DVec3;
use std::ops::ControlFlow;

/// The axis along which the light is "above" the scene: +y, the up axis of OBJ files.
pub const LIGHT_UP_AXIS: usize = 1;

/// The light's height above the top of the bounding box, as a fraction of its diagonal.
pub const LIGHT_HEIGHT_FRACTION: f64 = 0.5;

/// A small deterministic generator (SplitMix64) for the random ray sets.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)`.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform point of the box `[lo, hi]`.
    pub fn in_box(&mut self, lo: DVec3, hi: DVec3) -> DVec3 {
        lo + (hi - lo) * DVec3::new(self.next_f64(), self.next_f64(), self.next_f64())
    }
}

/// The point light of the light-to-vertex set: centred over the bounding box, at
/// [`LIGHT_HEIGHT_FRACTION`] of the diagonal above its top along [`LIGHT_UP_AXIS`].
#[must_use]
pub fn light_above(scene: &Scene) -> DVec3 {
    let (lo, hi) = scene.bbox();
    let mut p = 0.5 * (lo + hi);
    p[LIGHT_UP_AXIS] = hi[LIGHT_UP_AXIS] + LIGHT_HEIGHT_FRACTION * scene.diagonal();
    p
}

/// One ray per vertex, from `light` to the vertex (`dir = vertex − light`, `t_max = 1`).
#[must_use]
pub fn light_to_vertex_rays(scene: &Scene, light: DVec3) -> Vec<HalfLine> {
    scene
        .vertices()
        .iter()
        .map(|&v| HalfLine::new(light, v - light, 1.0))
        .collect()
}

/// `n` random lines through the box: two uniform points `a`, `b` of the box, the unit
/// direction `û` from `a` to `b`, the source `a − D û` and `t_max = 2D` (`D` the
/// diagonal), so that the whole chord through the box is cast.
#[must_use]
pub fn random_lines(lo: DVec3, hi: DVec3, n: usize, seed: u64) -> Vec<HalfLine> {
    let mut rng = SplitMix64(seed);
    let d = (hi - lo).length();
    (0..n)
        .filter_map(|_| {
            let (a, b) = (rng.in_box(lo, hi), rng.in_box(lo, hi));
            let u = (b - a).try_normalize()?;
            Some(HalfLine::new(a - u * d, u, 2.0 * d))
        })
        .collect()
}

/// Something that casts fat rays front to back with early exit.
pub trait FatCaster<E: FatElements + ?Sized> {
    /// Casts `ray`, calling `visit` with the hits in increasing `(key, index)`.
    fn cast_ray<F: FnMut(RayHit<E::Element>) -> ControlFlow<()>>(
        &mut self,
        elements: &E,
        ray: &HalfLine,
        visit: F,
    ) -> CastEnd;
}

/// The grid with its scratch.
#[derive(Debug)]
pub struct GridCaster<'g> {
    /// The grid.
    pub grid: &'g Grid,
    /// Its scratch (and counters).
    pub scratch: CastScratch,
}

impl<E: FatElements + ?Sized> FatCaster<E> for GridCaster<'_> {
    fn cast_ray<F: FnMut(RayHit<E::Element>) -> ControlFlow<()>>(
        &mut self,
        elements: &E,
        ray: &HalfLine,
        visit: F,
    ) -> CastEnd {
        self.grid.cast_with(&mut self.scratch, elements, ray, visit)
    }
}

/// The BVH baseline with its scratch.
#[derive(Debug)]
pub struct BvhCaster<'b> {
    /// The hierarchy.
    pub bvh: &'b BvhBaseline,
    /// Its scratch (and counters).
    pub scratch: BvhScratch,
}

impl<E: FatElements + ?Sized> FatCaster<E> for BvhCaster<'_> {
    fn cast_ray<F: FnMut(RayHit<E::Element>) -> ControlFlow<()>>(
        &mut self,
        elements: &E,
        ray: &HalfLine,
        visit: F,
    ) -> CastEnd {
        self.bvh.cast_with(&mut self.scratch, elements, ray, visit)
    }
}

/// The light buffer with its scratch, for rays through its light (a ray off the light
/// is cast by brute force, and counted as refused in the scratch's counters).
#[derive(Debug)]
pub struct LightCaster<'b> {
    /// The light buffer.
    pub buffer: &'b LightBuffer,
    /// Its scratch (and counters).
    pub scratch: LightScratch,
}

impl<E: FatElements + ?Sized> FatCaster<E> for LightCaster<'_> {
    fn cast_ray<F: FnMut(RayHit<E::Element>) -> ControlFlow<()>>(
        &mut self,
        elements: &E,
        ray: &HalfLine,
        mut visit: F,
    ) -> CastEnd {
        match self.buffer.try_cast_with(&mut self.scratch, elements, ray, &mut visit) {
            Some(end) => end,
            None => cast_brute(elements, ray.origin, ray.dir, ray.t_max, visit),
        }
    }
}

/// Brute force ([`cast_brute`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct BruteCaster;

impl<E: FatElements + ?Sized> FatCaster<E> for BruteCaster {
    fn cast_ray<F: FnMut(RayHit<E::Element>) -> ControlFlow<()>>(
        &mut self,
        elements: &E,
        ray: &HalfLine,
        visit: F,
    ) -> CastEnd {
        cast_brute(elements, ray.origin, ray.dir, ray.t_max, visit)
    }
}

/// The outcome of a batch of casts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BatchOutcome {
    /// Rays cast.
    pub rays: usize,
    /// Rays stopped by a blocker.
    pub blocked: usize,
    /// Hits handed to the visitor.
    pub hits: u64,
}

/// Casts each ray, stopping it at the first hit `blocks` accepts (the ESL-casting
/// classification of the engine, or [`stand_in_blocker`]).
pub fn cast_light_to_vertices<E, C, B>(caster: &mut C, elements: &E, rays: &[HalfLine], mut blocks: B) -> BatchOutcome
where
    E: FatElements + ?Sized,
    C: FatCaster<E>,
    B: FnMut(&HalfLine, &RayHit<E::Element>) -> bool,
{
    let mut out = BatchOutcome {
        rays: rays.len(),
        ..BatchOutcome::default()
    };
    for ray in rays {
        let end = caster.cast_ray(elements, ray, |hit| {
            out.hits += 1;
            if blocks(ray, &hit) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        out.blocked += usize::from(end == CastEnd::Stopped);
    }
    out
}

/// Casts each ray to its end, every hit reported.
pub fn cast_all_hits<E, C>(caster: &mut C, elements: &E, rays: &[HalfLine]) -> BatchOutcome
where
    E: FatElements + ?Sized,
    C: FatCaster<E>,
{
    let mut out = BatchOutcome {
        rays: rays.len(),
        ..BatchOutcome::default()
    };
    for ray in rays {
        caster.cast_ray(elements, ray, |_| {
            out.hits += 1;
            ControlFlow::Continue(())
        });
    }
    out
}

/// The stand-in blocker test of a light-to-vertex ray (`t_max = 1` at the target
/// vertex), until the ESL casting exists: a face hit within ε whose closest approach is
/// more than ε (along the ray) before the target. The key is a lower bound of the
/// closest approach, so most faces are decided without computing it.
#[must_use]
pub fn stand_in_blocker(elements: &SceneElements<'_>, ray: &HalfLine, hit: &RayHit<Element>) -> bool {
    if !matches!(hit.element, Element::Face(_)) {
        return false;
    }
    let limit = ray.t_max - elements.eps() / ray.dir.length();
    hit.t < limit && elements.closest_approach(hit.element, ray).0 < limit
}
