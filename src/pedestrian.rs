//! Pedestrian laws from the literature that the paper adopts: step frequency
//! from walking speed (Eq 10, Bruno & Venuti 2009) and the speed–density
//! fundamental diagram (Eq 11). Not the crowd simulation (see `crowd`).

/// Jam density ρ_max of Eq 11 [ped/m²].
pub const JAM_DENSITY_PED_M2: f64 = 5.4;
/// Shape coefficient γ of Eq 11 [-].
pub const FUNDAMENTAL_GAMMA: f64 = 0.354;
/// Free walking speed v_max of Eq 11 [m/s].
pub const FREE_SPEED_M_S: f64 = 1.34;

/// Eq 10: mean step frequency n_m \[Hz\] of pedestrians walking at `speed_m_s` [m/s]:
/// n = 0.35 v³ − 1.59 v² + 2.93 v (monotonic increasing for all v ≥ 0).
pub fn step_frequency_hz(speed_m_s: f64) -> f64 {
    let v = speed_m_s;
    ((0.35 * v - 1.59) * v + 2.93) * v
}

/// Eq 11: mean walking speed v_m [m/s] at crowd density `density_ped_m2` [ped/m²]:
/// v = v_max {1 − exp[−γ ρ_max (1/ρ − 1/ρ_max)]}. Zero at and beyond jam density.
pub fn mean_speed_m_s(density_ped_m2: f64) -> f64 {
    if density_ped_m2 >= JAM_DENSITY_PED_M2 {
        return 0.0;
    }
    let exponent =
        -FUNDAMENTAL_GAMMA * JAM_DENSITY_PED_M2 * (1.0 / density_ped_m2 - 1.0 / JAM_DENSITY_PED_M2);
    FREE_SPEED_M_S * (1.0 - exponent.exp())
}

/// n_m of the original GESM: Eq 10 of Eq 11 at the given density \[Hz\].
pub fn gesm_mean_step_frequency_hz(density_ped_m2: f64) -> f64 {
    step_frequency_hz(mean_speed_m_s(density_ped_m2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq10_hand_values() {
        // v = 1: 0.35 − 1.59 + 2.93 = 1.69 Hz
        assert!((step_frequency_hz(1.0) - 1.69).abs() < 1e-12);
        // v = 1.35: 0.35·2.460375 − 1.59·1.8225 + 2.93·1.35 = 0.86113 − 2.89778 + 3.9555 = 1.91886
        assert!((step_frequency_hz(1.35) - 1.918856).abs() < 1e-6);
    }

    #[test]
    fn eq11_hand_values() {
        // ρ = 0.3: exponent = −0.354·5.4·(3.33333 − 0.185185) = −6.01776; 1.34·(1 − 0.0024343) = 1.336738
        assert!((mean_speed_m_s(0.3) - 1.336738).abs() < 1e-5);
        // ρ = 1.5: exponent = −1.9116·(0.666667 − 0.185185) = −0.920401; 1.34·(1 − 0.398355) = 0.806205
        assert!((mean_speed_m_s(1.5) - 0.806205).abs() < 1e-5);
        // limits: free flow and jam
        assert!((mean_speed_m_s(1e-9) - FREE_SPEED_M_S).abs() < 1e-12);
        assert_eq!(mean_speed_m_s(JAM_DENSITY_PED_M2), 0.0);
    }

    #[test]
    fn gesm_mean_step_at_paper_densities() {
        // ρ = 0.3: v = 1.336738 → 0.35·2.388576 − 1.59·1.786868 + 2.93·1.336738 = 1.911532
        assert!((gesm_mean_step_frequency_hz(0.3) - 1.911532).abs() < 2e-5);
    }
}
