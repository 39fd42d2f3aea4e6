//! Writes generated kitchen layouts (`sim::kitchen_layout::KitchenLayout`) into a domain folder: for each, a
//! problem `layout-<seed>.pddl` and its scene `layout-<seed>.scene.yaml`, which `planner run`
//! picks up by name. Into a copy of `domains/kitchen`, so the skills learned there are reused:
//!
//! ```text
//! cp -r domains/kitchen /tmp/kitchens
//! cargo run -p sim --example kitchen_layouts -- 20 1 /tmp/kitchens
//! for p in /tmp/kitchens/layout-*.pddl; do planner run "$p" --seed 1; done
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [count, first_seed, folder] = args.as_slice() else {
        eprintln!("usage: kitchen_layouts COUNT FIRST_SEED FOLDER");
        return ExitCode::from(2);
    };
    let (Ok(count), Ok(first_seed)) = (count.parse::<u64>(), first_seed.parse::<u64>()) else {
        eprintln!("COUNT and FIRST_SEED are whole numbers");
        return ExitCode::from(2);
    };
    let folder = PathBuf::from(folder);
    for seed in first_seed..first_seed + count {
        let layout = sim::kitchen_layout::KitchenLayout::random(seed);
        if let Err((path, e)) = layout.write_to(&folder) {
            eprintln!("{}: {e}", path.display());
            return ExitCode::from(31);
        }
        println!(
            "{}: dish on stove{}, pan on stove{}, button at [{:.2}, {:.2}], row x {:.2}{}",
            layout.name(),
            layout.dish_stove,
            layout.pan_stove,
            layout.button_position()[0],
            layout.button_position()[1],
            layout.row_x,
            if layout.mirrored { ", mirrored" } else { "" }
        );
    }
    ExitCode::SUCCESS
}
