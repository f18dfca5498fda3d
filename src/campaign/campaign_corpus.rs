//! Campaign cases on disk (issue 6, item 3): an OBJ scene with exact f64 bits (Rust's
//! shortest round-trip formatting parses back to the same bits) and a `# key: value`
//! header — the check that failed, the family, ε, the seed, the case index, the line,
//! the light, what the engine and the oracle answered — written atomically (a
//! temporary file in the same folder, then a rename), and read back for the replay.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use epsvis_generators::SceneDesc;
use glam::DVec3;

use super::campaign_check::{CampaignCheck, CheckFailure};
use super::campaign_family::CampaignCase;
use crate::kernel::Direction;
use crate::lines::Line;
use crate::stabbing::Light;

/// The prefix of the `# check:` value of a campaign case (`campaign-graph`, …).
pub const CHECK_PREFIX: &str = "campaign-";

/// A failing case as found and minimized, with where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct FoundCase {
    /// The check that failed.
    pub check: CampaignCheck,
    /// The (minimized) case.
    pub case: CampaignCase,
    /// The campaign seed.
    pub seed: u64,
    /// The case index within its family.
    pub index: u64,
    /// What failed on the minimized case.
    pub failure: CheckFailure,
    /// Faces and vertices before minimization, and after.
    pub shrunk: [(usize, usize); 2],
}

fn xyz(p: DVec3) -> String {
    format!("{:?} {:?} {:?}", p.x, p.y, p.z)
}

fn one_line(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

/// The text of a found case: header, then `v` and `f` statements.
#[must_use]
pub fn found_text(found: &FoundCase) -> String {
    let c = &found.case;
    let mut s = String::from("# epsvis campaign case\n");
    let mut field = |k: &str, v: String| {
        let _ = writeln!(s, "# {k}: {}", one_line(&v));
    };
    field("check", format!("{CHECK_PREFIX}{}", found.check.name()));
    field("family", c.family.clone());
    field("eps", format!("{:?}", c.eps));
    field("seed", found.seed.to_string());
    field("case", found.index.to_string());
    field("line", format!("{} {}", xyz(c.line.origin), xyz(c.line.through)));
    field("light", light_text(c.light));
    if let Some(d) = c.dir {
        field("dir", direction_text(d));
    }
    field("what", found.failure.what.clone());
    field("engine", found.failure.engine.clone());
    field("oracle", found.failure.oracle.clone());
    let [(f0, v0), (f1, v1)] = found.shrunk;
    field(
        "minimized",
        format!("{f0} faces, {v0} vertices -> {f1} faces, {v1} vertices"),
    );
    for p in &c.scene.vertices {
        let _ = writeln!(s, "v {:?} {:?} {:?}", p[0], p[1], p[2]);
    }
    for f in &c.scene.faces {
        let idx: Vec<String> = f.iter().map(|i| (i + 1).to_string()).collect();
        let _ = writeln!(s, "f {}", idx.join(" "));
    }
    s
}

fn light_text(light: Light) -> String {
    match light {
        Light::Point(p) => format!("point {}", xyz(p)),
        Light::Directional(d) => format!("dir {}", xyz(d)),
    }
}

fn direction_text(d: Direction) -> String {
    match d {
        Direction::Points(o, t) => format!("points {} {}", xyz(o), xyz(t)),
        Direction::Vector(v) => format!("vector {}", xyz(v)),
    }
}

/// The `# key: value` fields of a corpus file's header.
#[must_use]
pub fn corpus_header(text: &str) -> Vec<(String, String)> {
    text.lines()
        .take_while(|l| l.starts_with('#'))
        .filter_map(|l| l.trim_start_matches('#').split_once(':'))
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .collect()
}

/// The `v` and `f` statements of a file, without welding (indices from 0).
#[must_use]
pub fn raw_scene(text: &str) -> SceneDesc {
    let mut d = SceneDesc::default();
    for l in text.lines() {
        let mut it = l.split_whitespace();
        match it.next() {
            Some("v") => {
                let x: Vec<f64> = it.filter_map(|t| t.parse().ok()).collect();
                if let [a, b, c] = x[..] {
                    d.vertices.push([a, b, c]);
                }
            }
            Some("f") => d.faces.push(
                it.filter_map(|t| t.split('/').next()?.parse::<u32>().ok())
                    .map(|i| i.saturating_sub(1))
                    .collect(),
            ),
            _ => {}
        }
    }
    d
}

/// A kind word followed by 3·n numbers.
fn kind_points(s: &str, n: usize) -> Option<(&str, Vec<DVec3>)> {
    let mut it = s.split_whitespace();
    let kind = it.next()?;
    let x: Vec<f64> = it.map(str::parse).collect::<Result<_, _>>().ok()?;
    (x.len() == 3 * n).then(|| (kind, x.chunks(3).map(|c| DVec3::new(c[0], c[1], c[2])).collect()))
}

fn parse_light(s: &str) -> Option<Light> {
    match kind_points(s, 1)? {
        ("point", p) => Some(Light::Point(p[0])),
        ("dir", p) => Some(Light::Directional(p[0])),
        _ => None,
    }
}

fn parse_direction(s: &str) -> Option<Direction> {
    if let Some(("points", p)) = kind_points(s, 2) {
        return Some(Direction::Points(p[0], p[1]));
    }
    match kind_points(s, 1)? {
        ("vector", p) => Some(Direction::Vector(p[0])),
        _ => None,
    }
}

fn parse_line(s: &str) -> Option<Line> {
    let x: Vec<f64> = s.split_whitespace().map(str::parse).collect::<Result<_, _>>().ok()?;
    let [a, b, c, d, e, f] = x[..] else { return None };
    Some(Line::new(DVec3::new(a, b, c), DVec3::new(d, e, f)))
}

/// Reads a campaign case back: its check and its case.
///
/// # Errors
/// A message naming the missing or malformed header field.
pub fn read_found(text: &str) -> Result<(CampaignCheck, CampaignCase), String> {
    let header = corpus_header(text);
    let field = |key: &str| {
        header
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
            .ok_or(format!("no `# {key}:` field"))
    };
    let check = field("check")?;
    let check = check
        .strip_prefix(CHECK_PREFIX)
        .and_then(CampaignCheck::from_name)
        .ok_or(format!("`{check}` is not a campaign check"))?;
    let eps = field("eps")?.parse().map_err(|_| "a malformed ε")?;
    let line = parse_line(field("line")?).ok_or("a malformed line")?;
    let light = parse_light(field("light")?).ok_or("a malformed light")?;
    let dir = match field("dir") {
        Ok(d) => Some(parse_direction(d).ok_or("a malformed direction")?),
        Err(_) => None,
    };
    let case = CampaignCase {
        family: field("family")?.to_owned(),
        scene: raw_scene(text),
        eps,
        line,
        light,
        dir,
    };
    Ok((check, case))
}

/// A 64-bit FNV-1a hash (names files by their content).
#[must_use]
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Writes `text` to `dir/name` atomically: a temporary file in `dir` (same file
/// system), then a rename, so that no reader ever sees a partial file.
///
/// # Errors
/// The I/O error of creating the folder, writing or renaming.
pub fn write_atomic(dir: &Path, name: &str, text: &str) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(name);
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, text)?;
    std::fs::rename(&tmp, &path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })?;
    Ok(path)
}

/// Writes a found case into `dir`, named `campaign-<check>-<family>-<hash>.obj` (the
/// hash of the text: the same case is written once), and returns its path.
///
/// # Errors
/// Those of [`write_atomic`].
pub fn write_found(dir: &Path, found: &FoundCase) -> std::io::Result<PathBuf> {
    let text = found_text(found);
    let family = found.case.family.split('/').next().unwrap_or("case");
    let name = format!(
        "{CHECK_PREFIX}{}-{family}-{:016x}.obj",
        found.check.name(),
        fnv1a(text.as_bytes())
    );
    write_atomic(dir, &name, &text)
}
