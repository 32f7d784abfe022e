//! The documentation's relative links resolve: every link or image in README.md,
//! CONTRIBUTING.md and docs/**/*.md that is not a URL points at a file or folder that
//! exists, and a `#anchor` (on its own or after a page) at a heading of that page, by the
//! slugs GitHub gives headings. Links inside code (fenced blocks, `code spans`) are text.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// README.md, CONTRIBUTING.md and every .md under docs/, relative to `root`.
fn documentation(root: &Path) -> Vec<PathBuf> {
    fn md_under(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                md_under(&p, out);
            } else if p.extension().is_some_and(|x| x == "md") {
                out.push(p);
            }
        }
    }
    let mut files: Vec<PathBuf> = ["README.md", "CONTRIBUTING.md"]
        .iter()
        .map(|f| root.join(f))
        .filter(|p| p.is_file())
        .collect();
    let mut docs = Vec::new();
    md_under(&root.join("docs"), &mut docs);
    docs.sort();
    files.extend(docs);
    files
}

/// The lines of `text` outside fenced code blocks, with their 1-based numbers.
fn prose_lines(text: &str) -> Vec<(usize, &str)> {
    let mut fence: Option<&str> = None;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        let marker = ["```", "~~~"].into_iter().find(|m| t.starts_with(m));
        match (fence, marker) {
            (None, Some(m)) => fence = Some(m),
            (Some(f), Some(m)) if f == m => fence = None,
            (None, None) => out.push((i + 1, line)),
            _ => {}
        }
    }
    out
}

/// `line` with its `code spans` blanked out.
fn without_code_spans(line: &str) -> String {
    line.split('`')
        .enumerate()
        .map(|(k, part)| if k % 2 == 0 { part } else { "" })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The targets of the inline links and images (`[text](target)`, `![alt](target)`) and
/// reference definitions (`[label]: target`) of `text`, with their line numbers; a
/// target's optional title and angle brackets are stripped.
fn link_targets(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, raw) in prose_lines(text) {
        let line = without_code_spans(raw);
        let t = line.trim_start();
        if t.starts_with('[') {
            if let Some(close) = t.find(']').filter(|&k| t[k + 1..].starts_with(':')) {
                if let Some(target) = t[close + 2..].split_whitespace().next() {
                    out.push((n, target.trim_matches(['<', '>']).to_string()));
                }
                continue;
            }
        }
        let mut rest = line.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            // The target ends at the `)` that balances the `(`.
            let mut depth = 0usize;
            let mut end = after.len();
            for (k, c) in after.char_indices() {
                match c {
                    '(' => depth += 1,
                    ')' if depth == 0 => {
                        end = k;
                        break;
                    }
                    ')' => depth -= 1,
                    _ => {}
                }
            }
            let inner = after[..end].trim();
            let target = inner
                .strip_prefix('<')
                .and_then(|s| s.split_once('>'))
                .map(|(t, _)| t)
                .unwrap_or_else(|| inner.split_whitespace().next().unwrap_or(""));
            out.push((n, target.to_string()));
            rest = &after[end.min(after.len())..];
        }
    }
    out
}

/// GitHub's anchor for a heading's text: lower case, every character but letters, digits,
/// spaces, `-` and `_` dropped, spaces turned into `-`.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a page's ATX headings (`#` to `######`); a repeated slug gets `-1`,
/// `-2`, ... as on GitHub.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    for (_, line) in prose_lines(text) {
        let hashes = line.chars().take_while(|&c| c == '#').count();
        let Some(title) = line[hashes..].strip_prefix(' ') else {
            continue;
        };
        if hashes == 0 || hashes > 6 {
            continue;
        }
        let base = slug(title.trim_end_matches('#'));
        let mut s = base.clone();
        let mut k = 0;
        while seen.contains(&s) {
            k += 1;
            s = format!("{base}-{k}");
        }
        seen.insert(s);
    }
    seen
}

fn is_url(target: &str) -> bool {
    target.contains("://") || target.starts_with("mailto:")
}

/// Every broken relative link of `files` (paths under `root`), as `file:line: target: why`.
fn broken_links(root: &Path, files: &[PathBuf]) -> Vec<String> {
    let mut broken = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(file).unwrap();
        let shown = file
            .strip_prefix(root)
            .unwrap_or(file)
            .display()
            .to_string();
        for (n, target) in link_targets(&text) {
            if target.is_empty() {
                broken.push(format!("{shown}:{n}: an empty link target"));
                continue;
            }
            if is_url(&target) {
                continue;
            }
            let (path, anchor) = match target.split_once('#') {
                Some((p, a)) => (p, Some(a)),
                None => (target.as_str(), None),
            };
            let dest = if path.is_empty() {
                file.clone()
            } else if let Some(abs) = path.strip_prefix('/') {
                root.join(abs)
            } else {
                file.parent().unwrap().join(path)
            };
            if !dest.exists() {
                broken.push(format!("{shown}:{n}: {target}: no such file or folder"));
                continue;
            }
            let Some(anchor) = anchor else { continue };
            if dest.extension().is_some_and(|x| x == "md") {
                let page = std::fs::read_to_string(&dest).unwrap();
                if !anchors(&page).contains(anchor) {
                    broken.push(format!(
                        "{shown}:{n}: {target}: no heading with that anchor"
                    ));
                }
            }
        }
    }
    broken
}

#[test]
fn every_relative_link_of_the_readme_contributing_and_docs_resolves() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = documentation(root);
    assert!(
        files.iter().any(|f| f.ends_with("README.md")) && files.len() > 3,
        "the documentation was not found: {files:?}"
    );
    let broken = broken_links(root, &files);
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn a_planted_missing_file_or_heading_is_reported_and_code_is_not_read() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::create_dir_all(root.join("docs/sub")).unwrap();
    std::fs::write(
        root.join("docs/page.md"),
        "# A page: `play`, videos\n\n## Twice\n\n## Twice\n\n[up](../README.md) [img](sub/)\n",
    )
    .unwrap();
    std::fs::write(
        root.join("README.md"),
        "# Top\n\
         [ok](docs/page.md#a-page-play-videos) [dup](docs/page.md#twice-1) [self](#top)\n\
         [missing](docs/gone.md) and ![also](docs/gone.png \"a title\")\n\
         [bad anchor](docs/page.md#thrice) [web](https://example.org/x.md) [empty]()\n\
         `[in code](nowhere.md)`\n\
         ```\n[fenced](nowhere.md)\n```\n\
         [ref]: docs/missing-ref.md\n",
    )
    .unwrap();
    let files = documentation(root);
    assert_eq!(files.len(), 2, "{files:?}");
    let broken = broken_links(root, &files);
    assert_eq!(
        broken,
        [
            "README.md:3: docs/gone.md: no such file or folder",
            "README.md:3: docs/gone.png: no such file or folder",
            "README.md:4: docs/page.md#thrice: no heading with that anchor",
            "README.md:4: an empty link target",
            "README.md:9: docs/missing-ref.md: no such file or folder",
        ],
    );
}

#[test]
fn heading_anchors_are_githubs() {
    assert_eq!(
        slug("Watching agents and runs: `play`, videos, TensorBoard"),
        "watching-agents-and-runs-play-videos-tensorboard"
    );
    assert_eq!(
        slug("Beyond Table 2: BipedalWalker-v3 (the paper's Fig. 4)"),
        "beyond-table-2-bipedalwalker-v3-the-papers-fig-4"
    );
    assert_eq!(
        slug("The reproduction, seeds 0-2"),
        "the-reproduction-seeds-0-2"
    );
    let a = anchors("# X\n## X\n```\n# not a heading\n```\n#nospace\n### X ###\n");
    assert_eq!(a, BTreeSet::from(["x".into(), "x-1".into(), "x-2".into()]));
}

#[test]
fn link_targets_drop_titles_and_brackets_and_keep_nested_parentheses() {
    let t = link_targets("[a](x.md \"t\") [b](<y z.md>) [c](f(1).md) `[d](no.md)` [e](#h)");
    let t: Vec<&str> = t.iter().map(|(_, s)| s.as_str()).collect();
    assert_eq!(t, ["x.md", "y z.md", "f(1).md", "#h"]);
}
