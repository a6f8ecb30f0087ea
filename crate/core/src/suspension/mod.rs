//! Suspension kinematics and compliance from hardpoints: McPherson strut front, trailing arm rear.
