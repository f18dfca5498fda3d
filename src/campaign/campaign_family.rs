//! Every generator family of `epsvis-generators` as a family of campaign cases: a
//! scene, an ε, a query line, a light and, for the direction cases, a direction of
//! their own, so that every family meets every check (issue 6, item 1).
//!
//! The scene families keep their scene and ε; the point sets and lines are embedded
//! into small scenes:
//!
//! | family | scene | line | light |
//! |---|---|---|---|
//! | `sliver` … `box_contact` ([`SceneCase`]) | the case's scene, its ε | light → vertex 0 (on the degenerate feature) | above the scene |
//! | `closed_polyhedron`, `vertex_fan` ([`SceneDesc`]) | the scene, ε = [`DESC_EPS_REL`] × diagonal | light → vertex 0 (a fan's apex) | above the scene |
//! | `orient` ([`OrientCase`]) | a hinge: triangles abc and bad sharing edge ab | along the shared edge, a → b | above the hinge |
//! | `dir` ([`DirCase`]) | triangle abc, with the case's direction r | along r, through a (or o → t) | directional along r |
//! | `point_line` ([`PointLineCase`]) | a right triangle with its corner at the vertex | the case's line | on the line, behind its origin |
//! | `segment_line` ([`SegmentLineCase`]) | a triangle on the edge ab | the case's line | on the line, behind its origin |
//! | `face_line`, `scene_line` | the face, or the scene | the case's line | on the line, behind its origin |
//!
//! A light "behind the origin" is `origin − 2^m (through − origin)` with the smallest
//! `m` putting it a scene diagonal away: the light's rays then graze the same
//! degenerate feature the line was aimed at.

use epsvis_generators::{self as generators, DirCase, DirDesc, OrientCase, SceneCase, SceneDesc, bbox_diagonal};
use glam::DVec3;
use proptest::strategy::{BoxedStrategy, Strategy, ValueTree};
use proptest::test_runner::TestRunner;

use crate::kernel::Direction;
use crate::lines::Line;
use crate::stabbing::Light;

/// ε of the families that come without one (closed polyhedra, fans, the orientation
/// and direction cases), as a fraction of the scene diagonal.
pub const DESC_EPS_REL: f64 = 1e-6;

/// The offset of the light above a scene, in diagonals along (x, y, z): generic, so
/// that it lies in no face plane by accident.
pub const LIGHT_ABOVE: [f64; 3] = [0.13, 0.29, 2.0];

/// One case of a campaign: what every check runs on.
#[derive(Clone, Debug, PartialEq)]
pub struct CampaignCase {
    /// The campaign family and the generator's own family, `"<family>/<kind>"`.
    pub family: String,
    /// The scene (faces index `vertices`; connectivity as generated, not welded).
    pub scene: SceneDesc,
    /// The ε of every ε-predicate of the checks.
    pub eps: f64,
    /// The query line of the ε-predicates.
    pub line: Line,
    /// The light of the shadow checks.
    pub light: Light,
    /// A direction of the case's own, for the exact orientation signs.
    pub dir: Option<Direction>,
}

/// A family of campaign cases: one per generator family (see the module table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CampaignFamily {
    /// `generators::sliver`.
    Sliver,
    /// `generators::tiny_triangle`.
    TinyTriangle,
    /// `generators::t_junction`.
    TJunction,
    /// `generators::collinear_edges`.
    CollinearEdges,
    /// `generators::coplanar_faces`.
    CoplanarFaces,
    /// `generators::box_contact`.
    BoxContact,
    /// `generators::closed_polyhedron`.
    ClosedPolyhedron,
    /// `generators::vertex_fan`.
    VertexFan,
    /// `generators::orient_case`, as a hinge.
    Orient,
    /// `generators::dir_case`, as a triangle and a directional light.
    Dir,
    /// `generators::point_line_case`, as a triangle at the vertex.
    PointLine,
    /// `generators::segment_line_case`, as a triangle on the edge.
    SegmentLine,
    /// `generators::face_line_case`.
    FaceLine,
    /// `generators::scene_line_case`.
    SceneLine,
}

impl CampaignFamily {
    /// Every family, in table order.
    pub const ALL: [CampaignFamily; 14] = [
        CampaignFamily::Sliver,
        CampaignFamily::TinyTriangle,
        CampaignFamily::TJunction,
        CampaignFamily::CollinearEdges,
        CampaignFamily::CoplanarFaces,
        CampaignFamily::BoxContact,
        CampaignFamily::ClosedPolyhedron,
        CampaignFamily::VertexFan,
        CampaignFamily::Orient,
        CampaignFamily::Dir,
        CampaignFamily::PointLine,
        CampaignFamily::SegmentLine,
        CampaignFamily::FaceLine,
        CampaignFamily::SceneLine,
    ];

    /// The family's name (the generator's function name, or its case type's).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            CampaignFamily::Sliver => "sliver",
            CampaignFamily::TinyTriangle => "tiny_triangle",
            CampaignFamily::TJunction => "t_junction",
            CampaignFamily::CollinearEdges => "collinear_edges",
            CampaignFamily::CoplanarFaces => "coplanar_faces",
            CampaignFamily::BoxContact => "box_contact",
            CampaignFamily::ClosedPolyhedron => "closed_polyhedron",
            CampaignFamily::VertexFan => "vertex_fan",
            CampaignFamily::Orient => "orient",
            CampaignFamily::Dir => "dir",
            CampaignFamily::PointLine => "point_line",
            CampaignFamily::SegmentLine => "segment_line",
            CampaignFamily::FaceLine => "face_line",
            CampaignFamily::SceneLine => "scene_line",
        }
    }

    /// The family of a name, if any.
    #[must_use]
    pub fn from_name(name: &str) -> Option<CampaignFamily> {
        CampaignFamily::ALL.into_iter().find(|f| f.name() == name)
    }

    /// The strategy of the family's cases.
    pub fn strategy(self) -> BoxedStrategy<CampaignCase> {
        use CampaignFamily as F;
        let scene_case = |s: BoxedStrategy<SceneCase>| s.prop_map(from_scene_case).boxed();
        match self {
            F::Sliver => scene_case(generators::sliver().boxed()),
            F::TinyTriangle => scene_case(generators::tiny_triangle().boxed()),
            F::TJunction => scene_case(generators::t_junction().boxed()),
            F::CollinearEdges => scene_case(generators::collinear_edges().boxed()),
            F::CoplanarFaces => scene_case(generators::coplanar_faces().boxed()),
            F::BoxContact => scene_case(generators::box_contact().boxed()),
            F::ClosedPolyhedron => generators::closed_polyhedron()
                .prop_map(|d| from_desc("closed_polyhedron", d))
                .boxed(),
            F::VertexFan => generators::vertex_fan()
                .prop_map(|d| from_desc("vertex_fan", d))
                .boxed(),
            F::Orient => generators::orient_case().prop_map(|c| hinge(&c)).boxed(),
            F::Dir => generators::dir_case().prop_map(|c| dir_triangle(&c)).boxed(),
            F::PointLine => generators::point_line_case().prop_map(|c| point_triangle(&c)).boxed(),
            F::SegmentLine => generators::segment_line_case()
                .prop_map(|c| segment_triangle(&c))
                .boxed(),
            F::FaceLine => generators::face_line_case()
                .prop_map(|c| {
                    let scene = SceneDesc {
                        faces: vec![(0..c.face.len() as u32).collect()],
                        vertices: c.face,
                    };
                    with_line(format!("face_line/{}", c.family), scene, c.eps, &c.line)
                })
                .boxed(),
            F::SceneLine => generators::scene_line_case()
                .prop_map(|c| with_line(format!("scene_line/{}", c.family), c.scene, c.eps, &c.line))
                .boxed(),
        }
    }

    /// One case drawn with the runner's random source (`None` if the strategy
    /// rejects the draw).
    pub fn generate(self, runner: &mut TestRunner) -> Option<CampaignCase> {
        self.strategy().new_tree(runner).ok().map(|t| t.current())
    }
}

fn v(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// A point light above the points (see [`LIGHT_ABOVE`]).
fn light_above(points: &[[f64; 3]]) -> Light {
    let (lo, hi) = points
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(v(p)), hi.max(v(p)))
        });
    let d = bbox_diagonal(points).max(f64::MIN_POSITIVE);
    Light::Point(0.5 * (lo + hi) + v(LIGHT_ABOVE) * d)
}

/// A point light on the line, behind its origin by at least the points' diagonal.
fn light_behind(line: Line, points: &[[f64; 3]]) -> Light {
    let r = line.through - line.origin;
    let len = r.length();
    if !(len > 0.0 && len.is_finite()) {
        return light_above(points);
    }
    let size = bbox_diagonal(points).max(len);
    let m = (size / len).log2().ceil().clamp(0.0, 1000.0) as i32;
    Light::Point(line.origin - r * 2f64.powi(m))
}

fn from_scene_case(c: SceneCase) -> CampaignCase {
    let light = light_above(&c.scene.vertices);
    let line = aimed(light, &c.scene);
    CampaignCase {
        family: format!("scene/{}", c.family),
        scene: c.scene,
        eps: c.eps,
        line,
        light,
        dir: None,
    }
}

/// The line from a point light to vertex 0.
fn aimed(light: Light, scene: &SceneDesc) -> Line {
    let target = scene.vertices.first().map_or(DVec3::ZERO, |&p| v(p));
    match light {
        Light::Point(l) => Line::new(l, target),
        Light::Directional(d) => Line::new(target - d, target),
    }
}

fn from_desc(family: &str, scene: SceneDesc) -> CampaignCase {
    let light = light_above(&scene.vertices);
    let eps = DESC_EPS_REL * bbox_diagonal(&scene.vertices);
    CampaignCase {
        family: family.to_owned(),
        line: aimed(light, &scene),
        scene,
        eps,
        light,
        dir: None,
    }
}

fn hinge(c: &OrientCase) -> CampaignCase {
    let vertices = vec![c.a, c.b, c.c, c.d];
    let light = light_above(&vertices);
    CampaignCase {
        family: format!("orient/{}", c.family),
        eps: DESC_EPS_REL * bbox_diagonal(&vertices),
        line: Line::new(v(c.a), v(c.b)),
        scene: SceneDesc {
            vertices,
            faces: vec![vec![0, 1, 2], vec![1, 0, 3]],
        },
        light,
        dir: None,
    }
}

fn dir_triangle(c: &DirCase) -> CampaignCase {
    let vertices = vec![c.a, c.b, c.c];
    let (dir, line, r) = match c.r {
        DirDesc::Points(o, t) => (Direction::Points(v(o), v(t)), Line::new(v(o), v(t)), v(t) - v(o)),
        DirDesc::Vector(d) => (Direction::Vector(v(d)), Line::new(v(c.a) - v(d), v(c.a)), v(d)),
    };
    CampaignCase {
        family: format!("dir/{}", c.family),
        eps: DESC_EPS_REL * bbox_diagonal(&vertices),
        scene: SceneDesc {
            vertices,
            faces: vec![vec![0, 1, 2]],
        },
        line,
        light: Light::Directional(r),
        dir: Some(dir),
    }
}

fn with_line(family: String, scene: SceneDesc, eps: f64, line: &generators::Line) -> CampaignCase {
    let line = Line::new(v(line.origin), v(line.through));
    let light = light_behind(line, &scene.vertices);
    CampaignCase {
        family,
        scene,
        eps,
        line,
        light,
        dir: None,
    }
}

/// The largest power of two at most a quarter of `size` (so that offsets by it are
/// exact on coordinates of about that size or smaller).
fn leg(size: f64) -> f64 {
    2f64.powi((size.max(f64::MIN_POSITIVE) / 4.0).log2().floor() as i32)
}

fn point_triangle(c: &generators::PointLineCase) -> CampaignCase {
    let h = leg(c.scale);
    let p = c.p;
    let scene = SceneDesc {
        vertices: vec![p, [p[0] + h, p[1], p[2]], [p[0], p[1] + h, p[2]]],
        faces: vec![vec![0, 1, 2]],
    };
    with_line(format!("point_line/{}", c.family), scene, c.eps, &c.line)
}

fn segment_triangle(c: &generators::SegmentLineCase) -> CampaignCase {
    let (a, b) = (v(c.a), v(c.b));
    let e = b - a;
    let axis = DVec3::AXES[e.abs().min_position()];
    let w = e.cross(axis).normalize_or_zero() * 0.5 * e.length();
    let apex = 0.5 * (a + b) + w;
    let scene = SceneDesc {
        vertices: vec![c.a, c.b, apex.to_array()],
        faces: vec![vec![0, 1, 2]],
    };
    with_line(format!("segment_line/{}", c.family), scene, c.eps, &c.line)
}
