//! ESL casting (§5.1): walking a fat ray from its source, classifying every element it
//! meets as generator or blocker, and gathering partial blockers in the BlockerFan.

mod cast_esl;
mod cast_fan;
mod cast_grid;
mod cast_hits;

pub use cast_esl::{Blocker, CastMode, DEPTH_TIE_ULPS, EslCast, cast_esl, cast_joined, cast_swath_midline};
pub use cast_fan::{BlockerFan, Slice};
pub use cast_grid::GridHits;
pub use cast_hits::{BruteHits, Hit, HitSource, LightHits, hit_of};
