//! Design-guideline procedures (paper Section 2.3): HiVOSS (Feldmann 2008)
//! SDOF and response-spectra methods, and the HiVOSS comfort and traffic
//! classes used to judge every method's result.

pub mod classes;
pub mod hivoss_rs;
pub mod hivoss_sdof;
