//! The agents of one run as the step loop owns them: two generations of
//! kinematic state (the frozen current one and the next), each agent's
//! desired speed, intent and pair sums, the active ids and the neighbour
//! grid. Buffers are allocated once per run and reused every step; each
//! method is one stage of the step. On the steady scenario's ring the grid
//! also holds a ghost of every agent within the seam reach of either end,
//! shifted by the ring's length and numbered id + n (n agents): its
//! neighbours see it and add its pair terms to its own sums, which are
//! folded into the agent's; it perceives nothing itself.

use super::GRID_CELL_M;
use crate::crowd::grid::{Around, CellGrid, Neighbour};
use crate::crowd::model::{fluctuation, AgentState, Intent, OperationalModel, PairSums};
use crate::crowd::placement::Placement;
use crate::crowd::steady::Ring;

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
    /// The steady scenario's ring (None: the paper's open walkway).
    ring: Option<Ring>,
    /// Ids of this step's ghosts (the ring only).
    ghosts: Vec<u32>,
    /// Times each agent has wrapped from the ring's end to its start.
    laps: Vec<u32>,
}

impl Agents {
    /// The agents of `placement` at rest, all active, on a walkway `width_m`
    /// wide, open or closed into `ring`.
    pub fn new(placement: Placement, width_m: f64, ring: Option<Ring>) -> Self {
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
            sums: vec![PairSums::default(); if ring.is_some() { 2 * n } else { n }],
            active: (0..n as u32).collect(),
            packed: Vec::with_capacity(n),
            grid: CellGrid::new(GRID_CELL_M),
            width_m,
            ring,
            ghosts: Vec::new(),
            laps: vec![0; n],
        }
    }

    /// Times agent `id` has wrapped round the ring (0 on an open walkway).
    #[inline]
    pub fn laps(&self, id: u32) -> u32 {
        self.laps[id as usize]
    }

    /// Number of agents the run started with.
    pub fn len(&self) -> usize {
        self.now.len()
    }

    /// Ids of the agents still on the walkway, ascending.
    pub fn active(&self) -> &[u32] {
        &self.active
    }

    /// Mean speed |v| of the active agents [m/s] (0 for none).
    pub fn mean_speed_m_s(&self) -> f64 {
        let sum: f64 = self
            .active
            .iter()
            .map(|&id| {
                let s = self.now[id as usize];
                (s.vx * s.vx + s.vy * s.vy).sqrt()
            })
            .sum();
        sum / self.active.len().max(1) as f64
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
        if let Some(ring) = self.ring {
            self.add_ghosts(ring);
        }
        self.grid.build(self.width_m, &self.packed);
        for &id in self.active.iter().chain(&self.ghosts) {
            self.sums[id as usize] = PairSums::default();
        }
    }

    /// The ghosts of the agents within the seam reach of either end of
    /// `ring`, shifted by its length, added to the packed agents.
    fn add_ghosts(&mut self, ring: Ring) {
        let (n, length) = (self.now.len() as u32, ring.length_m());
        let (low, high) = (
            ring.start_m + ring.seam_reach_m,
            ring.end_m - ring.seam_reach_m,
        );
        self.ghosts.clear();
        let real = self.packed.len();
        for k in 0..real {
            let a = self.packed[k];
            let shift = if a.x < low {
                length
            } else if a.x >= high {
                -length
            } else {
                continue;
            };
            self.ghosts.push(a.id + n);
            self.packed.push(Neighbour {
                x: a.x + shift,
                id: a.id + n,
                ..a
            });
        }
    }

    /// Perceive: every active agent's intent and pair terms, in cell order so
    /// that consecutive agents share their neighbours in cache.
    /// On the ring the ghosts are skipped, and their sums then folded into
    /// their agents'.
    pub fn perceive<M: OperationalModel>(&mut self, model: &mut M) {
        let n = self.now.len() as u32;
        for item in self.grid.items() {
            if item.id >= n {
                continue;
            }
            let (id, i) = (item.id, item.id as usize);
            self.intents[i] = model.perceive(
                id,
                self.now[i],
                self.desired_speed_m_s[i],
                &self.grid,
                &mut self.sums,
            );
        }
        for &ghost in &self.ghosts {
            let g = self.sums[ghost as usize];
            let own = &mut self.sums[(ghost - n) as usize];
            own.fx += g.fx;
            own.fy += g.fy;
            own.push_x += g.push_x;
            own.push_y += g.push_y;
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

    /// Swap: the next generation becomes the current one; on the ring an
    /// agent past its end re-enters at its start (one lap more).
    pub fn swap(&mut self) {
        std::mem::swap(&mut self.now, &mut self.next);
        if let Some(ring) = self.ring {
            for &id in &self.active {
                let s = &mut self.now[id as usize];
                if s.x >= ring.end_m {
                    s.x -= ring.length_m();
                    self.laps[id as usize] += 1;
                }
            }
        }
    }

    /// Largest overlap 2r − |xᵢ − xⱼ| among active agents of radius `r`
    /// (grid from the previous step) \[m\].
    pub fn largest_overlap(&self, r: f64) -> f64 {
        let mut worst: f64 = 0.0;
        let d = 2.0 * r;
        let agents = self.now.len() as u32;
        for &id in &self.active {
            let s = self.now[id as usize];
            self.grid
                .for_each_near(Around::square(s.x, s.y, d + 1.0), |n| {
                    // pairs across the ring's seam (ghosts) are not checked
                    if n.id != id && n.id < agents {
                        let o = self.now[n.id as usize];
                        let dist = ((o.x - s.x).powi(2) + (o.y - s.y).powi(2)).sqrt();
                        worst = worst.max(d - dist);
                    }
                });
        }
        worst
    }
}
