//! The one entry point both boundaries call: a validated [`AssessInput`] →
//! [`Report`] (every method, every mode, every density), and the design
//! chart that sweeps each mode's natural frequency. A lateral mode gets the
//! methods that have lateral constants (HiVOSS SDOF, lock-in, the codes'
//! lateral checks) and none of the vertical-only ones.

use crate::bridge::{Direction, Footbridge, Mode};
use crate::error::{AllOk, Error, Errors};
use crate::guidelines::hivoss::classes::ComfortClass;
use crate::guidelines::hivoss::{lateral as hivoss_lateral, rs as hivoss_rs, sdof as hivoss_sdof};
use crate::guidelines::verdict::VerdictResult;
use crate::guidelines::{lock_in, setra, uk_na, DesignCodes};
use crate::input::{AssessInput, Constants, LoadCase, FREQUENCY_RANGE};
use crate::pedestrian;
use crate::report::*;
use crate::spectral::{gesm, mgesm, peak, response, GaussianStepPdf, ModalForceSpectrum};

mod remedies;

pub use remedies::{Damper, UK_NA_NOT_REACHABLE};

/// Everything about one (mode shape, density) pair that does not depend on
/// the mode's frequency, mass or damping: the loads of every method.
#[derive(Debug, Clone)]
pub struct LoadModel {
    pub load: LoadCase,
    pub pedestrians: f64,
    pub mean_speed_m_s: f64,
    /// T of Eq 21 \[s\].
    pub observation_time_s: f64,
    pub gesm: ModalForceSpectrum,
    pub gesm_admittance_m2: f64,
    pub gesm_decay_per_m: f64,
    pub mgesm: ModalForceSpectrum,
    pub width_m: f64,
    pub deck_area_m2: f64,
    pub shape_abs_integral_m: f64,
    pub force_amplitude_n: f64,
    pub warnings: Vec<String>,
}

impl LoadModel {
    /// Loads on `mode`'s shape of `bridge` at one density.
    pub fn new(bridge: &Footbridge, mode: &Mode, load: LoadCase, constants: &Constants) -> Self {
        let density = load.density_ped_m2;
        let pedestrians = bridge.pedestrians(density);
        let mean_speed_m_s = pedestrian::mean_speed_m_s(density);
        let force = constants.force_amplitude_n;

        // GESM: Eq 9 × Eq 14 = Eq 13
        let gesm_pdf = GaussianStepPdf {
            mean_hz: pedestrian::step_frequency_hz(mean_speed_m_s),
            std_hz: gesm::GESM_STEP_STD_HZ,
        };
        let decay = gesm::coherence_decay_per_m(gesm_pdf.mean_hz);
        let admittance =
            gesm::admittance_m2(&mode.shape, bridge.length_m, constants.separation_m, decay);
        let gesm_scale = gesm::force_per_length_psd_scale(
            force,
            pedestrians,
            constants.separation_m,
            bridge.length_m,
        ) * admittance;

        // M-GESM: Eq 15 with Table 4
        let (mgesm_pdf, mut warnings) = mgesm::step_pdf(density, bridge.width_m);
        let mgesm_scale =
            mgesm::modal_force_psd_scale_n2(force, pedestrians, mode.shape.mean_square());

        if density > 1.5 {
            warnings.push(format!(
                "HiVOSS response spectra: density {density} ped/m² is above Table 1 (≤ 1.5); \
                 coefficients clamped to the 1.5 row"
            ));
        }

        LoadModel {
            load,
            pedestrians,
            mean_speed_m_s,
            observation_time_s: peak::observation_time_s(
                constants.peak_crossings,
                bridge.length_m,
                mean_speed_m_s,
            ),
            gesm: ModalForceSpectrum {
                scale_n2: gesm_scale,
                step_pdf: gesm_pdf,
            },
            gesm_admittance_m2: admittance,
            gesm_decay_per_m: decay,
            mgesm: ModalForceSpectrum {
                scale_n2: mgesm_scale,
                step_pdf: mgesm_pdf,
            },
            width_m: bridge.width_m,
            deck_area_m2: bridge.deck_area_m2(),
            shape_abs_integral_m: mode.shape.abs_integral_m(bridge.length_m),
            force_amplitude_n: force,
            warnings,
        }
    }

    /// Every method's result for `mode` (whose shape built this load model),
    /// with the warnings that apply to it.
    pub fn evaluate(&self, mode: &Mode) -> DensityResult {
        let mut result = self.compute(mode);
        result.warnings = self.warnings_for(mode);
        result
    }

    /// Warnings of this load and of `mode`'s frequency for the methods' ranges.
    pub fn warnings_for(&self, mode: &Mode) -> Vec<String> {
        let mut warnings = self.warnings.clone();
        let (_, peak_clamped) =
            peak::davenport_peak_factor(mode.frequency_hz, self.observation_time_s);
        if peak_clamped {
            warnings.push(format!(
                "Peak factor (Eq 21): 2νT = {:.3} is too small for Davenport's formula; g held at its value for 2 ln 2νT = 1",
                2.0 * mode.frequency_hz * self.observation_time_s
            ));
        }
        if hivoss_sdof::reduction_coefficient(mode.frequency_hz) == 0.0 {
            warnings.push(format!(
                "HiVOSS SDOF: {} Hz is outside the critical frequency ranges (1.25-2.3, 2.5-4.6 Hz): ψ = 0",
                mode.frequency_hz
            ));
        }
        if !hivoss_rs::applies_at(mode.frequency_hz) {
            warnings.push(format!(
                "HiVOSS response spectra: {} Hz is outside the critical range its coefficients were derived for (1.25-2.3 Hz); reported as 0 (no check required)",
                mode.frequency_hz
            ));
        }
        warnings
    }

    /// Every method's numbers for `mode`, without warnings (the chart's inner loop).
    pub fn compute(&self, mode: &Mode) -> DensityResult {
        let density = self.load.density_ped_m2;
        // Eq 20-21: one peak factor for both spectral models
        let (peak_factor, _) =
            peak::davenport_peak_factor(mode.frequency_hz, self.observation_time_s);

        // HiVOSS SDOF (Eq 22-23)
        let psi = hivoss_sdof::reduction_coefficient(mode.frequency_hz);
        let n_prime = hivoss_sdof::equivalent_pedestrians_per_m2(
            density,
            self.pedestrians,
            mode.damping_ratio,
            self.deck_area_m2,
        );
        let sdof_without_psi = hivoss_sdof::max_acceleration_m_s2(
            self.force_amplitude_n,
            n_prime,
            1.0,
            self.width_m,
            self.shape_abs_integral_m,
            mode.damping_ratio,
            mode.modal_mass_kg,
        );

        // HiVOSS response spectra (Eq 24-25)
        let (coefficients, _) = hivoss_rs::coefficients(density);
        let rs_sigma = hivoss_rs::acceleration_std_m_s2(
            &coefficients,
            mode.frequency_hz,
            mode.damping_ratio,
            mode.modal_mass_kg,
            self.pedestrians,
        );

        // GESM and M-GESM (Eq 16-20)
        let gesm_sigma = response::acceleration_variance_m2_s4(mode, &self.gesm).sqrt();
        let mgesm_sigma = response::acceleration_variance_m2_s4(mode, &self.mgesm).sqrt();

        let sdof = sdof_without_psi * psi;
        let rs = rs_sigma * coefficients.peak_factor;
        let gesm_a = gesm_sigma * peak_factor;
        let mgesm_a = mgesm_sigma * peak_factor;
        DensityResult {
            density_ped_m2: density,
            traffic_class: self.load.traffic_class,
            pedestrians: self.pedestrians,
            mean_speed_m_s: self.mean_speed_m_s,
            pedestrian_mass: None,
            hivoss_sdof: SdofResult {
                a_max_m_s2: sdof,
                a_max_without_psi_m_s2: sdof_without_psi,
                psi,
                equivalent_pedestrians_per_m2: n_prime,
                comfort_class: ComfortClass::of_acceleration(sdof),
                lock_in_risk: None,
                required_damping: None,
                with_tmd: None,
            },
            hivoss_rs: Some(ResponseSpectraResult {
                a_max_m_s2: rs,
                sigma_m_s2: rs_sigma,
                peak_factor: coefficients.peak_factor,
                comfort_class: ComfortClass::of_acceleration(rs),
                required_damping: None,
                with_tmd: None,
            }),
            gesm: Some(GesmResult {
                a_max_m_s2: gesm_a,
                sigma_m_s2: gesm_sigma,
                peak_factor,
                mean_step_hz: self.gesm.step_pdf.mean_hz,
                std_step_hz: self.gesm.step_pdf.std_hz,
                admittance_m2: self.gesm_admittance_m2,
                coherence_decay_per_m: self.gesm_decay_per_m,
                modal_force_variance_n2: self.gesm.variance_n2(),
                comfort_class: ComfortClass::of_acceleration(gesm_a),
                required_damping: None,
                with_tmd: None,
            }),
            mgesm: Some(MgesmResult {
                a_max_m_s2: mgesm_a,
                sigma_m_s2: mgesm_sigma,
                peak_factor,
                mean_step_hz: self.mgesm.step_pdf.mean_hz,
                std_step_hz: self.mgesm.step_pdf.std_hz,
                modal_force_variance_n2: self.mgesm.variance_n2(),
                comfort_class: ComfortClass::of_acceleration(mgesm_a),
                required_damping: None,
                with_tmd: None,
            }),
            lock_in: None,
            tmd_stroke: None,
            warnings: Vec::new(),
        }
    }

    /// Step pdf, modal force psd and acceleration psd of both spectral models on `grid_hz`.
    pub fn spectra(&self, mode: &Mode, grid_hz: &[f64]) -> DensitySpectra {
        let method = |force: &ModalForceSpectrum| MethodSpectra {
            step_pdf_per_hz: grid_hz
                .iter()
                .map(|&n| force.step_pdf.density_per_hz(n))
                .collect(),
            modal_force_psd_n2_per_hz: grid_hz.iter().map(|&n| force.psd_n2_per_hz(n)).collect(),
            acceleration_psd_m2_s4_per_hz: grid_hz
                .iter()
                .map(|&n| response::acceleration_psd(mode, force, n))
                .collect(),
            acceleration_psd_with_tmd_m2_s4_per_hz: None,
        };
        DensitySpectra {
            density_ped_m2: self.load.density_ped_m2,
            gesm: method(&self.gesm),
            mgesm: method(&self.mgesm),
        }
    }
}

/// Options of an assessment beyond its input.
#[derive(Debug, Clone, Copy, Default)]
pub struct AssessOptions {
    /// Add the one-sided spectra of every mode and density.
    pub spectra: bool,
}

/// Every method for every mode and density of `input`.
pub fn assess(input: &AssessInput, options: AssessOptions) -> Report {
    let modes = input
        .bridge
        .modes
        .iter()
        .enumerate()
        .map(|(index, mode)| {
            if mode.direction == Direction::Lateral {
                return lateral_mode_report(input, index, mode, options);
            }
            let loads: Vec<LoadModel> = input
                .loads
                .iter()
                .map(|&load| LoadModel::new(&input.bridge, mode, load, &input.constants))
                .collect();
            let damper = remedies::design_damper(input, index, mode, &loads);
            let spectra = options.spectra.then(|| {
                let (lowest, highest) = loads.iter().fold((f64::MAX, 0.0_f64), |(lo, hi), l| {
                    let reach = |p: &GaussianStepPdf| {
                        (p.mean_hz - 5.0 * p.std_hz, p.mean_hz + 5.0 * p.std_hz)
                    };
                    let (g_lo, g_hi) = reach(&l.gesm.step_pdf);
                    let (m_lo, m_hi) = reach(&l.mgesm.step_pdf);
                    (lo.min(g_lo).min(m_lo), hi.max(g_hi).max(m_hi))
                });
                let grid = response::plot_grid_hz(mode, lowest, highest);
                ModeSpectra {
                    densities: loads
                        .iter()
                        .map(|l| remedies::spectra(input, mode, l, damper.as_ref(), &grid))
                        .collect(),
                    frequency_hz: grid,
                }
            });
            ModeReport {
                index,
                frequency_hz: mode.frequency_hz,
                modal_mass_kg: mode.modal_mass_kg,
                damping_ratio: mode.damping_ratio,
                shape: mode.shape.label(),
                direction: mode.direction,
                results: loads
                    .iter()
                    .map(|l| remedies::evaluate(input, mode, l, damper.as_ref()))
                    .collect(),
                spectra,
                codes: mode_codes(input, mode, damper.as_ref()),
                tmd: damper.map(|d| d.report),
            }
        })
        .collect::<Vec<_>>();
    let code_warnings = modes.iter().flat_map(|m| {
        m.codes
            .iter()
            .flat_map(|c| c.uk_na.iter().flat_map(|u| u.check.warnings.iter()))
    });
    let warnings = distinct(
        modes
            .iter()
            .flat_map(|m| m.results.iter().flat_map(|r| r.warnings.iter()))
            .chain(code_warnings),
    );
    Report {
        modes,
        warnings,
        target: input.remedies.target,
    }
}

/// Each mode's tuned mass damper as [`assess`] designs it (`None` where the
/// input sets none): what the time-domain simulation puts on the mode.
pub fn dampers(input: &AssessInput) -> Vec<Option<Damper>> {
    input
        .bridge
        .modes
        .iter()
        .enumerate()
        .map(|(index, mode)| {
            input.remedies.damper(index)?;
            let loads: Vec<LoadModel> = input
                .loads
                .iter()
                .map(|&load| LoadModel::new(&input.bridge, mode, load, &input.constants))
                .collect();
            remedies::design_damper(input, index, mode, &loads)
        })
        .collect()
}

/// A lateral mode's report: per density the HiVOSS lateral SDOF and lock-in;
/// the codes' lateral checks; no spectra (GESM and M-GESM are vertical).
fn lateral_mode_report(
    input: &AssessInput,
    index: usize,
    mode: &Mode,
    options: AssessOptions,
) -> ModeReport {
    let mut extra = Vec::new();
    if options.spectra {
        extra.push(format!(
            "Mode {index} is lateral: no spectra (they are GESM's and M-GESM's, whose constants are vertical)"
        ));
    }
    // a lateral damper's tunings are the classical ones (no crowd spectrum is lateral)
    let damper = remedies::design_damper(input, index, mode, &[]);
    ModeReport {
        index,
        frequency_hz: mode.frequency_hz,
        modal_mass_kg: mode.modal_mass_kg,
        damping_ratio: mode.damping_ratio,
        shape: mode.shape.label(),
        direction: mode.direction,
        results: input
            .loads
            .iter()
            .map(|&load| {
                let mut result =
                    lateral_density_result(&input.bridge, index, mode, load, &input.constants);
                result.warnings.extend(extra.iter().cloned());
                remedies::add_lateral(input, mode, &mut result, damper.as_ref());
                result
            })
            .collect(),
        spectra: None,
        codes: mode_codes(input, mode, damper.as_ref()),
        tmd: damper.map(|d| d.report),
    }
}

/// The methods that apply to lateral `mode` (number `index`) at one density:
/// the HiVOSS lateral SDOF (αG = 35 N, the lateral ψ and comfort classes, the
/// lock-in trigger) and lock-in after Dallard et al. (2001), with the warnings.
pub fn lateral_density_result(
    bridge: &Footbridge,
    index: usize,
    mode: &Mode,
    load: LoadCase,
    constants: &Constants,
) -> DensityResult {
    let density = load.density_ped_m2;
    let pedestrians = bridge.pedestrians(density);
    let sdof = hivoss_lateral::lateral_sdof(
        mode.frequency_hz,
        density,
        pedestrians,
        mode.damping_ratio,
        bridge.deck_area_m2(),
        bridge.width_m,
        mode.shape.abs_integral_m(bridge.length_m),
        mode.modal_mass_kg,
    );
    let mut warnings = vec![format!(
        "Mode {index} is lateral: GESM, M-GESM and the HiVOSS response spectra are left out (their constants, the coherence of Eq 12, Table 4 and Table 1, are vertical)"
    )];
    if sdof.psi == 0.0 {
        warnings.push(format!(
            "HiVOSS SDOF (lateral): {} Hz is outside the lateral critical range 0.5-1.2 Hz: ψ = 0",
            mode.frequency_hz
        ));
    }
    warnings.extend(lock_in::frequency_warning(mode.frequency_hz));
    DensityResult {
        density_ped_m2: density,
        traffic_class: load.traffic_class,
        pedestrians,
        mean_speed_m_s: pedestrian::mean_speed_m_s(density),
        pedestrian_mass: None,
        hivoss_sdof: SdofResult {
            a_max_m_s2: sdof.a_max_m_s2,
            a_max_without_psi_m_s2: sdof.a_max_without_psi_m_s2,
            psi: sdof.psi,
            equivalent_pedestrians_per_m2: sdof.equivalent_pedestrians_per_m2,
            comfort_class: sdof.comfort_class,
            lock_in_risk: Some(sdof.lock_in_risk),
            required_damping: None,
            with_tmd: None,
        },
        hivoss_rs: None,
        gesm: None,
        mgesm: None,
        lock_in: Some(LockInCheck {
            result: lock_in::assess(bridge, mode, density, constants.lock_in_coefficient_n_s_m),
            required_damping: None,
            with_tmd: None,
        }),
        tmd_stroke: None,
        warnings,
    }
}

/// The requested design codes' checks of `mode` (with its `damper`, if any);
/// `None` when none is asked for.
fn mode_codes(input: &AssessInput, mode: &Mode, damper: Option<&Damper>) -> Option<ModeCodes> {
    let codes = &input.codes;
    codes.any().then(|| ModeCodes {
        setra: codes
            .setra
            .map(|request| remedies::setra_check(input, mode, &request, damper)),
        uk_na: codes
            .uk_na
            .map(|request| remedies::uk_na_check(input, mode, &request, damper)),
    })
}

/// The range of a design chart's frequency sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartRange {
    pub from_hz: f64,
    pub to_hz: f64,
    pub points: usize,
}

/// Most points a chart may have.
pub const MAX_CHART_POINTS: usize = 5000;

impl ChartRange {
    /// Checks the sweep: 0 < from < to ≤ 50 Hz, 2 to 5000 points: the first error.
    pub fn new(from_hz: f64, to_hz: f64, points: usize) -> Result<Self, Error> {
        Ok(Self::new_all(from_hz, to_hz, points)?)
    }

    /// [`ChartRange::new`] with every error: `from`, `to` (above `from` when
    /// both are good), `points`.
    pub fn new_all(from_hz: f64, to_hz: f64, points: usize) -> Result<Self, Errors> {
        let from = FREQUENCY_RANGE.check("from", Some(from_hz));
        let to = FREQUENCY_RANGE.check("to", Some(to_hz));
        let ordered = match (&from, &to) {
            (Ok(from_hz), Ok(to_hz)) if to_hz <= from_hz => Err(Error::input(
                "to",
                format!("{to_hz} Hz must be above from = {from_hz} Hz"),
            )),
            _ => Ok(()),
        };
        let points = if (2..=MAX_CHART_POINTS).contains(&points) {
            Ok(points)
        } else {
            Err(Error::input(
                "points",
                format!("{points} is out of range: allowed 2 to {MAX_CHART_POINTS}"),
            ))
        };
        let (from_hz, to_hz, (), points) = (from, to, ordered, points).all_ok()?;
        Ok(ChartRange {
            from_hz,
            to_hz,
            points,
        })
    }

    /// The swept frequencies, evenly spaced, both ends included \[Hz\].
    pub fn frequencies_hz(&self) -> Vec<f64> {
        let step = (self.to_hz - self.from_hz) / (self.points - 1) as f64;
        (0..self.points)
            .map(|i| self.from_hz + step * i as f64)
            .collect()
    }
}

/// The design codes' governing a_max of `mode` with its natural frequency
/// swept over `frequencies` (see [`ChartCodes`]); their warnings join `warnings`.
fn chart_codes(
    bridge: &Footbridge,
    mode: &Mode,
    codes: &DesignCodes,
    frequencies: &[f64],
    warnings: &mut Vec<String>,
) -> ChartCodes {
    let swept = |frequency_hz| Mode {
        frequency_hz,
        ..mode.clone()
    };
    let setra_m_s2 = codes.setra.map(|request| {
        frequencies
            .iter()
            .map(|&f| {
                setra::assess_mode(bridge, &swept(f), &request)
                    .governing_a_max_m_s2()
                    .unwrap_or(0.0)
            })
            .collect()
    });
    let uk_na_m_s2 = codes.uk_na.and_then(|request| {
        let mut curve = Vec::with_capacity(frequencies.len());
        for &f in frequencies {
            let result = uk_na::assess_mode(bridge, &swept(f), &request);
            for warning in &result.warnings {
                if !warnings.contains(warning) {
                    warnings.push(warning.clone());
                }
            }
            if result.verdict.result == VerdictResult::Incomplete {
                // δ = 2πξ does not change with the frequency: the whole curve is outside Figure NA.9
                warnings.push(format!("UK NA: no curve: {}", result.verdict.reason));
                return None;
            }
            curve.push(result.governing_a_max_m_s2().unwrap_or(0.0));
        }
        Some(curve)
    });
    ChartCodes {
        setra_m_s2,
        uk_na_m_s2,
    }
}

/// The design chart: each mode's natural frequency swept over `range` (mass,
/// damping and shape kept), a_max of every method at every density, and of
/// each design code the input asks for.
pub fn chart(input: &AssessInput, range: ChartRange) -> ChartReport {
    let frequencies = range.frequencies_hz();
    let mut warnings = Vec::new();
    let modes = input
        .bridge
        .modes
        .iter()
        .enumerate()
        .map(|(index, mode)| {
            if mode.direction == Direction::Lateral {
                return lateral_chart_mode(input, index, mode, &frequencies, &mut warnings);
            }
            let densities = input
                .loads
                .iter()
                .map(|&load| {
                    let model = LoadModel::new(&input.bridge, mode, load, &input.constants);
                    warnings.extend(model.warnings.iter().cloned());
                    let mut row = ChartDensity {
                        density_ped_m2: load.density_ped_m2,
                        traffic_class: load.traffic_class,
                        hivoss_sdof_m_s2: Vec::with_capacity(frequencies.len()),
                        hivoss_sdof_without_psi_m_s2: Vec::with_capacity(frequencies.len()),
                        hivoss_rs_m_s2: Vec::with_capacity(frequencies.len()),
                        gesm_m_s2: Vec::with_capacity(frequencies.len()),
                        mgesm_m_s2: Vec::with_capacity(frequencies.len()),
                    };
                    for &frequency_hz in &frequencies {
                        let swept = Mode {
                            frequency_hz,
                            ..mode.clone()
                        };
                        let r = model.compute(&swept);
                        let a = |m: Option<f64>| m.unwrap_or(0.0); // always Some for a vertical mode
                        row.hivoss_sdof_m_s2.push(r.hivoss_sdof.a_max_m_s2);
                        row.hivoss_sdof_without_psi_m_s2
                            .push(r.hivoss_sdof.a_max_without_psi_m_s2);
                        row.hivoss_rs_m_s2
                            .push(a(r.hivoss_rs.map(|m| m.a_max_m_s2)));
                        row.gesm_m_s2.push(a(r.gesm.map(|m| m.a_max_m_s2)));
                        row.mgesm_m_s2.push(a(r.mgesm.map(|m| m.a_max_m_s2)));
                    }
                    row
                })
                .collect();
            let codes = input.codes.any().then(|| {
                chart_codes(
                    &input.bridge,
                    mode,
                    &input.codes,
                    &frequencies,
                    &mut warnings,
                )
            });
            ChartMode {
                index,
                modal_mass_kg: mode.modal_mass_kg,
                damping_ratio: mode.damping_ratio,
                shape: mode.shape.label(),
                direction: mode.direction,
                densities,
                codes,
            }
        })
        .collect();
    ChartReport {
        frequency_hz: frequencies,
        modes,
        warnings: distinct(warnings.iter()),
    }
}

/// A lateral mode's chart: the HiVOSS lateral SDOF swept over `frequencies`;
/// the vertical-only methods left out (empty), with a warning.
fn lateral_chart_mode(
    input: &AssessInput,
    index: usize,
    mode: &Mode,
    frequencies: &[f64],
    warnings: &mut Vec<String>,
) -> ChartMode {
    warnings.push(format!(
        "Mode {index} is lateral: the chart has the HiVOSS lateral SDOF only (GESM, M-GESM and the HiVOSS response spectra have vertical constants)"
    ));
    let bridge = &input.bridge;
    let densities = input
        .loads
        .iter()
        .map(|&load| {
            let density = load.density_ped_m2;
            let sweep: Vec<_> = frequencies
                .iter()
                .map(|&f| {
                    hivoss_lateral::lateral_sdof(
                        f,
                        density,
                        bridge.pedestrians(density),
                        mode.damping_ratio,
                        bridge.deck_area_m2(),
                        bridge.width_m,
                        mode.shape.abs_integral_m(bridge.length_m),
                        mode.modal_mass_kg,
                    )
                })
                .collect();
            ChartDensity {
                density_ped_m2: density,
                traffic_class: load.traffic_class,
                hivoss_sdof_m_s2: sweep.iter().map(|s| s.a_max_m_s2).collect(),
                hivoss_sdof_without_psi_m_s2: sweep
                    .iter()
                    .map(|s| s.a_max_without_psi_m_s2)
                    .collect(),
                hivoss_rs_m_s2: Vec::new(),
                gesm_m_s2: Vec::new(),
                mgesm_m_s2: Vec::new(),
            }
        })
        .collect();
    ChartMode {
        index,
        modal_mass_kg: mode.modal_mass_kg,
        damping_ratio: mode.damping_ratio,
        shape: mode.shape.label(),
        direction: mode.direction,
        densities,
        // the codes' chart curves are of their vertical checks
        codes: None,
    }
}
