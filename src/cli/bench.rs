//! `epsvis bench cast SCENE.obj [--eps E] [--rays N] [--seed S]`: the fat-ray
//! acceleration structure of report §7.1 measured on a scene — the grid under both
//! sizings, the BVH baseline and brute force, on light-to-vertex rays (early exit at the
//! first blocker; also through the light buffer, `grid_light`) and on random lines
//! (every hit), single-threaded.

use super::{CliError, emit, positive_number};
use epsvis::{
    BatchOutcome, BruteCaster, BvhBaseline, BvhCaster, BvhScratch, CastScratch, CellIndexKind, FatCaster, Grid,
    GridCaster, GridOptions, GridSizing, GridStats, HalfLine, LightBuffer, LightCaster, LightScratch, LoadOptions,
    Scene, SceneElements, cast_all_hits, cast_light_to_vertices, light_above, light_to_vertex_rays, random_lines,
    stand_in_blocker,
};
use std::fmt::Write;
use std::path::PathBuf;
use std::time::Instant;

/// The default ε of the benchmark, as a fraction of the scene's diagonal.
pub const BENCH_EPS_FRACTION: f64 = 1e-4;

/// Each method is timed for at least this long (seconds per method; `--min-seconds`)...
const MIN_BENCH_SECONDS: f64 = 1.0;

/// ... and at least this many times.
const MIN_BATCHES: usize = 5;

/// A batch repeats its ray set to last at least this long (seconds).
const MIN_BATCH_SECONDS: f64 = 0.05;

/// Brute force is timed on as many rays as this many element probes allow.
const BRUTE_PROBE_BUDGET: usize = 20_000_000;

/// The options of `bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// What to measure.
    #[command(subcommand)]
    pub what: What,
}

/// The benchmarks.
#[derive(Debug, clap::Subcommand)]
pub enum What {
    /// Fat-ray casting: grid (both sizings), BVH and brute force.
    Cast(CastArgs),
    /// The sharp-shadow pipeline per phase, on 1 and 2 threads; or the scaling study.
    Shadow(super::bench_shadow::ShadowArgs),
    /// The soft-shadow pipeline per phase, on 1 and 2 threads.
    Soft(super::bench_soft::SoftArgs),
}

/// The options of `bench cast`.
#[derive(Debug, clap::Args)]
pub struct CastArgs {
    /// The scene (Wavefront OBJ).
    pub scene: PathBuf,
    /// ε, in scene units [default: 1e-4 × the bounding-box diagonal].
    #[arg(long, value_name = "E", value_parser = positive_number, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// The number of random lines.
    #[arg(long, value_name = "N", default_value_t = 100_000)]
    pub rays: usize,
    /// The seed of the random lines.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// The target of the default sizing (mean references per occupied cell).
    #[arg(long, value_name = "T", value_parser = positive_number)]
    pub target: Option<f64>,
    /// The cell index of the hollow array: auto, rank, hash or sorted.
    #[arg(long, value_name = "I", default_value = "auto", value_parser = parse_index)]
    pub index: CellIndexKind,
    /// Cells per cube-face side of the light buffer [default: its sizing rule; at most
    /// 1024].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub light_side: Option<u32>,
    /// Skip the grid sized by the report's rule (its build takes seconds on large scenes).
    #[arg(long)]
    pub no_report: bool,
    /// Time each method for at least this long (seconds; at least 5 batches), the
    /// methods of a ray set taking turns batch by batch.
    #[arg(long, value_name = "S", default_value_t = MIN_BENCH_SECONDS)]
    pub min_seconds: f64,
}

fn parse_index(s: &str) -> Result<CellIndexKind, String> {
    match s {
        "auto" => Ok(CellIndexKind::Auto),
        "rank" => Ok(CellIndexKind::RankBitmap),
        "hash" => Ok(CellIndexKind::Hash),
        "sorted" => Ok(CellIndexKind::Sorted),
        _ => Err(format!("`{s}` is not one of auto, rank, hash, sorted")),
    }
}

/// Runs `bench`.
pub fn run(args: &Args) -> Result<(), CliError> {
    match &args.what {
        What::Cast(a) => run_cast(a),
        What::Shadow(a) => super::bench_shadow::run(a),
        What::Soft(a) => super::bench_soft::run(a),
    }
}

/// One timed method on one ray set: the best of several batches (the machine may be
/// shared; the fastest batch is the least disturbed one).
struct Timing {
    rays: usize,
    seconds: f64,
    batches: usize,
    outcome: BatchOutcome,
}

impl Timing {
    fn rate(&self) -> f64 {
        self.rays as f64 / self.seconds
    }
}

/// The wall-clock duration of `f`.
fn timed<R>(f: impl FnOnce() -> R) -> (R, f64) {
    let start = Instant::now();
    let r = f();
    (r, start.elapsed().as_secs_f64())
}

/// The number of repetitions of `batch` (of `rays` rays) that lasts at least
/// [`MIN_BATCH_SECONDS`], after a warm-up run; with the outcome and the duration of one.
fn calibrate(batch: &mut dyn FnMut() -> BatchOutcome) -> (usize, BatchOutcome, f64) {
    let _ = batch();
    let (outcome, first) = timed(&mut *batch);
    let reps = ((MIN_BATCH_SECONDS / first.max(1e-9)).ceil() as usize).clamp(1, 1 << 20);
    (reps, outcome, first)
}

/// Times several methods on one ray set of `rays` rays in turn, one batch of each per
/// round (each batch repeated to last at least [`MIN_BATCH_SECONDS`]), until the rounds
/// have taken `min_seconds` per method and at least [`MIN_BATCHES`] ran; keeps each
/// method's fastest batch. Taking turns exposes every method to the same changes of the
/// machine's load, so their ratios are measured side by side.
fn time_in_turn(rays: usize, min_seconds: f64, batches: &mut [Box<dyn FnMut() -> BatchOutcome + '_>]) -> Vec<Timing> {
    let calibrated: Vec<(usize, BatchOutcome, f64)> = batches.iter_mut().map(|b| calibrate(b.as_mut())).collect();
    let mut best: Vec<f64> = calibrated
        .iter()
        .map(|&(reps, _, first)| if reps == 1 { first } else { f64::INFINITY })
        .collect();
    let start = Instant::now();
    let mut rounds = 0;
    while rounds < MIN_BATCHES || start.elapsed().as_secs_f64() < min_seconds * batches.len() as f64 {
        for (i, b) in batches.iter_mut().enumerate() {
            let ((), seconds) = timed(|| {
                for _ in 0..calibrated[i].0 {
                    std::hint::black_box(b());
                }
            });
            best[i] = best[i].min(seconds);
        }
        rounds += 1;
    }
    calibrated
        .into_iter()
        .zip(best)
        .map(|((reps, outcome, _), seconds)| Timing {
            rays: rays * reps,
            seconds,
            batches: rounds,
            outcome,
        })
        .collect()
}

/// [`time_in_turn`] for one method alone.
fn time_batch(rays: usize, min_seconds: f64, batch: impl FnMut() -> BatchOutcome) -> Timing {
    let mut one: [Box<dyn FnMut() -> BatchOutcome + '_>; 1] = [Box::new(batch)];
    time_in_turn(rays, min_seconds, &mut one).remove(0)
}

fn run_cast(args: &CastArgs) -> Result<(), CliError> {
    let (scene, _) = Scene::load_obj(&args.scene, &LoadOptions::default())?;
    let eps = args.eps.unwrap_or(BENCH_EPS_FRACTION * scene.diagonal());
    let elements = SceneElements::new(&scene, eps);
    let mut out = String::new();
    header(&mut out, args, &scene, &elements);
    let (grid, report) = build_grids(&mut out, args, &elements);
    let mut grids = vec![("grid", &grid)];
    grids.extend(report.as_ref().map(|r| ("grid[report]", r)));
    let bvh = BvhBaseline::build(&elements);
    let _ = writeln!(
        out,
        "bvh: {} nodes, build {:.3} s, memory {:.1} MB",
        bvh.node_count(),
        bvh.build_seconds(),
        bvh.memory_bytes() as f64 / 1e6
    );
    let light = light_above(&scene);
    let buffer = build_buffer(&mut out, args, &elements, light);
    let (lo, hi) = scene.bbox();
    let sets = [
        ("light-to-vertex", light_to_vertex_rays(&scene, light), true),
        ("random", random_lines(lo, hi, args.rays, args.seed), false),
    ];
    let _ = writeln!(
        out,
        "light-to-vertex: light at ({:.6}, {:.6}, {:.6}); stand-in blocker: a face hit within ε whose closest \
         approach is more than ε before the target vertex (the ESL casting's classification plugs into \
         cast_light_to_vertices as a closure)",
        light.x, light.y, light.z
    );
    let mut summary = String::new();
    for (name, rays, early) in &sets {
        measure_set(
            &mut out,
            &mut summary,
            (name, rays, *early),
            &elements,
            &grids,
            (&bvh, early.then_some(&buffer)),
            args.min_seconds,
        );
    }
    out.push_str(&summary);
    measure_esl(&mut out, &scene, light, eps);
    emit(&out)
}

/// The grid of the default sizing (with `--target`) and, unless `--no-report`, the
/// grid of the report's rule, each described in `out`.
fn build_grids(out: &mut String, args: &CastArgs, elements: &SceneElements) -> (Grid, Option<Grid>) {
    let index = args.index;
    let target = GridSizing::TargetPerCell(args.target.unwrap_or(epsvis::DEFAULT_TARGET_PER_CELL));
    let grid = Grid::build_with(elements, &GridOptions { sizing: target, index });
    grid_line(out, "grid (default)", grid.stats());
    let report = (!args.no_report).then(|| {
        Grid::build_with(
            elements,
            &GridOptions {
                sizing: GridSizing::Report,
                index,
            },
        )
    });
    if let Some(r) = &report {
        grid_line(out, "grid (report)", r.stats());
    }
    (grid, report)
}

/// The light buffer of `light` (side from `--light-side`), described in `out`.
fn build_buffer(out: &mut String, args: &CastArgs, elements: &SceneElements, light: glam::DVec3) -> LightBuffer {
    let buffer = LightBuffer::build_with_side(elements, light, args.light_side.map(|n| n as usize));
    let b = buffer.stats();
    let _ = writeln!(
        out,
        "light buffer: {} x {} cells per cube face, {} occupied, {} references, {} wide, build {:.3} s, memory {:.1} MB",
        b.side,
        b.side,
        b.occupied_cells,
        b.references,
        b.wide,
        b.build_seconds,
        b.memory_bytes as f64 / 1e6
    );
    buffer
}

/// The whole ESL casting of §5.1 (ε-predicates with filtered exact signs, multiface,
/// BlockerFan) on the light-to-vertex rays, through the grid and through the light
/// buffer: every SV candidate of the light, validated.
fn measure_esl(out: &mut String, scene: &Scene, light: glam::DVec3, eps: f64) {
    let k = epsvis::FilteredKernel::new();
    for through_buffer in [false, true] {
        let (hits, build) = timed(|| {
            let hits = epsvis::GridHits::new(scene, &k, eps);
            if through_buffer {
                hits.prepare_point_light(light);
                hits
            } else {
                hits.grid_only()
            }
        });
        let ((valid, blocked), seconds) = timed(|| {
            let (mut valid, mut blocked) = (0usize, 0usize);
            for i in 0..scene.vertex_count() as u32 {
                let v = epsvis::VertexId(i);
                let line = epsvis::Line::new(light, scene.vertex(v));
                let natives = [epsvis::Generator::Vertex(v)];
                let c = epsvis::cast_esl(&k, scene, &hits, line, &natives, eps, epsvis::CastMode::Epsilon);
                valid += usize::from(c.valid);
                blocked += usize::from(c.blocker.is_some());
            }
            (valid, blocked)
        });
        let n = scene.vertex_count();
        let (what, built) = if through_buffer {
            ("light buffer", "grid and light buffer")
        } else {
            ("grid", "grid")
        };
        let _ = writeln!(
            out,
            "esl light-to-vertex ({what}, filtered kernel, multiface and BlockerFan): {:.0} rays/s ({n} rays, {seconds:.3} s, one pass; {built} build {build:.3} s); {valid} valid SV, {blocked} blocked",
            n as f64 / seconds
        );
    }
}

fn header(out: &mut String, args: &CastArgs, scene: &Scene, elements: &SceneElements) {
    let _ = writeln!(
        out,
        "scene {}: {} vertices, {} edges, {} faces ({} elements)",
        args.scene.display(),
        scene.vertex_count(),
        scene.edge_count(),
        scene.face_count(),
        epsvis::Bounder::count(elements)
    );
    let source = if args.eps.is_some() {
        "--eps"
    } else {
        "1e-4 × diagonal"
    };
    let _ = writeln!(
        out,
        "eps {:e} ({source}); single-threaded; each rate is the best of several batches, the methods of a ray set timed in turn",
        elements.eps()
    );
}

fn grid_line(out: &mut String, name: &str, s: &GridStats) {
    let _ = writeln!(
        out,
        "{name}: {:?}, k = {} (report rule {:.2} for n = {} faces, {:?}), bits {}x{}x{}, {} cells, {} occupied, \
         {} references, {:.2} per occupied cell, {:.1} cells per face, {:.2} per edge, {:.2} per vertex, \
         index {:?}, build {:.3} s, memory {:.1} MB",
        s.sizing,
        s.total_bits,
        s.report_k,
        s.sizing_count,
        s.size_class,
        s.bits[0],
        s.bits[1],
        s.bits[2],
        s.cells,
        s.occupied_cells,
        s.references,
        s.refs_per_occupied_cell(),
        s.cells_per_element(2),
        s.cells_per_element(1),
        s.cells_per_element(0),
        s.index,
        s.build_seconds,
        s.memory_bytes as f64 / 1e6
    );
}

/// One batch of a caster over a ray set.
fn batch<'s, C: FatCaster<SceneElements<'s>>>(
    caster: &mut C,
    elements: &SceneElements<'s>,
    rays: &[HalfLine],
    early: bool,
) -> BatchOutcome {
    if early {
        cast_light_to_vertices(caster, elements, rays, |ray, hit| stand_in_blocker(elements, ray, hit))
    } else {
        cast_all_hits(caster, elements, rays)
    }
}

/// Times every method on one ray set `(name, rays, early exit)`: the light buffer (when
/// given), the grids and the BVH in turn, then brute force on a sample.
fn measure_set(
    out: &mut String,
    summary: &mut String,
    (name, rays, early): (&str, &[HalfLine], bool),
    elements: &SceneElements,
    grids: &[(&str, &Grid)],
    (bvh, buffer): (&BvhBaseline, Option<&LightBuffer>),
    min_seconds: f64,
) {
    let mut light = buffer.map(|buffer| LightCaster {
        buffer,
        scratch: LightScratch::default(),
    });
    let mut grid_casters: Vec<GridCaster> = grids
        .iter()
        .map(|&(_, grid)| GridCaster {
            grid,
            scratch: CastScratch::new(),
        })
        .collect();
    let mut bvh_caster = BvhCaster {
        bvh,
        scratch: BvhScratch::default(),
    };
    let mut timings = {
        let mut batches: Vec<Box<dyn FnMut() -> BatchOutcome + '_>> = Vec::new();
        if let Some(c) = light.as_mut() {
            batches.push(Box::new(move || batch(&mut *c, elements, rays, early)));
        }
        for c in &mut grid_casters {
            batches.push(Box::new(move || batch(&mut *c, elements, rays, early)));
        }
        batches.push(Box::new(|| batch(&mut bvh_caster, elements, rays, early)));
        time_in_turn(rays.len(), min_seconds, &mut batches).into_iter()
    };
    let mut next = || timings.next().expect("one timing per method");
    let light_rate = light.map(|c| light_row(out, name, &next(), &c.scratch.stats));
    let mut rates = Vec::new();
    for (&(label, _), c) in grids.iter().zip(&grid_casters) {
        rates.push(grid_row(out, label, name, &next(), &c.scratch.stats));
    }
    let bvh_rate = bvh_row(out, name, &next(), &bvh_caster.scratch.stats);
    let brute_rate = measure_brute(out, (name, rays, early), elements, (grids, bvh, buffer), min_seconds);
    let mut line = format!(
        "ratios {name}: grid/bvh {:.2}, grid/brute {:.0}",
        rates[0] / bvh_rate,
        rates[0] / brute_rate
    );
    if rates.len() == 2 {
        line += &format!(", grid/grid[report] {:.2}", rates[0] / rates[1]);
    }
    if let Some(rate) = light_rate {
        line += &format!(
            ", light-buffer/bvh {:.2}, light-buffer/grid {:.2}",
            rate / bvh_rate,
            rate / rates[0]
        );
    }
    let _ = writeln!(summary, "{line}");
}

/// Brute force on a sample of the ray set, and the check that every structure agrees
/// with it there; the rate.
fn measure_brute(
    out: &mut String,
    (name, rays, early): (&str, &[HalfLine], bool),
    elements: &SceneElements,
    structures: (&[(&str, &Grid)], &BvhBaseline, Option<&LightBuffer>),
    min_seconds: f64,
) -> f64 {
    let count = epsvis::Bounder::count(elements).max(1);
    let sample = (BRUTE_PROBE_BUDGET / count).clamp(1, rays.len());
    let sampled: Vec<HalfLine> = rays
        .iter()
        .step_by(rays.len().div_ceil(sample).max(1))
        .copied()
        .collect();
    let brute = time_batch(sampled.len(), min_seconds, || {
        batch(&mut BruteCaster, elements, &sampled, early)
    });
    let note = if sampled.len() < rays.len() {
        format!(", sampled {} of {} rays", sampled.len(), rays.len())
    } else {
        String::new()
    };
    let _ = writeln!(
        out,
        "brute {name}: {:.0} rays/s ({} rays, {:.4} s, best of {}{note})",
        brute.rate(),
        brute.rays,
        brute.seconds,
        brute.batches
    );
    agreement(out, name, &sampled, early, elements, structures, brute.outcome);
    brute.rate()
}

/// The row of a grid; its rate.
fn grid_row(out: &mut String, label: &str, name: &str, t: &Timing, s: &epsvis::CastStats) -> f64 {
    let per = |x: u64| x as f64 / s.rays.max(1) as f64;
    let _ = writeln!(
        out,
        "{label} {name}: {:.0} rays/s ({} rays, {:.4} s, best of {}); per ray {:.1} cells entered, {:.1} jumps over \
         empty bricks, {:.1} occupied, {:.1} references, {:.1} probes, {:.2} hits, {:.2} reported; {} blocked",
        t.rate(),
        t.rays,
        t.seconds,
        t.batches,
        per(s.cells),
        per(s.skips),
        per(s.occupied),
        per(s.references),
        per(s.probes),
        per(s.hits),
        per(s.reported),
        t.outcome.blocked
    );
    t.rate()
}

/// The row of the BVH; its rate.
fn bvh_row(out: &mut String, name: &str, t: &Timing, s: &epsvis::BvhStats) -> f64 {
    let _ = writeln!(
        out,
        "bvh {name}: {:.0} rays/s ({} rays, {:.4} s, best of {}); per ray {:.1} nodes, {:.1} probes; {} blocked",
        t.rate(),
        t.rays,
        t.seconds,
        t.batches,
        s.nodes as f64 / s.rays.max(1) as f64,
        s.probes as f64 / s.rays.max(1) as f64,
        t.outcome.blocked
    );
    t.rate()
}

/// The row of the light buffer; its rate.
fn light_row(out: &mut String, name: &str, t: &Timing, s: &epsvis::LightCastStats) -> f64 {
    let per = |x: u64| x as f64 / s.rays.max(1) as f64;
    let _ = writeln!(
        out,
        "light-buffer {name}: {:.0} rays/s ({} rays, {:.4} s, best of {}); per ray {:.1} candidates, {:.1} probes, \
         {:.2} reported; {} blocked; {} rays refused (not through the light)",
        t.rate(),
        t.rays,
        t.seconds,
        t.batches,
        per(s.candidates),
        per(s.probes),
        per(s.reported),
        t.outcome.blocked,
        s.refused
    );
    t.rate()
}

/// Checks that the grids, the BVH and the light buffer give brute force's outcome on
/// the sampled rays.
fn agreement(
    out: &mut String,
    name: &str,
    sampled: &[HalfLine],
    early: bool,
    elements: &SceneElements,
    (grids, bvh, buffer): (&[(&str, &Grid)], &BvhBaseline, Option<&LightBuffer>),
    brute: BatchOutcome,
) {
    let mut same = true;
    for &(_, grid) in grids {
        let mut c = GridCaster {
            grid,
            scratch: CastScratch::new(),
        };
        same &= batch(&mut c, elements, sampled, early) == brute;
    }
    let mut c = BvhCaster {
        bvh,
        scratch: BvhScratch::default(),
    };
    same &= batch(&mut c, elements, sampled, early) == brute;
    if let Some(buffer) = buffer {
        let mut c = LightCaster {
            buffer,
            scratch: LightScratch::default(),
        };
        same &= batch(&mut c, elements, sampled, early) == brute && c.scratch.stats.refused == 0;
    }
    let verdict = if same { "agree" } else { "DISAGREE" };
    let who = if buffer.is_some() {
        "the grids, the bvh and the light buffer"
    } else {
        "the grids and the bvh"
    };
    let _ = writeln!(
        out,
        "check {name}: {who} {verdict} with brute on the {} sampled rays ({} hits, {} blocked)",
        sampled.len(),
        brute.hits,
        brute.blocked
    );
}
