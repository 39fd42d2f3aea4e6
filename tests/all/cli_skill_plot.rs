//! `planner skill plot`: the SVG parses as XML, and what it draws (arrows by network and
//! exactness, demonstrations, rollouts, coverage) is what the command says it drew and what the
//! skill holds.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use quick_xml::XmlVersion;
use quick_xml::events::Event;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
const GRASP: &str = "domains/kitchen/demos/grasp";

/// Every `<polyline>` of the SVG by (stroke, stroke-width), and the text of every `<text>`;
/// fails on anything that is not well-formed XML.
fn svg_contents(path: &Path) -> (BTreeMap<(String, String), usize>, Vec<String>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = quick_xml::Reader::from_str(&text);
    let (mut lines, mut texts, mut in_text) = (BTreeMap::new(), Vec::new(), false);
    let mut depth = 0i32;
    loop {
        match reader.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) if e.name().as_ref() == "polyline" => {
                let attr = |name: &str| {
                    e.try_get_attribute(name)
                        .unwrap()
                        .map(|a| a.normalized_value(XmlVersion::Implicit1_0).unwrap().to_string())
                };
                let key =
                    (attr("stroke").unwrap_or_default(), attr("stroke-width").unwrap_or_default());
                *lines.entry(key).or_insert(0) += 1;
            }
            Event::Start(e) => {
                depth += 1;
                in_text = e.name().as_ref() == "text";
            }
            Event::End(_) => {
                depth -= 1;
                in_text = false;
            }
            Event::Text(t) if in_text => texts.push(t.xml10_content().trim().to_string()),
            _ => {}
        }
    }
    assert_eq!(depth, 0, "every element is closed");
    (lines, texts)
}

#[test]
fn a_skill_plot_draws_the_field_demonstrations_rollouts_and_coverage_it_reports() {
    let dir = tempfile::tempdir().unwrap();
    let skill = dir.path().join("grasp.skill.json");
    let demos: Vec<_> = std::fs::read_dir(GRASP).unwrap().map(|e| e.unwrap().path()).collect();
    let learned = Command::new(PLANNER)
        .args(["learn", "--demos"])
        .args(&demos)
        .args(["--reference", "croissant", "-o"])
        .arg(&skill)
        .output()
        .unwrap();
    assert!(learned.status.success(), "{}", String::from_utf8_lossy(&learned.stderr));
    let show =
        Command::new(PLANNER).args(["skill", "show", "--json"]).arg(&skill).output().unwrap();
    let show: serde_json::Value = serde_json::from_slice(&show.stdout).unwrap();
    let effect = show["effects"][0].as_str().unwrap().to_string();
    let demos_of_effect =
        show["demos"].as_array().unwrap().iter().filter(|d| d[0] == effect.as_str()).count();
    assert!(demos_of_effect > 0, "{show}");

    let svg = dir.path().join("grasp.svg");
    let plot = |extra: &[&str]| {
        let out = Command::new(PLANNER)
            .args(["skill", "plot"])
            .arg(&skill)
            .arg("-o")
            .arg(&svg)
            .args(["--rollouts", "4", "--seed", "7", "--json"])
            .args(extra)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        (summary, svg_contents(&svg))
    };
    let (summary, (lines, texts)) = plot(&[]);
    assert_eq!(summary["effect"], effect.as_str());
    assert_eq!(summary["demonstrations"], demos_of_effect);
    let count = |stroke: &str, width: &str| {
        lines.get(&(stroke.to_string(), width.to_string())).copied().unwrap_or(0)
    };
    let arrows = |key: &str| summary["arrows"][key].as_u64().unwrap_or(0) as usize;
    assert_eq!(count("#1F77B4", "2"), arrows("coarse"), "coarse arrows");
    assert_eq!(count("#9EC6E1", "2"), arrows("coarse-pooled"), "pooled coarse arrows");
    assert_eq!(count("#FF7F0E", "2"), arrows("fine"), "fine arrows");
    assert_eq!(count("#FFC794", "2"), arrows("fine-pooled"), "pooled fine arrows");
    let drawn =
        ["coarse", "coarse-pooled", "fine", "fine-pooled"].map(arrows).iter().sum::<usize>();
    assert_eq!(
        drawn + summary["no_answer"].as_u64().unwrap() as usize,
        21 * 21,
        "one per grid point"
    );
    assert!(
        arrows("coarse") > 0 && arrows("fine") > 0,
        "both networks answer somewhere: {summary}"
    );
    assert_eq!(count("#AAAAAA", "1"), summary["no_answer"].as_u64().unwrap() as usize);
    assert_eq!(count("#000000", "2"), demos_of_effect, "one black path per demonstration");
    assert_eq!(count("#2CA02C", "2"), 4, "the rollouts");
    for kind in ["coarse", "fine"] {
        let seen = summary["coverage"][kind].as_u64().unwrap();
        assert!(seen > 0);
        let caption = format!("{kind} network: {seen} of ");
        assert!(texts.iter().any(|t| t.starts_with(&caption)), "{caption} in {texts:?}");
    }

    // Another plane and a high-level state change the field, and are checked against the skill.
    let (side, _) = plot(&["--plane", "xz", "--offset", "0.02"]);
    assert_ne!(side["arrows"], summary["arrows"]);
    let bad = Command::new(PLANNER)
        .args(["skill", "plot"])
        .arg(&skill)
        .arg("-o")
        .arg(&svg)
        .args(["--state", "nosuch=1"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(36));
    assert!(
        String::from_utf8_lossy(&bad.stderr)
            .contains("--state nosuch: the skill has no such state")
    );
}

#[test]
fn an_experiment_plot_has_a_bar_per_seed_in_each_of_its_three_panels() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("experiment.svg");
    let out = Command::new(PLANNER)
        .args(["experiment", "heat-croissant", "--runs", "3", "--seed", "4", "--json", "--plot"])
        .arg(&svg)
        .output()
        .unwrap();
    assert!(out.status.code().is_some_and(|c| c <= 1), "{}", String::from_utf8_lossy(&out.stderr));
    let summaries: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let reports = summaries[0]["reports"].as_array().unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    let (_, texts) = svg_contents(&svg);
    for seed in 4..7 {
        let label = format!("seed {seed}");
        assert_eq!(texts.iter().filter(|t| **t == label).count(), 3, "{label} under each panel");
    }
    // Bars are filled rectangles of each panel's colour; one per run where the value is
    // not zero (plotters leaves out an empty one).
    let bars = |fill: &str| text.matches(&format!("fill=\"{fill}\"")).count();
    let successes = reports.iter().filter(|r| r["goal_reached"] == true).count();
    assert_eq!(bars("#2CA02C"), successes, "a success bar per run that reached the goal");
    let with_fallback = reports
        .iter()
        .filter(|r| r["actions"].as_array().unwrap().iter().any(|a| a["fallback_movements"] != 0))
        .count();
    assert_eq!(bars("#FF7F0E"), with_fallback, "a fallback bar per run that pooled");
    for caption in ["success rate", "mean replans per run", "movements from pooled neighbour bins"]
    {
        assert!(texts.iter().any(|t| t.starts_with(caption)), "{caption}");
    }
}
