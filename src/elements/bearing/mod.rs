//! Bearings: Hertzian ball bearings from geometry (the UUV shaft paper, eq. 1-3).

pub mod ball_element;
pub mod hertz_ball;
