//! Small scenes and lights of the soft-shadow tests, built from boxes and quads.

use epsvis::{AreaLight, FilteredKernel, GridHits, Scene, SceneObject, SoftGraph, soft_skeleton};
use glam::DVec3;

pub fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// A square light of side `side` at height `y`, centred on the y axis, facing down.
pub fn square_light(side: f64, y: f64) -> AreaLight {
    let h = 0.5 * side;
    AreaLight::new(vec![v(-h, y, -h), v(h, y, -h), v(h, y, h), v(-h, y, h)]).expect("a square light")
}

/// A scene builder: objects of convex faces given by their corner points.
#[derive(Default)]
pub struct Builder {
    vertices: Vec<DVec3>,
    faces: Vec<Vec<u32>>,
    objects: Vec<SceneObject>,
}

impl Builder {
    pub fn object(mut self, name: &str, vertices: &[DVec3], faces: &[Vec<u32>]) -> Builder {
        let base = self.vertices.len() as u32;
        let start = self.faces.len() as u32;
        self.vertices.extend_from_slice(vertices);
        self.faces
            .extend(faces.iter().map(|f| f.iter().map(|i| i + base).collect()));
        self.objects.push(SceneObject {
            name: name.into(),
            faces: start..self.faces.len() as u32,
        });
        self
    }

    pub fn build(self) -> Scene {
        Scene::from_objects(self.vertices, self.faces, self.objects).expect("a valid scene")
    }
}

/// A floor quad at y = 0, facing up.
pub fn floor(half: f64) -> (Vec<DVec3>, Vec<Vec<u32>>) {
    let h = half;
    (
        vec![v(-h, 0., -h), v(-h, 0., h), v(h, 0., h), v(h, 0., -h)],
        vec![vec![0, 1, 2, 3]],
    )
}

/// A box of half-size `h` centred at `c`, turned by `turn` radians about the y axis,
/// faces outwards.
pub fn turned_box(c: DVec3, h: DVec3, turn: f64) -> (Vec<DVec3>, Vec<Vec<u32>>) {
    let (s, co) = turn.sin_cos();
    let rot = |p: DVec3| v(co * p.x + s * p.z, p.y, -s * p.x + co * p.z);
    let mut vs = Vec::new();
    for i in 0..8 {
        let sx = if i & 1 == 0 { -1.0 } else { 1.0 };
        let sy = if i & 2 == 0 { -1.0 } else { 1.0 };
        let sz = if i & 4 == 0 { -1.0 } else { 1.0 };
        vs.push(c + rot(v(sx * h.x, sy * h.y, sz * h.z)));
    }
    let faces = vec![
        vec![0, 4, 6, 2], // -x
        vec![1, 3, 7, 5], // +x
        vec![0, 1, 5, 4], // -y
        vec![2, 6, 7, 3], // +y
        vec![0, 2, 3, 1], // -z
        vec![4, 5, 7, 6], // +z
    ];
    (vs, faces)
}

pub fn skeleton(scene: &Scene, light: &AreaLight) -> (SoftGraph, epsvis::SoftStats) {
    let k = FilteredKernel::new();
    let eps = scene.default_eps();
    let hits = GridHits::new(scene, &k, eps);
    soft_skeleton(&k, &hits, light, eps, &())
}

pub fn print_kinds(g: &SoftGraph) {
    let mut nodes = std::collections::BTreeMap::new();
    for n in &g.nodes {
        *nodes.entry(format!("{:?}", n.kind)).or_insert(0) += 1;
    }
    let mut arcs = std::collections::BTreeMap::new();
    for a in &g.arcs {
        *arcs.entry(format!("{:?} {:?}", a.kind, a.discontinuity)).or_insert(0) += 1;
    }
    println!("nodes {nodes:?}\narcs {arcs:?}");
}

/// Two thin bars crossing at different heights under the light: the shadow of the
/// upper bar's edges crosses the lower bar's edges, and as the light point slides
/// along a light edge the line through both edges sweeps a quadric (EsEE, §6.4).
pub fn crossing_bars() -> Scene {
    let (av, af) = turned_box(v(0.0, 2.0, 0.0), v(1.2, 0.05, 0.08), 0.2);
    let (bv, bf) = turned_box(v(0.1, 1.0, 0.05), v(0.08, 0.05, 1.2), -0.15);
    let (fv, ff) = floor(8.0);
    Builder::default()
        .object("upper", &av, &af)
        .object("lower", &bv, &bf)
        .object("floor", &fv, &ff)
        .build()
}

/// Three thin bars crossing above one another in three directions: for some points
/// of the light edges, the lines through two bars' edges meet the third bar's edge
/// (EsEEE, §6.4: the hourglass of the light edge and an edge, E4 through the four).
pub fn three_bars() -> Scene {
    let (av, af) = turned_box(v(0.0, 2.2, 0.0), v(0.04, 0.03, 1.5), 0.0);
    let (bv, bf) = turned_box(v(0.0, 1.6, 0.0), v(0.04, 0.03, 1.5), 1.0);
    let (cv, cf) = turned_box(v(0.0, 1.0, 0.0), v(0.04, 0.03, 1.5), 2.0);
    let (fv, ff) = floor(8.0);
    Builder::default()
        .object("a", &av, &af)
        .object("b", &bv, &bf)
        .object("c", &cv, &cf)
        .object("floor", &fv, &ff)
        .build()
}
