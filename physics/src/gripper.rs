//! The hand: a parallel two-finger gripper on a Cartesian arm, as MuJoCo sees it. Its origin is
//! the pinch point, midway between the finger pads, which is what every robot of the executor
//! reports as the end-effector; the pads reach [`PAD_BELOW`] under it (the kinematic
//! simulator's gripper radius, so a closed hand touches down where that sphere did) and the
//! palm sits above them.

/// Widest gap between the pads, metres: 11 cm, so that the open hand passes around the 5 cm
/// croissant with room for a grasp 3 cm off its centre, and fits inside the dish's rim.
pub const MAX_GAP: f64 = 0.11;
/// Half the pad's extent along x (the finger's width), metres.
pub const PAD_HALF_WIDTH: f64 = 0.012;
/// Half the pad's thickness along y, metres.
pub const PAD_HALF_THICKNESS: f64 = 0.004;
/// How far the pads reach below the pinch point, metres.
pub const PAD_BELOW: f64 = 0.015;
/// How far the pads reach above the pinch point, where the palm begins, metres.
pub const PAD_ABOVE: f64 = 0.025;
/// The palm's half thickness, metres; it spans the fingers' whole travel along y.
pub const PALM_HALF_THICKNESS: f64 = 0.005;
/// The moving mass of the hand (palm and wrist), kilograms; gravity is compensated, as an arm's
/// controller does.
pub const HAND_MASS: f64 = 0.6;
/// Each finger's mass, kilograms.
pub const FINGER_MASS: f64 = 0.05;
/// The most each finger pushes with, newtons: an electric parallel gripper's (Baxter's gives up
/// to about 35 N; half that keeps a croissant whole and holds it with friction to spare).
pub const FINGER_FORCE: f64 = 15.0;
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

/// The openness (0 closed … 100 open) of a gap between the pads.
pub fn openness_of_gap(gap: f64) -> f64 {
    (100.0 * gap / MAX_GAP).clamp(0.0, 100.0)
}

/// The gap between the pads at an openness.
pub fn gap_of_openness(openness: f64) -> f64 {
    openness.clamp(0.0, 100.0) / 100.0 * MAX_GAP
}
