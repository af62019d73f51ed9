//! `chiaro chart`: a PNG and a CSV per chart with the expected header; an unwritable output
//! folder is a one-line error, exit 2.

use super::common::*;

const HIDDEN: &str = "method,cubes,polygons,ms_per_frame,agreement_with_reference,agreement_with_zbuffer,ties_with_zbuffer,wrong_pixels,splits";

const CHARTS: [(&str, &str); 7] = [
    ("shading", "method,triangles,rmse,max_error,pixels,ms_per_frame,pareto"),
    ("hidden", HIDDEN),
    ("hidden-accuracy", HIDDEN),
    ("depth", "format,near,far,far_over_near,pixels_both,fights,rate"),
    ("halftone", "image,method,output_width,output_height,perceptual_error,mean_error,mpixels_per_s"),
    ("motion", "problem,integrator,h,steps,evaluations,error,drift"),
    ("colour", "model,path,colours,rms_error_levels,max_error_levels,changed_fraction,mcolours_per_s"),
];

#[test]
fn every_chart_is_a_png_with_its_csv_beside_it() {
    let dir = scratch("chart-all");
    let out = chiaro_in(&dir, &["chart", "-o", "charts", "--repeat", "1", "--cubes", "4"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    for (name, header) in CHARTS {
        let png = image::open(dir.join("charts").join(format!("{name}.png"))).expect("a PNG");
        assert_eq!((png.width(), png.height()), (1600, 1000), "{name}");
        let csv = std::fs::read_to_string(dir.join("charts").join(format!("{name}.csv"))).expect("a CSV");
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some(header), "{name}");
        let rows: Vec<&str> = lines.collect();
        assert!(!rows.is_empty(), "{name}: rows");
        let columns = header.split(',').count();
        assert!(
            rows.iter().all(|r| r.split(',').count() == columns),
            "{name}: every row has {columns} fields"
        );
    }
    let shading = std::fs::read_to_string(dir.join("charts/shading.csv")).unwrap();
    // 3 methods × 8 tessellations, 8 … 1 024 triangles.
    assert_eq!(shading.lines().count(), 1 + 24);
    assert!(shading.lines().any(|l| l.starts_with("phong,1024,")));
    assert!(shading.lines().any(|l| l.starts_with("flat,8,")));
    // 6 methods × 1, 2, 4 cubes; the depth methods agree with the z-buffer's ids.
    let hidden = std::fs::read_to_string(dir.join("charts/hidden.csv")).unwrap();
    assert_eq!(hidden.lines().count(), 1 + 18);
    assert!(hidden.lines().any(|l| l.starts_with("warnock,4,48,")));
    for line in hidden.lines().skip(1).filter(|l| l.starts_with("zbuffer") || l.starts_with("warnock")) {
        assert_eq!(line.split(',').nth(5), Some("1"), "{line}");
    }
    // 5 formats × 15 ratios; 16-bit fights at the largest ratio, f64 never.
    let depth = std::fs::read_to_string(dir.join("charts/depth.csv")).unwrap();
    assert_eq!(depth.lines().count(), 1 + 75);
    assert!(depth.lines().filter(|l| l.starts_with("f64,")).all(|l| l.split(',').nth(5) == Some("0")));
    let last16 = depth.lines().rfind(|l| l.starts_with("16-bit")).unwrap();
    assert!(last16.split(',').nth(5) != Some("0"), "{last16}");
    // 4 models × 3 paths; CMY stores exactly (C = 1 − R), HSV's 8-bit hue does not.
    let colour = std::fs::read_to_string(dir.join("charts/colour.csv")).unwrap();
    assert_eq!(colour.lines().count(), 1 + 12);
    let changed = |prefix: &str| {
        let line = colour.lines().find(|l| l.starts_with(prefix)).unwrap();
        line.split(',').nth(5).unwrap().parse::<f64>().unwrap()
    };
    assert_eq!(changed("cmy,8-bit,"), 0.0);
    assert_eq!(changed("hsv,f64,"), 0.0);
    assert!(changed("hsv,8-bit,") > 0.1);
}

#[test]
fn an_unwritable_output_folder_is_a_clear_error() {
    let dir = scratch("chart-bad");
    std::fs::write(dir.join("file"), b"not a folder").unwrap();
    let out = chiaro_in(&dir, &["chart", "-o", "file/charts"]);
    let err = stderr(&out);
    assert_eq!(code(&out), 2, "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err:?}");
    assert!(err.contains("-o") && err.contains("file/charts"), "{err:?}");
}

#[test]
fn zero_cubes_are_refused() {
    let dir = scratch("chart-cubes");
    let out = chiaro_in(&dir, &["chart", "-o", "charts", "--cubes", "0"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("--cubes"));
    assert!(!dir.join("charts").exists());
}

#[test]
fn zero_repeats_are_refused() {
    let dir = scratch("chart-repeat");
    let out = chiaro_in(&dir, &["chart", "-o", "charts", "--repeat", "0"]);
    assert_eq!(code(&out), 2);
    assert!(stderr(&out).contains("--repeat"));
    assert!(!dir.join("charts").exists());
}
