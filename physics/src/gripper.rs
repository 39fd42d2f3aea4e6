//! The hand: a parallel two-finger gripper on a Cartesian arm, as MuJoCo sees it. Its origin is
//! the pinch point, midway between the finger pads, which is what every robot of the executor
//! reports as the end-effector. Its geometry and finger force are the scene's
//! (`robot.fingers`, [`sim::scene::Fingers`]); what is here is the arm's servos and the masses.

/// The palm's half thickness, metres; it spans the fingers' whole travel along y.
pub const PALM_HALF_THICKNESS: f64 = 0.005;
/// The moving mass of the hand (palm and wrist), kilograms; gravity is compensated, as an arm's
/// controller does.
pub const HAND_MASS: f64 = 0.6;
/// Each finger's mass, kilograms.
pub const FINGER_MASS: f64 = 0.05;
/// The finger servo's stiffness, newtons per metre of position error.
pub const FINGER_STIFFNESS: f64 = 1000.0;
/// The finger joints' damping, newton-seconds per metre.
pub const FINGER_DAMPING: f64 = 10.0;
/// The arm's velocity servo gain, newtons per m/s of velocity error.
pub const ARM_GAIN: f64 = 150.0;
/// The most the arm pushes with along each axis, newtons: a collision with a wall or a pan is
/// a real contact that this force cannot push through, as a servoed arm's torque limits do.
pub const ARM_FORCE: f64 = 60.0;
/// Friction of the finger pads' rubber.
pub const PAD_FRICTION: f64 = 1.0;
