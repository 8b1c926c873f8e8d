//! HiVOSS (Feldmann 2008): the SDOF method ([`sdof`]) and the response
//! spectra method ([`rs`]) of the paper's Section 2.3 for vertical modes, the
//! SDOF method for lateral modes ([`lateral`]), and the comfort and traffic
//! classes every method's result is judged by ([`classes`]).

pub mod classes;
pub mod lateral;
pub mod rs;
pub mod sdof;
