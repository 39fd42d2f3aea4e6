//! `planner learn --demos BAG.mcap`: a rosbag2 file in MCAP storage (`ros2 bag record -s mcap`)
//! read as a demonstration through robot.yaml's topic map (`--robot-config`, else the
//! defaults); any other file goes to the demonstration readers of `skills`.

use std::path::Path;

use skills::Demonstration;

use crate::exit::Failure;

/// The demonstration in `path`: a rosbag2 MCAP (whose effect label `effect` must give), or a
/// `planner demo` MCAP or CSV file. A bad bag or robot.yaml exits 31.
pub fn read_demo(
    path: &Path,
    effect: Option<&str>,
    robot_config: Option<&Path>,
) -> Result<Demonstration, Failure> {
    let mut head = [0u8; 25];
    let read = std::fs::File::open(path).and_then(|mut f| std::io::Read::read(&mut f, &mut head));
    if !read.is_ok_and(|n| planner_ros2::is_rosbag(&head[..n])) {
        return Ok(super::learn::read_demo(path, effect)?);
    }
    let Some(effect) = effect else {
        return Err(Failure::config(format!(
            "{} is a ROS 2 bag, which carries no effect label: give it with --effect",
            path.display()
        )));
    };
    let config = match robot_config {
        Some(file) => {
            planner_ros2::RobotConfig::from_file(file)
                .map_err(|e| Failure::input(miette::Report::from_err(e)))?
                .config
        }
        None => planner_ros2::RobotConfig::default(),
    };
    planner_ros2::read_bag(path, &config, effect)
        .map_err(|e| Failure::input(miette::Report::from_err(e)))
}
