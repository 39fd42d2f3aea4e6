//! No command destroys a file: an output that names one of the command's inputs is refused with
//! 36 (also through a symlink or another spelling), every output is written under a temporary
//! name and renamed into place whole (a full disk leaves the old file and no partial one), the
//! temporary files of a killed writer are removed by the next one, and a run stopped before its
//! first cycle keeps the recording that was there.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::{Path, PathBuf};
use std::process::Command as Process;

use assert_cmd::Command;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Two press demonstrations copied into `dir`.
fn press_demos(dir: &Path) -> [PathBuf; 2] {
    [0, 1].map(|i| {
        let to = dir.join(format!("press-{i}.mcap"));
        std::fs::copy(repo(&format!("domains/kitchen/demos/press/press-{i}.mcap")), &to).unwrap();
        to
    })
}

/// A CSV demonstration: the hand moving 30 cm straight down onto a button.
fn csv_demo(path: &Path) {
    let mut text =
        String::from("# effect: pressed\nt,ee_x,ee_y,ee_z,openness,button_x,button_y,button_z\n");
    for k in 0..=30 {
        let z = 0.40 - 0.01 * f64::from(k);
        text.push_str(&format!("{:.2},0.5,0.0,{z:.3},0,0.5,0.0,0.10\n", 0.1 * f64::from(k)));
    }
    std::fs::write(path, text).unwrap();
}

/// The names of `dir`'s files that are a writer's temporary files.
fn partial_files(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".partial"))
        .collect()
}

#[test]
fn learn_refuses_an_output_that_is_one_of_its_demos_however_it_is_spelt() {
    let dir = tempfile::tempdir().unwrap();
    let [first, second] = press_demos(dir.path());
    let before = std::fs::read(&second).unwrap();
    let link = dir.path().join("link.mcap");
    std::os::unix::fs::symlink(&second, &link).unwrap();
    let respelt =
        dir.path().join(".").join("..").join(dir.path().file_name().unwrap()).join("press-1.mcap");
    for output in [&second, &link, &respelt] {
        planner()
            .arg("learn")
            .arg("--demos")
            .arg(&first)
            .arg(&second)
            .arg("-o")
            .arg(output)
            .assert()
            .code(36);
        assert_eq!(
            std::fs::read(&second).unwrap(),
            before,
            "-o {} changed the demo",
            output.display()
        );
    }
    // A CSV demonstration is an input as well.
    let csv = dir.path().join("pressed.csv");
    csv_demo(&csv);
    let text = std::fs::read_to_string(&csv).unwrap();
    planner().arg("learn").arg("--demos").arg(&csv).arg("-o").arg(&csv).assert().code(36);
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), text);
    // The same CSV demonstration learns when the output is elsewhere: the refusal was the path's.
    planner()
        .arg("learn")
        .arg("--demos")
        .arg(&csv)
        .arg("-o")
        .arg(dir.path().join("pressed.skill.json"))
        .assert()
        .success();
}

#[test]
fn learn_domain_refuses_an_output_folder_whose_skill_file_is_a_demo() {
    let (dir, _) = crate::run_errors::kitchen_copy();
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let demo = dir.path().join("demos/press/press-0.mcap");
    let before = std::fs::read(&demo).unwrap();
    std::os::unix::fs::symlink(&demo, out.join("press.skill.json")).unwrap();
    planner()
        .args(["learn", "press-on", "--domain"])
        .arg(dir.path())
        .arg("-o")
        .arg(&out)
        .assert()
        .code(36);
    assert_eq!(std::fs::read(&demo).unwrap(), before);
}

#[test]
fn demo_refuses_an_output_that_is_its_scene_or_teaching_file() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.yaml");
    std::fs::copy(repo("domains/kitchen/scene.yaml"), &scene).unwrap();
    let teach = dir.path().join("teach.yaml");
    std::fs::copy(repo("domains/kitchen/demos/press/teach.yaml"), &teach).unwrap();
    let scene_text = std::fs::read_to_string(&scene).unwrap();
    let teach_text = std::fs::read_to_string(&teach).unwrap();
    let demo = |out: &Path| {
        planner()
            .args(["demo", "press", "-n", "2", "--scene"])
            .arg(&scene)
            .arg("--teach")
            .arg(&teach)
            .arg("-o")
            .arg(out)
            .assert()
            .code(36)
    };
    // -o naming the scene itself.
    demo(&scene);
    // A folder whose press-1.mcap is the teaching file through a symlink.
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    std::os::unix::fs::symlink(&teach, out.join("press-1.mcap")).unwrap();
    demo(&out);
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), scene_text);
    assert_eq!(std::fs::read_to_string(&teach).unwrap(), teach_text);
}

/// Runs `script` with `sh` in a private mount namespace where `$1` is a fresh 1 MiB tmpfs and
/// `$2` the planner binary; its standard output, or `None` where the namespace cannot be made
/// (not root: a failure under CI, `tests/support/environment.rs`).
fn on_a_small_disk(test: &str, script: &str) -> Option<String> {
    let probe = Process::new("unshare").args(["-m", "true"]).output();
    if !probe.as_ref().is_ok_and(|o| o.status.success()) {
        let why = format!("no private mount namespace (unshare -m needs root): {probe:?}");
        crate::environment::cannot_run(test, &why);
        return None;
    }
    crate::environment::ran(test);
    let mount = tempfile::tempdir().unwrap();
    let script = format!("mount -t tmpfs -o size=1m tmpfs \"$1\" || exit 99\ncd \"$1\"\n{script}");
    let out = Process::new("unshare")
        .args(["-m", "sh", "-c", &script, "sh"])
        .arg(mount.path())
        .arg(assert_cmd::cargo::cargo_bin("planner"))
        .output()
        .unwrap();
    assert!(out.status.success(), "the script failed: {out:?}");
    Some(String::from_utf8(out.stdout).unwrap())
}

#[test]
fn learn_on_a_full_disk_exits_31_and_leaves_the_old_skill_file_and_no_partial_one() {
    let demos = tempfile::tempdir().unwrap();
    let [first, second] = press_demos(demos.path());
    let script = format!(
        "printf 'the old skill' > s.json
         dd if=/dev/zero of=fill bs=4096 2>/dev/null
         \"$2\" learn --demos '{}' '{}' -o s.json 2>/dev/null >/dev/null
         echo \"exit $?\"
         cat s.json; echo
         ls -a",
        first.display(),
        second.display()
    );
    let test = "output_safety::learn_on_a_full_disk_exits_31_and_leaves_the_old_skill_file_and_no_partial_one";
    let Some(out) = on_a_small_disk(test, &script) else { return };
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("exit 31"), "{out}");
    assert_eq!(lines.next(), Some("the old skill"), "{out}");
    assert!(!out.contains(".partial"), "a temporary file was left: {out}");
}

#[test]
fn demo_on_a_full_disk_leaves_only_complete_recordings() {
    let out = tempfile::tempdir().unwrap();
    // Room for a few demonstrations, not for eight: the run fails part way.
    let script = format!(
        "mkdir demos
         printf 'an old recording' > demos/press-2.mcap
         dd if=/dev/zero of=fill bs=4096 count=200 2>/dev/null
         \"$2\" demo press --teach '{}' --scene '{}' -n 8 -o demos 2>/dev/null >/dev/null
         echo \"exit $?\"
         for f in demos/.* demos/*; do [ -f \"$f\" ] && echo \"$f\" && cp \"$f\" '{}'/; done
         true",
        repo("domains/kitchen/demos/press/teach.yaml").display(),
        repo("domains/kitchen/scene.yaml").display(),
        out.path().display()
    );
    let test = "output_safety::demo_on_a_full_disk_leaves_only_complete_recordings";
    let Some(listing) = on_a_small_disk(test, &script) else { return };
    let mut lines = listing.lines();
    assert_eq!(lines.next(), Some("exit 31"), "{listing}");
    assert!(!listing.contains(".partial"), "a temporary file was left: {listing}");
    // Each recording there is whole: the old one untouched, or a new one that reads back.
    let mut complete = 0;
    for entry in std::fs::read_dir(out.path()).unwrap() {
        let path = entry.unwrap().path();
        if std::fs::read(&path).unwrap() == b"an old recording" {
            continue;
        }
        skills::Demonstration::read_mcap(&path)
            .unwrap_or_else(|e| panic!("{} is not a whole recording: {e}", path.display()));
        complete += 1;
    }
    assert!(complete < 8, "the disk was not full: {listing}");
}

/// Sets `path`'s modification time `hours` ago.
fn age(path: &Path, hours: u64) {
    let file = std::fs::File::options().write(true).open(path).unwrap();
    let then = std::time::SystemTime::now() - std::time::Duration::from_secs(hours * 3600);
    file.set_modified(then).unwrap();
}

#[test]
fn a_killed_cache_writers_temporary_file_is_removed_by_the_next_writer_and_a_live_ones_kept() {
    let (dir, _) = crate::run_errors::kitchen_copy();
    let cache = dir.path().join(".cache");
    std::fs::create_dir_all(&cache).unwrap();
    // A process that has ended: its id names no running process.
    let mut ended = Process::new("true").spawn().unwrap();
    ended.wait().unwrap();
    let dead = cache.join(format!(".press.skill.json.{}-0.partial", ended.id()));
    let live = cache.join(format!(".press.skill.json.{}-0.partial", std::process::id()));
    let fresh = cache.join(format!(".press.skill.json.{}-1.partial", ended.id()));
    for (path, hours) in [(&dead, 2), (&live, 2), (&fresh, 0)] {
        std::fs::write(path, "half a sk").unwrap();
        age(path, hours);
    }
    planner().args(["learn", "press-on", "--domain"]).arg(dir.path()).assert().success();
    assert!(!dead.exists(), "the killed writer's file is left: {:?}", partial_files(&cache));
    // A running writer's file, and one written a moment ago, are not touched.
    assert!(live.exists() && fresh.exists(), "{:?}", partial_files(&cache));
    assert!(cache.join("press.skill.json").is_file());
}

#[test]
fn a_run_stopped_before_its_first_cycle_keeps_the_old_recording() {
    // No skill cache: the run learns its skills first, and the signal comes while it does.
    let (dir, problem) = crate::run_errors::kitchen_copy();
    let record = dir.path().join("run.mcap");
    std::fs::write(&record, "an earlier run").unwrap();
    let mut child = Process::new(assert_cmd::cargo::cargo_bin("planner"))
        .arg("run")
        .arg(&problem)
        .arg("--record")
        .arg(&record)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(500));
    crate::signals::send(&child, "INT");
    let status = crate::signals::wait_at_most(&mut child, 20);
    assert_eq!(status.code(), Some(130));
    assert_eq!(std::fs::read_to_string(&record).unwrap(), "an earlier run");
    assert!(partial_files(dir.path()).is_empty(), "{:?}", partial_files(dir.path()));
}
