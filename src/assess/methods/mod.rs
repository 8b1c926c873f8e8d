//! The assessment's methods, one object each ([`super::Method`]), and the
//! standard table `assess` walks. A new method is a file here and one line
//! in [`STANDARD`] (docs/ARCHITECTURE.md, "How to add a method").

mod gesm;
mod hivoss_lateral;
mod hivoss_rs;
mod hivoss_sdof;
mod lock_in;
mod mgesm;
mod spectral;

pub use gesm::{Gesm, GesmResult};
pub use hivoss_lateral::HivossLateral;
pub use hivoss_rs::{HivossRs, ResponseSpectraResult};
pub use hivoss_sdof::{HivossSdof, SdofResult};
pub use lock_in::{LockIn, LockInWithDamper, STABLE_AT_GIVEN};
pub use mgesm::{Mgesm, MgesmResult};

use super::method::{MethodTable, TableMethod};

/// Every method, in the order of the report's `results[j]` fields: the
/// vertical ones (HiVOSS SDOF and response spectra, GESM, M-GESM), then the
/// lateral ones (the HiVOSS lateral SDOF, lock-in).
pub const STANDARD: MethodTable<'static> = MethodTable::new(&[
    &HivossSdof as &dyn TableMethod,
    &HivossRs,
    &Gesm,
    &Mgesm,
    &HivossLateral,
    &LockIn,
]);
