//! Extremal stabbing lines (§3.2): the candidates VV, VEE and E4, and their point-light
//! (SV, SEE) and directional-light (DV, DEE) forms.
//!
//! A candidate is a line given by two f64 points together with its native generators;
//! whether it is a real visibility event is decided by casting it (§5.1). Each
//! construction rounds once, at the end; the oracle certifies that the rounded line
//! still passes within ε of every generator.

mod esl_e4;
mod esl_light;
mod esl_types;
mod esl_vee;

pub use esl_e4::{E4_RANK_TOLERANCE_FACTOR, e4};
pub use esl_light::{Esl, Light, light_esls};
pub use esl_types::{Degeneracy, EslKind, Generator, Stabbing};
pub use esl_vee::{dee, vee};
