//! Named values of the reproduction and the documents that quote them.
//!
//! A document quotes a value as `<!-- quote: NAME -->VALUE` (the comment is invisible when the
//! markdown is rendered) and a generated block, such as a table the reproduction prints, as
//! `<!-- generated: NAME -->` ... `<!-- end: NAME -->`. `--check` compares every quote and block
//! with what the code gives now, `--refresh` rewrites them in place.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{bail, Context, Result};

/// Relative tolerance of a quoted value; a quote also passes within one unit of its last
/// printed digit.
pub const REL_TOL: f64 = 0.005;

/// The documents that may quote values, relative to the workspace root.
pub const DOCUMENTS: [&str; 5] = [
    "docs/reproduction.md",
    "docs/mapping.md",
    "docs/tracking.md",
    "docs/strategies.md",
    "README.md",
];

const QUOTE: &str = "<!-- quote: ";
const GENERATED: &str = "<!-- generated: ";

/// The values and blocks of one reproduction run, by name.
#[derive(Debug, Default)]
pub struct Quotes {
    values: BTreeMap<String, f64>,
    blocks: BTreeMap<String, String>,
}

impl Quotes {
    /// Records the value `name`.
    pub fn value(&mut self, name: impl Into<String>, v: f64) {
        self.values.insert(name.into(), v);
    }

    /// Records the generated block `name` (its text without the markers).
    pub fn block(&mut self, name: impl Into<String>, text: impl Into<String>) {
        self.blocks.insert(name.into(), text.into());
    }

    /// Writes `quoted.json`: `{"values": {name: number}, "blocks": {name: text}}`.
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(&self.to_json())?;
        std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
    }

    /// The values and blocks as `{"values": {name: number}, "blocks": {name: text}}`.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({ "values": self.values, "blocks": self.blocks })
    }

    /// The quotes of [`Quotes::to_json`]'s form, or `None` when `json` is not of that form.
    pub fn from_json(json: &serde_json::Value) -> Option<Quotes> {
        let values = json.get("values")?.as_object()?;
        let blocks = json.get("blocks")?.as_object()?;
        Some(Quotes {
            values: values
                .iter()
                .map(|(k, v)| v.as_f64().map(|v| (k.clone(), v)))
                .collect::<Option<_>>()?,
            blocks: blocks
                .iter()
                .map(|(k, v)| v.as_str().map(|v| (k.clone(), v.to_string())))
                .collect::<Option<_>>()?,
        })
    }

    /// Adds every value and block of `other`.
    pub fn extend(&mut self, other: Quotes) {
        self.values.extend(other.values);
        self.blocks.extend(other.blocks);
    }
}

/// A number as printed in a document: its value and its number of decimals.
fn parse_number(text: &str) -> Option<(f64, usize, usize)> {
    let len = text
        .char_indices()
        .take_while(|&(i, c)| c.is_ascii_digit() || c == '.' || (i == 0 && c == '-'))
        .count();
    let s = text[..len].trim_end_matches('.');
    let v: f64 = s.parse().ok()?;
    let decimals = s.split_once('.').map_or(0, |(_, d)| d.len());
    Some((v, decimals, s.len()))
}

/// Whether `quoted`, printed with `decimals` decimals, stands for `actual`.
pub fn agrees(quoted: f64, decimals: usize, actual: f64) -> bool {
    let unit = 10f64.powi(-(decimals as i32));
    (quoted - actual).abs() <= (REL_TOL * actual.abs()).max(unit) * (1.0 + 1e-9)
}

/// `v` with `decimals` decimals.
fn print(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$}")
}

/// Whether two blocks agree: the same words, numbers within the tolerance.
fn blocks_agree(quoted: &str, actual: &str) -> bool {
    let q: Vec<&str> = quoted.split_whitespace().collect();
    let a: Vec<&str> = actual.split_whitespace().collect();
    q.len() == a.len()
        && q.iter().zip(&a).all(|(q, a)| {
            q == a
                || match (parse_number(q), parse_number(a)) {
                    (Some((qv, d, ql)), Some((av, _, al))) if ql == q.len() && al == a.len() => {
                        agrees(qv, d, av)
                    }
                    _ => false,
                }
        })
}

/// The result of checking one document: the differences found and the refreshed text.
struct Checked {
    differences: Vec<String>,
    refreshed: String,
}

/// Checks `text` (the document `doc`) against `quotes`; only names starting with one of
/// `prefixes` are checked.
fn check_text(doc: &str, text: &str, quotes: &Quotes, prefixes: &[&str]) -> Checked {
    let mut differences = Vec::new();
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    let line_of = |rest: &str| text[..text.len() - rest.len()].lines().count().max(1);
    loop {
        let q = rest.find(QUOTE);
        let g = rest.find(GENERATED);
        let (at, generated) = match (q, g) {
            (None, None) => break,
            (Some(q), Some(g)) if g < q => (g, true),
            (Some(q), _) => (q, false),
            (None, Some(g)) => (g, true),
        };
        let marker = if generated { GENERATED } else { QUOTE };
        let shown = rest[..at].ends_with('`');
        out.push_str(&rest[..at + marker.len()]);
        rest = &rest[at + marker.len()..];
        if shown {
            // A marker in inline code describes the syntax; it quotes nothing.
            continue;
        }
        let Some(close) = rest.find(" -->") else {
            differences.push(format!("{doc}:{}: unterminated marker", line_of(rest)));
            break;
        };
        let name = rest[..close].trim().to_string();
        out.push_str(&rest[..close + 4]);
        rest = &rest[close + 4..];
        let line = line_of(rest);
        let checked = prefixes.iter().any(|p| name.starts_with(p));
        if generated {
            let end = format!("<!-- end: {name} -->");
            let Some(stop) = rest.find(&end) else {
                differences.push(format!("{doc}:{line}: block `{name}` has no `{end}`"));
                break;
            };
            let quoted = &rest[..stop];
            match quotes.blocks.get(&name) {
                Some(actual) if checked => {
                    if !blocks_agree(quoted, actual) {
                        differences.push(format!(
                            "{doc}:{line}: block `{name}` differs from what the code gives:\n{actual}"
                        ));
                    }
                    let _ = write!(out, "\n{}\n", actual.trim_end());
                }
                None if checked => {
                    differences.push(format!(
                        "{doc}:{line}: block `{name}` is not produced by the reproduction"
                    ));
                    out.push_str(quoted);
                }
                _ => out.push_str(quoted),
            }
            rest = &rest[stop..];
        } else {
            let Some((v, decimals, len)) = parse_number(rest) else {
                differences.push(format!(
                    "{doc}:{line}: quote `{name}` has no number after it"
                ));
                continue;
            };
            match quotes.values.get(&name) {
                Some(&actual) if checked => {
                    if !agrees(v, decimals, actual) {
                        differences.push(format!(
                            "{doc}:{line}: `{name}` is quoted as {} but the code gives {} ({actual})",
                            &rest[..len],
                            print(actual, decimals)
                        ));
                    }
                    out.push_str(&print(actual, decimals));
                }
                None if checked => {
                    differences.push(format!(
                        "{doc}:{line}: quote `{name}` is not produced by the reproduction"
                    ));
                    out.push_str(&rest[..len]);
                }
                _ => out.push_str(&rest[..len]),
            }
            rest = &rest[len..];
        }
    }
    out.push_str(rest);
    Checked {
        differences,
        refreshed: out,
    }
}

/// Checks every document of [`DOCUMENTS`] under `root` against `quotes` (names starting with
/// one of `prefixes`); with `refresh`, rewrites the quotes to the code's values instead of
/// failing. Fails naming every difference.
pub fn check(root: &Path, quotes: &Quotes, prefixes: &[&str], refresh: bool) -> Result<()> {
    let mut differences = Vec::new();
    let mut count = 0;
    for doc in DOCUMENTS {
        let path = root.join(doc);
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        count += text.matches(QUOTE).count() + text.matches(GENERATED).count()
            - text.matches(&format!("`{QUOTE}")).count()
            - text.matches(&format!("`{GENERATED}")).count();
        let checked = check_text(doc, &text, quotes, prefixes);
        if refresh && checked.refreshed != text {
            std::fs::write(&path, &checked.refreshed)
                .with_context(|| format!("writing {}", path.display()))?;
            println!("refreshed {doc}");
        }
        if refresh {
            // What a refresh cannot rewrite: quotes the code no longer produces, bad markers.
            let left = check_text(doc, &checked.refreshed, quotes, prefixes);
            differences.extend(left.differences);
        } else {
            differences.extend(checked.differences);
        }
    }
    if refresh && !differences.is_empty() {
        bail!(
            "refreshed, but {} quotes could not be rewritten (edit them by hand):\n{}",
            differences.len(),
            differences.join("\n")
        );
    }
    if !refresh && !differences.is_empty() {
        bail!(
            "{} of {count} quoted values differ from the code (tolerance {} % or one unit of \
             the last printed digit; `cargo xtask reproduce --refresh` rewrites them):\n{}",
            differences.len(),
            100.0 * REL_TOL,
            differences.join("\n")
        );
    }
    println!(
        "check: {count} quoted values and blocks in {} agree with the code",
        DOCUMENTS.join(", ")
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quotes() -> Quotes {
        let mut q = Quotes::default();
        q.value("a.x", 0.48612);
        q.value("a.pct", 51.4);
        q.block("a.table", "k E\n1 0.235\n");
        q
    }

    #[test]
    fn numbers_are_read_as_printed() {
        assert_eq!(parse_number("0.486 (saving"), Some((0.486, 3, 5)));
        assert_eq!(parse_number("51 %"), Some((51.0, 0, 2)));
        assert_eq!(parse_number("0.486."), Some((0.486, 3, 5)));
        assert_eq!(parse_number("x"), None);
    }

    #[test]
    fn quotes_agree_within_the_tolerance_and_fail_beyond() {
        let q = quotes();
        let good = "v <!-- quote: a.x -->0.486, s <!-- quote: a.pct -->51 %\n";
        assert!(check_text("d", good, &q, &["a."]).differences.is_empty());
        let bad = "v <!-- quote: a.x -->0.496\n";
        let c = check_text("d", bad, &q, &["a."]);
        assert_eq!(c.differences.len(), 1);
        assert!(c.differences[0].contains("`a.x` is quoted as 0.496 but the code gives 0.486"));
        assert_eq!(c.refreshed, "v <!-- quote: a.x -->0.486\n");
        assert!(check_text("d", bad, &q, &["b."]).differences.is_empty());
        let shown = "write `<!-- quote: NAME -->VALUE`\n";
        assert!(check_text("d", shown, &q, &["a.", "N"])
            .differences
            .is_empty());
        let unknown = "<!-- quote: a.y -->1\n";
        assert_eq!(check_text("d", unknown, &q, &["a."]).differences.len(), 1);
    }

    #[test]
    fn blocks_compare_words_and_numbers() {
        let q = quotes();
        let good = "<!-- generated: a.table -->\nk E\n1 0.2351\n<!-- end: a.table -->\n";
        assert!(check_text("d", good, &q, &["a."]).differences.is_empty());
        let bad = "<!-- generated: a.table -->\nk E\n1 0.300\n<!-- end: a.table -->\n";
        let c = check_text("d", bad, &q, &["a."]);
        assert_eq!(c.differences.len(), 1);
        assert_eq!(
            c.refreshed,
            "<!-- generated: a.table -->\nk E\n1 0.235\n<!-- end: a.table -->\n"
        );
    }
}
