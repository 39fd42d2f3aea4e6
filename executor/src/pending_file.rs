//! The one output rule: a file is written under a temporary name beside its target and renamed
//! onto it only once it is complete, so a command that fails (a bad input found late, an error
//! while writing such as a full disk, Ctrl-C) never leaves half a file and never destroys the
//! file that was there. A writer killed outright (SIGKILL, a power cut) leaves its temporary
//! file; the next writer of the same target removes it once that writer is gone.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::error::{Error, Result};

/// An output file being written. Write to [`PendingFile::path`], then [`PendingFile::commit`];
/// dropped without a commit, the temporary file is removed and the target is untouched.
///
/// ```
/// let dir = tempfile::tempdir()?;
/// let target = dir.path().join("plan.txt");
/// std::fs::write(&target, "the old plan")?;
///
/// let failed = executor::pending_file::PendingFile::new(&target);
/// std::fs::write(failed.path(), "half a")?;
/// drop(failed); // an error came up before the file was complete
/// assert_eq!(std::fs::read_to_string(&target)?, "the old plan");
///
/// let done = executor::pending_file::PendingFile::new(&target);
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
    /// The temporary files that killed writers of `target` left are removed first (those of a
    /// process that no longer runs, untouched for an hour).
    pub fn new(target: &Path) -> Self {
        static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let name = target.file_name().map(|n| n.to_string_lossy()).unwrap_or_default();
        let temporary =
            target.with_file_name(format!(".{name}.{}-{n}.partial", std::process::id()));
        remove_abandoned(target);
        Self { temporary, target: target.to_path_buf(), committed: false }
    }

    /// Writes `bytes` to `target` by the rule: into a pending file, flushed to the disk, then
    /// renamed onto `target`. Returns `target`.
    ///
    /// # Errors
    /// [`Error::Write`] naming `target` (a full disk, a missing folder); `target` is untouched.
    pub fn write(target: &Path, bytes: &[u8]) -> Result<PathBuf> {
        let pending = Self::new(target);
        std::fs::File::create(pending.path())
            .and_then(|mut file| file.write_all(bytes).and_then(|()| file.sync_all()))
            .map_err(|source| Error::Write { path: target.to_path_buf(), source })?;
        pending.commit()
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

/// A temporary file untouched for this long may be another machine's or namespace's live writer
/// only if that writer stalls for an hour; younger ones are always kept.
const ABANDONED_AFTER: Duration = Duration::from_secs(3600);

/// Removes the temporary files of `target` (`.<name>.<pid>-<n>.partial`) that a killed writer
/// left: not this process's, untouched for [`ABANDONED_AFTER`], and (where `/proc` lists the
/// processes) of a process that no longer runs. Best effort: an unreadable folder keeps them.
fn remove_abandoned(target: &Path) {
    let Some(name) = target.file_name().map(|n| n.to_string_lossy().into_owned()) else {
        return;
    };
    let folder = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let Ok(entries) = std::fs::read_dir(folder) else { return };
    let prefix = format!(".{name}.");
    let proc = Path::new("/proc/self").exists();
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(writer) = file
            .to_str()
            .and_then(|f| f.strip_prefix(&prefix))
            .and_then(|f| f.strip_suffix(".partial"))
            .and_then(|f| f.split_once('-'))
            .and_then(|(pid, n)| n.parse::<u64>().ok().and(pid.parse::<u32>().ok()))
        else {
            continue;
        };
        if writer == std::process::id() {
            continue;
        }
        let old = entry
            .metadata()
            .and_then(|m| m.modified())
            .is_ok_and(|t| t.elapsed().is_ok_and(|age| age >= ABANDONED_AFTER));
        let running = proc && Path::new("/proc").join(writer.to_string()).exists();
        if old && !running {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}
