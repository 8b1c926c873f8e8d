//! The step loop: grid rebuild from the frozen current generation, the
//! operational model's two passes (every agent perceives, adding its pairs'
//! terms to both partners' sums; every agent advances into the other
//! buffer), swap; every 0.2 s a trajectory sample; agents leave once past the
//! deck end. Buffers are allocated once per run and reused every step.

use super::grid::{CellGrid, Neighbour};
use super::model::{fluctuation, AgentState, Intent, OperationalModel, PairSums, SocialForce};
use super::params::CrowdParams;
use super::scenario::{place, CrowdScenario};
use crate::error::InputError;
use crate::timedomain::{Track, Trajectories, CROWD_SAMPLE_INTERVAL_S};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A track starts this far before the deck entrance [m]: at the fastest
/// desired speed (2.05 m/s) 5 s of walking is 10.25 m, so the 5-s moving
/// average of speed is warm when the pedestrian steps on the deck.
pub const RECORD_BEFORE_DECK_M: f64 = 12.0;
/// Side of the neighbour grid's cells [m]: measured fastest for the paper's
/// B 2.7 m at ρ 1.5 among 0.5-1.35 m (0.7 m: +12 % on 1 m there, equal at
/// B 1.5 and 4.5; README "Benchmarks").
pub const GRID_CELL_M: f64 = 0.7;
/// Slowest mean progress assumed before a run is cut off as stuck [m/s].
pub const STUCK_SPEED_M_S: f64 = 0.05;

/// Where an agent's track is: not started (more than 12 m before the deck),
/// being recorded, or closed (past the deck, walking the run-out).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum TrackState {
    NotYet,
    Recording,
    Closed,
}

/// One simulated crowd: every pedestrian's trajectory, and how the run ended.
#[derive(Debug, Clone)]
pub struct CrowdRun {
    pub trajectories: Trajectories,
    /// Desired speed of each track's pedestrian [m/s] (same order as tracks).
    pub desired_speed_m_s: Vec<f64>,
    /// False if the run hit its time limit before everyone crossed.
    pub completed: bool,
    /// Simulated agent-seconds (active agents × dt summed over steps).
    pub agent_seconds: f64,
    /// Largest overlap of two discs seen at the checked samples (every 5 s) [m].
    pub max_overlap_m: f64,
    /// Smallest clearance between a disc and a wall at the checked samples [m]
    /// (negative would be a wall crossing).
    pub min_wall_clearance_m: f64,
}

/// Simulates one run of `scenario` with the social-force model.
pub fn simulate(
    scenario: &CrowdScenario,
    params: &CrowdParams,
    seed: u64,
) -> Result<CrowdRun, InputError> {
    params.validate()?;
    let model = SocialForce::new(*params, scenario.corridor());
    simulate_with(scenario, params, &model, seed)
}

/// Simulates one run with any operational model built for the scenario's
/// walkway (`params` gives the time step, body radius and desired-speed
/// distribution).
pub fn simulate_with<M: OperationalModel>(
    scenario: &CrowdScenario,
    params: &CrowdParams,
    model: &M,
    seed: u64,
) -> Result<CrowdRun, InputError> {
    let dt = params.time_step_s;
    let steps_per_sample = (CROWD_SAMPLE_INTERVAL_S / dt).round() as u64;
    if steps_per_sample == 0
        || ((steps_per_sample as f64) * dt - CROWD_SAMPLE_INTERVAL_S).abs() > 1e-9
    {
        return Err(InputError::new(
            "traffic.crowd.time_step_s",
            format!("{dt} s must divide the 0.2-s sample interval"),
        ));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let placement = place(scenario, params, &mut rng)?;
    let n = placement.x_m.len();
    let corridor = scenario.corridor();
    let deck_end = scenario.deck_length_m;
    let walkway_end = deck_end + params.run_out_m;
    let r = params.body_radius_m;

    let mut now: Vec<AgentState> = placement
        .x_m
        .iter()
        .zip(&placement.y_m)
        .map(|(&x, &y)| AgentState {
            x,
            y,
            vx: 0.0,
            vy: 0.0,
            density_ped_m2: -1.0,
            wish_m_s: 0.0,
        })
        .collect();
    let mut next = now.clone();
    let mut intents = vec![Intent::default(); n];
    let mut sums = vec![PairSums::default(); n];
    let desired = placement.desired_speed_m_s;
    let mut active: Vec<u32> = (0..n as u32).collect();
    let mut tracks: Vec<Track> = vec![Track::default(); n];
    let mut recording = vec![TrackState::NotYet; n];
    let mut grid = CellGrid::new(GRID_CELL_M);
    let mut packed: Vec<Neighbour> = Vec::with_capacity(n);
    let noise_seed = seed ^ 0xC0FF_EE00_D15E_A5E5;

    let max_time =
        (scenario.start_area_length_m() + walkway_end + RECORD_BEFORE_DECK_M) / STUCK_SPEED_M_S;
    let max_steps = (max_time / dt).ceil() as u64;
    let mut step: u64 = 0;
    let mut sample: usize = 0;
    let mut agent_seconds = 0.0;
    let mut max_overlap: f64 = 0.0;
    let mut min_clearance = f64::INFINITY;
    loop {
        if step.is_multiple_of(steps_per_sample) {
            // a trajectory sample at t = sample · 0.2 s
            for &id in &active {
                let i = id as usize;
                let s = now[i];
                if recording[i] == TrackState::NotYet && s.x >= -RECORD_BEFORE_DECK_M {
                    recording[i] = TrackState::Recording;
                    tracks[i].first_sample = sample;
                }
                if recording[i] == TrackState::Recording {
                    tracks[i].position_m.push(s.x);
                    tracks[i].speed_m_s.push((s.vx * s.vx + s.vy * s.vy).sqrt());
                    if s.x > deck_end {
                        // the first sample past the deck ends the track
                        recording[i] = TrackState::Closed;
                    }
                }
            }
            if sample.is_multiple_of(25) {
                max_overlap = max_overlap.max(largest_overlap(&grid, &now, &active, r));
                for &id in &active {
                    let y = now[id as usize].y;
                    min_clearance = min_clearance.min(y - r).min(corridor.width_m - r - y);
                }
            }
            active.retain(|&id| now[id as usize].x <= walkway_end);
            sample += 1;
            if active.is_empty() || step >= max_steps {
                break;
            }
        }
        packed.clear();
        packed.extend(active.iter().map(|&id| {
            let s = now[id as usize];
            Neighbour {
                x: s.x,
                y: s.y,
                id,
                wish_m_s: s.wish_m_s as f32,
            }
        }));
        grid.build(corridor.width_m, &packed);
        for &id in &active {
            sums[id as usize] = PairSums::default();
        }
        // in cell order, so that consecutive agents share their neighbours in cache
        for item in grid.items() {
            let (id, i) = (item.id, item.id as usize);
            intents[i] = model.perceive(id, now[i], desired[i], &grid, &mut sums);
        }
        for &id in &active {
            let i = id as usize;
            next[i] = model.advance(
                now[i],
                desired[i],
                intents[i],
                sums[i],
                fluctuation(noise_seed, id, step),
            );
        }
        std::mem::swap(&mut now, &mut next);
        agent_seconds += active.len() as f64 * dt;
        step += 1;
    }
    let completed = active.is_empty();
    let mut desired_kept = Vec::with_capacity(n);
    let mut kept = Vec::with_capacity(n);
    for (track, v0) in tracks.into_iter().zip(desired) {
        if !track.position_m.is_empty() {
            kept.push(track);
            desired_kept.push(v0);
        }
    }
    Ok(CrowdRun {
        trajectories: Trajectories {
            sample_interval_s: CROWD_SAMPLE_INTERVAL_S,
            samples: sample,
            tracks: kept,
        },
        desired_speed_m_s: desired_kept,
        completed,
        agent_seconds,
        max_overlap_m: max_overlap,
        min_wall_clearance_m: min_clearance,
    })
}

/// Largest overlap 2r − |xᵢ − xⱼ| among active agents (grid from the previous step).
fn largest_overlap(grid: &CellGrid, now: &[AgentState], active: &[u32], r: f64) -> f64 {
    let mut worst: f64 = 0.0;
    let d = 2.0 * r;
    for &id in active {
        let s = now[id as usize];
        grid.for_each_near(s.x, s.y, d + 1.0, d + 1.0, d + 1.0, |n| {
            if n.id != id {
                let o = now[n.id as usize];
                let dist = ((o.x - s.x).powi(2) + (o.y - s.y).powi(2)).sqrt();
                worst = worst.max(d - dist);
            }
        });
    }
    worst
}
