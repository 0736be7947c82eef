//! Independent experiments on rayon's threads, the costliest first: each thread takes the next
//! task of a list sorted by estimated cost as soon as it finishes one (longest-processing-time
//! order), so that one long run started last cannot leave the other cores idle at the end.

use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Runs `run` on every task, those of the largest `cost` first, on rayon's threads; returns
/// the results in the order of `tasks` (so what is built from them does not depend on which
/// thread finished first).
pub fn longest_first<T: Sync, R: Send>(
    tasks: &[T],
    cost: impl Fn(&T) -> f64,
    run: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    let mut order: Vec<usize> = (0..tasks.len()).collect();
    order.sort_by(|&a, &b| cost(&tasks[b]).total_cmp(&cost(&tasks[a])));
    let next = AtomicUsize::new(0);
    let threads = rayon::current_num_threads().clamp(1, tasks.len().max(1));
    let done: Vec<Vec<(usize, R)>> = (0..threads)
        .into_par_iter()
        .map(|_| {
            let mut mine = Vec::new();
            while let Some(&i) = order.get(next.fetch_add(1, Ordering::Relaxed)) {
                mine.push((i, run(&tasks[i])));
            }
            mine
        })
        .collect();
    let mut slots: Vec<Option<R>> = (0..tasks.len()).map(|_| None).collect();
    for (i, r) in done.into_iter().flatten() {
        slots[i] = Some(r);
    }
    slots
        .into_iter()
        .map(|r| r.expect("every task is taken by exactly one thread"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[test]
    fn every_task_runs_once_and_the_results_keep_the_task_order() {
        let tasks: Vec<u32> = (0..50).collect();
        let started = Mutex::new(Vec::new());
        let results = longest_first(
            &tasks,
            |&t| f64::from(t % 7),
            |&t| {
                started.lock().unwrap().push(t);
                t * 2
            },
        );
        assert_eq!(results, tasks.iter().map(|t| t * 2).collect::<Vec<_>>());
        let mut started = started.into_inner().unwrap();
        started.sort();
        assert_eq!(started, tasks);
    }

    #[test]
    fn on_one_thread_the_costliest_task_starts_first() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let tasks = [1.0, 5.0, 3.0, 4.0];
        let started = Mutex::new(Vec::new());
        pool.install(|| {
            longest_first(&tasks, |&c| c, |&c| started.lock().unwrap().push(c));
        });
        assert_eq!(started.into_inner().unwrap(), [5.0, 4.0, 3.0, 1.0]);
    }

    #[test]
    fn no_task_is_no_result() {
        let none: [f64; 0] = [];
        assert!(longest_first(&none, |&c| c, |&c| c).is_empty());
    }
}
