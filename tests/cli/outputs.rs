//! Outputs all or nothing, and bounded resources (issue 16): every output checked before the
//! work and renamed into place only when all are written; no output onto an input or onto
//! another output; symlinks written through, devices written directly, other non-files refused;
//! an IO error names the file; an interrupt leaves no temporary; a viewport over the memory
//! budget, a trace over the recorder's cap and a vertex far off a figure are answered within
//! bounded memory (each run here under a 1 GB address-space limit, which the old code exceeded);
//! `animate`'s peak memory does not grow with the frame count.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use super::common::*;

/// An 8×4 scene: one red rectangle over the whole viewport.
const SCENE: &str = r#"(viewport: (width: 8, height: 4), polygons: [(id: "A", colour: (1.0, 0.0, 0.0),
  vertices: [(0.0, 0.0, 1.0), (8.0, 0.0, 1.0), (8.0, 4.0, 1.0), (0.0, 4.0, 1.0)])])"#;

/// A fresh folder holding `s.ron` (the scene).
fn scene_dir(name: &str) -> PathBuf {
    let dir = scratch(name);
    std::fs::write(dir.join("s.ron"), SCENE).unwrap();
    dir
}

fn render(dir: &Path, outputs: &[&str]) -> Output {
    let mut args = vec!["render", "s.ron", "--method", "zbuffer"];
    args.extend_from_slice(outputs);
    chiaro_in(dir, &args)
}

/// Runs `chiaro` in `dir` with its address space limited to `megabytes`.
fn chiaro_limited(dir: &Path, megabytes: u64, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg("ulimit -v \"$1\" && shift && exec \"$@\"")
        .arg("sh")
        .arg((megabytes * 1024).to_string())
        .arg(env!("CARGO_BIN_EXE_chiaro"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("sh runs")
}

/// Whether this test runs as root (a device node or a tmpfs can be made).
fn root() -> bool {
    Command::new("id").arg("-u").output().is_ok_and(|o| o.stdout.starts_with(b"0\n"))
}

#[test]
fn an_output_that_is_an_input_is_refused_and_the_input_kept() {
    let dir = scene_dir("is-input");
    assert_clean_failure(&render(&dir, &["-o", "s.ron"]), "-o: s.ron is an input", &dir, &["s.ron"]);
    assert_eq!(std::fs::read_to_string(dir.join("s.ron")).unwrap(), SCENE);
    // Through a symlink or a hard link it is the same file.
    std::os::unix::fs::symlink("s.ron", dir.join("link.png")).unwrap();
    std::fs::hard_link(dir.join("s.ron"), dir.join("hard.json")).unwrap();
    let out = render(&dir, &["-o", "link.png"]);
    assert_clean_failure(&out, "-o: link.png is an input", &dir, &["hard.json", "link.png", "s.ron"]);
    let out = render(&dir, &["-o", "a.png", "--ids", "hard.json"]);
    assert_clean_failure(&out, "--ids: hard.json is an input", &dir, &["hard.json", "link.png", "s.ron"]);
    assert_eq!(std::fs::read_to_string(dir.join("s.ron")).unwrap(), SCENE);
    // The other commands with inputs: halftone and draw.
    let dir = scratch("is-input-2");
    image::GrayImage::from_pixel(2, 2, image::Luma([128])).save(dir.join("in.png")).unwrap();
    let out = chiaro_in(&dir, &["halftone", "in.png", "--method", "bayer2", "-o", "in.png"]);
    assert_clean_failure(&out, "-o: in.png is an input", &dir, &["in.png"]);
    let case = repo_root().join("corpus/hidden/painter/swap.ron");
    let out = chiaro_in(&dir, &["draw", case.to_str().unwrap(), "-o", case.to_str().unwrap()]);
    assert_clean_failure(&out, "is an input", &dir, &["in.png"]);
}

#[test]
fn two_outputs_on_one_file_are_refused() {
    let dir = scene_dir("twins");
    let out = render(&dir, &["-o", "a.png", "--ids", "a.png"]);
    assert_clean_failure(&out, "--ids: a.png is also the output of -o", &dir, &["s.ron"]);
    let out = render(&dir, &["-o", "a.png", "--ids", "i.json", "--depth-out", "./i.json"]);
    assert_clean_failure(&out, "--depth-out: ./i.json is also the output of --ids", &dir, &["s.ron"]);
}

#[test]
fn an_extension_naming_another_format_is_refused() {
    let dir = scene_dir("extension");
    let out = render(&dir, &["-o", "x.jpg"]);
    assert_clean_failure(&out, "-o: x.jpg: .jpg names another format; this writes PNG", &dir, &["s.ron"]);
    let out = render(&dir, &["-o", "x.png", "--ids", "ids.png"]);
    assert_clean_failure(
        &out,
        "--ids: ids.png: .png names another format; this writes JSON",
        &dir,
        &["s.ron"],
    );
    // Upper case is the same extension; no extension names no other format.
    assert_eq!(code(&render(&dir, &["-o", "X.PNG", "--ids", "ids"])), 0);
    assert_eq!(files_in(&dir), ["X.PNG", "ids", "s.ron"]);
    let case = repo_root().join("corpus/hidden/painter/swap.ron");
    let out = chiaro_in(&dir, &["draw", case.to_str().unwrap(), "-o", "fig.svg"]);
    assert_clean_failure(&out, "-o: fig.svg: .svg names another format", &dir, &["X.PNG", "ids", "s.ron"]);
}

#[test]
fn a_bad_later_output_leaves_no_earlier_one() {
    let dir = scene_dir("later");
    let out = render(&dir, &["-o", "a.png", "--ids", "nowhere/ids.json"]);
    assert_clean_failure(
        &out,
        "--ids: cannot write nowhere/ids.json: the folder nowhere does not exist",
        &dir,
        &["s.ron"],
    );
    std::fs::create_dir(dir.join("d")).unwrap();
    let out = render(&dir, &["-o", "a.png", "--ids", "i.json", "--depth-out", "d"]);
    assert_clean_failure(&out, "--depth-out: d is a folder", &dir, &["d", "s.ron"]);
    // animate --trace onto a file: no GIF.
    let anim = include_str!("../../animations/four-methods.ron");
    std::fs::write(dir.join("anim.ron"), anim).unwrap();
    std::fs::write(dir.join("t"), "").unwrap();
    let out = chiaro_in(&dir, &["animate", "anim.ron", "--frames", "2", "-o", "a.gif", "--trace", "t"]);
    assert_clean_failure(&out, "--trace: t is not a folder", &dir, &["anim.ron", "d", "s.ron", "t"]);
    // ... nor frames in a folder made for them.
    let out = chiaro_in(&dir, &["animate", "anim.ron", "--frames", "2", "-o", "frames", "--trace", "t"]);
    assert_clean_failure(&out, "--trace: t is not a folder", &dir, &["anim.ron", "d", "s.ron", "t"]);
}

/// A device that is always full: as root, a node of our own in `dir` with /dev/full's numbers
/// (so code that replaced devices, as the old rename did, cannot touch /dev), else /dev/full.
fn full_device(dir: &Path) -> (String, Vec<&'static str>) {
    let made = root()
        && Command::new("mknod")
            .arg(dir.join("full"))
            .args(["c", "1", "7"])
            .status()
            .is_ok_and(|s| s.success());
    if made { ("full".into(), vec!["full"]) } else { ("/dev/full".into(), vec![]) }
}

#[test]
fn a_full_disk_names_the_file_and_leaves_no_other_output() {
    let dir = scene_dir("full");
    let (full, mut keep) = full_device(&dir);
    keep.push("s.ron");
    let needle = format!("cannot write {full}: No space left on device");
    let out = render(&dir, &["-o", "a.png", "--ids", &full]);
    assert_clean_failure(&out, &needle, &dir, &keep);
    let out = render(&dir, &["-o", &full, "--ids", "i.json"]);
    assert_clean_failure(&out, &needle, &dir, &keep);
}

#[test]
fn a_full_disk_at_a_later_frame_leaves_no_frame() {
    // A tmpfs of 64 KiB fills a few frames in; only root can mount one.
    if !root() {
        eprintln!("skipped: mounting a small tmpfs needs root (the /dev/full tests cover the message)");
        return;
    }
    let dir = scratch("tmpfs");
    let mnt = dir.join("mnt");
    std::fs::create_dir(&mnt).unwrap();
    let mounted = Command::new("mount").args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"]).arg(&mnt).status();
    if !mounted.is_ok_and(|s| s.success()) {
        eprintln!("skipped: this machine does not let root mount a tmpfs");
        return;
    }
    let anim = include_str!("../../animations/four-methods.ron");
    std::fs::write(dir.join("anim.ron"), anim).unwrap();
    let out = chiaro_in(&dir, &["animate", "anim.ron", "--frames", "200", "-o", "mnt/frames"]);
    let left = files_in(&mnt);
    let _ = Command::new("umount").arg(&mnt).status();
    let err = stderr(&out);
    assert_eq!(code(&out), 2, "{err}");
    assert!(
        err.contains("cannot write mnt/frames/frame-0") && err.contains("No space left on device"),
        "{err}"
    );
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn a_symlink_is_written_through_and_stays_a_link() {
    let dir = scene_dir("symlink");
    std::fs::write(dir.join("target.png"), "old").unwrap();
    std::os::unix::fs::symlink("target.png", dir.join("link.png")).unwrap();
    std::os::unix::fs::symlink("new.json", dir.join("dangling.json")).unwrap();
    let out = render(&dir, &["-o", "link.png", "--ids", "dangling.json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(std::fs::symlink_metadata(dir.join("link.png")).unwrap().file_type().is_symlink());
    assert!(std::fs::symlink_metadata(dir.join("dangling.json")).unwrap().file_type().is_symlink());
    let png = image::open(dir.join("target.png")).expect("the target holds the PNG").into_rgb8();
    assert_eq!((png.width(), png.height(), *png.get_pixel(0, 0)), (8, 4, image::Rgb([255, 0, 0])));
    let ids = std::fs::read_to_string(dir.join("new.json")).unwrap();
    assert!(ids.contains("\"ids\":[\"A\""), "{ids}");
    assert_eq!(files_in(&dir), ["dangling.json", "link.png", "new.json", "s.ron", "target.png"]);
}

#[test]
fn a_device_is_written_directly_and_other_non_files_are_refused() {
    let dir = scene_dir("device");
    // A socket is neither a file nor a device.
    let _socket = std::os::unix::net::UnixListener::bind(dir.join("sock.png")).unwrap();
    let out = render(&dir, &["-o", "sock.png"]);
    assert_clean_failure(&out, "-o: sock.png is not a regular file", &dir, &["s.ron", "sock.png"]);
    if !root() {
        eprintln!("skipped the device node: mknod needs root");
        return;
    }
    // A character device of our own (the null device's numbers), so the old rename that
    // replaced a device with a PNG cannot touch /dev.
    let made = Command::new("mknod").arg(dir.join("null.png")).args(["c", "1", "3"]).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("skipped the device node: this machine refuses mknod");
        return;
    }
    let out = render(&dir, &["-o", "null.png", "--ids", "ids.json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(dir.join("null.png")).unwrap().file_type().is_char_device());
    assert_eq!(files_in(&dir), ["ids.json", "null.png", "s.ron", "sock.png"]);
}

#[test]
fn an_interrupt_removes_the_temporaries() {
    let dir = scratch("interrupt");
    std::fs::write(dir.join("anim.ron"), include_str!("../../animations/four-methods.ron")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_chiaro"))
        .args(["animate", "anim.ron", "--frames", "10000", "-o", "a.gif", "--trace", "traces"])
        .current_dir(&dir)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Wait for a trace of a frame past the first to be in its temporary, then interrupt.
    let started = std::time::Instant::now();
    while !files_in(&dir.join("traces")).iter().any(|f| f.starts_with(".frame-0002.txt.")) {
        assert!(started.elapsed().as_secs() < 120, "no temporary appeared: {:?}", files_in(&dir));
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(files_in(&dir).iter().any(|f| f.starts_with(".a.gif.")), "{:?}", files_in(&dir));
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(status.signal(), Some(2), "ended by the interrupt: {status:?}");
    assert_eq!(files_in(&dir), ["anim.ron"], "no temporary, no folder left");
}

#[test]
fn a_viewport_over_the_memory_budget_is_refused_before_any_buffer() {
    let dir = scratch("budget");
    let scene = SCENE.replace("width: 8, height: 4", "width: 16384, height: 16384");
    std::fs::write(dir.join("s.ron"), scene).unwrap();
    for method in ["zbuffer", "painter", "warnock", "auto"] {
        let out = chiaro_limited(&dir, 1000, &["render", "s.ron", "--method", method, "-o", "a.png"]);
        assert_clean_failure(&out, "s.ron: viewport: 16384×16384 would need about", &dir, &["s.ron"]);
        assert!(stderr(&out).contains("over the budget of 4 GiB"), "{}", stderr(&out));
    }
}

#[test]
fn a_viewport_that_fits_one_render_but_not_the_traced_one_beside_it_is_refused() {
    let dir = scratch("budget-traced");
    // 12000² pixels: the z-buffer's PNG render needs 19 bytes a pixel (2.5 GiB, within the
    // budget); `--trace` and `--view` render again, traced (the f64 frame, 36 more), while the
    // first answer is held: 55 bytes a pixel, 7.4 GiB.
    let scene = SCENE.replace("width: 8, height: 4", "width: 12000, height: 12000");
    std::fs::write(dir.join("s.ron"), scene).unwrap();
    for (flag, file) in [("--trace", "t.txt"), ("--view", "v.html")] {
        let out = chiaro_limited(
            &dir,
            1000,
            &["render", "s.ron", "--method", "zbuffer", "-o", "a.png", flag, file],
        );
        assert_clean_failure(&out, "s.ron: viewport: 12000×12000 would need about 7.4 GiB", &dir, &["s.ron"]);
        // ⌊√⌊2^32 / 55⌋⌋ = 8836.
        assert!(
            stderr(&out).contains("the largest square viewport within it is 8836×8836"),
            "{}",
            stderr(&out)
        );
    }
}

/// A z-buffer case whose trace has more steps than the recorder's cap: two 1000×600
/// rectangles, the nearer drawn second, so every pixel is tested twice (1 200 000 depth
/// tests); the case expects B's first depth test. Replaying it held every step as a value tree
/// (1.2 GB); matched as they come, replay stays near 250 MB.
const BIG_CASE: &str = r#"ZBuffer(
  source: "hand calculation: B (z = 1) is drawn after A (z = 2) and replaces it at every pixel",
  scene: (viewport: (width: 1000, height: 600), polygons: [
    (id: "A", vertices: [(0.0, 0.0, 2.0), (1000.0, 0.0, 2.0), (1000.0, 600.0, 2.0), (0.0, 600.0, 2.0)]),
    (id: "B", vertices: [(0.0, 0.0, 1.0), (1000.0, 0.0, 1.0), (1000.0, 600.0, 1.0), (0.0, 600.0, 1.0)]),
  ]),
  expect: (
    steps: Contains([ Z(DepthTest(x: 0, y: 0, polygon: 1, z: 1.0, stored: 2.0, verdict: Replaced)) ]),
  ),
)"#;

#[test]
fn a_trace_over_the_cap_is_refused_and_replay_still_checks_it_in_bounded_memory() {
    let dir = scratch("trace-cap");
    std::fs::write(dir.join("big.ron"), BIG_CASE).unwrap();
    let out = chiaro_limited(&dir, 1000, &["trace", "big.ron"]);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stdout(&out).is_empty(), "nothing printed of a trace cut short");
    assert!(stderr(&out).contains("longer than 1000000 steps, the recorder's cap"), "{}", stderr(&out));
    let out = chiaro_limited(&dir, 1000, &["replay", "big.ron"]);
    assert_eq!(code(&out), 0, "{}{}", stdout(&out), stderr(&out));
    assert!(stdout(&out).contains("1 passed, 0 failed"), "{}", stdout(&out));
    let out = chiaro_limited(&dir, 1000, &["draw", "big.ron", "-o", "big.png"]);
    assert_clean_failure(&out, "longer than 1000000 steps", &dir, &["big.ron"]);
}

#[test]
fn a_vertex_far_off_the_figure_is_drawn_in_bounded_memory() {
    let dir = scratch("far-vertex");
    let case = r#"Painter(
  source: "hand calculation: a triangle whose third vertex is 10^7 below the viewport covers it",
  scene: (viewport: (width: 8, height: 4), polygons: [
    (id: "A", vertices: [(0.0, 0.0, 6.0), (8.0, 0.0, 6.0), (0.0, 10000000.0, 6.0)]),
  ]),
  expect: (output: (rows: ["AAAAAAAA", "AAAAAAAA", "AAAAAAAA", "AAAAAAAA"])),
)"#;
    std::fs::write(dir.join("far.ron"), case).unwrap();
    let out = chiaro_limited(&dir, 1000, &["draw", "far.ron", "-o", "far.png"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let png = image::open(dir.join("far.png")).unwrap();
    assert_eq!((png.width(), png.height()), (1600, 1000));
}

/// Runs `chiaro` in `dir` and returns its exit code and peak resident memory in KiB (from
/// `wait4`, this child's own figure).
#[allow(clippy::zombie_processes)] // reaped by wait4, which std's wait cannot replace here
fn peak_kib(dir: &Path, args: &[&str]) -> (i32, i64) {
    let child = Command::new(env!("CARGO_BIN_EXE_chiaro"))
        .args(args)
        .current_dir(dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let (mut status, mut usage) = (0, unsafe { std::mem::zeroed::<libc::rusage>() });
    // SAFETY: waits for our own child, whose pid we hold, into locals.
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as libc::pid_t);
    (libc::WEXITSTATUS(status), usage.ru_maxrss)
}

#[test]
fn animate_holds_one_frame_at_a_time() {
    // 128×128 frames (48 KiB each as 8-bit RGB): the old animate kept every frame before
    // writing any, 20 frames peaking at 15 MB and 300 at 29 MB; streamed, the peak is the same.
    let dir = scratch("stream");
    let anim = include_str!("../../animations/four-methods.ron")
        .replace("viewport: (width: 160, height: 120)", "viewport: (width: 128, height: 128)");
    std::fs::write(dir.join("anim.ron"), anim).unwrap();
    let (code20, few) = peak_kib(&dir, &["animate", "anim.ron", "--frames", "20", "-o", "few.gif"]);
    let (code300, many) = peak_kib(&dir, &["animate", "anim.ron", "--frames", "300", "-o", "many.gif"]);
    assert_eq!((code20, code300), (0, 0));
    assert!(many < few + 4096, "20 frames peaked at {few} KiB, 300 at {many} KiB");
}
