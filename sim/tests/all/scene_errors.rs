//! Scene files: the shipped scenes load as the paper describes them; every kind of mistake is an
//! error that names the file, the line (and column for parse errors) and the object.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use sim::{
    Error, Scene,
    object::{Kind, Support},
    scene::Grid,
};

const HEAD: &str = "name: t\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\n";

fn load(objects: &str) -> Result<Scene, Error> {
    Scene::from_yaml_str(&format!("{HEAD}objects:\n{objects}"), "t.yaml")
}

fn shipped(path: &str) -> Scene {
    Scene::from_yaml_file(format!("{}/../domains/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn the_kitchen_is_figure_7() {
    let scene = shipped("kitchen/scene.yaml");
    let id = |n: &str| scene.object_id(n).unwrap();
    let object = |n: &str| &scene.objects()[id(n).index()];
    for n in ["croissant", "dish", "pan", "stove1", "stove2", "stove3", "stove4", "button"] {
        assert!(scene.object_id(n).is_some(), "{n}");
    }
    assert_eq!(object("dish").support(), Support::Object(id("stove1")));
    assert_eq!(object("pan").support(), Support::Object(id("stove4")));
    assert_eq!(object("croissant").support(), Support::Object(id("dish")));
    assert_eq!(object("button").controls(), [id("stove4")]);
    assert!(!object("stove4").is_lit());
    // Four stoves in a row across the table in front of the robot.
    let ys: Vec<f64> = (1..=4).map(|i| object(&format!("stove{i}")).position().y).collect();
    assert!(ys.windows(2).all(|w| w[0] > w[1]));
    let region = scene.start_region();
    assert_eq!((region.min[2], region.max[2]), (0.20, 0.40));
    assert_eq!(scene.time_step(), 0.02);
}

#[test]
fn the_mazes_follow_the_readme_grid() {
    for (file, object) in [("maze/maze1.scene.yaml", "cylinder"), ("maze/maze2.scene.yaml", "cake")]
    {
        let scene = shipped(file);
        let grid = scene.grid().unwrap();
        assert_eq!((grid.rows, grid.columns, grid.cell, grid.corner), (4, 6, 0.15, [0.35, -0.45]));
        let o = &scene.objects()[scene.object_id(object).unwrap().index()];
        assert_eq!(o.kind(), Kind::Block);
        assert_eq!(grid.cell_of(o.position()), Some((0, 4)), "{object} starts in c0_4");
        assert_eq!(Grid::cell_name(0, 4), "c0_4");
        assert_eq!(grid.parse_cell("c2_1"), Some((2, 1)));
        let walls = scene.objects().iter().filter(|o| o.kind() == Kind::Wall).count();
        assert_eq!(walls, 4 + 5, "border and five interior walls");
    }
}

#[test]
fn unknown_keys_are_parse_errors_with_line_and_column() {
    let err = load("  - name: b\n    kind: block\n    shape: { cylinder: { radius: 0.04, height: 0.1 } }\n    at: [0.6, 0.0]\n    colour: red\n").unwrap_err();
    match &err {
        Error::Yaml { origin, line, column, message } => {
            assert_eq!((origin.as_str(), *line), ("t.yaml", 8));
            assert!(*column > 0);
            assert!(message.contains("colour"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().starts_with("t.yaml:8:"), "{err}");
    let err = load("  - name: b\n    kind: spoon\n").unwrap_err();
    assert!(err.to_string().contains("spoon"), "{err}");
}

#[test]
fn references_to_missing_objects_name_the_object_and_the_line() {
    let err = load("  - name: button\n    kind: button\n    shape: { button: { radius: 0.03, height: 0.04, travel: 0.01 } }\n    at: [0.5, 0.0]\n    controls: [stove9]\n").unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, Error::UnknownObject { line: 4, .. }), "{err:?}");
    assert!(text.contains("stove9") && text.contains("button `button`"), "{text}");
    let err = load("  - name: croissant\n    kind: food\n    shape: { box: { size: [0.09, 0.05, 0.04] } }\n    on: plate\n").unwrap_err();
    assert!(err.to_string().contains("plate") && err.to_string().contains("t.yaml:4"), "{err}");
}

#[test]
fn overlapping_objects_are_errors() {
    let err = load("  - { name: a, kind: block, shape: { cylinder: { radius: 0.05, height: 0.1 } }, at: [0.6, 0.0] }\n  - { name: b, kind: block, shape: { box: { size: [0.1, 0.1, 0.1] } }, at: [0.65, 0.0] }\n").unwrap_err();
    assert!(
        matches!(&err, Error::Overlap { first, second, line: 4, second_line: 5, .. } if first == "a" && second == "b"),
        "{err:?}"
    );
}

#[test]
fn impossible_values_are_errors() {
    let err = load("  - { name: a, kind: block, shape: { cylinder: { radius: -0.05, height: 0.1 } }, at: [0.6, 0.0] }\n").unwrap_err();
    assert!(err.to_string().contains("object `a`") && err.to_string().contains("radius"), "{err}");
    let err =
        Scene::from_yaml_str(&format!("{HEAD}robot: {{ openness: 120 }}\nobjects: []\n"), "t.yaml")
            .unwrap_err();
    assert!(err.to_string().contains("openness 120"), "{err}");
    let err = load("  - { name: a, kind: container, shape: { cylinder: { radius: 0.05, height: 0.1 } }, at: [0.6, 0.0] }\n").unwrap_err();
    assert!(err.to_string().contains("container"), "{err}");
    let err = load("  - { name: d, kind: container, shape: { container: { radius: 0.05, height: 0.02, wall: 0.005 } }, at: [0.6, 0.0] }\n  - { name: f, kind: food, shape: { box: { size: [0.1, 0.05, 0.04] } }, on: d }\n").unwrap_err();
    assert!(err.to_string().contains("does not fit"), "{err}");
    let err = load("  - { name: a, kind: block, shape: { cylinder: { radius: 0.05, height: 0.1 } }, at: [0.6, 0.0], lit: true }\n").unwrap_err();
    assert!(err.to_string().contains("`lit` is for stoves"), "{err}");
    let err = load("  - { name: a, kind: block, shape: { cylinder: { radius: 0.05, height: 0.1 } }, at: [3.0, 0.0] }\n").unwrap_err();
    assert!(err.to_string().contains("off the table"), "{err}");
}

#[test]
fn objects_beyond_the_arms_reach_are_errors() {
    let text = "name: t\ntable: { top: 0.0, min: [0.2, -1.5], max: [1.0, 1.5] }\nobjects:\n  - { name: far, kind: block, shape: { cylinder: { radius: 0.05, height: 0.1 } }, at: [0.9, 1.2] }\n";
    let err = Scene::from_yaml_str(text, "t.yaml").unwrap_err();
    assert!(
        matches!(&err, Error::OutOfReach { object, line: 4, .. } if object == "far"),
        "{err:?}"
    );
    assert!(err.to_string().contains("beyond the arm's reach"), "{err}");
    // A stove is a place things are put on: out of reach, it is refused too.
    let text = text.replace("kind: block", "kind: stove");
    let err = Scene::from_yaml_str(&text, "t.yaml").unwrap_err();
    assert!(matches!(&err, Error::OutOfReach { object, .. } if object == "far"), "{err:?}");
}

#[test]
fn a_missing_file_names_the_path() {
    let err = Scene::from_yaml_file("/no/such/scene.yaml").unwrap_err();
    assert!(err.to_string().contains("/no/such/scene.yaml"), "{err}");
}

/// The error of a scene with `section` (YAML lines) added to a one-block scene.
fn refused_with(section: &str) -> String {
    let block = "objects:\n  - { name: a, kind: block, shape: { cylinder: { radius: 0.05, height: 0.1 } }, at: [0.6, 0.0] }\n";
    let text = format!("name: t\n{section}\n{block}");
    let text = if section.starts_with("table:") {
        text
    } else {
        format!("table: {{ top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }}\n{text}")
    };
    Scene::from_yaml_str(&text, "t.yaml").unwrap_err().to_string()
}

#[test]
fn non_finite_positions_are_errors() {
    // Issue 14: NaN passed these checks; an infinite start region panicked the demonstrator.
    let err = refused_with("robot: { start: [0.3, .nan, 0.3] }");
    assert!(err.contains("robot.start"), "{err}");
    let err = refused_with("robot: { shoulder: [.nan, 0.0, 0.3] }");
    assert!(err.contains("robot.shoulder"), "{err}");
    let err = refused_with("table: { top: .nan, min: [0.2, -0.5], max: [1.0, 0.5] }");
    assert!(err.contains("table.top"), "{err}");
    let err = refused_with("start_region: { min: [-.inf, -0.2, 0.2], max: [0.6, 0.2, 0.4] }");
    assert!(err.contains("start_region.min"), "{err}");
    let err = refused_with("start_region: { min: [-1e308, -0.2, 0.2], max: [1e308, 0.2, 0.4] }");
    assert!(err.contains("too wide"), "{err}");
}

#[test]
fn the_time_step_is_bounded() {
    for step in ["1e-6", "1e9"] {
        let err = refused_with(&format!("time_step: {step}"));
        assert!(err.contains("time_step") && err.contains("outside [0.0001, 1]"), "{err}");
    }
    let text = format!("{HEAD}time_step: 0.001\nobjects: []\n");
    assert_eq!(Scene::from_yaml_str(&text, "t.yaml").unwrap().time_step(), 0.001);
}

#[test]
fn the_scenes_own_values_are_reported_at_their_line() {
    // Issue 14: these were reported at `scene.yaml:0`.
    let kitchen = std::fs::read_to_string(format!(
        "{}/../domains/kitchen/scene.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let line_of = |needle: &str| kitchen.lines().position(|l| l.starts_with(needle)).unwrap() + 1;
    for (from, to, key) in [
        ("time_step: 0.02", "time_step: 5", "time_step:"),
        ("  reach: 0.95", "  reach: -1", "  reach:"),
        ("  top: 0.0", "  top: .nan", "  top:"),
        ("  position_noise: 0.001", "  position_noise: -1", "  position_noise:"),
    ] {
        let text = kitchen.replacen(from, to, 1);
        let err = Scene::from_yaml_str(&text, "scene.yaml").unwrap_err();
        let Error::InvalidValue { line, .. } = err else { panic!("{err}") };
        assert_eq!(line, line_of(key), "{to}: {err}");
    }
    // Flow style: the line of the part written in block style.
    let err = refused_with("robot: { start: [0.3, .nan, 0.3] }");
    assert!(err.starts_with("t.yaml:3:"), "{err}");
}

#[test]
fn generated_kitchen_layouts_load_and_the_shipped_one_is_the_kitchen() {
    // The generator's shipped layout is domains/kitchen/scene.yaml, object for object.
    let generated = Scene::from_yaml_str(
        &sim::kitchen_layout::KitchenLayout::shipped().scene_yaml(),
        "shipped",
    )
    .unwrap();
    let kitchen = shipped("kitchen/scene.yaml");
    assert_eq!(generated.objects().len(), kitchen.objects().len());
    for object in kitchen.objects() {
        let id = generated.object_id(object.name()).unwrap();
        let twin = &generated.objects()[id.index()];
        assert!((twin.position() - object.position()).norm() < 1e-9, "{}", object.name());
        assert_eq!(twin.kind(), object.kind(), "{}", object.name());
    }
    assert_eq!(generated.robot(), kitchen.robot());
    // Every drawn layout is a valid scene, each seed its own, the same seed the same.
    let mut distinct = std::collections::BTreeSet::new();
    for seed in 1..=50 {
        let layout = sim::kitchen_layout::KitchenLayout::random(seed);
        assert_eq!(layout, sim::kitchen_layout::KitchenLayout::random(seed));
        let scene = Scene::from_yaml_str(&layout.scene_yaml(), &layout.name()).unwrap();
        let pan = &scene.objects()[scene.object_id("pan").unwrap().index()];
        let stove = scene.object_id(&format!("stove{}", layout.pan_stove)).unwrap();
        assert_eq!(pan.support(), Support::Object(stove), "seed {seed}");
        distinct.insert((layout.dish_stove, layout.pan_stove, layout.mirrored));
    }
    assert!(distinct.len() > 12, "50 draws give {} arrangements", distinct.len());
}
