//! Follower–leader pairs, the classes that select them, and the effort
//! they stand for; why observations cannot be read.

/// One follower–leader pair: the follower's bow in the leader's bow frame.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Pair {
    /// Along the leader's course, m (negative: behind the bow).
    pub xi_m: f64,
    /// Across it, m (positive to port).
    pub eta_m: f64,
    /// Follower length, m.
    pub follower_lpp_m: f64,
    /// Leader length, m.
    pub leader_lpp_m: f64,
    /// Follower speed, kn (NaN when the input has none).
    pub follower_speed_kn: f64,
    /// Leader speed, kn (NaN when the input has none).
    pub leader_speed_kn: f64,
    /// Sample time, s.
    pub t_s: f64,
}

/// A closed range `[min, max]` given as `MIN:MAX`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Class {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
}

impl std::str::FromStr for Class {
    type Err = String;

    /// `MIN:MAX`, finite numbers with `MIN ≤ MAX`.
    ///
    /// ```
    /// use fairway::observe::Class;
    /// assert_eq!("20:30".parse(), Ok(Class { min: 20.0, max: 30.0 }));
    /// assert!("30:20".parse::<Class>().is_err());
    /// assert!("20".parse::<Class>().is_err());
    /// ```
    fn from_str(text: &str) -> Result<Self, String> {
        let (a, b) = text
            .split_once(':')
            .ok_or_else(|| format!("`{text}` is not MIN:MAX"))?;
        let number = crate::model::units::parse_finite;
        let (min, max) = (number(a)?, number(b)?);
        if min > max {
            return Err(format!("`{text}`: MIN must not exceed MAX"));
        }
        Ok(Self { min, max })
    }
}

impl Class {
    /// Whether `value` lies in the class.
    pub fn contains(&self, value: f64) -> bool {
        (self.min..=self.max).contains(&value)
    }
}

/// Keeps the pairs whose follower and leader both lie in the length class
/// and, when given, the speed class. A speed class on input without speeds
/// keeps nothing.
pub fn filter(pairs: &[Pair], lpp: Option<Class>, speed: Option<Class>) -> Vec<Pair> {
    pairs
        .iter()
        .filter(|p| lpp.is_none_or(|c| c.contains(p.follower_lpp_m) && c.contains(p.leader_lpp_m)))
        .filter(|p| {
            speed.is_none_or(|c| c.contains(p.follower_speed_kn) && c.contains(p.leader_speed_kn))
        })
        .copied()
        .collect()
}

/// Observation effort (`docs/models.md` §1.12): pair samples per hour of input,
/// and the hours of observation that give 100, 300 and 500 of them.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Effort {
    /// Hours the input spans.
    pub observed_h: f64,
    /// Pair samples per hour (at the input's sampling interval; repeated
    /// samples of one pair count each time).
    pub pairs_per_h: f64,
    /// Hours for 100 pairs.
    pub hours_for_100: f64,
    /// Hours for 300 pairs.
    pub hours_for_300: f64,
    /// Hours for 500 pairs.
    pub hours_for_500: f64,
}

/// The effort for `pairs` (their time span; at least one sampling step).
pub fn effort(pairs: &[Pair]) -> Effort {
    let (lo, hi) = pairs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
            (l.min(p.t_s), h.max(p.t_s))
        });
    let observed_h = ((hi - lo) / 3600.0).max(1.0 / 3600.0);
    let rate = pairs.len() as f64 / observed_h;
    Effort {
        observed_h,
        pairs_per_h: rate,
        hours_for_100: 100.0 / rate,
        hours_for_300: 300.0 / rate,
        hours_for_500: 500.0 / rate,
    }
}

/// Why observations cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObserveError {
    /// The input could not be opened.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// Why.
        message: String,
    },
    /// A row or header is malformed.
    #[error("{source_name}:{line}: {message}")]
    Malformed {
        /// The file.
        source_name: String,
        /// 1-based line.
        line: u64,
        /// What is wrong.
        message: String,
    },
}
