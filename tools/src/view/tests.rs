use super::*;
use chiaro::corpus::load_case;
use chiaro::trace::{DepthVerdict, HalftoneStep, PainterStep, ZStep};

fn case(path: &str) -> Case {
    load_case(&crate::replay::corpus_root().join(path)).expect("the case loads")
}

/// Frame `k` as the page paints it: its key frame, then every later frame's parts over it.
fn picture(f: &Frames, k: usize) -> image::RgbaImage {
    let key = (0..=k).rev().find(|&j| f.frames[j].key).expect("a key frame first");
    let mut out = image::RgbaImage::new(f.width, f.height);
    for frame in &f.frames[key..=k] {
        for (x, y, png) in &frame.parts {
            let part = image::load_from_memory(png).unwrap().to_rgba8();
            image::imageops::replace(&mut out, &part, i64::from(*x), i64::from(*y));
        }
    }
    out
}

#[test]
fn each_step_shows_the_frame_of_the_state_after_it_and_equal_pictures_are_stored_once() {
    let case = case("hidden/zbuffer/notes-worked-example.ron");
    let steps = case.trace().unwrap();
    let f = frames(&steps, |i| figs::draw_trace(&case, &steps, Some(i), None)).unwrap();
    assert_eq!(f.of_step.len(), steps.len());
    assert!(!f.milestones);
    assert!(f.frames.len() < steps.len(), "{} frames for {} steps", f.frames.len(), steps.len());
    assert!(f.frames.iter().any(|fr| !fr.key), "some frames are stored as their changes");
    let pictures: Vec<image::RgbaImage> = (0..f.frames.len()).map(|k| picture(&f, k)).collect();
    for (i, &k) in f.of_step.iter().enumerate() {
        let want = figs::draw_trace(&case, &steps, Some(i), None).unwrap();
        let want = image::RgbaImage::from_raw(want.width(), want.height(), want.data().to_vec()).unwrap();
        assert!(pictures[k] == want, "step {i} shows frame {k}, which is not the figure after step {i}");
    }
    for (a, pa) in pictures.iter().enumerate() {
        for pb in &pictures[a + 1..] {
            assert!(pa != pb, "a picture stored twice");
        }
    }
}

#[test]
fn the_frames_are_the_same_on_one_thread_and_on_several() {
    let case = case("hidden/painter/swap.ron");
    let steps = case.trace().unwrap();
    let draw = |i| figs::draw_trace(&case, &steps, Some(i), None);
    let one = frames_on(&steps, draw, 1).unwrap();
    // Three threads over batches of twelve: pictures split unevenly across threads and batches.
    let three = frames_on(&steps, draw, 3).unwrap();
    assert_eq!(one.frames, three.frames);
    assert_eq!(one.of_step, three.of_step);
    assert_eq!((one.width, one.height, one.drawn.clone()), (three.width, three.height, three.drawn.clone()));
    assert!(one.frames.len() > 1);
}

/// A z-buffer trace of `polygons` polygons of `tests` depth tests each.
fn long_z_trace(polygons: usize, tests: u32) -> Vec<Step> {
    let mut steps =
        vec![Step::Z(ZStep::Init { width: tests, height: 1, depth: f64::INFINITY, background: [0.0; 3] })];
    for p in 0..polygons {
        steps.push(Step::Z(ZStep::Polygon { polygon: p, id: format!("P{p}") }));
        for x in 0..tests {
            steps.push(Step::Z(ZStep::DepthTest {
                x,
                y: 0,
                polygon: p,
                z: 1.0,
                stored: f64::INFINITY,
                verdict: DepthVerdict::Replaced,
            }));
        }
    }
    steps
}

#[test]
fn a_long_trace_is_drawn_at_every_milestone_and_nowhere_else() {
    let steps = long_z_trace(30, 100);
    let (drawn, milestones) = chosen_steps(&steps);
    assert!(milestones);
    // Step 0, the last test of each polygon (the next step begins a polygon) and the last step.
    let mut want = vec![0];
    want.extend(
        (1..steps.len()).filter(|&i| matches!(steps.get(i + 1), Some(Step::Z(ZStep::Polygon { .. })))),
    );
    want.push(steps.len() - 1);
    assert_eq!(drawn, want);
    // The frame table of a milestone page: a step shows the last milestone at or before it.
    let f = frames(&steps, |i| {
        // A different picture at every step: one black pixel at its own place.
        let mut c = crate::draw::Canvas::new(64, 64);
        c.cell((i % 64) as i32, (i / 64) as i32, 1, 1, crate::draw::palette::INK);
        Ok(c)
    })
    .unwrap();
    for (i, &k) in f.of_step.iter().enumerate() {
        let last = drawn.iter().rposition(|&d| d <= i).unwrap();
        assert_eq!(k, last, "step {i}");
    }
}

#[test]
fn too_many_milestones_are_thinned_evenly_keeping_the_first_and_last_step() {
    let steps = long_z_trace(5000, 1);
    let (drawn, milestones) = chosen_steps(&steps);
    assert!(milestones);
    assert!(drawn.len() <= MOST_DRAWN, "{}", drawn.len());
    assert_eq!(drawn[0], 0);
    assert_eq!(*drawn.last().unwrap(), steps.len() - 1);
}

#[test]
fn milestones_are_what_each_algorithm_settles() {
    let paint = [
        Step::Painter(PainterStep::Paint { polygon: "A".into() }),
        Step::Painter(PainterStep::Paint { polygon: "B".into() }),
    ];
    assert!(is_milestone(&paint, 0));
    let cell = |y| Step::Halftone(HalftoneStep::Cell { x: 0, y, intensity: 0.5, level: 2, pattern: vec![] });
    let cells = [cell(0), cell(0), cell(2)];
    assert!(!is_milestone(&cells, 0), "the row goes on");
    assert!(is_milestone(&cells, 1), "the row is done");
    assert!(is_milestone(&cells, 2), "the last step");
}

#[test]
fn a_family_without_a_figure_still_plays_its_steps() {
    // `--method auto` has no figure (colour cases have one now: the colour in its solid).
    let case = case("hidden/auto/layers-in-order-paint-without-depth-buffer.ron");
    let steps = case.trace().unwrap();
    let html = page("x", case.source(), &steps, Some(&case)).unwrap();
    assert!(html.contains("id=\"nofigure\""));
    assert!(!html.contains("<canvas"));
    assert_eq!(html.matches("<li id=\"s").count(), steps.len());
}

#[test]
fn the_page_loads_nothing_and_escapes_its_text() {
    let case = case("hidden/painter/swap.ron");
    let steps = case.trace().unwrap();
    let html = page("a <b> & c", "notes & \"hand\"", &steps, Some(&case)).unwrap();
    assert!(html.contains("<h1>a &lt;b&gt; &amp; c</h1>"));
    assert!(html.contains("<meta name=\"viewport\""));
    for external in ["http:", "https:", "src=\"/", "<link", "@import", "url("] {
        assert!(!html.contains(external), "the page refers to {external}");
    }
    let script = html.split("const FRAMES").nth(1).unwrap();
    assert!(script.contains("data:image/png;base64,"));
    assert_eq!(html.matches("data:").count(), script.matches("data:").count(), "data only in the frames");
}

#[test]
fn base64_is_rfc_4648() {
    for (raw, want) in [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foobar", "Zm9vYmFy")] {
        let mut s = String::new();
        base64(raw.as_bytes(), &mut s);
        assert_eq!(s, want);
    }
}

#[test]
fn the_page_names_the_notes_section_as_a_figure_does() {
    // A case's source names the notes' section and where its arithmetic is; the page says
    // only the section, as the figure's own line under its title does.
    let case = case("hidden/painter/swap.ron");
    let steps = case.trace().unwrap();
    let html = page("t", "notes, Depth Sorts, step 3b; hand calculation in the comment", &steps, Some(&case))
        .unwrap();
    assert!(html.contains("<p class=\"source\">Notes: Depth Sorts, step 3b</p>"), "{}", &html[..600]);
    assert!(!html.contains("hand calculation"));
    let own = page("t", "my own arithmetic", &steps, Some(&case)).unwrap();
    assert!(own.contains("<p class=\"source\">Source: my own arithmetic</p>"));
}
