//! Quality of service per topic, as `robot.yaml`'s `qos:` sets it: reliability, durability and
//! history depth, the three a ROS 2 driver's choice decides whether a reader matches it at all.
//!
//! DDS matches a reader to a writer only if the reader asks for no more than the writer offers:
//! a `reliable` reader never hears a `best_effort` writer, a `transient_local` reader never hears
//! a `volatile` one. So the defaults ask for the least that works with what drivers publish:
//!
//! | side | default | why |
//! |---|---|---|
//! | readers | `best_effort`, `volatile`, depth 10 | match every writer: reliable ones (ROS 2's default profile) and best-effort ones (the sensor-data profile of motion capture and joint-state drivers); each sample replaces the last, so a lost one costs a period |
//! | `/tf_static` reader | `reliable`, `transient_local`, depth 100 | tf2's static listener: static broadcasters publish once, `reliable` and `transient_local`, and only such a reader gets what was sent before it joined |
//! | writers (twist, gripper) | `reliable`, `volatile`, depth 10 | ROS 2's default profile, which matches readers of either reliability (MoveIt Servo's is reliable) |
//!
//! ```
//! use planner_ros2::qos::{Durability, Qos, Reliability, Role};
//!
//! assert_eq!(Qos::default_for(Role::Reader).reliability, Reliability::BestEffort);
//! assert_eq!(Qos::default_for(Role::StaticTf).durability, Durability::TransientLocal);
//! assert_eq!(Qos::default_for(Role::Writer).depth, 10);
//! ```

use serde::Deserialize;

/// Whether lost samples are sent again.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Reliability {
    /// Acknowledged and resent: matches only reliable writers when reading.
    Reliable,
    /// Sent once: matches every writer when reading.
    BestEffort,
}

/// Whether a late-joining reader gets what was published before it matched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Durability {
    /// Only what is published after matching: matches every writer when reading.
    Volatile,
    /// The writer keeps its last `depth` samples for late joiners (`/tf_static`, latched
    /// topics): when reading, matches only transient-local writers.
    TransientLocal,
}

/// A topic's QoS, resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    /// Reliability.
    pub reliability: Reliability,
    /// Durability.
    pub durability: Durability,
    /// History: keep the last `depth` samples.
    pub depth: u32,
}

/// Which side of which topic, for the defaults.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A reader of any topic but `/tf_static`.
    Reader,
    /// The reader of `/tf_static`.
    StaticTf,
    /// A writer (the twist, the gripper command).
    Writer,
}

impl Qos {
    /// The default of `role` (the module's table).
    pub fn default_for(role: Role) -> Self {
        match role {
            Role::Reader => Self {
                reliability: Reliability::BestEffort,
                durability: Durability::Volatile,
                depth: 10,
            },
            Role::StaticTf => Self {
                reliability: Reliability::Reliable,
                durability: Durability::TransientLocal,
                depth: 100,
            },
            Role::Writer => Self {
                reliability: Reliability::Reliable,
                durability: Durability::Volatile,
                depth: 10,
            },
        }
    }

    /// This QoS with what `config` gives instead.
    pub fn with(self, config: &QosConfig) -> Self {
        Self {
            reliability: config.reliability.unwrap_or(self.reliability),
            durability: config.durability.unwrap_or(self.durability),
            depth: config.depth.unwrap_or(self.depth),
        }
    }
}

/// The largest history depth accepted: beyond, a typo that would make DDS keep that many
/// samples per topic.
pub const MAX_DEPTH: u32 = 10_000;

/// A topic's entry under `qos:`: each key the default when left out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct QosConfig {
    /// `reliable` or `best_effort` (default: `best_effort` for readers, `reliable` for
    /// `/tf_static` and for writers).
    #[serde(default)]
    pub reliability: Option<Reliability>,
    /// `volatile` or `transient_local` (default: `volatile`, `transient_local` for
    /// `/tf_static`).
    #[serde(default)]
    pub durability: Option<Durability>,
    /// History depth, 1 … 10000 samples (default 10, 100 for `/tf_static`).
    #[serde(default)]
    #[schemars(range(min = 1, max = 10000))]
    pub depth: Option<u32>,
}
