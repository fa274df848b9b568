//! A run's samples, kept in segments that are shared, not copied, as soon as they are full: the recording thread
//! reads a segment while the run goes on, and the run keeps it for the comparison, the summary and the time series.
//!
//! Why: the recording used to copy what it logs of each step on the run's thread. On the 283-step deck-frame run
//! that copying, into fresh memory, cost the run about 0.1 ms (the run's phase timed inside the process, 200
//! interleaved runs with a recorder that did nothing else), a fifth of what the recording cost it in all.

use super::Sample;
use std::sync::Arc;

/// The samples of a run in step order.
pub type Samples = Segmented<Sample>;
/// Consecutive samples of a run, immutable once sealed.
pub type Segment = Arc<Vec<Sample>>;

/// Items in order, as sealed segments (shared) and the one being filled.
#[derive(Debug)]
pub struct Segmented<T> {
    sealed: Vec<Arc<Vec<T>>>,
    open: Vec<T>,
    /// Items per segment.
    segment: usize,
    /// Items still to come, as planned (what the segments opened next are sized for).
    to_come: usize,
}

impl<T> Segmented<T> {
    /// An empty store for `planned` items in segments of `segment` (at least 1).
    pub fn new(segment: usize, planned: usize) -> Self {
        Segmented {
            sealed: Vec::new(),
            open: Vec::new(),
            segment: segment.max(1),
            to_come: planned,
        }
    }

    /// Appends `item`; returns the segment it completes, if it completes one.
    pub fn push(&mut self, item: T) -> Option<Arc<Vec<T>>> {
        if self.open.capacity() == 0 {
            // A segment is allocated at its first item, for what is planned of it: none after the last.
            let size = self.segment.min(self.to_come).max(1);
            self.to_come = self.to_come.saturating_sub(size);
            self.open.reserve_exact(size);
        }
        self.open.push(item);
        if self.open.len() == self.segment {
            self.seal()
        } else {
            None
        }
    }

    /// Seals the segment being filled, as at the end of a run; none when it is empty.
    pub fn seal(&mut self) -> Option<Arc<Vec<T>>> {
        if self.open.is_empty() {
            return None;
        }
        let full = Arc::new(std::mem::take(&mut self.open));
        self.sealed.push(Arc::clone(&full));
        Some(full)
    }

    pub fn len(&self) -> usize {
        self.sealed.iter().map(|s| s.len()).sum::<usize>() + self.open.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The last item.
    pub fn last(&self) -> Option<&T> {
        self.open
            .last()
            .or_else(|| self.sealed.last().and_then(|s| s.last()))
    }

    /// The items in order.
    pub fn iter(&self) -> Iter<'_, T> {
        let items: fn(&Arc<Vec<T>>) -> std::slice::Iter<'_, T> = |s| s.iter();
        self.sealed.iter().flat_map(items).chain(self.open.iter())
    }
}

/// The items of a [`Segmented`] in order.
pub type Iter<'a, T> = std::iter::Chain<
    std::iter::FlatMap<
        std::slice::Iter<'a, Arc<Vec<T>>>,
        std::slice::Iter<'a, T>,
        fn(&'a Arc<Vec<T>>) -> std::slice::Iter<'a, T>,
    >,
    std::slice::Iter<'a, T>,
>;

impl<'a, T> IntoIterator for &'a Segmented<T> {
    type Item = &'a T;
    type IntoIter = Iter<'a, T>;

    fn into_iter(self) -> Iter<'a, T> {
        self.iter()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pushes `n` items in segments of `segment` (planned `planned`), sealing at the end as a run does; returns the
    /// store and the segments handed out.
    fn fill(n: u32, segment: usize, planned: usize) -> (Segmented<u32>, Vec<Arc<Vec<u32>>>) {
        let mut store = Segmented::new(segment, planned);
        let mut out: Vec<_> = (0..n).filter_map(|k| store.push(k)).collect();
        out.extend(store.seal());
        (store, out)
    }

    #[test]
    fn every_item_once_in_order_in_full_segments_then_the_rest() {
        for (n, segment, planned) in [
            (10, 4, 10),
            (8, 4, 8),
            (7, 4, 10),
            (3, 1, 3),
            (5, 100, 5),
            (0, 3, 6),
        ] {
            let (store, out) = fill(n, segment, planned);
            let handed: Vec<u32> = out.iter().flat_map(|s| s.iter().copied()).collect();
            assert_eq!(
                handed,
                (0..n).collect::<Vec<_>>(),
                "{n} {segment} {planned}"
            );
            let kept: Vec<u32> = store.iter().copied().collect();
            assert_eq!(kept, handed);
            assert_eq!(store.len(), n as usize);
            assert_eq!(store.last().copied(), n.checked_sub(1));
            // Full segments, then at most one shorter, never an empty one.
            let lens: Vec<usize> = out.iter().map(|s| s.len()).collect();
            assert!(lens.iter().all(|l| (1..=segment).contains(l)), "{lens:?}");
            assert!(lens.iter().rev().skip(1).all(|&l| l == segment), "{lens:?}");
        }
    }

    #[test]
    fn segments_are_shared_not_copied() {
        let (store, out) = fill(9, 4, 9);
        assert_eq!(out.len(), 3);
        for (kept, handed) in store.sealed.iter().zip(&out) {
            assert!(Arc::ptr_eq(kept, handed));
        }
    }

    #[test]
    fn segments_are_allocated_at_their_first_item_for_what_is_planned() {
        let mut store = Segmented::<u32>::new(4, 6);
        assert_eq!(store.open.capacity(), 0);
        (0..4).for_each(|k| assert_eq!(store.push(k).is_some(), k == 3));
        assert_eq!(
            store.open.capacity(),
            0,
            "nothing allocated for a segment not begun"
        );
        store.push(4);
        assert!(
            (2..4).contains(&store.open.capacity()),
            "{}",
            store.open.capacity()
        );
        store.push(5);
        assert_eq!(store.seal().map(|s| s.len()), Some(2));
        assert_eq!(
            store.open.capacity(),
            0,
            "nothing allocated after the end of the run"
        );
        assert!(store.seal().is_none(), "an empty segment is not handed out");
        // More items than planned: the segment begins at one item, and grows.
        store.push(6);
        assert_eq!(store.open.capacity(), 1);
    }
}
