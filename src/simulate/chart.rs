//! The Monte Carlo design chart (`chart: {from_hz, to_hz, points}`) of a
//! `simulate` report: per mode and density, from every run's response at
//! each chart frequency ([`super::chart_filter`]), the runs' a_max and σ
//! over the recording window as `simulate` reports them for the mode, and
//! the spectral methods beside them. The modal force does not depend on the
//! mode's frequency (Eq 7), so one run's loads serve every frequency; a
//! lateral mode's does not depend on its response only without the walkers'
//! feedback, so the chart refuses it ([`super::chart_request`]).

use super::aggregate::{pooled_step_frequencies, runs_of_density};
use super::chart_filter::ChartRun;
use super::chart_methods::chart_methods;
use super::plan::SimulatePlan;
use super::report::{ChartAtDensity, SimulatedChart};
use super::run::RunResult;
use crate::signal::ensemble;

/// Mode `mode_index`'s chart over `runs` (each density with a run), or None
/// without a chart: per frequency the runs' a_max mean, 95th percentile and
/// standard error, and σ = √(mean of the runs' variances), as
/// `acceleration` reports them for the mode itself; the simulation's peak
/// factor a_max mean / σ; the spectral methods beside them
/// ([`chart_methods`]).
pub fn mode_chart(
    plan: &SimulatePlan,
    mode_index: usize,
    runs: &[RunResult],
) -> Option<SimulatedChart> {
    let range = plan.input().chart?;
    let frequency_hz = range.frequencies_hz();
    let results = plan
        .schedules()
        .iter()
        .enumerate()
        .filter_map(|(d, schedule)| {
            let ordered = runs_of_density(runs, d);
            let charts: Vec<&ChartRun> = ordered
                .iter()
                .filter_map(|r| r.modes.get(mode_index)?.chart.as_ref())
                .collect();
            if charts.is_empty() {
                return None;
            }
            let histogram = pooled_step_frequencies(&ordered);
            let mut at = density_statistics(&charts, frequency_hz.len());
            at.density_ped_m2 = schedule.density_ped_m2;
            at.methods = chart_methods(plan, mode_index, d, &histogram);
            Some(at)
        })
        .collect();
    Some(SimulatedChart {
        frequency_hz,
        results,
    })
}

/// The statistics of one density's run `charts` (in run order) at each of
/// `points` frequencies (density and methods left to fill).
fn density_statistics(charts: &[&ChartRun], points: usize) -> ChartAtDensity {
    let at = |k: usize, pick: fn(&ChartRun) -> &Vec<f64>| -> Vec<f64> {
        charts
            .iter()
            .filter_map(|c| pick(c).get(k).copied())
            .collect()
    };
    let mut chart = ChartAtDensity {
        density_ped_m2: 0.0,
        runs: charts.len(),
        a_max_mean_m_s2: Vec::with_capacity(points),
        a_max_p95_m_s2: Vec::with_capacity(points),
        a_max_standard_error_m_s2: Vec::with_capacity(points),
        sigma_m_s2: Vec::with_capacity(points),
        sigma_standard_error_m_s2: Vec::with_capacity(points),
        peak_factor: Vec::with_capacity(points),
        peak_factor_standard_error: Vec::with_capacity(points),
        methods: None,
    };
    for k in 0..points {
        let peaks = at(k, |c| &c.a_max_m_s2);
        let variances = at(k, |c| &c.acceleration_variance_m2_s4);
        let [sigma, sigma_error] = sigma_rms(&variances);
        let [g, g_error] = peak_factor(&peaks, &variances);
        chart.a_max_mean_m_s2.push(ensemble::mean(&peaks));
        chart
            .a_max_p95_m_s2
            .push(ensemble::percentile(&peaks, 95.0));
        chart
            .a_max_standard_error_m_s2
            .push(ensemble::standard_error(&peaks));
        chart.sigma_m_s2.push(sigma);
        chart.sigma_standard_error_m_s2.push(sigma_error);
        chart.peak_factor.push(g);
        chart.peak_factor_standard_error.push(g_error);
    }
    chart
}

/// σ = √(mean of the runs' `variances`) and its standard error by the delta
/// method, s.e.(v̄)/(2σ) (0 where σ is 0), as `acceleration` reports it.
fn sigma_rms(variances: &[f64]) -> [f64; 2] {
    let sigma = ensemble::mean(variances).sqrt();
    if sigma > 0.0 {
        [sigma, ensemble::standard_error(variances) / (2.0 * sigma)]
    } else {
        [0.0, 0.0]
    }
}

/// The simulation's peak factor g = ā/√v̄ of the runs' `peaks` (a_max) and
/// `variances`, and its standard error by the delta method: with the runs'
/// sample variances s_aa, s_vv and covariance s_av over n runs,
/// (s.e./g)² = (s_aa/ā² + s_vv/(4v̄²) − s_av/(āv̄))/n (0 for one run, or where
/// ā or v̄ is 0).
fn peak_factor(peaks: &[f64], variances: &[f64]) -> [f64; 2] {
    let (a, v) = (ensemble::mean(peaks), ensemble::mean(variances));
    if a <= 0.0 || v <= 0.0 {
        return [0.0, 0.0];
    }
    let g = a / v.sqrt();
    let n = peaks.len().min(variances.len());
    if n < 2 {
        return [g, 0.0];
    }
    let covariance = |x: &[f64], mx: f64, y: &[f64], my: f64| {
        x.iter()
            .zip(y)
            .map(|(x, y)| (x - mx) * (y - my))
            .sum::<f64>()
            / (n - 1) as f64
    };
    let relative = (covariance(peaks, a, peaks, a) / (a * a)
        + covariance(variances, v, variances, v) / (4.0 * v * v)
        - covariance(peaks, a, variances, v) / (a * v))
        / n as f64;
    [g, g * relative.max(0.0).sqrt()]
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_peak_factor_and_its_standard_error_by_hand() {
        // a_max 2 and 4, variances 1 and 1: g = 3/1 = 3; s_aa = 2, s_vv = s_av = 0,
        // (s.e./g)² = (2/9)/2 = 1/9, s.e. = 1
        let [g, error] = peak_factor(&[2.0, 4.0], &[1.0, 1.0]);
        assert!((g - 3.0).abs() < 1e-12 && (error - 1.0).abs() < 1e-12);
        // variances 1 and 3: v̄ = 2, g = 3/√2; s_aa = s_vv = s_av = 2,
        // (s.e./g)² = (2/9 + 2/16 − 2/6)/2 = 1/144, s.e. = g/12
        let [g, error] = peak_factor(&[2.0, 4.0], &[1.0, 3.0]);
        assert!((g - 3.0 / 2f64.sqrt()).abs() < 1e-12);
        assert!((error - g / 12.0).abs() < 1e-12);
        // one run: no standard error; σ 0: no peak factor
        assert_eq!(peak_factor(&[2.0], &[4.0]), [1.0, 0.0]);
        assert_eq!(peak_factor(&[0.0, 0.0], &[0.0, 0.0]), [0.0, 0.0]);
    }

    #[test]
    fn sigma_and_its_standard_error_by_hand() {
        // variances 4 and 16: σ = √10, s.e.(v̄) = 6√2/√2 = 6, s.e.(σ) = 6/(2√10)
        let [sigma, error] = sigma_rms(&[4.0, 16.0]);
        assert!((sigma - 10f64.sqrt()).abs() < 1e-12);
        assert!((error - 6.0 / (2.0 * 10f64.sqrt())).abs() < 1e-12);
    }
}
