//! Calibration driver: runs the crowd on the paper's 12 cells (or a subset)
//! and prints our Table 4 beside the paper's.
//!
//! cargo run --release --example calibrate -- [--runs N] [--threads N]
//!     [--cells all|lo|B:RHO,...] [--set name=value ...]

use footbridge_crowd::crowd::stats::for_each_deck_sample;
use footbridge_crowd::crowd::{run_stats, simulate, CrowdParams, CrowdScenario, StepFrequencyPool};
use footbridge_crowd::spectral::mgesm::{
    TABLE4_DENSITIES, TABLE4_MEAN_HZ, TABLE4_STD_HZ, TABLE4_WIDTHS,
};
use footbridge_crowd::timedomain::Trajectories;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut runs = 2usize;
    let mut threads = 2usize;
    let mut cells: Vec<(usize, usize)> = (0..3).flat_map(|w| (0..4).map(move |d| (w, d))).collect();
    let mut params = serde_json::to_value(CrowdParams::default()).unwrap();
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--runs" => runs = args[i + 1].parse().unwrap(),
            "--threads" => threads = args[i + 1].parse().unwrap(),
            "--cells" => {
                if args[i + 1] != "all" {
                    cells = args[i + 1]
                        .split(',')
                        .map(|c| {
                            let (w, d) = c.split_once(':').unwrap();
                            (w.parse().unwrap(), d.parse().unwrap())
                        })
                        .collect()
                }
            }
            "--set" => {
                let (k, v) = args[i + 1].split_once('=').unwrap();
                params[k] = serde_json::from_str(v).unwrap();
            }
            other => panic!("unknown {other}"),
        }
        i += 2;
    }
    let params: CrowdParams = serde_json::from_value(params).unwrap();
    params.validate().unwrap();
    let jobs: Vec<(usize, usize, u64)> = cells
        .iter()
        .flat_map(|&(w, d)| (0..runs as u64).map(move |s| (w, d, s)))
        .collect();
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::new());
    let started = std::time::Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let j = next.fetch_add(1, Ordering::Relaxed);
                let Some(&(w, d, seed)) = jobs.get(j) else {
                    break;
                };
                let sc = CrowdScenario::new(60.0, TABLE4_WIDTHS[w], TABLE4_DENSITIES[d]).unwrap();
                let t0 = std::time::Instant::now();
                let run = simulate(&sc, &params, seed + 1000 * (w * 4 + d) as u64).unwrap();
                let cpu = t0.elapsed().as_secs_f64();
                let st = run_stats(&sc, &run.trajectories);
                let between = between_agent_variance(
                    &sc,
                    &run.trajectories,
                    st.full_from_sample,
                    st.full_to_sample,
                );
                if st.full_occupancy_s == 0.0 {
                    let mut on = vec![0u32; run.trajectories.samples];
                    for t in &run.trajectories.tracks {
                        for (k, &x) in t.position_m.iter().enumerate() {
                            if (0.0..=60.0).contains(&x) {
                                on[t.first_sample + k] += 1;
                            }
                        }
                    }
                    eprintln!(
                        "B {} rho {}: never full; peak deck density {:.3}",
                        sc.deck_width_m,
                        sc.density_ped_m2,
                        *on.iter().max().unwrap() as f64 / (60.0 * sc.deck_width_m)
                    );
                }
                results.lock().unwrap().push((
                    w,
                    d,
                    st,
                    run.agent_seconds,
                    cpu,
                    run.max_overlap_m,
                    run.completed,
                    between,
                ));
            });
        }
    });
    let results = results.into_inner().unwrap();
    println!("B    rho  | n_m ours  paper   diff   | n_std ours paper  ratio | v ours  dens   Tfull | kag-s/s overlap | between-agent share");
    let mut worst_m: f64 = 0.0;
    let mut worst_s: f64 = 0.0;
    for &(w, d) in &cells {
        let mine: Vec<_> = results.iter().filter(|r| r.0 == w && r.1 == d).collect();
        let mut pool = StepFrequencyPool::default();
        let (mut v, mut dens, mut tf, mut ags, mut cpu, mut ov) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0f64);
        let mut between = 0.0;
        for r in &mine {
            pool.merge(&r.2.step_frequency);
            v += r.2.speed_mean_m_s;
            dens += r.2.deck_density_mean_ped_m2;
            tf += r.2.full_occupancy_s;
            ags += r.3;
            cpu += r.4;
            ov = ov.max(r.5);
            between += r.7;
            if !r.6 {
                println!("  (run not completed)");
            }
        }
        let k = mine.len() as f64;
        let (pm, ps) = (TABLE4_MEAN_HZ[w][d], TABLE4_STD_HZ[w][d]);
        worst_m = worst_m.max((pool.mean_hz() - pm).abs());
        worst_s = worst_s.max((pool.std_hz() / ps - 1.0).abs());
        println!(
            "{:.1}  {:.1}  | {:.4}  {:.4}  {:+.4} | {:.4}  {:.4}  {:.2}  | {:.3}  {:.3}  {:5.0} | {:5.0}  {:.3} | {:.2}",
            TABLE4_WIDTHS[w], TABLE4_DENSITIES[d], pool.mean_hz(), pm, pool.mean_hz() - pm, pool.std_hz(), ps,
            pool.std_hz() / ps, v / k, dens / k, tf / k, ags / cpu / 1000.0, ov,
            between / k / pool.std_hz().powi(2)
        );
    }
    println!(
        "worst |Δn_m| {worst_m:.4} Hz, worst |std ratio − 1| {worst_s:.2}; wall {:.1} s",
        started.elapsed().as_secs_f64()
    );
}

/// Variance of the per-pedestrian mean step frequency over samples
/// first..=last on the deck (weighted by samples) [Hz²]: the part of the
/// pooled variance that is between walkers rather than within each walk.
fn between_agent_variance(sc: &CrowdScenario, t: &Trajectories, first: usize, last: usize) -> f64 {
    // per track: samples and sum of step frequencies
    let mut per_track = vec![(0.0, 0.0); t.tracks.len()];
    for_each_deck_sample(sc, t, first, last, |i, n_hz, _| {
        per_track[i].0 += 1.0;
        per_track[i].1 += n_hz;
    });
    let (mut w, mut s, mut s2) = (0.0, 0.0, 0.0);
    for &(c, sum) in per_track.iter().filter(|(c, _)| *c > 0.0) {
        let m = sum / c;
        w += c;
        s += c * m;
        s2 += c * m * m;
    }
    if w == 0.0 {
        return 0.0;
    }
    let mean = s / w;
    s2 / w - mean * mean
}
