//! Batches of a split search's steps. Each part takes its best few candidates out of its
//! tree, the two trade them once, and both take the longest run of the merged order in
//! which no earlier pick's window reaches a later pick: an update only raises the keys
//! inside its window, so that run is exactly the next steps of one thread, for one trade
//! instead of one per step.

use super::parts::{BATCH, Candidate, Link, better};
use super::search::Search;
use super::simd::Isa;
use super::window::reach::Coords;
use crate::{CoreError, MAX_AXES};

/// The cells of one batch of steps, and scratch for the next.
#[derive(Default)]
pub(super) struct Steps {
    cells: Vec<u32>,
    picks: Picks,
}

impl Steps {
    /// Takes the next batch of at most `limit` steps (at least one) and returns its cells.
    #[inline(always)]
    pub(super) fn take<I: Isa, const CLUSTER: bool>(
        &mut self,
        search: &mut Search<'_, I, CLUSTER>,
        link: &mut Link<'_>,
        limit: usize,
        tie: &[u32],
    ) -> Result<&[u32], CoreError> {
        self.cells.clear();
        step(search, link, limit, tie, &mut self.cells, &mut self.picks)?;
        assert!(!self.cells.is_empty(), "a candidate remains while ranks do");
        Ok(&self.cells)
    }
}

/// The batch's picks so far: coordinates and [`super::window::Window::lines`].
#[derive(Default)]
struct Picks {
    coords: Vec<Coords>,
    lines: Vec<[u32; MAX_AXES]>,
}

impl Picks {
    fn clear(&mut self) {
        self.coords.clear();
        self.lines.clear();
    }
}

/// Fills `list[from..]` with the search's best candidates in turn, each taken out of the
/// tree by `take_out` before the next is read, and returns how many the list holds.
#[inline(always)]
fn best_into<'a, I: Isa, const CLUSTER: bool>(
    search: &mut Search<'a, I, CLUSTER>,
    list: &mut [Candidate],
    from: usize,
    take_out: impl Fn(&mut Search<'a, I, CLUSTER>, usize),
) -> usize {
    let mut m = from;
    while m < list.len() {
        let (key, c) = search.best();
        if key == u32::MAX {
            break;
        }
        list[m] = (key, c);
        m += 1;
        take_out(search, c);
    }
    m
}

/// Takes the next steps of a split search, at most `limit` (at least one while candidates
/// remain), appending their cells to `out` in order.
#[inline(always)]
fn step<I: Isa, const CLUSTER: bool>(
    search: &mut Search<'_, I, CLUSTER>,
    link: &mut Link<'_>,
    limit: usize,
    tie: &[u32],
    out: &mut Vec<u32>,
    picks: &mut Picks,
) -> Result<(), CoreError> {
    let k = limit.min(BATCH);
    let mut mine = [(u32::MAX, 0usize); BATCH];
    let withdrawn = best_into(search, &mut mine[..k], 0, Search::withdraw);
    let mut m = search.confirm(&mine[..withdrawn]);
    if m < withdrawn {
        // Cut short by a block's next best: the rest one at a time, their lines now loaded.
        m = best_into(search, &mut mine[..k], m, Search::pop);
    }
    let mut theirs = [(u32::MAX, 0usize); BATCH];
    // A full list may go on beyond what it shows (the tree still holds candidates, such as
    // a withdrawn block's next best): the merge stops where it ends.
    let full_m = m == k || search.best().0 != u32::MAX;
    let (t, full_t) = link.trade_list(&mine[..m], full_m, &mut theirs)?;
    let flip = Search::<I, CLUSTER>::FLIP;
    let win = search.win;
    let groups = win.group_count();
    let start = out.len();
    picks.clear();
    let (mut i, mut j) = (0, 0);
    while out.len() - start < limit {
        let (a, b) = ((i < m).then(|| mine[i]), (j < t).then(|| theirs[j]));
        if (a.is_none() && full_m) || (b.is_none() && full_t) {
            break;
        }
        let (pick, own): (Candidate, bool) = match (a, b) {
            (Some(a), Some(b)) => {
                let best = better(a, b, flip, tie);
                (best, best == a)
            }
            (Some(a), None) => (a, true),
            (None, Some(b)) => (b, false),
            (None, None) => break,
        };
        let at = win.coords(pick.1);
        let lines = win.lines(&at);
        let near = picks.lines.iter().zip(&picks.coords).any(|(l, p)| {
            l[..groups].iter().zip(&lines).any(|(a, b)| a == b) && win.reaches(p, &at)
        });
        if near {
            break;
        }
        picks.coords.push(at);
        picks.lines.push(lines);
        out.push(pick.1 as u32);
        if own {
            i += 1;
        } else {
            j += 1;
        }
    }
    for &(_, c) in mine[i..m].iter().rev() {
        search.unpop(c);
    }
    for &c in &out[start..] {
        search.take(c as usize);
    }
    Ok(())
}
