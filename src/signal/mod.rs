//! Signal tools for the time-domain results: moving averages, Welch spectra,
//! histograms with a Gaussian fit, and statistics over Monte Carlo runs. Not physics.

pub mod ensemble;
pub mod histogram;
pub mod moving_average;
pub mod welch;
