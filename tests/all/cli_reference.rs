//! docs/cli.md carries every subcommand's `--help` as the binary prints it: this test fails when
//! a flag changed and the reference did not. `PLANNER_UPDATE_DOCS=1 cargo test --test all
//! cli_reference` rewrites the blocks from the binary instead (then review the diff).

use std::path::Path;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
const REFERENCE: &str = "docs/cli.md";

/// The `--help` of `planner WORDS...`, as a user's shell shows it when not a terminal.
fn help(words: &[&str]) -> String {
    let out = std::process::Command::new(PLANNER)
        .args(words)
        .arg("--help")
        .env_remove("COLUMNS")
        .output()
        .expect("the planner runs");
    assert!(
        out.status.success(),
        "planner {words:?} --help: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("help is UTF-8")
}

/// Each `## \`planner WORDS\`` section's first ```text block: (words, start, end) as byte offsets
/// of the block's body.
fn help_blocks(doc: &str) -> Vec<(String, usize, usize)> {
    let mut blocks = Vec::new();
    let mut rest = 0;
    while let Some(heading) = doc[rest..].find("\n## `planner ") {
        let start = rest + heading + "\n## `planner ".len();
        let Some(close) = doc[start..].find('`') else { break };
        let words = doc[start..start + close].to_string();
        let next_section = doc[start..].find("\n## ").map_or(doc.len(), |i| start + i);
        rest = next_section;
        let Some(open) = doc[start..next_section].find("```text\n") else { continue };
        let body = start + open + "```text\n".len();
        let end = body + doc[body..].find("```\n").expect("every text block is closed");
        blocks.push((words, body, end));
    }
    blocks
}

#[test]
fn the_cli_reference_holds_every_subcommands_help_as_printed() {
    let path = Path::new(REFERENCE);
    let doc = std::fs::read_to_string(path).expect("docs/cli.md");
    let blocks = help_blocks(&doc);
    assert!(blocks.len() >= 12, "{} help blocks found in {REFERENCE}", blocks.len());
    let update = std::env::var_os("PLANNER_UPDATE_DOCS").is_some();
    let mut updated = doc.clone();
    let mut stale = Vec::new();
    // From the end, so earlier offsets stay valid while blocks are replaced.
    for (words, body, end) in blocks.iter().rev() {
        let printed = help(&words.split(' ').collect::<Vec<_>>());
        if doc[*body..*end] != printed {
            stale.push(words.clone());
            updated.replace_range(*body..*end, &printed);
        }
    }
    if update {
        std::fs::write(path, updated).expect("docs/cli.md is written");
        return;
    }
    assert!(
        stale.is_empty(),
        "docs/cli.md differs from --help for: planner {} (PLANNER_UPDATE_DOCS=1 rewrites it)",
        stale.join(", planner ")
    );
}

#[test]
fn every_subcommand_has_its_section_in_the_cli_reference() {
    let doc = std::fs::read_to_string(REFERENCE).expect("docs/cli.md");
    let documented: Vec<String> = help_blocks(&doc).into_iter().map(|(w, _, _)| w).collect();
    let top = help(&[]);
    let commands = top
        .split("Commands:\n")
        .nth(1)
        .expect("planner --help lists its commands")
        .split("\n\n")
        .next()
        .unwrap_or_default();
    // A command's line is indented by two; its wrapped description, deeper.
    for line in commands.lines().filter(|l| l.starts_with("  ") && !l.starts_with("   ")) {
        let Some(name) = line.split_whitespace().next() else { continue };
        if name == "help" {
            continue;
        }
        assert!(
            documented.iter().any(|w| w == name || w.starts_with(&format!("{name} "))),
            "planner {name} has no section in docs/cli.md"
        );
    }
}
