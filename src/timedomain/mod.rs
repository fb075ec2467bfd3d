//! The aeroelastic time domain (MODEL.md section 3, paper eq. 38 to 51):
//! rational-function approximations of generalized aerodynamic forces and
//! the state-space model they give.

pub mod database;
pub mod flutter_table;
pub mod gemv;
pub mod lu;
pub mod minstate;
pub mod outofplane;
pub mod rational;
pub mod rfa;
pub mod statespace;
pub mod stiff;
pub mod structured;
