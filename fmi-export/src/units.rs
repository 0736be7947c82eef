//! Units of the modelDescription `<UnitDefinitions>`: a name and its SI base-unit exponents with a factor,
//! so that `value_SI = factor * value + offset`. The units of the project's mm-N-s system are here.

/// One unit: name plus SI base-unit exponents (kg, m, s, A, K, mol, cd, rad) and factor/offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// The name used in `unit="..."`.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i8,
    /// Exponent of m.
    pub m: i8,
    /// Exponent of s.
    pub s: i8,
    /// Exponent of A.
    pub a: i8,
    /// Exponent of K.
    pub k: i8,
    /// Exponent of mol.
    pub mol: i8,
    /// Exponent of cd.
    pub cd: i8,
    /// Exponent of rad.
    pub rad: i8,
    /// value in SI = factor · value + offset.
    pub factor: f64,
    /// value in SI = factor · value + offset.
    pub offset: f64,
}

impl Unit {
    /// A unit with the given exponents of (kg, m, s, rad) and factor; A, K, mol, cd are zero.
    pub const fn mechanical(
        name: &'static str,
        kg: i8,
        m: i8,
        s: i8,
        rad: i8,
        factor: f64,
    ) -> Unit {
        Unit {
            name,
            kg,
            m,
            s,
            a: 0,
            k: 0,
            mol: 0,
            cd: 0,
            rad,
            factor,
            offset: 0.0,
        }
    }
}

/// Dimensionless (e.g. a muscle activation, a ratio).
pub const ONE: Unit = Unit::mechanical("1", 0, 0, 0, 0, 1.0);
/// Millimetre, 0.001 m.
pub const MM: Unit = Unit::mechanical("mm", 0, 1, 0, 0, 1e-3);
/// Square millimetre, 1e-6 m².
pub const MM2: Unit = Unit::mechanical("mm2", 0, 2, 0, 0, 1e-6);
/// Newton, kg·m/s².
pub const N: Unit = Unit::mechanical("N", 1, 1, -2, 0, 1.0);
/// Newton-millimetre (moment), 0.001 N·m.
pub const N_MM: Unit = Unit::mechanical("N.mm", 1, 2, -2, 0, 1e-3);
/// Newton-square-millimetre (bending stiffness EI), 1e-6 N·m².
pub const N_MM2: Unit = Unit::mechanical("N.mm2", 1, 3, -2, 0, 1e-6);
/// Newton per millimetre (stiffness), 1000 N/m.
pub const N_PER_MM: Unit = Unit::mechanical("N/mm", 1, 0, -2, 0, 1e3);
/// Newton-second per millimetre (viscous damping), 1000 N·s/m.
pub const N_S_PER_MM: Unit = Unit::mechanical("N.s/mm", 1, 0, -1, 0, 1e3);
/// Second.
pub const S: Unit = Unit::mechanical("s", 0, 0, 1, 0, 1.0);
/// Per second (e.g. a Rayleigh mass-proportional coefficient).
pub const PER_S: Unit = Unit::mechanical("1/s", 0, 0, -1, 0, 1.0);
/// Radian.
pub const RAD: Unit = Unit::mechanical("rad", 0, 0, 0, 1, 1.0);
/// Degree, π/180 rad.
pub const DEG: Unit = Unit::mechanical("deg", 0, 0, 0, 1, std::f64::consts::PI / 180.0);
/// Millimetre per second, 0.001 m/s.
pub const MM_PER_S: Unit = Unit::mechanical("mm/s", 0, 1, -1, 0, 1e-3);
/// Radian per second.
pub const RAD_PER_S: Unit = Unit::mechanical("rad/s", 0, 0, -1, 1, 1.0);
/// Tonne (the mass unit of the mm-N-s system, N·s²/mm), 1000 kg.
pub const TONNE: Unit = Unit::mechanical("t", 1, 0, 0, 0, 1e3);
/// Tonne per cubic millimetre (density in the mm-N-s system), 1e12 kg/m³.
pub const TONNE_PER_MM3: Unit = Unit::mechanical("t/mm3", 1, -3, 0, 0, 1e12);
/// Tonne-square-millimetre (rotary inertia in the mm-N-s system), 1e-3 kg·m².
pub const TONNE_MM2: Unit = Unit::mechanical("t.mm2", 1, 2, 0, 0, 1e-3);
/// Megapascal = N/mm², 1e6 Pa.
pub const MPA: Unit = Unit::mechanical("MPa", 1, -1, -2, 0, 1e6);
