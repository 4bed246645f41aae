//! `stbn resume FILE`: continues a saved run with its original arguments, in its original
//! folder, to the bytes an uninterrupted run writes.

use clap::Parser;
use stbn_core::ResumeState;

use crate::args::{Cli, Command, ResumeArgs};
use crate::checkpoint::Start;
use crate::error::{CliError, input};

/// `stbn resume FILE`.
pub fn resume(a: &ResumeArgs) -> Result<(), CliError> {
    let ck = stbn_io::read_checkpoint(&a.file, a.memory_limit).map_err(input)?;
    std::env::set_current_dir(&ck.cwd).map_err(|e| {
        CliError::Usage(format!(
            "{}: the run's folder {} cannot be entered ({e})",
            a.file.display(),
            ck.cwd
        ))
    })?;
    let argv = std::iter::once("stbn".to_string()).chain(ck.args.iter().cloned());
    let cli = Cli::try_parse_from(argv).map_err(|e| {
        let first = e.render().to_string();
        CliError::Usage(format!(
            "{}: the saved arguments do not parse: {}",
            a.file.display(),
            first.lines().next().unwrap_or_default()
        ))
    })?;
    let Command::Generate(g) = cli.command else {
        return Err(CliError::Usage(format!(
            "{}: the saved command is not `stbn generate`",
            a.file.display()
        )));
    };
    if g.checkpoint.checkpoint.is_none() {
        return Err(CliError::Usage(format!(
            "{}: the saved arguments have no --checkpoint",
            a.file.display()
        )));
    }
    match &ck.state {
        Some(s) => {
            let (done, total) = s.progress();
            let of = if total > 0 {
                format!(" of {total}")
            } else {
                String::new()
            };
            let unit = match s {
                ResumeState::VoidAndCluster(_) => "ranks",
                ResumeState::Swap(_) => "swaps proposed",
            };
            outln!(
                "resuming `stbn {}`: {done}{of} {unit} done",
                ck.args.join(" ")
            );
        }
        None => outln!(
            "resuming `stbn {}`: no state saved yet, starting again",
            ck.args.join(" ")
        ),
    }
    crate::generate::run(&g, Start::Resumed(ck))
}
