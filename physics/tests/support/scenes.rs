//! The scenes the model tests cover: every shipped scene and five generated kitchen layouts.
//! Included by the model's unit tests and by the MuJoCo tests.

use sim::Scene;

/// Every shipped scene (the kitchen, its mirror, the knocked-off pan, the mazes and the maze
/// teaching scene) and the generated layouts of seeds 0 to 4.
pub fn shipped_and_generated() -> Vec<Scene> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../domains");
    let files = [
        "kitchen/scene.yaml",
        "kitchen/mirrored.scene.yaml",
        "kitchen/pan_knocked_off.scene.yaml",
        "maze/maze1.scene.yaml",
        "maze/maze2.scene.yaml",
        "maze/teach.scene.yaml",
    ];
    let shipped = files.iter().map(|f| Scene::from_yaml_file(format!("{root}/{f}")));
    let generated = (0..5).map(|seed| {
        Scene::from_yaml_str(
            &sim::kitchen_layout::KitchenLayout::random(seed).scene_yaml(),
            "generated",
        )
    });
    shipped.chain(generated).collect::<Result<_, _>>().expect("the shipped scenes load")
}
