//! Exact symmetries of f64 space: axis permutations, sign flips, power-of-two scalings
//! and translations by exactly representable offsets. They move a degenerate
//! configuration around without destroying its degeneracy, so that one exact case
//! yields many (the exact sign of every predicate is preserved up to the winding rule).

use crate::types::{P3, SceneDesc};
use crate::ulps::{exact_add, lowest_bit_exp, pow2};
use proptest::prelude::*;
use proptest::sample::select;

/// The six permutations of three axes, identity first (so shrinking reaches it).
pub const PERMUTATIONS: [[usize; 3]; 6] = [[0, 1, 2], [1, 0, 2], [0, 2, 1], [2, 1, 0], [1, 2, 0], [2, 0, 1]];

/// Largest |scale_exp| drawn by [`symmetry`].
pub const MAX_SCALE_EXP: i32 = 8;
/// Largest mantissa of a translation component drawn by [`symmetry`].
pub const MAX_TRANSLATE_MANTISSA: i64 = 1024;
/// Range of the power-of-two exponent of a translation component drawn by [`symmetry`].
pub const TRANSLATE_EXPS: std::ops::RangeInclusive<i32> = -4..=6;
/// Largest |scale_exp| for which `2^scale_exp` and its inverse are normal numbers.
const MAX_EXACT_SCALE_EXP: i32 = 1022;
/// How many times a translation is divided by [`TRANSLATION_BACKOFF`] before it is
/// dropped, when fitting it to exactness.
const TRANSLATION_ATTEMPTS: i32 = 5;
/// The division applied to a translation that would round.
const TRANSLATION_BACKOFF: f64 = 16.0;

/// `p ↦ flips(p[perm]) · 2^scale_exp + translate`, computed axis by axis: output axis
/// `i` is `±p[perm[i]] · 2^scale_exp + translate[i]` (a zero translation is not added,
/// so signed zeros survive).
#[derive(Clone, Debug, PartialEq)]
pub struct Symmetry {
    /// Output axis `i` takes input axis `perm[i]`.
    pub perm: [usize; 3],
    /// Output axis `i` is negated when `flips[i]`.
    pub flips: [bool; 3],
    /// The power-of-two scaling exponent.
    pub scale_exp: i32,
    /// The offset added last.
    pub translate: P3,
}

impl Default for Symmetry {
    fn default() -> Self {
        Symmetry::identity()
    }
}

impl Symmetry {
    /// The identity.
    pub fn identity() -> Symmetry {
        Symmetry {
            perm: [0, 1, 2],
            flips: [false; 3],
            scale_exp: 0,
            translate: [0.0; 3],
        }
    }

    /// `perm`, with invalid entries replaced so that it is a permutation.
    fn safe_perm(&self) -> [usize; 3] {
        let ok = self.perm.iter().all(|&k| k < 3)
            && self.perm[0] != self.perm[1]
            && self.perm[1] != self.perm[2]
            && self.perm[0] != self.perm[2];
        if ok { self.perm } else { [0, 1, 2] }
    }

    /// The image of `p` (rounded when a translation or scaling is not exact).
    pub fn apply(&self, p: P3) -> P3 {
        let perm = self.safe_perm();
        let factor = pow2(self.scale_exp);
        let mut out = [0.0; 3];
        for i in 0..3 {
            let v = if self.flips[i] { -p[perm[i]] } else { p[perm[i]] };
            let scaled = v * factor;
            out[i] = if self.translate[i] == 0.0 {
                scaled
            } else {
                scaled + self.translate[i]
            };
        }
        out
    }

    /// The inverse map (exact inverse of an exact application).
    pub fn inverse(&self) -> Symmetry {
        let perm = self.safe_perm();
        let mut inv = Symmetry {
            scale_exp: -self.scale_exp,
            ..Symmetry::identity()
        };
        let factor = pow2(-self.scale_exp);
        for (i, &j) in perm.iter().enumerate() {
            inv.perm[j] = i;
            inv.flips[j] = self.flips[i];
            let back = if self.flips[i] {
                self.translate[i]
            } else {
                -self.translate[i]
            };
            inv.translate[j] = back * factor;
        }
        inv
    }

    /// The image of `p` when every step is exact (no rounding, overflow or loss of
    /// bits), checked with an error-free sum and by mapping back; `None` otherwise.
    /// Signed zeros count as equal values.
    pub fn apply_exact(&self, p: P3) -> Option<P3> {
        let perm = self.safe_perm();
        let (factor, unfactor) = (pow2(self.scale_exp), pow2(-self.scale_exp));
        if self.scale_exp.abs() > MAX_EXACT_SCALE_EXP {
            return None;
        }
        let mut out = [0.0; 3];
        for i in 0..3 {
            let v = if self.flips[i] { -p[perm[i]] } else { p[perm[i]] };
            let scaled = v * factor;
            if !scaled.is_finite() || (scaled * unfactor).to_bits() != v.to_bits() {
                return None;
            }
            out[i] = if self.translate[i] == 0.0 {
                scaled
            } else {
                exact_add(scaled, self.translate[i])?
            };
        }
        let back = self.inverse().apply(out);
        (0..3).all(|k| back[k] == p[k]).then_some(out)
    }

    /// +1 when the linear part preserves orientation, −1 when it reverses it.
    pub fn determinant_sign(&self) -> i32 {
        let perm = self.safe_perm();
        let inversions = (0..3)
            .flat_map(|i| (i + 1..3).map(move |j| (i, j)))
            .filter(|&(i, j)| perm[i] > perm[j])
            .count();
        let flips = self.flips.iter().filter(|&&f| f).count();
        if (inversions + flips) % 2 == 0 { 1 } else { -1 }
    }

    /// True when the map mirrors space, so face cycles must be reversed.
    pub fn reverses_winding(&self) -> bool {
        self.determinant_sign() < 0
    }

    /// `eps · 2^scale_exp`: the ε of the image of a case.
    pub fn scale_eps(&self, eps: f64) -> f64 {
        eps * pow2(self.scale_exp)
    }

    /// The image of a scene; when the map mirrors space every face cycle is reversed
    /// (keeping its first vertex first, so its fan triangles are the same) and the
    /// front side stays the front side.
    pub fn apply_scene(&self, scene: &SceneDesc) -> SceneDesc {
        SceneDesc {
            vertices: scene.vertices.iter().map(|&p| self.apply(p)).collect(),
            faces: scene.faces.iter().map(|f| self.orient_face(f)).collect(),
        }
    }

    /// [`Symmetry::apply_scene`] when every vertex maps exactly.
    pub fn apply_scene_exact(&self, scene: &SceneDesc) -> Option<SceneDesc> {
        let vertices: Option<Vec<P3>> = scene.vertices.iter().map(|&p| self.apply_exact(p)).collect();
        Some(SceneDesc {
            vertices: vertices?,
            faces: scene.faces.iter().map(|f| self.orient_face(f)).collect(),
        })
    }

    fn orient_face(&self, face: &[u32]) -> Vec<u32> {
        if !self.reverses_winding() || face.is_empty() {
            return face.to_vec();
        }
        let mut out = vec![face[0]];
        out.extend(face[1..].iter().rev());
        out
    }

    /// This symmetry with its translation reduced, axis by axis, until it maps every
    /// point of `points` exactly: the desired offset is rounded to a multiple of the
    /// finest bit of that axis and divided by [`TRANSLATION_BACKOFF`] while rounding
    /// would occur, and dropped after [`TRANSLATION_ATTEMPTS`] tries.
    pub fn fitted_to(&self, points: &[P3]) -> Symmetry {
        let linear = Symmetry {
            translate: [0.0; 3],
            ..self.clone()
        };
        let images: Vec<P3> = points.iter().map(|&p| linear.apply(p)).collect();
        let mut out = linear;
        for k in 0..3 {
            let column: Vec<f64> = images.iter().map(|p| p[k]).collect();
            out.translate[k] = fit_axis(&column, self.translate[k]);
        }
        out
    }
}

/// The largest tried offset, from `desired` down, that adds exactly to every value.
fn fit_axis(values: &[f64], desired: f64) -> f64 {
    if desired == 0.0 || !desired.is_finite() {
        return 0.0;
    }
    let finest = values.iter().filter_map(|&v| lowest_bit_exp(v)).min().unwrap_or(0);
    let unit = pow2(finest);
    let mut t = desired;
    for _ in 0..TRANSLATION_ATTEMPTS {
        let q = (t / unit).round() * unit;
        if q.is_finite() && values.iter().all(|&v| exact_add(v, q).is_some()) {
            return q;
        }
        t /= TRANSLATION_BACKOFF;
    }
    0.0
}

/// A translation component `m · 2^t`, shrinking to 0.
fn translation_component() -> impl Strategy<Value = f64> {
    (-MAX_TRANSLATE_MANTISSA..=MAX_TRANSLATE_MANTISSA, TRANSLATE_EXPS).prop_map(|(m, t)| m as f64 * pow2(t))
}

/// A random exact symmetry; shrinks to the identity (identity permutation, no flips,
/// scale 1, no translation). Translations are small dyadic offsets `m · 2^t`; use
/// [`Symmetry::apply_exact`] or [`Symmetry::fitted_to`] to keep images exact.
pub fn symmetry() -> impl Strategy<Value = Symmetry> {
    let translate = prop_oneof![
        Just([0.0; 3]),
        [
            translation_component(),
            translation_component(),
            translation_component()
        ],
    ];
    (
        select(PERMUTATIONS.to_vec()),
        [any::<bool>(), any::<bool>(), any::<bool>()],
        -MAX_SCALE_EXP..=MAX_SCALE_EXP,
        translate,
    )
        .prop_map(|(perm, flips, scale_exp, translate)| Symmetry {
            perm,
            flips,
            scale_exp,
            translate,
        })
}
