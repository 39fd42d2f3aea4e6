//! Test helpers: the library's seeded synthetic demonstrations, re-exported.
#![allow(dead_code, unused_imports)]

pub use skills::evaluation::rmse_to_polyline;
pub use skills::synthetic::*;
