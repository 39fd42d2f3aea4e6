//! Long calls that Ctrl-C can stop. The work runs on a worker thread with the GIL released;
//! the calling thread, Python's main thread in a script or notebook, wakes every 50 ms to run
//! Python's signal handlers. A `KeyboardInterrupt` (or any exception a handler raises) sets
//! the work's stop flag, which the planner, the learning and the run loop poll as they poll
//! the CLI's SIGINT flag; once the work has stopped, the exception is raised.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use pyo3::prelude::*;

/// How often the calling thread runs Python's signal handlers.
const POLL: Duration = Duration::from_millis(50);

/// Stop flags of calls that ended, for the next calls: the libraries take `&'static` flags (the
/// CLI's live as long as the process), so each is leaked once and reused, one per call running
/// at the same time.
static FREE_FLAGS: Mutex<Vec<&'static AtomicBool>> = Mutex::new(Vec::new());

fn take_flag() -> &'static AtomicBool {
    let reused = FREE_FLAGS.lock().ok().and_then(|mut free| free.pop());
    let flag = reused.unwrap_or_else(|| Box::leak(Box::new(AtomicBool::new(false))));
    flag.store(false, Ordering::SeqCst);
    flag
}

fn give_back(flag: &'static AtomicBool) {
    if let Ok(mut free) = FREE_FLAGS.lock() {
        free.push(flag);
    }
}

/// Runs `work(stop)` off the GIL on a worker thread; `Err` is the exception a signal handler
/// raised meanwhile (`KeyboardInterrupt`), raised after `work` has stopped. A panic in `work`
/// is a bug: it becomes `is2l.InternalError` (code 35), as the CLI reports a caught panic.
pub fn interruptible<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&'static AtomicBool) -> T + Send,
{
    let stop = take_flag();
    let (result, interrupted) = py.detach(|| {
        std::thread::scope(|scope| {
            let (done, finished) = mpsc::channel::<()>();
            let worker = scope.spawn(move || {
                let out = work(stop);
                let _ = done.send(());
                out
            });
            let mut interrupted: Option<PyErr> = None;
            while let Err(mpsc::RecvTimeoutError::Timeout) = finished.recv_timeout(POLL) {
                if interrupted.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    stop.store(true, Ordering::SeqCst);
                    interrupted = Some(e);
                }
            }
            (worker.join(), interrupted)
        })
    });
    give_back(stop);
    if let Some(e) = interrupted {
        return Err(e);
    }
    result.map_err(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic".to_owned());
        crate::errors::internal(format!("a bug in is2l: {what}"))
    })
}
