//! Kitchens laid out differently from the shipped one (issue 11): the dish and the pan on any
//! two of the four stoves, the button anywhere in front of the stoves that the arm reaches, and
//! the whole arrangement mirrored left to right. Each layout is a scene file and the
//! `heat-croissant` problem of `domains/kitchen/domain.pddl` that matches it, drawn from a seed.
//!
//! ```
//! let layout = sim::kitchen_layout::KitchenLayout::random(7);
//! assert_eq!(layout, sim::kitchen_layout::KitchenLayout::random(7)); // the same seed, the same kitchen
//! assert_ne!(layout.dish_stove, layout.pan_stove);
//! let scene = sim::Scene::from_yaml_str(&layout.scene_yaml(), "layout.scene.yaml")?;
//! assert!(scene.object_id("button").is_some());
//! assert!(layout.problem_pddl().contains(&format!("(controls button stove{})", layout.pan_stove)));
//! # Ok::<(), sim::Error>(())
//! ```

use std::fmt::Write as _;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::scene::Scene;

/// The y of the four stoves in the shipped kitchen, left (stove 1) to right (stove 4), metres.
const STOVE_Y: [f64; 4] = [0.30, 0.10, -0.10, -0.30];
/// How many draws [`KitchenLayout::random`] makes before it settles for the last valid one.
const MAX_DRAWS: usize = 1000;

/// One kitchen: where the containers stand and where the button is.
#[derive(Debug, Clone, PartialEq)]
pub struct KitchenLayout {
    /// The seed it was drawn from.
    pub seed: u64,
    /// The stove the dish (with the croissant) stands on, 1-4.
    pub dish_stove: usize,
    /// The stove the pan stands on, 1-4; the button switches it.
    pub pan_stove: usize,
    /// The button's position on the table before mirroring, [x, y], metres
    /// ([`KitchenLayout::button_position`] is where it is).
    pub button: [f64; 2],
    /// The x of the row of stoves, metres (the shipped kitchen: 0.65).
    pub row_x: f64,
    /// Whether left and right are swapped (y -> -y for every object): stove 1 is then on the
    /// robot's right.
    pub mirrored: bool,
}

impl KitchenLayout {
    /// The layout drawn from `seed`: two different stoves for the dish and the pan, the row of
    /// stoves 55-72 cm in front of the robot, the button 36-50 cm in front of it and at most
    /// 35 cm to either side, mirrored with probability one half. A draw whose scene the loader
    /// refuses (the button overlapping a stove, something out of the arm's reach) is drawn
    /// again.
    pub fn random(seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut layout = Self::shipped();
        for _ in 0..MAX_DRAWS {
            let dish_stove = rng.random_range(1..=4);
            let pan_stove = (dish_stove + rng.random_range(0..3)) % 4 + 1;
            let candidate = Self {
                seed,
                dish_stove,
                pan_stove,
                button: [rng.random_range(0.36..0.50), rng.random_range(-0.35..0.35)],
                row_x: rng.random_range(0.55..0.72),
                mirrored: rng.random_bool(0.5),
            };
            if Scene::from_yaml_str(&candidate.scene_yaml(), "layout").is_ok() {
                return candidate;
            }
            layout = candidate;
        }
        layout
    }

    /// The shipped kitchen's layout (`domains/kitchen/scene.yaml`).
    pub fn shipped() -> Self {
        Self {
            seed: 0,
            dish_stove: 1,
            pan_stove: 4,
            button: [0.45, -0.30],
            row_x: 0.65,
            mirrored: false,
        }
    }

    /// A name for files: `layout-<seed>`.
    pub fn name(&self) -> String {
        format!("layout-{}", self.seed)
    }

    /// Where the button is, mirroring applied, [x, y], metres.
    pub fn button_position(&self) -> [f64; 2] {
        [self.button[0], self.y(self.button[1])]
    }

    fn y(&self, y: f64) -> f64 {
        if self.mirrored { -y } else { y }
    }

    /// The scene file: the shipped kitchen's table, arm, rules and objects, placed as drawn.
    pub fn scene_yaml(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "# A generated kitchen layout (sim::kitchen_layout::KitchenLayout, seed {}).",
            self.seed
        );
        out.push_str(concat!(
            "name: kitchen\n",
            "time_step: 0.02\n",
            "table: { top: 0.0, min: [0.25, -0.90], max: [1.05, 0.90] }\n",
            "robot:\n",
            "  start: [0.45, -0.15, 0.30]\n",
            "  openness: 100\n",
            "  shoulder: [0.06, -0.26, 0.35]\n",
            "  reach: 0.95\n",
            "  speed_limit: 0.5\n",
            "  gripper_rate: 500\n",
            "  radius: 0.015\n",
            "  grasp_tolerance: 0.025\n",
            "sensing: { position_noise: 0.001 }\n",
            "heat: { warm_after: 4.0, hot_after: 4.0, cool_after: 120.0 }\n",
            "start_region: { min: [0.45, -0.35, 0.20], max: [0.75, 0.35, 0.40] }\n",
            "objects:\n",
        ));
        for (i, y) in STOVE_Y.iter().enumerate() {
            let _ = writeln!(
                out,
                "  - {{ name: stove{}, kind: stove, shape: {{ cylinder: {{ radius: 0.085, height: 0.01 }} }}, at: [{:.3}, {:.3}], lit: false }}",
                i + 1,
                self.row_x,
                self.y(*y)
            );
        }
        let _ = writeln!(
            out,
            "  - {{ name: dish, kind: container, shape: {{ container: {{ radius: 0.085, height: 0.025, wall: 0.008 }} }}, on: stove{} }}",
            self.dish_stove
        );
        let _ = writeln!(
            out,
            "  - {{ name: pan, kind: container, shape: {{ container: {{ radius: 0.095, height: 0.05, wall: 0.008 }} }}, on: stove{} }}",
            self.pan_stove
        );
        out.push_str("  - { name: croissant, kind: food, shape: { box: { size: [0.09, 0.05, 0.04] } }, on: dish, temperature: cold }\n");
        let _ = writeln!(
            out,
            "  - {{ name: button, kind: button, shape: {{ button: {{ radius: 0.03, height: 0.04, travel: 0.01 }} }}, at: [{:.3}, {:.3}], controls: [stove{}] }}",
            self.button_position()[0],
            self.button_position()[1],
            self.pan_stove
        );
        out
    }

    /// Writes the problem and its scene into `folder` as `<name>.pddl` and `<name>.scene.yaml`,
    /// the names `planner run` pairs them by; returns the problem's path.
    ///
    /// # Errors
    /// The file and the operating system's error, when one cannot be written.
    pub fn write_to(
        &self,
        folder: &std::path::Path,
    ) -> Result<std::path::PathBuf, (std::path::PathBuf, std::io::Error)> {
        let problem = folder.join(format!("{}.pddl", self.name()));
        let scene = folder.join(format!("{}.scene.yaml", self.name()));
        for (path, text) in [(&problem, self.problem_pddl()), (&scene, self.scene_yaml())] {
            std::fs::write(path, text).map_err(|e| (path.clone(), e))?;
        }
        Ok(problem)
    }

    /// The paper's experiment 3 in this kitchen, for `domains/kitchen/domain.pddl`: heat the
    /// croissant in the pan, bring it back to the dish, switch the stove off.
    pub fn problem_pddl(&self) -> String {
        format!(
            "; Experiment 3 in a generated kitchen layout (sim::kitchen_layout::KitchenLayout, seed {seed}).\n\
             (define (problem {name})\n  (:domain kitchen)\n  (:objects\n    croissant - food\n    \
             dish pan - container\n    stove1 stove2 stove3 stove4 - stove\n    button - button)\n  \
             (:init\n    (in croissant dish)\n    (hand-empty)\n    (on-stove dish stove{dish})\n    \
             (on-stove pan stove{pan})\n    (controls button stove{pan})\n    (cookware pan))\n  \
             (:goal (and (hot croissant) (in croissant dish) (not (lit stove{pan})))))\n",
            seed = self.seed,
            name = self.name(),
            dish = self.dish_stove,
            pan = self.pan_stove,
        )
    }
}
