//! The traffic models `simulate` can drive the load engine with: the
//! agent-based crowd ([`crowd`], paper Section 3.1) and unrestricted traffic
//! at constant speed and M-GESM step frequencies ([`unrestricted`], the
//! validation against the spectral closed forms).

pub mod crowd;
pub mod unrestricted;

use super::request::{SimulateInput, TrafficModel};
use crate::error::Error;

/// Checks up front that the traffic model accepts every density (the crowd
/// model has its own deck and density ranges; errors name the field).
pub fn check_traffic(input: &SimulateInput) -> Result<(), Error> {
    if input.traffic == TrafficModel::Crowd {
        let bridge = &input.assess.bridge;
        for load in &input.assess.loads {
            crowd::check_scenario(bridge.length_m, bridge.width_m, load.density_ped_m2)?;
        }
    }
    Ok(())
}
