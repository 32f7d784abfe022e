//! The crate's module map: `src/lib.rs` lists each top-level module with the modules it
//! may use; every `crate::` path in the library's non-test code must follow it, and each
//! top-level module says its one job in its first doc line.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Backticked names in `text`.
fn ticked(text: &str) -> Vec<String> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// module -> the modules it may use, from lib.rs's doc list.
fn allowed_map() -> BTreeMap<String, BTreeSet<String>> {
    let lib = std::fs::read_to_string("src/lib.rs").unwrap();
    let doc: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("//!"))
        .map(str::trim)
        .collect();
    // One bullet per "- " line, continuation lines joined.
    let mut bullets: Vec<String> = Vec::new();
    for line in doc {
        if let Some(b) = line.strip_prefix("- ") {
            bullets.push(b.to_string());
        } else if let Some(last) = bullets.last_mut() {
            if line.is_empty() {
                continue;
            }
            last.push(' ');
            last.push_str(line);
        }
    }
    let mut map = BTreeMap::new();
    for b in bullets {
        if b.starts_with("leaves") {
            for m in ticked(&b) {
                map.insert(m, BTreeSet::new());
            }
        } else {
            let (head, deps) = b.split_once(" uses ").expect("a bullet names what it uses");
            let module = ticked(head.split('(').next().unwrap());
            assert_eq!(module.len(), 1, "one module per bullet: {b}");
            map.insert(module[0].clone(), ticked(deps).into_iter().collect());
        }
    }
    map
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The file's code before its `#[cfg(test)] mod tests`, comments removed.
fn library_code(text: &str) -> String {
    let mut code = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim_start() == "#[cfg(test)]"
            && lines
                .peek()
                .is_some_and(|n| n.trim_start().starts_with("mod tests"))
        {
            break;
        }
        code.push_str(line.split("//").next().unwrap_or(""));
        code.push('\n');
    }
    code
}

/// The module an item of a `use crate::{...}` group starts with.
fn first_segment(item: &str, out: &mut BTreeSet<String>) {
    let name = item.trim().split("::").next().unwrap_or("").trim();
    if !name.is_empty() {
        out.insert(name.to_string());
    }
}

/// The top-level modules a piece of code names through `crate::`.
fn uses(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // Top-level items of the group: split on commas outside nested braces.
            let (mut depth, mut start) = (0usize, 0usize);
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        first_segment(&group[start..j], &mut out);
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        first_segment(&group[start..j], &mut out);
                        start = j + 1;
                    }
                    _ => {}
                }
            }
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            out.insert(name);
        }
    }
    out
}

#[test]
fn no_arrow_runs_against_the_module_map() {
    let map = allowed_map();
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    let mut wrong = Vec::new();
    let mut seen = BTreeSet::new();
    for f in files {
        let rel = f.strip_prefix("src").unwrap();
        let top = rel
            .iter()
            .next()
            .unwrap()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        // The binary's own modules may use anything.
        if top == "main" || top == "cli" || top == "lib" {
            continue;
        }
        seen.insert(top.clone());
        let Some(allowed) = map.get(&top) else {
            wrong.push(format!(
                "{}: module `{top}` is not in lib.rs's map",
                f.display()
            ));
            continue;
        };
        let text = std::fs::read_to_string(&f).unwrap();
        for used in uses(&library_code(&text)) {
            if used != top && !allowed.contains(&used) {
                wrong.push(format!("{}: `{top}` uses `{used}`", f.display()));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "arrows against the map in src/lib.rs:\n{}",
        wrong.join("\n")
    );
    let listed: BTreeSet<String> = map.keys().cloned().collect();
    assert_eq!(seen, listed, "lib.rs's map and src/ list different modules");
}

#[test]
fn the_checker_sees_grouped_and_plain_paths() {
    let code = library_code(
        "use crate::{env::Env, agent::{self, Agent}};\nfn f() { crate::nn::x(); }\n// crate::report\n#[cfg(test)]\nmod tests { use crate::play; }\n",
    );
    let got: Vec<String> = uses(&code).into_iter().collect();
    assert_eq!(got, ["agent", "env", "nn"]);
}

#[test]
fn every_top_level_module_states_its_job_in_one_line() {
    for name in allowed_map().keys() {
        let dir = Path::new("src").join(name);
        let file = if dir.is_dir() {
            dir.join("mod.rs")
        } else {
            dir.with_extension("rs")
        };
        let text = std::fs::read_to_string(&file).unwrap();
        let first = text.lines().next().unwrap_or("");
        assert!(
            first.starts_with("//! ") && first.len() > 10,
            "{}: the first line should be a //! line saying what the module is for",
            file.display()
        );
    }
}

/// Lines of `text` that open unsafe code (`unsafe {`, `unsafe fn`, `unsafe impl`, an
/// `unsafe extern` block; not an `unsafe extern fn` pointer type), outside comments, with
/// their 1-based numbers.
fn unsafe_lines(text: &str) -> Vec<(usize, &str)> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| {
            let code = l.split("//").next().unwrap_or("");
            ["unsafe {", "unsafe fn", "unsafe impl"]
                .iter()
                .any(|k| code.contains(k))
                || (code.contains("unsafe extern") && code.trim_end().ends_with('{'))
        })
        .map(|(i, l)| (i + 1, l))
        .collect()
}

#[test]
fn unsafe_code_is_fenced_and_every_block_says_why_it_is_sound() {
    // The crate root denies it; only these modules (the FFI and the kernels) allow it.
    let lib = std::fs::read_to_string("src/lib.rs").unwrap();
    assert!(
        lib.contains("#![deny(unsafe_code)]"),
        "src/lib.rs must deny unsafe_code"
    );
    let main = std::fs::read_to_string("src/main.rs").unwrap();
    assert!(
        main.contains("#![deny(unsafe_code)]"),
        "src/main.rs must deny unsafe_code"
    );
    let fenced = [
        "src/mujoco/",
        "src/nn/gemm.rs",
        "src/nn/denormal.rs",
        "src/bench/machine.rs",
        "src/agent/replay.rs",
    ];
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    let mut wrong = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let name = f.display().to_string();
        let lines: Vec<&str> = text.lines().collect();
        for (n, _) in unsafe_lines(&text) {
            if !fenced.iter().any(|p| name.starts_with(p)) {
                wrong.push(format!("{name}:{n}: unsafe outside the fenced modules"));
            }
            // A `SAFETY:` comment (blocks) or a `# Safety` doc section (unsafe fns) on the
            // line or in the few lines above it: the reason the block is sound.
            let from = n.saturating_sub(6);
            let said = lines[from..n]
                .iter()
                .any(|l| l.contains("SAFETY") || l.contains("# Safety"));
            if !said {
                wrong.push(format!(
                    "{name}:{n}: unsafe without a SAFETY comment above it"
                ));
            }
        }
    }
    // The checker itself sees a bare block.
    let probe = "let x = unsafe { f() };\n// unsafe {\ntype K = unsafe extern \"C\" fn();\n";
    assert_eq!(unsafe_lines(probe).len(), 1);
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Whether `text` names clap: the word `clap` (any case), not inside a longer identifier.
fn mentions_clap(text: &str) -> bool {
    let lower = text.to_ascii_lowercase();
    let ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
    lower.match_indices("clap").any(|(i, _)| {
        !ident(lower[..i].chars().next_back()) && !ident(lower[i + 4..].chars().next())
    })
}

#[test]
fn clap_belongs_to_the_binary() {
    // The library takes plain types; `src/main.rs` and `src/cli/` map the command line's
    // arguments onto them (CONTRIBUTING.md, "The rooms").
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    let wrong: Vec<String> = files
        .iter()
        .map(|f| f.display().to_string())
        .filter(|name| name != "src/main.rs" && !name.starts_with("src/cli/"))
        .filter(|name| mentions_clap(&std::fs::read_to_string(name).unwrap()))
        .collect();
    assert!(mentions_clap("use clap::Args;\n"));
    assert!(mentions_clap("#[derive(Clap)]"));
    assert!(!mentions_clap("let clapham = 1; // a thunderclap"));
    assert!(
        wrong.is_empty(),
        "clap outside src/main.rs and src/cli/:\n{}",
        wrong.join("\n")
    );
}

/// The `Result<T, String>` types written in `code`: each `Result<` whose last of two or
/// more type arguments is `String` (an `io::Result<String>` or anyhow's `Result<String>`
/// returns a String, and is not one).
fn string_results(code: &str) -> usize {
    let mut n = 0;
    for (i, _) in code.match_indices("Result<") {
        let preceded = code[..i]
            .chars()
            .next_back()
            .is_some_and(|c| c.is_alphanumeric() || c == '_');
        if preceded {
            continue;
        }
        let args = &code[i + "Result<".len()..];
        let (mut depth, mut start, mut parts) = (0usize, 0usize, Vec::new());
        let bytes = args.as_bytes();
        for (j, c) in args.char_indices() {
            match c {
                '<' | '(' | '[' => depth += 1,
                // The `>` of a `->` in a closure type closes nothing.
                '>' if j > 0 && bytes[j - 1] == b'-' => {}
                '>' | ')' | ']' if depth > 0 => depth -= 1,
                '>' => {
                    parts.push(args[start..j].trim());
                    break;
                }
                ',' if depth == 0 => {
                    parts.push(args[start..j].trim());
                    start = j + 1;
                }
                ';' | '{' => break,
                _ => {}
            }
        }
        if parts.len() >= 2 && parts.last() == Some(&"String") {
            n += 1;
        }
    }
    n
}

#[test]
fn errors_are_typed_with_few_strings_left() {
    // Issue 40: typed errors (thiserror) where a caller matches, anyhow at the binary's
    // edge; a handful of `Result<_, String>` may stay where the string is the value
    // passed on (a parser's message). Tests included: they are code to read too.
    const AT_MOST: usize = 10;
    assert_eq!(string_results("fn f() -> Result<(), String> {"), 1);
    assert_eq!(
        string_results("Result<HashMap<String, String>, E>; io::Result<String>"),
        0
    );
    assert_eq!(
        string_results("Vec<Result<Box<dyn Fn(u8) -> u8>, String>>"),
        1
    );
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    files.sort();
    let mut counts = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let code: String = text
            .lines()
            .map(|l| l.split("//").next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n");
        let n = string_results(&code);
        if n > 0 {
            counts.push((f.display().to_string(), n));
        }
    }
    let total: usize = counts.iter().map(|(_, n)| n).sum();
    let listed: Vec<String> = counts.iter().map(|(f, n)| format!("{n:3} {f}")).collect();
    assert!(
        total <= AT_MOST,
        "{total} Result<_, String> in src/ (at most {AT_MOST}):\n{}",
        listed.join("\n")
    );
}
