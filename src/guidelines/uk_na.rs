//! UK National Annex to BS EN 1991-2 (NA+A1:2020), clause NA.2.44, vertical
//! comfort check of footbridges: a walking group and a jogging group crossing
//! the span as pulsating point loads (NA.2.44.4, the modal equation integrated
//! from rest over the crossing), a steady crowd load over the deck
//! (NA.2.44.5), and the comfort limit a_limit = 1.0·k₁·k₂·k₃·k₄ (NA.2.44.6).
//!
//! Figures NA.8 (k(f_v)) and NA.9 (γ, groups as corrected by PD 6688-2:2011
//! Figure 2, and the crowd line) are graphs in the annex; their numbers here
//! are the third-party digitisation shipped in `uk-na-figures.json` beside this
//! file (a copy of the project's `codes/uk-na-figures.json`: an open-source
//! structural-dynamics package and an open-source UK NA browser checker, which
//! agree within 0.02-0.03; reading accuracy about 0.02), interpolated as that
//! file's "about" says: linearly, bilinearly for the group γ; k = 0 outside its
//! frequency range; γ held at the edge for effective spans below 10 m or above
//! 300 m (with a warning); a log decrement above 0.2 is outside Figure NA.9 and
//! makes the check `incomplete`, never a guess. Tables NA.7 (classes) and NA.8
//! (loads) are exact values, written out below and checked against the file.
//!
//! Which modes: the annex's vertical check applies to vertical modes of 8 Hz
//! and below ([`VERTICAL_CHECK_UP_TO_HZ`], NA.2.44.4, the frequency span of
//! Figure NA.8's load); a mode above is `not_required`.
//! A lateral mode goes to the lateral stability check of NA.2.44.7
//! ([`super::uk_na_lateral`]); the vertical checks are `not_required` for it.

use super::verdict::{significant, Verdict, VerdictResult};
use crate::bridge::{Direction, Footbridge, Mode, ModeShape};
use crate::dynamics::sdof::{ExactSdof, SdofState};
use crate::error::Range;
use crate::numeric::interpolate::{bracket, mix, piecewise_linear_zero_outside};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Vertical modes at or below this frequency need the check \[Hz\] (NA.2.44.4;
/// a mode exactly at 8 Hz is checked, the conservative reading of the boundary).
pub const VERTICAL_CHECK_UP_TO_HZ: f64 = 8.0;

/// The constant of S_eff and λ in NA+A1:2020 (0.637 ≈ 2/π, the mean of |sin| over a half-wave).
pub const SPAN_CONSTANT: f64 = 0.637;

/// The crowd density is capped at this value inside the crowd load [ped/m²] (NA.2.44.5, NA+A1:2020).
pub const CROWD_LOAD_DENSITY_CAP_PED_M2: f64 = 1.0;

/// Bounds of a_limit [m/s²] (NA.2.44.6).
pub const A_LIMIT_MIN_M_S2: f64 = 0.5;
pub const A_LIMIT_MAX_M_S2: f64 = 2.0;

/// Time steps per natural period in the group integration. The force is
/// linear within a step and the integrator exact for that, so the only error
/// is the interpolant's: its resonant component is the sine's times
/// sinc²(π/100) = 1 − 3.3·10⁻⁴.
pub const GROUP_STEPS_PER_PERIOD: usize = 100;

/// Most time steps of one group integration (a bound on the cost: 2 000 m
/// walked at 1.7 m/s by an 8 Hz mode take 0.94 M steps).
pub const MAX_GROUP_STEPS: usize = 2_000_000;

/// Bridge class of Table NA.7, by the use the bridge will see: A rural, B
/// suburban, C urban routes, D busy urban areas and stadia.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum UkNaClass {
    A,
    B,
    C,
    D,
}

impl UkNaClass {
    /// The class named `text` ("A" to "D").
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "A" => Some(UkNaClass::A),
            "B" => Some(UkNaClass::B),
            "C" => Some(UkNaClass::C),
            "D" => Some(UkNaClass::D),
            _ => None,
        }
    }

    /// Walking group size N (Table NA.7): 2, 4, 8, 16.
    pub fn walkers(self) -> u32 {
        match self {
            UkNaClass::A => 2,
            UkNaClass::B => 4,
            UkNaClass::C => 8,
            UkNaClass::D => 16,
        }
    }

    /// Jogging group size N (Table NA.7): 0, 1, 2, 4.
    pub fn joggers(self) -> u32 {
        match self {
            UkNaClass::A => 0,
            UkNaClass::B => 1,
            UkNaClass::C => 2,
            UkNaClass::D => 4,
        }
    }

    /// Crowd density ρ [ped/m²] (Table NA.7): 0, 0.4, 0.8, 1.5.
    pub fn crowd_density_ped_m2(self) -> f64 {
        match self {
            UkNaClass::A => 0.0,
            UkNaClass::B => 0.4,
            UkNaClass::C => 0.8,
            UkNaClass::D => 1.5,
        }
    }
}

/// A pedestrian activity of Table NA.8: its force amplitude F₀ and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Activity {
    /// F₀ \[N\].
    pub force_amplitude_n: f64,
    /// Speed over the deck [m/s].
    pub speed_m_s: f64,
}

/// Walking (Table NA.8): F₀ = 280 N at 1.7 m/s.
pub const WALKING: Activity = Activity {
    force_amplitude_n: 280.0,
    speed_m_s: 1.7,
};

/// Jogging (Table NA.8): F₀ = 910 N at 3.0 m/s.
pub const JOGGING: Activity = Activity {
    force_amplitude_n: 910.0,
    speed_m_s: 3.0,
};

/// What the designer asks of the UK NA check: the class and k₁-k₄ (NA.2.44.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UkNaRequest {
    pub class: UkNaClass,
    /// Site usage (Table NA.9): 0.6-1.6.
    pub k1: f64,
    /// Route redundancy (Table NA.10): 0.7-1.3.
    pub k2: f64,
    /// Structure height (Table NA.11): 0.7-1.1.
    pub k3: f64,
    /// Exposure: 0.8-1.2, 1 by default.
    pub k4: f64,
}

/// Allowed k₁ (site usage, Table NA.9): the table's rows span 0.6-1.6.
pub const K1_RANGE: Range = Range::closed(0.6, 1.6, "");
/// Allowed k₂ (route redundancy, Table NA.10): 0.7-1.3.
pub const K2_RANGE: Range = Range::closed(0.7, 1.3, "");
/// Allowed k₃ (structure height, Table NA.11): 0.7-1.1.
pub const K3_RANGE: Range = Range::closed(0.7, 1.1, "");
/// Allowed k₄ (exposure, NA.2.44.6): 0.8-1.2.
pub const K4_RANGE: Range = Range::closed(0.8, 1.2, "");
/// k₁-k₄ when the input leaves one out (NA.2.44.6: k₄ is 1 unless the designer says otherwise).
pub const FACTOR_DEFAULT: f64 = 1.0;

/// One named row of a comfort-factor table: its name and its k.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FactorRow {
    pub name: &'static str,
    pub value: f64,
}

const fn row(name: &'static str, value: f64) -> FactorRow {
    FactorRow { name, value }
}

/// k₁, site usage (Table NA.9; the school and the stadium or high-usage
/// primary routes share 0.8 and one row here, so a value names one row).
pub const K1_SITE_USAGE: [FactorRow; 5] = [
    row("hospital or high-sensitivity primary route", 0.6),
    row("school, stadium or high-usage primary route", 0.8),
    row("major urban centre", 1.0),
    row("suburban crossing", 1.3),
    row("rural environment", 1.6),
];

/// k₂, route redundancy (Table NA.10).
pub const K2_ROUTE_REDUNDANCY: [FactorRow; 3] = [
    row("sole means of access", 0.7),
    row("primary route", 1.0),
    row("alternative routes readily available", 1.3),
];

/// k₃, structure height (Table NA.11).
pub const K3_HEIGHT: [FactorRow; 3] = [
    row("greater than 8 m", 0.7),
    row("4 m to 8 m", 1.0),
    row("less than 4 m", 1.1),
];

/// One comfort factor as a boundary offers it: its field (`k1`), what it
/// stands for, its table, its allowed range and default, and the table's rows
/// by name (none for k₄, a number the designer chooses).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FactorOptions {
    pub field: &'static str,
    pub label: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub table: Option<&'static str>,
    pub min: f64,
    pub max: f64,
    pub default: f64,
    #[serde(skip_serializing_if = "no_rows")]
    pub rows: &'static [FactorRow],
}

fn no_rows(rows: &&[FactorRow]) -> bool {
    rows.is_empty()
}

/// One bridge class of Table NA.7 as data.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassOption {
    pub name: UkNaClass,
    pub walkers: u32,
    pub joggers: u32,
    pub crowd_density_ped_m2: f64,
}

/// What the UK NA check offers a designer: the classes (Table NA.7), k₁-k₄
/// (NA.2.44.6, Tables NA.9-NA.11) and the bounds a_limit is held within.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UkNaOptions {
    pub classes: Vec<ClassOption>,
    pub factors: Vec<FactorOptions>,
    pub a_limit_bounds_m_s2: [f64; 2],
}

/// The UK NA's choices as data, for a boundary to offer (the page's selects).
pub fn options() -> UkNaOptions {
    let factor = |field, label, table, range: Range, rows| FactorOptions {
        field,
        label,
        table,
        min: range.min,
        max: range.max,
        default: FACTOR_DEFAULT,
        rows,
    };
    UkNaOptions {
        classes: [UkNaClass::A, UkNaClass::B, UkNaClass::C, UkNaClass::D]
            .into_iter()
            .map(|name| ClassOption {
                name,
                walkers: name.walkers(),
                joggers: name.joggers(),
                crowd_density_ped_m2: name.crowd_density_ped_m2(),
            })
            .collect(),
        factors: vec![
            factor(
                "k1",
                "site usage",
                Some("NA.9"),
                K1_RANGE,
                &K1_SITE_USAGE[..],
            ),
            factor(
                "k2",
                "route redundancy",
                Some("NA.10"),
                K2_RANGE,
                &K2_ROUTE_REDUNDANCY[..],
            ),
            factor(
                "k3",
                "structure height",
                Some("NA.11"),
                K3_RANGE,
                &K3_HEIGHT[..],
            ),
            factor("k4", "exposure", None, K4_RANGE, &[]),
        ],
        a_limit_bounds_m_s2: [A_LIMIT_MIN_M_S2, A_LIMIT_MAX_M_S2],
    }
}

/// The digitised figures, as read once from the shipped JSON.
struct Figures {
    k_walking: Vec<(f64, f64)>,
    k_jogging: Vec<(f64, f64)>,
    group_log_decrement: Vec<f64>,
    group_effective_span_m: Vec<f64>,
    /// γ[δ row][S_eff column].
    group_gamma: Vec<Vec<f64>>,
    crowd_log_decrement: Vec<f64>,
    crowd_gamma: Vec<f64>,
}

/// The shipped copy of `codes/uk-na-figures.json` (see the module doc).
pub(super) const FIGURES_JSON: &str = include_str!("uk-na-figures.json");

#[derive(Deserialize)]
struct FiguresFile {
    k_fv: KFile,
    gamma_group: GammaGroupFile,
    gamma_crowd: GammaCrowdFile,
}

#[derive(Deserialize)]
struct KFile {
    frequency_hz: Vec<f64>,
    walking: Vec<f64>,
    jogging: Vec<f64>,
}

#[derive(Deserialize)]
struct GammaGroupFile {
    log_decrement: Vec<f64>,
    effective_span_m: Vec<f64>,
    gamma: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct GammaCrowdFile {
    log_decrement: Vec<f64>,
    gamma: Vec<f64>,
}

fn figures() -> &'static Figures {
    static FIGURES: OnceLock<Figures> = OnceLock::new();
    FIGURES.get_or_init(|| {
        // the file is part of the build and its shape is unit-tested
        let file: FiguresFile =
            serde_json::from_str(FIGURES_JSON).expect("uk-na-figures.json parses");
        let pairs = |values: &[f64]| -> Vec<(f64, f64)> {
            file.k_fv
                .frequency_hz
                .iter()
                .copied()
                .zip(values.iter().copied())
                .collect()
        };
        Figures {
            k_walking: pairs(&file.k_fv.walking),
            k_jogging: pairs(&file.k_fv.jogging),
            group_log_decrement: file.gamma_group.log_decrement.clone(),
            group_effective_span_m: file.gamma_group.effective_span_m.clone(),
            group_gamma: file.gamma_group.gamma.clone(),
            crowd_log_decrement: file.gamma_crowd.log_decrement.clone(),
            crowd_gamma: file.gamma_crowd.gamma.clone(),
        }
    })
}

/// Logarithmic decrement of damping δ = 2πξ [-] (NA.2.44.4, the abscissa of Figure NA.9).
pub fn log_decrement(damping_ratio: f64) -> f64 {
    2.0 * PI * damping_ratio
}

/// Effective span S_eff = ∫|φ|dx / (0.637·max|φ|) \[m\] (NA+A1:2020, NA.2.44.4);
/// φ is normalised to max |φ| = 1. A half-sine gives L·(2/π)/0.637 ≈ 0.9994 L.
pub fn effective_span_m(shape: &ModeShape, span_m: f64) -> f64 {
    shape.abs_integral_m(span_m) / SPAN_CONSTANT
}

/// λ = 0.637·S_eff/S [-], the fraction of the span that contributes to the
/// crowd response (NA.2.44.5, NA+A1:2020), S the span.
pub fn lambda(effective_span_m: f64, span_m: f64) -> f64 {
    SPAN_CONSTANT * effective_span_m / span_m
}

/// Combined population and harmonic factor k(f_v) of walking [-] (Figure NA.8,
/// digitised), linear between points, 0 outside 0.2-9 Hz.
pub fn k_walking(frequency_hz: f64) -> f64 {
    piecewise_linear_zero_outside(&figures().k_walking, frequency_hz)
}

/// Combined population and harmonic factor k(f_v) of jogging [-] (Figure NA.8,
/// digitised), linear between points, 0 outside 0.2-9 Hz.
pub fn k_jogging(frequency_hz: f64) -> f64 {
    piecewise_linear_zero_outside(&figures().k_jogging, frequency_hz)
}

/// γ read from Figure NA.9, or why it cannot be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GammaReading {
    /// γ [-]; `span_held` says the effective span was outside 10-300 m and γ
    /// was read at the nearer edge.
    Read { gamma: f64, span_held: bool },
    /// δ is above the figure (0.2): no value.
    AboveFigure,
}

/// Largest log decrement Figure NA.9 covers.
pub const GAMMA_MAX_LOG_DECREMENT: f64 = 0.2;

/// Reduction factor γ for groups [-] (Figure NA.9 as corrected by PD 6688-2:2011
/// Figure 2, digitised), bilinear in the log decrement δ and the effective span.
pub fn gamma_group(log_decrement: f64, effective_span_m: f64) -> GammaReading {
    if log_decrement > GAMMA_MAX_LOG_DECREMENT {
        return GammaReading::AboveFigure;
    }
    let f = figures();
    let row = bracket(&f.group_log_decrement, log_decrement);
    let column = bracket(&f.group_effective_span_m, effective_span_m);
    let at_row = |i: usize| mix(&f.group_gamma[i], column);
    let lower = at_row(row.lower);
    let gamma = if row.upper_weight == 0.0 {
        lower
    } else {
        lower * (1.0 - row.upper_weight) + at_row(row.lower + 1) * row.upper_weight
    };
    GammaReading::Read {
        gamma,
        span_held: column.clamped,
    }
}

/// Reduction factor γ for a crowd [-] (Figure NA.9, crowd line, digitised),
/// linear in δ; `None` above δ = 0.2.
pub fn gamma_crowd(log_decrement: f64) -> Option<f64> {
    if log_decrement > GAMMA_MAX_LOG_DECREMENT {
        return None;
    }
    let f = figures();
    Some(mix(
        &f.crowd_gamma,
        bracket(&f.crowd_log_decrement, log_decrement),
    ))
}

/// Amplitude of a group's pulsating point force \[N\] (NA.2.44.4):
/// F₀·k(f_v)·√(1 + γ(N − 1)).
pub fn group_force_amplitude_n(
    force_amplitude_n: f64,
    k: f64,
    gamma: f64,
    pedestrians: u32,
) -> f64 {
    force_amplitude_n * k * (1.0 + gamma * (f64::from(pedestrians) - 1.0)).sqrt()
}

/// Peak acceleration at the antinode [m/s²] of `mode` of `bridge` under a point
/// force `force_amplitude_n`·sin(2πf_v t) crossing the span at `speed_m_s`
/// from x = 0 at t = 0 (NA.2.44.4): the modal force F(t)·φ(vt) drives the
/// modal equation from rest, integrated with the time-domain engine's exact
/// recurrence for a force linear within a step ([`ExactSdof`]), at
/// [`GROUP_STEPS_PER_PERIOD`] steps per natural period (at most
/// [`MAX_GROUP_STEPS`]) over the crossing and one period after it. Between
/// samples the peak is refined by the parabola through the three around it.
pub fn group_peak_acceleration_m_s2(
    bridge: &Footbridge,
    mode: &Mode,
    speed_m_s: f64,
    force_amplitude_n: f64,
) -> f64 {
    let crossing = Crossing {
        bridge,
        shape: &mode.shape,
        forcing_hz: mode.frequency_hz,
        speed_m_s,
        force_amplitude_n,
    };
    crossing.peak_m_s2(|step_s| {
        let sdof = ExactSdof::new(
            mode.frequency_hz,
            mode.damping_ratio,
            mode.modal_mass_kg,
            step_s,
        );
        let mut state = SdofState::default();
        move |force_start_n, force_end_n| {
            sdof.step(&mut state, force_start_n, force_end_n);
            sdof.acceleration_m_s2(&state, force_end_n)
        }
    })
}

/// A group's pulsating point force crossing the span (NA.2.44.4), at a
/// forcing frequency of its own: the mode's natural frequency for the bare
/// mode, the worst frequency of the mode with a damper.
#[derive(Debug, Clone, Copy)]
pub struct Crossing<'a> {
    pub bridge: &'a Footbridge,
    pub shape: &'a ModeShape,
    /// f_v of the force \[Hz\].
    pub forcing_hz: f64,
    pub speed_m_s: f64,
    pub force_amplitude_n: f64,
}

impl Crossing<'_> {
    /// The largest |acceleration| \[m/s²\] of the oscillator `oscillator(step_s)`
    /// makes, which, called with the modal force at a step's start and end
    /// \[N\] (linear between), advances one step and returns the antinode's
    /// acceleration at its end. [`GROUP_STEPS_PER_PERIOD`] steps per forcing
    /// period (at most [`MAX_GROUP_STEPS`]) over the crossing and one period
    /// after it; between samples the peak is refined by a parabola.
    pub fn peak_m_s2<O: FnMut(f64, f64) -> f64>(&self, oscillator: impl FnOnce(f64) -> O) -> f64 {
        if self.force_amplitude_n == 0.0 {
            return 0.0; // k(f_v) = 0: no load, no response
        }
        let length_m = self.bridge.length_m;
        let period_s = 1.0 / self.forcing_hz;
        let duration_s = length_m / self.speed_m_s + period_s;
        let periods = duration_s / period_s;
        let per_period = if periods * GROUP_STEPS_PER_PERIOD as f64 <= MAX_GROUP_STEPS as f64 {
            GROUP_STEPS_PER_PERIOD
        } else {
            ((MAX_GROUP_STEPS as f64 / periods) as usize).max(4)
        };
        let step_s = period_s / per_period as f64;
        let steps = (duration_s / step_s).ceil() as usize;
        // sin(2π f t_k) with t_k = k·T/n repeats every n steps: one exact table
        let harmonic: Vec<f64> = (0..per_period)
            .map(|k| (2.0 * PI * k as f64 / per_period as f64).sin())
            .collect();
        let advance_m = self.speed_m_s * step_s;
        let mut advance = oscillator(step_s);
        // at t = 0 the force is F·sin 0 = 0
        let mut force_before = 0.0;
        let mut phase = 0; // k mod n, without a division per step
        let mut peak = PeakTracker::default();
        for k in 1..=steps {
            phase += 1;
            if phase == per_period {
                phase = 0;
            }
            let x_m = advance_m * k as f64;
            let force = self.force_amplitude_n * harmonic[phase] * self.shape.value(x_m, length_m);
            peak.push(advance(force_before, force));
            force_before = force;
        }
        peak.peak
    }
}

/// The largest |a| of a sampled signal, each local extremum refined by the
/// parabola through it and its two neighbours.
#[derive(Debug, Default)]
struct PeakTracker {
    before_last: f64,
    last: f64,
    peak: f64,
}

impl PeakTracker {
    fn push(&mut self, value: f64) {
        self.peak = self.peak.max(value.abs());
        let (y0, y1, y2) = (self.before_last, self.last, value);
        let sign = y1.signum();
        let (y0, y1, y2) = (sign * y0, sign * y1, sign * y2);
        if y1 > 0.0 && y1 >= y0 && y1 >= y2 {
            let curvature = 2.0 * y1 - y0 - y2;
            if curvature > 0.0 {
                let vertex = y1 + (y2 - y0) * (y2 - y0) / (8.0 * curvature);
                self.peak = self.peak.max(vertex);
            }
        }
        self.before_last = self.last;
        self.last = value;
    }
}

/// Crowd density inside the crowd load [ped/m²]: the class's ρ capped at
/// 1.0 (NA.2.44.5 as NA+A1:2020 reads).
pub fn crowd_density_in_load_ped_m2(density_ped_m2: f64) -> f64 {
    density_ped_m2.min(CROWD_LOAD_DENSITY_CAP_PED_M2)
}

/// Amplitude of the crowd's distributed load W₀ [N/m²] (NA.2.44.5):
/// w(t) = 1.8·(F₀/A)·k(f_v)·√(γN/λ)·sin(2πf_v t), A = S·b the deck area \[m²\],
/// N = ρA the pedestrians in the load; applied with the sign of the mode.
pub fn crowd_load_n_m2(
    force_amplitude_n: f64,
    deck_area_m2: f64,
    k: f64,
    gamma: f64,
    pedestrians: f64,
    lambda: f64,
) -> f64 {
    1.8 * (force_amplitude_n / deck_area_m2) * k * (gamma * pedestrians / lambda).sqrt()
}

/// Steady resonant peak acceleration at the antinode of the crowd load
/// [m/s²] (NA.2.44.5): a_max = W₀·b·∫|φ|dx / (2ξM).
pub fn crowd_acceleration_m_s2(
    load_n_m2: f64,
    width_m: f64,
    shape_abs_integral_m: f64,
    damping_ratio: f64,
    modal_mass_kg: f64,
) -> f64 {
    load_n_m2 * width_m * shape_abs_integral_m / (2.0 * damping_ratio * modal_mass_kg)
}

/// Comfort limit a_limit = 1.0·k₁·k₂·k₃·k₄ [m/s²] held within [0.5, 2.0]
/// (NA.2.44.6); the second value is the product before the bounds.
pub fn comfort_limit_m_s2(k1: f64, k2: f64, k3: f64, k4: f64) -> (f64, f64) {
    let product = 1.0 * k1 * k2 * k3 * k4;
    (product.clamp(A_LIMIT_MIN_M_S2, A_LIMIT_MAX_M_S2), product)
}

/// One group's crossing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupResult {
    pub pedestrians: u32,
    pub speed_m_s: f64,
    pub gamma: f64,
    /// F₀·k·√(1 + γ(N − 1)) \[N\].
    pub force_amplitude_n: f64,
    pub a_max_m_s2: f64,
}

/// The crowd load's steady response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrowdResult {
    /// The class's density (Table NA.7).
    pub density_ped_m2: f64,
    /// The density inside the load, capped at 1.0.
    pub density_in_load_ped_m2: f64,
    /// N = ρ_load·S·b.
    pub pedestrians: f64,
    pub gamma: f64,
    pub load_n_m2: f64,
    pub a_max_m_s2: f64,
}

/// The UK NA check of one mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UkNaResult {
    pub class: UkNaClass,
    pub effective_span_m: f64,
    pub lambda: f64,
    pub log_decrement: f64,
    /// k(f_v) of walking (vertical modes only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_walking: Option<f64>,
    /// k(f_v) of jogging (vertical modes only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k_jogging: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub walking_group: Option<GroupResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jogging_group: Option<GroupResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crowd: Option<CrowdResult>,
    /// The comfort limit (vertical modes only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a_limit_m_s2: Option<f64>,
    /// Lateral modes: the vertical checks (NA.2.44.4-NA.2.44.6), `not_required`, and why.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vertical_checks: Option<Verdict>,
    /// Lateral modes: the stability check of NA.2.44.7 (Figure NA.11), when made.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lateral_stability: Option<super::uk_na_lateral::LateralStability>,
    pub verdict: Verdict,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

impl UkNaResult {
    /// The largest peak acceleration of the walking group, the jogging group and
    /// the crowd [m/s²], the one the verdict judges; `None` when none was computed
    /// (`not_required`, `incomplete`).
    pub fn governing_a_max_m_s2(&self) -> Option<f64> {
        [
            self.walking_group.as_ref().map(|g| g.a_max_m_s2),
            self.jogging_group.as_ref().map(|g| g.a_max_m_s2),
            self.crowd.as_ref().map(|c| c.a_max_m_s2),
        ]
        .into_iter()
        .flatten()
        .reduce(f64::max)
    }
}

/// The UK NA (NA.2.44) check of `mode` of `bridge` for `request`: the
/// vertical check below, or the lateral stability check of NA.2.44.7
/// ([`super::uk_na_lateral::assess_mode`]) for a lateral mode.
pub fn assess_mode(bridge: &Footbridge, mode: &Mode, request: &UkNaRequest) -> UkNaResult {
    if mode.direction == Direction::Lateral {
        return super::uk_na_lateral::assess_mode(bridge, mode, request);
    }
    let class = request.class;
    let effective_span = effective_span_m(&mode.shape, bridge.length_m);
    let delta = log_decrement(mode.damping_ratio);
    let (a_limit, product) = comfort_limit_m_s2(request.k1, request.k2, request.k3, request.k4);
    let mut warnings = Vec::new();
    if a_limit != product {
        warnings.push(format!(
            "UK NA: a_limit = 1.0·k1·k2·k3·k4 = {} m/s² is held at {} m/s² (NA.2.44.6 bounds 0.5-2.0)",
            significant(product),
            significant(a_limit)
        ));
    }
    let (walking_k, jogging_k) = (k_walking(mode.frequency_hz), k_jogging(mode.frequency_hz));
    let mut result = UkNaResult {
        class,
        effective_span_m: effective_span,
        lambda: lambda(effective_span, bridge.length_m),
        log_decrement: delta,
        k_walking: Some(walking_k),
        k_jogging: Some(jogging_k),
        walking_group: None,
        jogging_group: None,
        crowd: None,
        a_limit_m_s2: Some(a_limit),
        vertical_checks: None,
        lateral_stability: None,
        verdict: Verdict::new(VerdictResult::NotRequired, ""),
        warnings,
    };
    if mode.frequency_hz > VERTICAL_CHECK_UP_TO_HZ {
        result.verdict = Verdict::new(
            VerdictResult::NotRequired,
            format!(
                "{} Hz is above 8 Hz: NA.2.44.4 checks vertical modes up to 8 Hz",
                significant(mode.frequency_hz)
            ),
        );
        return result;
    }
    let GammaReading::Read {
        gamma: group_gamma,
        span_held,
    } = gamma_group(delta, effective_span)
    else {
        result.verdict = Verdict::new(
            VerdictResult::Incomplete,
            format!(
                "log decrement δ = 2πξ = {} is above 0.2, the edge of Figure NA.9: γ is not given there, so the group and crowd responses are not computed",
                significant(delta)
            ),
        );
        return result;
    };
    if span_held {
        result.warnings.push(format!(
            "UK NA: effective span {} m is outside Figure NA.9 (10-300 m); γ for groups read at the edge",
            significant(effective_span)
        ));
    }
    let crowd_gamma = gamma_crowd(delta).unwrap_or(0.0);

    let group = |activity: Activity, k: f64, pedestrians: u32| {
        let force =
            group_force_amplitude_n(activity.force_amplitude_n, k, group_gamma, pedestrians);
        GroupResult {
            pedestrians,
            speed_m_s: activity.speed_m_s,
            gamma: group_gamma,
            force_amplitude_n: force,
            a_max_m_s2: group_peak_acceleration_m_s2(bridge, mode, activity.speed_m_s, force),
        }
    };
    result.walking_group = Some(group(WALKING, walking_k, class.walkers()));
    if class.joggers() > 0 {
        result.jogging_group = Some(group(JOGGING, jogging_k, class.joggers()));
    }
    let density = class.crowd_density_ped_m2();
    if density > 0.0 {
        let in_load = crowd_density_in_load_ped_m2(density);
        let area = bridge.deck_area_m2();
        let pedestrians = in_load * area;
        let load = crowd_load_n_m2(
            WALKING.force_amplitude_n,
            area,
            walking_k,
            crowd_gamma,
            pedestrians,
            result.lambda,
        );
        result.crowd = Some(CrowdResult {
            density_ped_m2: density,
            density_in_load_ped_m2: in_load,
            pedestrians,
            gamma: crowd_gamma,
            load_n_m2: load,
            a_max_m_s2: crowd_acceleration_m_s2(
                load,
                bridge.width_m,
                mode.shape.abs_integral_m(bridge.length_m),
                mode.damping_ratio,
                mode.modal_mass_kg,
            ),
        });
    }

    let cases = [
        (
            "walking group",
            result.walking_group.as_ref().map(|g| g.a_max_m_s2),
        ),
        (
            "jogging group",
            result.jogging_group.as_ref().map(|g| g.a_max_m_s2),
        ),
        ("crowd", result.crowd.as_ref().map(|c| c.a_max_m_s2)),
    ];
    let (name, worst) = governing_case(cases);
    result.verdict = Verdict::against_limit(worst, a_limit, |a, sign, limit| {
        let lead = if sign == "≤" { "largest: " } else { "" };
        format!("{lead}{name} {a} m/s² {sign} a_limit {limit} m/s²")
    });
    result
}

/// The case the verdict judges: the largest a_max \[m/s²\] of the cases
/// computed (walking group, jogging group, crowd, named), the first on a tie.
pub fn governing_case(cases: [(&'static str, Option<f64>); 3]) -> (&'static str, f64) {
    cases
        .into_iter()
        .filter_map(|(name, a)| a.map(|a| (name, a)))
        .fold(("walking group", f64::NEG_INFINITY), |best, case| {
            if case.1 > best.1 {
                case
            } else {
                best
            }
        })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    fn close(a: f64, b: f64, tolerance: f64) -> bool {
        (a - b).abs() <= tolerance
    }

    /// The open checker's validation bridge: L 30 m, b 2.5 m, 15 000 kg, 2.0 Hz, ξ 0.5 %.
    pub(crate) fn thirty_metre() -> (Footbridge, Mode) {
        let mode = Mode {
            direction: crate::bridge::Direction::Vertical,
            frequency_hz: 2.0,
            modal_mass_kg: 15_000.0,
            damping_ratio: 0.005,
            shape: ModeShape::Sine { half_waves: 1 },
        };
        let bridge = Footbridge {
            mass_per_m_kg: None,
            length_m: 30.0,
            width_m: 2.5,
            modes: vec![mode.clone()],
        };
        (bridge, mode)
    }

    #[test]
    fn shipped_figures_parse_and_tables_match_the_file() {
        let f = figures();
        assert_eq!(f.k_walking.len(), 30);
        assert_eq!(f.group_gamma.len(), f.group_log_decrement.len());
        assert!(f
            .group_gamma
            .iter()
            .all(|row| row.len() == f.group_effective_span_m.len()));
        assert_eq!(f.crowd_gamma.len(), f.crowd_log_decrement.len());
        let file: serde_json::Value = serde_json::from_str(FIGURES_JSON).unwrap();
        for (name, class) in [
            ("A", UkNaClass::A),
            ("B", UkNaClass::B),
            ("C", UkNaClass::C),
            ("D", UkNaClass::D),
        ] {
            let row = &file["classes"][name];
            assert_eq!(row["walkers"], class.walkers());
            assert_eq!(row["joggers"], class.joggers());
            assert_eq!(row["crowd_density_ped_m2"], class.crowd_density_ped_m2());
        }
        for (name, activity) in [("walking", WALKING), ("jogging", JOGGING)] {
            let row = &file["loads"][name];
            assert_eq!(row["force_amplitude_n"], activity.force_amplitude_n);
            assert_eq!(row["speed_m_s"], activity.speed_m_s);
        }
    }

    #[test]
    fn comfort_factor_rows_are_the_tables_of_the_file() {
        let file: serde_json::Value = serde_json::from_str(FIGURES_JSON).unwrap();
        let tables = [
            ("k1", &K1_SITE_USAGE[..], K1_RANGE),
            ("k2", &K2_ROUTE_REDUNDANCY[..], K2_RANGE),
            ("k3", &K3_HEIGHT[..], K3_RANGE),
        ];
        for (field, rows, range) in tables {
            let theirs = file["comfort_factors"][field].as_object().unwrap();
            let mut values: Vec<f64> = theirs.values().map(|v| v.as_f64().unwrap()).collect();
            values.dedup();
            let ours: Vec<f64> = rows.iter().map(|r| r.value).collect();
            // every row of the table, in its order, one row per value (the file's two 0.8 rows are one)
            assert_eq!(ours, values, "{field}");
            for (name, value) in theirs {
                let row = rows
                    .iter()
                    .find(|r| r.value == value.as_f64().unwrap())
                    .unwrap();
                let first_word = name.split([' ', ',']).next().unwrap();
                assert!(
                    row.name.contains(first_word),
                    "{field}: {name} in {}",
                    row.name
                );
            }
            // the rows span the allowed range, ends included
            assert_eq!(
                (range.min, range.max),
                (ours[0], *ours.last().unwrap()),
                "{field}"
            );
        }
    }

    #[test]
    fn options_serialise_as_the_boundaries_hand_them_out() {
        let json = serde_json::to_value(options()).unwrap();
        assert_eq!(
            json["classes"][2],
            serde_json::json!({"name": "C", "walkers": 8, "joggers": 2, "crowd_density_ped_m2": 0.8})
        );
        assert_eq!(
            json["factors"][1],
            serde_json::json!({"field": "k2", "label": "route redundancy", "table": "NA.10",
                "min": 0.7, "max": 1.3, "default": 1.0, "rows": [
                    {"name": "sole means of access", "value": 0.7},
                    {"name": "primary route", "value": 1.0},
                    {"name": "alternative routes readily available", "value": 1.3}]})
        );
        assert_eq!(
            json["factors"][3],
            serde_json::json!({"field": "k4", "label": "exposure", "min": 0.8, "max": 1.2, "default": 1.0})
        );
        assert_eq!(json["a_limit_bounds_m_s2"], serde_json::json!([0.5, 2.0]));
    }

    #[test]
    fn half_sine_effective_span_and_lambda() {
        // S_eff = (2L/π)/0.637 = 30·0.636620/0.637 = 29.98210 m; λ = 0.637·S_eff/S = 2/π
        let s_eff = effective_span_m(&ModeShape::Sine { half_waves: 1 }, 30.0);
        assert!(close(s_eff, 30.0 * (2.0 / PI) / 0.637, 1e-12));
        assert!(close(s_eff, 29.98210, 1e-4));
        assert!(close(lambda(s_eff, 30.0), 2.0 / PI, 1e-12));
    }

    #[test]
    fn k_and_gamma_read_the_figures() {
        // table points: k_walk(2.0) = 0.997, k_jog(2.0) = 0.87; between 1.8 (1.0) and 2.0 (0.997): 0.9985
        assert!(close(k_walking(2.0), 0.997, 1e-12));
        assert!(close(k_jogging(2.0), 0.87, 1e-12));
        assert!(close(k_walking(1.9), 0.9985, 1e-12));
        // zero outside 0.2-9 Hz
        assert_eq!(k_walking(0.1), 0.0);
        assert_eq!(k_jogging(9.5), 0.0);
        // bilinear: δ 0.03 between rows 0.02 and 0.04, S 25 between columns 20 and 30:
        // row 0.02: (0.455 + 0.343)/2 = 0.399; row 0.04: (0.476 + 0.372)/2 = 0.424; mean 0.4115
        match gamma_group(0.03, 25.0) {
            GammaReading::Read { gamma, span_held } => {
                assert!(close(gamma, 0.4115, 1e-12), "{gamma}");
                assert!(!span_held);
            }
            other => panic!("{other:?}"),
        }
        // below 10 m the 10 m column: δ 0 → 0.685, held
        match gamma_group(0.0, 5.0) {
            GammaReading::Read { gamma, span_held } => {
                assert!(close(gamma, 0.685, 1e-12));
                assert!(span_held);
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(gamma_group(0.21, 30.0), GammaReading::AboveFigure);
        // δ 0.2 is the figure's edge, still inside: 0.575 at 30 m
        assert!(
            matches!(gamma_group(0.2, 30.0), GammaReading::Read { gamma, .. } if close(gamma, 0.575, 1e-12))
        );
        // crowd line: δ 0.02 midway between 0 (0) and 0.04 (0.052): 0.026
        assert!(close(gamma_crowd(0.02).unwrap(), 0.026, 1e-12));
        assert_eq!(gamma_crowd(0.25), None);
    }

    #[test]
    fn crowd_worked_case_with_k_and_gamma_by_hand() {
        // L 30, b 2.5, ρ 0.8, k = 1, γ = 0.2 (the open checker's case): A = 75 m², N = 60,
        // λ = 2/π; W₀ = 1.8·280/75·√(0.2·60/0.636620) = 6.72·4.341608 = 29.17561 N/m²
        let (bridge, mode) = thirty_metre();
        let s_eff = effective_span_m(&mode.shape, 30.0);
        let lam = lambda(s_eff, 30.0);
        let w0 = crowd_load_n_m2(280.0, 75.0, 1.0, 0.2, 60.0, lam);
        assert!(close(w0, 29.1756, 1e-3), "{w0}");
        // modal force W₀·b·∫|φ| = 29.17561·2.5·19.09859 = 1393.02 N
        let abs_integral = mode.shape.abs_integral_m(bridge.length_m);
        assert!(close(w0 * 2.5 * abs_integral, 1393.0, 0.1));
        // a = 1393.02/(2·0.005·15 000) = 9.2868 m/s²
        let a = crowd_acceleration_m_s2(w0, 2.5, abs_integral, 0.005, 15_000.0);
        assert!(close(a, 9.287, 1e-3), "{a}");
    }

    #[test]
    fn crowd_density_is_capped_in_the_load() {
        assert_eq!(crowd_density_in_load_ped_m2(1.5), 1.0);
        assert_eq!(crowd_density_in_load_ped_m2(0.8), 0.8);
    }

    #[test]
    fn comfort_limit_clamped_at_both_ends_and_aberfeldy() {
        // Aberfeldy GFRP footbridge: 1.6·1.3·0.7·1 = 1.456 m/s² (published 1.46)
        let (limit, product) = comfort_limit_m_s2(1.6, 1.3, 0.7, 1.0);
        assert!(close(limit, 1.456, 1e-12));
        assert_eq!(limit, product);
        // 0.6·0.7·0.7·0.8 = 0.2352 → 0.5; 1.6·1.3·1.1·1.2 = 2.7456 → 2.0
        assert_eq!(comfort_limit_m_s2(0.6, 0.7, 0.7, 0.8).0, 0.5);
        assert!(close(
            comfort_limit_m_s2(0.6, 0.7, 0.7, 0.8).1,
            0.2352,
            1e-12
        ));
        assert_eq!(comfort_limit_m_s2(1.6, 1.3, 1.1, 1.2).0, 2.0);
    }

    #[test]
    fn group_force_amplitude_by_hand() {
        // class C walkers at 2.0 Hz, δ = 0.0314 on 29.98 m: 280·0.997·√(1 + 0.36·7) = 279.16·1.876166 = 523.75 N
        assert!(close(
            group_force_amplitude_n(280.0, 0.997, 0.36, 8),
            523.75,
            0.01
        ));
        // one jogger: γ drops out, F₀·k
        assert_eq!(group_force_amplitude_n(910.0, 0.5, 0.3, 1), 455.0);
    }

    /// p̈ + 2ξωṗ + ω²p = F(t)φ(vt)/M by classical RK4 at `steps_per_period`, the
    /// exact continuous force, the largest |p̈| at the nodes.
    fn rk4_peak(
        bridge: &Footbridge,
        mode: &Mode,
        speed: f64,
        force: f64,
        steps_per_period: usize,
    ) -> f64 {
        let w = 2.0 * PI * mode.frequency_hz;
        let xi = mode.damping_ratio;
        let m = mode.modal_mass_kg;
        let load =
            |t: f64| force * (w * t).sin() * mode.shape.value(speed * t, bridge.length_m) / m;
        let rhs = |t: f64, p: f64, v: f64| (v, load(t) - 2.0 * xi * w * v - w * w * p);
        let h = 1.0 / mode.frequency_hz / steps_per_period as f64;
        let end = bridge.length_m / speed + 1.0 / mode.frequency_hz;
        let (mut t, mut p, mut v) = (0.0, 0.0, 0.0);
        let mut peak: f64 = 0.0;
        while t < end {
            let (k1p, k1v) = rhs(t, p, v);
            let (k2p, k2v) = rhs(t + h / 2.0, p + h / 2.0 * k1p, v + h / 2.0 * k1v);
            let (k3p, k3v) = rhs(t + h / 2.0, p + h / 2.0 * k2p, v + h / 2.0 * k2v);
            let (k4p, k4v) = rhs(t + h, p + h * k3p, v + h * k3v);
            p += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            t += h;
            peak = peak.max(rhs(t, p, v).1.abs());
        }
        peak
    }

    #[test]
    fn group_crossing_matches_an_independent_rk4() {
        let (bridge, mode) = thirty_metre();
        for (speed, force) in [(WALKING.speed_m_s, 523.75), (JOGGING.speed_m_s, 923.2)] {
            let ours = group_peak_acceleration_m_s2(&bridge, &mode, speed, force);
            let reference = rk4_peak(&bridge, &mode, speed, force, 2000);
            assert!(
                (ours / reference - 1.0).abs() < 0.001,
                "{speed} m/s: {ours} vs RK4 {reference}"
            );
        }
        // a sampled two-half-wave shape (a kink at every station) on another bridge
        let values: Vec<f64> = (0..=20)
            .map(|i| (2.0 * PI * i as f64 / 20.0).sin())
            .collect();
        let sampled = Mode {
            direction: crate::bridge::Direction::Vertical,
            frequency_hz: 3.1,
            modal_mass_kg: 40_000.0,
            damping_ratio: 0.012,
            shape: ModeShape::sampled_normalised(&values),
        };
        let wide = Footbridge {
            mass_per_m_kg: None,
            length_m: 55.0,
            width_m: 3.0,
            modes: vec![sampled.clone()],
        };
        let ours = group_peak_acceleration_m_s2(&wide, &sampled, 1.7, 400.0);
        let reference = rk4_peak(&wide, &sampled, 1.7, 400.0, 2000);
        assert!(
            (ours / reference - 1.0).abs() < 0.001,
            "{ours} vs {reference}"
        );
    }

    #[test]
    fn slow_crossing_tends_to_the_steady_state_from_below() {
        // ξ 2 % at 2 Hz: the response settles in 1/(ξω) = 4 s; a crossing of
        // hundreds of seconds follows the load's envelope, peaking just below
        // the steady resonant F/(2ξM) = 500/(2·0.02·15 000) = 0.8333 m/s².
        let mode = Mode {
            direction: crate::bridge::Direction::Vertical,
            frequency_hz: 2.0,
            modal_mass_kg: 15_000.0,
            damping_ratio: 0.02,
            shape: ModeShape::Sine { half_waves: 1 },
        };
        let bridge = Footbridge {
            mass_per_m_kg: None,
            length_m: 300.0,
            width_m: 2.5,
            modes: vec![mode.clone()],
        };
        let steady = 500.0 / (2.0 * 0.02 * 15_000.0);
        let mut previous = 0.0;
        for speed in [3.0, 1.0, 0.3] {
            let a = group_peak_acceleration_m_s2(&bridge, &mode, speed, 500.0);
            assert!(a < steady, "{speed} m/s: {a} above {steady}");
            assert!(
                a > previous,
                "slower must come closer: {a} after {previous}"
            );
            previous = a;
        }
        assert!(previous / steady > 0.995, "{previous} vs {steady}");
    }

    #[test]
    fn parabola_refines_a_sampled_peak() {
        // cos sampled at −0.3, 0.1, 0.5 rad: true peak 1 at 0; the parabola
        // through the samples comes within the O(h⁴) error of it
        let mut tracker = PeakTracker::default();
        for x in [-0.7_f64, -0.3, 0.1, 0.5, 0.9] {
            tracker.push(x.cos());
        }
        assert!(tracker.peak > 0.1_f64.cos());
        assert!((tracker.peak - 1.0).abs() < 2e-3, "{}", tracker.peak);
    }

    #[test]
    fn class_c_on_the_thirty_metre_bridge() {
        // the illustration: δ = 0.0314, γ_group ≈ 0.36, γ_crowd = 0.0314/0.04·0.052 = 0.0408,
        // W₀ = 1.8·280/75·0.997·√(0.0408·60/0.63662) = 13.14 N/m², a = 13.14·2.5·19.0986/150 = 4.18
        let (bridge, mode) = thirty_metre();
        let request = UkNaRequest {
            class: UkNaClass::C,
            k1: 1.0,
            k2: 1.0,
            k3: 1.0,
            k4: 1.0,
        };
        let r = assess_mode(&bridge, &mode, &request);
        assert!(close(r.log_decrement, 0.031416, 1e-6));
        let crowd = r.crowd.as_ref().unwrap();
        assert!(close(crowd.gamma, 0.0408, 1e-4));
        assert!(close(crowd.load_n_m2, 13.14, 0.01), "{}", crowd.load_n_m2);
        assert!(close(crowd.a_max_m_s2, 4.18, 0.01), "{}", crowd.a_max_m_s2);
        let walk = r.walking_group.as_ref().unwrap();
        assert!(close(walk.gamma, 0.3595, 1e-3));
        assert_eq!(r.jogging_group.as_ref().unwrap().pedestrians, 2);
        // a group's transient never exceeds its steady resonant F/(2ξM)
        assert!(walk.a_max_m_s2 < walk.force_amplitude_n / (2.0 * 0.005 * 15_000.0));
        assert_eq!(r.verdict.result, VerdictResult::Fail);
        assert!(r
            .verdict
            .reason
            .starts_with("crowd 4.18 m/s² > a_limit 1.0 m/s²"));
    }

    #[test]
    fn triggers_incomplete_and_class_a() {
        let (bridge, mode) = thirty_metre();
        let request = UkNaRequest {
            class: UkNaClass::A,
            k1: 1.0,
            k2: 1.0,
            k3: 1.0,
            k4: 1.0,
        };
        let a = assess_mode(&bridge, &mode, &request);
        assert!(a.jogging_group.is_none() && a.crowd.is_none());
        assert!(a.walking_group.is_some());
        let stiff = Mode {
            frequency_hz: 8.5,
            ..mode.clone()
        };
        let r = assess_mode(&bridge, &stiff, &request);
        assert_eq!(r.verdict.result, VerdictResult::NotRequired);
        let damped = Mode {
            damping_ratio: 0.04, // δ = 0.251
            ..mode.clone()
        };
        let r = assess_mode(&bridge, &damped, &request);
        assert_eq!(r.verdict.result, VerdictResult::Incomplete);
        assert!(r.walking_group.is_none());
    }
}
