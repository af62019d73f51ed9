//! The pages in a real browser (headless Chromium): a step-through page written by `chiaro
//! view` plays by its keys and buttons and shows, at `#step=N`, exactly the picture `chiaro draw
//! --step N` writes; the lecture deck written by `chiaro figures` loads every image and reads
//! at projector and phone widths. Screenshots go to the test's scratch folder under the target
//! directory (`browser/`) for a person to look at.

mod cdp;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use cdp::{Browser, base64_decode};
use serde_json::json;

use super::common::*;

/// Where the screenshots go.
fn shots() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("browser");
    std::fs::create_dir_all(&dir).expect("the screenshot folder");
    dir
}

fn url(path: &Path) -> String {
    format!("file://{}", path.canonicalize().expect("the page exists").display())
}

/// The step shown: the counter's number, the marked list items, the address's `#step=`.
fn shown(b: &mut Browser) -> (String, Vec<String>, String) {
    let counter =
        b.eval("document.getElementById('counter').textContent").as_str().unwrap_or_default().to_string();
    let marked = b.eval("[...document.querySelectorAll('#steps li.current')].map(li => li.id)");
    let marked = marked.as_array().unwrap().iter().map(|v| v.as_str().unwrap().to_string()).collect();
    let hash = b.eval("location.hash").as_str().unwrap_or_default().to_string();
    (counter, marked, hash)
}

fn assert_at(b: &mut Browser, step: usize, last: usize) {
    let (counter, marked, hash) = shown(b);
    assert_eq!(counter, format!("step {step} of 0–{last}"));
    assert_eq!(marked, vec![format!("s{step}")], "exactly the current step is highlighted");
    if step > 0 || !hash.is_empty() {
        assert_eq!(hash, format!("#step={step}"));
    }
}

/// The pixels of the frame the page shows, read back from its canvas.
fn frame_pixels(b: &mut Browser, step: usize) -> image::RgbaImage {
    // The canvas says which frame it has painted once its parts are decoded.
    let painted = format!("document.getElementById('frame').dataset.frame === String(FRAME_OF[{step}])");
    let start = Instant::now();
    while b.eval(&painted) != json!(true) {
        assert!(start.elapsed() < Duration::from_secs(30), "the frame of step {step} was not painted");
        std::thread::sleep(Duration::from_millis(50));
    }
    let data = b.eval("document.getElementById('frame').toDataURL('image/png')");
    let data = data.as_str().expect("the canvas as a data URL");
    let png = base64_decode(data.strip_prefix("data:image/png;base64,").expect("a PNG data URL"));
    image::load_from_memory(&png).expect("the frame decodes").to_rgba8()
}

#[test]
fn a_step_through_page_plays_in_a_real_browser_and_shows_what_draw_draws() {
    let dir = scratch("browser-view");
    let case = repo_root().join("corpus/hidden/painter/swap.ron");
    let case = case.to_str().unwrap();
    let out = chiaro_in(&dir, &["view", case, "-o", "swap.html"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let steps = stdout(&chiaro(&["trace", "--format", "json", case])).lines().count();
    let last = steps - 1;
    let page = dir.join("swap.html");

    let mut b = Browser::launch(1280, 900);
    b.open(&url(&page));
    assert_at(&mut b, 0, last);
    frame_pixels(&mut b, 0);
    assert_eq!(b.eval("performance.getEntriesByType('resource').length"), json!(0), "nothing is loaded");
    b.screenshot(&shots().join("view-desktop.png"));

    // → k times, ← once.
    for _ in 0..5 {
        b.key("ArrowRight");
    }
    assert_at(&mut b, 5, last);
    b.key("ArrowLeft");
    assert_at(&mut b, 4, last);
    let sentence = b.eval("document.getElementById('sentence').textContent");
    let listed = b.eval("document.getElementById('s4').textContent");
    assert_eq!(sentence, json!(format!("Step 4: {}", listed.as_str().unwrap())));

    // End, Home, and space to play and pause.
    b.key("End");
    assert_at(&mut b, last, last);
    b.key("Home");
    assert_at(&mut b, 0, last);
    b.key(" ");
    let start = Instant::now();
    while b.eval("document.getElementById('counter').textContent") == json!(format!("step 0 of 0–{last}")) {
        assert!(start.elapsed() < Duration::from_secs(10), "space did not start playing");
        std::thread::sleep(Duration::from_millis(50));
    }
    assert_eq!(b.eval("document.getElementById('play').getAttribute('aria-label')"), json!("pause"));
    b.key(" ");
    let (paused, _, _) = shown(&mut b);
    std::thread::sleep(Duration::from_millis(1500));
    assert_eq!(shown(&mut b).0, paused, "space paused it");

    // The buttons and a click on a step.
    b.eval("document.getElementById('last').click()");
    assert_at(&mut b, last, last);
    b.eval("document.getElementById('s2').click()");
    assert_at(&mut b, 2, last);

    // #step=N opens at step N, showing exactly `chiaro draw --step N`'s picture.
    for n in [9, 3] {
        b.open("about:blank");
        b.open(&format!("{}#step={n}", url(&page)));
        assert_at(&mut b, n, last);
        let out = chiaro_in(&dir, &["draw", case, "--step", &n.to_string(), "-o", "step.png"]);
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        let want = image::open(dir.join("step.png")).unwrap().to_rgba8();
        let got = frame_pixels(&mut b, n);
        assert_eq!(got.dimensions(), want.dimensions());
        let differ = got.pixels().zip(want.pixels()).filter(|(a, b)| a != b).count();
        assert_eq!(differ, 0, "step {n}: {differ} pixels differ from chiaro draw --step {n}");
    }

    // A phone: one column, nothing wider than the screen.
    b.resize(400, 800, true);
    b.open("about:blank");
    b.open(&format!("{}#step=7", url(&page)));
    assert_at(&mut b, 7, last);
    frame_pixels(&mut b, 7);
    assert_eq!(b.eval("document.documentElement.scrollWidth <= window.innerWidth"), json!(true));
    b.screenshot(&shots().join("view-phone.png"));
}

#[test]
fn a_page_without_a_figure_plays_its_steps_in_a_real_browser() {
    let dir = scratch("browser-nofigure");
    // `--method auto` has no figure (colour cases have one now: the colour in its solid).
    let case = repo_root().join("corpus/hidden/auto/layers-in-order-paint-without-depth-buffer.ron");
    let out = chiaro_in(&dir, &["view", case.to_str().unwrap(), "-o", "cmy.html"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let mut b = Browser::launch(1000, 700);
    b.open(&url(&dir.join("cmy.html")));
    let items = b.eval("document.querySelectorAll('#steps li').length").as_u64().unwrap() as usize;
    assert!(items >= 1);
    let says = b.eval("document.getElementById('nofigure').textContent");
    assert!(says.as_str().unwrap().starts_with("No figure"), "{says}");
    b.key("End");
    assert_at(&mut b, items - 1, items - 1);
}

/// The chapters of the notes, in the order the deck must show them.
const CHAPTERS: &[&str] = &[
    "Colour models",
    "Illumination models",
    "Shading algorithms",
    "Hidden surfaces",
    "Motion specification",
];

/// Every section of the notes, in their order: each must be in the deck with a figure.
const SECTIONS: &[&str] = &[
    "Properties of light",
    "CIE chromaticity diagram",
    "RGB colour model",
    "HSV colour model",
    "HLS colour model",
    "CMY colour model",
    "YIQ colour model",
    "Light sources, ambient light and diffuse reflection",
    "Specular reflection and the Phong model",
    "Combined diffuse and specular reflection, several light sources",
    "The Warn model",
    "Halftone shading",
    "Gouraud shading",
    "Phong shading",
    "Back-face detection and removal",
    "The depth buffer (z-buffer)",
    "Depth sorts (the painter's algorithm)",
    "Area subdivision (Warnock)",
    "Geometric, kinematic, physical and procedural motion",
];

#[test]
fn the_deck_loads_every_figure_in_the_notes_order_at_projector_and_phone_widths() {
    let dir = scratch("browser-deck");
    let out = chiaro_in(&dir, &["figures", "-o", "deck"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let index = dir.join("deck/index.html");
    let mut b = Browser::launch(1920, 1080);
    for (width, height, mobile, shot) in
        [(1920, 1080, false, "deck-1920.png"), (400, 800, true, "deck-400.png")]
    {
        b.resize(width, height, mobile);
        b.open("about:blank");
        b.open(&url(&index));
        // Every image loaded, each inside a link to its own PNG.
        let broken =
            b.eval("[...document.images].filter(i => !i.complete || i.naturalWidth === 0).map(i => i.src)");
        assert_eq!(broken, json!([]), "{width} px: images that did not load");
        let images = b.eval("document.images.length").as_u64().unwrap();
        let linked = b.eval("[...document.images].filter(i => i.closest('a') && i.closest('a').getAttribute('href') === i.getAttribute('src')).length");
        assert_eq!(linked.as_u64().unwrap(), images, "every image links to its full-size PNG");
        assert!(images >= 20, "{images} figures");
        // The chapters in the notes' order, each with its sections, and the contents' links land.
        let h2: Vec<String> =
            serde_json::from_value(b.eval("[...document.querySelectorAll('h2')].map(h => h.textContent)"))
                .unwrap();
        let chapters: Vec<&String> = h2.iter().filter(|h| CHAPTERS.contains(&h.as_str())).collect();
        assert_eq!(chapters, CHAPTERS.iter().filter(|c| h2.iter().any(|h| h == *c)).collect::<Vec<_>>());
        assert!(chapters.len() >= 4, "{h2:?}");
        assert!(!h2.iter().any(|h| h == "Other figures"), "a figure the deck cannot place: {h2:?}");
        let h3: Vec<String> =
            serde_json::from_value(b.eval("[...document.querySelectorAll('h3')].map(h => h.textContent)"))
                .unwrap();
        let notes: Vec<&String> = h3.iter().filter(|h| SECTIONS.contains(&h.as_str())).collect();
        assert_eq!(notes, SECTIONS, "every section of the notes, in their order: {h3:?}");
        // Captions for the audience: no file paths, no pointers into the case files.
        let text = b.eval("document.body.innerText").as_str().unwrap_or_default().to_string();
        for inside in ["hand calculation in the comment", ".ron", ".md", "DESIGN"] {
            assert!(!text.contains(inside), "the deck's text says {inside:?}");
        }
        let dead = b.eval("[...document.querySelectorAll('nav a')].filter(a => !document.getElementById(a.hash.slice(1))).length");
        assert_eq!(dead, json!(0), "every contents link has its heading");
        let titles: Vec<String> = serde_json::from_value(
            b.eval("[...document.querySelectorAll('figcaption strong')].map(s => s.textContent)"),
        )
        .unwrap();
        let mut unique = titles.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), titles.len(), "two figures with one title: {titles:?}");
        // Laid out at the screen's width: nothing wider, figures as wide as they fit.
        assert_eq!(
            b.eval("document.documentElement.scrollWidth <= window.innerWidth"),
            json!(true),
            "{width} px"
        );
        let shown = b.eval("document.images[0].getBoundingClientRect().width").as_f64().unwrap();
        assert!(
            shown >= 0.85 * (f64::from(width) / if width > 1000 { 2.0 } else { 1.0 }) - 40.0,
            "{width} px: a figure {shown} px wide"
        );
        b.screenshot(&shots().join(shot));
    }
    // Each step-through link opens its page, which plays.
    let pages: Vec<String> = serde_json::from_value(
        b.eval("[...document.querySelectorAll('a.steps')].map(a => a.getAttribute('href'))"),
    )
    .unwrap();
    assert!(pages.len() >= 10, "{pages:?}");
    for page in &pages {
        let size = std::fs::metadata(dir.join("deck").join(page)).map(|m| m.len()).unwrap_or(0);
        assert!(size > 0 && size < 5_000_000, "{page}: {size} bytes (a page stays under 5 MB)");
    }
    b.resize(1280, 900, false);
    b.open(&url(&dir.join("deck").join(&pages[0])));
    b.key("End");
    assert_eq!(b.eval("document.querySelectorAll('#steps li.current').length"), json!(1));
}
