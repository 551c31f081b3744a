//! The shape of the code: one-way stages, and files and functions a reader can hold.
//!
//! Each module of the library is given its place in the pipeline; a module may use only
//! modules placed before it (the geometry and the error type come first, the front door
//! last), so no stage reaches forward and no two modules import each other, directly or
//! through others.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The library's top modules in pipeline order (`geometry::*` and `error` first).
const ORDER: [&str; 16] = [
    "geometry", "error", "input", "align", "overlap", "chains", "resample", "distance", "paths",
    "merge", "timeline", "output", "morph", "explain", "quality", "scene",
];

/// The longest source file, in lines.
const MAX_FILE_LINES: usize = 700;

/// The longest function, in lines (about 80: a few over it are let through).
const MAX_FUNCTION_LINES: usize = 90;

fn src() -> PathBuf {
    let root = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."));
    let src = root.join("src");
    assert!(src.is_dir(), "{} is missing", src.display());
    src
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The top module a library file belongs to (`None` for lib.rs and the command line).
fn top_module(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).ok()?;
    let first = rel.components().next()?.as_os_str().to_string_lossy();
    let name = first.trim_end_matches(".rs").to_string();
    (name != "lib" && name != "cli").then_some(name)
}

/// The code of a file without comments and without its test module.
fn code(text: &str) -> String {
    let body = text.split("#[cfg(test)]\nmod tests").next().unwrap_or(text);
    body.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn no_module_uses_one_placed_after_it() {
    let src = src();
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let rank = |m: &str| ORDER.iter().position(|o| *o == m);
    let mut uses: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for file in &files {
        let Some(from) = top_module(&src, file) else {
            continue;
        };
        assert!(rank(&from).is_some(), "{from} has no place in ORDER");
        let text = std::fs::read_to_string(file).unwrap();
        let code = code(&text);
        for (i, _) in code.match_indices("crate::") {
            let to: String = code[i + 7..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if to != from && rank(&to).is_some() {
                uses.entry(from.clone()).or_default().push(to);
            }
        }
    }
    let mut backwards = Vec::new();
    for (from, tos) in &uses {
        for to in tos {
            if rank(to) >= rank(from) {
                backwards.push(format!("{from} uses {to}"));
            }
        }
    }
    backwards.sort();
    backwards.dedup();
    assert!(
        backwards.is_empty(),
        "modules that use one placed after them: {backwards:?}"
    );
    // The check sees what it should: the sequencing module uses the stages.
    assert!(uses["morph"].iter().any(|t| t == "paths"));
}

#[test]
fn files_and_functions_stay_short() {
    let src = src();
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut long = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        if lines.len() > MAX_FILE_LINES {
            long.push(format!("{}: {} lines", file.display(), lines.len()));
        }
        // A function runs from its `fn` line to the line where its braces close.
        let mut i = 0;
        while i < lines.len() {
            let l = lines[i].trim_start();
            let is_fn = ["fn ", "pub fn ", "pub(crate) fn ", "pub(super) fn "]
                .iter()
                .any(|p| l.starts_with(p));
            if !is_fn {
                i += 1;
                continue;
            }
            let (mut depth, mut opened, mut j) = (0i64, false, i);
            while j < lines.len() {
                let line = lines[j].split("//").next().unwrap_or("");
                let line = strip_literals(line);
                for c in line.chars() {
                    match c {
                        '{' => {
                            depth += 1;
                            opened = true;
                        }
                        '}' => depth -= 1,
                        _ => {}
                    }
                }
                if (opened && depth == 0) || (!opened && line.trim_end().ends_with(';')) {
                    break;
                }
                j += 1;
            }
            if j - i + 1 > MAX_FUNCTION_LINES {
                long.push(format!("{}:{}: {} lines", file.display(), i + 1, j - i + 1));
            }
            i += 1;
        }
    }
    assert!(long.is_empty(), "too long: {long:#?}");
}

/// A line with its string and character literals emptied (their braces are not code).
fn strip_literals(line: &str) -> String {
    let mut out = String::new();
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                while let Some(d) = chars.next() {
                    match d {
                        '\\' => {
                            chars.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
                out.push_str("\"\"");
            }
            '\'' if chars.peek().is_some_and(|&d| d == '{' || d == '}') => {
                chars.next();
                chars.next();
                out.push_str("''");
            }
            _ => out.push(c),
        }
    }
    out
}
