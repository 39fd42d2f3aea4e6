//! With the `mujoco` feature, the `planner` binary (and the tests' builds of it) find MuJoCo's
//! library where they were linked against it (`MUJOCO_DYNAMIC_LINK_DIR`, set by
//! `eval "$(bash ci/install-mujoco.sh)"`): the folder goes into the run path, so no
//! LD_LIBRARY_PATH is needed while the venv stays where it is.

fn main() {
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    if std::env::var_os("CARGO_FEATURE_MUJOCO").is_some()
        && let Ok(dir) = std::env::var("MUJOCO_DYNAMIC_LINK_DIR")
    {
        println!("cargo::rustc-link-arg=-Wl,-rpath,{dir}");
    }
}
