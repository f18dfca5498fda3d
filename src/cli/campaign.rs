//! `epsvis campaign [--cases N] [--seed S] [--shard I/N] [--threads T] [--eps E]
//! [--checks ...] [--families ...] [--out DIR]`: a long differential campaign (issue
//! 6, item 2). Every family × check, deterministic for a seed, shardable; a progress
//! bar with cases/s and failures; every failure minimized and written to `DIR` as
//! soon as it is found; a summary table. Exit 0 when everything passed, 1 when
//! something failed, 130 when interrupted (Ctrl-C: the partial summary is printed,
//! the cases found are already on disk), 2 on bad options.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use indicatif::{ProgressBar, ProgressStyle};

use super::{CliError, emit};
use epsvis::{CampaignCheck, CampaignFamily, CampaignOptions, CampaignProgress, campaign_table, run_campaign};

/// Cases per family in a default campaign.
const DEFAULT_CASES: u64 = 1000;

/// The options of `campaign`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Cases per family; each case runs every check.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_CASES)]
    pub cases: u64,
    /// The seed: the same seed gives the same cases.
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// Run shard I of N (0 ≤ I < N): the cases j ≡ I (mod N) of the campaign.
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    pub shard: Option<(u64, u64)>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "T")]
    pub threads: Option<usize>,
    /// Set every case's ε to E times its scene's diagonal (default: each family's ε).
    #[arg(long, value_name = "E", value_parser = super::positive_number)]
    pub eps: Option<f64>,
    /// The checks to run (comma-separated; default all): exact, eps, esl, graph,
    /// truth, symmetry, merge; `planted` (never among the defaults) fails on purpose on
    /// every scene of two faces or more, to try the exit codes and the found cases.
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = parse_check)]
    pub checks: Vec<CampaignCheck>,
    /// The families to draw from (comma-separated; default all).
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = parse_family)]
    pub families: Vec<CampaignFamily>,
    /// Where minimized failures are written.
    #[arg(long, value_name = "DIR", default_value = "corpus/found")]
    pub out: PathBuf,
    /// Report failures as found, without minimizing them.
    #[arg(long)]
    pub no_minimize: bool,
}

fn parse_shard(text: &str) -> Result<(u64, u64), String> {
    let bad = || format!("`{text}` is not a shard I/N with 0 ≤ I < N");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (u64, u64) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    (i < n).then_some((i, n)).ok_or_else(bad)
}

fn parse_check(text: &str) -> Result<CampaignCheck, String> {
    CampaignCheck::from_name(text.trim()).ok_or_else(|| {
        let names: Vec<&str> = CampaignCheck::named().map(|c| c.name()).collect();
        format!("`{text}` is not a check: {}", names.join(", "))
    })
}

fn parse_family(text: &str) -> Result<CampaignFamily, String> {
    CampaignFamily::from_name(text.trim()).ok_or_else(|| {
        let names: Vec<&str> = CampaignFamily::ALL.iter().map(|f| f.name()).collect();
        format!("`{text}` is not a family: {}", names.join(", "))
    })
}

/// The progress bar: cases, cases/s, failures so far (hidden when stderr is not a
/// terminal).
struct Bar(ProgressBar);

impl CampaignProgress for Bar {
    fn update(&self, done: u64, total: u64, failures: u64) {
        self.0.set_length(total);
        self.0.set_position(done);
        self.0.set_message(format!("{failures} failures"));
    }
}

fn options(args: &Args) -> Result<CampaignOptions, CliError> {
    if args.cases == 0 {
        return Err(CliError::Invalid("--cases must be at least 1".into()));
    }
    let mut opts = CampaignOptions::new(args.cases, args.seed);
    opts.shard = args.shard.unwrap_or((0, 1));
    if !args.checks.is_empty() {
        opts.checks = CampaignCheck::named().filter(|c| args.checks.contains(c)).collect();
    }
    if !args.families.is_empty() {
        opts.families = CampaignFamily::ALL
            .into_iter()
            .filter(|f| args.families.contains(f))
            .collect();
    }
    opts.eps_rel = args.eps;
    opts.out = Some(args.out.clone());
    opts.minimize = !args.no_minimize;
    Ok(opts)
}

/// Runs `campaign`.
pub fn run(args: &Args) -> Result<(), CliError> {
    let opts = options(args)?;
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(t) = args.threads {
        if t == 0 {
            return Err(CliError::Invalid("--threads must be at least 1".into()));
        }
        pool = pool.num_threads(t);
    }
    let pool = pool
        .build()
        .map_err(|e| CliError::Invalid(format!("cannot start the threads: {e}")))?;
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    // A second Ctrl-C while stopping is left to the default (the handler is set once).
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::Relaxed));
    let bar = ProgressBar::new(opts.indices().len() as u64);
    if let Ok(style) = ProgressStyle::with_template("[{bar:40}] {pos}/{len} cases {per_sec} {msg} {elapsed}") {
        bar.set_style(style.progress_chars("=> "));
    }
    let bar = Bar(bar);
    let summary = pool.install(|| run_campaign(&opts, &bar, &stop));
    bar.0.finish_and_clear();
    let mut text = campaign_table(&summary);
    for f in &summary.failures {
        let place = match &f.path {
            Ok(Some(p)) => p.display().to_string(),
            Ok(None) => "not written".into(),
            Err(e) => e.clone(),
        };
        text.push_str(&format!("FAIL {f} [{place}]\n"));
    }
    emit(&text)?;
    if summary.interrupted {
        Err(CliError::Interrupted(summary.cases))
    } else if !summary.failures.is_empty() {
        Err(CliError::Failed(summary.failures.len()))
    } else {
        Ok(())
    }
}
