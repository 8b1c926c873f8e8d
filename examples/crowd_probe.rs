//! Diagnostic: deck occupancy and speed against time for one run.
//! cargo run --release --example crowd_probe -- WIDTH RHO [name=value ...]
use footbridge_crowd::crowd::{simulate, CrowdParams, CrowdScenario};
fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let (b, rho): (f64, f64) = (a[0].parse().unwrap(), a[1].parse().unwrap());
    let mut p = serde_json::to_value(CrowdParams::default()).unwrap();
    for kv in &a[2..] {
        let (k, v) = kv.split_once('=').unwrap();
        p[k] = serde_json::from_str(v).unwrap();
    }
    let p: CrowdParams = serde_json::from_value(p).unwrap();
    let sc = CrowdScenario::new(60.0, b, rho).unwrap();
    let run = simulate(&sc, &p, 1).unwrap();
    let t = &run.trajectories;
    let mut on = vec![0u32; t.samples];
    let mut sp = vec![0f64; t.samples];
    for tr in &t.tracks {
        for (k, &x) in tr.position_m.iter().enumerate() {
            if (0.0..=60.0).contains(&x) {
                on[tr.first_sample + k] += 1;
                sp[tr.first_sample + k] += tr.speed_m_s[k];
            }
        }
    }
    for k in (0..t.samples).step_by(100) {
        println!(
            "t {:6.0} s  deck density {:.3}  speed {:.3}",
            k as f64 * 0.2,
            on[k] as f64 / (60.0 * b),
            sp[k] / on[k].max(1) as f64
        );
    }
}
