//! The run's channels and their MCAP recording, JSON-encoded with a JSON Schema per channel:
//!
//! | topic | schema | what |
//! |---|---|---|
//! | `/tf` | `foxglove.FrameTransforms` | `world` → `gripper` and → each object, 20 Hz |
//! | `/scene` | `foxglove.SceneUpdate` | table, stoves, pan, dish, croissant, button (coloured by state), the end-effector's path per action, perturbation arrows |
//! | `/log` | `foxglove.Log` | the executor's events |
//! | `/is2l/facts` | `is2l.Facts` | observed ground facts, on change |
//! | `/is2l/plan` | `is2l.Plan` | the initial plan and every replan with its cause |
//! | `/is2l/movement` | `is2l.Movement` | each commanded movement: network, fallback |
//! | `/is2l/perturbation` | `is2l.Perturbation` | each perturbation applied |
//! | `/is2l/action` | `is2l.Action` | how each plan step ended |
//! | `/is2l/report` | `is2l.RunReport` | the final report |
//!
//! Attachments: the problem and the domain as `problem.pddl`/`domain.pddl` (`text/x-pddl`) or
//! `problem.yaml`/`domain.yaml` (`application/yaml`) by their real format (the domain left out
//! when the problem file holds it), `plan.txt` (the initial plan in IPC format with its real
//! cost) and `report.json`.

pub(crate) mod channels;
mod recorder;
pub(crate) mod schemas;

pub(crate) use channels::{ACTION_COLOURS, object_colour};
pub use channels::{ChannelDef, ChannelSink, RunChannels, run_channels};
pub use recorder::RunRecorder;
