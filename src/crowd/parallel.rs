//! Runs independent study jobs on every core (native only: on wasm32 the
//! same call runs them one after another in the calling thread). Results come
//! back in job order whatever the scheduling, so output is deterministic.

use super::params::CrowdParams;
use super::study::{run_job, JobResult, StudyJob};
use crate::error::InputError;
use crate::parallel::map_in_order;

/// Runs `jobs` on `threads` threads (native; one after another on wasm32)
/// calling `progress(done, total, result)` as each finishes; stops at the
/// first error.
pub fn run_jobs(
    jobs: &[StudyJob],
    params: &CrowdParams,
    threads: usize,
    progress: &(dyn Fn(usize, usize, &JobResult) + Sync),
) -> Result<Vec<JobResult>, InputError> {
    map_in_order(
        jobs,
        threads,
        || (),
        |&job, _| run_job(job, params),
        |done, r| progress(done, jobs.len(), r),
    )
}
