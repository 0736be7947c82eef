//! Tiny 2D vector helpers on `[X, Z]` arrays (mm or N), for the closed-form statics.

/// A 2D vector `[X, Z]`.
pub type Vec2 = [f64; 2];

/// a − b.
pub fn sub(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] - b[0], a[1] - b[1]]
}

/// a · b.
pub fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// a_X b_Z − a_Z b_X: the moment of force b at arm a, positive from +X toward +Z.
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Euclidean length.
pub fn norm(a: Vec2) -> f64 {
    a[0].hypot(a[1])
}
