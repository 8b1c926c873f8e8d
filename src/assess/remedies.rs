//! The remedies applied to the assessment: each density's mode loaded with
//! the crowd's mass where the input asks, the required damping of every
//! method (the solver of [`crate::remedies::required_damping`] on closures
//! that recompute the method at ξ), and a mode's tuned mass damper designed
//! and checked by every method. Without remedies in the input nothing here
//! changes a number or adds a field.

use super::LoadModel;
use crate::bridge::{Direction, Mode};
use crate::guidelines::hivoss::classes::ComfortClass;
use crate::guidelines::hivoss::{lateral as hivoss_lateral, rs as hivoss_rs, sdof as hivoss_sdof};
use crate::guidelines::lock_in;
use crate::guidelines::setra::lateral::LOCK_IN_LIMIT_M_S2;
use crate::guidelines::setra::{self, ComfortLevel, SetraRequest};
use crate::guidelines::uk_na::damper::{self as uk_na_damper, PeakTransfer};
use crate::guidelines::uk_na::lateral::{self as uk_na_lateral, LateralStabilityWithDamper};
use crate::guidelines::uk_na::{self, UkNaRequest, UkNaResult};
use crate::input::AssessInput;
use crate::remedies::pedestrian_mass::PedestrianMassResult;
use crate::remedies::required_damping::{
    required_damping, required_damping_up_to, RequiredDamping, NOT_REACHABLE, SEARCH_RANGE,
};
use crate::remedies::target::Target;
use crate::remedies::tmd::{
    self, DamperReport, SdofWithDamper, SpectralWithDamper, Stroke, TunedMassDamper, Tuning,
};
use crate::report::{
    DensityResult, DensitySpectra, LockInWithDamper, SetraCheck, SetraWithDamper, UkNaCheck,
    UkNaDamped,
};
use crate::spectral::{peak, response, ModalForceSpectrum};

/// The mode every method uses at `load` ([`AssessInput::loaded_mode`]).
pub(super) fn analysed_mode(
    input: &AssessInput,
    mode: &Mode,
    load: &LoadModel,
) -> (Mode, Option<PedestrianMassResult>) {
    input.loaded_mode(mode, load.load.density_ped_m2)
}

/// A mode's damper as the assessment designs it: the device and its report
/// on the empty mode.
#[derive(Debug, Clone)]
pub struct Damper {
    pub device: TunedMassDamper,
    pub report: DamperReport,
}

/// The damper the input sets on mode `index` (`mode`, assessed at `loads`),
/// tuned as asked: Den Hartog's and Warburton's optimum for the empty mode's
/// μ, or the crowd's (the largest M-GESM σ over the densities, each with its
/// own loaded mode, made smallest).
pub(super) fn design_damper(
    input: &AssessInput,
    index: usize,
    mode: &Mode,
    loads: &[LoadModel],
) -> Option<Damper> {
    let request = input.remedies.damper(index)?;
    let shape_at = mode.shape.value(request.position_m, input.bridge.length_m);
    let mu = tmd::effective_mass_ratio(request.mass_ratio, shape_at);
    let tuning = match request.tuning {
        Tuning::DenHartog => tmd::den_hartog(mu),
        Tuning::Warburton => tmd::warburton(mu),
        Tuning::Given(point) => point,
        Tuning::Crowd => {
            let used: Vec<Mode> = loads
                .iter()
                .map(|l| analysed_mode(input, mode, l).0)
                .collect();
            tmd::optimise(|point| {
                let device = TunedMassDamper::new(mode, request, shape_at, point);
                loads
                    .iter()
                    .zip(&used)
                    .map(|(l, m)| device.on(m).acceleration_variance_m2_s4(&l.mgesm))
                    .fold(0.0, f64::max)
            })
        }
    };
    let device = TunedMassDamper::new(mode, request, shape_at, tuning);
    Some(Damper {
        report: device.report(mode, &request.tuning),
        device,
    })
}

/// The spectra of `load` on `grid_hz` for the mode the methods use, with
/// the acceleration psd through the damper's 2-DOF transfer function beside
/// the bare one when the mode has a damper.
pub(super) fn spectra(
    input: &AssessInput,
    mode: &Mode,
    load: &LoadModel,
    damper: Option<&Damper>,
    grid_hz: &[f64],
) -> DensitySpectra {
    let (used, _) = analysed_mode(input, mode, load);
    let mut spectra = load.spectra(&used, grid_hz);
    if let Some(damper) = damper {
        let system = damper.device.on(&used);
        let with = |force: &ModalForceSpectrum| {
            grid_hz
                .iter()
                .map(|&n| system.acceleration_transfer(n).norm_sqr() * force.psd_n2_per_hz(n))
                .collect()
        };
        spectra.gesm.acceleration_psd_with_tmd_m2_s4_per_hz = Some(with(&load.gesm));
        spectra.mgesm.acceleration_psd_with_tmd_m2_s4_per_hz = Some(with(&load.mgesm));
    }
    spectra
}

/// The Sétra 2006 check of `mode` for `request`, with the required damping
/// of its case against the input's target ([`setra_limit_m_s2`]; solved on
/// the check itself: the case's a_max recomputed at trial ξ) and, with a
/// damper, the case's a_max at the equivalent damping ratio of the 2-DOF
/// system on the mode as Sétra loads it (M + 70 kg per pedestrian at the
/// class's density), as HiVOSS SDOF has it. Vertical and lateral modes alike;
/// nothing is added where Sétra requires no case.
pub(super) fn setra_check(
    input: &AssessInput,
    mode: &Mode,
    request: &SetraRequest,
    damper: Option<&Damper>,
) -> SetraCheck {
    let bridge = &input.bridge;
    let check = setra::assess_mode(bridge, mode, request);
    let a_max_at = |xi: f64| {
        let damped = Mode {
            damping_ratio: xi,
            ..mode.clone()
        };
        setra::assess_mode(bridge, &damped, request)
            .cases
            .first()
            .map_or(0.0, |case| case.a_max_m_s2)
    };
    let has_case = !check.cases.is_empty();
    let damper = damper.filter(|_| has_case);
    let required_damping = input.remedies.target.filter(|_| has_case).map(|target| {
        let limit = setra_limit_m_s2(&target, mode.direction);
        required_damping(a_max_at, mode.damping_ratio, limit)
    });
    let comfort_of = |a: f64| match mode.direction {
        Direction::Vertical => ComfortLevel::of_acceleration(a),
        Direction::Lateral => ComfortLevel::of_lateral_acceleration(a),
    };
    let with_tmd = damper.zip(check.cases.first()).map(|(damper, case)| {
        let loaded = Mode {
            frequency_hz: case.loaded_frequency_hz,
            modal_mass_kg: case.loaded_modal_mass_kg,
            ..mode.clone()
        };
        let (peak_transfer, _) = damper.device.on(&loaded).peak_acceleration_transfer();
        let equivalent = tmd::equivalent_damping_ratio(loaded.modal_mass_kg, peak_transfer);
        let a = a_max_at(equivalent);
        SetraWithDamper {
            a_max_m_s2: a,
            equivalent_damping_ratio: equivalent,
            comfort: comfort_of(a),
        }
    });
    SetraCheck {
        check,
        required_damping,
        with_tmd,
    }
}

/// The peak acceleration Sétra's case must meet for `target` \[m/s²\]: the
/// target's limit for a vertical mode; for a lateral mode the target's
/// lateral limit, never above Sétra's lock-in limit of 0.10 m/s² (§2.2),
/// which fails the check whatever the comfort level (the lock-in limit alone
/// where the target has no lateral limit).
pub fn setra_limit_m_s2(target: &Target, direction: Direction) -> f64 {
    match direction {
        Direction::Vertical => target.a_limit_m_s2,
        Direction::Lateral => target
            .limit_for(Direction::Lateral)
            .map_or(LOCK_IN_LIMIT_M_S2, |limit| limit.min(LOCK_IN_LIMIT_M_S2)),
    }
}

/// Why the UK NA has no required damping: Figure NA.9 ends at δ = 2πξ = 0.2.
pub const UK_NA_NOT_REACHABLE: &str =
    "not reachable within Figure NA.9 (δ = 2πξ ≤ 0.2, ξ ≤ 0.0318)";

/// The UK NA check of `mode` for `request`, with the required damping of its
/// governing case against the input's target (solved on the check itself,
/// up to the end of Figure NA.9) and, with a damper, the check at the
/// frequency where the mode with its damper responds most
/// ([`uk_na_damper::with_damper`]); a lateral mode's as
/// [`uk_na_lateral_check`] has it. Nothing is added where the bare check
/// computed no case.
pub(super) fn uk_na_check(
    input: &AssessInput,
    mode: &Mode,
    request: &UkNaRequest,
    damper: Option<&Damper>,
) -> UkNaCheck {
    let bridge = &input.bridge;
    let check = uk_na::assess_mode(bridge, mode, request);
    if mode.direction == Direction::Lateral {
        return uk_na_lateral_check(input, mode, request, damper, check);
    }
    let has_case = check.governing_a_max_m_s2().is_some();
    let required_damping = input.remedies.target.filter(|_| has_case).map(|target| {
        let a_max_at = |xi: f64| {
            let damped = Mode {
                damping_ratio: xi,
                ..mode.clone()
            };
            uk_na::assess_mode(bridge, &damped, request)
                .governing_a_max_m_s2()
                .unwrap_or(f64::INFINITY)
        };
        required_damping_up_to(
            a_max_at,
            mode.damping_ratio,
            target.a_limit_m_s2,
            uk_na::GAMMA_MAX_LOG_DECREMENT / (2.0 * std::f64::consts::PI),
            UK_NA_NOT_REACHABLE,
        )
    });
    let with_tmd = damper.filter(|_| has_case).and_then(|damper| {
        let system = damper.device.on(mode);
        let (transfer, frequency) = system.peak_acceleration_transfer();
        let peak = PeakTransfer {
            transfer_m_s2_per_n: transfer,
            frequency_hz: frequency,
        };
        uk_na_damper::with_damper(bridge, mode, &check, &system, peak).map(UkNaDamped::Vertical)
    });
    UkNaCheck {
        check,
        required_damping,
        with_tmd,
    }
}

/// The UK NA's lateral stability check `check` of lateral `mode` (NA.2.44.7),
/// with the damping at which the mode is stable ([`uk_na_lateral::stable_damping_ratio`],
/// D = D_crit solved for ξ) when the input has a target, and with a damper
/// the check at the equivalent damping ratio ξ_eq = 1/(2·M·max|H_a|), as
/// lock-in has it. Nothing is added where the check made no stability check.
fn uk_na_lateral_check(
    input: &AssessInput,
    mode: &Mode,
    request: &UkNaRequest,
    damper: Option<&Damper>,
    check: UkNaResult,
) -> UkNaCheck {
    let Some(stability) = check.lateral_stability else {
        return UkNaCheck {
            check,
            required_damping: None,
            with_tmd: None,
        };
    };
    let required_damping = input.remedies.target.map(|_| {
        let stable_at = uk_na_lateral::stable_damping_ratio(&stability);
        if stability.stable {
            RequiredDamping::reason(STABLE_AT_GIVEN)
        } else if stable_at > SEARCH_RANGE.1 {
            RequiredDamping::reason(NOT_REACHABLE)
        } else {
            RequiredDamping::ratio(stable_at)
        }
    });
    let with_tmd = damper.and_then(|damper| {
        let (peak_transfer, _) = damper.device.on(mode).peak_acceleration_transfer();
        let equivalent = tmd::equivalent_damping_ratio(mode.modal_mass_kg, peak_transfer);
        let damped = Mode {
            damping_ratio: equivalent,
            ..mode.clone()
        };
        let at_equivalent = uk_na::assess_mode(&input.bridge, &damped, request);
        at_equivalent.lateral_stability.map(|s| {
            UkNaDamped::Lateral(LateralStabilityWithDamper {
                equivalent_damping_ratio: equivalent,
                pedestrian_mass_damping_parameter: s.pedestrian_mass_damping_parameter,
                stable: s.stable,
                verdict: at_equivalent.verdict,
            })
        })
    });
    UkNaCheck {
        check,
        required_damping,
        with_tmd,
    }
}

/// Why a lateral mode has no HiVOSS required damping: the target has no lateral limit.
pub const NO_LATERAL_LIMIT: &str =
    "the target has no lateral limit (give \"lateral_a_limit_m_s2\" or a comfort class)";
/// Why lock-in has no required damping: the crowd is below the critical number already.
pub const STABLE_AT_GIVEN: &str = "stable at the given damping";

/// The remedies of a lateral mode's `result` at one density. With a target:
/// the HiVOSS lateral SDOF's required damping against the target's lateral
/// limit (the method recomputed at trial ξ), and lock-in's ξ_L, the damping
/// at which the crowd is Dallard's critical number. With a damper: both at
/// the equivalent damping ratio ξ_eq = 1/(2·M·max|H_a|) of structure and
/// damper, as the vertical guideline methods have it (docs/remedies.md).
pub(super) fn add_lateral(
    input: &AssessInput,
    mode: &Mode,
    result: &mut DensityResult,
    damper: Option<&Damper>,
) {
    let bridge = &input.bridge;
    let density = result.density_ped_m2;
    let sdof_at = |xi: f64| {
        hivoss_lateral::lateral_sdof(
            mode.frequency_hz,
            density,
            bridge.pedestrians(density),
            xi,
            bridge.deck_area_m2(),
            bridge.width_m,
            mode.shape.abs_integral_m(bridge.length_m),
            mode.modal_mass_kg,
        )
    };
    let k = input.constants.lock_in_coefficient_n_s_m;
    if let Some(target) = input.remedies.target {
        result.hivoss_sdof.required_damping = Some(match target.limit_for(Direction::Lateral) {
            Some(limit) => required_damping(|xi| sdof_at(xi).a_max_m_s2, mode.damping_ratio, limit),
            None => RequiredDamping::reason(NO_LATERAL_LIMIT),
        });
        if let Some(lock) = result.lock_in.as_mut() {
            let pedestrians = lock.result.pedestrians;
            let critical = lock_in::critical_damping_ratio(mode, bridge.length_m, k, pedestrians);
            lock.required_damping = Some(if lock.result.stable {
                RequiredDamping::reason(STABLE_AT_GIVEN)
            } else if critical > SEARCH_RANGE.1 {
                RequiredDamping::reason(NOT_REACHABLE)
            } else {
                RequiredDamping::ratio(critical)
            });
        }
    }
    if let Some(damper) = damper {
        let (peak_transfer, _) = damper.device.on(mode).peak_acceleration_transfer();
        let equivalent = tmd::equivalent_damping_ratio(mode.modal_mass_kg, peak_transfer);
        let sdof = sdof_at(equivalent);
        result.hivoss_sdof.with_tmd = Some(SdofWithDamper {
            a_max_m_s2: sdof.a_max_m_s2,
            equivalent_damping_ratio: equivalent,
            comfort_class: sdof.comfort_class,
        });
        if let Some(lock) = result.lock_in.as_mut() {
            let damped = Mode {
                damping_ratio: equivalent,
                ..mode.clone()
            };
            let critical = lock_in::critical_pedestrians(&damped, bridge.length_m, k);
            lock.with_tmd = Some(LockInWithDamper {
                critical_pedestrians: critical,
                stable: lock.result.pedestrians < critical,
                equivalent_damping_ratio: equivalent,
            });
        }
    }
}

/// HiVOSS SDOF's a_max \[m/s²\] at `load` for `mode` with damping ratio `xi`
/// (Eq 22-23, as [`LoadModel::compute`] has it).
fn sdof_a_max(load: &LoadModel, mode: &Mode, xi: f64) -> f64 {
    let n_prime = hivoss_sdof::equivalent_pedestrians_per_m2(
        load.load.density_ped_m2,
        load.pedestrians,
        xi,
        load.deck_area_m2,
    );
    hivoss_sdof::max_acceleration_m_s2(
        load.force_amplitude_n,
        n_prime,
        1.0,
        load.width_m,
        load.shape_abs_integral_m,
        xi,
        mode.modal_mass_kg,
    ) * hivoss_sdof::reduction_coefficient(mode.frequency_hz)
}

/// HiVOSS response spectra's a_max \[m/s²\] at `load` for `mode` with damping ratio `xi` (Eq 24-25).
fn rs_a_max(load: &LoadModel, mode: &Mode, xi: f64) -> f64 {
    let (coefficients, _) = hivoss_rs::coefficients(load.load.density_ped_m2);
    hivoss_rs::acceleration_std_m_s2(
        &coefficients,
        mode.frequency_hz,
        xi,
        mode.modal_mass_kg,
        load.pedestrians,
    ) * coefficients.peak_factor
}

/// A spectral model's a_max \[m/s²\] under `force` for `mode` with damping ratio `xi` (Eq 19-21).
fn spectral_a_max(load: &LoadModel, force: &ModalForceSpectrum, mode: &Mode, xi: f64) -> f64 {
    let damped = Mode {
        damping_ratio: xi,
        ..mode.clone()
    };
    let (g, _) = peak::davenport_peak_factor(mode.frequency_hz, load.observation_time_s);
    response::acceleration_variance_m2_s4(&damped, force).sqrt() * g
}

/// One density's result for `mode` at `load`, with everything the remedies
/// add: the loaded mode, the required damping, the damper's effect.
pub(super) fn evaluate(
    input: &AssessInput,
    mode: &Mode,
    load: &LoadModel,
    damper: Option<&Damper>,
) -> DensityResult {
    let (used, mass) = analysed_mode(input, mode, load);
    let mut result = load.evaluate(&used);
    result.pedestrian_mass = mass;
    if let Some(target) = input.remedies.target {
        let limit = target.a_limit_m_s2;
        let xi = used.damping_ratio;
        result.hivoss_sdof.required_damping =
            Some(required_damping(|x| sdof_a_max(load, &used, x), xi, limit));
        // `LoadModel::evaluate` (a vertical mode) has every method
        if let Some(rs) = result.hivoss_rs.as_mut() {
            rs.required_damping = Some(required_damping(|x| rs_a_max(load, &used, x), xi, limit));
        }
        if let Some(gesm) = result.gesm.as_mut() {
            gesm.required_damping = Some(required_damping(
                |x| spectral_a_max(load, &load.gesm, &used, x),
                xi,
                limit,
            ));
        }
        if let Some(mgesm) = result.mgesm.as_mut() {
            mgesm.required_damping = Some(required_damping(
                |x| spectral_a_max(load, &load.mgesm, &used, x),
                xi,
                limit,
            ));
        }
    }
    if let Some(damper) = damper {
        let system = damper.device.on(&used);
        let (g, _) = peak::davenport_peak_factor(used.frequency_hz, load.observation_time_s);
        let spectral = |force: &ModalForceSpectrum| {
            let sigma = system.acceleration_variance_m2_s4(force).sqrt();
            SpectralWithDamper {
                sigma_m_s2: sigma,
                a_max_m_s2: g * sigma,
                comfort_class: ComfortClass::of_acceleration(g * sigma),
            }
        };
        if let Some(gesm) = result.gesm.as_mut() {
            gesm.with_tmd = Some(spectral(&load.gesm));
        }
        if let Some(mgesm) = result.mgesm.as_mut() {
            mgesm.with_tmd = Some(spectral(&load.mgesm));
        }
        let rms = system.stroke_variance_m2(&load.mgesm).sqrt();
        result.tmd_stroke = Some(Stroke {
            rms_m: rms,
            peak_m: g * rms,
        });
        // HiVOSS SDOF: the harmonic load at the 2-DOF system's worst
        // frequency, N′ at the equivalent damping ratio (docs/remedies.md)
        let (peak_transfer, _) = system.peak_acceleration_transfer();
        let equivalent = tmd::equivalent_damping_ratio(used.modal_mass_kg, peak_transfer);
        let at_equivalent = |a: f64| SdofWithDamper {
            a_max_m_s2: a,
            equivalent_damping_ratio: equivalent,
            comfort_class: ComfortClass::of_acceleration(a),
        };
        result.hivoss_sdof.with_tmd = Some(at_equivalent(sdof_a_max(load, &used, equivalent)));
        // the response spectra: Table 1's fits at the same equivalent damping
        if let Some(rs) = result.hivoss_rs.as_mut() {
            rs.with_tmd = Some(at_equivalent(rs_a_max(load, &used, equivalent)));
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::parse_assess_json;

    #[test]
    fn closures_at_the_given_damping_are_the_reported_values() {
        // the solver's closures recompute exactly what `compute` reports
        let input = parse_assess_json(
            r#"{"bridge": {"length_m": 60, "width_m": 2.7, "modes": [
                {"frequency_hz": 1.9, "modal_mass_kg": 51000, "damping_ratio": 0.005}]},
                "densities_ped_m2": [0.3, 1.0, 1.5]}"#,
        )
        .unwrap();
        let mode = &input.bridge.modes[0];
        for &case in &input.loads {
            let load = LoadModel::new(&input.bridge, mode, case, &input.constants);
            let r = load.compute(mode);
            let xi = mode.damping_ratio;
            assert_eq!(sdof_a_max(&load, mode, xi), r.hivoss_sdof.a_max_m_s2);
            assert_eq!(
                rs_a_max(&load, mode, xi),
                r.hivoss_rs.as_ref().unwrap().a_max_m_s2
            );
            assert_eq!(
                spectral_a_max(&load, &load.gesm, mode, xi),
                r.gesm.as_ref().unwrap().a_max_m_s2
            );
            assert_eq!(
                spectral_a_max(&load, &load.mgesm, mode, xi),
                r.mgesm.as_ref().unwrap().a_max_m_s2
            );
        }
    }
}
