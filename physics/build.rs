//! With the `mujoco` feature, this crate's own tests find MuJoCo's library where they were linked
//! against it (`MUJOCO_DYNAMIC_LINK_DIR`, see ci/install-mujoco.sh) without LD_LIBRARY_PATH.

fn main() {
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    if std::env::var_os("CARGO_FEATURE_MUJOCO").is_some()
        && let Ok(dir) = std::env::var("MUJOCO_DYNAMIC_LINK_DIR")
    {
        println!("cargo::rustc-link-arg=-Wl,-rpath,{dir}");
    }
}
