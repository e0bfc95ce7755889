//! The `flexfly` command line: parses arguments, dispatches to one module per command
//! ([`cli`]) and maps errors to exit codes.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "flexfly",
    version,
    about = "Time-domain flight simulation of a flexible forward-swept-wing aircraft (body-freedom flutter, aeroelastic divergence)"
)]
struct Cli {
    /// Override a scenario value before validation, e.g. --set aircraft.wing_position=0.33 (repeatable)
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE", global = true)]
    set: Vec<String>,
    /// Fly the scenario's aircraft without its [control] loop (the same as --set control.closed=false)
    #[arg(long = "open-loop", global = true)]
    open_loop: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Eigenvalues, damping and mode shapes at one speed
    Modes(cli::modes::Args),
    /// Flutter and divergence speeds, static margin, and which instability is critical
    Stability(cli::stability::Args),
    /// The paper aircraft's flutter and divergence under quasi-steady, unsteady (lag states) and
    /// p-k (Theodorsen) aerodynamics, side by side
    Compare(cli::compare::Args),
    /// Root locus over V/V_DC with mode labels and the uncoupled modes
    Locus(cli::locus::Args),
    /// Gain and phase margins of the control loop broken at each actuator input, over speed,
    /// against MIL-F-9490D (+-6 dB / +-45 deg up to the limit speed)
    Margins(cli::margins::Args),
    /// An LQR law for the control surfaces at the scenario's speed (weights on named outputs),
    /// written as a [control.law] the scenario can fly, with what it does to the first
    /// instability over speed
    Design(cli::design::Args),
    /// Check the eigenvalues against modes identified (ERA) from a simulated free response
    Validate(cli::validate::Args),
    /// Modes from a time history in a CSV file (any source): ERA on a free decay, NExT-ERA on a
    /// turbulence response, order by a stabilization diagram
    Identify(cli::identify::Args),
    /// A simulated subcritical flight-test programme: free decays (ERA) or turbulence responses
    /// (NExT-ERA) with sensor noise at each speed, damping against speed, and the flutter speed
    /// predicted from them
    FlightTest(cli::flight_test::Args),
    /// The tuned discrete gust (CS-25.341(a)): 1-cosine gusts of U_ds(H) over the gradient
    /// range, each output's worst peak and the gradient that gives it, in parallel
    GustLoads(cli::gust_loads::Args),
    /// Continuous turbulence in the frequency domain: exact transfer functions from the gust to
    /// every output, output PSDs, A-bar (RMS per unit RMS gust) and N0
    Turbulence(cli::turbulence::Args),
    /// Stability over a swept scenario key (1-D), or a map over two keys (2-D), in parallel
    Sweep(cli::sweep::Args),
    /// Join the JSON of `sweep --shard K/N` runs into the unsharded sweep's JSON
    Merge(cli::merge::Args),
    /// Write the scenario's paper aircraft as a model file (Roger form), to run as `[model] file`
    ExportModel(cli::export_model::Args),
    /// Integrate a perturbed flight in time (initial disturbance and gusts)
    Simulate(cli::simulate::Args),
    /// Print the completion script for a shell (bash, zsh, fish, elvish, powershell)
    Completions(cli::completions::Args),
    /// Print the manual page, or write one page per command into a directory
    Man(cli::man::Args),
}

impl Command {
    /// Runs the command with the `--set` overrides `set`.
    fn run(self, set: &[String]) -> anyhow::Result<ExitCode> {
        use cli::*;
        match self {
            Command::Modes(a) => modes::run(a, set),
            Command::Stability(a) => stability::run(a, set),
            Command::Compare(a) => compare::run(a, set),
            Command::Locus(a) => locus::run(a, set),
            Command::Margins(a) => margins::run(a, set),
            Command::Design(a) => design::run(a, set),
            Command::Validate(a) => validate::run(a, set),
            Command::Identify(a) => identify::run(a, set),
            Command::FlightTest(a) => flight_test::run(a, set),
            Command::GustLoads(a) => gust_loads::run(a, set),
            Command::Turbulence(a) => turbulence::run(a, set),
            Command::Sweep(a) => sweep::run(a, set),
            Command::Merge(a) => merge::run(a, set),
            Command::ExportModel(a) => export_model::run(a, set),
            Command::Simulate(a) => simulate::run(a, set),
            Command::Completions(a) => completions::run(a),
            Command::Man(a) => man::run(a),
        }
    }
}

fn main() -> ExitCode {
    cli::exit::install_signal_cleanup();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return cli::exit::parse_error(e),
    };
    // Every output file waits as its temporary until the whole command has succeeded (its
    // text written too): a failure at any point, even on stdout, leaves every file as it was.
    flexfly::io::hold_outputs();
    let mut set = cli.set;
    if cli.open_loop {
        set.push("control.closed=false".into());
    }
    let (code, finished) = match cli.command.run(&set) {
        Ok(code) => (code, true),
        // A closed pipe ends the command quietly: what it finished stands.
        Err(e) => {
            let code = cli::exit::fail(&e);
            (code, code == ExitCode::SUCCESS)
        }
    };
    if !finished {
        flexfly::io::discard_outputs();
        return code;
    }
    match flexfly::io::commit_outputs() {
        Ok(()) => code,
        Err(e) => cli::exit::fail(&e.into()),
    }
}
