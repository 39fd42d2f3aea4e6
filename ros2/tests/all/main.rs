//! The ros2 crate's tests, one binary: CDR against an independent peer, and hostile bytes.

mod cdr_peer;
mod hostile;
mod samples;
