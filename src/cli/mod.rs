//! The subcommands of `epsvis`, one module each; [`Command`] lists them and [`run`]
//! dispatches. A subcommand module exposes an `Args` struct (clap derive) and a
//! `run(&Args) -> Result<(), CliError>`.

pub mod bench;
pub mod bench_shadow;
pub mod bench_soft;
#[cfg(feature = "harness")]
pub mod campaign;
#[cfg(feature = "harness")]
pub mod chart;
pub mod inspect;
pub mod shadow;
pub mod shadow_soft;
pub mod stability;

use clap::{Parser, Subcommand};
use std::io::Write;

/// Robust ε-visibility (Duguet, INRIA RR-5167): scenes, fat-ray predicates, shadows.
#[derive(Debug, Parser)]
#[command(name = "epsvis", version, about)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Counts, connectivity, repairs and ε-degeneracies of an OBJ scene.
    Inspect(inspect::Args),
    /// Benchmarks: `bench cast` measures fat-ray casting (grid, BVH, brute force).
    Bench(bench::Args),
    /// Sharp shadows of a point or directional light: graph.json, mesh.obj, shadows.svg.
    Shadow(shadow::Args),
    /// Stability maps: PNGs of casting outcomes over perturbations of degenerate rays.
    Stability(stability::Args),
    /// A differential campaign: every generator family against every check, sharded,
    /// failures minimized into corpus/found.
    #[cfg(feature = "harness")]
    Campaign(campaign::Args),
    /// The speed–accuracy chart: every method's time and its accuracy against the oracle.
    #[cfg(feature = "harness")]
    Chart(chart::Args),
}

/// Why a subcommand failed (reported on one line, exit code 2).
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The scene could not be loaded or analysed.
    #[error("{0}")]
    Scene(#[from] epsvis::SceneError),
    /// An option has an unusable value.
    #[error("{0}")]
    Invalid(String),
    /// A campaign found this many failures (exit code 1).
    #[cfg_attr(not(feature = "harness"), allow(dead_code))]
    #[error("{0} failures found")]
    Failed(usize),
    /// A campaign was interrupted after this many cases (exit code 130).
    #[cfg_attr(not(feature = "harness"), allow(dead_code))]
    #[error("interrupted after {0} cases")]
    Interrupted(u64),
}

impl CliError {
    /// The process exit code: 1 for failures found, 130 for an interruption, 2 for
    /// everything else (bad options, unreadable or invalid input).
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Failed(_) => 1,
            CliError::Interrupted(_) => 130,
            _ => 2,
        }
    }
}

/// Runs the chosen subcommand.
pub fn run(cli: &Cli) -> Result<(), CliError> {
    match &cli.command {
        Command::Inspect(args) => inspect::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Shadow(args) => shadow::run(args),
        Command::Stability(args) => stability::run(args),
        #[cfg(feature = "harness")]
        Command::Campaign(args) => campaign::run(args),
        #[cfg(feature = "harness")]
        Command::Chart(args) => chart::run(args),
    }
}

/// A clap error on one line: its first paragraph, without the `error: ` prefix.
pub fn usage_error(e: &clap::Error) -> String {
    if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        let names: Vec<String> = <Cli as clap::CommandFactory>::command()
            .get_subcommands()
            .map(|c| c.get_name().to_owned())
            .collect();
        return format!("a subcommand is required: {}", names.join(", "));
    }
    let text = e.to_string();
    let paragraph: Vec<&str> = text
        .lines()
        .map(str::trim)
        .skip_while(|l| l.is_empty())
        .take_while(|l| !l.is_empty())
        .collect();
    let line = paragraph.join(" ");
    line.strip_prefix("error: ").unwrap_or(&line).to_owned()
}

/// Writes the output; a closed pipe (`| head`) is not an error.
pub fn emit(text: &str) -> Result<(), CliError> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(CliError::Invalid(format!("cannot write the output: {e}")))
        }
        _ => Ok(()),
    }
}

/// Parses a positive finite number (for ε and other tolerances).
pub fn positive_number(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        Ok(x) => Err(format!("{x} is not a positive finite number")),
        Err(_) => Err(format!("`{text}` is not a number")),
    }
}
