//! The command line's batch mode: `svgmorph batch LIST`, one job a line, all cores.
//!
//! Each line of LIST is `FROM TO OUTPUT [options]`, words split at spaces (double quotes keep
//! a word with spaces whole), options as on the command line; blank lines and lines starting
//! with `#` are skipped. Jobs run on every core under one progress bar; a job that fails is
//! reported with its line number and the others go on. Each job is exactly what the same
//! command would do on its own (the same code, quiet), so its output is byte for byte the same.

use crate::{run, Args};
use clap::Parser;
use rayon::prelude::*;
use std::path::Path;
use std::process::ExitCode;

/// Splits a line into words at spaces; double quotes keep spaces in a word.
fn words(line: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let (mut quoted, mut any) = (false, false);
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                any = true;
            }
            c if c.is_whitespace() && !quoted => {
                if any {
                    out.push(std::mem::take(&mut word));
                    any = false;
                }
            }
            c => {
                word.push(c);
                any = true;
            }
        }
    }
    if quoted {
        return Err("a double quote is not closed".into());
    }
    if any {
        out.push(word);
    }
    Ok(out)
}

/// One job of the list: its line number and the command line it stands for, or why its line
/// does not parse.
fn job(line: &str) -> Option<Result<Args, String>> {
    let trimmed = line.trim();
    if trimmed.is_empty() || trimmed.starts_with('#') {
        return None;
    }
    Some(words(trimmed).and_then(|w| {
        if w.len() < 3 {
            return Err("a job is FROM TO OUTPUT [options]".into());
        }
        let mut argv = vec!["svgmorph".to_string(), w[0].clone(), w[1].clone()];
        argv.extend(["-o".to_string(), w[2].clone(), "--quiet".to_string()]);
        argv.extend(w[3..].iter().cloned());
        Args::try_parse_from(argv).map_err(|e| {
            // clap's message, on one line, without its usage block.
            let text = e.to_string();
            text.lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("bad options")
                .trim_start_matches("error: ")
                .to_string()
        })
    }))
}

/// Runs every job of `list`; the exit code is 1 if any failed (or the list cannot be read).
pub fn batch(list: &Path) -> ExitCode {
    let text = match std::fs::read_to_string(list) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("svgmorph: {}: {e}", list.display());
            return ExitCode::from(1);
        }
    };
    let jobs: Vec<(usize, Result<Args, String>)> = text
        .lines()
        .enumerate()
        .filter_map(|(i, l)| job(l).map(|j| (i + 1, j)))
        .collect();
    let bar = indicatif::ProgressBar::new(jobs.len() as u64).with_style(
        indicatif::ProgressStyle::with_template(
            "svgmorph: batch {bar:32} {pos}/{len} {elapsed_precise} (eta {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    // One job a core at a time: each morph also works on both cores where it can.
    let failures: Vec<String> = jobs
        .par_iter()
        .with_max_len(1)
        .filter_map(|(line, job)| {
            let result = match job {
                Ok(args) => run(args).map_err(|e| e.to_string()),
                Err(e) => Err(e.clone()),
            };
            bar.inc(1);
            result
                .err()
                .map(|e| format!("{}:{line}: {e}", list.display()))
        })
        .collect();
    bar.finish_and_clear();
    for f in &failures {
        eprintln!("svgmorph: {f}");
    }
    if failures.is_empty() {
        ExitCode::SUCCESS
    } else {
        eprintln!(
            "svgmorph: batch: {} of {} jobs failed",
            failures.len(),
            jobs.len()
        );
        ExitCode::from(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_split_at_spaces_and_quotes_keep_them() {
        assert_eq!(
            words(r#"a.svg  "my b.svg" out.svg --points 100"#).unwrap(),
            ["a.svg", "my b.svg", "out.svg", "--points", "100"]
        );
        assert!(words(r#"a "b"#).is_err());
        assert!(job("# a comment").is_none() && job("   ").is_none());
        assert!(job("a.svg b.svg").unwrap().is_err());
        assert!(job("a.svg b.svg c.svg --points").unwrap().is_err());
        assert!(job("a.svg b.svg c.svg --points 100").unwrap().is_ok());
    }
}
