//! The swap optimizer: a validated configuration, and the loop that proposes, scores and
//! accepts swaps.

use std::time::{Duration, Instant};

use super::options::{Annealing, Checkpoint, Init, Startup, SwapOutcome, SwapScope};
use super::screen::Screen;
use super::strata::Strata;
use super::{Distance, Energy, SampleSpace};
use crate::progress::proceed;
use crate::rng::SplitMix64;
use crate::{AxisGroups, CoreError, Event, Observer, ResumeState, Shape, SwapState, VectorMask};

/// The share of a time budget the initial values may take: past it, a cheaper start is
/// taken ([`Startup::init`]), so that swaps get the rest.
pub const START_SHARE: f64 = 0.6;

/// A checked swap-optimization configuration.
#[derive(Debug, Clone)]
pub struct SwapOptimizer {
    pub(super) shape: Shape,
    pub(super) groups: AxisGroups,
    pub(super) space: SampleSpace,
    pub(super) energy: Energy,
    pub(super) seed: u64,
    pub(super) scope: SwapScope,
    pub(super) stratified_time: bool,
    pub(super) max_swaps: Option<u64>,
    pub(super) time_budget: Option<Duration>,
    pub(super) energy_target: Option<f64>,
    pub(super) annealing: Option<Annealing>,
    pub(super) checkpoint_every: Duration,
    pub(super) resync_every: u64,
    pub(super) sigma: Vec<f64>,
    pub(super) value_sigma: f64,
    pub(super) distance: Distance,
    pub(super) init: Init,
    pub(super) channel_weight: f64,
    /// Whether proposals get the quick look first (off only in tests: same decisions).
    pub(super) screen: bool,
}

impl SwapOptimizer {
    /// Shape of the mask.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// Axis groups.
    pub fn groups(&self) -> &AxisGroups {
        &self.groups
    }

    /// The sample space.
    pub fn space(&self) -> &SampleSpace {
        &self.space
    }

    /// The energy function.
    pub fn energy(&self) -> &Energy {
        &self.energy
    }

    /// σ per axis.
    pub fn sigma(&self) -> &[f64] {
        &self.sigma
    }

    /// σ of the value term.
    pub fn value_sigma(&self) -> f64 {
        self.value_sigma
    }

    /// Weight of the per-channel terms (0: the joint term alone).
    pub fn channel_weight(&self) -> f64 {
        self.channel_weight
    }

    /// Value distance.
    pub fn distance(&self) -> Distance {
        self.distance
    }

    /// Seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The swap count used when no budget is given: 0.001·N², NVIDIA's.
    pub fn default_swaps(&self) -> u64 {
        let n = self.shape.cells() as u64;
        (n.saturating_mul(n) / 1000).max(1)
    }

    /// How the values start.
    pub fn init(&self) -> Init {
        self.init
    }

    /// The time the whole run may take, start included, if one was set.
    pub fn time_budget(&self) -> Option<Duration> {
        self.time_budget
    }

    /// Runs until a budget is spent (swap count, time, energy target; without a swap count
    /// or time budget at most 0.001·N² swaps) or the observer cancels. Checkpoints go to the observer as
    /// [`Event::Checkpoint`] and into the outcome. Deterministic for a seed: one thread, one
    /// random stream, so a swap budget gives the same bytes everywhere, and a time budget
    /// gives a prefix of that same sequence. A time budget bounds the whole run, start
    /// included: where the configured start would take more than [`START_SHARE`] of it, a
    /// cheaper one is taken ([`SwapOutcome::startup`] says which).
    pub fn optimize(&self, observer: &mut dyn Observer) -> Result<SwapOutcome, CoreError> {
        self.dispatch(None, observer)
    }

    /// Continues the run that sent `state` (same configuration): with a swap budget, to the
    /// bytes it would have given; time budgets count the time before the stop too.
    pub fn resume(
        &self,
        state: SwapState,
        observer: &mut dyn Observer,
    ) -> Result<SwapOutcome, CoreError> {
        state.check(self.shape.cells(), self.space.dim())?;
        self.dispatch(Some(state), observer)
    }

    fn dispatch(
        &self,
        state: Option<SwapState>,
        observer: &mut dyn Observer,
    ) -> Result<SwapOutcome, CoreError> {
        match self.space.dim() {
            1 => self.run::<1>(state, observer),
            2 => self.run::<2>(state, observer),
            3 => self.run::<3>(state, observer),
            _ => self.run::<4>(state, observer),
        }
    }

    fn run<const D: usize>(
        &self,
        resume: Option<SwapState>,
        observer: &mut dyn Observer,
    ) -> Result<SwapOutcome, CoreError> {
        let start = Instant::now();
        let n = self.shape.cells();
        let d = D;
        // Without a swap count or a time budget, NVIDIA's 0.001·N² swaps bound the run (an
        // energy target alone could be out of reach).
        let max_swaps = match (self.max_swaps, self.time_budget) {
            (Some(m), _) => m,
            (None, None) => self.default_swaps(),
            (None, Some(_)) => u64::MAX,
        };
        let total = if max_swaps == u64::MAX { 0 } else { max_swaps };
        proceed(observer.event(Event::Started { total }))?;
        let fresh = resume.is_none();
        let mut init = None;
        let st = match resume {
            Some(st) => st,
            None => {
                // Under a time budget the start takes at most its share of it.
                let deadline = self.time_budget.map(|b| start + b.mul_f64(START_SHARE));
                let (values, took) = self.values_by(deadline);
                init = Some(took);
                SwapState {
                    energy: 0.0,
                    values,
                    local: Vec::new(),
                    rng: SplitMix64::new(self.seed, 0x5A_0002).state(),
                    proposed: 0,
                    accepted: 0,
                    temperature: self.annealing.map(|a| a.start),
                    trace: Vec::new(),
                    elapsed: Duration::ZERO,
                    next_checkpoint: Duration::ZERO,
                }
            }
        };
        let values_time = if fresh {
            start.elapsed()
        } else {
            Duration::ZERO
        };
        let mut values: Vec<[f32; D]> = super::arrays::as_arrays(&st.values);
        // The quick look decides only where the exact path would reject outright (no
        // annealing: its random acceptance needs every exact delta).
        let mut screen = (self.screen && self.annealing.is_none())
            .then(|| Screen::new(&self.energy, &values))
            .flatten();
        let local_energies = |values: &[[f32; D]], screen: Option<&Screen<D>>| match screen {
            Some(sc) => sc.local_energies(&self.energy, values),
            None => self.energy.local_energies(values),
        };
        // Each cell's energy, so a proposal needs only the new values' terms.
        let (mut local, mut energy) = if fresh {
            let local = local_energies(&values, screen.as_ref());
            let energy = local.iter().sum();
            (local, energy)
        } else {
            (st.local, st.energy)
        };
        let startup = Startup {
            values: values_time,
            energies: start.elapsed() - values_time,
            init,
        };
        let (mut buf_p, mut buf_q) = (Vec::new(), Vec::new());
        let mut strata = self
            .stratified_time
            .then(|| Strata::new(&self.shape, &self.space, &values));
        let mut rng = SplitMix64::from_state(st.rng);
        let mut coords = vec![0usize; self.shape.ndim()];
        let (mut cp, mut cq) = (coords.clone(), coords.clone());
        let mut trace = st.trace;
        let (mut proposed, mut accepted) = (st.proposed, st.accepted);
        let mut temperature = st.temperature;
        let mut next_checkpoint = st.next_checkpoint;
        loop {
            if proposed % 256 == 0 || proposed >= max_swaps {
                let elapsed = st.elapsed + start.elapsed();
                let done = proposed >= max_swaps
                    || self.time_budget.is_some_and(|t| elapsed >= t)
                    || self.energy_target.is_some_and(|e| energy <= e)
                    || n < 2;
                if elapsed >= next_checkpoint || done {
                    let c = Checkpoint {
                        elapsed,
                        proposed,
                        accepted,
                        energy,
                    };
                    trace.push(c);
                    proceed(observer.event(Event::Checkpoint {
                        elapsed,
                        swaps: proposed,
                        accepted,
                        energy,
                    }))?;
                    proceed(observer.event(Event::Progress {
                        done: proposed.min(total),
                        total,
                    }))?;
                    next_checkpoint = elapsed + self.checkpoint_every;
                }
                if done {
                    break;
                }
                if observer.wants_state() {
                    let state = SwapState {
                        values: values.iter().flatten().copied().collect(),
                        local: local.clone(),
                        energy,
                        rng: rng.state(),
                        proposed,
                        accepted,
                        temperature,
                        trace: trace.clone(),
                        elapsed,
                        next_checkpoint,
                    };
                    proceed(observer.event(Event::State(ResumeState::Swap(state))))?;
                }
            }
            if proposed > 0 && proposed % self.resync_every == 0 {
                // The incremental updates round; start again from the exact energies.
                local = local_energies(&values, screen.as_ref());
                energy = local.iter().sum();
            }
            let (p, q) = self.draw(&mut rng);
            proposed += 1;
            if p == q || values[p] == values[q] {
                continue;
            }
            if let Some(st) = &strata
                && !st.allows(&values, p, q)
            {
                continue;
            }
            let e = &self.energy;
            let (vp, vq) = (values[p], values[q]);
            if let Some(sc) = &screen {
                self.shape.coords(p, &mut cp);
                self.shape.coords(q, &mut cq);
                if sc.rejects(e, (&cp, &cq), (&vp, &vq), (local[p], local[q])) {
                    continue;
                }
            }
            let ((a, wpq), (b, _)) = match &screen {
                // cp and cq hold p's and q's coordinates.
                Some(sc) => (
                    sc.exact_sum(e, sc.index(&cp), &vq, q, &mut buf_p),
                    sc.exact_sum(e, sc.index(&cq), &vp, p, &mut buf_q),
                ),
                None => (
                    e.window_sum(&values, p, &vq, q, &mut coords, &mut buf_p),
                    e.window_sum(&values, q, &vp, p, &mut coords, &mut buf_q),
                ),
            };
            let pair = (wpq * e.term(&vp, &vq)) as f64;
            let delta = 2.0 * ((a - (local[p] - pair)) + (b - (local[q] - pair)));
            let accept =
                delta < 0.0 || temperature.is_some_and(|t| rng.next_f64() < (-delta / t).exp());
            if let (Some(t), Some(a)) = (temperature.as_mut(), self.annealing) {
                *t *= a.decay;
            }
            if accept {
                // Neighbours lose their term with the old value and gain the new one.
                for &(r, w, t) in &buf_p {
                    local[r] += t as f64 - (w * e.term(&vp, &values[r])) as f64;
                }
                for &(r, w, t) in &buf_q {
                    local[r] += t as f64 - (w * e.term(&vq, &values[r])) as f64;
                }
                local[p] = a + pair;
                local[q] = b + pair;
                values.swap(p, q);
                if let Some(sc) = &mut screen {
                    sc.set(&cp, values[p]);
                    sc.set(&cq, values[q]);
                }
                if let Some(st) = &mut strata {
                    st.swapped(&values, p, q);
                }
                energy += delta;
                accepted += 1;
            }
        }
        proceed(observer.event(Event::Finished {
            elapsed: st.elapsed + start.elapsed(),
        }))?;
        Ok(SwapOutcome {
            mask: VectorMask::new(self.shape.dims(), d, values.into_iter().flatten().collect())?,
            trace,
            startup,
        })
    }
}
