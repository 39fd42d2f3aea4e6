//! `Domain` and `Problem`: PDDL or YAML, from files (the domain found beside a problem as the
//! CLI finds it) or from strings, checked as `planner plan` checks them.

use std::path::PathBuf;
use std::sync::Arc;

use planner::error::Source;
use pyo3::prelude::*;

use crate::errors;

/// A planning domain (PDDL or YAML), checked.
#[pyclass(module = "is2l", frozen)]
#[derive(Debug, Clone)]
pub struct Domain {
    pub domain: Arc<planner::Domain>,
    pub path: Option<PathBuf>,
}

#[pymethods]
impl Domain {
    /// Reads and checks a domain file (PDDL or YAML, told by the extension or the content).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let domain = planner::load::load_domain(&path).map_err(|e| errors::from_planner(&e))?;
        Ok(Self { domain: Arc::new(domain), path: Some(path) })
    }

    /// A domain from text; `name` is the file name errors give (its extension, else the text,
    /// tells PDDL from YAML).
    #[staticmethod]
    #[pyo3(signature = (text, name = "domain.pddl"))]
    fn from_string(text: &str, name: &str) -> PyResult<Self> {
        let source = Source::new(name, text);
        let format = planner::load::Format::detect(std::path::Path::new(name), text);
        let document =
            planner::load::parse_document(&source, format).map_err(|e| errors::from_planner(&e))?;
        let Some(domain) = document.domain else {
            return Err(errors::raise(
                executor::exit::Exit::Input,
                format!(
                    "{name}: the text holds no domain; expected `(define (domain ...))` or a YAML `domain:`"
                ),
                Some(errors::Place { file: name.to_owned(), line: None, column: None }),
            ));
        };
        planner::check::check_domain(&domain, &source).map_err(|e| errors::from_planner(&e))?;
        Ok(Self { domain: Arc::new(domain), path: None })
    }

    /// The domain's name.
    #[getter]
    fn name(&self) -> &str {
        &self.domain.name
    }

    /// The file it was read from, None for a string.
    #[getter]
    fn path(&self) -> Option<PathBuf> {
        self.path.clone()
    }

    /// Its actions' names, in the order the domain declares them.
    #[getter]
    fn actions(&self) -> Vec<String> {
        self.domain.actions.iter().map(|a| a.name.clone()).collect()
    }

    /// Its predicates' names.
    #[getter]
    fn predicates(&self) -> Vec<String> {
        self.domain.predicates.iter().map(|p| p.name.clone()).collect()
    }

    fn __repr__(&self) -> String {
        format!("Domain({:?}, {} actions)", self.domain.name, self.domain.actions.len())
    }
}

/// A planning problem with its domain, checked against it.
#[pyclass(module = "is2l", frozen)]
#[derive(Debug, Clone)]
pub struct Problem {
    pub problem: Arc<planner::Problem>,
    pub domain: Domain,
    /// The problem file; its folder is the domain folder `run` reads (skills.yaml, scene.yaml,
    /// demos/). None for a string.
    pub path: Option<PathBuf>,
}

#[pymethods]
impl Problem {
    /// Reads a problem file and its domain: `domain` when given, else the one in the file,
    /// else the first of domain.pddl, <problem>-domain.pddl, ... beside it (as the CLI).
    #[staticmethod]
    #[pyo3(signature = (path, domain = None))]
    fn load(path: PathBuf, domain: Option<PathBuf>) -> PyResult<Self> {
        let (d, p) =
            planner::load(&path, domain.as_deref()).map_err(|e| errors::from_planner(&e))?;
        let domain_path = domain.or_else(|| planner::load::locate_domain(&path));
        Ok(Self {
            problem: Arc::new(p),
            domain: Domain { domain: Arc::new(d), path: domain_path },
            path: Some(path),
        })
    }

    /// A problem from text, with its domain (a `Domain`, the domain's text, or None when the
    /// text holds both). `name` and `domain_name` are the file names errors give.
    #[staticmethod]
    #[pyo3(signature = (text, domain = None, name = "problem.pddl", domain_name = "domain.pddl"))]
    fn from_string(
        text: &str,
        domain: Option<&Bound<'_, PyAny>>,
        name: &str,
        domain_name: &str,
    ) -> PyResult<Self> {
        let source = Source::new(name, text);
        let given = match domain {
            Some(d) => Some(if let Ok(d) = d.cast::<Domain>() {
                DomainGiven::Parsed(d.get().clone())
            } else {
                DomainGiven::Text(d.extract::<String>().map_err(|_| {
                    errors::config("domain must be a Domain, the domain's text, or None")
                })?)
            }),
            None => None,
        };
        match given {
            Some(DomainGiven::Parsed(domain)) => {
                let format = planner::load::Format::detect(std::path::Path::new(name), text);
                let document = planner::load::parse_document(&source, format)
                    .map_err(|e| errors::from_planner(&e))?;
                let Some(problem) = document.problem else {
                    return Err(errors::raise(
                        executor::exit::Exit::Input,
                        format!(
                            "{name}: the text holds no problem; expected `(define (problem ...))` or a YAML `problem:`"
                        ),
                        Some(errors::Place { file: name.to_owned(), line: None, column: None }),
                    ));
                };
                planner::check::check_problem(&domain.domain, &problem, &source)
                    .map_err(|e| errors::from_planner(&e))?;
                Ok(Self { problem: Arc::new(problem), domain, path: None })
            }
            Some(DomainGiven::Text(domain_text)) => {
                let domain_source = Source::new(domain_name, domain_text);
                let (d, p) = planner::load::load_sources(&source, Some(&domain_source))
                    .map_err(|e| errors::from_planner(&e))?;
                Ok(Self {
                    problem: Arc::new(p),
                    domain: Domain { domain: Arc::new(d), path: None },
                    path: None,
                })
            }
            None => {
                let (d, p) = planner::load::load_sources(&source, None)
                    .map_err(|e| errors::from_planner(&e))?;
                Ok(Self {
                    problem: Arc::new(p),
                    domain: Domain { domain: Arc::new(d), path: None },
                    path: None,
                })
            }
        }
    }

    /// The problem's name.
    #[getter]
    fn name(&self) -> &str {
        &self.problem.name
    }

    /// Its domain.
    #[getter]
    fn domain(&self) -> Domain {
        self.domain.clone()
    }

    /// The file it was read from, None for a string.
    #[getter]
    fn path(&self) -> Option<PathBuf> {
        self.path.clone()
    }

    /// Its objects' names.
    #[getter]
    fn objects(&self) -> Vec<String> {
        self.problem.objects.iter().map(|o| o.name.clone()).collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Problem({:?} of domain {:?}, {} objects)",
            self.problem.name,
            self.domain.domain.name,
            self.problem.objects.len()
        )
    }
}

/// What `Problem.from_string` was given as its domain.
enum DomainGiven {
    Parsed(Domain),
    Text(String),
}

impl Problem {
    /// The problem file, for what needs a domain folder (runs, experiments).
    pub fn file(&self, what: &str) -> PyResult<&std::path::Path> {
        self.path.as_deref().ok_or_else(|| {
            errors::config(format!(
                "{what} needs a problem read from a file (Problem.load): its folder holds \
                 skills.yaml, perception.yaml, scene.yaml and demos/"
            ))
        })
    }
}

/// The MuJoCo model (MJCF) of the scene of a problem's domain folder, as the physics world
/// builds it: load it with `mujoco.MjModel.from_xml_string` to write a world in Python.
#[pyfunction]
pub fn mujoco_model(problem: PathBuf) -> PyResult<String> {
    let folder = executor::DomainFolder::of_problem(&problem, None);
    let scene_path =
        folder.scene().map_err(|e| errors::from_executor(&executor::Error::from(e)))?;
    let scene = sim::Scene::from_yaml_file(&scene_path)
        .map_err(|e| errors::from_executor(&executor::Error::from(e)))?;
    Ok(physics::Model::of(&scene).xml().to_owned())
}
