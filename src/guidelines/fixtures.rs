//! The decks the guidelines' unit tests check by hand: one mode on a deck of
//! given length and width.

use crate::bridge::{Direction, Footbridge, Mode, ModeShape};

/// A one-half-wave sine mode in `direction` at `frequency_hz` \[Hz\] of
/// modal mass `modal_mass_kg` \[kg\] (φ normalised to max |φ| = 1) and
/// damping ratio `damping_ratio` [-].
pub(crate) fn half_sine(
    direction: Direction,
    frequency_hz: f64,
    modal_mass_kg: f64,
    damping_ratio: f64,
) -> Mode {
    Mode {
        direction,
        frequency_hz,
        modal_mass_kg,
        damping_ratio,
        shape: ModeShape::Sine { half_waves: 1 },
    }
}

/// A deck `length_m` × `width_m` \[m\] carrying `mode` alone, its mass per metre not given.
pub(crate) fn deck_of(length_m: f64, width_m: f64, mode: &Mode) -> Footbridge {
    Footbridge {
        length_m,
        width_m,
        modes: vec![mode.clone()],
        mass_per_m_kg: None,
    }
}
