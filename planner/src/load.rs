//! Loading domains and problems from files: the format from the extension (or the content), the
//! domain found beside the problem as Fast Downward's driver finds it, and the semantic checks.

use std::path::{Path, PathBuf};

use crate::ast::{Document, Domain, Problem};
use crate::check::{check_domain, check_problem};
use crate::error::{Error, Source};
use crate::parse::parse_pddl;
use crate::yaml::parse_yaml;

/// The two file formats of domains and problems.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// PDDL, IPC syntax (`.pddl`).
    Pddl,
    /// The YAML form of the same AST (`.yaml`, `.yml`).
    Yaml,
}

impl Format {
    /// The format a path's extension names, if it names one.
    pub fn from_extension(path: &Path) -> Option<Format> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "pddl" => Some(Format::Pddl),
            "yaml" | "yml" => Some(Format::Yaml),
            _ => None,
        }
    }

    /// The format of `path`: its extension, or else its content (PDDL starts with `(` once
    /// comments are skipped).
    pub fn detect(path: &Path, text: &str) -> Format {
        Format::from_extension(path).unwrap_or_else(|| {
            let first = text
                .lines()
                .map(str::trim_start)
                .find(|l| !l.is_empty() && !l.starts_with(';') && !l.starts_with('#'));
            if first.is_some_and(|l| l.starts_with('(')) { Format::Pddl } else { Format::Yaml }
        })
    }
}

/// Reads a file as text, refusing binary data.
pub fn read_source(path: &Path) -> Result<Source, Error> {
    let name = path.display().to_string();
    match located_text::read(path) {
        Ok(text) => Ok(Source::new(name, text)),
        Err(located_text::ReadError::Io(source)) => {
            Err(Error::Io { path: path.to_owned(), source })
        }
        Err(located_text::ReadError::NotUtf8(at)) => {
            Err(Error::NotText { file: name, line: at.line, column: at.column, offset: at.offset })
        }
    }
}

/// Parses a source in the given format.
pub fn parse_document(source: &Source, format: Format) -> Result<Document, Error> {
    match format {
        Format::Pddl => parse_pddl(source),
        Format::Yaml => parse_yaml(source),
    }
}

/// Reads and parses one file (no semantic checks): its document and its source.
pub fn load_document(path: &Path) -> Result<(Document, Source), Error> {
    let source = read_source(path)?;
    let document = parse_document(&source, Format::detect(path, source.text()))?;
    Ok((document, source))
}

/// Loads and checks a domain file (a file holding a domain and a problem is accepted).
pub fn load_domain(path: &Path) -> Result<Domain, Error> {
    let (document, source) = load_document(path)?;
    let domain = document.domain.ok_or_else(|| Error::Definition {
        file: source.name().to_owned(),
        message: "the file holds no domain; expected `(define (domain ...))` or a YAML `domain:`"
            .to_owned(),
    })?;
    check_domain(&domain, &source)?;
    Ok(domain)
}

/// The domain files Fast Downward's driver looks for beside a problem, in order, for the
/// problem's own format first and then the other.
pub fn domain_candidates(problem_path: &Path) -> Vec<PathBuf> {
    let dir = problem_path.parent().unwrap_or(Path::new(""));
    let file = problem_path.file_name().and_then(|f| f.to_str()).unwrap_or_default();
    let stem = problem_path.file_stem().and_then(|f| f.to_str()).unwrap_or_default();
    let prefix: String = stem.chars().take(3).collect();
    let family = |ext: &str| {
        vec![
            format!("domain.{ext}"),
            format!("{stem}-domain.{ext}"),
            format!("{prefix}-domain.{ext}"),
            format!("domain_{stem}.{ext}"),
        ]
    };
    let mut names = match Format::from_extension(problem_path) {
        Some(Format::Yaml) => [family("yaml"), family("yml"), family("pddl")].concat(),
        _ => [family("pddl"), family("yaml"), family("yml")].concat(),
    };
    // `domain_<file>` as Fast Downward writes it, when the problem has another extension.
    names.push(format!("domain_{file}"));
    let mut out: Vec<PathBuf> = Vec::new();
    for name in names {
        let path = dir.join(name);
        if path != problem_path && !out.contains(&path) {
            out.push(path);
        }
    }
    out
}

/// The domain files of a domain folder when no problem is named (`planner learn --domain DIR`):
/// the first name of each format's family in [`domain_candidates`], PDDL first.
pub fn folder_domain_candidates(dir: &Path) -> Vec<PathBuf> {
    ["pddl", "yaml", "yml"].iter().map(|ext| dir.join(format!("domain.{ext}"))).collect()
}

/// The domain file a problem without its own domain uses: the first of [`domain_candidates`]
/// that exists.
pub fn locate_domain(problem_path: &Path) -> Option<PathBuf> {
    domain_candidates(problem_path).into_iter().find(|p| p.is_file())
}

/// Loads a problem and its domain, and checks both.
///
/// The domain is `domain_path` when given; else the domain in the problem's own file, if it
/// holds one; else the first of [`domain_candidates`] that exists.
///
/// ```
/// use std::path::Path;
///
/// // domain.pddl is found beside the problem.
/// let (domain, problem) = planner::load(Path::new("../domains/kitchen/heat_croissant.pddl"), None)?;
/// assert_eq!(domain.name, "kitchen");
/// assert_eq!(problem.domain, "kitchen");
/// # Ok::<(), planner::Error>(())
/// ```
pub fn load(problem_path: &Path, domain_path: Option<&Path>) -> Result<(Domain, Problem), Error> {
    let (document, problem_source) = load_document(problem_path)?;
    let Some(problem) = document.problem else {
        return Err(Error::Definition {
            file: problem_source.name().to_owned(),
            message: if document.domain.is_some() {
                "the file holds a domain but no problem; expected a problem file (`(define (problem ...))` or a YAML `problem:`)".to_owned()
            } else {
                "the file holds no problem; expected `(define (problem ...))` or a YAML `problem:`"
                    .to_owned()
            },
        });
    };
    let (domain, domain_source) = match (domain_path, document.domain) {
        (Some(path), _) => domain_from(path)?,
        (None, Some(domain)) => (domain, problem_source.clone()),
        (None, None) => match locate_domain(problem_path) {
            Some(path) => domain_from(&path)?,
            None => {
                let tried = domain_candidates(problem_path);
                return Err(Error::DomainNotFound { problem: problem_path.to_owned(), tried });
            }
        },
    };
    check_domain(&domain, &domain_source)?;
    check_problem(&domain, &problem, &problem_source)?;
    Ok((domain, problem))
}

/// [`load`] from texts instead of files (a notebook's string, a generated task): the problem's
/// source, and the domain's when the problem's text holds none. Each source's name is the file
/// name errors give; its format is told by the name's extension, else by the text.
///
/// ```
/// use planner::{error::Source, load::load_sources};
///
/// let domain = Source::new("d.pddl", "(define (domain d) (:predicates (on))
///     (:action switch :parameters () :precondition (and) :effect (on)))");
/// let problem = Source::new("p.pddl", "(define (problem p) (:domain d) (:init) (:goal (on)))");
/// let (domain, problem) = load_sources(&problem, Some(&domain))?;
/// assert_eq!((domain.name.as_str(), problem.name.as_str()), ("d", "p"));
/// # Ok::<(), planner::Error>(())
/// ```
pub fn load_sources(
    problem_source: &Source,
    domain_source: Option<&Source>,
) -> Result<(Domain, Problem), Error> {
    let parse = |source: &Source| {
        parse_document(source, Format::detect(Path::new(source.name()), source.text()))
    };
    let document = parse(problem_source)?;
    let Some(problem) = document.problem else {
        return Err(Error::Definition {
            file: problem_source.name().to_owned(),
            message:
                "the text holds no problem; expected `(define (problem ...))` or a YAML `problem:`"
                    .to_owned(),
        });
    };
    let (domain, source) = match (domain_source, document.domain) {
        (Some(source), _) => match parse(source)?.domain {
            Some(domain) => (domain, source),
            None => {
                return Err(Error::Definition {
                    file: source.name().to_owned(),
                    message: "the text holds no domain; expected `(define (domain ...))` or a YAML `domain:`"
                        .to_owned(),
                });
            }
        },
        (None, Some(domain)) => (domain, problem_source),
        (None, None) => {
            return Err(Error::Definition {
                file: problem_source.name().to_owned(),
                message: "the text holds a problem but no domain, and none was given".to_owned(),
            });
        }
    };
    check_domain(&domain, source)?;
    check_problem(&domain, &problem, problem_source)?;
    Ok((domain, problem))
}

fn domain_from(path: &Path) -> Result<(Domain, Source), Error> {
    let (document, source) = load_document(path)?;
    match document.domain {
        Some(domain) => Ok((domain, source)),
        None => Err(Error::Definition {
            file: source.name().to_owned(),
            message:
                "the file holds no domain; expected `(define (domain ...))` or a YAML `domain:`"
                    .to_owned(),
        }),
    }
}
