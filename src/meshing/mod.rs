//! Meshing (§6.5): each receiver face triangulated (constrained Delaunay, spade) along
//! the shadow boundaries and i-edges that cross it, and the subdivided mesh as OBJ.
//!
//! * [`mesh_face`]: one face and its [`Constraint`]s → a [`FaceMesh`] (triangles,
//!   regions with sample points, constraint edges) and its [`FaceMeshReport`];
//!   [`mesh_faces`] does every face of a scene;
//! * [`write_obj`] / [`write_mtl`]: the meshes with one [`Shade`] per region as OBJ, one
//!   material per shade; [`MeshSummary`] adds up the reports.

mod meshing_arrange;
mod meshing_cdt;
mod meshing_obj;
mod meshing_plane;
mod meshing_regions;
mod meshing_shade;
mod meshing_triangulate;

pub use meshing_arrange::MAX_ARRANGEMENT_ROUNDS;
pub use meshing_cdt::{
    Constraint, ConstraintKind, FaceMesh, FaceMeshReport, InsertedConstraint, OFF_PLANE_FACTOR, Region,
    SNAP_EPS_FACTOR, SNAP_MAGNITUDE_FLOOR_REL, SNAP_SIZE_FLOOR_REL, mesh_face, mesh_faces, snap_tolerance,
};
pub use meshing_obj::{
    COLOUR_DECIMALS, FRACTION_RAMP_AMBIENT, MeshSummary, fraction_colour, write_mtl, write_obj, write_obj_coloured,
    write_obj_with_mtllib,
};
pub use meshing_plane::FLAT_FACE_REL;
pub use meshing_shade::Shade;
