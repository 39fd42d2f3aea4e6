//! A TF tree as ROS 2's tf2 keeps one: every transform heard on `/tf` (dynamic, stamped, a short
//! history per link) and `/tf_static` (static, timeless), each a link `parent -> child`, and
//! lookups of `target <- source` through their common ancestor, so that a pose published in any
//! frame linked to `base_frame` (a motion-capture `world`, an arm's `tool0` at the end of
//! `base_link -> shoulder -> wrist -> tool0`) is placed in it.
//!
//! Two kinds of lookup, as tf2 has them:
//! - [`At::Latest`]: the latest time every dynamic link of the chain has (tf2's `Time(0)`), for
//!   a pose that *is* a chain of transforms (an end-effector at the end of the arm's `/tf`); the
//!   answer carries that time and the link that holds it back, for staleness to name.
//! - [`At::Stamp`]: at a pose's own stamp, interpolating each dynamic link between the samples
//!   either side (translation linearly, rotation by slerp, as tf2 does). A stamp past a link's
//!   newest sample by at most the tolerance takes the newest (transforms often come at a lower
//!   rate than motion capture); farther off it is a [`TfError::Stale`] naming the link.
//!
//! Links are checked as tf2 checks them on insertion: frames named and distinct, values finite,
//! the rotation a unit quaternion to within 0.01 of the squared norm (then normalised). A frame
//! that changes parent takes the new one (tf2 allows it). No panic on any input: a loop of
//! parents is an error, and the number of frames and samples kept is bounded.
//!
//! ```
//! use nalgebra::Vector3;
//! use planner_ros2::msg::geometry_msgs::{Quaternion, Transform, TransformStamped, Vector3 as V};
//! use planner_ros2::msg::std_msgs::Header;
//! use planner_ros2::msg::builtin_interfaces::Time;
//! use planner_ros2::tf_tree::{At, TfTree};
//!
//! let link = |parent: &str, child: &str, stamp: f64, x: f64| TransformStamped {
//!     header: Header { stamp: Time::from_seconds(stamp), frame_id: parent.into() },
//!     child_frame_id: child.into(),
//!     transform: Transform { translation: V { x, y: 0.0, z: 0.0 }, rotation: Quaternion::default() },
//! };
//! let mut tree = TfTree::default();
//! tree.insert(&link("base_link", "shoulder", 1.0, 0.1), false, "/tf")?;
//! tree.insert(&link("shoulder", "tool0", 0.0, 0.2), true, "/tf_static")?;
//! let found = tree.lookup("base_link", "tool0", At::Latest)?;
//! assert!((found.transform.translation.vector - Vector3::new(0.3, 0.0, 0.0)).norm() < 1e-12);
//! assert_eq!(found.stamp, Some(1.0));
//! // A frame nothing links is named.
//! let e = tree.lookup("base_link", "camera", At::Latest).unwrap_err();
//! assert!(e.to_string().contains("`camera`"), "{e}");
//! # Ok::<(), planner_ros2::tf_tree::TfError>(())
//! ```

use std::collections::{HashMap, VecDeque};

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};

use crate::msg::builtin_interfaces::Time;
use crate::msg::geometry_msgs::{self, Transform, TransformStamped};
use crate::msg::std_msgs::Header;

/// Seconds of history kept per dynamic link, behind its newest sample.
pub const HISTORY: f64 = 2.0;
/// The most samples kept per dynamic link (a 1 kHz publisher fills [`HISTORY`] with 2000).
pub const MAX_SAMPLES: usize = 2048;
/// The most frames a tree holds: beyond, a publisher floods `/tf` (an error, not a slow leak).
pub const MAX_FRAMES: usize = 10_000;

/// When a lookup is for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum At {
    /// The latest time every dynamic link of the chain has.
    Latest,
    /// A stamp (seconds), each dynamic link within `tolerance` seconds of it.
    Stamp {
        /// The stamp.
        stamp: f64,
        /// How far past its newest (or before its oldest) sample a link may be asked for.
        tolerance: f64,
    },
}

/// A lookup's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// `target_from_source`: a point in `source` times this is the point in `target`.
    pub transform: Isometry3<f64>,
    /// The time it is for: the latest common time for [`At::Latest`], the stamp asked for
    /// otherwise; `None` when every link of the chain is static.
    pub stamp: Option<f64>,
    /// The dynamic link whose newest sample is oldest (the one holding the chain's time back),
    /// as `(parent, child, topic)`; `None` when every link is static.
    pub oldest: Option<(String, String, String)>,
}

/// Why a transform cannot be inserted or looked up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TfError {
    /// No chain of links joins the two frames.
    #[error("no transform from `{source_frame}` to `{target}`: {why}")]
    Unlinked {
        /// The frame looked up.
        source_frame: String,
        /// The frame it was wanted in.
        target: String,
        /// Where each side's chain ends.
        why: String,
    },
    /// A dynamic link has no sample near enough the stamp asked for.
    #[error(
        "the transform `{parent}` -> `{child}` on {topic} is {age:.3} s from the stamp asked for (at most {tolerance} s accepted)"
    )]
    Stale {
        /// The link's parent frame.
        parent: String,
        /// The link's child frame.
        child: String,
        /// The topic it came from.
        topic: String,
        /// Seconds between the stamp and the nearest sample.
        age: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// Parents that lead back to a frame already passed.
    #[error("the frames on /tf form a loop through `{frame}`")]
    Loop {
        /// A frame on the loop.
        frame: String,
    },
    /// A transform tf2 would refuse too.
    #[error("the transform `{parent}` -> `{child}` on {topic}: {why}")]
    Invalid {
        /// Its parent frame.
        parent: String,
        /// Its child frame.
        child: String,
        /// The topic.
        topic: String,
        /// What is wrong.
        why: String,
    },
}

/// One link's transforms: `parent_from_child`.
#[derive(Debug, Clone)]
enum Samples {
    Static(Isometry3<f64>),
    /// Sorted by stamp, oldest first, never empty.
    Dynamic(VecDeque<(f64, Isometry3<f64>)>),
}

#[derive(Debug, Clone)]
struct Link {
    parent: String,
    topic: String,
    samples: Samples,
}

/// The tree (see the module).
#[derive(Debug, Clone, Default)]
pub struct TfTree {
    /// By child frame: each frame has at most one parent.
    links: HashMap<String, Link>,
}

impl TfTree {
    /// Adds `t` as a link `header.frame_id -> child_frame_id`, static (from `/tf_static`) or
    /// dynamic, heard on `topic` (for messages).
    pub fn insert(
        &mut self,
        t: &TransformStamped,
        is_static: bool,
        topic: &str,
    ) -> Result<(), TfError> {
        let parent = t.header.frame_id.trim_start_matches('/');
        let child = t.child_frame_id.trim_start_matches('/');
        let invalid = |why: String| TfError::Invalid {
            parent: parent.to_string(),
            child: child.to_string(),
            topic: topic.to_string(),
            why,
        };
        if parent.is_empty() || child.is_empty() {
            return Err(invalid("a frame without a name".into()));
        }
        if parent == child {
            return Err(invalid("a frame as its own parent".into()));
        }
        let (p, q) = (&t.transform.translation, &t.transform.rotation);
        let values = [p.x, p.y, p.z, q.x, q.y, q.z, q.w];
        if !values.iter().all(|v| v.is_finite()) {
            return Err(invalid(format!("values that are not finite: {values:?}")));
        }
        let quaternion = Quaternion::new(q.w, q.x, q.y, q.z);
        if (quaternion.norm_squared() - 1.0).abs() > 0.01 {
            return Err(invalid(format!(
                "a rotation that is not a unit quaternion (squared norm {:.3})",
                quaternion.norm_squared()
            )));
        }
        let transform = Isometry3::from_parts(
            Translation3::new(p.x, p.y, p.z),
            UnitQuaternion::from_quaternion(quaternion),
        );
        let stamp = t.header.stamp.seconds();
        if !self.links.contains_key(child) && self.links.len() >= MAX_FRAMES {
            return Err(invalid(format!("more than {MAX_FRAMES} frames on the TF topics")));
        }
        let fresh = |parent: &str| Link {
            parent: parent.to_string(),
            topic: topic.to_string(),
            samples: if is_static {
                Samples::Static(transform)
            } else {
                Samples::Dynamic(VecDeque::from([(stamp, transform)]))
            },
        };
        match self.links.get_mut(child) {
            Some(link) if link.parent == parent && !is_static => match &mut link.samples {
                Samples::Dynamic(samples) => {
                    add_sample(samples, stamp, transform);
                    link.topic = topic.to_string();
                }
                // A static link republished on /tf becomes dynamic, as the newest word.
                Samples::Static(_) => *link = fresh(parent),
            },
            _ => {
                self.links.insert(child.to_string(), fresh(parent));
            }
        }
        Ok(())
    }

    /// Whether `frame` is known (the parent or child of a link).
    pub fn knows(&self, frame: &str) -> bool {
        self.links.contains_key(frame) || self.links.values().any(|l| l.parent == frame)
    }

    /// `frame` and its ancestors, up to the root.
    fn chain<'a>(&'a self, frame: &'a str) -> Result<Vec<&'a str>, TfError> {
        let mut chain = vec![frame];
        let mut at = frame;
        while let Some(link) = self.links.get(at) {
            at = &link.parent;
            if chain.contains(&at) || chain.len() > self.links.len() {
                return Err(TfError::Loop { frame: at.to_string() });
            }
            chain.push(at);
        }
        Ok(chain)
    }

    /// `target_from_source` (see the module for `at`).
    pub fn lookup(&self, target: &str, source: &str, at: At) -> Result<Found, TfError> {
        let (target, source) = (target.trim_start_matches('/'), source.trim_start_matches('/'));
        let up = self.chain(source)?;
        let down = self.chain(target)?;
        let Some(common) = up.iter().position(|f| down.contains(f)) else {
            return Err(self.unlinked(source, target, &up, &down));
        };
        let ancestor = up[common];
        let down_len = down.iter().position(|f| *f == ancestor).unwrap_or(down.len());
        // The links passed: from each frame below the common ancestor to its parent.
        let links: Vec<(&str, &Link)> = up[..common]
            .iter()
            .chain(&down[..down_len])
            .filter_map(|f| self.links.get(*f).map(|l| (*f, l)))
            .collect();
        let oldest = links
            .iter()
            .filter_map(|(child, l)| match &l.samples {
                Samples::Dynamic(s) => s.back().map(|(newest, _)| (*newest, *child, *l)),
                Samples::Static(_) => None,
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let (stamp, tolerance) = match at {
            At::Latest => (oldest.map(|o| o.0), f64::INFINITY),
            At::Stamp { stamp, tolerance } => (Some(stamp), tolerance),
        };
        let parent_from = |child: &str| -> Result<Isometry3<f64>, TfError> {
            let Some(link) = self.links.get(child) else { return Ok(Isometry3::identity()) };
            match (&link.samples, stamp) {
                (Samples::Static(t), _) => Ok(*t),
                (Samples::Dynamic(samples), Some(stamp)) => sample_at(samples, stamp, tolerance)
                    .map_err(|age| TfError::Stale {
                        parent: link.parent.clone(),
                        child: child.to_string(),
                        topic: link.topic.clone(),
                        age,
                        tolerance,
                    }),
                // Unreachable: a dynamic link gives `Latest` a stamp.
                (Samples::Dynamic(samples), None) => {
                    Ok(samples.back().map_or_else(Isometry3::identity, |s| s.1))
                }
            }
        };
        let mut ancestor_from_source = Isometry3::identity();
        for child in up[..common].iter().rev() {
            ancestor_from_source *= parent_from(child)?;
        }
        let mut ancestor_from_target = Isometry3::identity();
        for child in down[..down_len].iter().rev() {
            ancestor_from_target *= parent_from(child)?;
        }
        Ok(Found {
            transform: ancestor_from_target.inverse() * ancestor_from_source,
            stamp: oldest.and(stamp),
            oldest: oldest
                .map(|(_, child, l)| (l.parent.clone(), child.to_string(), l.topic.clone())),
        })
    }

    fn unlinked(&self, source: &str, target: &str, up: &[&str], down: &[&str]) -> TfError {
        let ends = |chain: &[&str]| {
            let root = chain.last().copied().unwrap_or_default();
            match chain.len() {
                1 if !self.knows(root) => format!("no TF topic has `{root}`"),
                1 => format!("`{root}` has no parent"),
                _ => format!("`{}`'s chain ends at `{root}`", chain[0]),
            }
        };
        TfError::Unlinked {
            source_frame: source.to_string(),
            target: target.to_string(),
            why: format!("{}; {}", ends(up), ends(down)),
        }
    }
}

/// The `TransformStamped` of link `parent -> child` at `stamp` (seconds): `parent_from_child`
/// as `t`, for publishers.
pub fn transform_stamped(
    parent: &str,
    child: &str,
    stamp: f64,
    t: &Isometry3<f64>,
) -> TransformStamped {
    let (p, q) = (&t.translation.vector, &t.rotation);
    TransformStamped {
        header: Header { stamp: Time::from_seconds(stamp), frame_id: parent.into() },
        child_frame_id: child.into(),
        transform: Transform {
            translation: geometry_msgs::Vector3 { x: p.x, y: p.y, z: p.z },
            rotation: geometry_msgs::Quaternion { x: q.i, y: q.j, z: q.k, w: q.w },
        },
    }
}

/// Inserts a sample in stamp order (the same stamp again replaces it), then drops what is past
/// the history or the bound.
fn add_sample(samples: &mut VecDeque<(f64, Isometry3<f64>)>, stamp: f64, t: Isometry3<f64>) {
    let at = samples.partition_point(|(s, _)| *s < stamp);
    match samples.get_mut(at) {
        Some(same) if same.0 == stamp => same.1 = t,
        _ => samples.insert(at, (stamp, t)),
    }
    let newest = samples.back().map_or(stamp, |s| s.0);
    while samples.len() > MAX_SAMPLES || samples.front().is_some_and(|s| s.0 < newest - HISTORY) {
        samples.pop_front();
    }
}

/// The transform at `stamp`: interpolated between the samples either side, else the nearest
/// one if within `tolerance`; else how far the nearest is.
fn sample_at(
    samples: &VecDeque<(f64, Isometry3<f64>)>,
    stamp: f64,
    tolerance: f64,
) -> Result<Isometry3<f64>, f64> {
    let after = samples.partition_point(|(s, _)| *s < stamp);
    let nearest = |(s, t): (f64, Isometry3<f64>)| {
        let age = (stamp - s).abs();
        if age <= tolerance { Ok(t) } else { Err(age) }
    };
    match (after.checked_sub(1).and_then(|i| samples.get(i)), samples.get(after)) {
        (Some(&(s0, t0)), Some(&(s1, t1))) => {
            let f = if s1 > s0 { (stamp - s0) / (s1 - s0) } else { 0.0 };
            let translation = t0.translation.vector.lerp(&t1.translation.vector, f);
            // Opposite rotations have no one slerp between them: the nearer sample stands.
            let rotation = t0.rotation.try_slerp(&t1.rotation, f, 1e-9).unwrap_or(if f < 0.5 {
                t0.rotation
            } else {
                t1.rotation
            });
            Ok(Isometry3::from_parts(translation.into(), rotation))
        }
        (Some(&before), None) => nearest(before),
        (None, Some(&first)) => nearest(first),
        (None, None) => Err(f64::INFINITY),
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use nalgebra::{Point3, Vector3};

    use super::*;

    fn link(parent: &str, child: &str, stamp: f64, at: [f64; 3], yaw: f64) -> TransformStamped {
        let t = Isometry3::new(Vector3::from(at), Vector3::z() * yaw);
        transform_stamped(parent, child, stamp, &t)
    }

    fn close(a: Vector3<f64>, b: [f64; 3]) -> bool {
        (a - Vector3::from(b)).norm() < 1e-9
    }

    /// `base_link -> shoulder` (dynamic, a quarter turn), `shoulder -> wrist` (dynamic),
    /// `wrist -> tool0` (static): a three-link chain like an arm's.
    fn arm() -> TfTree {
        let mut tree = TfTree::default();
        tree.insert(&link("base_link", "shoulder", 1.0, [0.0, 0.0, 0.5], FRAC_PI_2), false, "/tf")
            .unwrap();
        tree.insert(&link("shoulder", "wrist", 1.0, [0.3, 0.0, 0.0], 0.0), false, "/tf").unwrap();
        tree.insert(&link("wrist", "tool0", 0.0, [0.1, 0.0, 0.0], 0.0), true, "/tf_static")
            .unwrap();
        tree
    }

    #[test]
    fn a_chain_composes_rotations_and_translations_through_static_and_dynamic_links() {
        let found = arm().lookup("base_link", "tool0", At::Latest).unwrap();
        // The quarter turn at the shoulder sends the arm's x along the base's y.
        assert!(close(found.transform.translation.vector, [0.0, 0.4, 0.5]), "{found:?}");
        assert_eq!(found.stamp, Some(1.0));
        // The inverse lookup is the inverse transform.
        let back = arm().lookup("tool0", "base_link", At::Latest).unwrap();
        let p = back.transform * found.transform * Point3::new(0.2, -0.1, 0.3);
        assert!(close(p.coords, [0.2, -0.1, 0.3]));
    }

    #[test]
    fn a_lookup_between_two_branches_goes_through_their_common_ancestor() {
        // Motion capture in `world`, the robot's base placed in it by a static transform.
        let mut tree = arm();
        tree.insert(&link("world", "base_link", 0.0, [1.0, 0.0, 0.0], 0.0), true, "/tf_static")
            .unwrap();
        tree.insert(&link("world", "croissant", 1.0, [1.5, 0.2, 0.0], 0.0), false, "/tf").unwrap();
        let found = tree.lookup("base_link", "croissant", At::Latest).unwrap();
        assert!(close(found.transform.translation.vector, [0.5, 0.2, 0.0]), "{found:?}");
        // A point given in `world` (a PoseStamped's frame), at a stamp: static links only.
        let stamp = At::Stamp { stamp: 7.0, tolerance: 0.1 };
        let world = tree.lookup("base_link", "world", stamp).unwrap();
        assert!(close((world.transform * Point3::new(1.0, 1.0, 0.0)).coords, [0.0, 1.0, 0.0]));
        assert_eq!((world.stamp, world.oldest), (None, None));
    }

    #[test]
    fn a_stamp_between_two_samples_interpolates_and_one_past_the_tolerance_is_stale_by_name() {
        let mut tree = TfTree::default();
        tree.insert(&link("base_link", "tool0", 1.0, [0.0, 0.0, 0.0], 0.0), false, "/tf").unwrap();
        tree.insert(&link("base_link", "tool0", 2.0, [1.0, 0.0, 0.0], FRAC_PI_2), false, "/tf")
            .unwrap();
        let mid = tree.lookup("base_link", "tool0", At::Stamp { stamp: 1.5, tolerance: 0.1 });
        let mid = mid.unwrap().transform;
        assert!(close(mid.translation.vector, [0.5, 0.0, 0.0]));
        assert!((mid.rotation.angle() - FRAC_PI_2 / 2.0).abs() < 1e-9);
        // Past the newest sample: held within the tolerance, stale beyond it.
        let held = tree.lookup("base_link", "tool0", At::Stamp { stamp: 2.05, tolerance: 0.1 });
        assert!(close(held.unwrap().transform.translation.vector, [1.0, 0.0, 0.0]));
        let e = tree.lookup("base_link", "tool0", At::Stamp { stamp: 2.5, tolerance: 0.1 });
        let e = e.unwrap_err().to_string();
        assert!(e.starts_with("the transform `base_link` -> `tool0` on /tf is 0.500 s"), "{e}");
    }

    #[test]
    fn the_latest_common_time_is_the_oldest_dynamic_link_and_names_it() {
        let mut tree = arm();
        // The wrist moves on; the shoulder's publisher stopped at 1 s.
        tree.insert(&link("shoulder", "wrist", 3.0, [0.3, 0.0, 0.0], 0.0), false, "/tf").unwrap();
        let found = tree.lookup("base_link", "tool0", At::Latest).unwrap();
        assert_eq!(found.stamp, Some(1.0));
        let names = ("base_link".to_string(), "shoulder".to_string(), "/tf".to_string());
        assert_eq!(found.oldest, Some(names));
    }

    #[test]
    fn a_missing_link_is_named_by_frame() {
        let mut tree = arm();
        let e = tree.lookup("base_link", "camera", At::Latest).unwrap_err().to_string();
        assert_eq!(
            e,
            "no transform from `camera` to `base_link`: no TF topic has `camera`; `base_link` \
             has no parent"
        );
        // A chain that ends elsewhere: the robot's arm is not linked to `world`.
        tree.insert(&link("world", "table", 0.0, [0.0; 3], 0.0), true, "/tf_static").unwrap();
        let e = tree.lookup("base_link", "table", At::Latest).unwrap_err().to_string();
        assert!(e.contains("`table`'s chain ends at `world`; `base_link` has no parent"), "{e}");
        let e = tree.lookup("world", "tool0", At::Latest).unwrap_err().to_string();
        assert!(e.contains("`tool0`'s chain ends at `base_link`"), "{e}");
    }

    #[test]
    fn refused_transforms_and_loops_are_errors_not_panics() {
        let mut tree = TfTree::default();
        let mut bad = link("a", "b", 0.0, [0.0; 3], 0.0);
        bad.transform.rotation = geometry_msgs::Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 0.0 };
        let e = tree.insert(&bad, false, "/tf").unwrap_err().to_string();
        assert!(e.contains("not a unit quaternion"), "{e}");
        bad.transform.translation.x = f64::NAN;
        assert!(tree.insert(&bad, false, "/tf").is_err());
        assert!(tree.insert(&link("a", "a", 0.0, [0.0; 3], 0.0), false, "/tf").is_err());
        assert!(tree.insert(&link("", "a", 0.0, [0.0; 3], 0.0), false, "/tf").is_err());
        tree.insert(&link("a", "b", 0.0, [0.0; 3], 0.0), false, "/tf").unwrap();
        tree.insert(&link("b", "a", 0.0, [0.0; 3], 0.0), false, "/tf").unwrap();
        let e = tree.lookup("c", "a", At::Latest).unwrap_err();
        assert!(matches!(e, TfError::Loop { .. }), "{e}");
    }

    #[test]
    fn history_is_bounded_and_out_of_order_samples_are_sorted() {
        let mut tree = TfTree::default();
        for i in (0..5000).rev() {
            let stamp = f64::from(i) * 0.001;
            tree.insert(&link("p", "c", stamp, [stamp, 0.0, 0.0], 0.0), false, "/tf").unwrap();
        }
        let Samples::Dynamic(samples) = &tree.links["c"].samples else { panic!("dynamic") };
        assert!(samples.len() <= MAX_SAMPLES);
        assert!(samples.iter().zip(samples.iter().skip(1)).all(|(a, b)| a.0 < b.0));
        let at = tree.lookup("p", "c", At::Stamp { stamp: 4.5, tolerance: 0.0 }).unwrap();
        assert!(close(at.transform.translation.vector, [4.5, 0.0, 0.0]));
    }
}
