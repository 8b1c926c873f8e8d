//! Diagnostic of one crowd run: deck occupancy and speed against time, or with
//! `--map` a space-time map of deck speed/density (5-m bins, every 2 s from
//! 300 s on: where waves, holes and end effects show).
//! cargo run --release --example crowd_probe -- WIDTH RHO [--map] [name=value ...]
use footbridge_crowd::crowd::{simulate, CrowdParams, CrowdScenario};
fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let (b, rho): (f64, f64) = (a[0].parse().unwrap(), a[1].parse().unwrap());
    let map = a.iter().any(|x| x == "--map");
    let mut p = serde_json::to_value(CrowdParams::default()).unwrap();
    for kv in a[2..].iter().filter(|x| *x != "--map") {
        let (k, v) = kv.split_once('=').unwrap();
        p[k] = serde_json::from_str(v).unwrap();
    }
    let p: CrowdParams = serde_json::from_value(p).unwrap();
    let sc = CrowdScenario::new(60.0, b, rho).unwrap();
    let run = simulate(&sc, &p, 1).unwrap();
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
