//! The operational model: how the agents move in one time step, read only
//! from the frozen current generation (so the update order does not change
//! the physics and a seed gives one result). One small trait, the types it
//! exchanges with the step loop, and one implementation: the social-force
//! crowd of [`social_force`].
//!
//! - [`social_force`]: the model and its two passes, in named parts:
//!   [`social_force::scan`] (neighbour scan), [`social_force::pace`] (desired
//!   pace), [`social_force::lanes`] (lane choice, preferred velocity) and
//!   [`social_force::memory`] (what it remembers of an agent between steps);
//! - [`walls`]: the decays from the two walls and the wall slowdown.

pub mod social_force;
pub mod walls;

use super::grid::CellGrid;

pub use social_force::memory::SocialForceMemory;
pub use social_force::{walkway_wideness, SocialForce, MAX_LANE_CANDIDATES, STUCK_MARGIN_M_S};
pub use walls::{wall_factor, TwoWallDecay};

/// One agent's kinematic state, the part of an agent the step loop owns.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AgentState {
    /// Position along the walkway \[m\] (the deck starts at 0).
    pub x: f64,
    /// Position across the walkway, from the wall at y = 0 \[m\].
    pub y: f64,
    /// Velocity along the walkway [m/s].
    pub vx: f64,
    /// Velocity across the walkway [m/s].
    pub vy: f64,
}

/// The walkway: a strip of width B between two walls at y = 0 and y = B.
#[derive(Debug, Clone, Copy)]
pub struct Corridor {
    /// Width B \[m\].
    pub width_m: f64,
}

/// One step's pair interactions as seen by one agent: the sums of the
/// repulsion accelerations and of the contact pushes [m/s², m].
#[derive(Debug, Clone, Copy, Default)]
pub struct PairSums {
    /// Repulsion along the walkway [m/s²].
    pub fx: f64,
    /// Repulsion across the walkway [m/s²].
    pub fy: f64,
    /// Contact push along the walkway \[m\].
    pub push_x: f64,
    /// Contact push across the walkway \[m\].
    pub push_y: f64,
}

/// What an agent decides from its surroundings before it moves.
#[derive(Debug, Clone, Copy, Default)]
pub struct Intent {
    /// Preferred velocity along the walkway [m/s].
    pub u_pref_m_s: f64,
    /// Preferred velocity across the walkway [m/s].
    pub w_pref_m_s: f64,
    /// Free gap ahead in the agent's own lane \[m\]: no forward step is longer.
    pub gap_ahead_m: f64,
    /// The pace the agent wants [m/s]: its speed never exceeds it or its
    /// desired speed, whichever is larger.
    pub pace_m_s: f64,
}

/// Moves the agents one step in two passes, both reading only the frozen
/// current generation (and `grid`, built from it), so the update order does
/// not change the physics:
/// 1. [`Self::perceive`] for every agent: its [`Intent`], and the pair
///    interactions it is the rear partner of, added to both partners' sums
///    (each pair is evaluated once);
/// 2. [`Self::advance`] for every agent: its next state from its intent and
///    its completed sums.
///
/// What a model remembers of an agent between steps is the model's own
/// (indexed by agent id), prepared by [`Self::start`].
pub trait OperationalModel {
    /// Prepares the memory of `agents` agents (ids 0..agents), none seen yet.
    fn start(&mut self, agents: usize);

    /// What agent `id` shows its neighbours through the grid
    /// ([`super::grid::Neighbour::wish_m_s`]) for the coming step [m/s].
    fn wish_m_s(&self, id: u32) -> f32;

    /// Intent of agent `id` (state `me`, desired speed `desired_speed_m_s`);
    /// adds its pairs' terms to `sums[id]` and `sums[partner]`, and updates
    /// what the model remembers of agent `id` (read only by `id` itself, or
    /// through the grid from the next step on).
    fn perceive(
        &mut self,
        id: u32,
        me: AgentState,
        desired_speed_m_s: f64,
        grid: &CellGrid,
        sums: &mut [PairSums],
    ) -> Intent;

    /// Next state of an agent from its intent and pair sums; `noise` two
    /// independent zero-mean, unit-variance numbers for this agent and step.
    fn advance(
        &self,
        me: AgentState,
        desired_speed_m_s: f64,
        intent: Intent,
        sums: PairSums,
        noise: [f64; 2],
    ) -> AgentState;
}

/// Two uniform numbers of unit variance from (seed, agent, step) by a
/// counter-based hash (SplitMix64): the fluctuation of agent `id` at `step`
/// does not depend on the order in which agents are updated.
pub fn fluctuation(seed: u64, id: u32, step: u64) -> [f64; 2] {
    let mix = |mut z: u64| {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let h = mix(seed ^ mix((id as u64) << 32 ^ step));
    let unit = |bits: u64| (bits >> 11) as f64 / (1u64 << 53) as f64; // [0, 1)
    let s3 = 3f64.sqrt();
    [s3 * (2.0 * unit(h) - 1.0), s3 * (2.0 * unit(mix(h)) - 1.0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fluctuation_is_unit_variance_and_reproducible() {
        let (mut s, mut s2, n) = (0.0, 0.0, 200_000);
        for step in 0..n {
            let [a, _] = fluctuation(7, 3, step);
            s += a;
            s2 += a * a;
        }
        let mean = s / n as f64;
        assert!(mean.abs() < 0.01);
        assert!((s2 / n as f64 - 1.0).abs() < 0.01);
        assert_eq!(fluctuation(1, 2, 3), fluctuation(1, 2, 3));
        assert_ne!(fluctuation(1, 2, 3), fluctuation(1, 3, 3));
    }
}
