//! `epsvis chart [--out DIR] [--quick]`: the speed–accuracy chart (issue 6, item 4).
//! Every method (naive f64, the ε engine with plain and with filtered signs, the exact
//! oracle) on the same queries of generated degenerate scenes and of the corpus;
//! `DIR/chart.svg`, `DIR/chart.csv` and a summary table on stdout.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use super::{CliError, emit};
use epsvis::{ChartSize, chart_csv, chart_inputs, chart_rows, chart_svg, chart_table};

/// The options of `chart`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/chart")]
    pub out: PathBuf,
    /// A small run: one scene per generated family and the small corpus scenes only,
    /// fewer queries, one timed repetition.
    #[arg(long)]
    pub quick: bool,
    /// The corpus folder (with `shadow/` and `real/`).
    #[arg(long, value_name = "DIR", default_value = "corpus")]
    pub corpus: PathBuf,
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    std::fs::write(path, bytes).map_err(|e| CliError::Invalid(format!("cannot write {}: {e}", path.display())))
}

/// Runs `chart`.
pub fn run(args: &Args) -> Result<(), CliError> {
    let start = Instant::now();
    let size = if args.quick { ChartSize::QUICK } else { ChartSize::FULL };
    let inputs = chart_inputs(&args.corpus, size)?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::Invalid(format!("cannot create {}: {e}", args.out.display())))?;
    let scenes: usize = inputs.iter().map(|i| i.scenes.len()).sum();
    let progress = ProgressBar::new(scenes as u64);
    if let Ok(style) = ProgressStyle::with_template("{msg:>18} [{bar:40}] {pos}/{len} scenes {elapsed}") {
        progress.set_style(style.progress_chars("=> "));
    }
    let rows = chart_rows(&inputs, size.repeats, &|name| {
        progress.set_message(name.to_owned());
        progress.inc(1);
        if progress.is_hidden() {
            eprintln!("chart: {name} scene done at {:.1} s", start.elapsed().as_secs_f64());
        }
    });
    progress.finish_and_clear();
    let queries: usize = inputs.iter().flat_map(|i| &i.scenes).map(|s| s.queries.len()).sum();
    let title = format!(
        "Speed and accuracy of visibility queries: {} inputs, {scenes} scenes, {queries} queries per method and eps",
        inputs.len()
    );
    let svg = chart_svg(&rows, &title).map_err(CliError::Invalid)?;
    write(&args.out.join("chart.svg"), svg.as_bytes())?;
    write(&args.out.join("chart.csv"), chart_csv(&rows).as_bytes())?;
    let mut text = chart_table(&rows);
    text.push_str(&format!(
        "\n{} rows written to {} (chart.svg, chart.csv)\n",
        rows.len(),
        args.out.display()
    ));
    emit(&text)?;
    // The time goes to stderr: stdout stays the same from run to run except the times.
    eprintln!("chart: {:.1} s", start.elapsed().as_secs_f64());
    Ok(())
}
