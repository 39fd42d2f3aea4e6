//! Teaching files: a new skill taught by a file records demonstrations that do what it expects
//! and vary as it says; every mistake in a file is reported at its line. (That the shipped press
//! file records the shipped press demonstrations byte for byte is `shipped_demos`'s test.)

use std::path::{Path, PathBuf};

use sim::{
    Scene,
    demonstrator::{Teaching, demonstrate_taught},
};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn kitchen() -> Scene {
    Scene::from_yaml_file(root().join("domains/kitchen/scene.yaml")).expect("the kitchen")
}

/// A skill the shipped kitchen does not have: the held croissant put down on the bare stove 2.
const PLACE: &str = "\
reference: stove2
effect: placed-on-{reference}
person: { speed: [0.10, 0.16] }
setup:
  - hold: croissant
  - start: random
aim: 0.004
moves:
  - to: [0, 0, [0.10, 0.14]]
    jitter: 0.01
  - to: [0, 0, 0.03]
  - dwell: [0.3, 0.45]
    gripper: open
  - to: [0, 0, 0.12]
expect: { rests_on: { object: croissant, on: stove2 } }
";

fn place(text: &str) -> Result<Teaching, sim::Error> {
    Teaching::from_yaml_str(text, "teach.yaml", "place", &kitchen())
}

#[test]
fn a_new_skill_taught_by_a_file_records_demonstrations_of_its_effect() {
    let scene = kitchen();
    let teaching = place(PLACE).expect("a valid file");
    let demos = demonstrate_taught(&scene, &teaching, 0, 4, 5).expect("recorded");
    let stove2 = scene.object_id("stove2").expect("stove2");
    let croissant = scene.object_id("croissant").expect("croissant");
    for (i, recording) in demos.iter().enumerate() {
        let demo = &recording.demonstration;
        assert_eq!(demo.origin, format!("place-{i}"));
        assert_eq!(demo.effect, "placed-on-stove2");
        assert_eq!(recording.reference, stove2);
        // The croissant is held from the first sample and rests on the stove after the last.
        assert_eq!(demo.samples[0].states["grasped"], "true");
        assert_eq!(demo.samples.last().expect("samples").states["grasped"], "false");
        assert!(recording.last.rests_on(croissant, stove2), "place {i}");
        let target = demo.samples[0].objects[sim::demonstrator::TARGET];
        let stove = recording.initial.object(stove2).position();
        assert!((target - stove).norm() < 0.005, "target is stove2: {target} vs {stove}");
    }
    // Persons differ: their speeds give different lengths.
    let lengths: std::collections::BTreeSet<_> =
        demos.iter().map(|r| r.demonstration.samples.len()).collect();
    assert!(lengths.len() > 1, "{lengths:?}");
    // The same seed and index give the same demonstration, in a longer call too.
    let again = demonstrate_taught(&scene, &teaching, 2, 1, 5).expect("recorded");
    assert_eq!(again[0].demonstration, demos[2].demonstration);
}

#[test]
fn variants_alternate_by_demonstration_index() {
    let text = PLACE.replace(
        "expect: { rests_on: { object: croissant, on: stove2 } }\n",
        "expect: { rests_on: { object: croissant, on: stove2 } }\nvariants:\n  - {}\n  - { reference: stove3, expect: { rests_on: { object: croissant, on: stove3 } } }\n",
    );
    let teaching = place(&text).expect("a valid file");
    let demos = demonstrate_taught(&kitchen(), &teaching, 0, 3, 1).expect("recorded");
    let effects: Vec<_> = demos.iter().map(|r| r.demonstration.effect.as_str()).collect();
    assert_eq!(effects, ["placed-on-stove2", "placed-on-stove3", "placed-on-stove2"]);
}

#[test]
fn moves_that_miss_the_expected_effect_fail_the_demonstration() {
    // The croissant is put down on stove 2, not on the stove 3 the file expects.
    let text = PLACE.replace("on: stove2 }", "on: stove3 }");
    let teaching = place(&text).expect("a valid file");
    let error = demonstrate_taught(&kitchen(), &teaching, 0, 1, 1).unwrap_err();
    assert!(
        matches!(error, sim::Error::DemonstrationFailed { ref skill, index: 0, .. } if skill == "place"),
        "{error}"
    );
    assert!(error.to_string().contains("does not rest in stove3"), "{error}");
}

#[test]
fn each_mistake_is_reported_at_its_line() {
    let cases = [
        // An unknown key: the parser's line and column.
        (
            PLACE.replace("aim: 0.004", "aim: 0.004\ncolour: red"),
            "teach.yaml:8:1: unknown field `colour`",
        ),
        // A name the scene lacks, at the line that names it.
        (
            PLACE.replace("hold: croissant", "hold: crossant"),
            "teach.yaml:5: hold refers to `crossant`",
        ),
        // An object of the wrong kind.
        (
            PLACE.replace("hold: croissant", "hold: stove3"),
            "teach.yaml:5: hold needs a food or a container (by its handle), `stove3` is a stove",
        ),
        // A move that is neither a point nor a dwell, at its item.
        (
            PLACE.replace("  - to: [0, 0, 0.03]\n", "  - gripper: open\n"),
            "teach.yaml:11: move 2: give either",
        ),
        // An openness beyond 0..100.
        (
            PLACE.replace("gripper: open", "gripper: 140"),
            "teach.yaml:12: move 3: the gripper's openness",
        ),
        // A range given high to low.
        (PLACE.replace("[0.10, 0.14]", "[0.14, 0.10]"), "teach.yaml:9: move 1: a coordinate"),
        // A step the file format does not have.
        (PLACE.replace("start: random", "start: somewhere"), "teach.yaml:6:"),
    ];
    for (text, expected) in cases {
        let error = place(&text).unwrap_err().to_string();
        assert!(error.starts_with(expected), "expected `{expected}`, got `{error}`");
    }
}

/// Containers by their handle: `from: handle` points, a `hold` a little off the handle, a
/// `lift`, and `from: held_base` points that set the carried dish's base down on a stove.
const CARRY: &str = "\
reference: stove2
effect: set-down
setup:
  - put: { object: dish, at: [[0.38, 0.45], [0.0, 0.2]] }
  - hold: { object: dish, off: [[-0.01, 0.01], 0, 0.01] }
  - start: { lift: [0.10, 0.12] }
moves:
  - to: [0, 0, 0.08]
    from: held_base
  - to: [0, 0, 0.012]
    from: held_base
  - { dwell: 0.4, gripper: open }
  - to: [0, 0, 0.10]
    from: held_base
expect: { rests_on: { object: dish, on: stove2 } }
";

/// Taking the dish by its handle, with `target` recorded at the handle.
fn fetch_text_at_handle() -> String {
    "reference: dish\nreference_point: handle\neffect: fetched\n\
     setup: [ { put: { object: dish, at: [0.42, 0.1] } }, { start: random } ]\n\
     moves:\n  - { to: [0, 0, 0.1], from: handle, gripper: open }\n  - { to: [0, 0, 0], from: handle }\n  - { dwell: 0.4, gripper: closed }\n\
     expect: { holding: dish }\n"
        .to_owned()
}

#[test]
fn a_container_is_taught_by_its_handle_and_set_down_where_its_base_is_placed() {
    let scene = kitchen();
    let carry = Teaching::from_yaml_str(CARRY, "teach.yaml", "carry", &scene).expect("valid");
    let demos = demonstrate_taught(&scene, &carry, 0, 3, 2).expect("recorded");
    let (dish, croissant) =
        (scene.object_id("dish").expect("dish"), scene.object_id("croissant").expect("croissant"));
    for recording in &demos {
        // Carried from the table by its handle, with the croissant in it, onto stove 2.
        assert_eq!(recording.demonstration.samples[0].states["grasped"], "true");
        assert!(recording.last.rests_on(croissant, dish));
        // Held from the first sample, off its stove where the setup put it.
        assert_eq!(recording.initial.end_effector().attached(), Some(dish));
        assert!(recording.initial.object(dish).position().x < 0.46);
    }
    // Taking it: over the handle, down onto it, close.
    let fetch = "reference: dish\neffect: fetched\nsetup: [ { put: { object: dish, at: [0.42, 0.1] } }, { start: random } ]\n\
                 moves:\n  - { to: [0, 0, 0.1], from: handle, gripper: open }\n  - { to: [0, 0, 0], from: handle }\n  - { dwell: 0.4, gripper: closed }\n\
                 expect: { holding: dish }\n";
    let fetch = Teaching::from_yaml_str(fetch, "teach.yaml", "fetch", &scene).expect("valid");
    let demo = demonstrate_taught(&scene, &fetch, 0, 1, 2).expect("recorded");
    assert_eq!(demo[0].last.end_effector().attached(), Some(dish));
    // A carry records the container in the hand as `held`, from the first sample on, where
    // the world has it; a skill bound with `tool:` measures its relation from it.
    for recording in &demos {
        for (k, sample) in recording.demonstration.samples.iter().enumerate().step_by(25) {
            let (held, own) = (sample.objects[sim::demonstrator::HELD], sample.objects["dish"]);
            assert!((held - own).norm() < 1e-9, "sample {k}: held {held} is the dish {own}");
        }
    }
    assert!(
        !demo[0].demonstration.samples[0].objects.contains_key(sim::demonstrator::HELD),
        "nothing held"
    );
    // `reference_point: handle` records `target` at the handle: where the fetch closes.
    let at_handle = fetch_text_at_handle();
    let fetch = Teaching::from_yaml_str(&at_handle, "teach.yaml", "fetch", &scene).expect("valid");
    let demo = demonstrate_taught(&scene, &fetch, 0, 1, 2).expect("recorded");
    let samples = &demo[0].demonstration.samples;
    let handle = demo[0].initial.object(dish).handle().expect("a container's handle");
    assert!((samples[0].objects[sim::demonstrator::TARGET] - handle).norm() < 0.005);
    let closed = samples.iter().find(|s| s.openness < 50.0).expect("the gripper closes");
    assert!((closed.end_effector - closed.objects[sim::demonstrator::TARGET]).norm() < 0.01);
    // Without a move `from: handle`, the reference point alone needs a container.
    let on_food = at_handle
        .replace("reference: dish", "reference: croissant")
        .replace("from: handle", "from: centre");
    let error = Teaching::from_yaml_str(&on_food, "teach.yaml", "fetch", &scene).unwrap_err();
    assert!(error.to_string().contains("the reference point is its handle"), "{error}");
    // A handle needs a container; a held_base point needs something held.
    let error = Teaching::from_yaml_str(
        &CARRY.replace("reference: stove2", "reference: stove2\n# x").replace(
            "from: held_base\n  - to: [0, 0, 0.012]",
            "from: handle\n  - to: [0, 0, 0.012]",
        ),
        "teach.yaml",
        "carry",
        &scene,
    )
    .unwrap_err();
    assert!(error.to_string().contains("but `stove2` is a stove, not a container"), "{error}");
    let nothing_held =
        CARRY.replace("  - hold: { object: dish, off: [[-0.01, 0.01], 0, 0.01] }\n", "");
    let teaching =
        Teaching::from_yaml_str(&nothing_held, "teach.yaml", "carry", &scene).expect("valid");
    let error = demonstrate_taught(&scene, &teaching, 0, 1, 2).unwrap_err();
    assert!(error.to_string().contains("leaves nothing held"), "{error}");
    // A grip more than 2 cm off is refused.
    let far = CARRY.replace("off: [[-0.01, 0.01], 0, 0.01]", "off: [0.05, 0, 0]");
    let error = Teaching::from_yaml_str(&far, "teach.yaml", "carry", &scene).unwrap_err();
    assert!(error.to_string().contains("at most 2 cm"), "{error}");
}
