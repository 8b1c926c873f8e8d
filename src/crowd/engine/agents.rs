//! The agents of one run as the step loop owns them: two generations of
//! kinematic state (the frozen current one and the next), each agent's
//! desired speed, intent and pair sums, the active ids and the neighbour
//! grid. Buffers are allocated once per run and reused every step; each
//! method is one stage of the step.

use super::GRID_CELL_M;
use crate::crowd::grid::{CellGrid, Neighbour};
use crate::crowd::model::{fluctuation, AgentState, Intent, OperationalModel, PairSums};
use crate::crowd::scenario::Placement;

/// Every agent of a run, double-buffered.
pub(super) struct Agents {
    /// The frozen current generation, by id.
    now: Vec<AgentState>,
    /// The generation being written, by id.
    next: Vec<AgentState>,
    /// Desired speed v⁰ of each agent [m/s].
    pub desired_speed_m_s: Vec<f64>,
    intents: Vec<Intent>,
    sums: Vec<PairSums>,
    /// Ids of the agents still on the walkway, ascending.
    active: Vec<u32>,
    /// The active agents as the grid stores them (scratch).
    packed: Vec<Neighbour>,
    /// Neighbour grid of the current generation (after [`Self::neighbourhood`]).
    pub grid: CellGrid,
    /// Walkway width B \[m\].
    width_m: f64,
}

impl Agents {
    /// The agents of `placement` at rest, all active, on a walkway `width_m` wide.
    pub fn new(placement: Placement, width_m: f64) -> Self {
        let now: Vec<AgentState> = placement
            .x_m
            .iter()
            .zip(&placement.y_m)
            .map(|(&x, &y)| AgentState {
                x,
                y,
                ..AgentState::default()
            })
            .collect();
        let n = now.len();
        Agents {
            next: now.clone(),
            now,
            desired_speed_m_s: placement.desired_speed_m_s,
            intents: vec![Intent::default(); n],
            sums: vec![PairSums::default(); n],
            active: (0..n as u32).collect(),
            packed: Vec::with_capacity(n),
            grid: CellGrid::new(GRID_CELL_M),
            width_m,
        }
    }

    /// Number of agents the run started with.
    pub fn len(&self) -> usize {
        self.now.len()
    }

    /// Ids of the agents still on the walkway, ascending.
    pub fn active(&self) -> &[u32] {
        &self.active
    }

    /// Current state of agent `id`.
    #[inline]
    pub fn state(&self, id: u32) -> AgentState {
        self.now[id as usize]
    }

    /// Exit: agents past `walkway_end_m` leave.
    pub fn exit(&mut self, walkway_end_m: f64) {
        let now = &self.now;
        self.active
            .retain(|&id| now[id as usize].x <= walkway_end_m);
    }

    /// Neighbourhood: the grid of the current generation, with what each
    /// agent shows its neighbours; every active agent's pair sums zeroed.
    pub fn neighbourhood<M: OperationalModel>(&mut self, model: &M) {
        let now = &self.now;
        self.packed.clear();
        self.packed.extend(self.active.iter().map(|&id| {
            let s = now[id as usize];
            Neighbour {
                x: s.x,
                y: s.y,
                id,
                wish_m_s: model.wish_m_s(id),
            }
        }));
        self.grid.build(self.width_m, &self.packed);
        for &id in &self.active {
            self.sums[id as usize] = PairSums::default();
        }
    }

    /// Perceive: every active agent's intent and pair terms, in cell order so
    /// that consecutive agents share their neighbours in cache.
    pub fn perceive<M: OperationalModel>(&mut self, model: &mut M) {
        for item in self.grid.items() {
            let (id, i) = (item.id, item.id as usize);
            self.intents[i] = model.perceive(
                id,
                self.now[i],
                self.desired_speed_m_s[i],
                &self.grid,
                &mut self.sums,
            );
        }
    }

    /// Advance: every active agent's next state, with its fluctuation for
    /// `step` from `noise_seed`.
    pub fn advance<M: OperationalModel>(&mut self, model: &M, noise_seed: u64, step: u64) {
        for &id in &self.active {
            let i = id as usize;
            self.next[i] = model.advance(
                self.now[i],
                self.desired_speed_m_s[i],
                self.intents[i],
                self.sums[i],
                fluctuation(noise_seed, id, step),
            );
        }
    }

    /// Swap: the next generation becomes the current one.
    pub fn swap(&mut self) {
        std::mem::swap(&mut self.now, &mut self.next);
    }

    /// Largest overlap 2r − |xᵢ − xⱼ| among active agents of radius `r`
    /// (grid from the previous step) \[m\].
    pub fn largest_overlap(&self, r: f64) -> f64 {
        let mut worst: f64 = 0.0;
        let d = 2.0 * r;
        for &id in &self.active {
            let s = self.now[id as usize];
            self.grid
                .for_each_near(s.x, s.y, d + 1.0, d + 1.0, d + 1.0, |n| {
                    if n.id != id {
                        let o = self.now[n.id as usize];
                        let dist = ((o.x - s.x).powi(2) + (o.y - s.y).powi(2)).sqrt();
                        worst = worst.max(d - dist);
                    }
                });
        }
        worst
    }
}
