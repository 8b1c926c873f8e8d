//! The study's summary as the files `study` and `merge` write: Table 4 as
//! CSV, and a Markdown page with Table 4, the speed-density relation
//! (Figure 2, Eq 11) and the time-domain response (Figures 9, 11).

use footbridge_crowd::study::StudySummary;

/// Markdown table of the response summary (Figures 9, 11), or None when no run gave one.
pub fn response_markdown(summary: &StudySummary) -> Option<String> {
    if summary.response.is_empty() {
        return None;
    }
    let mut md = String::from("Time-domain a_max: maximum |antinode acceleration| over T_full of each B = 2.7 m crowd run (Eq 3, 6, 7, αG 280 N), mean of the runs ± standard error; beside the methods of `assess`.\n\n| bridge | ρ [ped/m²] | runs | time domain a_max [m/s²] | M-GESM | GESM | HiVOSS SDOF | HiVOSS SDOF without ψ (paper's Eq 23) | HiVOSS RS |\n|---|---|---|---|---|---|---|---|---|\n");
    for r in &summary.response {
        md.push_str(&format!(
            "| {} | {} | {} | {:.3} ± {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            r.bridge,
            r.density_ped_m2,
            r.runs,
            r.time_domain_a_max_mean_m_s2,
            r.time_domain_a_max_standard_error_m_s2,
            r.mgesm_a_max_m_s2,
            r.gesm_a_max_m_s2,
            r.hivoss_sdof_a_max_m_s2,
            r.hivoss_sdof_without_psi_m_s2,
            r.hivoss_rs_a_max_m_s2
        ));
    }
    Some(md)
}

/// CSV of Table 4, ours beside the paper's.
pub fn table4_csv(summary: &StudySummary) -> String {
    let mut out = String::from(
        "width_m,density_ped_m2,runs,step_mean_hz,paper_step_mean_hz,step_std_hz,paper_step_std_hz,speed_mean_m_s,paper_speed_m_s,eq11_speed_m_s,deck_density_mean_ped_m2,full_occupancy_mean_s\n",
    );
    for c in &summary.cells {
        out.push_str(&format!(
            "{},{},{},{:.4},{},{:.4},{},{:.4},{:.4},{:.4},{:.4},{:.1}\n",
            c.width_m,
            c.density_ped_m2,
            c.runs,
            c.step_mean_hz,
            c.paper_step_mean_hz,
            c.step_std_hz,
            c.paper_step_std_hz,
            c.speed_mean_m_s,
            c.paper_speed_m_s,
            c.eq11_speed_m_s,
            c.deck_density_mean_ped_m2,
            c.full_occupancy_mean_s
        ));
    }
    out
}

/// Markdown summary: Table 4 beside the paper's and the speed–density relation beside Eq 11.
pub fn markdown(summary: &StudySummary, response: Option<&str>) -> String {
    let mut md = String::from("# Crowd study (Venuti & Tubino, Section 3)\n\n");
    md.push_str(&format!(
        "{} runs, {:.3e} simulated agent-seconds. Worst |Δn_m| {:.4} Hz, worst |n_std ratio − 1| {:.2}.\n\n",
        summary.runs_total, summary.agent_seconds_total, summary.worst_mean_error_hz, summary.worst_std_ratio_error
    ));
    md.push_str("## Table 4: step frequency over T_full, ours beside the paper's\n\n");
    md.push_str("| B [m] | ρ [ped/m²] | runs | n_m ours [Hz] | n_m paper | Δ [Hz] | n_std ours [Hz] | n_std paper | ratio | within ±0.03 Hz / ±25 % |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for c in &summary.cells {
        let dm = c.step_mean_hz - c.paper_step_mean_hz;
        let ratio = c.step_std_hz / c.paper_step_std_hz;
        let ok = dm.abs() <= 0.03
            && (ratio - 1.0).abs() <= 0.25
            && c.runs_without_full_occupancy < c.runs;
        md.push_str(&format!(
            "| {} | {} | {} | {:.4} | {:.4} | {:+.4} | {:.4} | {:.4} | {:.2} | {} |\n",
            c.width_m,
            c.density_ped_m2,
            c.runs,
            c.step_mean_hz,
            c.paper_step_mean_hz,
            dm,
            c.step_std_hz,
            c.paper_step_std_hz,
            ratio,
            if ok { "yes" } else { "no" }
        ));
    }
    md.push_str("\n## Figure 2: speed–density over T_full beside Eq 11\n\n");
    md.push_str("| B [m] | ρ target | deck ρ ours [ped/m²] | v ours [m/s] | v paper (Eq 10 inverse of Table 4 n_m) | v Eq 11 | T_full [s] | runs without T_full |\n|---|---|---|---|---|---|---|---|\n");
    for c in &summary.cells {
        md.push_str(&format!(
            "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.0} | {} |\n",
            c.width_m,
            c.density_ped_m2,
            c.deck_density_mean_ped_m2,
            c.speed_mean_m_s,
            c.paper_speed_m_s,
            c.eq11_speed_m_s,
            c.full_occupancy_mean_s,
            c.runs_without_full_occupancy
        ));
    }
    md.push_str("\n## Time-domain response (Figures 9, 11)\n\n");
    let computed = response_markdown(summary);
    md.push_str(response.or(computed.as_deref()).unwrap_or(
        "No B = 2.7 m run reached full occupancy, so there is no time-domain response.\n",
    ));
    md
}
