//! Magnitudes and placement shared by the families: the ratio ε/scale, the final
//! size of the scene, and the exact symmetry that moves the integer construction to
//! its f64 position (with translations up to about 1e4 to stress cancellation).

use crate::lattice::{EPS_FRACTION_BITS, I3, PYTHAGOREAN, pythagorean_index, sub, to_f64};
use crate::symmetry::{PERMUTATIONS, Symmetry};
use crate::types::{P3, bbox_diagonal};
use crate::ulps::{floor_log2, pow2};
use proptest::prelude::*;
use proptest::sample::select;
use std::ops::RangeInclusive;

/// ε over the size of the construction is in `[2^-e, 2^(1-e)]` for `e` in this
/// range; lines and sub-faces change the case's scale by at most a factor 4, so that
/// ε/scale stays inside [1e-9, 1e-2].
pub const RATIO_EXPS: RangeInclusive<u32> = 10..=27;
/// The scene size is about `2^m` for `m` in this range (about 1e-3 to 1e3).
pub const MAGNITUDE_EXPS: RangeInclusive<i32> = -10..=10;
/// Largest magnitude, in bits, of a coarse coordinate once shifted to units: lines
/// reach at most a few scene sizes further and fine offsets are far smaller, so every
/// unit coordinate stays below 2^53 and converts to f64 exactly.
const MAX_COARSE_UNIT_BITS: f64 = 49.0;
/// The centre of far translations (stress cancellation).
pub const FAR_TRANSLATION: f64 = 10_000.0;
/// Spread of far translations around [`FAR_TRANSLATION`].
const FAR_SPREAD: i64 = 2048;
/// Largest mantissa of a near translation, in units of the scene size / 2^NEAR_SHIFT.
const NEAR_MANTISSA: i64 = 64;
/// Near translations are multiples of the scene size / 2^NEAR_SHIFT.
const NEAR_SHIFT: i32 = 3;

/// Where the construction is moved.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Shift {
    /// Kept around the origin.
    None,
    /// Moved by a few scene sizes.
    Near([i64; 3]),
    /// Moved to about ±1e4 on every axis.
    Far([i64; 3], [bool; 3]),
}

/// Magnitude and placement choices of one case.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Plan {
    pub(crate) ratio_exp: u32,
    pub(crate) magnitude_exp: i32,
    pub(crate) perm: [usize; 3],
    pub(crate) flips: [bool; 3],
    pub(crate) shift: Shift,
    pub(crate) pyth: usize,
    pub(crate) fine_bits: u32,
}

impl Plan {
    /// The exact-length offset direction and its length.
    pub(crate) fn pyth(&self) -> (I3, i64) {
        PYTHAGOREAN[self.pyth % PYTHAGOREAN.len()]
    }

    /// ε in lattice units: the offset length times `2^EPS_FRACTION_BITS`.
    pub(crate) fn eps_units(&self) -> i64 {
        self.pyth().1 << self.fine_bits
    }

    /// This plan with ε given `bits` fraction bits in lattice units.
    pub(crate) fn with_fine_bits(&self, bits: u32) -> Plan {
        Plan {
            fine_bits: bits,
            ..self.clone()
        }
    }

    /// The offset of length `factor · ε` along the exact-length direction: a whole
    /// multiple of that direction, so it stays exactly parallel to it; its length is
    /// exact for the dyadic factors and within 2^-fine_bits of `factor · ε` otherwise.
    pub(crate) fn eps_offset(&self, factor: f64) -> I3 {
        let steps = (factor * pow2(self.fine_bits as i32)).round() as i64;
        crate::lattice::mul(self.pyth().0, steps)
    }

    /// The shift to apply to the coarse construction `coarse` so that ε/scale is about
    /// `2^-ratio_exp` (less when the coordinates would leave the exact f64 integers).
    pub(crate) fn coarse_shift(&self, coarse: &[I3]) -> u32 {
        let pts: Vec<P3> = coarse.iter().map(|&p| to_f64(p)).collect();
        let diag = bbox_diagonal(&pts).max(1.0);
        let bits = (self.eps_units() as f64).log2() + self.ratio_exp as f64 - diag.log2();
        let largest = pts.iter().flat_map(|p| p.iter()).fold(1.0f64, |m, x| m.max(x.abs()));
        let room = (MAX_COARSE_UNIT_BITS - largest.log2()).floor().max(0.0);
        bits.floor().clamp(0.0, room) as u32
    }

    /// The exact symmetry moving the integer points `units` to their final place.
    pub(crate) fn symmetry_for(&self, units: &[I3]) -> Symmetry {
        let pts: Vec<P3> = units.iter().map(|&p| to_f64(p)).collect();
        let size = floor_log2(bbox_diagonal(&pts)).unwrap_or(0);
        let sym = Symmetry {
            perm: self.perm,
            flips: self.flips,
            scale_exp: self.magnitude_exp - size,
            translate: self.desired_translation(),
        };
        sym.fitted_to(&pts)
    }

    fn desired_translation(&self) -> P3 {
        match &self.shift {
            Shift::None => [0.0; 3],
            Shift::Near(m) => {
                let unit = pow2(self.magnitude_exp - NEAR_SHIFT);
                [m[0] as f64 * unit, m[1] as f64 * unit, m[2] as f64 * unit]
            }
            Shift::Far(m, neg) => {
                let axis = |k: usize| {
                    let t = FAR_TRANSLATION + m[k] as f64;
                    if neg[k] { -t } else { t }
                };
                [axis(0), axis(1), axis(2)]
            }
        }
    }
}

/// The placed f64 images of integer points, and the ε of the case. Points are first
/// moved (exactly, in integers) so that their bounding box is centred on the origin;
/// the placement's translation then decides where the case lies.
pub(crate) struct Placed {
    pub(crate) sym: Symmetry,
    pub(crate) eps: f64,
    centre: I3,
}

impl Placed {
    /// Places `units` with `plan`; ε is `plan.eps_units()` scaled alike.
    pub(crate) fn new(plan: &Plan, units: &[I3]) -> Placed {
        let centre = bbox_centre(units);
        let centred: Vec<I3> = units.iter().map(|&v| sub(v, centre)).collect();
        let sym = plan.symmetry_for(&centred);
        let eps = sym.scale_eps(plan.eps_units() as f64);
        Placed { sym, eps, centre }
    }

    /// The image of one integer point.
    pub(crate) fn p(&self, v: I3) -> P3 {
        self.sym.apply(to_f64(sub(v, self.centre)))
    }

    /// The placed scene, face cycles reversed when the placement mirrors space.
    pub(crate) fn scene(&self, d: &crate::draft::Draft) -> crate::types::SceneDesc {
        self.sym.apply_scene(&d.place(|v| to_f64(sub(v, self.centre))))
    }
}

/// The integer centre of the bounding box of `points` (rounded down).
fn bbox_centre(points: &[I3]) -> I3 {
    let Some(first) = points.first() else {
        return [0; 3];
    };
    let (mut lo, mut hi) = (*first, *first);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    [0, 1, 2].map(|k| lo[k] + (hi[k] - lo[k]).div_euclid(2))
}

fn shift() -> impl Strategy<Value = Shift> {
    let near = [
        -NEAR_MANTISSA..=NEAR_MANTISSA,
        -NEAR_MANTISSA..=NEAR_MANTISSA,
        -NEAR_MANTISSA..=NEAR_MANTISSA,
    ];
    let far = [
        -FAR_SPREAD..=FAR_SPREAD,
        -FAR_SPREAD..=FAR_SPREAD,
        -FAR_SPREAD..=FAR_SPREAD,
    ];
    prop_oneof![
        2 => Just(Shift::None),
        1 => near.prop_map(Shift::Near),
        1 => (far, [any::<bool>(), any::<bool>(), any::<bool>()]).prop_map(|(m, n)| Shift::Far(m, n)),
    ]
}

/// A plan; shrinks to the largest ratio, size 1, no symmetry and the axis offset.
pub(crate) fn plan() -> impl Strategy<Value = Plan> {
    (
        RATIO_EXPS,
        MAGNITUDE_EXPS,
        select(PERMUTATIONS.to_vec()),
        [any::<bool>(), any::<bool>(), any::<bool>()],
        shift(),
        pythagorean_index(),
    )
        .prop_map(|(ratio_exp, magnitude_exp, perm, flips, shift, pyth)| Plan {
            ratio_exp,
            magnitude_exp,
            perm,
            flips,
            shift,
            pyth,
            fine_bits: EPS_FRACTION_BITS,
        })
}
