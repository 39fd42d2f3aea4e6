//! The MuJoCo model (MJCF) of a scene: the table on a floor, the static stoves and walls, the
//! containers (a floor, a ring of wall segments and a handle), food and pushed blocks as free
//! bodies, each button a cap on a spring-loaded slide joint, and the hand
//! ([`crate::gripper`]): three velocity-servoed slide joints with a force limit and two
//! position-servoed, force-limited fingers. Masses and friction are the scene's
//! ([`sim::object::Object::mass`], [`sim::object::Object::friction`]).
//!
//! Bodies and geoms carry the scene objects' names; the hand's parts are named `gripper/…`,
//! which no scene name can be (scene names are PDDL identifiers).

use std::f64::consts::PI;
use std::fmt::Write;

use sim::{
    Scene,
    object::Kind,
    shape::{CONTAINER_FLOOR, HANDLE_REACH, Shape},
};

use crate::gripper::*;

/// MuJoCo's time step, seconds: ten per 20 ms control period, fine enough for a 15 N grip on a
/// 40 g croissant to stay stable.
pub const PHYSICS_STEP: f64 = 0.002;
/// How many wall segments make a container's rim.
pub const RIM_SEGMENTS: usize = 16;
/// How far below the table top the floor is, metres.
pub const FLOOR_BELOW: f64 = 0.75;
/// The table top's friction (laminate).
pub const TABLE_FRICTION: f64 = 0.5;
/// A button's spring, newtons per metre: with its preload it holds the cap up and takes about
/// 5 N to press through its travel, as a cooker's push button does.
pub const BUTTON_STIFFNESS: f64 = 400.0;
/// How far above its rest the spring would sit unloaded, metres (the preload).
pub const BUTTON_PRELOAD: f64 = 0.002;
/// The handle's half width (along y) and half thickness, metres.
pub const HANDLE_HALF_WIDTH: f64 = 0.01;
/// The handle's half thickness, metres.
pub const HANDLE_HALF_THICKNESS: f64 = 0.006;
/// How far the handle reaches past [`HANDLE_REACH`], so that a grip there closes on it, metres.
pub const HANDLE_OVERHANG: f64 = 0.015;

/// How an object moves in the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Fixed to the world (stoves, walls).
    Static,
    /// A free body (food, containers, blocks).
    Free,
    /// A cap on a spring-loaded vertical slide joint, `travel` metres down to its stop.
    Button {
        /// The button's travel, metres.
        travel: f64,
    },
}

/// The model of a scene: its MJCF text and how each scene object moves in it.
#[derive(Debug, Clone)]
pub struct Model {
    xml: String,
    motions: Vec<Motion>,
}

/// The joint names of the hand, in the order of its actuators.
pub const ARM_JOINTS: [&str; 3] = ["gripper/x", "gripper/y", "gripper/z"];
/// The finger joints (left at +y, right at −y); each one's position is half the gap.
pub const FINGER_JOINTS: [&str; 2] = ["gripper/left", "gripper/right"];
/// The finger pads' geoms, in the order of [`FINGER_JOINTS`].
pub const PAD_GEOMS: [&str; 2] = ["gripper/left_pad", "gripper/right_pad"];
/// The hand's body (its origin is the pinch point).
pub const HAND_BODY: &str = "gripper/hand";

impl Model {
    /// The model of `scene`, with the hand where the scene's arm starts, its fingers at the
    /// scene's start openness.
    pub fn of(scene: &Scene) -> Model {
        let mut xml = String::with_capacity(16 * 1024);
        let mut motions = Vec::with_capacity(scene.objects().len());
        let name = escape(scene.name());
        let table = scene.table();
        let top = table.top;
        // Elliptic friction cones with a high impedance ratio: the combination MuJoCo's
        // documentation recommends against slip in grasps.
        let _ = write!(
            xml,
            "<mujoco model=\"{name}\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n  \
             <option timestep=\"{PHYSICS_STEP}\" integrator=\"implicitfast\" cone=\"elliptic\" \
             impratio=\"10\"/>\n  <default><geom condim=\"4\" solref=\"0.004 1\"/></default>\n  \
             <worldbody>\n    <light pos=\"0.6 0 2\" dir=\"0 0 -1\"/>\n"
        );
        let _ = writeln!(
            xml,
            "    <geom name=\"world/floor\" type=\"plane\" size=\"5 5 0.1\" pos=\"0 0 {}\"/>",
            top - FLOOR_BELOW
        );
        let (hx, hy) = ((table.max[0] - table.min[0]) / 2.0, (table.max[1] - table.min[1]) / 2.0);
        let _ = writeln!(
            xml,
            "    <geom name=\"world/table\" type=\"box\" size=\"{hx} {hy} 0.02\" pos=\"{} {} {}\" \
             friction=\"{TABLE_FRICTION} 0.005 0.0001\" rgba=\"0.8 0.7 0.55 1\"/>",
            table.min[0] + hx,
            table.min[1] + hy,
            top - 0.02
        );
        let mut excludes = String::new();
        for o in scene.objects() {
            let name = escape(o.name());
            let p = o.position();
            let friction = format!("{} 0.01 0.0001", o.friction());
            let motion = match (o.kind(), *o.shape()) {
                (Kind::Stove | Kind::Wall, shape) => {
                    let _ = writeln!(
                        xml,
                        "    <geom name=\"{name}\" {} pos=\"{} {} {}\" friction=\"{friction}\" \
                         rgba=\"{}\"/>",
                        solid(&shape),
                        p.x,
                        p.y,
                        p.z + shape.height() / 2.0,
                        colour(o.kind())
                    );
                    Motion::Static
                }
                (Kind::Button, Shape::Button { radius, height, travel }) => {
                    // The cap rests at its upper stop (the preload holds it there against its
                    // weight) and goes down to the lower stop, `travel` below. It does not touch
                    // the table it would sink into.
                    let _ = write!(
                        xml,
                        "    <body name=\"{name}\" pos=\"{} {} {}\">\n      <joint name=\"{name}\" \
                         type=\"slide\" axis=\"0 0 1\" range=\"{} 0\" stiffness=\"{BUTTON_STIFFNESS}\" \
                         springref=\"{BUTTON_PRELOAD}\" damping=\"2\"/>\n      <geom name=\"{name}\" \
                         type=\"cylinder\" size=\"{radius} {}\" pos=\"0 0 {}\" mass=\"{}\" \
                         friction=\"{friction}\" rgba=\"{}\"/>\n    </body>\n",
                        p.x,
                        p.y,
                        p.z,
                        -travel,
                        height / 2.0,
                        height / 2.0,
                        o.mass(),
                        colour(Kind::Button)
                    );
                    let _ = writeln!(excludes, "    <exclude body1=\"{name}\" body2=\"world\"/>");
                    Motion::Button { travel }
                }
                (kind, shape) => {
                    let _ = write!(
                        xml,
                        "    <body name=\"{name}\" pos=\"{} {} {}\">\n      <freejoint name=\"{name}\"/>\n",
                        p.x, p.y, p.z
                    );
                    free_geoms(&mut xml, &name, kind, &shape, o.mass(), &friction);
                    xml.push_str("    </body>\n");
                    Motion::Free
                }
            };
            motions.push(motion);
        }
        hand(&mut xml, scene);
        xml.push_str("  </worldbody>\n  <contact>\n");
        xml.push_str(&excludes);
        let _ = writeln!(
            xml,
            "    <exclude body1=\"gripper/left\" body2=\"gripper/right\"/>\n  </contact>\n  <actuator>"
        );
        for joint in ARM_JOINTS {
            let _ = writeln!(
                xml,
                "    <velocity name=\"{joint}\" joint=\"{joint}\" kv=\"{ARM_GAIN}\" \
                 forcerange=\"-{ARM_FORCE} {ARM_FORCE}\"/>"
            );
        }
        let fingers = scene.robot().fingers;
        for joint in FINGER_JOINTS {
            let _ = writeln!(
                xml,
                "    <position name=\"{joint}\" joint=\"{joint}\" kp=\"{FINGER_STIFFNESS}\" \
                 ctrlrange=\"0 {}\" forcerange=\"-{force} {force}\"/>",
                fingers.max_gap / 2.0,
                force = fingers.force
            );
        }
        xml.push_str("  </actuator>\n</mujoco>\n");
        Model { xml, motions }
    }

    /// The MJCF text.
    pub fn xml(&self) -> &str {
        &self.xml
    }

    /// How each scene object moves, in scene order.
    pub fn motions(&self) -> &[Motion] {
        &self.motions
    }
}

/// A static or moving solid's geom type and size.
fn solid(shape: &Shape) -> String {
    match *shape {
        Shape::Cylinder { radius, height } | Shape::Button { radius, height, .. } => {
            format!("type=\"cylinder\" size=\"{radius} {}\"", height / 2.0)
        }
        Shape::Box { size } => {
            format!("type=\"box\" size=\"{} {} {}\"", size[0] / 2.0, size[1] / 2.0, size[2] / 2.0)
        }
        Shape::Container { radius, height, .. } => {
            format!("type=\"cylinder\" size=\"{radius} {}\"", height / 2.0)
        }
    }
}

/// The geoms of a free body whose frame is the centre of its base: a container's floor, rim
/// and handle (half, four tenths and a tenth of its mass), else one solid.
fn free_geoms(xml: &mut String, name: &str, kind: Kind, shape: &Shape, mass: f64, friction: &str) {
    let rgba = colour(kind);
    let Shape::Container { radius, height, wall } = *shape else {
        let _ = writeln!(
            xml,
            "      <geom name=\"{name}\" {} pos=\"0 0 {}\" mass=\"{mass}\" friction=\"{friction}\" \
             rgba=\"{rgba}\"/>",
            solid(shape),
            shape.height() / 2.0
        );
        return;
    };
    let _ = writeln!(
        xml,
        "      <geom name=\"{name}/floor\" type=\"cylinder\" size=\"{radius} {}\" pos=\"0 0 {}\" \
         mass=\"{}\" friction=\"{friction}\" rgba=\"{rgba}\"/>",
        CONTAINER_FLOOR / 2.0,
        CONTAINER_FLOOR / 2.0,
        mass * 0.5
    );
    // Segments a little longer than the polygon's sides, so that the ring has no gaps.
    let centre = radius - wall / 2.0;
    let half_length = radius * (PI / RIM_SEGMENTS as f64).tan() * 1.05;
    let segment_mass = mass * 0.4 / RIM_SEGMENTS as f64;
    for k in 0..RIM_SEGMENTS {
        let angle = 2.0 * PI * k as f64 / RIM_SEGMENTS as f64;
        let _ = writeln!(
            xml,
            "      <geom name=\"{name}/rim{k}\" type=\"box\" size=\"{} {half_length} {}\" \
             pos=\"{} {} {}\" euler=\"0 0 {angle}\" mass=\"{segment_mass}\" \
             friction=\"{friction}\" rgba=\"{rgba}\"/>",
            wall / 2.0,
            height / 2.0,
            centre * angle.cos(),
            centre * angle.sin(),
            height / 2.0
        );
    }
    // The handle towards the robot (−x) at rim height, where `Shape::handle` says a gripper
    // takes it, reaching a little beyond that point.
    let half = (HANDLE_REACH + HANDLE_OVERHANG + wall) / 2.0;
    let _ = writeln!(
        xml,
        "      <geom name=\"{name}/handle\" type=\"box\" size=\"{half} {HANDLE_HALF_WIDTH} \
         {HANDLE_HALF_THICKNESS}\" pos=\"{} 0 {height}\" mass=\"{}\" friction=\"{friction}\" \
         rgba=\"{rgba}\"/>",
        -(radius - wall + half),
        mass * 0.1
    );
}

/// The hand at the scene arm's start: three slide joints (x, y, z), the palm and two fingers.
fn hand(xml: &mut String, scene: &Scene) {
    let robot = scene.robot();
    let [x, y, z] = robot.start;
    let f = robot.fingers;
    let half_gap = f.gap_of_openness(robot.openness) / 2.0;
    let (pad_half_width, pad_half_thickness) = (f.pad_width / 2.0, f.pad_thickness / 2.0);
    let palm_half_y = f.max_gap / 2.0 + 2.0 * pad_half_thickness;
    let pad_half_height = (f.pad_below + f.pad_above) / 2.0;
    let pad_z = (f.pad_above - f.pad_below) / 2.0;
    let _ = write!(
        xml,
        "    <body name=\"{HAND_BODY}\" pos=\"{x} {y} {z}\" gravcomp=\"1\">\n      \
         <joint name=\"gripper/x\" type=\"slide\" axis=\"1 0 0\"/>\n      \
         <joint name=\"gripper/y\" type=\"slide\" axis=\"0 1 0\"/>\n      \
         <joint name=\"gripper/z\" type=\"slide\" axis=\"0 0 1\"/>\n      \
         <geom name=\"gripper/palm\" type=\"box\" size=\"{pad_half_width} {palm_half_y} \
         {PALM_HALF_THICKNESS}\" pos=\"0 0 {}\" mass=\"{HAND_MASS}\" rgba=\"0.3 0.3 0.35 1\"/>\n",
        f.pad_above + PALM_HALF_THICKNESS
    );
    for (joint, pad, sign) in
        [(FINGER_JOINTS[0], PAD_GEOMS[0], 1.0), (FINGER_JOINTS[1], PAD_GEOMS[1], -1.0)]
    {
        let _ = write!(
            xml,
            "      <body name=\"{joint}\" gravcomp=\"1\">\n        <joint name=\"{joint}\" \
             type=\"slide\" axis=\"0 {sign} 0\" range=\"0 {}\" damping=\"{FINGER_DAMPING}\" \
             ref=\"{half_gap}\"/>\n        <geom name=\"{pad}\" type=\"box\" size=\"{pad_half_width} \
             {pad_half_thickness} {pad_half_height}\" pos=\"0 {} {pad_z}\" mass=\"{FINGER_MASS}\" \
             friction=\"{PAD_FRICTION} 0.02 0.0001\" rgba=\"0.15 0.15 0.15 1\"/>\n      </body>\n",
            f.max_gap / 2.0,
            sign * (pad_half_thickness + half_gap)
        );
    }
    xml.push_str("    </body>\n");
}

fn colour(kind: Kind) -> &'static str {
    match kind {
        Kind::Food => "0.85 0.6 0.25 1",
        Kind::Container => "0.6 0.6 0.65 1",
        Kind::Stove => "0.2 0.2 0.2 1",
        Kind::Button => "0.8 0.1 0.1 1",
        Kind::Wall => "0.5 0.45 0.4 1",
        Kind::Block => "0.2 0.4 0.8 1",
    }
}

/// `text` safe inside an XML attribute.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('"', "&quot;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    fn scenes() -> Vec<Scene> {
        crate::test_scenes::shipped_and_generated()
    }

    /// The `mass="…"` values of the geoms of body `name`, up to its end.
    fn body_masses(xml: &str, name: &str) -> Vec<f64> {
        let start = xml.find(&format!("<body name=\"{name}\"")).unwrap();
        let end = start + xml[start..].find("</body>").unwrap();
        xml[start..end]
            .split("mass=\"")
            .skip(1)
            .map(|rest| rest[..rest.find('"').unwrap()].parse().unwrap())
            .collect()
    }

    #[test]
    fn every_free_object_is_a_body_of_the_scene_mass_and_every_fixed_one_a_static_geom() {
        for scene in scenes() {
            let model = Model::of(&scene);
            for (o, motion) in scene.objects().iter().zip(model.motions()) {
                let is_body = model.xml().contains(&format!("<body name=\"{}\"", o.name()));
                match o.kind() {
                    Kind::Stove | Kind::Wall => assert_eq!(*motion, Motion::Static),
                    Kind::Button => assert!(matches!(motion, Motion::Button { .. })),
                    _ => assert_eq!(*motion, Motion::Free, "{}", o.name()),
                }
                assert_eq!(is_body, *motion != Motion::Static, "{}: {}", scene.name(), o.name());
                if is_body {
                    let total: f64 = body_masses(model.xml(), o.name()).iter().sum();
                    assert!(
                        (total - o.mass()).abs() < 1e-9,
                        "{}: {total} vs {}",
                        o.name(),
                        o.mass()
                    );
                }
            }
        }
    }

    #[test]
    fn a_container_has_a_floor_a_closed_rim_and_a_handle_where_the_scene_says() {
        let scene = &scenes()[0];
        let xml = Model::of(scene).xml().to_owned();
        let pan = scene.objects().iter().find(|o| o.name() == "pan").unwrap();
        assert!(xml.contains("name=\"pan/floor\""));
        assert_eq!(xml.matches("name=\"pan/rim").count(), RIM_SEGMENTS);
        // The handle's centre lies towards the robot, past the rim; the grasp point of
        // `Shape::handle` is on it.
        let Shape::Container { radius, wall, height } = *pan.shape() else { panic!() };
        let half = (HANDLE_REACH + HANDLE_OVERHANG + wall) / 2.0;
        let handle = pan.shape().handle().unwrap();
        let centre = -(radius - wall + half);
        assert!((handle.x - centre).abs() <= half && handle.z == height);
        // Adjacent rim segments overlap: 16 segments of this length cover the circumference.
        let length = 2.0 * radius * (PI / RIM_SEGMENTS as f64).tan() * 1.05;
        assert!(length * RIM_SEGMENTS as f64 > 2.0 * PI * (radius - wall / 2.0));
    }

    #[test]
    fn scene_masses_and_friction_reach_the_model() {
        let yaml = "name: t\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\nobjects:\n  \
            - { name: cake, kind: food, shape: { cylinder: { radius: 0.03, height: 0.04 } }, at: [0.6, 0.0], mass: 0.25, friction: 0.7 }\n  \
            - { name: bun, kind: food, shape: { cylinder: { radius: 0.03, height: 0.04 } }, at: [0.6, 0.2] }\n";
        let scene = Scene::from_yaml_str(yaml, "inline").unwrap();
        let xml = Model::of(&scene).xml().to_owned();
        assert_eq!(body_masses(&xml, "cake"), [0.25]);
        assert!(xml.contains("friction=\"0.7 0.01 0.0001\""));
        assert_eq!(body_masses(&xml, "bun"), [Kind::Food.default_mass()]);
        let bad = yaml.replace("mass: 0.25", "mass: -1");
        let error = Scene::from_yaml_str(&bad, "inline").unwrap_err().to_string();
        assert!(error.contains("`mass` must be positive") && error.contains("cake"), "{error}");
    }

    #[test]
    fn the_scene_fingers_shape_the_hand_and_a_bad_one_is_refused_at_its_line() {
        let yaml = "name: t\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\nrobot:\n  \
            fingers: { max_gap: 0.09, pad_width: 0.03, force: 20 }\nobjects: []\n";
        let scene = Scene::from_yaml_str(yaml, "inline").unwrap();
        let f = scene.robot().fingers;
        assert_eq!(
            (f.max_gap, f.pad_below),
            (0.09, 0.015),
            "the keys left out keep their defaults"
        );
        let xml = Model::of(&scene).xml().to_owned();
        assert!(xml.contains("ctrlrange=\"0 0.045\" forcerange=\"-20 20\""), "{xml}");
        assert!(xml.contains("name=\"gripper/left_pad\" type=\"box\" size=\"0.015 "), "{xml}");
        let bad = yaml.replace("max_gap: 0.09", "max_gap: 0");
        let error = Scene::from_yaml_str(&bad, "inline").unwrap_err().to_string();
        assert!(error.contains("robot.fingers.max_gap must be positive"), "{error}");
        assert!(error.contains("inline:4:"), "at the fingers' line: {error}");
    }
}
