//! Every parameter of learning and inference, with the paper's defaults.

use serde::{Deserialize, Serialize};

use crate::Error;
use crate::diffeomorphism::FitConfig;
use crate::network::{FIRST_STATE, MAX_CARD};
use crate::structure::{Score, Structure};

/// The most waypoints per demonstration ([`SkillConfig::waypoints`]).
pub const MAX_WAYPOINTS: usize = 1000;
/// The largest neighbour-fallback radius, in relation bins ([`SkillConfig::neighbours`]): 8 bins
/// already span the whole orientation circle of the default 16.
pub const MAX_NEIGHBOURS: u16 = 16;
/// The most extra counts of the demonstrated move ([`SkillConfig::demo_move_weight`]).
pub const MAX_DEMO_MOVE_WEIGHT: u32 = 100;
/// The longest vicinity side Q and fine radius, metres (twice the relation range).
pub const MAX_LENGTH: f64 = 2.0;
/// The largest Dirichlet pseudo-count α ([`SkillConfig::prior`]).
pub const MAX_PRIOR: f64 = 1e6;

/// The vicinity of one network: P grid values a side of length Q.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VicinityConfig {
    /// P: grid values per axis (≥ 2).
    pub positions: usize,
    /// Q: the grid's side, metres (> 0).
    pub side: f64,
}

/// The parameters of a skill. Build with [`SkillConfig::builder`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SkillConfig {
    /// The object the relation state is measured against (Δ = end-effector − reference).
    pub reference: String,
    /// The high-level states the networks are conditioned on (`gripper` is derived from the
    /// openness when a demonstration has no state of that name).
    pub states: Vec<String>,
    /// The coarse network's vicinity (P=8, Q=0.40 m).
    pub coarse: VicinityConfig,
    /// The fine network's vicinity (P=7, Q=0.20 m).
    pub fine: VicinityConfig,
    /// The fine network is used when ‖Δ‖ is below this, metres (0.10).
    pub fine_within: f64,
    /// The relation distance range, metres (0.5, the robot's reach).
    pub max_distance: f64,
    /// Orientation bins (16).
    pub orientation_bins: usize,
    /// Inclination bins (16).
    pub inclination_bins: usize,
    /// Movement length bins over one grid spacing (4).
    pub move_distance_bins: usize,
    /// Waypoints per demonstration, shared among its phases (10).
    pub waypoints: usize,
    /// Split demonstrations into phases where a conditioning state changes (true).
    pub split_phases: bool,
    /// Fixed or learned structure.
    pub structure: Structure,
    /// The score of structure learning.
    pub score: Score,
    /// α, the Dirichlet pseudo-count per CPD cell (1 = Laplace).
    pub prior: f64,
    /// N: the largest radius of the neighbour fallback, in relation bins (2).
    pub neighbours: u16,
    /// The pooled best must be at least (1 + margin) times the second to be taken before the
    /// largest radius (0.25).
    pub clear_margin: f64,
    /// Shorten an inferred displacement that would carry Δ past the demonstrated end relation
    /// of the effect (true). Not in the paper: it stops the end-of-motion oscillation that the
    /// coarse relation bins near the object otherwise cause.
    pub clamp_to_end: bool,
    /// Count the demonstrated move at each waypoint this many extra times (0; the authors tried
    /// 3 as an ablation).
    #[serde(default)]
    pub demo_move_weight: u32,
    /// The diffeomorphism fit.
    pub fit: FitConfig,
    /// The recorded object the relation state is measured from instead of the end-effector
    /// (`None`: from the end-effector): Δ = tool point − reference, the tool point being that
    /// object's position at a demonstration's start carried along with the end-effector
    /// (`tool_point.rs`). A caller of [`crate::Skill::next_movement`] then passes the tool
    /// point as the observation's `end_effector`. Absent from files that have none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<String>,
}

impl Default for SkillConfig {
    fn default() -> Self {
        Self {
            reference: String::new(),
            states: Vec::new(),
            coarse: VicinityConfig { positions: 8, side: 0.40 },
            fine: VicinityConfig { positions: 7, side: 0.20 },
            fine_within: 0.10,
            max_distance: 0.5,
            orientation_bins: 16,
            inclination_bins: 16,
            move_distance_bins: 4,
            waypoints: 10,
            split_phases: true,
            structure: Structure::Fixed,
            score: Score::Bic,
            prior: 1.0,
            neighbours: 2,
            clear_margin: 0.25,
            clamp_to_end: true,
            demo_move_weight: 0,
            fit: FitConfig { iterations: 20, tolerance: 1e-3, ..FitConfig::default() },
            tool: None,
        }
    }
}

impl SkillConfig {
    /// A builder for the skill conditioned on `reference`.
    pub fn builder(reference: impl Into<String>) -> SkillConfigBuilder {
        SkillConfigBuilder {
            config: SkillConfig { reference: reference.into(), ..Self::default() },
        }
    }

    /// Checks every parameter; the error names it and what was expected.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |reason: String| Err(Error::Config { reason });
        if self.reference.is_empty() {
            return bad("no reference object".to_owned());
        }
        if let Some(tool) = &self.tool
            && (tool.is_empty() || *tool == self.reference)
        {
            return bad(format!("tool object `{tool}` is empty or the reference object"));
        }
        if self.states.len() > 16 - FIRST_STATE {
            return bad(format!("{} states; at most {}", self.states.len(), 16 - FIRST_STATE));
        }
        for (k, s) in self.states.iter().enumerate() {
            if s.is_empty() || self.states[..k].contains(s) {
                return bad(format!("state name `{s}` is empty or repeated"));
            }
        }
        for (name, v) in [("coarse", self.coarse), ("fine", self.fine)] {
            if v.positions < 2 || v.positions > 64 {
                return bad(format!("{name} vicinity: P = {}, expected 2..=64", v.positions));
            }
            if !(v.side > 0.0 && v.side.is_finite()) {
                return bad(format!("{name} vicinity: Q = {}, expected a length > 0", v.side));
            }
        }
        let positive = [("fine_within", self.fine_within), ("max_distance", self.max_distance)];
        for (name, value) in positive {
            if !(value > 0.0 && value.is_finite()) {
                return bad(format!("{name} = {value}, expected a finite number > 0"));
            }
        }
        for (name, value) in [
            ("orientation_bins", self.orientation_bins),
            ("inclination_bins", self.inclination_bins),
            ("move_distance_bins", self.move_distance_bins),
        ] {
            if value == 0 || value > MAX_CARD {
                return bad(format!("{name} = {value}, expected 1..={MAX_CARD}"));
            }
        }
        for (name, v) in [("coarse", self.coarse), ("fine", self.fine)] {
            let bin = v.side / (v.positions - 1) as f64;
            if self.max_distance / bin > 255.0 {
                return bad(format!("{name}: more than 255 distance bins"));
            }
        }
        if self.waypoints < 2 {
            return bad(format!("waypoints = {}, expected ≥ 2", self.waypoints));
        }
        check_upper_bounds(self)?;
        if !(self.prior > 0.0 && self.prior.is_finite()) {
            return bad(format!("prior = {}, expected a finite number > 0", self.prior));
        }
        if !(self.clear_margin >= 0.0 && self.clear_margin.is_finite()) {
            return bad(format!(
                "clear_margin = {}, expected a finite number ≥ 0",
                self.clear_margin
            ));
        }
        self.fit.validate()
    }
}

/// The upper bounds that keep learning's time and memory bounded (the lower ones are checked
/// with the rest of [`SkillConfig::validate`]).
fn check_upper_bounds(config: &SkillConfig) -> Result<(), Error> {
    let out_of_range = |parameter: &'static str, value: String, expected: String| {
        Err(Error::OutOfRange { parameter, value, expected })
    };
    if config.waypoints > MAX_WAYPOINTS {
        let expected = format!("2..={MAX_WAYPOINTS}");
        return out_of_range("waypoints", config.waypoints.to_string(), expected);
    }
    if config.neighbours > MAX_NEIGHBOURS {
        let expected = format!("0..={MAX_NEIGHBOURS}");
        return out_of_range("neighbours", config.neighbours.to_string(), expected);
    }
    if config.demo_move_weight > MAX_DEMO_MOVE_WEIGHT {
        let expected = format!("0..={MAX_DEMO_MOVE_WEIGHT}");
        return out_of_range("demo_move_weight", config.demo_move_weight.to_string(), expected);
    }
    for (parameter, value) in [
        ("coarse.side", config.coarse.side),
        ("fine.side", config.fine.side),
        ("fine_within", config.fine_within),
        ("max_distance", config.max_distance),
    ] {
        if value > MAX_LENGTH {
            return out_of_range(parameter, value.to_string(), format!("at most {MAX_LENGTH} m"));
        }
    }
    if config.prior > MAX_PRIOR {
        return out_of_range("prior", config.prior.to_string(), format!("at most {MAX_PRIOR}"));
    }
    Ok(())
}

/// Builds a [`SkillConfig`]; every setter keeps the others' defaults.
#[derive(Debug, Clone)]
pub struct SkillConfigBuilder {
    config: SkillConfig,
}

impl SkillConfigBuilder {
    /// The high-level states the networks are conditioned on.
    pub fn states<S: Into<String>>(mut self, states: impl IntoIterator<Item = S>) -> Self {
        self.config.states = states.into_iter().map(Into::into).collect();
        self
    }

    /// The coarse vicinity (P, Q).
    pub fn coarse(mut self, positions: usize, side: f64) -> Self {
        self.config.coarse = VicinityConfig { positions, side };
        self
    }

    /// The fine vicinity (P, Q).
    pub fn fine(mut self, positions: usize, side: f64) -> Self {
        self.config.fine = VicinityConfig { positions, side };
        self
    }

    /// The distance to the reference object under which the fine network is used.
    pub fn fine_within(mut self, metres: f64) -> Self {
        self.config.fine_within = metres;
        self
    }

    /// Waypoints per demonstration.
    pub fn waypoints(mut self, count: usize) -> Self {
        self.config.waypoints = count;
        self
    }

    /// Movement length bins over one grid spacing.
    pub fn move_distance_bins(mut self, count: usize) -> Self {
        self.config.move_distance_bins = count;
        self
    }

    /// Fixed or learned structure.
    pub fn structure(mut self, structure: Structure) -> Self {
        self.config.structure = structure;
        self
    }

    /// The score of structure learning.
    pub fn score(mut self, score: Score) -> Self {
        self.config.score = score;
        self
    }

    /// The Dirichlet pseudo-count α.
    pub fn prior(mut self, alpha: f64) -> Self {
        self.config.prior = alpha;
        self
    }

    /// The largest neighbour-fallback radius N.
    pub fn neighbours(mut self, radius: u16) -> Self {
        self.config.neighbours = radius;
        self
    }

    /// The margin by which a pooled best must beat the second.
    pub fn clear_margin(mut self, margin: f64) -> Self {
        self.config.clear_margin = margin;
        self
    }

    /// Whether displacements are shortened so as not to pass the demonstrated end.
    pub fn clamp_to_end(mut self, clamp: bool) -> Self {
        self.config.clamp_to_end = clamp;
        self
    }

    /// How many extra times the demonstrated move at each waypoint is counted.
    pub fn demo_move_weight(mut self, weight: u32) -> Self {
        self.config.demo_move_weight = weight;
        self
    }

    /// Whether demonstrations are split into phases at state changes.
    pub fn split_phases(mut self, split: bool) -> Self {
        self.config.split_phases = split;
        self
    }

    /// The diffeomorphism fit parameters.
    pub fn fit(mut self, fit: FitConfig) -> Self {
        self.config.fit = fit;
        self
    }

    /// The recorded object the relation state is measured from ([`SkillConfig::tool`]).
    pub fn tool(mut self, object: impl Into<String>) -> Self {
        self.config.tool = Some(object.into());
        self
    }

    /// The validated configuration.
    pub fn build(self) -> Result<SkillConfig, Error> {
        self.config.validate()?;
        Ok(self.config)
    }
}
