//! `epsvis shadow SCENE.obj --light point:X,Y,Z | dir:X,Y,Z | area[:X,Y,Z;X,Y,Z;…]
//! [--eps E] [--audit] --out DIR`: the sharp shadows of a point or directional light (report
//! §6.3), or the soft shadows of an area light (§6.4, in [`super::shadow_soft`]): the
//! graph (`graph.json`), the scene subdivided along the shadow boundaries (`mesh.obj`,
//! with `mesh.mtl`) and a picture (`shadows.svg`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use glam::DVec3;
use indicatif::{ProgressBar, ProgressStyle};

use super::{CliError, emit, positive_number};
use epsvis::{
    DEFAULT_EPS_FRACTION, FaceId, FilteredKernel, GridHits, IMesh, Light, LoadOptions, Progress, Scene, Shade,
    ShadingAudit, ShadowRun, Stroke, View, arc_pieces, audit_shading, check_graph, element_name, render_svg,
    rounded_point, sharp_shadows, to_json, write_mtl, write_obj,
};

/// The options of `shadow`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene (Wavefront OBJ).
    pub scene: PathBuf,
    /// The light: `point:X,Y,Z` (a point light), `dir:X,Y,Z` (a directional light
    /// whose rays travel along X,Y,Z), `area:X,Y,Z;X,Y,Z;…` (a convex polygon light
    /// emitting on the side its vertex order turns counter-clockwise around) or `area`
    /// (the scene's object named `light`, which is then not an occluder).
    #[arg(long, value_parser = parse_light, allow_hyphen_values = true)]
    pub light: LightSpec,
    /// ε, in scene units [default: DEFAULT_EPS_FRACTION (1e-5) × the bounding-box diagonal].
    #[arg(long, value_name = "E", value_parser = positive_number, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// The output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Area lights: the light is sampled at N² points per triangle of its fan for the
    /// visible fraction at the vertices in the penumbra [default:
    /// VERTEX_SAMPLES_PER_SIDE (4)].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=64))]
    pub light_samples: Option<u32>,
    /// Shade every triangle of the output from its incenter and report those shaded
    /// against their region (a check of the boundaries' gaps that the shading's probes
    /// missed; one cast per triangle, for an area light one shading).
    #[arg(long)]
    pub audit: bool,
}

/// The light of `--light`.
#[derive(Clone, Debug, PartialEq)]
pub enum LightSpec {
    /// A point or directional light (sharp shadows).
    Sharp(Light),
    /// An area light given by its vertices (soft shadows).
    Area(Vec<DVec3>),
    /// The area light of the scene's object named `light`.
    AreaObject,
}

/// The object name `--light area` takes the light from.
pub const LIGHT_OBJECT: &str = "light";

/// Parses `point:X,Y,Z`, `dir:X,Y,Z`, `area:X,Y,Z;X,Y,Z;…` or `area`.
pub fn parse_light(text: &str) -> Result<LightSpec, String> {
    if text == "area" {
        return Ok(LightSpec::AreaObject);
    }
    let (kind, rest) = text.split_once(':').ok_or_else(|| {
        format!("'{text}' is not a light: expected point:X,Y,Z, dir:X,Y,Z, area:X,Y,Z;X,Y,Z;... or area")
    })?;
    match kind {
        "point" => Ok(LightSpec::Sharp(Light::Point(point3(rest)?))),
        "dir" => match point3(rest)? {
            p if p != DVec3::ZERO => Ok(LightSpec::Sharp(Light::Directional(p))),
            _ => Err("a directional light needs a non-zero direction".into()),
        },
        "area" => {
            let vertices = rest.split(';').map(point3).collect::<Result<Vec<_>, _>>()?;
            if vertices.len() < 3 {
                return Err(format!(
                    "an area light needs at least 3 vertices X,Y,Z;X,Y,Z;X,Y,Z, got {}",
                    vertices.len()
                ));
            }
            Ok(LightSpec::Area(vertices))
        }
        _ => Err(format!("unknown light kind '{kind}': expected point, dir or area")),
    }
}

/// Parses `X,Y,Z` (three finite numbers).
fn point3(text: &str) -> Result<DVec3, String> {
    let values: Result<Vec<f64>, _> = text.split(',').map(|c| c.trim().parse::<f64>()).collect();
    match values {
        Ok(v) if v.len() == 3 && v.iter().all(|x| x.is_finite()) => Ok(DVec3::new(v[0], v[1], v[2])),
        _ => Err(format!("'{text}' is not three finite numbers X,Y,Z")),
    }
}

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub(super) struct Bar(pub(super) ProgressBar);

impl Progress for Bar {
    fn phase(&self, name: &'static str, total: u64) {
        self.0.set_length(total);
        self.0.set_position(0);
        self.0.set_message(name);
    }
    fn tick(&self, n: u64) {
        self.0.inc(n);
    }
}

pub(super) fn bar() -> Bar {
    let pb = ProgressBar::new(0);
    if let Ok(style) = ProgressStyle::with_template("{msg:>9} [{bar:40}] {pos}/{len} {per_sec}") {
        pb.set_style(style.progress_chars("=> "));
    }
    Bar(pb)
}

/// Runs `shadow`.
pub fn run(args: &Args) -> Result<(), CliError> {
    let start = Instant::now();
    let (scene, _load) = Scene::load_obj(&args.scene, &LoadOptions::default())?;
    if scene.face_count() == 0 {
        return Err(CliError::Invalid(format!(
            "{}: the scene has no faces",
            args.scene.display()
        )));
    }
    let light = match &args.light {
        LightSpec::Sharp(light) => *light,
        spec => return super::shadow_soft::run(args, scene, spec, start),
    };
    if let Light::Point(p) = light {
        check_point_light(&scene, p)?;
    }
    let eps = args.eps.unwrap_or_else(|| scene.default_eps());
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::Invalid(format!("cannot create {}: {e}", args.out.display())))?;
    let k = FilteredKernel::new();
    let t = Instant::now();
    let hits = GridHits::new(&scene, &k, eps);
    if let Light::Point(l) = light {
        hits.prepare_point_light(l);
    }
    let imesh = IMesh::build(&scene, eps);
    let setup = t.elapsed();
    let contacts = imesh.segments_by_face();
    let progress = bar();
    let run = sharp_shadows(&k, &hits, light, eps, &contacts, &progress);
    progress.0.finish_and_clear();
    let t = Instant::now();
    write_outputs(&args.out, &scene, &run, &imesh, &contacts)?;
    let output = t.elapsed();
    let violations = check_graph(&scene, &run.graph).len();
    let audit = args.audit.then(|| audit_text(&k, &hits, light, eps, &run));
    let times = Times {
        setup,
        output,
        total: start.elapsed(),
    };
    let text = summary(
        args,
        &scene,
        eps,
        &run,
        violations,
        imesh.stats().contact_edges_on_faces + imesh.stats().intersection_edges,
        times,
    );
    emit(&(text + &audit.unwrap_or_default()))
}

/// The line of `--audit` ([`audit_shading`]).
fn audit_text(
    k: &FilteredKernel,
    hits: &GridHits<'_, FilteredKernel>,
    light: Light,
    eps: f64,
    run: &ShadowRun,
) -> String {
    let t = Instant::now();
    let a = audit_shading(k, hits, light, eps, run);
    audit_line(&a, t.elapsed())
}

/// The summary's line for the audit `a`, which took `took`.
pub(super) fn audit_line(a: &ShadingAudit, took: Duration) -> String {
    format!(
        "Audit: {} of {} triangles have a clear shade of their own; {} of those ({:.4}% of their area), in {} region(s), \
         are shaded against it; {} ms.\n",
        a.clear,
        a.triangles,
        a.misshaded,
        100.0 * a.misshaded_fraction(),
        a.regions,
        took.as_millis()
    )
}

pub(super) fn check_point_light(scene: &Scene, p: DVec3) -> Result<(), CliError> {
    let (lo, hi) = scene.bbox();
    let far = 1e6 * scene.diagonal().max(lo.abs().max(hi.abs()).max_element()).max(1.0);
    if (p - 0.5 * (lo + hi)).length() > far {
        return Err(CliError::Invalid(format!(
            "the point light {p} is too far from the scene (over 1e6 scene sizes): use dir:X,Y,Z for a directional light"
        )));
    }
    Ok(())
}

pub(super) fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, bytes)
        .and_then(|()| std::fs::rename(&tmp, path))
        .map_err(|e| CliError::Invalid(format!("cannot write {}: {e}", path.display())))
}

/// The graph as JSON, with the i-edges of contacts and intersections (§6.2, the D0
/// discontinuities) beside it.
fn graph_json(run: &ShadowRun, imesh: &IMesh) -> String {
    let mut json = to_json(&run.graph);
    add_iedges(&mut json, imesh, run.graph.eps);
    serde_json::to_string_pretty(&json).unwrap_or_default()
}

/// Adds the i-edges of `imesh` to the graph's JSON, under `i_edges`.
pub(super) fn add_iedges(json: &mut serde_json::Value, imesh: &IMesh, eps: f64) {
    let iedges: Vec<serde_json::Value> = imesh
        .edges()
        .iter()
        .map(|e| {
            serde_json::json!({
                "kind": format!("{:?}", e.kind),
                "elements": e.elements.map(element_name),
                "points": e.points.map(|p| rounded_point(p, eps)),
            })
        })
        .collect();
    if let Some(map) = json.as_object_mut() {
        map.insert("i_edges".into(), serde_json::Value::Array(iedges));
    }
}

fn write_outputs(
    dir: &Path,
    scene: &Scene,
    run: &ShadowRun,
    imesh: &IMesh,
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
) -> Result<(), CliError> {
    let json = graph_json(run, imesh);
    write_file(&dir.join("graph.json"), json.as_bytes())?;
    let mut obj = b"mtllib mesh.mtl\n".to_vec();
    write_obj(&mut obj, &run.meshes, &run.shades)
        .map_err(|e| CliError::Invalid(format!("cannot write the mesh: {e}")))?;
    write_file(&dir.join("mesh.obj"), &obj)?;
    let mut mtl = Vec::new();
    write_mtl(&mut mtl).map_err(|e| CliError::Invalid(format!("cannot write the materials: {e}")))?;
    write_file(&dir.join("mesh.mtl"), &mtl)?;
    let svg = picture(scene, run, contacts);
    write_file(&dir.join("shadows.svg"), svg.as_bytes())
}

/// The scene from the light's side, each triangle shaded, the shadow boundaries and
/// contacts drawn over it.
fn picture(scene: &Scene, run: &ShadowRun, contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>) -> String {
    let pieces = run.graph.arcs.iter().flat_map(|a| arc_pieces(scene, &run.graph, a));
    let boundaries: Vec<[DVec3; 2]> = pieces.map(|p| p.points).collect();
    picture_of(
        scene,
        (&run.meshes, &run.shades),
        &boundaries,
        contacts,
        "epsvis: sharp shadows",
    )
}

/// The shaded meshes from the best of [`VIEW_AZIMUTHS`] views, back faces culled, with
/// the boundaries and the contacts drawn over them.
pub(super) fn picture_of(
    scene: &Scene,
    (meshes, shades): (&[epsvis::FaceMesh], &[Vec<Shade>]),
    boundaries: &[[DVec3; 2]],
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
    title: &str,
) -> String {
    let mut triangles = Vec::new();
    for (m, shades) in meshes.iter().zip(shades) {
        for (t, &r) in m.triangles.iter().zip(&m.triangle_region) {
            let shade = shades.get(r as usize).copied().unwrap_or(Shade::Umbra);
            triangles.push((t.map(|i| m.vertices[i as usize]), shade));
        }
    }
    let mut lines: Vec<([DVec3; 2], Stroke)> = boundaries.iter().map(|&s| (s, Stroke::ShadowBoundary)).collect();
    lines.extend(contacts.values().flatten().map(|s| (*s, Stroke::Contact)));
    let (lo, hi) = scene.bbox();
    let view = best_view(lo, hi, &triangles);
    let facing: Vec<([DVec3; 3], Shade)> = triangles.into_iter().filter(|(t, _)| faces_eye(t, view.eye)).collect();
    render_svg(&view, &facing, &lines, title)
}

/// The candidate views of [`best_view`]: this many azimuths around the scene...
const VIEW_AZIMUTHS: usize = 8;

/// ... at this elevation (degrees).
const VIEW_ELEVATION: f64 = 35.0;

/// In the choice of the view, a lit triangle counts this much of its area, an umbra one
/// all of it: the picture is about the shadows.
const LIT_WEIGHT: f64 = 0.5;

/// Whether the triangle's front (its vertex order) faces the eye; the picture culls back
/// faces, so that one-sided walls (the Cornell box) do not hide what they enclose.
fn faces_eye(t: &[DVec3; 3], eye: DVec3) -> bool {
    let n = (t[1] - t[0]).cross(t[2] - t[0]);
    n.dot(eye - (t[0] + t[1] + t[2]) / 3.0) > 0.0
}

/// The view, among [`VIEW_AZIMUTHS`] around the scene, that sees the most shaded area
/// from the front (umbra counted fully, lit by [`LIT_WEIGHT`]); the first on ties.
fn best_view(lo: DVec3, hi: DVec3, triangles: &[([DVec3; 3], Shade)]) -> View {
    let score = |v: &View| {
        triangles
            .iter()
            .filter(|(t, _)| faces_eye(t, v.eye))
            .map(|(t, s)| {
                let area = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).length();
                if *s == Shade::Lit { LIT_WEIGHT * area } else { area }
            })
            .sum::<f64>()
    };
    let mut best: Option<(f64, View)> = None;
    for i in 0..VIEW_AZIMUTHS {
        let azimuth = std::f64::consts::TAU * (i as f64 + 0.5) / VIEW_AZIMUTHS as f64;
        let v = View::orbit(lo, hi, azimuth, VIEW_ELEVATION.to_radians());
        let s = score(&v);
        if best.as_ref().is_none_or(|(b, _)| s > *b) {
            best = Some((s, v));
        }
    }
    best.map_or_else(|| View::looking_at_scene(lo, hi, None), |(_, v)| v)
}

/// Wall-clock times outside the pipeline's phases.
struct Times {
    setup: Duration,
    output: Duration,
    total: Duration,
}

fn ms(d: Duration) -> String {
    format!("{:.1} ms", d.as_secs_f64() * 1e3)
}

fn summary(
    args: &Args,
    scene: &Scene,
    eps: f64,
    run: &ShadowRun,
    violations: usize,
    iedges: usize,
    t: Times,
) -> String {
    let st = &run.stats;
    let mut lit = 0;
    let mut umbra = 0;
    for (m, shades) in run.meshes.iter().zip(&run.shades) {
        for &r in &m.triangle_region {
            match shades.get(r as usize) {
                Some(Shade::Lit) => lit += 1,
                _ => umbra += 1,
            }
        }
    }
    let eps_source = if args.eps.is_some() {
        "--eps".to_owned()
    } else {
        format!("default, {DEFAULT_EPS_FRACTION:e} x diagonal")
    };
    let d = args.out.display();
    let support = match st.support_faces {
        0 => String::new(),
        n => format!(" The light lies within eps of {n} face(s), which do not occlude it."),
    };
    format!(
        "{}: {} faces, {} edges; eps = {eps:.3e} ({eps_source}).{support} {} silhouette edges, {} SV and {} SEE candidates cast; \
         graph of {} nodes ({} crossing a receiver edge, {} swath events, {} joined to the boundary they end on) and {} arcs, {} invariant violation(s); {} i-edges of contacts \
         and intersections; mesh of {} triangles ({lit} lit, {umbra} umbra), {} constraint(s) refused by the \
         triangulation, {} region(s) leaking through a gap in their boundary. Time: setup {}, enumeration {}, casting {}, swaths {}, meshing and shading {}, output {}, \
         total {}. Open {d}/shadows.svg for the picture, {d}/mesh.obj (MeshLab, Blender) for the subdivided scene, \
         {d}/graph.json for the graph.\n",
        args.scene.display(),
        scene.face_count(),
        scene.edge_count(),
        st.silhouette_edges,
        st.vertex_candidates,
        st.edge_pair_candidates,
        run.graph.nodes.len(),
        st.crossing,
        st.events,
        st.event_joins,
        st.arcs,
        violations,
        iedges,
        lit + umbra,
        run.constraints_refused(),
        run.leaking_regions,
        ms(t.setup),
        ms(st.times.enumeration),
        ms(st.times.casting),
        ms(st.times.swaths),
        ms(run.meshing),
        ms(t.output),
        ms(t.total),
    )
}
