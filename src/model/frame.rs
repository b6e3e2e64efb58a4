//! The bow frame of a ship: `ξ` ahead along its heading, `η` to port
//! (`docs/simulator.md` §2, §5). The blocking rule, the encounter
//! geometry of the manoeuvring model and the follower–leader pairs of a run
//! or of observed tracks all turn a plane offset into this frame here.

/// A heading as its cosine and sine (computed once per ship and reused).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Heading {
    /// `cos ψ`.
    pub cos: f64,
    /// `sin ψ`.
    pub sin: f64,
}

impl Heading {
    /// Heading 0: along `+x`, port towards `+y`.
    pub const ALONG_X: Self = Self { cos: 1.0, sin: 0.0 };

    /// The heading `psi_rad`, radians from `+x` towards `+y`.
    pub fn from_rad(psi_rad: f64) -> Self {
        Self {
            cos: psi_rad.cos(),
            sin: psi_rad.sin(),
        }
    }

    /// The plane offset `(dx_m, dy_m)` from the bow, as `(ξ, η)` in the
    /// bow frame of a ship with this heading.
    ///
    /// ```
    /// use fairway::model::frame::Heading;
    /// // A ship heading north (+y): a point 10 m north and 3 m west of its
    /// // bow is 10 m ahead and 3 m to port.
    /// let (xi, eta) = Heading::from_rad(std::f64::consts::FRAC_PI_2).to_bow_frame(-3.0, 10.0);
    /// assert!((xi - 10.0).abs() < 1e-12 && (eta - 3.0).abs() < 1e-12);
    /// // Heading 0 leaves the offset as it is, to the bit.
    /// assert_eq!(Heading::ALONG_X.to_bow_frame(-7.5, 2.25), (-7.5, 2.25));
    /// ```
    #[inline]
    pub fn to_bow_frame(&self, dx_m: f64, dy_m: f64) -> (f64, f64) {
        (
            self.cos * dx_m + self.sin * dy_m,
            -self.sin * dx_m + self.cos * dy_m,
        )
    }
}
