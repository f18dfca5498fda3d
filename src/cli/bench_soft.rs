//! `epsvis bench soft SCENE.obj [--floor] [--audit]`: the soft-shadow pipeline (report §6.4)
//! timed per phase on one and two threads, lit by the scene's object `light` when it
//! has one (the Cornell box's lamp), else by a square area light above the scene.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use super::bench_shadow::FLOOR_MARGIN_DIAGONALS;
use super::{CliError, emit, positive_number};
use epsvis::{
    AreaLight, FilteredKernel, GridHits, IMesh, LoadOptions, SQUARE_LIGHT_SIDE_DIAGONALS, Scene,
    VERTEX_SAMPLES_PER_SIDE, audit_soft_shading, check_soft_graph, soft_shadows, square_light_above, with_floor,
};

/// The options of `bench soft`.
#[derive(Debug, clap::Args)]
pub struct SoftArgs {
    /// The scene (Wavefront OBJ).
    pub scene: PathBuf,
    /// Stand the scene on a floor quad touching its lowest point.
    #[arg(long)]
    pub floor: bool,
    /// ε, in scene units [default: 1e-5 × the bounding-box diagonal].
    #[arg(long, value_name = "E", value_parser = positive_number, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// The side of the square light, in scene diagonals, when the scene has no `light`
    /// object [default: SQUARE_LIGHT_SIDE_DIAGONALS (0.1)].
    #[arg(long, value_name = "F", value_parser = positive_number)]
    pub light_side: Option<f64>,
    /// Runs per configuration; the fastest is reported.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub repeat: usize,
    /// Cast every line through the grid, without the light buffers of the light's
    /// vertices.
    #[arg(long)]
    pub grid_only: bool,
    /// After the first two-thread run, shade every output triangle from its incenter
    /// and report those shaded against their region (as `shadow --audit`; not timed).
    #[arg(long)]
    pub audit: bool,
}

/// Times and counts of one run.
struct Timing {
    setup: Duration,
    phases: [Duration; 6],
    total: Duration,
    counts: [usize; 6],
    /// The audit's line, when asked for.
    audit: Option<String>,
}

fn time_run(
    scene: &Scene,
    light: &AreaLight,
    eps: f64,
    (threads, grid_only, audit): (usize, bool, bool),
) -> Result<Timing, CliError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| CliError::Invalid(format!("cannot start {threads} threads: {e}")))?;
    pool.install(|| {
        let start = Instant::now();
        let k = FilteredKernel::new();
        let hits = GridHits::new(scene, &k, eps);
        let hits = if grid_only { hits.grid_only() } else { hits };
        hits.prepare_point_lights(light.vertices());
        let contacts = IMesh::build(scene, eps).segments_by_face();
        let setup = start.elapsed();
        let run = soft_shadows(&k, &hits, light, eps, &contacts, VERTEX_SAMPLES_PER_SIDE, &())
            .map_err(|e| CliError::Invalid(format!("the light cannot be sampled: {e:?}")))?;
        let total = start.elapsed();
        let audit = if audit {
            let t = Instant::now();
            let a = audit_soft_shading(&k, &hits, light, eps, &run)
                .map_err(|e| CliError::Invalid(format!("the light cannot be sampled: {e:?}")))?;
            Some(super::shadow::audit_line(&a, t.elapsed()))
        } else {
            None
        };
        let t = run.stats.times;
        Ok(Timing {
            setup,
            phases: [
                t.enumeration,
                t.casting,
                t.swaths,
                run.tagging,
                run.meshing,
                run.lighting,
            ],
            total,
            counts: [
                run.graph.nodes.len(),
                run.graph.arcs.len(),
                check_soft_graph(scene, &run.graph).len(),
                run.leaking_regions,
                run.sampled_vertices,
                run.trace_points_added,
            ],
            audit,
        })
    })
}

fn row(out: &mut String, threads: usize, t: &Timing) {
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let [e, c, s, tag, m, l] = t.phases.map(ms);
    let [nodes, arcs, violations, leaking, sampled, traced] = t.counts;
    let _ = writeln!(
        out,
        "soft shadows  threads {threads}  setup {:8.1} ms  enumeration {e:8.1} ms  casting {c:8.1} ms  swaths {s:8.1} ms  \
         tagging {tag:8.1} ms  meshing and shading {m:8.1} ms  vertex fractions {l:8.1} ms  total {:8.1} ms  \
         nodes {nodes} arcs {arcs} invariant violations {violations} leaking regions {leaking} sampled vertices {sampled} \
         trace points added {traced}",
        ms(t.setup),
        ms(t.total),
    );
}

/// The scene's `light` object with the rest of the scene, or a square light above it.
fn light_and_scene(scene: Scene, side: f64) -> Result<(AreaLight, Scene, String), CliError> {
    if let Ok(object) = AreaLight::from_object(&scene, "light") {
        return Ok((object.light, object.scene, "its own light object".into()));
    }
    let light = square_light_above(&scene, side)
        .map_err(|e| CliError::Invalid(format!("no square light above the scene: {e}")))?;
    Ok((
        light,
        scene,
        format!("a square light of side {side} diagonals above it"),
    ))
}

/// Runs `bench soft`.
pub fn run(args: &SoftArgs) -> Result<(), CliError> {
    let (mut scene, _) = Scene::load_obj(&args.scene, &LoadOptions::default())?;
    if args.floor {
        scene = with_floor(&scene, FLOOR_MARGIN_DIAGONALS)?;
    }
    let side = args.light_side.unwrap_or(SQUARE_LIGHT_SIDE_DIAGONALS);
    let (light, scene, what) = light_and_scene(scene, side)?;
    let eps = args.eps.unwrap_or_else(|| scene.default_eps());
    let mut out = format!(
        "{}{}: {} faces, eps {eps:.3e}, lit by {what}; {} light samples per vertex fraction; {}; the fastest of {} run(s)\n",
        args.scene.display(),
        if args.floor { " on a floor" } else { "" },
        scene.face_count(),
        (light.len() - 2) * (VERTEX_SAMPLES_PER_SIDE * VERTEX_SAMPLES_PER_SIDE) as usize,
        if args.grid_only {
            "every line cast through the grid"
        } else {
            "the lines from the light's vertices cast through their light buffers (built in setup)"
        },
        args.repeat.max(1)
    );
    let mut audit = None;
    for threads in [1, 2] {
        let mut best: Option<Timing> = None;
        for i in 0..args.repeat.max(1) {
            let mut t = time_run(
                &scene,
                &light,
                eps,
                (threads, args.grid_only, args.audit && threads == 2 && i == 0),
            )?;
            audit = audit.or(t.audit.take());
            if best.as_ref().is_none_or(|b| t.total < b.total) {
                best = Some(t);
            }
        }
        if let Some(t) = best {
            row(&mut out, threads, &t);
        }
    }
    emit(&(out + audit.as_deref().unwrap_or("")))
}
