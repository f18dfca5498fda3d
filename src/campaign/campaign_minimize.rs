//! Minimization of a failing case (issue 6, item 3): delta debugging over the faces
//! (Zeller's ddmin, removing complements at growing granularity until no single face
//! can go), then over the vertices of each face's cycle (one at a time, keeping at
//! least three), then the vertices no face references, then every coordinate
//! (vertices, line, light) snapped to the fewest significant bits for which the case
//! still fails.
//! The predicate is supplied by the caller: for a campaign, "the same check still
//! fails".

use epsvis_generators::SceneDesc;
use glam::DVec3;

use super::campaign_family::CampaignCase;
use crate::kernel::Direction;
use crate::stabbing::Light;

/// At most this many evaluations of the predicate during one minimization.
pub const MAX_MINIMIZE_STEPS: usize = 400;

/// The significant bits tried when snapping, fewest first.
pub const SNAP_BITS: [u32; 12] = [1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 40, 48];

/// `x` rounded to `bits` significant bits (1..=53; the implicit bit counts), to
/// nearest, ties away from zero on the magnitude; zero and non-finite values are
/// kept.
#[must_use]
pub fn snap_bits(x: f64, bits: u32) -> f64 {
    if !x.is_finite() || x == 0.0 || bits >= 53 {
        return x;
    }
    let shift = 53 - bits.max(1);
    let u = x.to_bits();
    let half = 1u64 << (shift - 1);
    let mask = !((1u64 << shift) - 1);
    let r = f64::from_bits((u.wrapping_add(half)) & mask);
    if x.is_sign_negative() == r.is_sign_negative() {
        r
    } else {
        x
    }
}

/// The number of significant bits of `x` (0 for zero).
#[must_use]
pub fn significant_bits(x: f64) -> u32 {
    if x == 0.0 || !x.is_finite() {
        return 0;
    }
    let m = x.to_bits() & ((1u64 << 52) - 1);
    if m == 0 { 1 } else { 53 - m.trailing_zeros() }
}

/// The case with only the faces at `keep` (vertices untouched).
fn with_faces(case: &CampaignCase, keep: &[usize]) -> CampaignCase {
    let mut c = case.clone();
    c.scene.faces = keep.iter().map(|&i| case.scene.faces[i].clone()).collect();
    c
}

/// The predicate, counting its evaluations against [`MAX_MINIMIZE_STEPS`].
struct Budget<'a> {
    fails: &'a dyn Fn(&CampaignCase) -> bool,
    steps: usize,
}

impl Budget<'_> {
    fn fails(&mut self, c: &CampaignCase) -> bool {
        if self.steps >= MAX_MINIMIZE_STEPS {
            return false;
        }
        self.steps += 1;
        (self.fails)(c)
    }
}

/// ddmin over the faces: the kept face list is 1-minimal when the budget allows.
fn ddmin_faces(case: CampaignCase, budget: &mut Budget) -> CampaignCase {
    let mut keep: Vec<usize> = (0..case.scene.faces.len()).collect();
    let mut n = 2usize;
    while keep.len() >= 2 {
        let chunk = keep.len().div_ceil(n);
        let mut reduced = false;
        for start in (0..keep.len()).step_by(chunk) {
            let rest: Vec<usize> = keep
                .iter()
                .enumerate()
                .filter(|(i, _)| *i < start || *i >= start + chunk)
                .map(|(_, &f)| f)
                .collect();
            if budget.fails(&with_faces(&case, &rest)) {
                keep = rest;
                n = (n - 1).max(2);
                reduced = true;
                break;
            }
        }
        if !reduced {
            if n >= keep.len() || budget.steps >= MAX_MINIMIZE_STEPS {
                break;
            }
            n = (2 * n).min(keep.len());
        }
    }
    with_faces(&case, &keep)
}

/// Removes vertices from the faces' cycles (a face keeps at least three), one at a
/// time, while the case still fails.
fn shrink_cycles(mut case: CampaignCase, budget: &mut Budget) -> CampaignCase {
    for f in 0..case.scene.faces.len() {
        let mut i = 0;
        while case.scene.faces[f].len() > 3 && i < case.scene.faces[f].len() {
            let mut c = case.clone();
            c.scene.faces[f].remove(i);
            if budget.fails(&c) {
                case = c;
            } else {
                i += 1;
            }
        }
    }
    case
}

/// The scene without the vertices no face references (faces re-indexed).
#[must_use]
pub fn drop_unreferenced(scene: &SceneDesc) -> SceneDesc {
    let mut map = vec![u32::MAX; scene.vertices.len()];
    let mut out = SceneDesc::default();
    for f in &scene.faces {
        let face = f
            .iter()
            .map(|&i| {
                let slot = &mut map[i as usize];
                if *slot == u32::MAX {
                    *slot = out.vertices.len() as u32;
                    out.vertices.push(scene.vertices[i as usize]);
                }
                *slot
            })
            .collect();
        out.faces.push(face);
    }
    out
}

fn snap_point(p: DVec3, bits: u32) -> DVec3 {
    DVec3::new(snap_bits(p.x, bits), snap_bits(p.y, bits), snap_bits(p.z, bits))
}

/// Every coordinate of the case (vertices, line, light, direction) snapped.
fn snapped(case: &CampaignCase, bits: u32) -> CampaignCase {
    let mut c = case.clone();
    for p in &mut c.scene.vertices {
        *p = p.map(|x| snap_bits(x, bits));
    }
    c.line.origin = snap_point(c.line.origin, bits);
    c.line.through = snap_point(c.line.through, bits);
    c.light = match c.light {
        Light::Point(p) => Light::Point(snap_point(p, bits)),
        Light::Directional(d) => Light::Directional(snap_point(d, bits)),
    };
    c.dir = c.dir.map(|d| match d {
        Direction::Points(o, t) => Direction::Points(snap_point(o, bits), snap_point(t, bits)),
        Direction::Vector(v) => Direction::Vector(snap_point(v, bits)),
    });
    c
}

/// Shrinks a failing case until removing any face or any vertex of a face's cycle, or
/// snapping to fewer bits, makes it pass (`fails` must hold on `case`; the result still fails). Vertices no face
/// uses are dropped. Stops early after [`MAX_MINIMIZE_STEPS`] evaluations.
pub fn minimize(case: &CampaignCase, fails: &dyn Fn(&CampaignCase) -> bool) -> CampaignCase {
    let mut budget = Budget { fails, steps: 0 };
    let mut best = shrink_cycles(ddmin_faces(case.clone(), &mut budget), &mut budget);
    let compact = CampaignCase {
        scene: drop_unreferenced(&best.scene),
        ..best.clone()
    };
    if compact.scene.vertices.len() < best.scene.vertices.len() && budget.fails(&compact) {
        best = compact;
    }
    for bits in SNAP_BITS {
        let c = snapped(&best, bits);
        if c != best && budget.fails(&c) {
            return c;
        }
    }
    best
}
