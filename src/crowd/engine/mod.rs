//! The crowd step loop as a pipeline of named stages, as JuPedSim's
//! `Simulation::Iterate` reads: every 0.2 s **sample** the trajectories and
//! let the agents past the run-out **exit**; then every step build the
//! **neighbourhood** (the grid of the frozen current generation), let every
//! agent **perceive** (adding its pairs' terms to both partners' sums),
//! **advance** every agent into the other buffer, and **swap**. The stages
//! are methods of `agents` (the double-buffered agents) and `record`
//! (the tracks). The steady scenario's ring has no exit: its agents wrap
//! round in the swap, and its run lasts a warm-up and a recording window.

mod agents;
mod record;

use self::agents::Agents;
use self::record::Recorder;
pub use super::grid::GRID_CELL_M;
use super::model::{OperationalModel, SocialForce};
use super::params::CrowdParams;
use super::placement::place;
pub use super::scenario::RECORD_BEFORE_DECK_M;
use super::scenario::{CrowdScenario, ScenarioKind};
use super::steady::{window_s, Ring};
use crate::error::Error;
use crate::trajectory::{Trajectories, CROWD_SAMPLE_INTERVAL_S};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Slowest mean progress assumed before a run is cut off as stuck [m/s].
pub const STUCK_SPEED_M_S: f64 = 0.05;

/// One simulated crowd: every pedestrian's trajectory, and how the run ended.
#[derive(Debug, Clone)]
pub struct CrowdRun {
    /// Every recorded track, sampled every 0.2 s.
    pub trajectories: Trajectories,
    /// Desired speed of each track's pedestrian [m/s] (same order as tracks).
    pub desired_speed_m_s: Vec<f64>,
    /// False if the run hit its time limit before everyone crossed.
    pub completed: bool,
    /// Simulated agent-seconds (active agents × dt summed over steps).
    pub agent_seconds: f64,
    /// Largest overlap of two discs seen at the checked samples (every 5 s) \[m\].
    pub max_overlap_m: f64,
    /// Smallest clearance between a disc and a wall at the checked samples \[m\]
    /// (negative would be a wall crossing).
    pub min_wall_clearance_m: f64,
    /// The steady scenario's recording window, its first and last samples
    /// (None for the paper's scenario, whose window is T_full).
    pub steady_window: Option<(usize, usize)>,
}

/// Simulates one run of `scenario` with the social-force model.
pub fn simulate(
    scenario: &CrowdScenario,
    params: &CrowdParams,
    seed: u64,
) -> Result<CrowdRun, Error> {
    params.validate()?;
    let mut model = SocialForce::new(*params, scenario.corridor());
    simulate_with(scenario, params, &mut model, seed)
}

/// Simulates one run with any operational model built for the scenario's
/// walkway (`params` gives the time step, body radius, run-out and
/// desired-speed distribution).
pub fn simulate_with<M: OperationalModel>(
    scenario: &CrowdScenario,
    params: &CrowdParams,
    model: &mut M,
    seed: u64,
) -> Result<CrowdRun, Error> {
    let dt = params.time_step_s;
    let steps_per_sample = steps_per_sample(dt)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let placement = place(scenario, params, &mut rng)?;
    let width_m = scenario.corridor().width_m;
    let ring = (scenario.kind == ScenarioKind::Steady).then(|| Ring::of(scenario, params));
    let mut agents = Agents::new(placement, width_m, ring);
    model.start(agents.len());
    let mut record = Recorder::new(
        agents.len(),
        scenario.deck_length_m,
        params.body_radius_m,
        width_m,
    );
    let mut stepper = Stepper {
        noise_seed: seed ^ 0xC0FF_EE00_D15E_A5E5,
        step: 0,
        agent_seconds: 0.0,
        dt,
    };
    let Some(ring) = ring else {
        let walkway_end_m = scenario.deck_length_m + params.run_out_m;
        let max_steps = max_steps(scenario, walkway_end_m, dt);
        loop {
            if stepper.step.is_multiple_of(steps_per_sample) {
                record.sample(&agents);
                agents.exit(walkway_end_m);
                if agents.active().is_empty() || stepper.step >= max_steps {
                    break;
                }
            }
            stepper.step(&mut agents, model);
        }
        return Ok(record.finish(agents, stepper.agent_seconds));
    };
    let window = run_ring(
        scenario,
        ring.warm_up_s(params),
        steps_per_sample,
        (&mut agents, &mut record, model),
        &mut stepper,
    );
    let mut run = record.finish(agents, stepper.agent_seconds);
    run.completed = true;
    run.steady_window = Some(window);
    Ok(run)
}

/// The step stage common to both scenarios: neighbourhood, perceive,
/// advance, swap, and the agent-seconds so far.
struct Stepper {
    noise_seed: u64,
    step: u64,
    agent_seconds: f64,
    dt: f64,
}

impl Stepper {
    fn step<M: OperationalModel>(&mut self, agents: &mut Agents, model: &mut M) {
        agents.neighbourhood(model);
        agents.perceive(model);
        agents.advance(model, self.noise_seed, self.step);
        agents.swap();
        self.agent_seconds += agents.active().len() as f64 * self.dt;
        self.step += 1;
    }
}

/// The ring's schedule: a warm-up of `warm_up_s`, then a recording window
/// as long as the paper's T_full at the walkers' mean speed over the
/// warm-up's second half ([`window_s`]); every sample recorded. Returns the
/// window's first and last samples.
fn run_ring<M: OperationalModel>(
    scenario: &CrowdScenario,
    warm_up_s: f64,
    steps_per_sample: u64,
    (agents, record, model): (&mut Agents, &mut Recorder, &mut M),
    stepper: &mut Stepper,
) -> (usize, usize) {
    let samples_of = |duration_s: f64| (duration_s / CROWD_SAMPLE_INTERVAL_S).round() as usize;
    let warm_up = samples_of(warm_up_s).max(1);
    let (mut speed_sum, mut speed_count) = (0.0, 0usize);
    let mut window_end = usize::MAX;
    loop {
        if stepper.step.is_multiple_of(steps_per_sample) {
            let sample = (stepper.step / steps_per_sample) as usize;
            record.sample(agents);
            if 2 * sample >= warm_up && sample < warm_up {
                speed_sum += agents.mean_speed_m_s();
                speed_count += 1;
            }
            if sample == warm_up {
                let speed = (speed_sum / speed_count.max(1) as f64).max(STUCK_SPEED_M_S);
                window_end = warm_up + samples_of(window_s(scenario.deck_length_m, speed)).max(1);
            }
            if sample == window_end {
                return (warm_up, window_end);
            }
        }
        stepper.step(agents, model);
    }
}

/// Time steps per 0.2-s trajectory sample; the step must divide it.
fn steps_per_sample(dt: f64) -> Result<u64, Error> {
    let steps = (CROWD_SAMPLE_INTERVAL_S / dt).round() as u64;
    if steps == 0 || ((steps as f64) * dt - CROWD_SAMPLE_INTERVAL_S).abs() > 1e-9 {
        return Err(Error::input(
            "traffic.crowd.time_step_s",
            format!("{dt} s must divide the 0.2-s sample interval"),
        ));
    }
    Ok(steps)
}

/// The step after which a run is cut off as stuck: the whole walkway at
/// [`STUCK_SPEED_M_S`].
fn max_steps(scenario: &CrowdScenario, walkway_end_m: f64, dt: f64) -> u64 {
    let max_time =
        (scenario.start_area_length_m() + walkway_end_m + RECORD_BEFORE_DECK_M) / STUCK_SPEED_M_S;
    (max_time / dt).ceil() as u64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crowd::grid::CellGrid;
    use crate::crowd::model::{AgentState, Intent, PairSums};

    /// Every agent walks straight on at `speed_m_s`, whatever is around it;
    /// it counts how often each agent perceives (once a step while active).
    struct ConstantVelocity {
        speed_m_s: f64,
        dt: f64,
        perceived: Vec<u64>,
    }

    impl OperationalModel for ConstantVelocity {
        fn start(&mut self, agents: usize) {
            self.perceived = vec![0; agents];
        }

        fn wish_m_s(&self, _id: u32) -> f32 {
            0.0
        }

        fn perceive(
            &mut self,
            id: u32,
            _me: AgentState,
            _desired_speed_m_s: f64,
            _grid: &CellGrid,
            _sums: &mut [PairSums],
        ) -> Intent {
            self.perceived[id as usize] += 1;
            Intent::default()
        }

        fn advance(
            &self,
            me: AgentState,
            _desired_speed_m_s: f64,
            _intent: Intent,
            _sums: PairSums,
            _noise: [f64; 2],
        ) -> AgentState {
            AgentState {
                x: me.x + self.dt * self.speed_m_s,
                vx: self.speed_m_s,
                ..me
            }
        }
    }

    /// The crowd loop alone, by hand: at 1.25 m/s and dt = 0.2 s (one step a
    /// sample) agent i is at xᵢ = x0ᵢ + 0.25 s at sample s. Its track starts
    /// at the first sample with xᵢ ≥ −12 m (0 if placed there), ends with the
    /// first sample past the 10-m deck, and it leaves at the first sample
    /// past deck + run-out (15 m), perceiving once a step until then; the run
    /// ends at the sample where the last one leaves.
    #[test]
    fn a_constant_velocity_crowd_is_recorded_from_before_the_deck_and_leaves_after_it() {
        let scenario = CrowdScenario::new(10.0, 2.0, 0.02).unwrap();
        let params = CrowdParams {
            run_out_m: 5.0,
            ..CrowdParams::default()
        };
        let (seed, step_m) = (5, 0.25);
        let placed = place(&scenario, &params, &mut ChaCha8Rng::seed_from_u64(seed)).unwrap();
        assert_eq!(placed.x_m.len(), 4);
        let mut model = ConstantVelocity {
            speed_m_s: 1.25,
            dt: 0.2,
            perceived: Vec::new(),
        };
        let run = simulate_with(&scenario, &params, &mut model, seed).unwrap();
        // the first sample at or past x, the first past x
        let at_or_past = |x0: f64, x: f64| larger_zero(((x - x0) / step_m).ceil());
        let past = |x0: f64, x: f64| ((x - x0) / step_m).floor() as usize + 1;
        let leaves: Vec<usize> = placed.x_m.iter().map(|&x0| past(x0, 15.0)).collect();
        assert!(run.completed);
        assert_eq!(run.trajectories.samples, leaves.iter().max().unwrap() + 1);
        assert_eq!(run.trajectories.tracks.len(), 4);
        assert_eq!(run.desired_speed_m_s, placed.desired_speed_m_s);
        for (i, (track, &x0)) in run.trajectories.tracks.iter().zip(&placed.x_m).enumerate() {
            let (first, last) = (at_or_past(x0, -RECORD_BEFORE_DECK_M), past(x0, 10.0));
            assert_eq!(track.first_sample, first, "agent {i} at {x0}");
            assert_eq!(track.position_m.len(), last - first + 1, "agent {i}");
            for (j, (&x, &v)) in track.position_m.iter().zip(&track.speed_m_s).enumerate() {
                let s = first + j;
                assert!((x - (x0 + step_m * s as f64)).abs() < 1e-9, "{i} {s}: {x}");
                assert_eq!(v, if s == 0 { 0.0 } else { 1.25 });
            }
            assert_eq!(model.perceived[i], leaves[i] as u64, "agent {i}");
        }
        let agent_steps: usize = leaves.iter().sum();
        assert!((run.agent_seconds - 0.2 * agent_steps as f64).abs() < 1e-9);
    }

    /// ⌈x⌉ as a sample index, 0 for a negative x.
    fn larger_zero(x: f64) -> usize {
        if x > 0.0 {
            x as usize
        } else {
            0
        }
    }
}
