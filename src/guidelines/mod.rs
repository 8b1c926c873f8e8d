//! Design-guideline procedures: HiVOSS (Feldmann 2008) SDOF and
//! response-spectra methods (paper Section 2.3) with the HiVOSS comfort and
//! traffic classes used to judge every method's result; and the design codes
//! an engineer signs off against, each with its verdict in words: Sétra 2006
//! ([`setra`]) and the UK National Annex to BS EN 1991-2, NA.2.44 ([`uk_na`]),
//! vertical modes.

pub mod classes;
pub mod hivoss_rs;
pub mod hivoss_sdof;
pub mod setra;
pub mod uk_na;
pub mod verdict;

/// The design codes an assessment asks for (the input's `codes`); none by default.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DesignCodes {
    pub setra: Option<setra::SetraRequest>,
    pub uk_na: Option<uk_na::UkNaRequest>,
}

impl DesignCodes {
    /// Whether any code is asked for.
    pub fn any(&self) -> bool {
        self.setra.is_some() || self.uk_na.is_some()
    }
}
