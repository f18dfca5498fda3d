//! ε-predicates (§4): face hits, edge silhouettes, angular coverage, vertex and
//! multiface block/generate, written once over any [`Kernel`](crate::Kernel).
//!
#![doc = include_str!("definitions.md")]

mod coverage;
mod face_hit;
mod multiface;
mod silhouette;
mod vertex_block;

pub use coverage::{Sector, covers, sectors_cover};
pub use face_hit::{FaceHit, face_hit, face_hit_points};
pub use multiface::{multiface, multiface_block, multiface_sectors};
pub use silhouette::{EdgeClass, Viewer, edge_class, edge_silhouette, edge_third_points, side_of, third_point};
pub use vertex_block::{BlockOrGenerate, vertex_block, vertex_sectors};
