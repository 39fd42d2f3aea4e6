//! The one reader of demonstration files, for `planner learn --demos` and for the `demos/`
//! folders of `skills.yaml` bindings alike: a file is a CSV table, a project MCAP (as
//! `planner demo` writes it) or a rosbag2 MCAP recording (`ros2 bag record -s mcap`), told by
//! its content, never its name. Bags are decoded by a [`BagReader`] the caller gives (the ROS 2
//! crate's, through `robot.yaml`'s topics), since the executor knows no ROS message.

use std::io::Read;
use std::path::Path;
use std::sync::Arc;

use skills::Demonstration;

use crate::error::{Error, Result};

/// What a demonstration file holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DemoFormat {
    /// A CSV table (`t, ee_x, ee_y, ee_z, openness, ...`).
    Csv,
    /// An MCAP file of the project's demonstration channels.
    Mcap,
    /// An MCAP file of rosbag2 (its header's profile is `ros2`).
    Rosbag2,
}

/// MCAP's magic bytes, which open every MCAP file.
const MCAP_MAGIC: &[u8] = b"\x89MCAP0\r\n";

impl DemoFormat {
    /// The format of a file that starts with `head` (its first 32 bytes or fewer): MCAP by its
    /// magic, a bag by the profile of its header record (opcode 1, then the record's length,
    /// then the profile as a length-prefixed string); anything else is read as CSV, whose
    /// reader says what it expected.
    pub fn of_bytes(head: &[u8]) -> Self {
        if !head.starts_with(MCAP_MAGIC) {
            return Self::Csv;
        }
        let profile_length = head.get(17..21).map(|n| u32::from_le_bytes([n[0], n[1], n[2], n[3]]));
        if head.get(8) == Some(&0x01)
            && profile_length == Some(4)
            && head.get(21..25) == Some(b"ros2")
        {
            Self::Rosbag2
        } else {
            Self::Mcap
        }
    }

    /// The format of the file at `path`.
    pub fn of_file(path: &Path) -> Result<Self> {
        let read = |source| Error::Read { path: path.to_path_buf(), source };
        let mut head = Vec::with_capacity(32);
        std::fs::File::open(path).map_err(read)?.take(32).read_to_end(&mut head).map_err(read)?;
        Ok(Self::of_bytes(&head))
    }
}

/// Decodes a rosbag2 recording into a demonstration of `effect` (a bag records no effect
/// label).
pub trait BagReader: std::fmt::Debug + Send + Sync {
    /// The demonstration in the bag at `path`; the error names the bag and what is wrong.
    fn read_bag(
        &self,
        path: &Path,
        effect: &str,
    ) -> std::result::Result<Demonstration, Box<dyn std::error::Error + Send + Sync>>;
}

/// Reads demonstration files of every format; without a [`BagReader`] a bag is refused,
/// saying so.
#[derive(Debug, Clone, Default)]
pub struct DemoReader {
    bags: Option<Arc<dyn BagReader>>,
}

impl DemoReader {
    /// A reader that decodes bags with `bags`.
    pub fn with_bags(bags: Arc<dyn BagReader>) -> Self {
        Self { bags: Some(bags) }
    }

    /// The demonstration in `path`. `effect` labels a file that carries no label of its own (a
    /// CSV file without `# effect:`, a bag); `skill` names the skill in errors.
    pub fn read(&self, skill: &str, path: &Path, effect: Option<&str>) -> Result<Demonstration> {
        match DemoFormat::of_file(path)? {
            DemoFormat::Csv => {
                Demonstration::read_csv(path, effect).map_err(|e| Error::skill(skill, e))
            }
            DemoFormat::Mcap => Demonstration::read_mcap(path).map_err(|e| Error::skill(skill, e)),
            DemoFormat::Rosbag2 => {
                let bag = |why: String| Error::Bag { path: path.to_path_buf(), why };
                let Some(effect) = effect else {
                    return Err(bag("a ROS 2 bag carries no effect label".into()));
                };
                let Some(reader) = &self.bags else {
                    return Err(bag("this planner reads no ROS 2 bags".into()));
                };
                reader
                    .read_bag(path, effect)
                    .map_err(|source| Error::BagRead { path: path.to_path_buf(), source })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_are_told_by_content() {
        assert_eq!(DemoFormat::of_bytes(b"t,ee_x,ee_y,ee_z,openness\n"), DemoFormat::Csv);
        assert_eq!(DemoFormat::of_bytes(b""), DemoFormat::Csv);
        let mut header = MCAP_MAGIC.to_vec();
        header.push(0x01);
        header.extend_from_slice(&12u64.to_le_bytes());
        let mut bag = header.clone();
        bag.extend_from_slice(&4u32.to_le_bytes());
        bag.extend_from_slice(b"ros2");
        assert_eq!(DemoFormat::of_bytes(&bag), DemoFormat::Rosbag2);
        let mut project = header;
        project.extend_from_slice(&0u32.to_le_bytes());
        assert_eq!(DemoFormat::of_bytes(&project), DemoFormat::Mcap);
    }

    #[test]
    fn the_shipped_demos_are_project_mcap() {
        let demo = Path::new("../domains/kitchen/demos/press/press-0.mcap");
        assert_eq!(DemoFormat::of_file(demo).unwrap(), DemoFormat::Mcap);
    }
}
