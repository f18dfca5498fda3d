//! Family names `"<geometry>/<line kind>"` of the line cases.

/// The names of the line kinds after a geometry prefix, in `LineKind` order.
macro_rules! kind_names {
    ($prefix:literal) => {
        [
            concat!($prefix, "/through_vertex"),
            concat!($prefix, "/through_vertex_ulps"),
            concat!($prefix, "/rounded_through_vertex"),
            concat!($prefix, "/graze_vertex"),
            concat!($prefix, "/random"),
            concat!($prefix, "/along_edge"),
            concat!($prefix, "/along_edge_ulps"),
            concat!($prefix, "/through_edge_point"),
            concat!($prefix, "/graze_edge"),
            concat!($prefix, "/graze_endpoint"),
            concat!($prefix, "/parallel_edge"),
            concat!($prefix, "/in_plane"),
            concat!($prefix, "/in_plane_ulps"),
        ]
    };
}

/// The geometry a line case is built on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Geometry {
    Point,
    Segment,
    SegmentOblique,
    Face,
    Fan,
    Polyhedron,
    CollinearEdges,
    CoplanarFaces,
    BoxContact,
    Sliver,
    TinyFace,
    TJunction,
}

/// Every family name, by geometry then line kind.
const NAMES: [[&str; 13]; 12] = [
    kind_names!("point"),
    kind_names!("segment"),
    kind_names!("segment_oblique"),
    kind_names!("face"),
    kind_names!("fan"),
    kind_names!("polyhedron"),
    kind_names!("collinear_edges"),
    kind_names!("coplanar_faces"),
    kind_names!("box_contact"),
    kind_names!("sliver"),
    kind_names!("tiny_face"),
    kind_names!("t_junction"),
];

/// The family name of a line case.
pub(crate) fn family(geometry: Geometry, kind: crate::lines::LineKind) -> &'static str {
    NAMES[geometry as usize][kind as usize]
}
