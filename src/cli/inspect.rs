//! `epsvis inspect SCENE.obj [--eps E] [--json]`: what a scene is made of, what the
//! loader repaired, its connectivity (report §7) and its degeneracies at ε.

use super::{CliError, emit, positive_number};
use epsvis::{
    Category, DEFAULT_EPS_FRACTION, DegeneracyReport, EdgeId, LayerMemory, LoadOptions, LoadReport, Scene, TJunction,
};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::{Display, Write};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// The options of `inspect`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene (Wavefront OBJ).
    pub scene: PathBuf,
    /// ε, in scene units [default: DEFAULT_EPS_FRACTION (1e-5) × the bounding-box diagonal].
    #[arg(long, value_name = "E", value_parser = positive_number, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Print the time of each phase on stderr.
    #[arg(long)]
    pub timings: bool,
}

/// Everything `inspect` reports (the `--json` output).
#[derive(Debug, Serialize)]
pub struct Inspection {
    /// The scene file.
    pub file: String,
    /// The ε used.
    pub eps: f64,
    /// Where ε comes from: `"default"` or `"--eps"`.
    pub eps_source: &'static str,
    /// `DEFAULT_EPS_FRACTION`.
    pub default_eps_fraction: f64,
    /// The bounding box, `[min, max]`.
    pub bbox: [[f64; 3]; 2],
    /// Its diagonal.
    pub diagonal: f64,
    /// Sizes of the tables.
    pub counts: Counts,
    /// What the loader found and repaired.
    pub load: LoadReport,
    /// Edges with other than two faces, orientation, components.
    pub connectivity: Connectivity,
    /// Bytes held by each layer.
    pub memory: LayerMemory,
    /// The degeneracies at ε.
    pub degeneracies: DegeneracyReport,
}

/// Sizes of the tables.
#[derive(Debug, Serialize)]
pub struct Counts {
    /// Vertices (after welding).
    pub vertices: usize,
    /// Faces (after repair).
    pub faces: usize,
    /// Faces by number of vertices.
    pub faces_by_arity: BTreeMap<usize, usize>,
    /// Undirected edges.
    pub edges: usize,
    /// The objects, in order.
    pub objects: Vec<ObjectSummary>,
}

/// One object of the scene.
#[derive(Debug, Serialize)]
pub struct ObjectSummary {
    /// Its name.
    pub name: String,
    /// Its number of faces.
    pub faces: u32,
}

/// Connectivity summary.
#[derive(Debug, Serialize)]
pub struct Connectivity {
    /// Edges on one face.
    pub boundary_edges: Category<EdgeId>,
    /// Edges on three faces or more.
    pub non_manifold_edges: Category<EdgeId>,
    /// Two-face edges whose faces run along them in the same direction.
    pub inconsistently_oriented_edges: Category<EdgeId>,
    /// Connected components (faces sharing a vertex).
    pub components: usize,
}

/// Runs `inspect`.
pub fn run(args: &Args) -> Result<(), CliError> {
    let mut clock = Clock::new(args.timings);
    let (scene, load) = Scene::load_obj(&args.scene, &LoadOptions::default())?;
    clock.lap("load");
    scene.build_layers();
    clock.lap("layers 2 and 3");
    let (eps, eps_source) = match args.eps {
        Some(e) => (e, "--eps"),
        None => (scene.default_eps(), "default"),
    };
    let degeneracies = scene.degeneracies(eps)?;
    clock.lap("degeneracies");
    let report = inspection(&scene, load, eps, eps_source, degeneracies);
    let text = if args.json {
        serde_json::to_string_pretty(&report).map_err(|e| CliError::Invalid(e.to_string()))? + "\n"
    } else {
        render(&report)
    };
    emit(&text)
}

/// Gathers the report.
fn inspection(
    scene: &Scene,
    load: LoadReport,
    eps: f64,
    eps_source: &'static str,
    degeneracies: DegeneracyReport,
) -> Inspection {
    let mut faces_by_arity = BTreeMap::new();
    for f in scene.face_ids() {
        *faces_by_arity.entry(scene.face(f).len()).or_insert(0) += 1;
    }
    let (lo, hi) = scene.bbox();
    Inspection {
        file: load.file.clone(),
        eps,
        eps_source,
        default_eps_fraction: DEFAULT_EPS_FRACTION,
        bbox: [lo.to_array(), hi.to_array()],
        diagonal: scene.diagonal(),
        counts: Counts {
            vertices: scene.vertex_count(),
            faces: scene.face_count(),
            faces_by_arity,
            edges: scene.edge_count(),
            objects: scene
                .objects()
                .iter()
                .map(|o| ObjectSummary {
                    name: o.name.clone(),
                    faces: o.faces.end - o.faces.start,
                })
                .collect(),
        },
        load,
        connectivity: Connectivity {
            boundary_edges: scene.boundary_edges().collect(),
            non_manifold_edges: scene.non_manifold_edges().collect(),
            inconsistently_oriented_edges: scene.inconsistently_oriented_edges().collect(),
            components: scene.components().count,
        },
        memory: scene.layer_memory(),
        degeneracies,
    }
}

/// The text form of the report.
fn render(r: &Inspection) -> String {
    let mut out = String::new();
    render_counts(&mut out, r);
    render_repairs(&mut out, r);
    render_connectivity(&mut out, r);
    render_degeneracies(&mut out, r);
    out
}

/// The counts, objects, bounding box and ignored statements.
fn render_counts(o: &mut String, r: &Inspection) {
    let c = &r.counts;
    let l = &r.load;
    let _ = writeln!(o, "scene         {}", r.file);
    let _ = writeln!(
        o,
        "vertices      {}  ({} `v` statements: {} unreferenced, {} welded)",
        c.vertices, l.vertex_records, l.unreferenced_vertices, l.welded_vertices
    );
    let arity = c
        .faces_by_arity
        .iter()
        .map(|(k, n)| format!("{n} × {k}-gon"))
        .collect::<Vec<_>>()
        .join(", ");
    let _ = writeln!(
        o,
        "faces         {}  ({arity}; {} `f` statements)",
        c.faces, l.face_records
    );
    let _ = writeln!(o, "edges         {}", c.edges);
    let objects = c
        .objects
        .iter()
        .map(|x| format!("{} ({})", x.name, x.faces))
        .collect::<Vec<_>>()
        .join(", ");
    let _ = writeln!(o, "objects       {}: {objects}", c.objects.len());
    let _ = writeln!(
        o,
        "bounding box  {:?} .. {:?}, diagonal {}",
        r.bbox[0], r.bbox[1], r.diagonal
    );
    if !l.ignored_statements.is_empty() {
        let ignored = l
            .ignored_statements
            .iter()
            .map(|(k, n)| format!("{k} × {n}"))
            .collect::<Vec<_>>()
            .join(", ");
        let _ = writeln!(o, "ignored       {ignored}");
    }
}

/// The connectivity layers' defects and memory.
fn render_connectivity(o: &mut String, r: &Inspection) {
    let k = &r.connectivity;
    let _ = writeln!(o, "connectivity");
    line(o, "boundary edges", &k.boundary_edges, |e| e.to_string());
    line(o, "non-manifold edges", &k.non_manifold_edges, |e| e.to_string());
    line(
        o,
        "inconsistently oriented edges",
        &k.inconsistently_oriented_edges,
        |e| e.to_string(),
    );
    let _ = writeln!(o, "  {:<32}{}", "connected components", k.components);
    let m = &r.memory;
    let _ = writeln!(
        o,
        "memory        layer 1 {} B, layer 2 {} B, layer 3 {} B",
        m.layer1, m.layer2, m.layer3
    );
}

fn render_repairs(o: &mut String, r: &Inspection) {
    let repairs = &r.load.repairs;
    let counts = r
        .load
        .repair_counts()
        .iter()
        .map(|(k, n)| format!("{n} × {k}"))
        .collect::<Vec<_>>()
        .join(", ");
    let _ = writeln!(
        o,
        "repairs       {}{}{counts}",
        repairs.len(),
        if repairs.is_empty() { "" } else { ": " }
    );
    for rep in repairs.iter().take(epsvis::SAMPLE_LIMIT) {
        let object = r.counts.objects.get(rep.object).map_or("?", |x| x.name.as_str());
        let _ = writeln!(
            o,
            "  line {} ({object}): {} ({}-gon, measure {:.3e}, {} face(s) out)",
            rep.line, rep.kind, rep.arity, rep.measure, rep.faces_out
        );
    }
    if repairs.len() > epsvis::SAMPLE_LIMIT {
        let _ = writeln!(o, "  … {} more", repairs.len() - epsvis::SAMPLE_LIMIT);
    }
}

fn render_degeneracies(o: &mut String, r: &Inspection) {
    let d = &r.degeneracies;
    let source = match r.eps_source {
        "default" => format!("DEFAULT_EPS_FRACTION {:e} × diagonal", r.default_eps_fraction),
        _ => "--eps".to_owned(),
    };
    let _ = writeln!(
        o,
        "degeneracies at ε = {:.6e} ({source}; grid cells {:.3e})",
        d.eps, d.cell_size
    );
    let pair = |p: &[_; 2]| format!("{}–{}", p[0], p[1]);
    line(o, "sliver faces (width < ε)", &d.sliver_faces, |f| f.to_string());
    line(o, "faces smaller than ε", &d.tiny_faces, |f| f.to_string());
    line(o, "collinear adjacent edges", &d.collinear_edges, pair);
    line(o, "overlapping edges", &d.overlapping_edges, pair);
    line(o, "coplanar adjacent faces", &d.coplanar_faces, |p| {
        format!("{}–{}", p[0], p[1])
    });
    line(o, "T-junctions", &d.t_junctions, |t: &TJunction| {
        format!("{} on {}", t.vertex, t.edge)
    });
    line(o, "vertices closer than ε", &d.close_vertices, |p| {
        format!("{}–{}", p[0], p[1])
    });
}

/// One category: its count and first ids.
fn line<T, S: Display>(o: &mut String, name: &str, c: &Category<T>, show: impl Fn(&T) -> S) {
    let _ = write!(o, "  {name:<32}{}", c.count);
    if !c.first.is_empty() {
        let first = c
            .first
            .iter()
            .map(|x| show(x).to_string())
            .collect::<Vec<_>>()
            .join(" ");
        let more = if c.count > c.first.len() { " …" } else { "" };
        let _ = write!(o, "  [{first}{more}]");
    }
    o.push('\n');
}

/// Phase timer (`--timings`), reporting on stderr.
struct Clock {
    on: bool,
    last: Instant,
}

impl Clock {
    fn new(on: bool) -> Clock {
        Clock {
            on,
            last: Instant::now(),
        }
    }

    fn lap(&mut self, phase: &str) {
        let now = Instant::now();
        let d: Duration = now - self.last;
        if self.on {
            eprintln!("time {phase:<16}{:>10.3} ms", d.as_secs_f64() * 1e3);
        }
        self.last = now;
    }
}
