//! The grid of §7.1 as a [`HitSource`]: the grid proposes the elements near the ray in
//! order of their key, the kernel decides their ε-hits, and a short reorder buffer
//! delivers them in the walk's order (definition 14).

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::ops::ControlFlow;

use super::cast_hits::{Hit, HitSource, hit_of};
use crate::grid::bounder::{Bounder, FatElements};
use crate::grid::box_overlap::ray_box_meets_inv;
use crate::grid::fat_probe::HalfLine;
use crate::grid::fat_probe::ProbeRay;
use crate::grid::grid_build::Grid;
use crate::grid::grid_light::LightBuffer;
use crate::grid::grid_sizing::GridSizing;
use crate::grid::scene_elements::SceneElements;
use crate::kernel::Kernel;
use crate::lines::Line;
use crate::scene::{Element, Scene};
use glam::DVec3;
use rayon::prelude::*;

/// The grid is built for a radius this much larger than the casting ε, so that it
/// proposes every element the kernel's ε-tests (within η of exact, far below this)
/// can accept.
const GRID_RADIUS_SLACK: f64 = 1e-4;

/// The grid radius used for ε = 0 (the naive method), relative to the scene diagonal.
const ZERO_EPS_GRID_RADIUS: f64 = 1e-12;

/// Fat-ray casting through the sparse grid.
pub struct GridHits<'s, K: Kernel + ?Sized> {
    scene: &'s Scene,
    kernel: &'s K,
    elements: SceneElements<'s>,
    grid: Grid,
    /// The largest face diameter: bounds how far an element's depth interval can
    /// start before its key along the ray.
    reach: f64,
    /// The light buffers of a few points (a point light, an area light's vertices),
    /// once [`GridHits::prepare_point_lights`] has built them: the lines from those
    /// points are cast through them instead of the grid (the same hits in the same
    /// order, `grid_light`).
    light_buffers: std::sync::OnceLock<Vec<LightBuffer>>,
    /// Whether [`GridHits::prepare_point_light`] builds it ([`GridHits::grid_only`]).
    light_buffer_allowed: bool,
}

impl<'s, K: Kernel + ?Sized> GridHits<'s, K> {
    /// The grid for rays of radius up to `eps`, with the default sizing.
    #[must_use]
    pub fn new(scene: &'s Scene, kernel: &'s K, eps: f64) -> GridHits<'s, K> {
        let radius = (eps * (1.0 + GRID_RADIUS_SLACK)).max(ZERO_EPS_GRID_RADIUS * scene.diagonal().max(1.0));
        let elements = SceneElements::new(scene, radius);
        let grid = Grid::build(&elements, GridSizing::default());
        let reach = scene
            .face_ids()
            .map(|f| {
                let pts: Vec<_> = scene.face_points(f).collect();
                pts.iter()
                    .flat_map(|a| pts.iter().map(move |b| (*a - *b).length()))
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        GridHits {
            scene,
            kernel,
            elements,
            grid,
            reach,
            light_buffers: std::sync::OnceLock::new(),
            light_buffer_allowed: true,
        }
    }

    /// The same, casting every line through the grid: [`GridHits::prepare_point_light`]
    /// builds nothing (for side-by-side measurements and checks).
    #[must_use]
    pub fn grid_only(mut self) -> Self {
        self.light_buffer_allowed = false;
        self
    }

    /// Builds the light buffer of the point `light`: [`GridHits::prepare_point_lights`]
    /// of that one point.
    pub fn prepare_point_light(&self, light: DVec3) {
        self.prepare_point_lights(&[light]);
    }

    /// Builds the light buffers of the distinct `points` (once: a later call keeps the
    /// first buffers), through which the lines with one of them as their origin are
    /// then cast; nothing for [`GridHits::grid_only`]. Each buffer holds every element
    /// at least once (29 MB on the bunny): for a few points only.
    pub fn prepare_point_lights(&self, points: &[DVec3]) {
        if !self.light_buffer_allowed {
            return;
        }
        self.light_buffers.get_or_init(|| {
            let mut distinct: Vec<DVec3> = Vec::new();
            for &p in points {
                if !distinct.contains(&p) {
                    distinct.push(p);
                }
            }
            distinct
                .par_iter()
                .map(|&p| LightBuffer::build(&self.elements, p))
                .collect()
        });
    }

    /// The light buffer of the first prepared point, once built.
    #[must_use]
    pub fn light_buffer(&self) -> Option<&LightBuffer> {
        self.light_buffers.get().and_then(|b| b.first())
    }

    /// The light buffer of `origin`, when one was prepared.
    #[inline]
    fn light_buffer_of(&self, origin: DVec3) -> Option<&LightBuffer> {
        self.light_buffers.get()?.iter().find(|b| b.light() == origin)
    }

    /// The grid.
    #[must_use]
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The scene's elements in the grid's index space.
    #[must_use]
    pub fn elements(&self) -> &SceneElements<'s> {
        &self.elements
    }

    /// The scene.
    #[must_use]
    pub fn scene(&self) -> &'s Scene {
        self.scene
    }
}

/// The scene's elements as the grid sees them (their ε-inflated boxes), with the
/// kernel's ε-tests as the probe: the grid only finds the candidates in the cells the
/// ray crosses, and every element the kernel accepts is reported.
struct KernelProbe<'a, 's, K: Kernel + ?Sized> {
    hits: &'a GridHits<'s, K>,
    line: Line,
    eps: f64,
    /// Line parameter of the walk's start (the key of a hit is its contact parameter
    /// plus this).
    shift: f64,
    /// The hits found by `probe`, by element index, until the visitor takes them (the
    /// grid reports an element right after probing it, so this stays short).
    found: std::cell::RefCell<Vec<(u32, Hit)>>,
}

impl<K: Kernel + ?Sized> Bounder for KernelProbe<'_, '_, K> {
    fn count(&self) -> usize {
        self.hits.elements.count()
    }
    fn bbox(&self, i: usize) -> (DVec3, DVec3) {
        self.hits.elements.bbox(i)
    }
    fn intersects_box(&self, i: usize, lo: DVec3, hi: DVec3) -> bool {
        self.hits.elements.intersects_box(i, lo, hi)
    }
    fn sizing_count(&self) -> usize {
        self.hits.elements.sizing_count()
    }
}

impl<K: Kernel + ?Sized> FatElements for KernelProbe<'_, '_, K> {
    type Element = Element;
    fn element(&self, i: usize) -> Element {
        self.hits.elements.element_of(i)
    }
    fn probe(&self, i: usize, ray: &ProbeRay) -> Option<f64> {
        // A cheap conservative rejection first: the element's box is inflated by the
        // grid radius, wider than ε by GRID_RADIUS_SLACK, far beyond the rounding of
        // the slab test.
        let (lo, hi) = self.hits.elements.bbox(i);
        if !ray_box_meets_inv(ray.line.origin, ray.line.dir, ray.inv_dir, lo, hi) {
            return None;
        }
        let h = hit_of(self.hits.kernel, self.hits.scene, self.line, self.eps, self.element(i))?;
        self.found.borrow_mut().push((i as u32, h));
        Some((h.t + self.shift).clamp(0.0, ray.line.t_max))
    }
}

/// A hit ordered by the start of its depth interval, then by element.
struct Ordered(Hit);

impl PartialEq for Ordered {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == std::cmp::Ordering::Equal
    }
}
impl Eq for Ordered {}
impl PartialOrd for Ordered {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Ordered {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.lo.total_cmp(&o.0.lo).then(self.0.element.cmp(&o.0.element))
    }
}

impl<K: Kernel + ?Sized> HitSource for GridHits<'_, K> {
    fn for_each_hit(&self, line: Line, eps: f64, visit: &mut dyn FnMut(Hit) -> ControlFlow<()>) {
        let r = line.dir();
        // Any element's interval starts at most this far (in line parameter) before a
        // point of it within ε of the line, which is where the grid keys it.
        let window = (self.reach + 3.0 * eps) / r.length() * (1.0 + GRID_RADIUS_SLACK);
        let mut heap: BinaryHeap<Reverse<Ordered>> = BinaryHeap::new();
        let mut stopped = false;
        // Elements whose interval reaches the origin may touch the line up to one
        // window behind it (definition 14 keeps them): start the walk there.
        let start = line.origin - window * r;
        let probe = KernelProbe {
            hits: self,
            line,
            eps,
            shift: window,
            found: Default::default(),
        };
        let mut on_hit = |rh: crate::grid::bounder::RayHit<Element>| {
            let key = rh.t - window;
            let taken = {
                let mut found = probe.found.borrow_mut();
                found
                    .iter()
                    .rposition(|(i, _)| *i == rh.index)
                    .map(|p| found.swap_remove(p).1)
            };
            if let Some(h) = taken.or_else(|| hit_of(self.kernel, self.scene, line, eps, rh.element)) {
                heap.push(Reverse(Ordered(h)));
            }
            while heap.peek().is_some_and(|Reverse(Ordered(h))| h.lo + window < key) {
                let Some(Reverse(Ordered(h))) = heap.pop() else { break };
                if visit(h).is_break() {
                    stopped = true;
                    return ControlFlow::Break(());
                }
            }
            ControlFlow::Continue(())
        };
        let through_light = self
            .light_buffer_of(line.origin)
            .and_then(|b| b.try_cast(&probe, &HalfLine::new(start, r, f64::INFINITY), &mut on_hit));
        if through_light.is_none() {
            self.grid.cast(&probe, start, r, f64::INFINITY, &mut on_hit);
        }
        while !stopped {
            let Some(Reverse(Ordered(h))) = heap.pop() else { break };
            stopped = visit(h).is_break();
        }
    }
}
