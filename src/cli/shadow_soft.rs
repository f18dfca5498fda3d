//! `epsvis shadow SCENE.obj --light area[:X,Y,Z;…] …`: the soft shadows of an area light
//! (report §6.4): the skeleton's umbra and penumbra boundaries (`graph.json`, with the
//! visible fraction at every vertex of the mesh), the scene subdivided along them with
//! each face under `usemtl lit`, `penumbra` or `umbra` and a vertex colour from the
//! visible fraction (`mesh.obj`, `mesh.mtl`), and a picture (`shadows.svg`).

use std::collections::BTreeMap;
use std::path::Path;
use std::time::{Duration, Instant};

use glam::DVec3;

use super::CliError;
use super::emit;
use super::shadow::{Args, LIGHT_OBJECT, LightSpec, add_iedges, bar, picture_of, write_file};
use epsvis::{
    AreaLight, DEFAULT_EPS_FRACTION, FaceId, FilteredKernel, GridHits, IMesh, Scene, Shade, SoftRun,
    VERTEX_SAMPLES_PER_SIDE, audit_soft_shading, check_soft_graph, soft_arc_pieces, soft_shadows, soft_to_json,
    write_mtl, write_obj_coloured,
};

/// The decimals of the visible fractions in `graph.json`.
const FRACTION_DECIMALS: i32 = 6;

/// Runs `shadow` for an area light on the loaded `scene`.
pub fn run(args: &Args, scene: Scene, spec: &LightSpec, start: Instant) -> Result<(), CliError> {
    let (light, scene, removed) = area_light(scene, spec)?;
    if scene.face_count() == 0 {
        return Err(CliError::Invalid(format!(
            "{}: the scene has no faces besides the light",
            args.scene.display()
        )));
    }
    let eps = args.eps.unwrap_or_else(|| scene.default_eps());
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::Invalid(format!("cannot create {}: {e}", args.out.display())))?;
    let k = FilteredKernel::new();
    let t = Instant::now();
    let hits = GridHits::new(&scene, &k, eps);
    hits.prepare_point_lights(light.vertices());
    let imesh = IMesh::build(&scene, eps);
    let setup = t.elapsed();
    let contacts = imesh.segments_by_face();
    let progress = bar();
    let per_side = args.light_samples.unwrap_or(VERTEX_SAMPLES_PER_SIDE);
    let run = soft_shadows(&k, &hits, &light, eps, &contacts, per_side, &progress)
        .map_err(|e| CliError::Invalid(format!("the light cannot be sampled: {e:?}")))?;
    progress.0.finish_and_clear();
    let t = Instant::now();
    write_outputs(&args.out, &scene, &run, &imesh, &contacts)?;
    let output = t.elapsed();
    let violations = check_soft_graph(&scene, &run.graph).len();
    let iedges = imesh.stats().contact_edges_on_faces + imesh.stats().intersection_edges;
    let text = summary(
        args,
        &scene,
        eps,
        &run,
        removed,
        violations,
        iedges,
        [setup, output, start.elapsed()],
    );
    let audit = if args.audit {
        let t = Instant::now();
        let a = audit_soft_shading(&k, &hits, &light, eps, &run)
            .map_err(|e| CliError::Invalid(format!("the light cannot be sampled: {e:?}")))?;
        super::shadow::audit_line(&a, t.elapsed())
    } else {
        String::new()
    };
    emit(&(text + &audit))
}

/// The light of `spec` and the scene it shines on (without the light's object), with
/// the number of faces taken out.
fn area_light(scene: Scene, spec: &LightSpec) -> Result<(AreaLight, Scene, usize), CliError> {
    match spec {
        LightSpec::Area(vertices) => {
            let light = AreaLight::new(vertices.clone())
                .map_err(|e| CliError::Invalid(format!("the area light is not valid: {e}")))?;
            Ok((light, scene, 0))
        }
        _ => {
            let object = AreaLight::from_object(&scene, LIGHT_OBJECT).map_err(|e| {
                CliError::Invalid(format!("--light area takes the scene's object '{LIGHT_OBJECT}': {e}"))
            })?;
            Ok((object.light, object.scene, object.removed.len()))
        }
    }
}

/// The graph as JSON with the i-edges and the visible fraction at every vertex of
/// `mesh.obj`, per face in the file's order.
fn graph_json(run: &SoftRun, imesh: &IMesh) -> String {
    let mut json = soft_to_json(&run.graph);
    add_iedges(&mut json, imesh, run.graph.eps);
    let scale = 10f64.powi(FRACTION_DECIMALS);
    let fractions: Vec<serde_json::Value> = run
        .meshes
        .iter()
        .zip(&run.fractions)
        .map(|(m, f)| {
            let rounded: Vec<f64> = f.iter().map(|x| (x * scale).round() / scale).collect();
            serde_json::json!({ "face": m.face.index(), "fractions": rounded })
        })
        .collect();
    if let Some(map) = json.as_object_mut() {
        map.insert("samples".into(), serde_json::json!(run.samples));
        map.insert("vertex_fractions".into(), serde_json::Value::Array(fractions));
    }
    serde_json::to_string_pretty(&json).unwrap_or_default()
}

fn write_outputs(
    dir: &Path,
    scene: &Scene,
    run: &SoftRun,
    imesh: &IMesh,
    contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>,
) -> Result<(), CliError> {
    write_file(&dir.join("graph.json"), graph_json(run, imesh).as_bytes())?;
    let mut obj = Vec::new();
    write_obj_coloured(&mut obj, &run.meshes, &run.shades, &run.fractions, Some("mesh.mtl"))
        .map_err(|e| CliError::Invalid(format!("cannot write the mesh: {e}")))?;
    write_file(&dir.join("mesh.obj"), &obj)?;
    let mut mtl = Vec::new();
    write_mtl(&mut mtl).map_err(|e| CliError::Invalid(format!("cannot write the materials: {e}")))?;
    write_file(&dir.join("mesh.mtl"), &mtl)?;
    write_file(&dir.join("shadows.svg"), picture(scene, run, contacts).as_bytes())
}

/// The scene from its best side, each triangle shaded lit, penumbra or umbra, the
/// boundaries and contacts drawn over it.
fn picture(scene: &Scene, run: &SoftRun, contacts: &BTreeMap<FaceId, Vec<[DVec3; 2]>>) -> String {
    let pieces = run
        .graph
        .arcs
        .iter()
        .flat_map(|a| soft_arc_pieces(scene, &run.graph, a));
    let boundaries: Vec<[DVec3; 2]> = pieces.map(|p| p.points).collect();
    picture_of(
        scene,
        (&run.meshes, &run.shades),
        &boundaries,
        contacts,
        "epsvis: soft shadows",
    )
}

fn ms(d: Duration) -> String {
    format!("{:.1} ms", d.as_secs_f64() * 1e3)
}

/// Triangles of the meshes per shade: lit, penumbra, umbra.
fn shade_counts(run: &SoftRun) -> [usize; 3] {
    let mut counts = [0; 3];
    for (m, shades) in run.meshes.iter().zip(&run.shades) {
        for &r in &m.triangle_region {
            match shades.get(r as usize) {
                Some(Shade::Lit) => counts[0] += 1,
                Some(Shade::Penumbra) => counts[1] += 1,
                _ => counts[2] += 1,
            }
        }
    }
    counts
}

#[allow(clippy::too_many_arguments)]
fn summary(
    args: &Args,
    scene: &Scene,
    eps: f64,
    run: &SoftRun,
    removed: usize,
    violations: usize,
    iedges: usize,
    [setup, output, total]: [Duration; 3],
) -> String {
    let st = &run.stats;
    let [lit, penumbra, umbra] = shade_counts(run);
    let eps_source = if args.eps.is_some() {
        "--eps".to_owned()
    } else {
        format!("default, {DEFAULT_EPS_FRACTION:e} x diagonal")
    };
    let d = args.out.display();
    let tagged = |b: epsvis::Boundary| run.graph.arcs.iter().filter(|a| a.boundary == Some(b)).count();
    let contact = |b: epsvis::Boundary| run.graph.contacts.iter().filter(|c| c.boundary == Some(b)).count();
    format!(
        "{}: area light of {} vertices ({removed} light face(s) taken out of the scene, {} face(s) supporting it \
         ignored); {} faces, {} edges; eps = {eps:.3e} ({eps_source}). {} VsV/VsEE, {} EsVE and {} pseudo-ESL \
         candidates cast; graph of {} nodes and {} arcs ({} umbra, {} penumbra, {} inner boundaries, {} inside the umbra, \
         {} inside the lit region), {violations} invariant violation(s); {iedges} i-edges of contacts and \
         intersections ({} contact arcs D0 on receivers: {} umbra, {} penumbra boundaries); mesh of {} triangles ({lit} lit, \
         {penumbra} penumbra, {umbra} umbra), {} constraint(s) refused, {} region(s) leaking; {} vertex fraction(s) \
         sampled at {} light samples. Time: setup {}, enumeration {}, casting {}, swaths {}, tagging {}, meshing and \
         shading {}, vertex fractions {}, output {}, total {}. Open {d}/shadows.svg for the picture, {d}/mesh.obj \
         (vertex colours: the visible fraction) for the subdivided scene, {d}/graph.json for the graph.\n",
        args.scene.display(),
        run.graph.light.len(),
        st.support_faces,
        scene.face_count(),
        scene.edge_count(),
        st.vertex_candidates,
        st.edge_vertex_candidates,
        st.pseudo_candidates,
        run.graph.nodes.len(),
        run.graph.arcs.len(),
        tagged(epsvis::Boundary::Umbra),
        tagged(epsvis::Boundary::Penumbra),
        tagged(epsvis::Boundary::Inner),
        tagged(epsvis::Boundary::InUmbra),
        tagged(epsvis::Boundary::InLit),
        run.graph.contacts.len(),
        contact(epsvis::Boundary::Umbra),
        contact(epsvis::Boundary::Penumbra),
        lit + penumbra + umbra,
        run.constraints_refused(),
        run.leaking_regions,
        run.sampled_vertices,
        run.samples,
        ms(setup),
        ms(st.times.enumeration),
        ms(st.times.casting),
        ms(st.times.swaths),
        ms(run.tagging),
        ms(run.meshing),
        ms(run.lighting),
        ms(output),
        ms(total),
    )
}
