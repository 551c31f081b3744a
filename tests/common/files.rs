//! Finding SVG files: shared by the tests and by the examples that sweep folders (which
//! include this file by path).

use std::path::{Path, PathBuf};

/// Every `.svg` file under `dir`, in its subfolders too, sorted; none where `dir` cannot be
/// read.
pub fn svg_files(dir: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "svg") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, &mut out);
    out.sort();
    out
}
