//! The acceleration structure of report §7.1: a uniform grid over the ε-inflated
//! vertices, edges and faces, storing only its occupied cells (the "hollow array"),
//! walked by the Amanatides–Woo 3D-DDA to report, in order along a ray and lazily, every
//! element within ε of it; with the ray–sphere and ray–cylinder algorithms of §7 ("Basic
//! Geometric Algorithms"), a brute-force reference and a BVH baseline.
//!
//! * [`bounder`], [`scene_elements`]: the bounder of §7.1 ("Elements") and the scene's
//!   elements behind it;
//! * [`grid_sizing`]: the report's rule for the number of cells, and a coarser one;
//! * [`grid_sparse`], [`grid_build`]: the hollow array and the grid, and `cell_entry`:
//!   the references of its cell lists with their quantized boxes;
//! * [`grid_traversal`], [`grid_skip`]: the fat-ray walk with ordered, lazy release,
//!   and its empty-space skipping;
//! * [`ray_sphere`], [`ray_cylinder`], [`fat_probe`]: the geometric tests, and
//!   `face_probe`: the faces' records for them;
//! * [`grid_light`]: the light buffer, for the rays through a point light, and
//!   `light_walk`: its walk along a ray;
//! * [`cast_brute`], [`grid_bvh`], [`ray_sets`]: references and benchmarks.

pub mod bounder;
pub mod box_overlap;
pub mod cast_brute;
mod cell_entry;
mod face_probe;
pub mod fat_probe;
pub mod grid_build;
pub mod grid_bvh;
pub mod grid_light;
mod grid_region;
pub mod grid_sizing;
pub mod grid_skip;
pub mod grid_sparse;
pub mod grid_traversal;
pub mod homogeneous;
mod light_walk;
#[cfg(test)]
mod probe_equivalence;
pub mod ray_cylinder;
pub mod ray_sets;
pub mod ray_sphere;
pub mod scene_elements;
