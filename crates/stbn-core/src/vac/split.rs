//! A search split between two threads ([`super::parts`]): relaxation step by step and
//! phases 1 to 3 in batches of steps ([`super::batch`]), each part in step with the other. The leading part talks to the observer,
//! keeps the removal order and the ranks, and gathers the other part's words for a state.
//! A fresh run comes here once phase 1 has ended beside phase 2 on one thread (a state that
//! [`super::incremental`] hands over); a resumed one whose phase 1 is unfinished runs it first.

use std::sync::mpsc::{self, Receiver, Sender};

use super::parts::{Exchange, Link, Split, StopOnPanic};
use super::search::{Relax, Search};
use super::simd::{Isa, Job, dispatch};
use super::tree::MinTree;
use super::tree::Part;
use super::window::Window;
use super::words::Words;
use super::{Taken, batch, relax_limit};
use crate::progress::proceed;
use crate::{CoreError, Event, Observer, Phase, ResumeState, VacState, VoidAndCluster};

/// Ranks between progress reports (and chances to cancel or save a state).
const REPORT_EVERY: usize = 1024;
/// Initial-pattern cells whose kernels are added between two reports (a few milliseconds
/// at σ 1.9 in 3-D).
const PATTERN_PIECE: usize = 4096;

/// A leader's command, sent with its candidate: both parts hand over their words.
const SEND_STATE: u64 = 1;

/// Runs a split search from the start or from `resume`: the removal order of phase 1 and
/// the ranks of phases 2 and 3. The state's removal `order` (its first
/// [`Shared::removed`] cells) and `ranks` come apart from it, and `words`, when given, are
/// phase 2's words in place of the state's (a hand-over's): moved rather than copied, one
/// copy fewer at the peak.
pub(super) fn run(
    shared: &Shared<'_>,
    observer: &mut dyn Observer,
    order: Vec<u32>,
    ranks: Vec<u32>,
    words: Option<Words>,
) -> Result<(Vec<u32>, Vec<u32>), CoreError> {
    let resume = shared.resume;
    let mut lead = Lead {
        observer,
        order,
        ranks,
        taken: Taken::new(resume.map_or(shared.ones, |st| st.next_rank as usize)),
        from_other: None,
    };
    run_parts(shared, &mut lead, false, words)?;
    Ok((lead.order, lead.ranks))
}

/// The relaxed pattern's words and, on one part, its void and cluster trees.
pub(super) type Relaxed = (Words, Option<MinTree>, Option<MinTree>);

/// Only the relaxation of the initial pattern (split if `shared.split` has two parts), for
/// a search that then goes on on one thread: the relaxed words, merged over the parts, and
/// the trees when there is one part.
pub(super) fn relax(
    shared: &Shared<'_>,
    observer: &mut dyn Observer,
) -> Result<Relaxed, CoreError> {
    let mut lead = Lead {
        observer,
        order: Vec::new(),
        ranks: Vec::new(),
        taken: Taken::new(0),
        from_other: None,
    };
    let [a, b] = run_parts(shared, &mut lead, true, None)?;
    let (mut a, b) = (a.expect("relaxed words"), b);
    if let Some((b, _, _)) = b {
        shared.split.merge_into(a.0.all_mut(), b.all());
        return Ok((a.0, None, None));
    }
    Ok(a)
}

/// Runs part 0 here and, when the search is split, part 1 on a second thread (each on
/// its own copy of `words`, if given); with `relax_only`, returns each part's relaxation.
fn run_parts(
    shared: &Shared<'_>,
    lead: &mut Lead<'_>,
    relax_only: bool,
    words: Option<Words>,
) -> Result<[Option<Relaxed>; 2], CoreError> {
    if shared.split.parts() == 1 {
        let alone = dispatch(PartRun {
            shared,
            part: Part::WHOLE,
            link: Link::alone(),
            role: Role::Lead(lead),
            relax_only,
            words,
        })?;
        return Ok([alone, None]);
    }
    let follower_words = words.as_ref().map(Words::copy);
    let ex = Exchange::default();
    let (tx, rx) = mpsc::channel();
    lead.from_other = Some(rx);
    std::thread::scope(|s| {
        let follower = s.spawn(|| {
            let _guard = StopOnPanic(&ex);
            dispatch(PartRun {
                shared,
                part: shared.split.part(1),
                link: Link::new(&ex, 1),
                role: Role::Follow(tx),
                relax_only,
                words: follower_words,
            })
        });
        let _guard = StopOnPanic(&ex);
        let r = dispatch(PartRun {
            shared,
            part: shared.split.part(0),
            link: Link::new(&ex, 0),
            role: Role::Lead(lead),
            relax_only,
            words,
        });
        let other = follower.join().expect("the second part's thread panicked");
        Ok([r?, other?])
    })
}

/// What every part reads.
pub(super) struct Shared<'a> {
    pub(super) config: &'a VoidAndCluster,
    pub(super) win: &'a Window,
    pub(super) tie: &'a [u32],
    /// The initial pattern's cells in index order (empty when resuming).
    pub(super) pattern: &'a [u32],
    pub(super) split: &'a Split,
    pub(super) ones: usize,
    /// The state to continue from, if resuming (its order and ranks taken out).
    pub(super) resume: Option<&'a VacState>,
    /// Removals of phase 1 done in the state.
    pub(super) removed: usize,
    /// The state is where a run on one thread handed over (its phase events are sent).
    pub(super) handed_over: bool,
}

/// The leading part's own: the observer, the removal order and the ranks, and the other
/// part's words when a state is saved.
struct Lead<'a> {
    observer: &'a mut dyn Observer,
    order: Vec<u32>,
    ranks: Vec<u32>,
    taken: Taken,
    from_other: Option<Receiver<Vec<Vec<u32>>>>,
}

/// Leading, or following (sending its words to the leader when asked).
enum Role<'l, 'o> {
    Lead(&'l mut Lead<'o>),
    Follow(Sender<Vec<Vec<u32>>>),
}

/// One part's whole run as a [`Job`].
struct PartRun<'a, 'l, 'o> {
    shared: &'a Shared<'a>,
    part: Part<'a>,
    link: Link<'a>,
    role: Role<'l, 'o>,
    /// Stop after the relaxation and return the words.
    relax_only: bool,
    /// Phase 2's words, in place of the state's.
    words: Option<Words>,
}

impl Job for PartRun<'_, '_, '_> {
    type Out = Result<Option<Relaxed>, CoreError>;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        let mut link = self.link;
        let mut runner = Runner {
            isa,
            s: self.shared,
            part: self.part,
            role: self.role,
            n: self.shared.tie.len(),
            words: self.words,
        };
        let r = if self.relax_only {
            runner
                .relax(&mut link)
                .map(|st| Some((st.words, Some(st.voids), Some(st.clusters))))
        } else {
            runner.run(&mut link).map(|()| None)
        };
        if r.is_err() {
            link.stop();
        }
        r
    }
}

struct Runner<'a, 'l, 'o, I> {
    isa: I,
    s: &'a Shared<'a>,
    part: Part<'a>,
    role: Role<'l, 'o>,
    n: usize,
    words: Option<Words>,
}

impl<'a, 'o, I: Isa> Runner<'a, '_, 'o, I> {
    fn lead(&mut self) -> Option<&mut Lead<'o>> {
        match &mut self.role {
            Role::Lead(l) => Some(l),
            Role::Follow(_) => None,
        }
    }

    /// Sends `event` if this part leads.
    fn tell(&mut self, event: Event<'_>) -> Result<(), CoreError> {
        match self.lead() {
            Some(l) => proceed(l.observer.event(event)),
            None => Ok(()),
        }
    }

    /// Reports `done` cells ranked (leader).
    fn report(&mut self, done: usize) -> Result<(), CoreError> {
        let total = self.n as u64;
        self.tell(Event::Progress {
            done: done as u64,
            total,
        })
    }

    /// At a report point: reports progress and returns the leader's command for this round.
    fn command(&mut self, done: usize) -> Result<u64, CoreError> {
        self.report(done)?;
        Ok(match self.lead() {
            Some(l) if l.observer.wants_state() => SEND_STATE,
            _ => 0,
        })
    }

    /// Both phases' words merged over the parts: the follower sends its own, the leader
    /// adds its own to the follower's and returns them merged.
    fn gather(&mut self, mine: Vec<&[u32]>) -> Result<Option<Vec<Vec<u32>>>, CoreError> {
        let split = self.s.split;
        match &mut self.role {
            Role::Follow(tx) => {
                let own = mine.iter().map(|w| w[..self.n].to_vec()).collect();
                tx.send(own).map_err(|_| CoreError::Cancelled)?;
                Ok(None)
            }
            Role::Lead(l) => {
                let rx = l
                    .from_other
                    .as_ref()
                    .expect("a split search has a follower");
                let theirs = rx.recv().map_err(|_| CoreError::Cancelled)?;
                Ok(Some(
                    mine.iter()
                        .zip(&theirs)
                        .map(|(w, t)| {
                            let mut out = w[..self.n].to_vec();
                            split.merge_into(&mut out, t);
                            out
                        })
                        .collect(),
                ))
            }
        }
    }

    fn run(mut self, link: &mut Link<'_>) -> Result<(), CoreError> {
        let s = self.s;
        let (p1, p2) = match s.resume {
            Some(st) => {
                let p1 = (!st.phase1.is_empty())
                    .then(|| (Words::from_cells(&st.phase1), None, s.removed));
                let words = self
                    .words
                    .take()
                    .unwrap_or_else(|| Words::from_cells(&st.words));
                let p2 = (words, None, st.next_rank as usize);
                (p1, (p2, st.second_half))
            }
            None => {
                let st = self.relax(link)?;
                let p1 = Some((st.words.copy(), Some(st.clusters), 0));
                (p1, ((st.words, Some(st.voids), s.ones), false))
            }
        };
        if !s.handed_over {
            self.tell(Event::Phase(Phase::FillVoids))?;
        }
        let ((words, tree, from), second_half) = p2;
        let words = match p1 {
            Some((w1, t1, done)) => {
                let search = Search::new(self.isa, self.part, s.win, s.tie, w1, t1);
                self.remove_clusters(link, search, done, &words)?;
                words
            }
            None => words,
        };
        let search = Search::new(self.isa, self.part, s.win, s.tie, words, tree);
        self.fill_voids(link, search, from, second_half)
    }

    /// The initial pattern, relaxed by moving the tightest cluster to the largest void until
    /// the move would undo itself.
    #[inline(always)]
    fn relax(&mut self, link: &mut Link<'_>) -> Result<Relax<'a, I>, CoreError> {
        let (s, isa, part, n) = (self.s, self.isa, self.part, self.n);
        // The initial pattern's energies, in pieces: the leader's observer may cancel between
        // them, and the follower stops when the leader has.
        let mut words = Words::with_kernels(isa, s.win, part, n, std::iter::empty(), true);
        for piece in s.pattern.chunks(PATTERN_PIECE) {
            self.report(0)?;
            if link.stopped() {
                return Err(CoreError::Cancelled);
            }
            words.add_kernels(isa, s.win, part, piece.iter().map(|&c| c as usize), true);
        }
        let mut st = Relax::new(isa, part, s.win, s.tie, words);
        for step in 0..relax_limit(n) {
            if step % REPORT_EVERY == REPORT_EVERY - 1 {
                self.report(0)?;
            }
            let ((_, c), _) = link.best(st.clusters.root(), 0, u32::MAX, s.tie)?;
            st.toggle::<false>(c);
            let ((_, v), _) = link.best(st.voids.root(), 0, 0, s.tie)?;
            if v == c {
                st.toggle::<true>(c);
                break;
            }
            st.toggle::<true>(v);
        }
        Ok(st)
    }

    /// Phase 1 from `from` removals on: the removal order of the initial pattern's cells.
    /// `words` (phase 2's, untouched meanwhile) go into any state saved.
    #[inline(always)]
    fn remove_clusters(
        &mut self,
        link: &mut Link<'_>,
        mut search: Search<'a, I, true>,
        from: usize,
        phase2: &Words,
    ) -> Result<(), CoreError> {
        let ones = self.s.ones;
        let mut steps = batch::Steps::default();
        let mut k = from;
        while k < ones {
            if k.is_multiple_of(REPORT_EVERY) {
                let command = self.command(k)?;
                if link.command(command)? == SEND_STATE {
                    let words = self.gather(vec![search.words.all(), phase2.all()])?;
                    if let Some(mut w) = words {
                        let l = self.lead().expect("the leader gathers");
                        let state = VacState {
                            order: l.order.clone(),
                            words: w.pop().expect("two arrays"),
                            phase1: w.pop().expect("two arrays"),
                            ranks: l.ranks.clone(),
                            next_rank: self.s.ones as u64,
                            second_half: false,
                        };
                        self.tell(Event::State(ResumeState::VoidAndCluster(state)))?;
                    }
                }
            }
            let end = ones.min(next_report(k));
            let cells = steps.take(&mut search, link, end - k, self.s.tie)?;
            if let Some(l) = self.lead() {
                l.order.extend_from_slice(cells);
            }
            k += cells.len();
        }
        Ok(())
    }

    /// Phases 2 and 3 from rank `from` on.
    #[inline(always)]
    fn fill_voids(
        &mut self,
        link: &mut Link<'_>,
        mut search: Search<'a, I, false>,
        from: usize,
        mut second_half: bool,
    ) -> Result<(), CoreError> {
        let n = self.n;
        let half = n / 2;
        let non_toroidal = self.s.config.shape.toroidal().iter().any(|t| !t);
        if second_half && !self.s.handed_over {
            self.tell(Event::Phase(Phase::SecondHalf))?;
        }
        let mut steps = batch::Steps::default();
        let mut rank = from;
        while rank < n {
            if !second_half && rank >= half {
                second_half = true;
                self.tell(Event::Phase(Phase::SecondHalf))?;
                if non_toroidal {
                    // The tightest cluster of off cells maximizes Total − F: shift every energy
                    // by (max Total − Total) so the same min-search finds it.
                    let totals = energy_all(self.isa, self.s.win, self.part, n);
                    let mine = (0..n).filter(|&c| self.part.owns(c)).map(|c| totals[c]);
                    let tmax = link.max(mine.max().unwrap_or(0))?;
                    let offset: Vec<u32> = (0..n)
                        .map(|c| {
                            if self.part.owns(c) {
                                tmax - totals[c]
                            } else {
                                0
                            }
                        })
                        .collect();
                    search.shift(&offset);
                }
            }
            if rank.is_multiple_of(REPORT_EVERY) {
                let c = self.command(rank)?;
                if let Some(l) = self.lead() {
                    l.taken.flush(&mut l.ranks);
                    if l.observer.wants_snapshot() {
                        proceed(l.observer.event(Event::Snapshot { ranks: &l.ranks }))?;
                    }
                }
                if link.command(c)? == SEND_STATE
                    && let Some(mut w) = self.gather(vec![search.words.all()])?
                {
                    let l = self.lead().expect("the leader gathers");
                    let state = VacState {
                        order: l.order.clone(),
                        phase1: Vec::new(),
                        words: w.pop().expect("one array"),
                        ranks: l.ranks.clone(),
                        next_rank: rank as u64,
                        second_half,
                    };
                    self.tell(Event::State(ResumeState::VoidAndCluster(state)))?;
                }
            }
            let end = n.min(next_report(rank));
            let end = if second_half { end } else { end.min(half) };
            let cells = steps.take(&mut search, link, end - rank, self.s.tie)?;
            if let Some(l) = self.lead() {
                for &c in cells {
                    l.taken.push(c as usize);
                }
            }
            rank += cells.len();
        }
        if let Some(l) = self.lead() {
            l.taken.flush(&mut l.ranks);
        }
        Ok(())
    }
}

/// The first report point after step `k`.
fn next_report(k: usize) -> usize {
    (k / REPORT_EVERY + 1) * REPORT_EVERY
}

/// Energy of every cell `part` owns with every cell on (the total phase 3 needs on
/// non-toroidal axes).
#[inline(always)]
pub(super) fn energy_all(isa: impl Isa, win: &Window, part: Part<'_>, n: usize) -> Vec<u32> {
    Words::with_kernels(isa, win, part, n, 0..n, false).all()[..n].to_vec()
}
