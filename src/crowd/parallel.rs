//! Runs independent study jobs on every core (native only: on wasm32 the
//! same call runs them one after another in the calling thread). Results come
//! back in job order whatever the scheduling, so output is deterministic.

use super::params::CrowdParams;
use super::study::{run_job, JobResult, StudyJob};
use crate::error::InputError;

/// Runs `jobs` on `threads` threads (native) calling `progress(done, total, result)`
/// as each finishes; stops at the first error.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_jobs(
    jobs: &[StudyJob],
    params: &CrowdParams,
    threads: usize,
    progress: &(dyn Fn(usize, usize, &JobResult) + Sync),
) -> Result<Vec<JobResult>, InputError> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<Result<JobResult, InputError>>>> =
        Mutex::new(vec![None; jobs.len()]);
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some(&job) = jobs.get(k) else { break };
                let result = run_job(job, params);
                let finished = done.fetch_add(1, Ordering::Relaxed) + 1;
                if let Ok(r) = &result {
                    progress(finished, jobs.len(), r);
                }
                let failed = result.is_err();
                if let Ok(mut s) = slots.lock() {
                    s[k] = Some(result);
                }
                if failed {
                    next.store(jobs.len(), Ordering::Relaxed);
                }
            });
        }
    });
    let slots = slots
        .into_inner()
        .map_err(|_| InputError::new("(internal)", "a worker thread failed"))?;
    slots.into_iter().flatten().collect::<Result<Vec<_>, _>>()
}

/// Single-threaded on wasm32 (the browser runs one worker per core instead).
#[cfg(target_arch = "wasm32")]
pub fn run_jobs(
    jobs: &[StudyJob],
    params: &CrowdParams,
    _threads: usize,
    progress: &(dyn Fn(usize, usize, &JobResult) + Sync),
) -> Result<Vec<JobResult>, InputError> {
    let mut out = Vec::with_capacity(jobs.len());
    for (k, &job) in jobs.iter().enumerate() {
        let r = run_job(job, params)?;
        progress(k + 1, jobs.len(), &r);
        out.push(r);
    }
    Ok(out)
}
