//! The ros2 crate's tests, one binary: CDR against an independent peer, hostile bytes, and
//! (with the `dds` feature) the DDS transport on loopback.

#[path = "../../../tests/support/environment.rs"]
mod environment;

mod cdr_peer;
#[cfg(feature = "dds")]
mod connecting;
#[cfg(feature = "dds")]
mod dds_loopback;
mod hostile;
#[cfg(feature = "dds")]
mod robot_through_tf;
mod samples;
mod world_description;
