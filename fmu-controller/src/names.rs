//! Fixed names and orders shared with the plant (`fmu_plant::names` uses the same orders).

/// Lumbar levels (vertebra nodes) controlled, top to bottom; index 0 = L1.
pub const LEVEL_NAMES: [&str; 5] = ["L1", "L2", "L3", "L4", "L5"];

/// Number of controlled levels.
pub const N_LEVELS: usize = 5;

/// Number of muscles (one left and one right per level).
pub const N_MUSCLES: usize = 10;

/// Muscles in port order: index `2 * level + side`, side 0 = left (origin at Z = -D), 1 = right (Z = +D).
pub const MUSCLE_NAMES: [&str; 10] = [
    "L1_left", "L1_right", "L2_left", "L2_right", "L3_left", "L3_right", "L4_left", "L4_right",
    "L5_left", "L5_right",
];

/// Target lateral coordinates Z of L1..L5 (mm): the paper's Table 2, the posture to maintain.
pub const TABLE2_TARGET_Z_MM: [f64; 5] = [10.0, 6.2, 3.0, 1.7, 0.4];

/// Which side of the spine a muscle's pelvic origin lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// Origin at (X = 0, Z = −D): pulling moves the node toward −Z.
    Left,
    /// Origin at (X = 0, Z = +D): pulling moves the node toward +Z.
    Right,
}

impl Side {
    /// Side of muscle `muscle` (index into [`MUSCLE_NAMES`]).
    pub fn of_muscle(muscle: usize) -> Side {
        if muscle % 2 == 1 {
            Side::Right
        } else {
            Side::Left
        }
    }

    /// The sign of the Jacobian j = ∂Z/∂α of Eq. 6 for a muscle on this side: +1 for right, −1 for left.
    ///
    /// Geometry: the muscle of node L_i pulls the node toward its origin (0, ±D). With |Z_i| ≤ 10 mm < D
    /// (D = 25..75 mm), the lateral component of that pull, F·(±D − Z_i)/length, has the sign of ±D, so
    /// more activation of the right muscle moves the node toward +Z (∂Z/∂α > 0), the left one toward −Z.
    pub fn jacobian_sign(self) -> f64 {
        match self {
            Side::Left => -1.0,
            Side::Right => 1.0,
        }
    }
}

/// Level (0 = L1) of muscle `muscle` (index into [`MUSCLE_NAMES`]).
pub fn level_of_muscle(muscle: usize) -> usize {
    muscle / 2
}

/// Index into [`MUSCLE_NAMES`] of the muscle at `level` (0 = L1) on `side`.
pub fn muscle_index(level: usize, side: Side) -> usize {
    2 * level + usize::from(side == Side::Right)
}
