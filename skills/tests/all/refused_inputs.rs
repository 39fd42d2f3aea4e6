//! Inputs that once crashed, hung or were taken at face value (issue 14) are refused with a typed
//! error naming the parameter, the file and the record or field.

use crate::common;

use std::path::Path;

use common::*;
use skills::{
    Demonstration, Error, Skill, SkillConfig, evaluation::EvalConfig, rollout::RolloutConfig,
};

/// A skill learned quickly: two reaches, few waypoints, small vicinities.
fn small_skill() -> Skill {
    let demos = reach_demos(2, 3, "reached");
    let config = SkillConfig::builder("croissant")
        .states(["grasped"])
        .waypoints(4)
        .coarse(4, 0.40)
        .fine(3, 0.20)
        .build()
        .expect("config");
    Skill::learn(&demos, &config).expect("learn")
}

/// The byte offset of the first chunk record (opcode 0x06) of an MCAP file.
fn first_chunk(bytes: &[u8]) -> usize {
    let mut offset = 8;
    loop {
        let length = u64::from_le_bytes(bytes[offset + 1..offset + 9].try_into().expect("8 bytes"));
        if bytes[offset] == 0x06 {
            return offset;
        }
        offset += 9 + length as usize;
    }
}

#[test]
fn an_mcap_chunk_with_a_corrupted_uncompressed_size_is_refused_before_allocating() {
    let mut bytes = reach_demos(1, 1, "reached")[0].to_mcap_bytes().expect("bytes");
    let chunk = first_chunk(&bytes);
    // uncompressed_size follows the record prefix (9 bytes) and two time stamps (16 bytes).
    let at = chunk + 9 + 16;
    bytes[at..at + 8].copy_from_slice(&7_359_493_657_267_810_361u64.to_le_bytes());
    let err = Demonstration::from_mcap_bytes(&bytes, Path::new("bad.mcap")).expect_err("corrupt");
    assert!(
        matches!(&err, Error::McapRecordSize { field: "chunk uncompressed_size", offset, .. }
            if *offset == chunk as u64),
        "{err}"
    );
    assert!(err.to_string().starts_with("bad.mcap: not a valid MCAP file: record"), "{err}");
}

#[test]
fn an_mcap_record_longer_than_the_file_is_refused() {
    let mut bytes = reach_demos(1, 1, "reached")[0].to_mcap_bytes().expect("bytes");
    // The first record's length (after the 8-byte magic and its opcode).
    bytes[9..17].copy_from_slice(&u64::MAX.to_le_bytes());
    let err = Demonstration::from_mcap_bytes(&bytes, Path::new("long.mcap")).expect_err("corrupt");
    assert!(
        matches!(&err, Error::McapRecordSize { field: "record length", index: 0, .. }),
        "{err}"
    );
    let mut bytes = reach_demos(1, 1, "reached")[0].to_mcap_bytes().expect("bytes");
    let chunk = first_chunk(&bytes);
    bytes[chunk + 1..chunk + 9].copy_from_slice(&u64::MAX.to_le_bytes());
    let err = Demonstration::from_mcap_bytes(&bytes, Path::new("long.mcap")).expect_err("corrupt");
    assert!(matches!(&err, Error::McapRecordSize { field: "record length", .. }), "{err}");
}

#[test]
fn learning_flags_have_upper_bounds() {
    let out_of_range = |builder: skills::config::SkillConfigBuilder, name: &str| {
        let err = builder.build().expect_err(name);
        assert!(matches!(&err, Error::OutOfRange { parameter, .. } if *parameter == name), "{err}");
    };
    out_of_range(SkillConfig::builder("o").waypoints(1_000_000), "waypoints");
    out_of_range(SkillConfig::builder("o").neighbours(65_535), "neighbours");
    out_of_range(SkillConfig::builder("o").demo_move_weight(u32::MAX), "demo_move_weight");
    out_of_range(SkillConfig::builder("o").coarse(8, 1e300), "coarse.side");
    out_of_range(SkillConfig::builder("o").prior(1e300), "prior");
}

#[test]
fn evaluation_parameters_have_ranges() {
    let skill = small_skill();
    let refused = |config: EvalConfig, name: &str| {
        let err = skills::evaluation::evaluate(&skill, &config).expect_err(name);
        assert!(matches!(&err, Error::OutOfRange { parameter, .. } if *parameter == name), "{err}");
    };
    refused(EvalConfig { spread: 1e308, ..EvalConfig::default() }, "spread");
    refused(EvalConfig { starts: 0, ..EvalConfig::default() }, "starts");
    refused(EvalConfig { starts: 1_000_000, ..EvalConfig::default() }, "starts");
    let rollout = RolloutConfig { max_moves: usize::MAX, ..RolloutConfig::default() };
    refused(EvalConfig { rollout, ..EvalConfig::default() }, "max_moves");
}

#[test]
fn the_reference_object_is_inferred_only_when_unambiguous() {
    let demos = reach_demos(1, 1, "reached");
    assert_eq!(
        skills::config_from_demos::reference_object(&demos).expect("one object"),
        "croissant"
    );
    let mut two = demos.clone();
    for sample in &mut two[0].samples {
        sample.objects.insert("dish".to_owned(), OBJECT);
    }
    let err = skills::config_from_demos::reference_object(&two).expect_err("two objects");
    assert!(matches!(&err, Error::AmbiguousReference { objects } if objects.len() == 2), "{err}");
    assert!(matches!(
        skills::config_from_demos::reference_object(&[]),
        Err(Error::NoReferenceObject)
    ));
}

/// `Skill::from_json` of the skill file with `edit` applied to its JSON value.
fn load_edited(edit: impl FnOnce(&mut serde_json::Value)) -> Error {
    let mut value: serde_json::Value =
        serde_json::from_str(&small_skill().to_json().expect("json")).expect("parses");
    edit(&mut value);
    let text = serde_json::to_string(&value).expect("json");
    Skill::from_json(&text, Path::new("edited.skill.json")).expect_err("refused")
}

#[test]
fn a_skill_file_with_values_out_of_range_is_refused_with_its_field() {
    let err = load_edited(|v| v["demos"][0]["start_openness"] = 1e308.into());
    assert!(
        matches!(&err, Error::SkillFileValue { field, .. } if field == "demos[0].start_openness"),
        "{err}"
    );
    assert!(err.to_string().starts_with("edited.skill.json: "), "{err}");
    let err = load_edited(|v| v["demos"][1]["path_length"] = (-1.0).into());
    assert!(
        matches!(&err, Error::SkillFileValue { field, .. } if field == "demos[1].path_length"),
        "{err}"
    );
}

#[test]
fn a_skill_file_with_impossible_counts_is_refused() {
    let row = |v: &mut serde_json::Value| -> serde_json::Value {
        v["networks"]["coarse"]["cpds"][0]["rows"][0]["counts"].clone()
    };
    let err = load_edited(|v| {
        let mut counts = row(v);
        counts[0] = 99_999_999.into();
        v["networks"]["coarse"]["cpds"][0]["rows"][0]["counts"] = counts;
    });
    assert!(err.to_string().contains("coarse network: CPD `move_dist`: the counts sum"), "{err}");
    let err = load_edited(|v| {
        let zeros: Vec<u32> = vec![0; row(v).as_array().map_or(0, Vec::len)];
        v["networks"]["coarse"]["cpds"][0]["rows"][0]["counts"] = zeros.into();
    });
    assert!(err.to_string().contains("every count is 0"), "{err}");
    // A table whose size does not follow from the config.
    let err = load_edited(|v| {
        let mut counts = row(v);
        counts.as_array_mut().expect("array").push(1.into());
        v["networks"]["coarse"]["cpds"][0]["rows"][0]["counts"] = counts;
    });
    assert!(err.to_string().contains("row 0"), "{err}");
}

#[test]
fn recorded_target_is_the_reference_among_several_objects() {
    let mut demos = reach_demos(1, 1, "reached");
    for sample in &mut demos[0].samples {
        let croissant = sample.objects["croissant"];
        sample.objects.insert(skills::config_from_demos::REFERENCE_OBJECT.to_owned(), croissant);
    }
    assert_eq!(
        skills::config_from_demos::reference_object(&demos).expect("target recorded"),
        "target"
    );
}

#[test]
fn a_reference_the_demonstrations_do_not_end_at_is_doubted() {
    // The croissant stands somewhere else in each demonstration (the whole demonstration moved
    // with it); a stove stays put. The grasps end at the croissant, not at a fixed place.
    let stove = nalgebra::Vector3::new(0.7, 0.3, 0.0);
    let mut demos = skills::synthetic::grasp_demos(4, 3);
    for (k, demo) in demos.iter_mut().enumerate() {
        let shift = nalgebra::Vector3::new(0.05 * k as f64, -0.04 * k as f64, 0.0);
        for sample in &mut demo.samples {
            sample.end_effector += shift;
            for position in sample.objects.values_mut() {
                *position += shift;
            }
            sample.objects.insert("stove".to_owned(), stove);
        }
    }
    assert_eq!(skills::config_from_demos::check_reference(&demos, "croissant"), None);
    let doubt =
        skills::config_from_demos::check_reference(&demos, "stove").expect("the stove is doubted");
    assert_eq!(doubt.likely, "croissant");
    assert!(doubt.given_spread > 0.05 && doubt.likely_spread < 0.01, "{doubt}");
    assert!(doubt.to_string().contains("probably `croissant`"), "{doubt}");
    // A single demonstration per effect cannot tell.
    assert_eq!(skills::config_from_demos::check_reference(&demos[..1], "stove"), None);
}
