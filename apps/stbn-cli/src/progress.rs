//! The generator's observer as a terminal progress bar (hidden when stderr is not a terminal).

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use stbn_core::{Event, Flow, Observer};

/// Shows phase, ranks done, rate and ETA.
pub struct Bar {
    bar: ProgressBar,
}

impl Bar {
    pub fn new(quiet: bool) -> Self {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        if quiet || !std::io::stderr().is_terminal() {
            bar.set_draw_target(ProgressDrawTarget::hidden());
        }
        bar.set_style(
            ProgressStyle::with_template(
                "{msg:>15} [{bar:40}] {percent:>3}% {human_pos}/{human_len} ranks, {per_sec}, ETA {eta}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        Self { bar }
    }

    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Observer for Bar {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::Started { total } => self.bar.set_length(total),
            Event::Phase(p) => self.bar.set_message(p.name()),
            Event::Progress { done, .. } => self.bar.set_position(done),
            Event::Snapshot { .. }
            | Event::Finished { .. }
            | Event::Checkpoint { .. }
            | Event::State(_) => {}
        }
        Flow::Continue
    }
}
