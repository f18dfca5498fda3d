//! The walk of a light-buffer cast ahead of the light ([`LightBuffer`](super::grid_light::LightBuffer)):
//! the entries of the ray's cell, merged with the wide list when there is one, probed in
//! increasing distance with the ordered release of the grid's casts (report §7.1).

use super::bounder::{FatElements, RayHit};
use super::fat_probe::ProbeRay;
use super::grid_light::{Entry, LightScratch, probe, release};
use super::grid_traversal::RELEASE_MARGIN_REL;
use std::ops::ControlFlow;

/// The merge by increasing distance of a cell's list and the wide list (the cell's
/// entry first on ties).
pub(super) struct Merged<'a> {
    pub(super) cell: std::iter::Peekable<std::slice::Iter<'a, Entry>>,
    pub(super) wide: std::iter::Peekable<std::slice::Iter<'a, Entry>>,
}

impl<'a> Iterator for Merged<'a> {
    type Item = &'a Entry;

    #[inline]
    fn next(&mut self) -> Option<&'a Entry> {
        match (self.cell.peek(), self.wide.peek()) {
            (Some(x), Some(y)) if x.near > y.near => self.wide.next(),
            (Some(_), _) => self.cell.next(),
            (None, _) => self.wide.next(),
        }
    }
}

/// The walk ahead of the light along one ray: the ray, the light's parameter `w` on it
/// and the direction's coordinates `(u, v)` on its cube face.
pub(super) struct Walk<'r> {
    pub(super) ray: &'r ProbeRay,
    pub(super) w: f64,
    pub(super) u: f32,
    pub(super) v: f32,
    /// The scale of the coordinates, for the release margin.
    pub(super) scale: f64,
}

impl Walk<'_> {
    /// Probes the `entries` (in increasing distance) whose projection holds the
    /// direction, releasing before each the hits below its lower bound.
    #[inline]
    pub(super) fn run<'a, E, F, I>(
        &self,
        scratch: &mut LightScratch,
        elements: &E,
        entries: I,
        visit: &mut F,
    ) -> ControlFlow<()>
    where
        E: FatElements + ?Sized,
        F: FnMut(RayHit<E::Element>) -> ControlFlow<()>,
        I: Iterator<Item = &'a Entry>,
    {
        let ray = self.ray;
        let inv_len = 1.0 / ray.dir_len2.sqrt();
        let release_margin = RELEASE_MARGIN_REL * self.scale * inv_len;
        for x in entries {
            let bound = self.w + f64::from(x.near) * inv_len - release_margin;
            if bound > ray.line.t_max {
                break;
            }
            scratch.stats.candidates += 1;
            if !x.holds(self.u, self.v) {
                continue;
            }
            if !scratch.queue.is_empty() && release(scratch, elements, bound, visit).is_break() {
                return ControlFlow::Break(());
            }
            if scratch.behind.is_empty() || scratch.behind.binary_search(&x.e).is_err() {
                probe(scratch, elements, x.e, ray);
            }
        }
        ControlFlow::Continue(())
    }
}
