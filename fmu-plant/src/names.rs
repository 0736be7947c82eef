//! Fixed orders of nodes, muscles and segments used at every interface of the plant.
//!
//! Level index 0 is L1 (the top vertebra), 4 is L5. Muscle index is `2 * level + side`,
//! side 0 = left (origin at Z = -D), side 1 = right (origin at Z = +D). Segment index 0 is the top
//! segment `L1-L2`, 4 is `L5-S1`.

/// Vertebra node names, index 0 = L1 (top) ... 4 = L5.
pub const NODE_NAMES: [&str; 5] = ["L1", "L2", "L3", "L4", "L5"];

/// Muscle names, index `2 * level + side` (side 0 = left at Z = -D, 1 = right at Z = +D).
pub const MUSCLE_NAMES: [&str; 10] = [
    "L1_left", "L1_right", "L2_left", "L2_right", "L3_left", "L3_right", "L4_left", "L4_right",
    "L5_left", "L5_right",
];

/// Segment names, index 0 = `L1-L2` (top) ... 4 = `L5-S1` (bottom).
pub const SEGMENT_NAMES: [&str; 5] = ["L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"];

/// Number of vertebra levels (L1..L5).
pub const N_LEVELS: usize = 5;

/// Number of muscles (one pair per level).
pub const N_MUSCLES: usize = 10;

/// Number of segments (L1-L2 ... L5-S1).
pub const N_SEGMENTS: usize = 5;

/// The level (0 = L1) a muscle inserts on.
pub const fn muscle_level(muscle: usize) -> usize {
    muscle / 2
}

/// The side of a muscle: 0 = left (origin at Z = -D), 1 = right (origin at Z = +D).
pub const fn muscle_side(muscle: usize) -> usize {
    muscle % 2
}
