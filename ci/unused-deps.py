#!/usr/bin/env python3
"""Fails when a package of the workspace declares a dependency its code never names.

The check cargo-machete makes, without building or installing anything (CI stays fast): a
`[dependencies]` entry must appear as a path (`name::` or `use name`) or an `extern crate` in
the package's `src/` or `build.rs`; a `[dev-dependencies]` entry anywhere in the package
(`src/`, `tests/`, `benches/`, `examples/`). Names use the key the manifest gives (a renamed
package such as `serde_yaml = { package = "yaml_serde" }` is named `serde_yaml` in code), with
`-` read as `_`. Dependencies only a macro's expansion names go in IGNORED, with the reason.

    python3 ci/unused-deps.py        # exit 1 and a list when something is unused
"""

import pathlib
import re
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent

# (package, dependency): why the code does not name it.
IGNORED: dict[tuple[str, str], str] = {}


def rust_files(package_dir, folders):
    for folder in folders:
        path = package_dir / folder
        if path.is_file():
            yield path
        elif path.is_dir():
            yield from sorted(path.rglob("*.rs"))


def named(name, files):
    ident = re.escape(name.replace("-", "_"))
    pattern = re.compile(rf"\b{ident}\s*::|\buse\s+{ident}\b|extern\s+crate\s+{ident}\b|#\[{ident}\b|\b{ident}!")
    return any(pattern.search(f.read_text(encoding="utf-8")) for f in files)


def packages():
    workspace = tomllib.loads((ROOT / "Cargo.toml").read_text(encoding="utf-8"))
    dirs = [ROOT] + [ROOT / m for m in workspace["workspace"]["members"]]
    for d in dirs:
        manifest = tomllib.loads((d / "Cargo.toml").read_text(encoding="utf-8"))
        if "package" in manifest:
            yield d, manifest


def main():
    unused = []
    for package_dir, manifest in packages():
        name = manifest["package"]["name"]
        sections = [
            ("dependencies", ["src", "build.rs"]),
            ("dev-dependencies", ["src", "tests", "benches", "examples", "build.rs"]),
        ]
        for section, folders in sections:
            files = list(rust_files(package_dir, folders))
            for dep in manifest.get(section, {}):
                if (name, dep) in IGNORED or named(dep, files):
                    continue
                unused.append(f"{package_dir.relative_to(ROOT) or '.'}/Cargo.toml: [{section}] {dep}")
    if unused:
        print("dependencies the code never names:", *unused, sep="\n  ")
        return 1
    print("every declared dependency is named in its package's code")
    return 0


if __name__ == "__main__":
    sys.exit(main())
