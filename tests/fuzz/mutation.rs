//! The mutational fuzzer of every file loader: scene, case and animation files (in process,
//! each load caught if it panics) and PNG and GIF images (through `chiaro halftone`, whose exit
//! must be 0 or 2, never a panic's 101 or a signal). The inputs are the corpus and the
//! animations themselves, the scenes inside the corpus's cases, and two small images, each
//! mutated by byte flips, hostile bytes, hostile numbers in place of a number (1e308, NaN,
//! 4294967295, ...), truncation, a deleted or repeated chunk, and splices of two files.
//!
//! A failing input is shrunk (chunks deleted while it still fails) and written out with a
//! first line naming the fuzzer, the seed and the input, ready to become a corpus case or a
//! command-line test. A hang shows as a run that does not end: a command-line run is killed
//! after a minute (a hang detector, not a timing: a loader takes milliseconds).

use std::io::Cursor;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use chiaro::corpus::parse_case;
use chiaro::motion::animation::Animation;
use chiaro::random::Lcg;
use chiaro::ron_io::parse_ron;
use chiaro::scene::{Scene, SceneSpec, read_plain};

use crate::{Budget, report, write_failure};

const HOSTILE_BYTES: &[u8] = b"()[],:-.0123456789eE\"'/\\ \nNaN\x00\xff\xef\xbb\xbf";
const HOSTILE_NUMBERS: &[&str] = &[
    "1e308",
    "-1e308",
    "1e-320",
    "NaN",
    "inf",
    "-inf",
    "0",
    "-0.0",
    "4294967295",
    "18446744073709551616",
    "16384",
    "100000",
    "1e77",
    "5e-324",
    "-1",
    "2147483648",
];

/// One mutation of `input` (with `other` for a splice).
fn mutate(rng: &mut Lcg, input: &[u8], other: &[u8]) -> Vec<u8> {
    let mut v = input.to_vec();
    let at = rng.below(v.len() + 1);
    match rng.below(7) {
        0 if !v.is_empty() => {
            let i = at.min(v.len() - 1);
            v[i] ^= 1 << rng.below(8);
        }
        1 if !v.is_empty() => {
            let i = at.min(v.len() - 1);
            v[i] = HOSTILE_BYTES[rng.below(HOSTILE_BYTES.len())];
        }
        2 => v.truncate(at),
        3 => {
            let end = (at + 1 + rng.below(64)).min(v.len());
            v.drain(at.min(end)..end);
        }
        4 => {
            let end = (at + 1 + rng.below(256)).min(v.len());
            let chunk = v[at.min(end)..end].to_vec();
            for _ in 0..1 + rng.below(8) {
                v.splice(at..at, chunk.iter().copied());
            }
        }
        5 => {
            let cut = rng.below(other.len() + 1);
            v.truncate(at);
            v.extend_from_slice(&other[cut..]);
        }
        _ => {
            // A number replaced by a hostile one.
            let starts: Vec<usize> = (0..v.len())
                .filter(|&i| v[i].is_ascii_digit() && (i == 0 || !v[i - 1].is_ascii_alphanumeric()))
                .collect();
            if let Some(&s) = starts.get(rng.below(starts.len())) {
                let mut e = s;
                while e < v.len() && (v[e].is_ascii_digit() || b".eE-".contains(&v[e])) {
                    e += 1;
                }
                v.splice(s..e, HOSTILE_NUMBERS[rng.below(HOSTILE_NUMBERS.len())].bytes());
            }
        }
    }
    v
}

/// Deletes chunks of `input` while `fails` still holds, halving the chunk size down to a byte.
fn shrink(mut input: Vec<u8>, fails: impl Fn(&[u8]) -> bool) -> Vec<u8> {
    let mut size = input.len() / 2;
    let mut tries = 0;
    while size > 0 && tries < 2000 {
        let mut at = 0;
        while at + size <= input.len() && tries < 2000 {
            let mut shorter = input.clone();
            shorter.drain(at..at + size);
            tries += 1;
            if fails(&shorter) {
                input = shorter;
            } else {
                at += size;
            }
        }
        size /= 2;
    }
    input
}

fn files(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            files(&p, ext, out);
        } else if p.extension().is_some_and(|x| x == ext) {
            out.push(p);
        }
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The `scene: ( ... )` inside a case's text, by matching brackets outside strings.
fn scene_in(text: &str) -> Option<String> {
    let start = text.find("scene: (")? + "scene: ".len();
    let (mut depth, mut quoted) = (0i32, false);
    for (i, c) in text[start..].char_indices() {
        match c {
            '"' => quoted = !quoted,
            '(' | '[' if !quoted => depth += 1,
            ')' | ']' if !quoted => {
                depth -= 1;
                if depth == 0 {
                    return Some(text[start..=start + i].to_owned());
                }
            }
            _ => {}
        }
    }
    None
}

/// Whether loading `bytes` panics, for each loader by name: the panic's message.
fn load(kind: &str, bytes: &[u8]) -> Option<String> {
    let text = String::from_utf8_lossy(bytes);
    let path = Path::new("fuzzed.ron");
    let outcome = catch_unwind(AssertUnwindSafe(|| match kind {
        "scene" => {
            // The direct reader of plain files answers as `ron` does, or leaves the file to it.
            if let Some(spec) = read_plain(&text) {
                let by_ron = parse_ron::<SceneSpec>(&text, path).map(|s| format!("{s:?}"));
                assert_eq!(Ok(format!("{spec:?}")), by_ron, "the plain reader differs from ron");
            }
            drop(Scene::from_ron(&text, path))
        }
        "case" => drop(parse_case(&text, path)),
        _ => drop(Animation::from_ron(&text, path, 0.0)),
    }));
    outcome.err().map(|e| {
        e.downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

/// Loads `input` by the `kind` loader; if it panics, shrinks the input, writes it out as
/// `name.ron` with a first line naming the fuzzer and the input, and fails.
fn load_or_report(kind: &str, input: Vec<u8>, name: &str) {
    if let Some(message) = load(kind, &input) {
        let small = shrink(input, |i| load(kind, i).is_some());
        let text = format!(
            "// mutational fuzzer (tests/fuzz/mutation.rs), {name}: the {kind} loader panicked: {message}\n{}",
            String::from_utf8_lossy(&small)
        );
        let path = write_failure(&format!("{name}.ron"), &text);
        panic!("the {kind} loader panicked ({message}); the shrunk input is in {}", path.display());
    }
}

#[test]
fn no_ron_loader_panics_on_mutated_files() {
    let budget = Budget::from_env(300);
    let started = Instant::now();
    let (mut cases, mut animations) = (Vec::new(), Vec::new());
    files(&root().join("corpus"), "ron", &mut cases);
    files(&root().join("animations"), "ron", &mut animations);
    cases.sort();
    animations.sort();
    let read = |p: &PathBuf| std::fs::read_to_string(p).expect("a seed file");
    let case_texts: Vec<String> = cases.iter().map(read).collect();
    let scenes: Vec<String> = case_texts.iter().filter_map(|t| scene_in(t)).collect();
    let seeds: Vec<(&str, Vec<String>)> =
        vec![("scene", scenes), ("case", case_texts), ("animation", animations.iter().map(read).collect())];
    let mut rng = Lcg(budget.seed);
    let mut inputs = 0u64;
    while budget.more(inputs) {
        let (kind, texts) = &seeds[rng.below(seeds.len())];
        let (a, b) = (&texts[rng.below(texts.len())], &texts[rng.below(texts.len())]);
        let mut input = a.as_bytes().to_vec();
        for _ in 0..1 + rng.below(3) {
            input = mutate(&mut rng, &input, b.as_bytes());
        }
        load_or_report(kind, input, &format!("{kind}-seed{}-{inputs}", budget.seed));
        inputs += 1;
    }
    report("mutational fuzzer, RON loaders", &budget, inputs, started);
}

/// Scenes written plainly, as a script writes a large one: every field the direct reader reads
/// itself, and the lights and camera it hands to `ron`.
const PLAIN_SCENES: [&str; 2] = [
    "(viewport: (width: 16, height: 12), background: (0.1, 0.2, 0.3), depth: NearIsLarge,\n\
     viewer: (0.0, 0.0, 1.0), lights: [Ambient(intensity: 0.2), Point(position: (1.0, 2.0, -3.0), intensity: 0.5)],\n\
     polygons: [\n\
     (id: \"t0\", colour: (0.5, 0.25, 1.0), vertices: [(1.5, 1.25, 3.0), (12.0, 2.0, 3.5), (2.0, 10.0, 2.75)]),\n\
     (id: \"t1\", colours: [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)], vertices: [(0.0, 0.0, 1.0), (8.0, 0.0, 1.0), (0.0, 8.0, 1.0)],\n\
      normals: [(0.0, 0.0, 1.0), (0.0, 0.1, 1.0), (0.1, 0.0, 1.0)], material: (ka: 0.1, kd: 0.5, ks: 0.3, n: 8.0)),\n\
     ],\n)\n",
    "// a camera scene\n(viewport: (width: 8, height: 8), camera: (eye: (0.0, 0.0, -10.0), look_at: (0.0, 0.0, 0.0),\n\
     projection: Perspective(fov_y: 60.0, near: 1.0, far: 100.0)), polygons: [\n\
     (id: \"a\", vertices: [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0)]), // a square\n\
     (id: \"b\", vertices: [(-1e1, -2E-1, 5), (1.0e+1, -1.0, 5), (0.0, 3.0, 5)], material: ())])\n",
];

/// The direct reader of plain scene files (`chiaro::scene::read_plain`) on mutated plain files:
/// whenever it answers, its scene is `ron`'s (compared by their debug text, so that a NaN of a
/// light equals itself), and no load panics.
#[test]
fn the_plain_reader_answers_as_ron_does_on_mutated_files() {
    let budget = Budget::from_env(400);
    let started = Instant::now();
    for text in PLAIN_SCENES {
        assert!(read_plain(text).is_some(), "a seed the direct reader reads: {text}");
    }
    let mut rng = Lcg(budget.seed ^ 0x706C_6169_6E00);
    let mut inputs = 0u64;
    while budget.more(inputs) {
        let (a, b) = (PLAIN_SCENES[rng.below(2)], PLAIN_SCENES[rng.below(2)]);
        let mut input = a.as_bytes().to_vec();
        for _ in 0..rng.below(3) {
            input = mutate(&mut rng, &input, b.as_bytes());
        }
        load_or_report("scene", input, &format!("plain-seed{}-{inputs}", budget.seed));
        inputs += 1;
    }
    report("mutational fuzzer, plain scene reader", &budget, inputs, started);
}

/// A small grey gradient as PNG and as GIF.
fn images() -> Vec<(&'static str, Vec<u8>)> {
    let img = image::GrayImage::from_fn(12, 9, |x, y| image::Luma([(x * 20 + y * 7) as u8]));
    let mut out = Vec::new();
    for (ext, format) in [("png", image::ImageFormat::Png), ("gif", image::ImageFormat::Gif)] {
        let mut bytes = Vec::new();
        let rgba = image::DynamicImage::ImageLuma8(img.clone()).to_rgba8();
        rgba.write_to(&mut Cursor::new(&mut bytes), format).expect("an image encodes");
        out.push((ext, bytes));
    }
    out
}

/// Runs `chiaro halftone` on an image file: whether it ended as a loader must (0 or 2).
fn halftone_survives(dir: &Path, ext: &str, bytes: &[u8]) -> Result<(), String> {
    let input = dir.join(format!("in.{ext}"));
    std::fs::write(&input, bytes).map_err(|e| e.to_string())?;
    let mut child = Command::new(env!("CARGO_BIN_EXE_chiaro"))
        .args(["halftone", input.to_str().unwrap_or_default(), "--method", "2x2", "-o", "out.png"])
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| e.to_string())?;
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            return match status.code() {
                Some(0 | 2) => Ok(()),
                other => {
                    let mut err = String::new();
                    if let Some(mut e) = child.stderr.take() {
                        let _ = std::io::Read::read_to_string(&mut e, &mut err);
                    }
                    Err(format!("exit {other:?}: {}", err.lines().next().unwrap_or_default()))
                }
            };
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            return Err("still running after a minute".to_owned());
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

#[test]
fn no_image_loader_crashes_on_mutated_images() {
    let budget = Budget::from_env(24);
    let started = Instant::now();
    let dir = std::env::temp_dir().join(format!("chiaro-fuzz-images-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let seeds = images();
    let mut rng = Lcg(budget.seed ^ 0x1A9E5);
    let mut inputs = 0u64;
    while budget.more(inputs) {
        let (ext, bytes) = &seeds[rng.below(seeds.len())];
        let other = &seeds[rng.below(seeds.len())].1;
        let input = mutate(&mut rng, bytes, other);
        if let Err(why) = halftone_survives(&dir, ext, &input) {
            let small = shrink(input, |i| halftone_survives(&dir, ext, i).is_err());
            let path = write_failure(
                &format!("image-seed{}-{inputs}.{ext}", budget.seed),
                &String::from_utf8_lossy(&small),
            );
            std::fs::write(&path, &small).expect("the failing image written");
            panic!(
                "mutational fuzzer (tests/fuzz/mutation.rs), seed {}, input {inputs}: chiaro halftone on a mutated {ext}: {why}; the shrunk input is {}",
                budget.seed,
                path.display()
            );
        }
        inputs += 1;
    }
    let _ = std::fs::remove_dir_all(&dir);
    report("mutational fuzzer, PNG and GIF input", &budget, inputs, started);
}
