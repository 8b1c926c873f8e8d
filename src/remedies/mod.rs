//! Remedies for a mode that fails its comfort check: the damping it would
//! need to meet a target ([`required_damping`] against a [`target`]), a tuned
//! mass damper designed for it ([`tmd`]: Den Hartog's, Warburton's or the
//! crowd's tuning) and checked through the exact two-degree-of-freedom
//! transfer function ([`two_dof`]), and the pedestrians' own mass added to
//! the mode ([`pedestrian_mass`]).
//!
//! The physics only: the input parser builds the requests
//! ([`Remedies`]), and the assessment applies them to every method. This
//! floor sits beside the guideline and spectral methods and imports nothing
//! above them (no `assess`, `input`, `simulate`, `study` or `wasm`).

pub mod damper;
pub mod pedestrian_mass;
pub mod required_damping;
pub mod target;
pub mod tmd;
pub mod two_dof;

pub use damper::{Damper, DamperOnMode};
pub use pedestrian_mass::{PedestrianMass, PedestrianMassRule};
pub use target::Target;
pub use tmd::{DamperRequest, Tuning};

/// What an assessment input asks for beyond the paper's methods; nothing by
/// default, and then the report is exactly as without remedies.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Remedies {
    /// The acceleration the required damping is solved for.
    pub target: Option<Target>,
    /// One entry per mode of the bridge: its tuned mass damper, if any.
    pub dampers: Vec<Option<DamperRequest>>,
    /// Whether (and how) the pedestrians' mass is added to the modes.
    pub pedestrian_mass: Option<PedestrianMass>,
}

impl Remedies {
    /// The damper requested on mode `index`, if any.
    pub fn damper(&self, index: usize) -> Option<&DamperRequest> {
        self.dampers.get(index).and_then(Option::as_ref)
    }
}
