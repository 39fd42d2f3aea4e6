# The kitchen's robot as a real arm's drivers publish it (`planner run heat_croissant.pddl --robot
# ros2 --robot-config robot.tf.yaml`): only what differs from the defaults (robot.yaml).
# - The end-effector comes through the arm's TF tree: base_link -> shoulder -> wrist on /tf
#   (robot_state_publisher) and wrist -> tool0 on /tf_static; the robot looks base_link <- tool0
#   up at the latest time every link has.
# - Motion capture publishes each object on /<object>/pose (the default topic), a PoseStamped in
#   its own frame `world`, best effort (the sensor-data profile); /tf_static places base_link in
#   `world`, and each pose is looked up in base_link at its stamp.
# - No button sensor: `pressed` is not published (the kitchen's predicates see a press in the
#   stove's `lit`).
base_frame: base_link
max_pose_age: 0.5            # s by the stamps: half a second of dropped best-effort samples
lost_timeout: 5.0            # s of wall time without the end-effector a period on
end_effector:
  type: tf2_msgs/msg/TFMessage
  child_frame_id: tool0      # on /tf and /tf_static, composed
attributes:
  button: {pressed: none}
# Readers default to best_effort and volatile (they match reliable and best-effort writers),
# /tf_static's to reliable and transient_local (as tf2 listens); an entry changes what it gives:
qos:
  /croissant/pose: {reliability: best_effort, durability: volatile, depth: 5}
