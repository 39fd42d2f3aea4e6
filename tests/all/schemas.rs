//! `planner schema KIND` prints the JSON Schema of a YAML file kind, generated from the types its
//! loader reads; the copies in `docs/schema/` (which editors and `ci/validate_schemas.py` use)
//! are those outputs. `UPDATE_SCHEMAS=1 cargo test -p planner-cli --test all schemas` rewrites
//! them after a change to the file formats.

use assert_cmd::Command;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

#[test]
fn the_committed_schemas_are_the_generated_ones() {
    for kind in ["scene", "skills", "perception", "perturbation", "teach", "robot"] {
        let out = planner().args(["schema", kind]).output().expect("run");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let generated = String::from_utf8(out.stdout).expect("UTF-8");
        let schema: serde_json::Value = serde_json::from_str(&generated).expect("JSON");
        assert_eq!(schema["type"], "object", "{kind}");
        assert_eq!(schema["additionalProperties"], false, "{kind}: unknown keys are errors");
        let path = format!("{}/docs/schema/{kind}.schema.json", env!("CARGO_MANIFEST_DIR"));
        if std::env::var_os("UPDATE_SCHEMAS").is_some() {
            std::fs::write(&path, &generated).expect("write");
        }
        let committed = std::fs::read_to_string(&path).expect("committed schema");
        assert!(
            committed == generated,
            "{path} is stale: run UPDATE_SCHEMAS=1 cargo test -p planner-cli --test all schemas"
        );
    }
}

#[test]
fn an_unknown_kind_is_a_usage_error() {
    planner().args(["schema", "recipe"]).assert().code(2);
}
