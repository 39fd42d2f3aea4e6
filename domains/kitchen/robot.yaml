# The kitchen's robot on ROS 2 (`planner run heat_croissant.pddl --robot ros2`): which topics carry
# the world, and the bounds the robot is held to. Every value here is the default; a robot whose
# drivers publish elsewhere changes only what differs, down to one key: `end_effector: {topic:
# /tool0/pose}` keeps the PoseStamped type. `planner sim serve scene.yaml` serves the
# simulated kitchen on these same topics. Schema: `planner schema robot` (docs/schema/).
domain_id: 0                 # ROS_DOMAIN_ID
base_frame: base_link        # poses are placed in this frame through /tf and /tf_static; twists are in it
max_pose_age: 0.1            # s by the stamps: an older object pose stops the arm
lost_timeout: 1.0            # s of wall time without an end-effector pose: the publisher is lost
connect_timeout: 30.0        # s of wall time for every topic's first message
# Objects without an entry under `objects` publish geometry_msgs/msg/PoseStamped on /<object>/pose,
# as motion-capture drivers do; `poses: tf2_msgs/msg/TFMessage` reads them all from /tf instead.
poses: geometry_msgs/msg/PoseStamped
objects: {}
  # croissant: {type: tf2_msgs/msg/TFMessage, topic: /tf, child_frame_id: croissant}
end_effector:
  type: geometry_msgs/msg/PoseStamped
  topic: /end_effector/pose
gripper:
  state_topic: /joint_states # sensor_msgs/msg/JointState
  joint: gripper_joint
  closed: 0.0                # joint position at openness 0
  open: 0.04                 # joint position at openness 100
  command:
    type: std_msgs/msg/Float64   # or control_msgs/msg/GripperCommand (with max_effort)
    topic: /gripper/command
# Attributes come ROSPlan style, one topic per attribute of the scene: std_msgs/msg/Bool for
# `lit` and `pressed` (/stove4/lit, /button/pressed), std_msgs/msg/String for `temperature`
# (/croissant/temperature); the run waits for each. Other topics go here, by object and
# attribute; `none` for one nothing publishes (not read, not waited for; perception sees it
# absent: the kitchen's predicates never read `pressed`).
attributes: {}
  # croissant: {temperature: /kitchen/croissant_temperature}
  # button: {pressed: none}
twist_topic: /servo_node/delta_twist_cmds   # geometry_msgs/msg/TwistStamped, MoveIt Servo's default
# held: /gripper/held        # std_msgs/msg/String naming the object held (empty: none); unset: geometry decides
# QoS per topic, each key the default when left out. Readers default to best_effort, volatile,
# depth 10 (they match reliable and best-effort writers); /tf_static's reader to reliable,
# transient_local, depth 100 (as tf2 listens to static broadcasters); writers to reliable,
# volatile, depth 10. robot.tf.yaml is an arm publishing through TF and best-effort motion capture.
qos: {}
  # /croissant/pose: {reliability: best_effort, durability: volatile, depth: 5}
