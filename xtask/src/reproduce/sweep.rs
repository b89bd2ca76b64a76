//! Independent missions on every core: std threads take the cases in order and the results come
//! back in the order of the cases, whatever finishes first, with one progress line on stderr.

use std::io::Write as _;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use anyhow::{Context, Result};

/// The number of cores, the default of `--jobs`.
pub fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}

/// The value of `--jobs`: a positive number of threads.
pub fn parse_jobs(value: Option<&String>) -> Result<usize> {
    let n = value.context("--jobs needs a number")?;
    n.parse()
        .ok()
        .filter(|&n: &usize| n > 0)
        .with_context(|| format!("--jobs needs a positive number, not `{n}`"))
}

/// `f` of every case on up to `jobs` threads, in the order of `cases`; the first error (in case
/// order) when any fails. `label` names the sweep in the progress line.
pub fn map<T: Sync, R: Send>(
    label: &str,
    cases: &[T],
    jobs: usize,
    f: impl Fn(&T) -> Result<R> + Sync,
) -> Result<Vec<R>> {
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<R>>>> =
        Mutex::new((0..cases.len()).map(|_| None).collect());
    let threads = jobs.clamp(1, cases.len().max(1));
    let progress = |n: usize| {
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r{label}: {n}/{} missions done ({threads} threads)",
            cases.len()
        );
        let _ = err.flush();
    };
    progress(0);
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(case) = cases.get(i) else { break };
                let r = f(case);
                if let Ok(mut all) = results.lock() {
                    all[i] = Some(r);
                }
                progress(done.fetch_add(1, Ordering::SeqCst) + 1);
            });
        }
    });
    eprintln!();
    let all = results
        .into_inner()
        .map_err(|_| anyhow::anyhow!("{label}: a worker panicked"))?;
    all.into_iter()
        .map(|r| r.unwrap_or_else(|| Err(anyhow::anyhow!("{label}: a worker stopped"))))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_follow_the_cases_for_any_number_of_threads() {
        let cases: Vec<u64> = (0..23).collect();
        // Unequal work so that later cases can finish first.
        let work = |&c: &u64| -> Result<u64> {
            std::thread::sleep(std::time::Duration::from_millis((23 - c) % 5));
            Ok(c * c)
        };
        let one = map("test", &cases, 1, work).unwrap();
        for jobs in [2, 3, 8, 64] {
            assert_eq!(map("test", &cases, jobs, work).unwrap(), one);
        }
        assert_eq!(one[5], 25);
    }

    #[test]
    fn the_first_error_in_case_order_is_returned() {
        let cases = [1, 2, 3, 4];
        let e = map("test", &cases, 4, |&c| {
            if c >= 2 {
                anyhow::bail!("case {c}")
            }
            Ok(c)
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "case 2");
    }
}
