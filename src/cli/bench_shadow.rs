//! `epsvis bench shadow [SCENE.obj] [--floor] [--scaling]`: the sharp-shadow pipeline
//! (report §6.3, fig. 6.4) timed per phase on one and two threads; with `--scaling`,
//! over the spheres-over-a-floor family from 1k to 100k triangles, with the exponent
//! of time against triangle count.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use super::{CliError, emit, positive_number};
use epsvis::{
    FilteredKernel, GridHits, IMesh, Light, LoadOptions, Scene, ShadingAudit, audit_shading, check_graph, light_above,
    sharp_shadows, spheres_over_floor, with_floor,
};

/// The floor added by `--floor` extends this many scene diagonals around the scene.
pub(super) const FLOOR_MARGIN_DIAGONALS: f64 = 0.5;

/// The triangle counts of the scaling study.
const SCALING_SIZES: [usize; 5] = [1_000, 3_000, 10_000, 30_000, 100_000];

/// The options of `bench shadow`.
#[derive(Debug, clap::Args)]
pub struct ShadowArgs {
    /// The scene (Wavefront OBJ); not needed with `--scaling`.
    pub scene: Option<PathBuf>,
    /// Stand the scene on a floor quad touching its lowest point.
    #[arg(long)]
    pub floor: bool,
    /// Run the scaling study instead (spheres over a floor, 1k to 100k triangles).
    #[arg(long)]
    pub scaling: bool,
    /// ε, in scene units [default: 1e-5 × the bounding-box diagonal].
    #[arg(long, value_name = "E", value_parser = positive_number, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// Runs per configuration; the one with the fastest graph is reported (the machine
    /// may be shared: the fastest run is the least disturbed one).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_REPEAT)]
    pub repeat: usize,
    /// Cast every line through the grid, without the point light's light buffer.
    #[arg(long)]
    pub grid_only: bool,
    /// Audit each run's shading (every output triangle cast from its incenter, as
    /// `shadow --audit`), after its times are taken.
    #[arg(long)]
    pub audit: bool,
}

/// The default of `--repeat`.
const DEFAULT_REPEAT: usize = 3;

/// The run with the fastest graph among `repeat` runs.
fn best_run(scene: &Scene, light: Light, eps: f64, threads: usize, args: &ShadowArgs) -> Result<Timing, CliError> {
    let mut best: Option<Timing> = None;
    for _ in 0..args.repeat.max(1) {
        let t = time_run(scene, light, eps, threads, (args.grid_only, args.audit))?;
        let graph = |t: &Timing| t.enumeration + t.casting + t.swaths;
        if best.as_ref().is_none_or(|b| graph(&t) < graph(b)) {
            best = Some(t);
        }
    }
    best.ok_or_else(|| CliError::Invalid("no run".into()))
}

/// Times of one run.
struct Timing {
    setup: Duration,
    enumeration: Duration,
    casting: Duration,
    swaths: Duration,
    meshing: Duration,
    total: Duration,
    nodes: usize,
    arcs: usize,
    violations: usize,
    leaking: usize,
    /// The audit of the shading, with `--audit`.
    audit: Option<ShadingAudit>,
}

fn time_run(
    scene: &Scene,
    light: Light,
    eps: f64,
    threads: usize,
    (grid_only, audit): (bool, bool),
) -> Result<Timing, CliError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| CliError::Invalid(format!("cannot start {threads} threads: {e}")))?;
    Ok(pool.install(|| {
        let start = Instant::now();
        let k = FilteredKernel::new();
        let hits = GridHits::new(scene, &k, eps);
        let hits = if grid_only { hits.grid_only() } else { hits };
        if let Light::Point(l) = light {
            hits.prepare_point_light(l);
        }
        let imesh = IMesh::build(scene, eps);
        let contacts = imesh.segments_by_face();
        let setup = start.elapsed();
        let run = sharp_shadows(&k, &hits, light, eps, &contacts, &());
        let total = start.elapsed();
        Timing {
            setup,
            enumeration: run.stats.times.enumeration,
            casting: run.stats.times.casting,
            swaths: run.stats.times.swaths,
            meshing: run.meshing,
            total,
            nodes: run.graph.nodes.len(),
            arcs: run.graph.arcs.len(),
            violations: check_graph(scene, &run.graph).len(),
            leaking: run.leaking_regions,
            audit: audit.then(|| audit_shading(&k, &hits, light, eps, &run)),
        }
    }))
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn row(out: &mut String, label: &str, threads: usize, t: &Timing) {
    let graph = t.enumeration + t.casting + t.swaths;
    let _ = writeln!(
        out,
        "{label:24} threads {threads}  setup {:8.1} ms  enumeration {:8.1} ms  casting {:8.1} ms  swaths {:8.1} ms  \
         graph {:8.1} ms  meshing {:8.1} ms  total {:8.1} ms  nodes {} arcs {} invariant violations {} \
         leaking regions {}",
        ms(t.setup),
        ms(t.enumeration),
        ms(t.casting),
        ms(t.swaths),
        ms(graph),
        ms(t.meshing),
        ms(t.total),
        t.nodes,
        t.arcs,
        t.violations,
        t.leaking
    );
    if let Some(a) = &t.audit {
        let _ = writeln!(
            out,
            "{:24} audit: {} of {} clear triangles ({:.5}% of their area) in {} region(s) shaded against their own cast",
            "",
            a.misshaded,
            a.clear,
            100.0 * a.misshaded_fraction(),
            a.regions
        );
    }
}

/// Runs `bench shadow`.
pub fn run(args: &ShadowArgs) -> Result<(), CliError> {
    if args.scaling {
        return scaling(args);
    }
    let path = args
        .scene
        .as_ref()
        .ok_or_else(|| CliError::Invalid("bench shadow needs a SCENE.obj (or --scaling)".into()))?;
    let (mut scene, _) = Scene::load_obj(path, &LoadOptions::default())?;
    if args.floor {
        scene = with_floor(&scene, FLOOR_MARGIN_DIAGONALS)?;
    }
    let eps = args.eps.unwrap_or_else(|| scene.default_eps());
    let light = Light::Point(light_above(&scene));
    let mut out = format!(
        "{}{}: {} faces, eps {eps:.3e}, point light above at {}; {}; the fastest of {} runs each\n",
        path.display(),
        if args.floor { " on a floor" } else { "" },
        scene.face_count(),
        light_above(&scene),
        if args.grid_only {
            "every line cast through the grid"
        } else {
            "the lines from the light cast through its light buffer"
        },
        args.repeat.max(1)
    );
    for threads in [1, 2] {
        let t = best_run(&scene, light, eps, threads, args)?;
        row(&mut out, "sharp shadows", threads, &t);
    }
    emit(&out)
}

fn scaling(args: &ShadowArgs) -> Result<(), CliError> {
    let mut out = String::from("spheres over a floor, point light above; one thread\n");
    let mut points = Vec::new();
    for n in SCALING_SIZES {
        let scene = spheres_over_floor(n);
        let eps = args.eps.unwrap_or_else(|| scene.default_eps());
        let light = Light::Point(light_above(&scene));
        let t = best_run(&scene, light, eps, 1, args)?;
        row(&mut out, &format!("{} triangles", scene.face_count()), 1, &t);
        points.push((scene.face_count() as f64, t.total.as_secs_f64()));
    }
    let _ = writeln!(
        out,
        "exponent of total time against triangle count: {:.2}",
        fit_exponent(&points)
    );
    emit(&out)
}

/// The least-squares slope of log(time) against log(count).
fn fit_exponent(points: &[(f64, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points.iter().map(|&(n, t)| (n.ln(), t.max(1e-9).ln())).collect();
    let m = logs.len() as f64;
    let (sx, sy) = logs.iter().fold((0.0, 0.0), |(a, b), &(x, y)| (a + x, b + y));
    let (mx, my) = (sx / m, sy / m);
    let (num, den) = logs.iter().fold((0.0, 0.0), |(n, d), &(x, y)| {
        (n + (x - mx) * (y - my), d + (x - mx) * (x - mx))
    });
    if den == 0.0 { f64::NAN } else { num / den }
}
