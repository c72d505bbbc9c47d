//! The `apogee` command line.

use anyhow::Result;
use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

mod aero;
mod checkcase;
mod combustion;
mod engine;
mod fly;
mod import;
mod mc;
mod outdir;
mod report;
mod sweep;

#[derive(Parser)]
#[command(
    name = "apogee",
    version,
    about = "Rocket flight simulation: how high, how fast, and where it lands"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum IntegratorArg {
    /// Embedded Runge-Kutta with error control, dense output and event location (the default).
    Adaptive,
    /// RKF45 at a constant step (0.01 s unless the mission's simulation.step says otherwise).
    Fixed,
}

#[derive(Subcommand)]
enum Command {
    /// Fly a mission once and write summary.json, trajectory.csv and events.csv.
    Fly {
        /// The mission file (TOML). See docs/mission-file.md.
        mission: PathBuf,
        /// Output directory (created if missing).
        #[arg(long, short, default_value = "out")]
        out: PathBuf,
        /// Override the mission's simulation.integrator.
        #[arg(long, value_enum)]
        integrator: Option<IntegratorArg>,
        /// Override the mission's trajectory output rate during the ascent (samples per second; default 20).
        #[arg(long)]
        output_rate: Option<f64>,
        /// Override the mission's trajectory output rate under parachutes (samples per second; default 1).
        #[arg(long)]
        descent_output_rate: Option<f64>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Write the mission's aerodynamic table: aero.csv over Mach and angle of attack (RASAero II's columns,
    /// power off and on), stability.csv over Mach (normal-force slope, centre of pressure, static margin full
    /// and empty, pitch and roll damping) and SVG plots.
    Aero {
        /// The mission file (TOML).
        mission: PathBuf,
        /// Output directory (created if missing).
        #[arg(long, short, default_value = "out")]
        out: PathBuf,
        /// Highest Mach number of the table.
        #[arg(long, default_value_t = 3.0)]
        max_mach: f64,
        /// Largest angle of attack written to aero.csv, degrees (the table itself goes to 180).
        #[arg(long, default_value_t = 20.0)]
        max_alpha: f64,
    },
    /// Fly a mission N times with the dispersions and noise of its [[dispersion]] and [[noise]] entries, in
    /// parallel; write flights.csv, nominal.csv (mean, sd, min, max over time), landing.json (CEP circles,
    /// ellipses), landing.kml and plots. The same seed gives the same results whatever the thread count.
    Mc {
        /// The mission file (TOML) with its dispersions.
        mission: PathBuf,
        /// Number of flights.
        #[arg(short = 'n', long, default_value_t = 1000)]
        flights: u64,
        /// Seed of the random draws.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Output directory (created if missing).
        #[arg(long, short, default_value = "out/mc")]
        out: PathBuf,
        /// Continue a stopped run in --out (its finished flights are kept).
        #[arg(long, conflicts_with = "force")]
        resume: bool,
        /// Replace an earlier run in --out (its files are removed first).
        #[arg(long)]
        force: bool,
        /// Run only shard K of M (K/M) of the flights; combine the shards with `apogee merge`.
        #[arg(long)]
        shard: Option<String>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Flights per block: the unit of resumption and of sharding (part of the run, like the seed).
        #[arg(long, default_value_t = apogee_montecarlo::runner::BLOCK)]
        block: u64,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Combine the shard directories of one `apogee mc --shard` run into its results, identical to one run's.
    Merge {
        /// Output directory for the results.
        #[arg(long, short)]
        out: PathBuf,
        /// The shards' output directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Import an OpenRocket design (.ork) into a mission file you can read and edit; what cannot be carried
    /// over is listed.
    Import {
        /// The OpenRocket file (.ork: zipped or plain XML).
        design: PathBuf,
        /// The mission file to write.
        #[arg(long, short)]
        out: PathBuf,
        /// A folder of thrust curves (.eng, .rse; OpenRocket's motor database or a plain folder): each motor
        /// the design names is found there by its OpenRocket motor digest (else its designation).
        #[arg(long)]
        motors: Option<PathBuf>,
        /// The simulation (or motor configuration) to reproduce, by name; default: the design's default
        /// configuration.
        #[arg(long)]
        config: Option<String>,
    },
    /// Fire a hybrid engine file (N2O tank, injector, fuel grain, chamber, nozzle) and write engine.csv (every
    /// time series), summary.json and plots.
    Engine {
        /// The engine file (TOML). See docs/engine-file.md.
        engine: PathBuf,
        /// Output directory (created if missing).
        #[arg(long, short, default_value = "out/engine")]
        out: PathBuf,
        /// Time step, s (default: the engine file's, 0.01 s unless it says otherwise).
        #[arg(long)]
        step: Option<f64>,
        /// A measured firing (CSV with time_s and any of thrust_n, tank_pressure_pa, oxidizer_mass_kg) to
        /// plot the model against.
        #[arg(long)]
        measured: Option<PathBuf>,
        /// Print nothing but errors.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Choose the safest launch: a Monte Carlo cell for every wind case and rail setting of the mission's
    /// [sweep] (or the options), the probability of landing outside the keep-in area or in a keep-out zone,
    /// and per wind the rail elevation and azimuth that minimise it, found by an optimiser; writes
    /// cells.csv, recommendations.csv, heat maps, a landing map, sweep.kml and sweep.json.
    Sweep(Box<sweep::SweepArgs>),
    /// Write one self-contained HTML report (report.html, viewable without network access) of an output
    /// folder of `fly`, `mc`, `engine` or `sweep`: the summary, plots, landing maps, tables and the inputs
    /// that produced them.
    Report {
        /// The output folder of `apogee fly`, `mc`, `engine` or `sweep`.
        dir: PathBuf,
        /// The HTML file to write (default: DIR/report.html).
        #[arg(long, short)]
        out: Option<PathBuf>,
    },
    /// Chemical equilibrium of a propellant pair (NASA RP-1311's method): chamber temperature, molar mass,
    /// gamma, c*, thrust coefficient and specific impulse, for one point or a CSV grid over O/F and pressure.
    Combustion(Box<combustion::CombustionArgs>),
    /// Run one of NASA's 6-DOF check-cases (NASA/TM-2015-218675, atmospheric cases 1-10), write its time
    /// history with the NASA columns, and compare it with the NASA tools' trajectories when the reference
    /// data is found.
    Checkcase {
        /// Case number, 1 to 10, or 17 (two-stage rocket to orbit; needs the reference folder's models).
        case: u32,
        /// Output directory (created if missing).
        #[arg(long, short, default_value = "out")]
        out: PathBuf,
        /// The reference-data folder holding nesc/ (default: $APOGEE_REFERENCE_DIR, or else the first
        /// shared/reference in the current directory or its parents).
        #[arg(long)]
        reference: Option<PathBuf>,
    },
}

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}

/// Parse the command line; a misspelt subcommand gets the nearest ones suggested (clap suggests by
/// similarity of prefixes, which misses transpositions such as `fyl` for `fly`).
fn parse_command_line() -> Cli {
    use clap::CommandFactory;
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) if e.kind() == clap::error::ErrorKind::InvalidSubcommand => {
            let typed = args
                .get(1)
                .map(|a| a.to_string_lossy().into_owned())
                .unwrap_or_default();
            let names: Vec<String> = Cli::command()
                .get_subcommands()
                .map(|c| c.get_name().to_string())
                .collect();
            let near = nearest_names(&typed, &names);
            if near.is_empty() {
                e.exit()
            }
            let quoted: Vec<String> = near.iter().map(|n| format!("'{n}'")).collect();
            eprintln!(
                "error: unrecognized subcommand '{typed}'\n\n  tip: a similar subcommand exists: {}\n\nUsage: apogee \
                 <COMMAND>\n\nFor more information, try '--help'.",
                quoted.join(" or ")
            );
            std::process::exit(2)
        }
        Err(e) => e.exit(),
    }
}

/// The names within two edits of `typed` (optimal string alignment distance: insertions, deletions,
/// substitutions and transpositions of adjacent letters), nearest first; `typed` a prefix of a name counts too.
fn nearest_names(typed: &str, names: &[String]) -> Vec<String> {
    let typed = typed.to_lowercase();
    let mut scored: Vec<(usize, &String)> = names
        .iter()
        .filter_map(|n| {
            let d = strsim::osa_distance(&typed, n);
            let prefix = typed.len() >= 2 && n.starts_with(&typed);
            (d <= 2 && d < n.len().max(typed.len()) || prefix)
                .then_some((if prefix { 0 } else { d }, n))
        })
        .collect();
    scored.sort();
    scored.into_iter().map(|(_, n)| n.clone()).collect()
}

fn run() -> Result<()> {
    match parse_command_line().command {
        Command::Fly {
            mission,
            out,
            integrator,
            output_rate,
            descent_output_rate,
            quiet,
        } => fly::fly(
            mission,
            out,
            integrator,
            output_rate,
            descent_output_rate,
            quiet,
        ),
        Command::Checkcase {
            case,
            out,
            reference,
        } => checkcase::checkcase(case, out, reference),
        Command::Import {
            design,
            out,
            motors,
            config,
        } => import::import(design, out, motors, config),
        Command::Mc {
            mission,
            flights,
            seed,
            out,
            resume,
            force,
            shard,
            threads,
            block,
            quiet,
        } => {
            let _lock = outdir::prepare(&out, apogee_report::html::Kind::MonteCarlo, force)?;
            mc::mc(
                mission, flights, seed, out, resume, shard, threads, block, quiet,
            )
        }
        Command::Merge { out, dirs, quiet } => {
            let _lock = outdir::prepare(&out, apogee_report::html::Kind::MonteCarlo, false)?;
            mc::merge(dirs, out, quiet)
        }
        Command::Report { dir, out } => report::run(dir, out),
        Command::Sweep(args) => sweep::run(*args),
        Command::Combustion(args) => combustion::run(*args),
        Command::Engine {
            engine,
            out,
            step,
            measured,
            quiet,
        } => {
            let _lock = outdir::prepare(&out, apogee_report::html::Kind::Engine, false)?;
            engine::run(engine, out, step, measured, quiet)
        }
        Command::Aero {
            mission,
            out,
            max_mach,
            max_alpha,
        } => aero::aero(mission, out, max_mach, max_alpha),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn misspelt_subcommands_find_their_name() {
        let names: Vec<String> = ["fly", "mc", "merge", "sweep", "report", "engine"]
            .map(String::from)
            .to_vec();
        assert_eq!(super::nearest_names("fyl", &names), vec!["fly"]);
        assert_eq!(super::nearest_names("swep", &names), vec!["sweep"]);
        assert!(super::nearest_names("xyzzy", &names).is_empty());
    }
}
