//! Reading input files: the one reader every command's input goes through (regular files only,
//! at most [`MAX_INPUT_BYTES`]), the RON options every corpus and scene file is read with, errors
//! as `path:line:col: message` in the words of the file (no parser internals), and the position
//! of a field in RON text, so that a validation error can give its line and column too.

use std::fmt;
use std::io::Read;
use std::path::{Path, PathBuf};

use ron::extensions::Extensions;

/// The largest input file read, in bytes (64 MiB: a scene of about three million vertices, far
/// more than any method here renders in reasonable time). A larger file is refused before it
/// is read.
pub const MAX_INPUT_BYTES: u64 = 64 << 20;

/// A file that could not be loaded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LoadError {
    /// The file, as its path was given.
    pub path: PathBuf,
    /// Where in it (1-based line and column), when the parser knows.
    pub position: Option<(usize, usize)>,
    /// What was wrong, or what was expected.
    pub message: String,
}

impl LoadError {
    /// An error about the file as a whole (no position).
    pub fn new(path: &Path, message: impl Into<String>) -> LoadError {
        LoadError { path: path.to_owned(), position: None, message: message.into() }
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, col)) => write!(f, "{}:{line}:{col}: {}", self.path.display(), self.message),
            None => write!(f, "{}: {}", self.path.display(), self.message),
        }
    }
}

impl std::error::Error for LoadError {}

/// The RON options every corpus and scene file is read with: `Some(..)` may be left out, and
/// a variant that wraps a struct may be written `Name(field: ..)` rather than `Name((field: ..))`.
pub fn ron_options() -> ron::Options {
    ron::Options::default()
        .with_default_extension(Extensions::IMPLICIT_SOME | Extensions::UNWRAP_VARIANT_NEWTYPES)
}

/// Parses RON text as a `T`, naming `path` in the error. A leading UTF-8 byte order mark is
/// skipped (editors on Windows write one).
///
/// # Errors
///
/// [`LoadError`] with `path:line:col` and the message in the file's words when the text is not RON of a `T`.
pub fn parse_ron<T: serde::de::DeserializeOwned>(text: &str, path: &Path) -> Result<T, LoadError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    ron_options().from_str(text).map_err(|e| {
        let position = (e.span.start.line, e.span.start.col);
        LoadError {
            path: path.to_owned(),
            position: Some(position),
            message: message(&e.code, text, position),
        }
    })
}

/// A parse error in the file's words: the field or value expected, never a Rust type's name
/// or a hint about the parser's own options.
fn message(code: &ron::Error, text: &str, (line, col): (usize, usize)) -> String {
    use ron::Error as E;
    let list = |names: &[&str]| names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
    let fraction = fractional_after_integer(text, line, col);
    match code {
        // `width: 16.0` stops at the point: say what the field needed.
        E::ExpectedComma | E::ExpectedStructLikeEnd | E::ExpectedArrayEnd | E::TrailingCharacters
            if fraction.is_some() =>
        {
            let field = fraction.unwrap_or_default();
            format!("{field}expected a whole number (an integer), found a number with a fraction or exponent")
        }
        E::InvalidValueForType { expected, found } => format!("expected {}, found {found}", words(expected)),
        E::Message(m) => m.clone(),
        E::NoSuchStructField { expected, found, .. } => {
            format!("unknown field `{found}`; expected one of {}", list(expected))
        }
        E::MissingStructField { field, .. } => format!("missing field `{field}`"),
        E::DuplicateStructField { field, .. } => format!("field `{field}` given twice"),
        E::NoSuchEnumVariant { expected, found, .. } => {
            format!("unknown name `{found}`; expected one of {}", list(expected))
        }
        E::SuggestRawIdentifier(found) | E::InvalidIdentifier(found) => {
            format!("`{found}` is not a name; expected a field name or a value")
        }
        // `expected` is the Rust type's name, which the file never needs to write.
        E::ExpectedDifferentStructName { found, .. } => {
            format!("unexpected name `{found}` before the bracket (leave it out)")
        }
        E::ExpectedNamedStructLike(_) | E::ExpectedStructName(_) => "expected opening `(`".to_owned(),
        E::ExceededRecursionLimit => "nested too deeply (more than 128 levels of brackets)".to_owned(),
        E::Eof => "unexpected end of the file".to_owned(),
        E::TrailingCharacters => "unexpected text after the end of the value".to_owned(),
        E::UnclosedLineComment => "unclosed comment at the end of the file".to_owned(),
        other => {
            // ron's remaining messages are short and name no type ("Expected opening `(`").
            let m = other.to_string();
            let mut chars = m.chars();
            chars.next().map(|c| c.to_lowercase().chain(chars).collect()).unwrap_or(m)
        }
    }
}

/// What serde calls a type expected, in the file's words (`u32` is a whole number >= 0).
fn words(expected: &str) -> String {
    let unsigned = ["u8", "u16", "u32", "u64", "usize", "a u8", "a u16", "a u32", "a u64"];
    let signed = ["i8", "i16", "i32", "i64", "isize", "an i8", "an i16", "an i32", "an i64"];
    if unsigned.contains(&expected) {
        "a whole number >= 0".to_owned()
    } else if signed.contains(&expected) {
        "a whole number".to_owned()
    } else if ["f64", "f32", "an f64", "an f32"].contains(&expected) {
        "a number".to_owned()
    } else if expected.starts_with("struct ") {
        "a bracketed group of fields, `(name: value, ...)`".to_owned()
    } else {
        expected.to_owned()
    }
}

/// When the error at (line, col) is just after an integer's digits and at a `.` or an
/// exponent (`16.0`, `1e3`), the field name before it as `name: ` (or "" when there is none).
fn fractional_after_integer(text: &str, line: usize, col: usize) -> Option<String> {
    let at = offset(text, line, col)?;
    let rest = &text[at..];
    if !(rest.starts_with('.') || rest.starts_with('e') || rest.starts_with('E')) {
        return None;
    }
    let before = text[..at].trim_end_matches(|c: char| c.is_ascii_digit());
    if before.len() == at {
        return None; // no digits just before
    }
    let before = before.trim_end_matches(['+', '-']).trim_end();
    let name = before.strip_suffix(':').map(|b| {
        let b = b.trim_end();
        let start = b.rfind(|c: char| !(c.is_alphanumeric() || c == '_')).map_or(0, |i| i + 1);
        &b[start..]
    });
    Some(name.filter(|n| !n.is_empty()).map(|n| format!("{n}: ")).unwrap_or_default())
}

/// The byte offset of a 1-based (line, column in characters).
fn offset(text: &str, line: usize, col: usize) -> Option<usize> {
    let start = if line <= 1 { 0 } else { text.match_indices('\n').nth(line - 2)?.0 + 1 };
    let line_text = &text[start..];
    Some(start + line_text.char_indices().nth(col.saturating_sub(1)).map_or(line_text.len(), |(i, _)| i))
}

/// The 1-based (line, column) of a byte offset.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[line_start..].chars().count() + 1)
}

/// Reads an input file whole: a regular file (not a folder, device or FIFO, which could block
/// or never end) of at most [`MAX_INPUT_BYTES`], checked before it is read.
///
/// # Errors
///
/// [`LoadError`] naming the file: missing or unreadable, a folder, device or FIFO, or over
/// [`MAX_INPUT_BYTES`].
pub fn read_input(path: &Path) -> Result<Vec<u8>, LoadError> {
    let fail = |message: String| LoadError::new(path, message);
    let metadata = std::fs::metadata(path).map_err(|e| fail(format!("cannot read: {}", io_message(&e))))?;
    if !metadata.is_file() {
        return Err(fail(format!("cannot read: {}, not a regular file", kind(&metadata.file_type()))));
    }
    let file = std::fs::File::open(path).map_err(|e| fail(format!("cannot read: {}", io_message(&e))))?;
    let too_large = |size: u64| {
        fail(format!(
            "the file is {size} bytes, over the limit of {MAX_INPUT_BYTES} bytes (64 MiB) for an input file"
        ))
    };
    if metadata.len() > MAX_INPUT_BYTES {
        return Err(too_large(metadata.len()));
    }
    // Read one byte past the limit, so that a file still growing cannot pass it either.
    let mut bytes = Vec::with_capacity(metadata.len() as usize);
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(format!("cannot read: {}", io_message(&e))))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

/// Reads an input file as text (see [`read_input`]), naming it in the error.
///
/// # Errors
///
/// Those of [`read_input`], and a [`LoadError`] when the file is not UTF-8.
pub fn read_text(path: &Path) -> Result<String, LoadError> {
    String::from_utf8(read_input(path)?).map_err(|e| {
        LoadError::new(
            path,
            format!(
                "not UTF-8 text (byte {} is not part of a UTF-8 character)",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// What a file that is not a regular file is, in words.
fn kind(t: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() { "a folder" } else { "not a file" }
}

/// An IO error without the `(os error N)` suffix.
fn io_message(e: &std::io::Error) -> String {
    let m = e.to_string();
    match m.find(" (os error") {
        Some(i) => m[..i].to_owned(),
        None => m,
    }
}

/// One step of a path into a RON value: a field of a struct (or of a struct variant), or an
/// element of a list or tuple.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key<'a> {
    /// A field by its name.
    Field(&'a str),
    /// An element by its index, from 0.
    Index(usize),
}

/// The keys of a path written as the validation errors write it: `lights[2].flaps.x[1]`.
pub fn keys(path: &str) -> Vec<Key<'_>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = part.split_once('[').map_or((part, ""), |(n, r)| (n, r));
        if !name.is_empty() {
            out.push(Key::Field(name));
        }
        while let Some((index, tail)) = rest.split_once(']') {
            if let Ok(i) = index.parse() {
                out.push(Key::Index(i));
            }
            rest = tail.strip_prefix('[').unwrap_or(tail);
        }
    }
    out
}

/// The 1-based (line, column) where the value at `path` (see [`keys`]) starts in RON `text`,
/// when the text writes it (a field left to its default has no position).
pub(crate) fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    let scan = Scan { b: text.as_bytes() };
    let mut at = scan.skip_blank(if text.starts_with('\u{feff}') { 3 } else { 0 });
    for key in keys(path) {
        at = scan.child(at, key)?;
    }
    Some(line_col(text, at))
}

/// A structural scan of RON text: just enough to walk to a field (strings, comments, brackets).
struct Scan<'t> {
    b: &'t [u8],
}

impl Scan<'_> {
    fn at(&self, i: usize) -> u8 {
        self.b.get(i).copied().unwrap_or(0)
    }

    /// Past white space and comments (block comments nest, as in RON).
    fn skip_blank(&self, mut i: usize) -> usize {
        loop {
            match (self.at(i), self.at(i + 1)) {
                (c, _) if c.is_ascii_whitespace() => i += 1,
                (b'/', b'/') => {
                    while i < self.b.len() && self.b[i] != b'\n' {
                        i += 1;
                    }
                }
                (b'/', b'*') => {
                    let mut depth = 0;
                    while i < self.b.len() {
                        match (self.at(i), self.at(i + 1)) {
                            (b'/', b'*') => (depth, i) = (depth + 1, i + 2),
                            (b'*', b'/') => {
                                (depth, i) = (depth - 1, i + 2);
                                if depth == 0 {
                                    break;
                                }
                            }
                            _ => i += 1,
                        }
                    }
                }
                _ => return i,
            }
        }
    }

    /// Past an identifier or number token.
    fn skip_word(&self, mut i: usize) -> usize {
        while matches!(self.at(i), b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'_' | b'.' | b'+' | b'-' | b'#')
        {
            i += 1;
        }
        i
    }

    /// Past one value: a string, a bracketed group, or a word (with the group that follows a
    /// name, as in `Ambient(..)`).
    fn skip_value(&self, i: usize) -> usize {
        let i = self.skip_blank(i);
        match self.at(i) {
            b'"' | b'\'' => self.skip_quoted(i),
            b'(' | b'[' | b'{' => self.skip_group(i),
            _ => {
                let end = self.skip_word(i);
                let next = self.skip_blank(end);
                if end > i && self.at(next) == b'(' { self.skip_group(next) } else { end.max(i + 1) }
            }
        }
    }

    fn skip_quoted(&self, i: usize) -> usize {
        let quote = self.b[i];
        let mut j = i + 1;
        while j < self.b.len() && self.b[j] != quote {
            j += if self.b[j] == b'\\' { 2 } else { 1 };
        }
        j + 1
    }

    fn skip_group(&self, i: usize) -> usize {
        let mut j = i + 1;
        loop {
            j = self.skip_blank(j);
            match self.at(j) {
                0 => return j,
                b')' | b']' | b'}' => return j + 1,
                b',' => j += 1,
                _ => j = self.skip_value(j),
            }
        }
    }

    /// The start of the value at `key` inside the value starting at `i`.
    fn child(&self, i: usize, key: Key) -> Option<usize> {
        let mut i = self.skip_blank(i);
        // A name before the bracket (a variant, or `Some`): look inside.
        let word = self.skip_word(i);
        if word > i {
            i = self.skip_blank(word);
        }
        let open = self.at(i);
        if !matches!(open, b'(' | b'[') {
            return None;
        }
        let mut j = i + 1;
        let mut index = 0;
        loop {
            j = self.skip_blank(j);
            if matches!(self.at(j), 0 | b')' | b']' | b'}') {
                return None;
            }
            let start = j;
            let name_end = self.skip_word(j);
            let colon = self.skip_blank(name_end);
            let named = open == b'(' && name_end > j && self.at(colon) == b':';
            // A single unnamed value wrapping the one we look in: `Some((..))`, `Some([..])`.
            if !named && index == 0 && open == b'(' {
                let end = self.skip_blank(self.skip_value(start));
                if self.at(end) == b')'
                    && matches!(self.at(self.skip_blank(self.skip_word(start))), b'(' | b'[')
                {
                    return self.child(start, key);
                }
            }
            match key {
                Key::Field(k) if named && &self.b[j..name_end] == k.as_bytes() => {
                    return Some(self.skip_blank(colon + 1));
                }
                Key::Index(n) if !named && index == n => return Some(start),
                _ => {}
            }
            j = self.skip_value(if named { colon + 1 } else { j });
            j = self.skip_blank(j);
            if self.at(j) == b',' {
                j += 1;
            }
            index += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "(\n  viewport: (width: 8, height: 8), // a comment (with a bracket\n  lights: [Ambient(intensity: 0.2), Warn(position: (1.0, 2.0, 3.0), flaps: Some((x: (0.0, 4.0))))],\n  polygons: [\n    (id: \"A\", vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0)]),\n    (id: \"B)\", normals: Some([(0.0, 0.0, 1.0)]), vertices: [(1.0, 2.0, 3.0)]),\n  ],\n)";

    #[test]
    fn a_field_is_found_by_its_path() {
        assert_eq!(locate(TEXT, "viewport.height"), Some((2, 32)));
        assert_eq!(locate(TEXT, "lights[0].intensity"), Some((3, 31)));
        assert_eq!(locate(TEXT, "lights[1].position[2]"), Some((3, 63)));
        assert_eq!(locate(TEXT, "lights[1].flaps.x[1]"), Some((3, 91)));
        assert_eq!(locate(TEXT, "polygons[1].vertices[0][2]"), Some((6, 72)));
        assert_eq!(locate(TEXT, "polygons[1].normals[0]"), Some((6, 31)));
        assert_eq!(locate(TEXT, "polygons[0].id"), Some((5, 10)));
        assert_eq!(locate(TEXT, "polygons[2]"), None);
        assert_eq!(locate(TEXT, "background"), None);
    }

    #[test]
    fn paths_split_into_keys() {
        assert_eq!(
            keys("lights[2].flaps.x[1]"),
            [Key::Field("lights"), Key::Index(2), Key::Field("flaps"), Key::Field("x"), Key::Index(1)]
        );
        assert_eq!(keys("vertices[1][2]"), [Key::Field("vertices"), Key::Index(1), Key::Index(2)]);
    }

    fn parse_error(text: &str) -> String {
        #[derive(serde::Deserialize, Debug)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct Viewport {
            width: u32,
            height: u32,
        }
        parse_ron::<Viewport>(text, Path::new("v.ron")).unwrap_err().to_string()
    }

    #[test]
    fn rust_type_names_become_words() {
        assert_eq!(words("u32"), "a whole number >= 0");
        assert_eq!(words("f64"), "a number");
        assert_eq!(words("struct SceneSpec"), "a bracketed group of fields, `(name: value, ...)`");
        assert_eq!(words("a sequence"), "a sequence");
    }

    #[test]
    fn parse_errors_name_what_the_file_needed() {
        assert_eq!(
            parse_error("(width: 16.0, height: 8)"),
            "v.ron:1:11: width: expected a whole number (an integer), found a number with a fraction or exponent"
        );
        assert!(
            parse_ron::<(u32, u32)>("\u{feff}(16, 8)", Path::new("v.ron")).is_ok(),
            "a byte order mark is skipped"
        );
        let deep = format!("{}{}", "[".repeat(200), "]".repeat(200));
        let e = parse_ron::<serde::de::IgnoredAny>(&deep, Path::new("v.ron")).unwrap_err().to_string();
        assert!(e.ends_with("nested too deeply (more than 128 levels of brackets)"), "{e}");
    }
}
