//! Small numerical tools the physics needs: Gauss–Legendre quadrature and
//! piecewise-linear interpolation, a portable exp, NaN-free min/max. Not a
//! general numerics library.

pub mod interpolate;
pub mod portable_exp;
pub mod quadrature;
pub mod select;
