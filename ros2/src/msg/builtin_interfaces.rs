//! `builtin_interfaces`: time stamps.

use serde::{Deserialize, Serialize};

use super::message;

/// `builtin_interfaces/msg/Time`: seconds and nanoseconds since the clock's epoch.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds within the second, 0 … 999 999 999.
    pub nanosec: u32,
}
message!("builtin_interfaces", Time);

impl Time {
    /// The stamp of `seconds` (rounded down to the nanosecond; times beyond `i32` seconds
    /// saturate, NaN is 0). Negative times count back whole seconds, as ROS 2 does: −1.5 s is
    /// −2 s plus 0.5 s.
    ///
    /// ```
    /// use planner_ros2::msg::builtin_interfaces::Time;
    ///
    /// assert_eq!(Time::from_seconds(2.25), Time { sec: 2, nanosec: 250_000_000 });
    /// assert_eq!(Time::from_seconds(-1.5), Time { sec: -2, nanosec: 500_000_000 });
    /// assert_eq!(Time::from_seconds(f64::NAN), Time::default());
    /// assert_eq!(Time::from_seconds(1e12).sec, i32::MAX);
    /// assert!((Time { sec: -2, nanosec: 500_000_000 }.seconds() + 1.5).abs() < 1e-12);
    /// ```
    pub fn from_seconds(seconds: f64) -> Self {
        let whole = seconds.floor();
        let sec = whole.clamp(f64::from(i32::MIN), f64::from(i32::MAX));
        let nanosec = ((seconds - whole) * 1e9).clamp(0.0, 999_999_999.0);
        // Both are clamped into their type's range first, so the casts are exact conversions.
        Self { sec: sec as i32, nanosec: nanosec as u32 }
    }

    /// The stamp in seconds.
    pub fn seconds(&self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }
}
