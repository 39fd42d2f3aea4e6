//! The rules of the world, one per file, each applied by [`crate::World::step`] in a fixed order.

pub(crate) mod grasp;
pub(crate) mod heat;
pub(crate) mod press;
pub(crate) mod push;
pub(crate) mod reach;
pub(crate) mod release;
