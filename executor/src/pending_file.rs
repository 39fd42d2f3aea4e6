//! The one output rule: a file is written under a temporary name beside its target and renamed
//! onto it only once it is complete, so a command that fails (a bad input found late, an error
//! while writing, Ctrl-C) never leaves half a file and never destroys the file that was there.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// An output file being written. Write to [`PendingFile::path`], then [`PendingFile::commit`];
/// dropped without a commit, the temporary file is removed and the target is untouched.
///
/// ```
/// let dir = tempfile::tempdir()?;
/// let target = dir.path().join("plan.txt");
/// std::fs::write(&target, "the old plan")?;
///
/// let failed = executor::PendingFile::new(&target);
/// std::fs::write(failed.path(), "half a")?;
/// drop(failed); // an error came up before the file was complete
/// assert_eq!(std::fs::read_to_string(&target)?, "the old plan");
///
/// let done = executor::PendingFile::new(&target);
/// std::fs::write(done.path(), "the new plan")?;
/// done.commit()?;
/// assert_eq!(std::fs::read_to_string(&target)?, "the new plan");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct PendingFile {
    temporary: PathBuf,
    target: PathBuf,
    committed: bool,
}

impl PendingFile {
    /// A pending file for `target`, at a name no other writer uses (process id and a counter).
    pub fn new(target: &Path) -> Self {
        static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let name = target.file_name().map(|n| n.to_string_lossy()).unwrap_or_default();
        let temporary =
            target.with_file_name(format!(".{name}.{}-{n}.partial", std::process::id()));
        Self { temporary, target: target.to_path_buf(), committed: false }
    }

    /// Where to write now.
    pub fn path(&self) -> &Path {
        &self.temporary
    }

    /// The file it will become.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Renames the written file onto its target; returns the target.
    pub fn commit(mut self) -> Result<PathBuf> {
        std::fs::rename(&self.temporary, &self.target)
            .map_err(|source| Error::Write { path: self.target.clone(), source })?;
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if !self.committed {
            // Best effort: the temporary may not exist yet.
            let _ = std::fs::remove_file(&self.temporary);
        }
    }
}
