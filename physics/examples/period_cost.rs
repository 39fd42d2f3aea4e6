//! The wall time of one control period of [`MujocoRobot`] (advance, then observe), over the
//! scripted heat-croissant of `python/examples/mujoco_kitchen.py` (the same moves, periods and
//! observations), so that the Rust world and the Python one are timed on the same work:
//!
//! ```text
//! eval "$(bash ci/install-mujoco.sh)"
//! cargo run -p physics --features mujoco --example period_cost
//! python python/examples/mujoco_kitchen.py domains/kitchen --time
//! ```

use std::time::{Duration, Instant};

use executor::{Robot, snapshot::Snapshot};
use nalgebra::Vector3;
use physics::MujocoRobot;

/// The robot, its reused snapshot, and the time spent in `advance` and `observe`.
struct Timed {
    robot: MujocoRobot,
    snapshot: Snapshot,
    advance: Duration,
    observe: Duration,
    periods: u32,
    /// Each period's advance and the observations before it, for the median.
    per_period: Vec<Duration>,
    observed: Duration,
}

impl Timed {
    fn observe(&mut self) {
        let start = Instant::now();
        self.robot.observe(&mut self.snapshot).expect("MuJoCo does not diverge");
        let took = start.elapsed();
        self.observe += took;
        self.observed += took;
    }

    fn advance(&mut self) {
        let start = Instant::now();
        self.robot.advance(&mut Vec::new()).expect("MuJoCo does not diverge");
        let took = start.elapsed();
        self.advance += took;
        self.per_period.push(took + self.observed);
        self.observed = Duration::ZERO;
        self.periods += 1;
    }

    /// `drive_to` of mujoco_kitchen.py: towards `target` at up to 0.2 m/s, observing every
    /// period.
    fn drive_to(&mut self, target: Vector3<f64>, openness: f64, periods: usize) {
        for _ in 0..periods {
            self.observe();
            let d = target - self.robot.arm().position;
            let max = 0.2 * self.robot.period();
            let d = if d.norm() > max { d * (max / d.norm()) } else { d };
            self.robot.move_end_effector(d).expect("a move");
            self.robot.drive_gripper(openness).expect("a gripper command");
            self.advance();
        }
        self.robot.stop().expect("a stop");
    }
}

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../domains/kitchen/scene.yaml");
    let scene = sim::Scene::from_yaml_file(path).expect("the kitchen's scene");
    let index = |name: &str| scene.object_id(name).expect("a kitchen object").index();
    let robot = MujocoRobot::new(&scene, 1, None).expect("the kitchen's model");
    let mut t = Timed {
        robot,
        snapshot: Snapshot::empty(),
        advance: Duration::ZERO,
        observe: Duration::ZERO,
        periods: 0,
        per_period: Vec::new(),
        observed: Duration::ZERO,
    };
    let (up, lift) = (Vector3::new(0.0, 0.0, 0.08), Vector3::new(0.0, 0.0, 0.1));
    let top = t.robot.position(index("button")) + Vector3::new(0.0, 0.0, 0.04);
    t.drive_to(top + up, 0.0, 100);
    t.drive_to(top - Vector3::new(0.0, 0.0, 0.01), 0.0, 60);
    t.drive_to(top + up, 0.0, 40);
    let croissant = t.robot.position(index("croissant")) + Vector3::new(0.0, 0.0, 0.02);
    t.drive_to(croissant + lift, 100.0, 150);
    t.drive_to(croissant, 100.0, 100);
    t.drive_to(croissant, 0.0, 30);
    let above = t.robot.position(index("pan")) + Vector3::new(0.0, 0.0, 0.034);
    t.drive_to(croissant + lift, 0.0, 60);
    t.drive_to(above + lift, 0.0, 150);
    t.drive_to(above, 0.0, 80);
    t.drive_to(above, 100.0, 30);
    t.drive_to(above + lift, 100.0, 60);
    let food = index("croissant");
    for _ in 0..500 {
        t.observe();
        t.advance();
        if t.robot.temperature(food) == Some(sim::object::Temperature::Hot) {
            break;
        }
    }
    let hot = t.robot.temperature(food) == Some(sim::object::Temperature::Hot);
    let per = |d: Duration| d.as_secs_f64() / f64::from(t.periods) * 1e6;
    // Where the script ended, to compare with the Python world's on the same model.
    let (p, hand) = (t.robot.position(food), t.robot.arm().position);
    println!(
        "the croissant is {}hot at {:.2} s, at ({:.6}, {:.6}, {:.6}), the hand at ({:.6}, {:.6}, \
         {:.6})",
        if hot { "" } else { "not " },
        t.robot.time(),
        p.x,
        p.y,
        p.z,
        hand.x,
        hand.y,
        hand.z
    );
    t.per_period.sort();
    let median = t.per_period[t.per_period.len() / 2].as_secs_f64() * 1e6;
    println!(
        "{} periods: advance {:.0} us, observe {:.0} us, together {:.0} us a period (median {:.0} \
         us)",
        t.periods,
        per(t.advance),
        per(t.observe),
        per(t.advance + t.observe),
        median
    );
}
