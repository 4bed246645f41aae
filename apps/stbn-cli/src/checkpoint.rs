//! `--checkpoint FILE`: the generator's observer that saves the run's state every
//! `--checkpoint-every` (`stbn resume` continues from it).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use stbn_core::{Event, Flow, Observer, ResumeState};
use stbn_io::RunCheckpoint;

use crate::error::{CliError, output};
use crate::progress::Bar;

/// `--checkpoint FILE` and `--checkpoint-every`.
pub struct Checkpointing {
    pub path: PathBuf,
    pub every: Duration,
}

/// Where a run starts: afresh from this process's command line, or from a checkpoint.
pub enum Start {
    Fresh,
    Resumed(RunCheckpoint),
}

/// A checkpoint whose state is of the other generator than its arguments ask for.
pub fn mismatched() -> CliError {
    CliError::Usage(
        "the checkpoint's state is of another generator than its arguments ask for".into(),
    )
}

/// The run's observer: the progress bar, plus saving states to `--checkpoint` when due, on
/// a writer thread (the generator goes on while a checkpoint is encoded and written; a state
/// is not asked for while the last one is still being written).
pub struct Saver {
    pub bar: Bar,
    to: Option<Target>,
    state: Option<ResumeState>,
    error: Option<CliError>,
    writer: Option<std::thread::JoinHandle<Result<(), stbn_io::IoError>>>,
}

struct Target {
    path: PathBuf,
    every: Duration,
    last: Instant,
    cwd: String,
    args: Vec<String>,
}

impl Saver {
    /// Checks that the checkpoint can be written (writing the first one, with no state, on a
    /// fresh run) before anything is generated.
    pub fn new(
        checkpoint: Option<&Checkpointing>,
        quiet: bool,
        start: Start,
    ) -> Result<Self, CliError> {
        let bar = Bar::new(quiet);
        let Some(Checkpointing { path, every }) = checkpoint else {
            return Ok(Self {
                bar,
                to: None,
                state: None,
                error: None,
                writer: None,
            });
        };
        let (cwd, argv, state) = match start {
            Start::Resumed(ck) => (ck.cwd, ck.args, ck.state),
            Start::Fresh => {
                let (cwd, argv) = invocation()?;
                let first = RunCheckpoint {
                    cwd: cwd.clone(),
                    args: argv.clone(),
                    state: None,
                };
                stbn_io::write_checkpoint(path, &first).map_err(|e| {
                    CliError::Usage(format!("--checkpoint: {e}; expected a writable file"))
                })?;
                (cwd, argv, None)
            }
        };
        Ok(Self {
            bar,
            to: Some(Target {
                path: path.clone(),
                every: *every,
                last: Instant::now(),
                cwd,
                args: argv,
            }),
            state,
            error: None,
            writer: None,
        })
    }

    /// Waits for the checkpoint being written, keeping its error.
    fn join_writer(&mut self) {
        if let Some(w) = self.writer.take() {
            match w.join() {
                Ok(Ok(())) => {}
                Ok(Err(e)) => self.error = Some(output(e)),
                Err(_) => {
                    self.error = Some(CliError::Failed("the checkpoint writer failed".into()))
                }
            }
        }
    }

    /// The saved state to continue from, if any (once).
    pub fn take_state(&mut self) -> Option<ResumeState> {
        self.state.take()
    }

    /// The generator's result, with a failed checkpoint write named instead of "cancelled".
    pub fn result<T>(&mut self, r: Result<T, stbn_core::CoreError>) -> Result<T, CliError> {
        self.bar.finish();
        self.join_writer();
        match (r, self.error.take()) {
            (Err(_), Some(e)) => Err(e),
            (r, _) => Ok(r?),
        }
    }

    /// After the outputs are written: the checkpoint has served and is removed.
    pub fn done(mut self) {
        self.join_writer();
        if let Some(t) = self.to.take() {
            let _ = std::fs::remove_file(&t.path);
        }
    }
}

/// This process's folder and arguments, as a resume needs them.
fn invocation() -> Result<(String, Vec<String>), CliError> {
    let utf8 = |s: std::ffi::OsString| {
        s.into_string().map_err(|s| {
            CliError::Usage(format!(
                "--checkpoint: {} is not UTF-8; a checkpoint stores the command line as text",
                s.to_string_lossy()
            ))
        })
    };
    let cwd = std::env::current_dir()
        .map_err(|e| CliError::Failed(format!("the current folder: {e}")))?;
    let cwd = utf8(cwd.into_os_string())?;
    let args = std::env::args_os()
        .skip(1)
        .map(utf8)
        .collect::<Result<_, _>>()?;
    Ok((cwd, args))
}

impl Observer for Saver {
    fn event(&mut self, event: Event<'_>) -> Flow {
        let Event::State(state) = event else {
            return self.bar.event(event);
        };
        self.join_writer();
        if self.error.is_some() {
            return Flow::Cancel;
        }
        let Some(t) = &mut self.to else {
            return Flow::Continue;
        };
        let ck = RunCheckpoint {
            cwd: t.cwd.clone(),
            args: t.args.clone(),
            state: Some(state),
        };
        t.last = Instant::now();
        let path = t.path.clone();
        self.writer = Some(std::thread::spawn(move || {
            stbn_io::write_checkpoint(&path, &ck)
        }));
        Flow::Continue
    }

    fn wants_snapshot(&self) -> bool {
        self.bar.wants_snapshot()
    }

    fn wants_state(&self) -> bool {
        let writing = self.writer.as_ref().is_some_and(|w| !w.is_finished());
        !writing
            && self
                .to
                .as_ref()
                .is_some_and(|t| t.last.elapsed() >= t.every)
    }
}
