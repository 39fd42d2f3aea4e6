//! The shipped kitchen and maze files: each parses, passes the checks with its domain, survives
//! PDDL -> YAML -> PDDL, and its committed YAML twin is the same AST as the PDDL.

use std::path::{Path, PathBuf};

use planner::{Document, load::Format};

fn domains_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../domains")
}

fn pddl_files(folder: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(domains_dir().join(folder))
        .expect("the domain folder exists")
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|path| Format::from_extension(path) == Some(Format::Pddl))
        .collect();
    files.sort();
    files
}

fn load(path: &Path) -> Document {
    planner::load::load_document(path)
        .unwrap_or_else(|error| panic!("{}: {error}", path.display()))
        .0
}

fn check_folder(folder: &str, problems: &[&str], with_yaml: bool) {
    let files = pddl_files(folder);
    for problem in problems {
        assert!(
            files.iter().any(|f| f.file_stem().is_some_and(|s| s == *problem)),
            "{folder}/{problem}.pddl is shipped"
        );
    }
    for path in &files {
        let document = load(path);
        if document.problem.is_some() {
            // Loading finds domain.pddl beside the problem and runs every check.
            let (domain, problem) = planner::load(path, None)
                .unwrap_or_else(|error| panic!("{}: {error}", path.display()));
            assert_eq!(problem.domain, domain.name);
        } else {
            planner::load::load_domain(path)
                .unwrap_or_else(|error| panic!("{}: {error}", path.display()));
        }
        let written = planner::write::write_document(&document);
        let back =
            planner::parse::parse_pddl(&planner::error::Source::new("written.pddl", written))
                .expect("reparses");
        assert_eq!(back, document, "{}: PDDL round trip", path.display());
        let yaml = planner::yaml::to_yaml(&document).expect("YAML");
        let back =
            planner::yaml::parse_yaml(&planner::error::Source::new("written.yaml", yaml.clone()))
                .expect("YAML reparses");
        assert_eq!(back, document, "{}: YAML round trip", path.display());
        if with_yaml {
            let twin = path.with_extension("yaml");
            assert_eq!(
                load(&twin),
                document,
                "{} is the YAML of {}",
                twin.display(),
                path.display()
            );
            let committed = std::fs::read_to_string(&twin).expect("the YAML twin");
            assert_eq!(committed, yaml, "{} is what `planner convert` writes", twin.display());
            // A YAML problem finds domain.yaml beside it.
            if document.problem.is_some() {
                planner::load(&twin, None)
                    .unwrap_or_else(|error| panic!("{}: {error}", twin.display()));
            }
        }
    }
}

#[test]
fn kitchen_files_parse_check_and_match_their_yaml() {
    check_folder(
        "kitchen",
        &["domain", "heat_croissant", "stove_on", "croissant_in_pan", "cold_to_pan"],
        true,
    );
}

#[test]
fn maze_files_parse_and_check() {
    check_folder("maze", &["domain", "maze1", "maze2"], true);
}

#[test]
fn kitchen_vocabulary_is_what_the_executor_binds() {
    let domain =
        planner::load::load_domain(&domains_dir().join("kitchen/domain.pddl")).expect("kitchen");
    let actions: Vec<&str> = domain.actions.iter().map(|a| a.name.as_str()).collect();
    assert_eq!(
        actions,
        ["press-on", "press-off", "grasp", "pick", "release", "fetch", "set-on", "heat"]
    );
    let predicates: Vec<&str> = domain.predicates.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        predicates,
        [
            "in",
            "holding",
            "hand-empty",
            "on-stove",
            "lit",
            "controls",
            "cookware",
            "hot",
            "carrying"
        ]
    );
}

#[test]
fn maze_grid_matches_the_readme() {
    // 4 rows x 6 columns, `c<row>_<col>`; a step fact in each direction between neighbours
    // exactly when no wall separates them (README.md lists the walls).
    let walls: [(&str, &[(&str, &str)]); 2] = [
        (
            "maze1",
            &[
                ("c0_3", "c0_4"),
                ("c1_3", "c1_4"),
                ("c1_2", "c2_2"),
                ("c1_3", "c2_3"),
                ("c1_1", "c1_2"),
            ],
        ),
        (
            "maze2",
            &[
                ("c0_3", "c1_3"),
                ("c0_4", "c1_4"),
                ("c0_5", "c1_5"),
                ("c0_1", "c0_2"),
                ("c1_1", "c1_2"),
            ],
        ),
    ];
    for (maze, walls) in walls {
        let (_, problem) =
            planner::load(&domains_dir().join(format!("maze/{maze}.pddl")), None).expect(maze);
        let cells: Vec<&str> = problem
            .objects
            .iter()
            .filter(|o| o.ty.to_string() == "cell")
            .map(|o| o.name.as_str())
            .collect();
        assert_eq!(cells.len(), 24, "{maze}");
        let steps: Vec<(String, String)> = problem
            .init
            .iter()
            .filter_map(|fact| match fact {
                planner::ast::InitFact::Atom(atom) if atom.predicate.starts_with("step-") => {
                    Some((atom.terms[0].to_string(), atom.terms[1].to_string()))
                }
                _ => None,
            })
            .collect();
        // Neighbour pairs: 4 x 5 horizontal + 3 x 6 vertical = 38, each in two directions.
        assert_eq!(steps.len(), 2 * (38 - walls.len()), "{maze}");
        for (a, b) in walls {
            assert!(
                !steps.iter().any(|(x, y)| (x == a && y == b) || (x == b && y == a)),
                "{maze}: wall {a}|{b}"
            );
        }
    }
}
