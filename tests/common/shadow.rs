//! Shadow scenes of the corpus and the sharp-shadow run the tests share.

use std::collections::BTreeMap;
use std::path::PathBuf;

use epsvis::{FaceId, FilteredKernel, GridHits, IMesh, Light, LoadOptions, Scene, ShadowRun, sharp_shadows};
use glam::DVec3;

/// The point light of the Cornell box for sharp shadows: below the centre of its lamp.
pub const CORNELL_POINT_LIGHT: [f64; 3] = [278.0, 540.0, 279.5];

/// A corpus scene with its light.
pub struct ShadowScene {
    /// Its name (file stem, with its folder).
    pub name: String,
    /// The scene.
    pub scene: Scene,
    /// Its light.
    pub light: Light,
}

pub use epsvis::header_light;

/// Every corpus scene with faces and at most `max_faces` of them, with its light: the
/// header's, the Cornell point light, or a point light above the scene.
pub fn corpus_shadow_scenes(max_faces: usize) -> Vec<ShadowScene> {
    let root = super::corpus_dir();
    let mut files: Vec<PathBuf> = ["shadow", "found", "real"]
        .iter()
        .filter_map(|d| std::fs::read_dir(root.join(d)).ok())
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "obj"))
        .collect();
    files.sort();
    files
        .into_iter()
        .filter_map(|path| {
            let text = std::fs::read_to_string(&path).ok()?;
            let (scene, _) = Scene::parse_obj(&text, &path.to_string_lossy(), &LoadOptions::default()).ok()?;
            if scene.face_count() == 0 || scene.face_count() > max_faces {
                return None;
            }
            let stem = path.file_stem()?.to_string_lossy().into_owned();
            if stem.starts_with("eps-growth-") || stem.starts_with(epsvis::CHECK_PREFIX) {
                // Kept by the ε sweep, which replays its own scenes, and by the
                // campaigns, which the corpus replay runs by their check.
                return None;
            }
            let folder = path.parent()?.file_name()?.to_string_lossy().into_owned();
            let light = header_light(&text).unwrap_or_else(|| default_light(&stem, &scene));
            Some(ShadowScene {
                name: format!("{folder}/{stem}"),
                scene,
                light,
            })
        })
        .collect()
}

fn default_light(stem: &str, scene: &Scene) -> Light {
    if stem == "cornell-box" {
        Light::Point(DVec3::from_array(CORNELL_POINT_LIGHT))
    } else {
        Light::Point(epsvis::light_above(scene))
    }
}

/// The i-edges of each face, as the shadow pipeline takes them.
pub fn contacts(scene: &Scene, eps: f64) -> BTreeMap<FaceId, Vec<[DVec3; 2]>> {
    IMesh::build(scene, eps).segments_by_face()
}

/// The sharp shadows of `light` at `eps`, with the production kernel and the grid.
pub fn run(scene: &Scene, light: Light, eps: f64) -> ShadowRun {
    let k = FilteredKernel::new();
    let hits = GridHits::new(scene, &k, eps);
    sharp_shadows(&k, &hits, light, eps, &contacts(scene, eps), &())
}

/// The ground truth's exclusion rule.
#[allow(unused_imports)]
pub use epsvis::near_feature;
