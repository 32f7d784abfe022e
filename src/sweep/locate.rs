//! Where in an experiment file an error belongs: a path of keys mapped to a line and
//! column of the text. Errors name their key as a path ([`crate::agent::InvalidValue`]'s
//! `key`, or the key a check was about); only serde's own messages, whose text is all
//! serde gives, are read for the field they name ([`serde_field`]).

use super::schema::ConfigError;
use std::collections::BTreeMap;

/// An experiment file's name and text: what errors are located in.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The file's name, as errors print it.
    pub file: &'a str,
    /// Its text.
    pub text: &'a str,
}

impl Source<'_> {
    /// Where the key `path` is defined (see [`locate`]).
    pub fn at(&self, path: &[&str]) -> Option<(usize, usize)> {
        locate(self.text, path)
    }

    /// The error `message` at `location` of this file.
    pub fn err(&self, location: Option<(usize, usize)>, message: String) -> ConfigError {
        ConfigError {
            file: self.file.to_string(),
            location,
            message,
        }
    }

    /// The first of `paths` that is found.
    pub fn first_of(&self, paths: &[&[&str]]) -> Option<(usize, usize)> {
        paths.iter().find_map(|p| self.at(p))
    }

    /// An error of env `id`'s kwargs (`msg`, the env's own text), at the kwarg `key` when
    /// it is given and found, else at the kwargs, else at the env entry.
    pub fn kwargs_error(&self, id: &str, key: Option<&str>, msg: String) -> ConfigError {
        let env_key = format!("@{id}");
        let location = key
            .and_then(|k| self.at(&["envs", &env_key, "kwargs", k]))
            .or_else(|| self.first_of(&[&["envs", &env_key, "kwargs"], &["envs", &env_key]]));
        self.err(location, format!("envs[{id}]: {msg}"))
    }
}

/// Where a key is defined: searches for each path element in turn, each after the
/// previous one (block or flow style); an element `@text` matches a value such as an env
/// id. None unless the whole path is found. Good enough to point a user at the line.
pub fn locate(text: &str, path: &[&str]) -> Option<(usize, usize)> {
    let mut from = 0;
    let mut found = None;
    for key in path {
        let hit = text.lines().enumerate().skip(from).find_map(|(i, line)| {
            let code = line.split(" #").next().unwrap_or(line);
            if let Some(value) = key.strip_prefix('@') {
                return code.find(value).map(|pos| (i + 1, pos + 1));
            }
            code.match_indices(key).find_map(|(pos, _)| {
                let before = code[..pos].chars().last();
                let after = code[pos + key.len()..]
                    .trim_start_matches(['"', '\''])
                    .trim_start();
                let starts_ok = matches!(before, None | Some(' ' | '{' | ',' | '-' | '"' | '\''));
                (starts_ok && after.starts_with(':')).then_some((i + 1, pos + 1))
            })
        })?;
        from = hit.0 - 1;
        found = Some(hit);
    }
    found
}

/// A key given twice would otherwise be last-one-wins (serde maps); YAML's own value type
/// refuses duplicates, so the text is parsed into it first, and both lines are named.
pub fn refuse_duplicate_keys(text: &str, file: &str) -> Result<(), ConfigError> {
    let Err(e) = serde_yaml::from_str::<serde_yaml::Value>(text) else {
        return Ok(());
    };
    let msg = e.to_string();
    let Some(key) = msg
        .split_once("duplicate entry with key \"")
        .and_then(|(_, rest)| rest.split_once('"'))
        .map(|(k, _)| k.to_string())
    else {
        // Other YAML errors are reported by the typed parse, with its location.
        return Ok(());
    };
    let lines = duplicate_lines(text, &key);
    let where_ = match lines.as_slice() {
        [a, b, ..] if a == b => format!(" (twice on line {a})"),
        [a, b, ..] => format!(" (lines {a} and {b})"),
        _ => String::new(),
    };
    Err(ConfigError {
        file: file.to_string(),
        location: lines.first().map(|&l| (l, 1)),
        message: format!(
            "key '{key}' is given twice in one mapping{where_}; the first would be silently lost"
        ),
    })
}

/// 1-based lines where `key` is written as a mapping key, the first two of the
/// indentation at which it occurs more than once (where a duplicate can be).
pub fn duplicate_lines(text: &str, key: &str) -> Vec<usize> {
    let mut by_col: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let code = line.split(" #").next().unwrap_or(line);
        let mut on_line = 0;
        for (pos, _) in code.match_indices(key) {
            let before = code[..pos].chars().last();
            let after = code[pos + key.len()..]
                .trim_start_matches(['"', '\''])
                .trim_start();
            if matches!(before, None | Some(' ' | '{' | ',' | '"' | '\'')) && after.starts_with(':')
            {
                by_col.entry(pos).or_default().push(i + 1);
                on_line += 1;
            }
        }
        // Twice in one flow mapping (`{a: 1, a: 2}`).
        if on_line > 1 {
            return vec![i + 1, i + 1];
        }
    }
    by_col
        .into_values()
        .find(|v| v.len() > 1)
        .map(|v| v[..2].to_vec())
        .unwrap_or_default()
}

/// The field a serde message names ("unknown field `lrr`, expected ..."): serde's errors
/// of a value (not of text) carry no location and no path, only this text.
pub fn serde_field(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let end = start + message[start..].find('`')?;
    Some(message[start..end].to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "name: t
algorithms:
  abq: {kind: abq, lr: 1.0e-3}   # lr: not this one
  td3:
    kind: td3
    lr: 2
envs:
  - id: Pendulum-v1
    kwargs: {g: 9.81}
";

    #[test]
    fn a_path_is_found_element_after_element() {
        assert_eq!(locate(TEXT, &["algorithms", "abq", "lr"]), Some((3, 20)));
        assert_eq!(locate(TEXT, &["algorithms", "td3", "lr"]), Some((6, 5)));
        assert_eq!(
            locate(TEXT, &["envs", "@Pendulum-v1", "kwargs", "g"]),
            Some((9, 14))
        );
        // The whole path or nothing.
        assert_eq!(locate(TEXT, &["algorithms", "td3", "gamma"]), None);
        assert_eq!(locate(TEXT, &["nothing"]), None);
        let s = Source {
            file: "t.yaml",
            text: TEXT,
        };
        assert_eq!(s.first_of(&[&["nothing"], &["envs"]]), Some((7, 1)));
        let e = s.kwargs_error("Pendulum-v1", Some("g"), "g is wrong".into());
        assert_eq!(e.to_string(), "t.yaml:9:14: envs[Pendulum-v1]: g is wrong");
        let e = s.kwargs_error("Pendulum-v1", Some("h"), "h is wrong".into());
        assert_eq!(e.location, Some((9, 5)));
        let e = s.kwargs_error("Pendulum-v1", None, "bad".into());
        assert_eq!(e.location, Some((9, 5)));
    }

    #[test]
    fn duplicates_name_both_lines() {
        assert_eq!(duplicate_lines("a: 1\nb: 2\na: 3\n", "a"), [1, 3]);
        assert_eq!(duplicate_lines("x: {a: 1, a: 2}\n", "a"), [1, 1]);
        assert!(duplicate_lines("a: 1\n", "a").is_empty());
        let e = refuse_duplicate_keys("a: 1\nb: 2\na: 3\n", "d.yaml").unwrap_err();
        assert_eq!(e.location, Some((1, 1)));
        assert!(e.message.contains("(lines 1 and 3)"), "{e}");
    }

    #[test]
    fn serde_names_its_field_between_backticks() {
        assert_eq!(
            serde_field("unknown field `lrr`, expected one of `lr`").as_deref(),
            Some("lrr")
        );
        assert_eq!(serde_field("invalid type: string"), None);
    }
}
