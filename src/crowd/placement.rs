//! Where the walkers of a crowd run start: 10ρBL discs in the paper's
//! starting area, or ρBP on the steady scenario's ring ([`super::steady`]),
//! placed uniformly at random without overlaps, and each one's desired speed
//! from the truncated Gaussian of paper §3.1.

use super::grid::{Around, CellGrid};
use super::params::CrowdParams;
use super::scenario::{CrowdScenario, ScenarioKind};
use super::steady::Ring;
use crate::error::Error;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// Extra clearance kept between placed discs \[m\], so no two start in contact.
pub const PLACEMENT_CLEARANCE_M: f64 = 0.02;

/// Initial position and desired speed of every pedestrian.
pub struct Placement {
    /// Position along the walkway of each pedestrian (−10L to 0) \[m\].
    pub x_m: Vec<f64>,
    /// Position across the walkway of each pedestrian \[m\].
    pub y_m: Vec<f64>,
    /// Desired speed v⁰ of each pedestrian [m/s].
    pub desired_speed_m_s: Vec<f64>,
}

/// Places 10ρBL discs of radius r uniformly in [−10L, 0] × [r, B − r] (the
/// steady scenario: ρBP on its ring) by random sequential addition
/// (rejecting overlaps), and draws each desired speed from the truncated
/// Gaussian of paper §3.1 (by rejection).
pub fn place(
    scenario: &CrowdScenario,
    params: &CrowdParams,
    rng: &mut ChaCha8Rng,
) -> Result<Placement, Error> {
    let r = params.body_radius_m;
    let b = scenario.deck_width_m;
    if b < 2.0 * r + 0.1 {
        return Err(Error::input(
            "bridge.width_m",
            format!("{b} m is too narrow for pedestrians of radius {r} m"),
        ));
    }
    let (x_lo, x_hi, n) = match scenario.kind {
        ScenarioKind::Paper => (-scenario.start_area_length_m(), 0.0, scenario.pedestrians()),
        ScenarioKind::Steady => {
            let ring = Ring::of(scenario, params);
            (ring.start_m, ring.end_m, ring.pedestrians(scenario))
        }
    };
    let (x_m, y_m) = place_discs(scenario, [x_lo, x_hi], n, r, rng)?;
    let desired_speed_m_s = desired_speeds(params, x_m.len(), rng)?;
    Ok(Placement {
        x_m,
        y_m,
        desired_speed_m_s,
    })
}

/// Positions of `n` discs of radius `r` in [x_lo, x_hi] across the deck's
/// width, by random sequential addition (rejecting overlaps).
fn place_discs(
    scenario: &CrowdScenario,
    [x_lo, x_hi]: [f64; 2],
    n: usize,
    r: f64,
    rng: &mut ChaCha8Rng,
) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let b = scenario.deck_width_m;
    let length = x_hi - x_lo;
    let min_gap = 2.0 * r + PLACEMENT_CLEARANCE_M;
    let mut grid = CellGrid::new(min_gap.max(0.5));
    grid.reset_bounds(x_lo, x_hi, b);
    let (mut x_m, mut y_m) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut attempts_left = 2000 * n + 10_000;
    while x_m.len() < n {
        if attempts_left == 0 {
            return Err(Error::input(
                "densities_ped_m2",
                format!(
                    "{} ped/m² cannot be placed without overlaps",
                    scenario.density_ped_m2
                ),
            ));
        }
        attempts_left -= 1;
        let x = x_lo + rng.random::<f64>() * length;
        let y = r + rng.random::<f64>() * (b - 2.0 * r);
        let mut free = true;
        grid.for_each_near(Around::square(x, y, min_gap), |p| {
            let (dx, dy) = (p.x - x, p.y - y);
            if dx * dx + dy * dy < min_gap * min_gap {
                free = false;
            }
        });
        if free {
            grid.insert_unsorted(x, y, x_m.len() as u32);
            x_m.push(x);
            y_m.push(y);
        }
    }
    Ok((x_m, y_m))
}

/// `n` desired speeds from the truncated Gaussian of paper §3.1 (by rejection).
fn desired_speeds(params: &CrowdParams, n: usize, rng: &mut ChaCha8Rng) -> Result<Vec<f64>, Error> {
    let normal = Normal::new(
        params.desired_speed_mean_m_s,
        params.desired_speed_std_m_s.max(1e-12),
    )
    .map_err(|e| Error::input("traffic.crowd.desired_speed_std_m_s", e.to_string()))?;
    let (lo, hi) = (params.desired_speed_min_m_s, params.desired_speed_max_m_s);
    Ok((0..n)
        .map(|_| loop {
            let v = normal.sample(rng);
            if (lo..=hi).contains(&v) {
                break v;
            }
        })
        .collect())
}
