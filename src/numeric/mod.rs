//! Small numerical tools the physics needs: Gauss–Legendre quadrature and
//! piecewise-linear interpolation, a portable exp, NaN-free min/max, a
//! bracketing root finder and a two-dimensional downhill simplex. Not a
//! general numerics library.

pub mod interpolate;
pub mod minimise;
pub mod portable_exp;
pub mod quadrature;
pub mod root;
pub mod select;
