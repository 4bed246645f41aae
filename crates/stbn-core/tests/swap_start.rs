//! Where the swap optimizer's values start: the configured start without a budget, a cheaper
//! one where a time budget leaves no room for it, and the report of which was taken.

use std::time::Duration;

use stbn_core::swap::{Init, SampleSpace, SwapOptimizerBuilder};
use stbn_core::{Event, Flow, Observer, ResumeState, Silent};

fn vec2(dims: &[usize]) -> SwapOptimizerBuilder {
    SwapOptimizerBuilder::new(dims, SampleSpace::Uniform(2)).seed(4)
}

/// Channel `c` of interleaved values, ranked.
fn channel_ranks(values: &[f32], d: usize, c: usize) -> Vec<usize> {
    let ch: Vec<f32> = values.iter().skip(c).step_by(d).copied().collect();
    let mut order: Vec<usize> = (0..ch.len()).collect();
    order.sort_by(|&a, &b| ch[a].total_cmp(&ch[b]));
    let mut rank = vec![0; ch.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r;
    }
    rank
}

#[test]
fn without_a_budget_the_configured_start_is_taken() {
    let opt = vec2(&[16, 16, 8]).max_swaps(100).build().unwrap();
    assert_eq!(opt.init(), Init::StbnChannels);
    let out = opt.optimize(&mut Silent).unwrap();
    assert_eq!(out.startup.init, Some(Init::StbnChannels));
    assert!(out.startup.values > Duration::ZERO && out.startup.energies > Duration::ZERO);
    // The run's first energy is that of the configured start's values.
    let e = opt.energy().total(&opt.initial_values());
    assert!((out.trace[0].energy - e).abs() <= 1e-9 * e);
}

#[test]
fn a_budget_too_short_for_void_and_cluster_starts_stratified() {
    // 64×64×16 ranks take far longer than 60 % of a millisecond anywhere.
    let opt = vec2(&[64, 64, 16])
        .time_budget(Duration::from_millis(1))
        .build()
        .unwrap();
    let out = opt.optimize(&mut Silent).unwrap();
    assert_eq!(out.startup.init, Some(Init::Stratified));
    let stratified = vec2(&[64, 64, 16]).init(Init::Stratified).build().unwrap();
    let e = stratified.energy().total(&stratified.initial_values());
    assert!((out.trace[0].energy - e).abs() <= 1e-9 * e);
}

#[test]
fn shifted_channels_are_channel_zero_moved_around_the_torus() {
    let dims = [16usize, 12, 6];
    let opt = vec2(&dims).init(Init::StbnShifted).build().unwrap();
    let values = opt.initial_values();
    let (r0, r1) = (channel_ranks(&values, 2, 0), channel_ranks(&values, 2, 1));
    assert_ne!(r0, r1);
    let n: usize = dims.iter().product();
    let at = |x: usize, y: usize, z: usize| x + dims[0] * (y + dims[1] * z);
    // Some shift (sx, sy, sz) maps channel 0's ranks onto channel 1's.
    let found = (0..n).any(|s| {
        let (sx, sy, sz) = (s % 16, s / 16 % 12, s / 192);
        (0..n).all(|i| {
            let (x, y, z) = (i % 16, i / 16 % 12, i / 192);
            r1[i] == r0[at((x + sx) % 16, (y + sy) % 12, (z + sz) % 6)]
        })
    });
    assert!(found, "channel 1 is no torus shift of channel 0");
    // The start is still uniform on each channel: every rank once.
    let mut sorted = r1.clone();
    sorted.sort_unstable();
    assert!(sorted.iter().enumerate().all(|(i, &r)| i == r));
}

/// Keeps the first state the run sends and stops it there.
struct StopAtState(Option<ResumeState>);

impl Observer for StopAtState {
    fn event(&mut self, event: Event<'_>) -> Flow {
        if let Event::State(s) = event {
            self.0 = Some(s);
            return Flow::Cancel;
        }
        Flow::Continue
    }
    fn wants_state(&self) -> bool {
        self.0.is_none()
    }
}

#[test]
fn a_resumed_run_redoes_no_start() {
    let opt = vec2(&[16, 16, 4]).max_swaps(2000).build().unwrap();
    let mut stop = StopAtState(None);
    assert!(opt.optimize(&mut stop).is_err());
    let Some(ResumeState::Swap(state)) = stop.0 else {
        panic!("no swap state sent");
    };
    let out = opt.resume(state, &mut Silent).unwrap();
    assert_eq!(out.startup.init, None);
    assert_eq!(out.startup.values, Duration::ZERO);
}
