//! The bounder (report §7.1, "Elements"): the acceleration structures see their elements
//! only through it — "returning the bounding box of an object and answering the boolean
//! query of intersection between an object and an axis-aligned box" — which keeps them
//! independent of the kind of geometry. [`FatElements`] adds what a fat-ray cast needs:
//! the precise ε-test of one element against a ray and the key that orders the hits.

use super::fat_probe::ProbeRay;
use glam::DVec3;

/// The elements of an acceleration structure, seen through their boxes (report §7.1).
///
/// Elements are numbered `0..count()`. The boxes and box tests are those of the elements
/// *as the structure must see them*: for a fat-ray structure, already inflated by the
/// ray's radius ε (plus a rounding slack), so that a thin ray crossing no inflated box
/// is farther than ε from every element.
pub trait Bounder {
    /// The number of elements.
    fn count(&self) -> usize;

    /// The (inflated) bounding box of element `i`, `(lo, hi)` with `lo ≤ hi`.
    fn bbox(&self, i: usize) -> (DVec3, DVec3);

    /// Whether the (inflated) element `i` meets the closed box `[lo, hi]`. It must be
    /// conservative: `false` only when no point of the inflated element is in the box.
    fn intersects_box(&self, i: usize, lo: DVec3, hi: DVec3) -> bool;

    /// The number of elements that the grid sizing rule of report §7.1 counts ("the
    /// number of elements of the input, which interact with the grid"); all of them
    /// unless an implementation says otherwise.
    fn sizing_count(&self) -> usize {
        self.count()
    }

    /// A small class number (`< 4`) of element `i`, for the statistics only.
    fn class(&self, _i: usize) -> usize {
        0
    }

    /// The union of all (inflated) boxes; the grid's box. An empty set gives an empty
    /// (inverted) box.
    fn bounds(&self) -> (DVec3, DVec3) {
        (0..self.count()).fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), i| {
            let (a, b) = self.bbox(i);
            (lo.min(a), hi.max(b))
        })
    }
}

/// The box that clips every cast over the elements (the union of their boxes; the
/// origin for none) and the scale of its coordinates (the largest magnitude or extent),
/// which sizes the release margins.
#[must_use]
pub(crate) fn cast_bounds<B: Bounder + ?Sized>(elements: &B) -> ((DVec3, DVec3), f64) {
    let bounds = if elements.count() == 0 {
        (DVec3::ZERO, DVec3::ZERO)
    } else {
        elements.bounds()
    };
    let scale = bounds
        .0
        .abs()
        .max(bounds.1.abs())
        .max_element()
        .max((bounds.1 - bounds.0).max_element());
    (bounds, scale)
}

/// Elements a fat ray can be cast against: a [`Bounder`] whose boxes contain the
/// ε-neighbourhoods of the elements, with the precise ε-test.
pub trait FatElements: Bounder {
    /// The caller-facing identity of an element.
    type Element: Copy + std::fmt::Debug + PartialEq;

    /// The identity of element `i`.
    fn element(&self, i: usize) -> Self::Element;

    /// Whether element `i` is within ε of the ray segment `[0, ray.t_max]` (`t_max`
    /// finite, the cast's clip), and if so its key: a parameter `t ∈ [0, t_max]` such that `ray.at(t)` is
    /// within ε of the element (hence inside its inflated box). The hits of a cast are
    /// reported in increasing `(key, i)`.
    fn probe(&self, i: usize, ray: &ProbeRay) -> Option<f64>;

    /// [`FatElements::probe`] of each element of `ids`, calling `hit(i, key)` for each
    /// hit, in the order of `ids`: the same hits with the same keys, bit for bit. The
    /// default probes them one by one; an implementation may share the set-up of its
    /// tests over the batch (the grid hands over the new elements of a cell at once).
    fn probe_batch(&self, ids: &[u32], ray: &ProbeRay, hit: &mut dyn FnMut(u32, f64)) {
        for &i in ids {
            if let Some(t) = self.probe(i as usize, ray) {
                hit(i, t);
            }
        }
    }
}

/// One element within ε of a cast ray (report §7.1: the elements "it successively hit").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit<E> {
    /// The element.
    pub element: E,
    /// Its index in the bounder.
    pub index: u32,
    /// Its key along the ray ([`FatElements::probe`]).
    pub t: f64,
}

/// How a cast ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CastEnd {
    /// Every hit was reported.
    Exhausted,
    /// The visitor asked to stop.
    Stopped,
}
