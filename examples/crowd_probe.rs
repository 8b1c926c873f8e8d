//! Diagnostic of one crowd run: deck occupancy and speed against time; with
//! `--map` a space-time map of deck speed/density (5-m bins, every 2 s from
//! 300 s on: where waves, holes and end effects show); with `--walkers` the
//! deciles of the walkers' mean deck speeds over T_full and the speed history
//! of six walkers crossing in its middle, in 2-s means along the deck (whether
//! the spread is between walkers or within walks, and of what kind).
//! cargo run --release --example crowd_probe -- WIDTH RHO [--map|--walkers] [seed=N] [name=value ...]
use footbridge_crowd::crowd::{run_stats, simulate, CrowdParams, CrowdRun, CrowdScenario};
fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let (b, rho): (f64, f64) = (a[0].parse().unwrap(), a[1].parse().unwrap());
    let map = a.iter().any(|x| x == "--map");
    let walkers = a.iter().any(|x| x == "--walkers");
    let mut p = serde_json::to_value(CrowdParams::default()).unwrap();
    let mut seed = 1;
    for kv in a[2..].iter().filter(|x| !x.starts_with("--")) {
        let (k, v) = kv.split_once('=').unwrap();
        if k == "seed" {
            seed = v.parse().unwrap();
        } else {
            p[k] = serde_json::from_str(v).unwrap();
        }
    }
    let p: CrowdParams = serde_json::from_value(p).unwrap();
    let sc = CrowdScenario::new(60.0, b, rho).unwrap();
    let run = simulate(&sc, &p, seed).unwrap();
    if walkers {
        print_walkers(&sc, &run);
        return;
    }
    let t = &run.trajectories;
    // per sample and 5-m bin of the deck: speed sum and pedestrians
    let bins = 12;
    let mut sum = vec![vec![0f64; bins]; t.samples];
    let mut cnt = vec![vec![0u32; bins]; t.samples];
    for tr in &t.tracks {
        for (k, &x) in tr.position_m.iter().enumerate() {
            if (0.0..60.0).contains(&x) {
                let j = (x / 5.0) as usize;
                sum[tr.first_sample + k][j] += tr.speed_m_s[k];
                cnt[tr.first_sample + k][j] += 1;
            }
        }
    }
    if map {
        for k in (1500..t.samples.min(2300)).step_by(10) {
            let row: Vec<String> = (0..bins)
                .map(|j| {
                    let (v, n) = (
                        sum[k][j] / cnt[k][j].max(1) as f64,
                        cnt[k][j] as f64 / (5.0 * b),
                    );
                    format!("{v:4.2}/{n:3.1}")
                })
                .collect();
            println!("{:5.0} {}", k as f64 * 0.2, row.join(" "));
        }
        return;
    }
    for k in (0..t.samples).step_by(100) {
        let on: u32 = cnt[k].iter().sum();
        let speed: f64 = sum[k].iter().sum();
        println!(
            "t {:6.0} s  deck density {:.3}  speed {:.3}",
            k as f64 * 0.2,
            on as f64 / (60.0 * b),
            speed / on.max(1) as f64
        );
    }
}

/// `--walkers`: deciles of the walkers' mean deck speed over T_full (walkers
/// with at least 10 s there) and six walkers' speeds in 2-s means.
fn print_walkers(sc: &CrowdScenario, run: &CrowdRun) {
    let st = run_stats(sc, &run.trajectories);
    let (from, to) = (st.full_from_sample, st.full_to_sample);
    let on_deck = |x: f64| (0.0..=sc.deck_length_m).contains(&x);
    let mut means: Vec<f64> = Vec::new();
    for t in &run.trajectories.tracks {
        let (mut count, mut sum) = (0.0, 0.0);
        for (k, (&x, &v)) in t.position_m.iter().zip(&t.speed_m_s).enumerate() {
            if (from..=to).contains(&(t.first_sample + k)) && on_deck(x) {
                count += 1.0;
                sum += v;
            }
        }
        if count >= 50.0 {
            means.push(sum / count);
        }
    }
    means.sort_by(f64::total_cmp);
    if !means.is_empty() {
        let deciles: Vec<String> = (0..=10)
            .map(|q| format!("{:.2}", means[q * (means.len() - 1) / 10]))
            .collect();
        println!(
            "walkers' mean deck speed over T_full, deciles [m/s]: {}",
            deciles.join(" ")
        );
    }
    let mid = (from + to) / 2;
    let crossing_mid = run
        .trajectories
        .tracks
        .iter()
        .zip(&run.desired_speed_m_s)
        .filter(|(t, _)| t.first_sample <= mid && t.first_sample + 50 >= mid)
        .take(6);
    for (t, v0) in crossing_mid {
        let history: Vec<String> = t
            .speed_m_s
            .chunks(10)
            .zip(t.position_m.chunks(10))
            .filter(|(_, x)| on_deck(x[0]))
            .map(|(v, _)| format!("{:.2}", v.iter().sum::<f64>() / v.len() as f64))
            .collect();
        println!("v0 {v0:.2} m/s: {}", history.join(" "));
    }
}
