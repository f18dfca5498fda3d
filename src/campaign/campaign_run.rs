//! Running a campaign (issue 6, items 1–2): deterministic case generation, sharding,
//! the checks in parallel with results reduced in index order, minimization and
//! writing of every failure as soon as it is found, and the summary per family ×
//! check.
//!
//! Case `i` of family `F` under seed `S` is drawn by a proptest runner whose ChaCha
//! generator is seeded from a hash of `(S, F's name, i)`: the same seed gives the same
//! cases whatever the shard, the thread count or the other families. A campaign of
//! `n` cases per family enumerates the pairs `(i, F)` as `j = i · |families| + k` (k
//! the family's position, so that every prefix covers every family); shard `I/N`
//! takes the `j ≡ I (mod N)`, so the shards of one campaign are disjoint and their
//! union is the whole campaign.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use rayon::prelude::*;

use super::campaign_check::{CampaignCheck, CheckFailure, CheckOutcome};
use super::campaign_corpus::{FoundCase, write_found};
use super::campaign_family::{CampaignCase, CampaignFamily};
use super::campaign_minimize::minimize;

/// What a campaign runs.
#[derive(Clone, Debug)]
pub struct CampaignOptions {
    /// Cases per family (each runs every check).
    pub cases: u64,
    /// The seed every case is drawn from.
    pub seed: u64,
    /// This shard's index and the number of shards (`(0, 1)`: the whole campaign).
    pub shard: (u64, u64),
    /// The families, in table order.
    pub families: Vec<CampaignFamily>,
    /// The checks, in table order.
    pub checks: Vec<CampaignCheck>,
    /// When set, every case's ε is this fraction of its scene's diagonal.
    pub eps_rel: Option<f64>,
    /// Where failures are written (`None`: nowhere).
    pub out: Option<PathBuf>,
    /// Whether failures are minimized before being reported and written.
    pub minimize: bool,
}

impl CampaignOptions {
    /// Every family and check, one shard, minimization on, nothing written.
    #[must_use]
    pub fn new(cases: u64, seed: u64) -> CampaignOptions {
        CampaignOptions {
            cases,
            seed,
            shard: (0, 1),
            families: CampaignFamily::ALL.to_vec(),
            checks: CampaignCheck::ALL.to_vec(),
            eps_rel: None,
            out: None,
            minimize: true,
        }
    }

    /// The `(case index, family)` pairs of this shard, in campaign order.
    #[must_use]
    pub fn indices(&self) -> Vec<(u64, CampaignFamily)> {
        let (shard, shards) = (self.shard.0, self.shard.1.max(1));
        let per = self.families.len() as u64;
        (0..self.cases * per)
            .filter(|j| j % shards == shard)
            .map(|j| (j / per, self.families[(j % per) as usize]))
            .collect()
    }
}

/// SplitMix64's finalizer: mixes 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The 32-byte ChaCha seed of one case.
#[must_use]
pub fn case_seed(seed: u64, family: CampaignFamily, index: u64) -> [u8; 32] {
    let name = super::campaign_corpus::fnv1a(family.name().as_bytes());
    let mut h = mix(seed ^ mix(name ^ mix(index)));
    let mut out = [0u8; 32];
    for chunk in out.chunks_mut(8) {
        h = mix(h.wrapping_add(0x9e37_79b9_7f4a_7c15));
        chunk.copy_from_slice(&h.to_le_bytes());
    }
    out
}

/// Case `index` of `family` under `seed` (`None` if the strategy rejects the draw).
#[must_use]
pub fn campaign_case(seed: u64, family: CampaignFamily, index: u64) -> Option<CampaignCase> {
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &case_seed(seed, family, index));
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    family.generate(&mut runner)
}

/// The result of one case: each check's outcome, and what was found.
#[derive(Clone, Debug)]
pub struct CaseResult {
    /// The case index within its family.
    pub index: u64,
    /// The family.
    pub family: CampaignFamily,
    /// Each check's outcome (`None` for the case when it could not be drawn).
    pub outcomes: Vec<(CampaignCheck, CheckOutcome)>,
    /// The failures, minimized, with where each was written (or why it could not be).
    pub found: Vec<(FoundCase, Result<Option<PathBuf>, String>)>,
}

/// The counts of one family × check.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PairCounts {
    /// Cases checked (passed or failed).
    pub ran: u64,
    /// Cases that failed.
    pub failed: u64,
    /// Cases the check did not apply to.
    pub skipped: u64,
    /// Answers judged over the passing cases.
    pub judged: u64,
    /// Passing cases in which some sign needed the exact fallback.
    pub fallback_cases: u64,
}

/// One failure of a campaign, as reported.
#[derive(Clone, Debug)]
pub struct CampaignFailure {
    /// The family.
    pub family: CampaignFamily,
    /// The check.
    pub check: CampaignCheck,
    /// The case index.
    pub index: u64,
    /// What failed on the minimized case.
    pub failure: CheckFailure,
    /// Faces before and after minimization.
    pub faces: (usize, usize),
    /// Where the minimized case was written, or why it could not be.
    pub path: Result<Option<PathBuf>, String>,
}

impl std::fmt::Display for CampaignFailure {
    /// `family × check case i (a → b faces): what: engine …, oracle …`.
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            out,
            "{} × {} case {} ({} → {} faces): {}: engine {}, oracle {}",
            self.family.name(),
            self.check.name(),
            self.index,
            self.faces.0,
            self.faces.1,
            self.failure.what,
            self.failure.engine,
            self.failure.oracle
        )
    }
}

/// The summary of a campaign (or of the part of it run before a stop).
#[derive(Clone, Debug, Default)]
pub struct CampaignSummary {
    /// Counts per family × check.
    pub pairs: BTreeMap<(CampaignFamily, CampaignCheck), PairCounts>,
    /// Cases checked.
    pub cases: u64,
    /// Cases the strategy could not draw.
    pub undrawn: u64,
    /// Cases in which some check needed the exact fallback.
    pub fallback_cases: u64,
    /// Every failure, in campaign order.
    pub failures: Vec<CampaignFailure>,
    /// Whether the campaign was stopped before its end.
    pub interrupted: bool,
    /// Wall-clock time.
    pub elapsed: Duration,
}

impl CampaignSummary {
    /// Cases checked per second.
    #[must_use]
    pub fn rate(&self) -> f64 {
        self.cases as f64 / self.elapsed.as_secs_f64().max(1e-9)
    }

    fn add(&mut self, r: CaseResult) {
        let Some(_) = r.outcomes.first() else {
            self.undrawn += 1;
            return;
        };
        self.cases += 1;
        let mut fallback = false;
        for (check, outcome) in &r.outcomes {
            let p = self.pairs.entry((r.family, *check)).or_default();
            match outcome {
                CheckOutcome::Pass { judged, fallbacks } => {
                    p.ran += 1;
                    p.judged += *judged as u64;
                    p.fallback_cases += u64::from(*fallbacks > 0);
                    fallback |= *fallbacks > 0;
                }
                CheckOutcome::Fail(_) => {
                    p.ran += 1;
                    p.failed += 1;
                }
                CheckOutcome::Skipped(_) => p.skipped += 1,
            }
        }
        self.fallback_cases += u64::from(fallback);
        for (f, path) in r.found {
            self.failures.push(CampaignFailure {
                family: r.family,
                check: f.check,
                index: f.index,
                faces: (f.shrunk[0].0, f.shrunk[1].0),
                failure: f.failure,
                path,
            });
        }
    }
}

/// Progress after each case (called from the worker threads): cases done, cases in
/// this shard, failures so far.
pub trait CampaignProgress: Sync {
    /// `done` of `total` cases checked, `failures` failed checks so far.
    fn update(&self, _done: u64, _total: u64, _failures: u64) {}
}

impl CampaignProgress for () {}

/// Minimizes a failure (while the same check still fails) and writes it.
fn found_case(
    opts: &CampaignOptions,
    check: CampaignCheck,
    case: &CampaignCase,
    index: u64,
    failure: CheckFailure,
) -> (FoundCase, Result<Option<PathBuf>, String>) {
    let small = if opts.minimize {
        minimize(case, &|c| check.run(c).is_fail())
    } else {
        case.clone()
    };
    let failure = match check.run(&small) {
        CheckOutcome::Fail(f) => f,
        _ => failure,
    };
    let size = |c: &CampaignCase| (c.scene.faces.len(), c.scene.vertices.len());
    let found = FoundCase {
        check,
        seed: opts.seed,
        index,
        failure,
        shrunk: [size(case), size(&small)],
        case: small,
    };
    let path = match &opts.out {
        Some(dir) => write_found(dir, &found)
            .map(Some)
            .map_err(|e| format!("cannot write to {}: {e}", dir.display())),
        None => Ok(None),
    };
    (found, path)
}

/// Draws and checks one case; failures are minimized and written before returning.
fn run_case(opts: &CampaignOptions, index: u64, family: CampaignFamily) -> CaseResult {
    let mut result = CaseResult {
        index,
        family,
        outcomes: Vec::new(),
        found: Vec::new(),
    };
    let Some(mut case) = campaign_case(opts.seed, family, index) else {
        return result;
    };
    if let Some(rel) = opts.eps_rel {
        case.eps = rel * epsvis_generators::bbox_diagonal(&case.scene.vertices);
    }
    for &check in &opts.checks {
        let outcome = check.run(&case);
        if let CheckOutcome::Fail(f) = &outcome {
            result.found.push(found_case(opts, check, &case, index, f.clone()));
        }
        result.outcomes.push((check, outcome));
    }
    result
}

/// Runs a campaign on the current rayon pool, the cases spread over its threads by
/// work stealing (a case that minimizes a failure does not hold the others back).
/// Each failure is minimized and written as soon as it is found; `stop` is looked at
/// before each case (a stopped campaign returns the summary of the cases done,
/// `interrupted` set). Results are reduced in campaign order, so a complete
/// campaign's summary is the same for any thread count.
pub fn run_campaign(opts: &CampaignOptions, progress: &dyn CampaignProgress, stop: &AtomicBool) -> CampaignSummary {
    let start = Instant::now();
    let indices = opts.indices();
    let total = indices.len() as u64;
    let (done, failed) = (AtomicU64::new(0), AtomicU64::new(0));
    let results: Vec<Option<CaseResult>> = indices
        .par_iter()
        .map(|&(i, f)| {
            if stop.load(Ordering::Relaxed) {
                return None;
            }
            let r = run_case(opts, i, f);
            let f = failed.fetch_add(r.found.len() as u64, Ordering::Relaxed) + r.found.len() as u64;
            progress.update(done.fetch_add(1, Ordering::Relaxed) + 1, total, f);
            Some(r)
        })
        .collect();
    let mut summary = CampaignSummary::default();
    for r in results {
        match r {
            Some(r) => summary.add(r),
            None => summary.interrupted = true,
        }
    }
    summary.elapsed = start.elapsed();
    summary
}

/// The summary as a table: one row per family × check (ran, failed, skipped,
/// judged, cases that needed the exact fallback), then the totals.
#[must_use]
pub fn campaign_table(s: &CampaignSummary) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{:<18} {:<9} {:>7} {:>6} {:>7} {:>9} {:>9}",
        "family", "check", "ran", "failed", "skipped", "judged", "fallback"
    );
    for ((family, check), p) in &s.pairs {
        let _ = writeln!(
            t,
            "{:<18} {:<9} {:>7} {:>6} {:>7} {:>9} {:>9}",
            family.name(),
            check.name(),
            p.ran,
            p.failed,
            p.skipped,
            p.judged,
            p.fallback_cases
        );
    }
    let _ = writeln!(
        t,
        "{} cases in {:.1} s ({:.1} cases/s), {} not drawn, {} failures; {} cases ({:.1}%) needed the exact fallback{}",
        s.cases,
        s.elapsed.as_secs_f64(),
        s.rate(),
        s.undrawn,
        s.failures.len(),
        s.fallback_cases,
        100.0 * s.fallback_cases as f64 / s.cases.max(1) as f64,
        if s.interrupted { " (interrupted)" } else { "" }
    );
    t
}
