//! The maze scenes agree with their PDDL problems: between two neighbouring cells a wall of the
//! scene stands exactly where the problem states no `step-<direction>` fact, and the object starts
//! in the problem's cell.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use std::collections::BTreeSet;

use nalgebra::Vector3;
use sim::{Scene, object::Kind, scene::Grid};

fn domains() -> String {
    format!("{}/../domains", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn walls_stand_exactly_where_the_problem_has_no_step() {
    for (maze, object) in [("maze1", "cylinder"), ("maze2", "cake")] {
        let scene = Scene::from_yaml_file(format!("{}/maze/{maze}.scene.yaml", domains())).unwrap();
        let pddl = std::fs::read_to_string(format!("{}/maze/{maze}.pddl", domains())).unwrap();
        let steps: BTreeSet<(String, String)> = pddl
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with("(step-"))
            .map(|l| {
                let words: Vec<&str> = l.trim_matches(['(', ')']).split_whitespace().collect();
                (words[1].to_owned(), words[2].to_owned())
            })
            .collect();
        let grid = scene.grid().unwrap();
        let walls: Vec<_> = scene.objects().iter().filter(|o| o.kind() == Kind::Wall).collect();
        let wall_between = |a: (usize, usize), b: (usize, usize)| {
            let mid = (grid.centre(a.0, a.1) + grid.centre(b.0, b.1)) / 2.0;
            walls.iter().any(|w| w.shape().footprint().contains(mid - w.position().xy()))
        };
        for r in 0..grid.rows {
            for c in 0..grid.columns {
                for (dr, dc) in [(1i64, 0i64), (0, 1)] {
                    let (r2, c2) = (r as i64 + dr, c as i64 + dc);
                    if r2 >= grid.rows as i64 || c2 >= grid.columns as i64 {
                        continue;
                    }
                    let (a, b) = ((r, c), (r2 as usize, c2 as usize));
                    let (na, nb) = (Grid::cell_name(a.0, a.1), Grid::cell_name(b.0, b.1));
                    let open = steps.contains(&(na.clone(), nb.clone()));
                    assert_eq!(
                        open,
                        steps.contains(&(nb.clone(), na.clone())),
                        "{maze}: {na}|{nb}"
                    );
                    assert_eq!(open, !wall_between(a, b), "{maze}: {na}|{nb}");
                }
            }
        }
        // The border closes the grid.
        let corner = Vector3::new(grid.corner[0], grid.corner[1] + 0.1, 0.0);
        assert!(
            walls.iter().any(|w| w.shape().footprint().contains(corner.xy() - w.position().xy()))
        );
        // The object starts where the problem says.
        let o = &scene.objects()[scene.object_id(object).unwrap().index()];
        let (r, c) = grid.cell_of(o.position()).unwrap();
        assert!(pddl.contains(&format!("(at {object} {})", Grid::cell_name(r, c))), "{maze}");
    }
}

#[test]
fn the_teaching_scene_has_both_mazes_grid_border_and_objects() {
    let teach = Scene::from_yaml_file(format!("{}/maze/teach.scene.yaml", domains())).unwrap();
    for (maze, object) in [("maze1", "cylinder"), ("maze2", "cake")] {
        let scene = Scene::from_yaml_file(format!("{}/maze/{maze}.scene.yaml", domains())).unwrap();
        assert_eq!(teach.grid(), scene.grid(), "{maze}");
        // The same arm (maze 2 starts it at the cake's side).
        let mut arm = *teach.robot();
        arm.start = scene.robot().start;
        assert_eq!(&arm, scene.robot(), "{maze}: the same arm");
        let shape =
            |s: &Scene, name: &str| *s.objects()[s.object_id(name).unwrap().index()].shape();
        assert_eq!(shape(&teach, object), shape(&scene, object), "{maze}: {object}");
        for border in ["border_close", "border_far", "border_left", "border_right"] {
            assert_eq!(shape(&teach, border), shape(&scene, border), "{maze}: {border}");
        }
        // Every wall passes under the end-effector at push height (4 cm, its half-side 1.5 cm
        // below): the walls stop the objects, not the hand.
        let bottom = 0.04 - scene.robot().radius;
        for w in scene.objects().iter().filter(|o| o.kind() == Kind::Wall) {
            assert!(w.top() < bottom, "{maze}: {} is {} m high", w.name(), w.top());
        }
    }
    // Both objects are parked off the grid, so a demonstration's cell is free.
    let grid = teach.grid().unwrap();
    for o in teach.objects().iter().filter(|o| o.kind() == Kind::Block) {
        assert!(grid.cell_of(o.position()).is_none(), "{} is parked on the grid", o.name());
    }
}
