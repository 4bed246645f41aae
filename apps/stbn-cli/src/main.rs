//! `stbn`: generate spatiotemporal blue noise masks and report their quality.

/// `println!` that ignores a closed stdout (e.g. piped into `head`) instead of panicking.
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

mod analyze;
mod args;
mod checkpoint;
mod compare;
mod convert;
mod error;
mod experiment;
mod generate;
mod progress;
mod quality;
mod resume;
mod staging;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    staging::install_interrupt_handler();
    let cli = match args::Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind as K;
            if matches!(e.kind(), K::ValueValidation | K::InvalidValue) {
                // One line naming the value and what was expected (clap adds a help hint).
                let text = e.render().to_string();
                let lines: Vec<&str> = text
                    .lines()
                    .map(str::trim)
                    .filter(|l| !l.is_empty() && !l.starts_with("For more information"))
                    .collect();
                eprintln!("{}", lines.join("; "));
                return ExitCode::from(2);
            }
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    if let Err(e) = stbn_core::cpu::check_env() {
        eprintln!("error: {e}");
        return ExitCode::from(2);
    }
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

fn run(cli: args::Cli) -> Result<(), error::CliError> {
    match cli.command {
        args::Command::Generate(a) => generate::run(&a, checkpoint::Start::Fresh),
        args::Command::Analyze(a) => analyze::run(&a),
        args::Command::Compare(a) => compare::run(&a),
        args::Command::Convert(a) => convert::run(&a),
        args::Command::Experiment(a) => experiment::run(&a),
        args::Command::Resume(a) => resume::resume(&a),
    }
}
