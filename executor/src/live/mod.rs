//! The live view of a run (`planner run --live`): a Foxglove WebSocket server publishing the
//! run's channels, the same topics, schemas and messages as its MCAP recording (the table in
//! `record/mod.rs`), while it runs. Open Foxglove, "Open connection", Foxglove WebSocket,
//! `ws://127.0.0.1:8765`; `docs/foxglove/layout.json` arranges the panels.
//!
//! Implemented here over `tungstenite` rather than with the `foxglove` crate: the crate's
//! server brings an async runtime and protobuf code to a binary whose messages are already
//! JSON with JSON Schemas, and the protocol a viewer of a run needs is four messages.

mod protocol;
mod server;

pub use server::{DEFAULT_ADDR, LivePublisher, LiveServer, LiveStats};
