//! The spine plant: corotational beam-column finite elements of the lumbar spine with Hill muscles.

pub mod statics;
