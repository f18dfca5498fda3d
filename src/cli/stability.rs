//! `epsvis stability [--out DIR] [--size N]`: stability maps (issue 6, item 5). For
//! each configuration where methods fail and each perturbation unit (ulps, ε), a PNG
//! of the outcome of ESL casting (§5.1) over an N×N grid of perturbations of the
//! degenerate ray, one panel per method; `stability.csv` with the counts per panel; a
//! summary table on stdout.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use super::{CliError, emit};
use epsvis::{
    PerturbationUnit, STABILITY_SIZES, StabilityMap, stability_configs, stability_csv, stability_map_with,
    stability_png, stability_table,
};

/// The default side of a map, in perturbations (issue 6: a 256×256 grid).
const DEFAULT_SIZE: usize = 256;

/// The options of `stability`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/stability")]
    pub out: PathBuf,
    /// The side N of each map: N×N perturbations of the degenerate ray (16..=1024).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SIZE, value_parser = parse_size)]
    pub size: usize,
}

/// Parses a map side within [`STABILITY_SIZES`].
fn parse_size(text: &str) -> Result<usize, String> {
    let (lo, hi) = (*STABILITY_SIZES.start(), *STABILITY_SIZES.end());
    match text.trim().parse::<usize>() {
        Ok(n) if STABILITY_SIZES.contains(&n) => Ok(n),
        Ok(n) => Err(format!("{n} is out of range: the size must be between {lo} and {hi}")),
        Err(_) => Err(format!("`{text}` is not a whole number between {lo} and {hi}")),
    }
}

/// A progress bar over every row of every map, on stderr (hidden when stderr is not a
/// terminal).
fn bar(rows: u64) -> ProgressBar {
    let pb = ProgressBar::new(rows);
    if let Ok(style) = ProgressStyle::with_template("{msg:>16} [{bar:40}] {pos}/{len} rows {per_sec}") {
        pb.set_style(style.progress_chars("=> "));
    }
    pb
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    std::fs::write(path, bytes).map_err(|e| CliError::Invalid(format!("cannot write {}: {e}", path.display())))
}

/// Runs `stability`.
pub fn run(args: &Args) -> Result<(), CliError> {
    let start = Instant::now();
    let configs = stability_configs()?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::Invalid(format!("cannot create {}: {e}", args.out.display())))?;
    let units = PerturbationUnit::ALL;
    let total = (configs.len() * units.len() * args.size) as u64;
    let progress = bar(total);
    let mut maps: Vec<StabilityMap> = Vec::new();
    for cfg in &configs {
        for unit in units {
            progress.set_message(format!("{} {}", cfg.name, unit.name()));
            let map = stability_map_with(cfg, unit, args.size, &|| progress.inc(1));
            let png = stability_png(&map).map_err(CliError::Invalid)?;
            write(&args.out.join(map.file_name()), &png)?;
            maps.push(map);
        }
    }
    progress.finish_and_clear();
    let csv_path = args.out.join("stability.csv");
    write(&csv_path, stability_csv(&maps).as_bytes())?;
    let mut text = stability_table(&maps);
    text.push_str(&format!(
        "\n{} maps of {n}x{n} rays written to {} (counts in {})\n",
        maps.len(),
        args.out.display(),
        csv_path.display(),
        n = args.size,
    ));
    emit(&text)?;
    // The time goes to stderr: stdout stays the same from run to run.
    eprintln!("stability: {:.1} s", start.elapsed().as_secs_f64());
    Ok(())
}
