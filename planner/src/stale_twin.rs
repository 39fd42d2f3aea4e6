//! A domain or problem file with a newer twin in the other format beside it (`domain.yaml`
//! older than `domain.pddl`): `planner convert` wrote the twin once, the user edited one of
//! them, and a problem in the other format would still load the old one without a word.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use crate::load::Format;

/// `path` and a twin of it in the other format, modified later.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StaleTwin {
    /// The file that is read.
    pub used: PathBuf,
    /// Its newer twin.
    pub newer: PathBuf,
}

impl std::fmt::Display for StaleTwin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} is older than {} beside it and may be stale: it is the one read; convert the newer \
             one again (`planner convert {} -o {}`) or delete one of them",
            self.used.display(),
            self.newer.display(),
            self.newer.display(),
            self.used.display()
        )
    }
}

/// The newer twin of `path` (same folder and stem, the other format's extension: `.pddl` for a
/// `.yaml` or `.yml`, and the reverse) when there is one and it holds another domain or problem
/// (a twin that is only newer, as after a fresh checkout, is not stale).
///
/// ```
/// # let dir = tempfile::tempdir()?;
/// let yaml = dir.path().join("domain.yaml");
/// let pddl = dir.path().join("domain.pddl");
/// std::fs::write(&yaml, "domain: {name: d}")?;
/// std::fs::write(&pddl, "(define (domain e))")?;
/// let old = std::time::SystemTime::now() - std::time::Duration::from_secs(60);
/// std::fs::File::options().write(true).open(&yaml)?.set_modified(old)?;
/// assert_eq!(planner::stale_twin::stale_twin(&yaml).map(|t| t.newer), Some(pddl.clone()));
/// assert_eq!(planner::stale_twin::stale_twin(&pddl), None); // the YAML twin is older
/// std::fs::write(&pddl, "(define (domain d))")?; // the same domain again
/// assert_eq!(planner::stale_twin::stale_twin(&yaml), None);
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn stale_twin(path: &Path) -> Option<StaleTwin> {
    let others: &[&str] = match Format::from_extension(path)? {
        Format::Pddl => &["yaml", "yml"],
        Format::Yaml => &["pddl"],
    };
    let modified = |p: &Path| -> Option<SystemTime> { std::fs::metadata(p).ok()?.modified().ok() };
    let used_at = modified(path)?;
    others.iter().map(|ext| path.with_extension(ext)).find_map(|twin| {
        // Times alone would warn on every fresh clone (checkout order sets them); only a twin
        // that says something else counts.
        let differs = || match (crate::load::load_document(path), crate::load::load_document(&twin))
        {
            (Ok((a, _)), Ok((b, _))) => a != b,
            _ => true,
        };
        (modified(&twin)? > used_at && differs())
            .then(|| StaleTwin { used: path.to_owned(), newer: twin })
    })
}
