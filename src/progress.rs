//! Progress of long work on a terminal: learning the skills a first run needs (seconds with
//! nothing else to see). Quiet when stderr is no terminal (a pipe, a log, a test) or under
//! `--json`, where a script reads the output.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};

use crate::exit::Failure;

/// Whether progress may be drawn: stderr is a terminal and the command was not asked for JSON.
pub fn shown(json: bool) -> bool {
    !json && std::io::stderr().is_terminal()
}

/// [`executor::Executor::load`] with a bar while a skill no cache holds is learned; the bar
/// appears only then, and is cleared when loading ends.
pub fn load_executor(
    problem: &Path,
    domain: Option<&Path>,
    reader: &executor::demo_reader::DemoReader,
    stop: skills::stop::Stop,
    json: bool,
) -> Result<executor::Executor, Failure> {
    let mut bar: Option<ProgressBar> = None;
    let show = shown(json);
    let loaded =
        executor::Executor::load_with(problem, domain, reader, stop, &mut |skill, done, total| {
            if !show {
                return;
            }
            let bar = bar.get_or_insert_with(|| {
                let bar = ProgressBar::new(total as u64);
                if let Ok(style) = ProgressStyle::with_template(
                    "learning {msg:12} [{bar:30}] {pos}/{len} ({elapsed})",
                ) {
                    bar.set_style(style);
                }
                bar
            });
            bar.set_message(skill.to_string());
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        });
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    Ok(loaded?)
}
