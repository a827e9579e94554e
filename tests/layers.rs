//! The layer map of docs/architecture.md held to the code: every module of `src/` (and of
//! `xtask/src/`) is in the map's table once, and no `crate::…` path in a module names a module
//! of its own layer or of one above it. An import that runs upward fails here with its file,
//! line and the two layers.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The modules of each layer, read from a table of docs/architecture.md: its rows top to
/// bottom, so a module may use the modules of the rows below its own.
struct Layers {
    /// Module name → (rank, layer name); rank 0 is the bottom row.
    of: BTreeMap<String, (usize, String)>,
}

/// The table under the heading `heading` in `doc`: rows `| layer | `a`, `b` | … |`.
fn layers_from_doc(doc: &str, heading: &str) -> Result<Layers, String> {
    let start = doc
        .lines()
        .position(|l| l.trim() == heading)
        .ok_or_else(|| format!("docs/architecture.md has no heading '{heading}'"))?;
    let rows: Vec<(String, Vec<String>)> = doc
        .lines()
        .skip(start + 1)
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .filter_map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            let modules: Vec<String> = cells
                .get(1)?
                .split('`')
                .skip(1)
                .step_by(2)
                .map(str::to_string)
                .collect();
            (!modules.is_empty()).then(|| (cells[0].to_string(), modules))
        })
        .collect();
    if rows.is_empty() {
        return Err(format!(
            "the table under '{heading}' has no rows of modules"
        ));
    }
    let mut of = BTreeMap::new();
    for (i, (layer, modules)) in rows.iter().enumerate() {
        let rank = rows.len() - 1 - i;
        for m in modules {
            if let Some((_, other)) = of.insert(m.clone(), (rank, layer.clone())) {
                return Err(format!("`{m}` is in two layers: '{other}' and '{layer}'"));
            }
        }
    }
    Ok(Layers { of })
}

/// The top-level module a file of the crate belongs to: `attitude/euler.rs` → `attitude`,
/// `sim.rs` → `sim`, `web/shared_device.rs` → `web`; `None` for the crate root itself.
fn module_of(relative: &str) -> Option<String> {
    let first = relative.split('/').next()?;
    let name = first.strip_suffix(".rs").unwrap_or(first);
    (!matches!(name, "lib" | "main")).then(|| name.to_string())
}

/// The file's source without its comments and string literals (a path named in a comment or
/// a message is not an import), line breaks kept so lines still count.
fn code_only(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let mut chars = source.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for c in chars.by_ref() {
                    if c == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '/' if chars.peek() == Some(&'*') => {
                let mut last = ' ';
                for c in chars.by_ref() {
                    if c == '\n' {
                        out.push('\n');
                    }
                    if last == '*' && c == '/' {
                        break;
                    }
                    last = c;
                }
            }
            '"' => {
                let mut escaped = false;
                for c in chars.by_ref() {
                    if c == '\n' {
                        out.push('\n');
                    }
                    if escaped {
                        escaped = false;
                    } else if c == '\\' {
                        escaped = true;
                    } else if c == '"' {
                        break;
                    }
                }
                out.push_str("\"\"");
            }
            // A char literal such as '"', '{' or '\u{1b}' (a lifetime has no closing quote).
            '\'' => {
                let ahead: Vec<char> = chars.clone().take(12).collect();
                let length = if ahead.first() == Some(&'\\') {
                    ahead.iter().skip(2).position(|c| *c == '\'').map(|p| p + 3)
                } else if ahead.get(1) == Some(&'\'') {
                    Some(2)
                } else {
                    None
                };
                match length {
                    Some(n) => {
                        for _ in 0..n {
                            chars.next();
                        }
                        out.push_str("' '");
                    }
                    None => out.push(c),
                }
            }
            _ => out.push(c),
        }
    }
    out
}

/// The top-level modules `source` names through `crate::`, with the line of each: `crate::a`,
/// `crate::{a, b::c}`, and `super::super::…` climbing to the crate root from `depth` (the
/// file's depth below it: 0 for `sim.rs` and `attitude/mod.rs`, 1 for `attitude/euler.rs`).
fn crate_references(source: &str, depth: usize) -> Vec<(usize, String)> {
    let code = code_only(source);
    let mut found = Vec::new();
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (n, line) in code.lines().enumerate() {
        let mut roots: Vec<usize> = line.match_indices("crate::").map(|(i, _)| i + 7).collect();
        let supers = "super::".repeat(depth + 1);
        roots.extend(line.match_indices(&supers).map(|(i, _)| i + supers.len()));
        for at in roots {
            let rest = &line[at..];
            if let Some(group) = rest.strip_prefix('{') {
                // `crate::{a, b::{c, d}, e}`: the names at the group's first level, which may
                // run over several lines.
                let tail: String = std::iter::once(group)
                    .chain(code.lines().skip(n + 1))
                    .collect::<Vec<_>>()
                    .join("\n");
                let mut level = 0;
                let mut expect_name = true;
                for (i, c) in tail.char_indices() {
                    match c {
                        '{' => level += 1,
                        '}' if level == 0 => break,
                        '}' => level -= 1,
                        ',' if level == 0 => expect_name = true,
                        c if expect_name && level == 0 && (c.is_alphabetic() || c == '_') => {
                            found.push((n + 1, ident(&tail[i..])));
                            expect_name = false;
                        }
                        _ => {}
                    }
                }
            } else {
                let name = ident(rest);
                if !name.is_empty() {
                    found.push((n + 1, name));
                }
            }
        }
    }
    found
}

/// The crate's source files under `dir`, as paths relative to it with `/`, and their text.
fn sources(dir: &Path) -> Vec<(String, String)> {
    fn walk(dir: &Path, base: &Path, out: &mut Vec<(String, String)>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(&path, base, out);
            } else if path.extension().is_some_and(|x| x == "rs") {
                let relative = path.strip_prefix(base).unwrap();
                let name = relative
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect::<Vec<_>>()
                    .join("/");
                out.push((name, std::fs::read_to_string(&path).unwrap()));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out
}

/// The file's depth below the crate root, for `super::` (a `mod.rs` is its folder's module).
fn depth_of(relative: &str) -> usize {
    let parts = relative.split('/').count() - 1;
    if relative.ends_with("/mod.rs") {
        parts - 1
    } else {
        parts
    }
}

/// Every reference from a module to one of its own layer or above, as
/// `file:line: `from` (layer) uses `to` (layer)`; names that are not modules in the map (a
/// function of the crate root, a macro) are not imports of a layer and pass.
fn upward_imports(layers: &Layers, files: &[(String, String)]) -> Vec<String> {
    let mut problems = Vec::new();
    for (file, source) in files {
        let Some(from) = module_of(file) else {
            continue;
        };
        let Some((from_rank, from_layer)) = layers.of.get(&from) else {
            continue;
        };
        for (line, to) in crate_references(source, depth_of(file)) {
            if to == from {
                continue;
            }
            if let Some((to_rank, to_layer)) = layers.of.get(&to)
                && to_rank >= from_rank
            {
                let how = if to_rank == from_rank {
                    "its own layer"
                } else {
                    "a layer above"
                };
                problems.push(format!(
                    "{file}:{line}: `{from}` ({from_layer}) uses `{to}` ({to_layer}), {how}"
                ));
            }
        }
    }
    problems
}

/// The crate's top-level modules: its files and folders under `dir` but the crate root.
fn modules_in(files: &[(String, String)]) -> Vec<String> {
    let mut modules: Vec<String> = files.iter().filter_map(|(f, _)| module_of(f)).collect();
    modules.sort();
    modules.dedup();
    modules
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn doc() -> String {
    std::fs::read_to_string(root().join("docs/architecture.md")).unwrap()
}

/// The map and the code of one crate agree: each module in one layer, none missing or extra,
/// no import running upward.
fn check(heading: &str, dir: &str) {
    let layers = layers_from_doc(&doc(), heading).unwrap_or_else(|e| panic!("{e}"));
    let files = sources(&root().join(dir));
    let modules = modules_in(&files);
    let unmapped: Vec<&String> = modules
        .iter()
        .filter(|m| !layers.of.contains_key(*m))
        .collect();
    assert!(
        unmapped.is_empty(),
        "modules of {dir} missing from the table '{heading}' of docs/architecture.md: {unmapped:?}"
    );
    let gone: Vec<&String> = layers.of.keys().filter(|m| !modules.contains(m)).collect();
    assert!(
        gone.is_empty(),
        "the table '{heading}' of docs/architecture.md names modules {dir} does not have: {gone:?}"
    );
    let problems = upward_imports(&layers, &files);
    assert!(
        problems.is_empty(),
        "imports that run upward (docs/architecture.md, '{heading}'):\n{}",
        problems.join("\n")
    );
}

#[test]
fn no_import_of_the_program_runs_upward() {
    check("### The layer table", "src");
}

#[test]
fn no_import_of_xtask_runs_upward() {
    check("### The layer table of xtask", "xtask/src");
}

/// The check itself: an upward import planted in a bottom module is named, with its file and
/// line; one within a module, one downward, and names in comments and strings are not.
#[test]
fn a_planted_upward_import_is_named() {
    let doc = "### Layers\n\n| layer | modules |\n|---|---|\n| UI | `ui` |\n| flight | `sim` |\n\
               | attitude | `attitude`, `sphere` |\n";
    let layers = layers_from_doc(doc, "### Layers").unwrap();
    let files = vec![
        (
            "attitude/euler.rs".to_string(),
            "use super::Chart;\n// crate::ui in a comment\nfn f() { let s = \"crate::ui\"; }\n\
             use crate::{\n    sphere,\n    ui::Workbench,\n};\n"
                .to_string(),
        ),
        (
            "attitude/chart/deep.rs".to_string(),
            "use super::super::super::sim::Simulation;\n".to_string(),
        ),
        (
            "ui/mod.rs".to_string(),
            "use crate::{attitude::Euler, sim};\nuse crate::ui::panel;\n".to_string(),
        ),
        ("sim.rs".to_string(), "use crate::attitude;".to_string()),
    ];
    let problems = upward_imports(&layers, &files);
    assert_eq!(
        problems,
        vec![
            "attitude/euler.rs:4: `attitude` (attitude) uses `sphere` (attitude), its own layer",
            "attitude/euler.rs:4: `attitude` (attitude) uses `ui` (UI), a layer above",
            "attitude/chart/deep.rs:1: `attitude` (attitude) uses `sim` (flight), a layer above",
        ],
    );
    assert!(
        layers_from_doc("### L\n| a | `x` |\n| b | `x` |\n", "### L")
            .is_err_and(|e| e.contains("two layers"))
    );
}

/// The JS modules of `web/stereoflight/` and what each imports of the others, as the table of
/// docs/architecture.md (`| module | what it is | uses |`) has them: `(module, uses)`.
fn js_modules_from_doc(doc: &str) -> Vec<(String, Vec<String>)> {
    doc.lines()
        .skip_while(|line| !line.starts_with("| module | what it is | uses |"))
        .skip(2)
        .take_while(|line| line.starts_with('|'))
        .map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let module = cells[1].trim_matches('`').to_string();
            let uses = cells[cells.len() - 2]
                .split(',')
                .map(str::trim)
                .filter(|u| !u.is_empty() && *u != "—")
                .map(|u| format!("{u}.js"))
                .collect();
            (module, uses)
        })
        .collect()
}

/// The sibling modules a JS module imports (`from './x.js'`), sorted.
fn js_imports(source: &str) -> Vec<String> {
    let mut found: Vec<String> = source
        .match_indices("from './")
        .filter_map(|(at, quote)| {
            let rest = &source[at + quote.len()..];
            Some(rest[..rest.find('\'')?].to_string())
        })
        .collect();
    found.sort();
    found.dedup();
    found
}

#[test]
fn the_js_modules_import_what_the_map_says() {
    let mapped = js_modules_from_doc(&doc());
    let dir = root().join("web/stereoflight");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".js"))
        .collect();
    files.sort();
    let mut names: Vec<String> = mapped.iter().map(|(m, _)| m.clone()).collect();
    names.sort();
    assert_eq!(
        names, files,
        "docs/architecture.md's table of web/stereoflight/ and the folder differ"
    );
    for (module, mut uses) in mapped {
        uses.sort();
        let source = std::fs::read_to_string(dir.join(&module)).unwrap();
        assert_eq!(
            js_imports(&source),
            uses,
            "web/stereoflight/{module} imports other modules than docs/architecture.md says"
        );
    }
}

#[test]
fn a_js_import_is_read_from_its_line() {
    let source = "import { a } from './budget.js';\nimport init from '../pkg/x.js';\n\
                  import { b, c } from './options.js';\n// import { d } from './budget.js';\n";
    assert_eq!(js_imports(source), vec!["budget.js", "options.js"]);
    let doc = "| module | what it is | uses |\n|---|---|---|\n| `a.js` | one, two | b, c |\n\
               | `b.js` | none | — |\n\nafter\n";
    assert_eq!(
        js_modules_from_doc(doc),
        vec![
            (
                "a.js".to_string(),
                vec!["b.js".to_string(), "c.js".to_string()]
            ),
            ("b.js".to_string(), vec![]),
        ]
    );
}
