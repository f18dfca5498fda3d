//! The composite ε-predicates (definitions 9, 12 and 13: face hit, vertex
//! block/generate, multiface block/generate) agree with the oracle's independent exact
//! implementation on generated degenerate cases, except where an elementary distance
//! lies within η·ε of ε: there both answers are admissible (the η contract), and the
//! case is counted as such, not judged.

use epsvis::predicates::{FaceHit, face_hit_points};
use epsvis::{FilteredKernel, Scene};
use epsvis_generators as generators;
use epsvis_oracle as oracle;
use glam::DVec3;

mod common;
use common::{Case, ambiguous, sample, v, write_case};

fn same_hit(a: FaceHit, b: oracle::FaceHit) -> bool {
    format!("{a:?}") == format!("{b:?}")
}

struct Tally {
    name: &'static str,
    judged: usize,
    admissible: usize,
    failures: Vec<String>,
}

impl Tally {
    fn new(name: &'static str) -> Tally {
        Tally {
            name,
            judged: 0,
            admissible: 0,
            failures: Vec::new(),
        }
    }
    fn finish(self, min: usize) {
        println!(
            "{}: {} judged, {} within η·ε of ε (both answers admissible), {} disagreements",
            self.name,
            self.judged,
            self.admissible,
            self.failures.len()
        );
        assert!(self.judged >= min, "{}: only {} judged cases", self.name, self.judged);
        assert!(self.failures.is_empty(), "{}:\n{}", self.name, self.failures.join("\n"));
    }
}

fn save(check: &str, c: &generators::SceneLineCase, engine: String, exact: String) -> String {
    let case = Case {
        check,
        family: c.family,
        eps: c.eps,
        line: Some((c.line.origin, c.line.through)),
        vertices: &c.scene.vertices,
        faces: &c.scene.faces,
        engine,
        oracle: exact,
        extra: Vec::new(),
    };
    match write_case(&case) {
        Ok(p) => format!(
            "{}: {} (engine {} oracle {})",
            c.family,
            p.display(),
            case.engine,
            case.oracle
        ),
        Err(e) => format!("{}: could not write the case: {e}", c.family),
    }
}

#[test]
fn face_hit_agrees_with_the_oracle() {
    let k = FilteredKernel::new();
    let mut tally = Tally::new("face hit");
    for c in sample(generators::face_line_case(), 30_000, 11) {
        let ol = common::oline(&c.line);
        let Ok(want) = oracle::face_hit(&c.face, ol, c.eps) else {
            continue;
        };
        let poly: Vec<DVec3> = c.face.iter().map(|&p| v(p)).collect();
        let got = face_hit_points(&k, &poly, common::line(&c.line), c.eps);
        if same_hit(got, want) {
            tally.judged += 1;
        } else if ambiguous(std::slice::from_ref(&c.face), ol, c.eps) {
            tally.admissible += 1;
        } else {
            tally.judged += 1;
            let faces = vec![(0..c.face.len() as u32).collect()];
            let sc = generators::SceneLineCase {
                scene: generators::SceneDesc {
                    vertices: c.face.clone(),
                    faces,
                },
                line: c.line.clone(),
                eps: c.eps,
                scale: c.scale,
                family: c.family,
            };
            tally
                .failures
                .push(save("face_hit", &sc, format!("{got:?}"), format!("{want:?}")));
        }
    }
    tally.finish(20_000);
}

#[test]
fn scene_predicates_agree_with_the_oracle() {
    let mut tally = Tally::new("scene predicates (face hit, vertex and multiface block/generate)");
    for c in sample(generators::scene_line_case(), 6_000, 12) {
        let verts: Vec<DVec3> = c.scene.vertices.iter().map(|&p| v(p)).collect();
        let Ok(scene) = Scene::from_faces(verts, c.scene.faces.clone()) else {
            continue;
        };
        let mesh = oracle::Mesh {
            vertices: c.scene.vertices.clone(),
            faces: c.scene.faces.clone(),
        };
        let out = common::check_scene_line(&scene, &mesh, common::line(&c.line), c.eps, None);
        tally.judged += out.judged;
        tally.admissible += out.admissible;
        for (what, got, want) in out.failures {
            tally.failures.push(save(&what.replace(' ', "-"), &c, got, want));
        }
    }
    tally.finish(40_000);
}
