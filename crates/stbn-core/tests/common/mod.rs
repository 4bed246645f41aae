//! Helpers shared by the integration tests.

use stbn_core::{Event, Flow, Observer, ResumeState};

/// Keeps every state a run sends (asking for one at every safe point).
#[derive(Default)]
pub struct Keep(pub Vec<ResumeState>);

impl Observer for Keep {
    fn event(&mut self, event: Event<'_>) -> Flow {
        if let Event::State(s) = event {
            self.0.push(s);
        }
        Flow::Continue
    }
    fn wants_state(&self) -> bool {
        true
    }
}
