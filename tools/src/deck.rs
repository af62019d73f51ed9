//! The lecture deck: `DIR/index.html` of `chiaro figures`, every figure in the notes' order.
//!
//! A chapter of the notes is an `<h2>`, a section an `<h3>`, with a table of contents of anchor
//! links at the top. A figure goes to the section whose file-name start it has (the longest
//! that matches: `hidden-painter-` before `hidden-`), so a new figure named like its neighbours
//! lands beside them; one that matches nothing goes to a last "Other figures" chapter. Each
//! image links to its full-size PNG, and a traced figure to its step-through page. The page
//! has a viewport meta tag and no width cap, so a phone lays it out at its own width and a
//! 1920-pixel projector shows the figures large.

use std::fmt::Write as _;

use crate::draw::frame;
use crate::view::escape;

/// One figure on the page.
pub struct Entry {
    /// The PNG's file name.
    pub file: String,
    /// Its title (no two alike).
    pub title: String,
    /// The notes' section it illustrates, as the figure names it.
    pub section: String,
    /// The caption.
    pub caption: String,
    /// Its step-through page, if it has one.
    pub steps: Option<String>,
}

/// A chapter of the notes: its sections, each with the file-name starts of its figures.
type Chapter = (&'static str, &'static [(&'static str, &'static [&'static str])]);

/// The notes' order (the syllabus: colour models, illumination, shading, hidden surfaces, then
/// motion specification).
pub const NOTES: &[Chapter] = &[
    (
        "Colour models",
        &[
            ("Properties of light", &["light-properties", "colour-properties", "colour-spectrum"]),
            ("CIE chromaticity diagram", &["cie-"]),
            ("RGB colour model", &["colour-rgb", "colour-"]),
            ("HSV colour model", &["colour-hsv"]),
            ("HLS colour model", &["colour-hls"]),
            ("CMY colour model", &["colour-cmy"]),
            ("YIQ colour model", &["colour-yiq"]),
        ],
    ),
    (
        "Illumination models",
        &[
            (
                "Light sources, ambient light and diffuse reflection",
                &["light-diffuse", "light-ambient", "light-sources"],
            ),
            ("Specular reflection and the Phong model", &["light-phong", "light-cos", "light-specular"]),
            ("Combined diffuse and specular reflection, several light sources", &["light-"]),
            ("The Warn model", &["light-warn"]),
        ],
    ),
    (
        "Shading algorithms",
        &[
            ("Halftone shading", &["halftone-"]),
            ("Gouraud shading", &["shade-"]),
            ("Phong shading", &["shade-phong"]),
        ],
    ),
    (
        "Hidden surfaces",
        &[
            ("Back-face detection and removal", &["hidden-backface"]),
            ("The depth buffer (z-buffer)", &["hidden-zbuffer", "hidden-depth"]),
            ("Depth sorts (the painter's algorithm)", &["hidden-painter"]),
            ("Area subdivision (Warnock)", &["hidden-warnock"]),
            ("The methods compared", &["hidden-"]),
        ],
    ),
    ("Motion specification", &[("Geometric, kinematic, physical and procedural motion", &["motion-"])]),
];

/// Where a figure comes from, as its caption ends: "Notes: <section>" for a built-in figure's
/// section or a case's source in the notes (without its "notes, " and its "; hand calculation
/// in the comment": the arithmetic is the case file's), "Source: …" for any other source.
fn attribution(section: &str) -> String {
    match section.strip_prefix("notes, ").or_else(|| section.strip_prefix("Notes, ")) {
        Some(rest) => frame::attribution(&frame::section(&format!("notes, {rest}"))),
        None if section.starts_with("Source: ") => section.to_string(),
        None => format!("Notes: {section}"),
    }
}

/// The chapter and section of a figure file: the longest matching start.
pub fn place(file: &str) -> Option<(usize, usize)> {
    let mut best: Option<(usize, (usize, usize))> = None;
    for (c, (_, sections)) in NOTES.iter().enumerate() {
        for (s, (_, starts)) in sections.iter().enumerate() {
            for start in *starts {
                if file.starts_with(start) && best.is_none_or(|(len, _)| start.len() > len) {
                    best = Some((start.len(), (c, s)));
                }
            }
        }
    }
    best.map(|(_, at)| at)
}

/// An anchor for a heading.
fn slug(s: &str) -> String {
    let mut out = String::new();
    for ch in s.chars() {
        if ch.is_ascii_alphanumeric() {
            out.push(ch.to_ascii_lowercase());
        } else if !out.ends_with('-') && !out.is_empty() {
            out.push('-');
        }
    }
    out.trim_end_matches('-').to_string()
}

const STYLE: &str = "body{font:18px/1.5 system-ui,-apple-system,\"Segoe UI\",sans-serif;margin:0 auto;padding:0 2vw 3em;color:#111;background:#fff}\
h1{font-size:1.8em;margin:.8em 0 .2em}h2{font-size:1.5em;margin:1.6em 0 .3em;border-bottom:2px solid #ddd}\
h3{font-size:1.2em;margin:1.2em 0 .4em}nav ol{margin:.2em 0}nav>ol{columns:2 22em}\
.figures{display:grid;grid-template-columns:repeat(auto-fill,minmax(min(100%,820px),1fr));gap:1.5em 2vw}\
figure{margin:0}figure img{width:100%;height:auto;border:1px solid #ccc;display:block}\
figcaption{margin-top:.5em}.notes{color:#555}.steps{white-space:nowrap}\
@media (max-width:600px){body{font-size:16px;padding:0 3vw 2em}nav>ol{columns:1}}";

/// The deck page.
pub fn page(figures: &[Entry]) -> String {
    // Chapter, then section, then the figures' order as given.
    let mut placed: Vec<(usize, usize, &Entry)> = figures
        .iter()
        .map(|f| {
            let (c, s) = place(&f.file).unwrap_or((NOTES.len(), 0));
            (c, s, f)
        })
        .collect();
    placed.sort_by_key(|&(c, s, _)| (c, s));
    let heading = |c: usize, s: usize| -> (&str, &str) {
        match NOTES.get(c) {
            Some((chapter, sections)) => (chapter, sections[s].0),
            None => ("Other figures", "Other figures"),
        }
    };

    let mut h = String::from(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>Light, colour, shading and hidden surfaces: the lecture figures</title>\n",
    );
    let _ = write!(h, "<style>{STYLE}</style>\n</head>\n<body>\n");
    h.push_str(
        "<h1>Light, colour, shading and hidden surfaces</h1>\n<p>The lecture figures, in the order of the notes. \
         Each is computed by the engine from the notes' own examples; click a figure for the full-size picture, \
         and <em>step through</em> to watch its algorithm run step by step.</p>\n",
    );
    // The table of contents.
    h.push_str("<nav aria-label=\"contents\">\n<h2 id=\"contents\">Contents</h2>\n<ol>\n");
    let mut last: Option<(usize, usize)> = None;
    for &(c, s, _) in &placed {
        let (chapter, section) = heading(c, s);
        if last.map(|(lc, _)| lc) != Some(c) {
            if last.is_some() {
                h.push_str("</ol></li>\n");
            }
            let _ = writeln!(h, "<li><a href=\"#{}\">{}</a><ol>", slug(chapter), escape(chapter));
        }
        if last != Some((c, s)) {
            let _ = writeln!(h, "<li><a href=\"#{}\">{}</a></li>", slug(section), escape(section));
        }
        last = Some((c, s));
    }
    if last.is_some() {
        h.push_str("</ol></li>\n");
    }
    h.push_str("</ol>\n</nav>\n");
    // The chapters.
    let mut last: Option<(usize, usize)> = None;
    for &(c, s, f) in &placed {
        let (chapter, section) = heading(c, s);
        if last != Some((c, s)) {
            if last.is_some() {
                h.push_str("</div>\n");
            }
            if last.map(|(lc, _)| lc) != Some(c) {
                let _ = writeln!(h, "<h2 id=\"{}\">{}</h2>", slug(chapter), escape(chapter));
            }
            if section != chapter {
                let _ = writeln!(h, "<h3 id=\"{}\">{}</h3>", slug(section), escape(section));
            }
            h.push_str("<div class=\"figures\">\n");
        }
        last = Some((c, s));
        let notes = attribution(&f.section);
        let steps = match &f.steps {
            Some(p) => format!(" <a class=\"steps\" href=\"{}\">Step through ▶</a>", escape(p)),
            None => String::new(),
        };
        let _ = write!(
            h,
            "<figure id=\"{id}\">\n<a href=\"{file}\"><img src=\"{file}\" alt=\"{title}\" width=\"1600\" height=\"1000\"></a>\n\
             <figcaption><strong>{title}.</strong> {caption} <span class=\"notes\">({notes}.)</span>{steps}</figcaption>\n</figure>\n",
            id = escape(f.file.trim_end_matches(".png")),
            file = escape(&f.file),
            title = escape(&f.title),
            caption = escape(&f.caption),
            notes = escape(notes.trim_end_matches('.')),
        );
    }
    if last.is_some() {
        h.push_str("</div>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(file: &str, title: &str) -> Entry {
        Entry {
            file: file.into(),
            title: title.into(),
            section: "notes, Colour Models & CIE".into(),
            caption: "x".into(),
            steps: None,
        }
    }

    #[test]
    fn figures_go_to_the_longest_matching_section_in_the_notes_order() {
        assert_eq!(place("hidden-painter-swap.png"), Some((3, 2)));
        assert_eq!(place("hidden-accuracy.png"), Some((3, 4)));
        assert_eq!(place("colour-hsv-hexcone-top.png"), Some((0, 3)));
        assert_eq!(place("colour-odd.png"), Some((0, 2)));
        assert_eq!(place("shade-phong-edge.png"), Some((2, 2)));
        assert_eq!(place("teapot.png"), None);
        let html = page(&[
            entry("hidden-zbuffer-a.png", "Z"),
            entry("cie-diagram.png", "C"),
            entry("teapot.png", "T"),
        ]);
        let at = |s: &str| html.find(s).unwrap_or_else(|| panic!("{s} missing"));
        assert!(at("<h2 id=\"colour-models\">") < at("<h2 id=\"hidden-surfaces\">"));
        assert!(at("<h2 id=\"hidden-surfaces\">") < at("<h2 id=\"other-figures\">"));
        assert!(at("href=\"#cie-chromaticity-diagram\"") < at("<h3 id=\"cie-chromaticity-diagram\">"));
    }

    #[test]
    fn the_deck_escapes_links_each_image_and_cites_the_notes_once() {
        let mut e = entry("a.png", "A <b>");
        e.steps = Some("a.html".into());
        let html = page(&[e]);
        assert!(html.contains("<a href=\"a.png\"><img src=\"a.png\" alt=\"A &lt;b&gt;\""));
        assert!(html.contains("(Notes: Colour Models &amp; CIE.)"), "the section without a doubled 'notes,'");
        assert!(html.contains("<a class=\"steps\" href=\"a.html\">"));
        assert!(html.contains("<meta name=\"viewport\""));
        assert!(!html.contains("max-width:1000px"));
    }

    #[test]
    fn a_caption_names_the_notes_section_without_where_its_arithmetic_is() {
        assert_eq!(
            attribution("notes, Phong Shading; hand calculation in the comment"),
            "Notes: Phong Shading"
        );
        assert_eq!(attribution("Properties of Light"), "Notes: Properties of Light");
        assert_eq!(attribution("Source: my own arithmetic"), "Source: my own arithmetic");
    }
}
