//! Signal tools for the time-domain results: moving averages (and, with the
//! time-domain engine, Welch spectra, histograms, fits). Not physics.

pub mod moving_average;
