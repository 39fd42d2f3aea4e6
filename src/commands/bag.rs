//! ROS 2 bags as demonstrations: a rosbag2 file in MCAP storage (`ros2 bag record -s mcap`),
//! among `planner learn --demos` files or in a domain folder's `demos/<skill>/`, is decoded
//! through robot.yaml's topic map (`--robot-config`, else the domain folder's robot.yaml, else
//! the defaults). The executor's one demonstration reader tells a bag by its content and hands
//! it here.

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use executor::demo_reader::{BagReader, DemoReader};
use skills::Demonstration;

/// The bag reader of `robot.yaml` at `robot_config` (the defaults when `None`), read on the
/// first bag only: a run without bags never reads it.
#[derive(Debug)]
struct RobotBags {
    robot_config: Option<PathBuf>,
    config: OnceLock<
        Result<planner_ros2::RobotConfig, Arc<planner_ros2::robot_config::RobotConfigError>>,
    >,
}

impl BagReader for RobotBags {
    fn read_bag(
        &self,
        path: &Path,
        effect: &str,
    ) -> Result<Demonstration, Box<dyn std::error::Error + Send + Sync>> {
        let config = self.config.get_or_init(|| match &self.robot_config {
            Some(file) => {
                planner_ros2::RobotConfig::from_file(file).map(|f| f.config).map_err(Arc::new)
            }
            None => Ok(planner_ros2::RobotConfig::default()),
        });
        let config = config.as_ref().map_err(|e| Box::new(ArcError(e.clone())))?;
        Ok(planner_ros2::bag::read_bag(path, config, effect)?)
    }
}

/// A shared robot.yaml error, reported by every bag that needed the file.
#[derive(Debug)]
struct ArcError(Arc<planner_ros2::robot_config::RobotConfigError>);

impl std::fmt::Display for ArcError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for ArcError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        std::error::Error::source(&*self.0)
    }
}

/// The demonstration reader of every command: CSV, project MCAP and ROS 2 bags (through
/// `robot_config`, the defaults when `None`).
pub fn demo_reader(robot_config: Option<&Path>) -> DemoReader {
    DemoReader::with_bags(Arc::new(RobotBags {
        robot_config: robot_config.map(Path::to_path_buf),
        config: OnceLock::new(),
    }))
}

/// The demonstration reader of domain folder `folder`: its bags read through its robot.yaml.
pub fn folder_demo_reader(folder: &executor::DomainFolder) -> DemoReader {
    demo_reader(folder.robot().as_deref())
}
