//! A direct reader of scene files written plainly: the RON a script or an exporter writes for a
//! large scene (fields by name, numbers as digits, ids as plain strings, white space and line
//! comments between them). It reads such a file into the same [`SceneSpec`] as `ron` does, in
//! one pass over the bytes with no allocation but the spec's own, where `ron`'s general path
//! spends most of a large scene's loading time on the numbers (each tried against six spellings
//! of infinity and NaN and copied into a string before it is read; BENCHMARKS.md, the command
//! line).
//!
//! At anything outside that plain form, and at any error, it gives up (`None`): `ron` then reads
//! the whole file, so every error and its `path:line:col` is `ron`'s, worded by
//! [`crate::ron_io::parse_ron`] as before. The lights and the camera, a few small values, are
//! handed to `ron` as they stand. Whenever this reader answers, its answer is `ron`'s: a
//! property checks it on every mutated scene file of the fuzzer (tests/fuzz/mutation.rs).

use glam::DVec3;

use super::spec::{Camera, PolygonSpec, SceneSpec};
use super::{DepthConvention, Viewport};
use crate::light::{Light, Material};
use crate::ron_io::ron_options;

/// The scene written in `text`, when it is written plainly and is a scene; `None` otherwise
/// (then `ron` reads it and says what is wrong). [`Scene::from_ron`](super::Scene::from_ron)
/// reads every scene file through it.
pub fn read_plain(text: &str) -> Option<SceneSpec> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut r = Reader { text, at: 0 };
    let spec = r.scene()?;
    r.blank()?;
    (r.at == text.len()).then_some(spec)
}

/// A cursor over the text; every method returns `None` where the text leaves the plain form.
struct Reader<'t> {
    text: &'t str,
    at: usize,
}

impl<'t> Reader<'t> {
    fn peek(&self) -> u8 {
        self.text.as_bytes().get(self.at).copied().unwrap_or(0)
    }

    /// Past ASCII white space and `//` comments (each closed by a line end, as `ron` needs);
    /// a block comment is left to `ron`.
    fn blank(&mut self) -> Option<()> {
        let b = self.text.as_bytes();
        loop {
            match self.peek() {
                b' ' | b'\t' | b'\n' | b'\r' => self.at += 1,
                b'/' if b.get(self.at + 1) == Some(&b'/') => {
                    self.at += b[self.at..].iter().position(|&c| c == b'\n')? + 1;
                }
                _ => return Some(()),
            }
        }
    }

    /// Whether the next token is `c` (consumed if so).
    fn eat(&mut self, c: u8) -> Option<bool> {
        self.blank()?;
        let found = self.peek() == c;
        self.at += usize::from(found);
        Some(found)
    }

    fn expect(&mut self, c: u8) -> Option<()> {
        self.eat(c)?.then_some(())
    }

    /// An ASCII identifier (a field's or a variant's name).
    fn ident(&mut self) -> Option<&'t str> {
        self.blank()?;
        let start = self.at;
        let b = self.text.as_bytes();
        if !matches!(self.peek(), b'a'..=b'z' | b'A'..=b'Z' | b'_') {
            return None;
        }
        while self.at < b.len() && (b[self.at].is_ascii_alphanumeric() || b[self.at] == b'_') {
            self.at += 1;
        }
        Some(&self.text[start..self.at])
    }

    /// Whether a number's token ends here: what follows cannot continue a number or a name
    /// (`1.0f64`, `1_000`, `0x10` are left to `ron`).
    fn token_end(&self) -> Option<()> {
        let next = self.peek();
        (!(next.is_ascii_alphanumeric() || matches!(next, b'.' | b'_' | b'+' | b'-'))).then_some(())
    }

    fn digits(&mut self) -> usize {
        let b = self.text.as_bytes();
        let start = self.at;
        while self.at < b.len() && b[self.at].is_ascii_digit() {
            self.at += 1;
        }
        self.at - start
    }

    /// A number: the run of characters `ron` takes for one (digits, `.`, `e`, `E`, signs),
    /// read by `f64::from_str` as `ron` reads it; `inf`, `NaN`, `1_000` and `1.0f64` are left
    /// to `ron`.
    fn float(&mut self) -> Option<f64> {
        self.blank()?;
        let start = self.at;
        let run = self.text.as_bytes()[start..]
            .iter()
            .position(|c| !matches!(c, b'0'..=b'9' | b'.' | b'e' | b'E' | b'+' | b'-'))
            .unwrap_or(self.text.len() - start);
        self.at += run;
        self.token_end()?;
        self.text[start..self.at].parse().ok()
    }

    /// A whole number in u32, digits only (no sign, no leading zero).
    fn u32(&mut self) -> Option<u32> {
        self.blank()?;
        let start = self.at;
        let n = self.digits();
        if n == 0 || (n > 1 && self.text.as_bytes()[start] == b'0') {
            return None;
        }
        self.token_end()?;
        self.text[start..self.at].parse().ok()
    }

    /// A string of plain characters (no escape, no control character).
    fn string(&mut self) -> Option<String> {
        self.expect(b'"')?;
        let b = self.text.as_bytes();
        let len = b[self.at..].iter().position(|&c| c == b'"' || c == b'\\' || c < 0x20)?;
        let s = &self.text[self.at..self.at + len];
        self.at += len;
        // The closing quote itself, next: not past white space, as `expect` would go.
        (self.peek() == b'"').then_some(())?;
        self.at += 1;
        Some(s.to_owned())
    }

    /// `(x, y, z)`.
    fn vec3(&mut self) -> Option<DVec3> {
        self.expect(b'(')?;
        let x = self.float()?;
        self.expect(b',')?;
        let y = self.float()?;
        self.expect(b',')?;
        let z = self.float()?;
        self.expect(b')')?;
        Some(DVec3::new(x, y, z))
    }

    /// `[item, item, ...]`, a trailing comma allowed.
    fn list<T>(&mut self, mut item: impl FnMut(&mut Self) -> Option<T>) -> Option<Vec<T>> {
        self.expect(b'[')?;
        let mut items = Vec::new();
        loop {
            if self.eat(b']')? {
                return Some(items);
            }
            items.push(item(self)?);
            if !self.eat(b',')? {
                self.expect(b']')?;
                return Some(items);
            }
        }
    }

    /// `(name: value, ...)`, a trailing comma allowed: `field` reads the value of each name
    /// (`None` for a name it does not know); a name given twice is left to `ron`.
    fn fields<const N: usize>(
        &mut self,
        names: [&str; N],
        mut field: impl FnMut(&mut Self, usize) -> Option<()>,
    ) -> Option<()> {
        self.expect(b'(')?;
        let mut seen = [false; N];
        loop {
            if self.eat(b')')? {
                return Some(());
            }
            let name = self.ident()?;
            let k = names.iter().position(|&n| n == name)?;
            if std::mem::replace(&mut seen[k], true) {
                return None;
            }
            self.expect(b':')?;
            field(self, k)?;
            if !self.eat(b',')? {
                return self.expect(b')');
            }
        }
    }

    /// A value handed to `ron` as it stands: a bracketed group (no strings or comments inside,
    /// so the matching bracket ends it).
    fn by_ron<T: serde::de::DeserializeOwned>(&mut self) -> Option<T> {
        self.blank()?;
        let b = self.text.as_bytes();
        let start = self.at;
        if !matches!(self.peek(), b'(' | b'[') {
            return None;
        }
        let mut depth = 0usize;
        loop {
            match *b.get(self.at)? {
                b'(' | b'[' => depth += 1,
                b')' | b']' => depth -= 1,
                b'"' | b'\'' | b'/' | b'#' => return None,
                _ => {}
            }
            self.at += 1;
            if depth == 0 {
                break;
            }
        }
        ron_options().from_str(&self.text[start..self.at]).ok()
    }

    fn scene(&mut self) -> Option<SceneSpec> {
        let (mut viewport, mut background, mut depth, mut viewer) =
            (None, DVec3::ZERO, Default::default(), None);
        let (mut lights, mut camera, mut polygons) = (Vec::<Light>::new(), None::<Camera>, None);
        let names = ["viewport", "background", "depth", "viewer", "lights", "camera", "polygons"];
        self.fields(names, |r, k| {
            match k {
                0 => viewport = Some(r.viewport()?),
                1 => background = r.vec3()?,
                2 => {
                    depth = match r.ident()? {
                        "NearIsSmall" => DepthConvention::NearIsSmall,
                        "NearIsLarge" => DepthConvention::NearIsLarge,
                        _ => return None,
                    }
                }
                3 => viewer = Some(r.vec3()?),
                4 => lights = r.by_ron()?,
                5 => camera = r.by_ron()?,
                _ => polygons = Some(r.list(Reader::polygon)?),
            }
            Some(())
        })?;
        Some(SceneSpec {
            viewport: viewport?,
            background,
            depth,
            viewer,
            lights,
            camera,
            polygons: polygons?,
        })
    }

    fn viewport(&mut self) -> Option<Viewport> {
        let (mut width, mut height) = (None, None);
        self.fields(["width", "height"], |r, k| {
            let value = Some(r.u32()?);
            if k == 0 {
                width = value
            } else {
                height = value
            }
            Some(())
        })?;
        Some(Viewport { width: width?, height: height? })
    }

    fn polygon(&mut self) -> Option<PolygonSpec> {
        let (mut id, mut colour, mut colours, mut vertices, mut normals, mut material) =
            (None, None, None, None, None, None);
        let names = ["id", "colour", "colours", "vertices", "normals", "material"];
        self.fields(names, |r, k| {
            match k {
                0 => id = Some(r.string()?),
                1 => colour = Some(r.vec3()?),
                2 => colours = Some(r.list(Reader::vec3)?),
                3 => vertices = Some(r.list(Reader::vec3)?),
                4 => normals = Some(r.list(Reader::vec3)?),
                _ => material = Some(r.material()?),
            }
            Some(())
        })?;
        Some(PolygonSpec { id: id?, colour, colours, vertices: vertices?, normals, material })
    }

    fn material(&mut self) -> Option<Material> {
        let mut m = Material::default();
        self.fields(["ka", "kd", "ks", "n"], |r, k| {
            let value = r.float()?;
            match k {
                0 => m.ka = Some(value),
                1 => m.kd = value,
                2 => m.ks = value,
                _ => m.n = value,
            }
            Some(())
        })?;
        Some(m)
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::read_plain as read;
    use crate::ron_io::parse_ron;
    use crate::scene::SceneSpec;

    /// `read`'s answer, checked against `ron`'s.
    fn same_as_ron(text: &str) -> Option<SceneSpec> {
        let plain = read(text);
        if let Some(spec) = &plain {
            assert_eq!(Ok(spec), parse_ron::<SceneSpec>(text, Path::new("s.ron")).as_ref(), "{text}");
        }
        plain
    }

    #[test]
    fn a_plain_file_is_read_as_ron_reads_it() {
        let text = "\u{feff}// a scene\n(\n  viewport: (height: 8, width: 16,),\n  background: (0.1, 0.2, 3e-1),\n  depth: NearIsLarge,\n  viewer: (0, 0, 1),\n  lights: [Ambient(intensity: 0.2), Directional(to_light: (0.0, 0.0, 1.0), intensity: (0.5, 0.5, 0.5))],\n  camera: (eye: (0.0, 0.0, -10.0), look_at: (0.0, 0.0, 0.0), projection: Orthographic(height: 8.0)),\n  polygons: [\n    (id: \"A é\", colour: (0.5, 0.5, 0.5), vertices: [(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0),],\n     normals: [(0.0, 0.0, -1.0), (0.0, 0.1, -1.0), (0.1, 0.0, -1.0)], material: (ka: 0.1, n: 8.0)),\n    (colours: [(1.0, 0.0, 0.0)], vertices: [(-1.5E2, 0.0, 2.0)], id: \"B\", material: ()), // the second\n  ],\n)\n";
        let spec = same_as_ron(text).expect("read plainly");
        assert_eq!(spec.polygons.len(), 2);
        assert_eq!(spec.lights.len(), 2);
        assert!(spec.camera.is_some());
    }

    /// What is not plain is left to `ron`, which reads it or words its error.
    #[test]
    fn anything_else_is_left_to_ron() {
        let scene = |polygon: &str| {
            format!("(viewport: (width: 8, height: 8), polygons: [(id: \"A\", vertices: [{polygon}])])")
        };
        for polygon in
            ["(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)", "(+1.0, .5, 5.)", "(1e400, -0, 1E+2)"]
        {
            assert!(same_as_ron(&scene(polygon)).is_some(), "{polygon}");
        }
        for polygon in [
            "(0.0, 0.0, 1.0), (4.0, 0.0, 1.0), (0.0, 4.0, 1.0,)",
            "(0.0, 0.0, 1.0) /* a block */, (4.0, 0.0, 1.0), (0.0, 4.0, 1.0)",
            "(1_0.0, 0.0, 1.0)",
            "(1.0f64, 0.0, 1.0)",
            "(1.0.., 0.0, 1.0)",
            "(-, 0.0, 1.0)",
            "(NaN, 0.0, 1.0)",
            "(inf, 0.0, 1.0)",
            "DVec3(0.0, 0.0, 1.0)",
            "(0.0, 0.0)",
            "(0.0, 0.0, 1.0, 2.0)",
        ] {
            assert!(same_as_ron(&scene(polygon)).is_none(), "{polygon}");
        }
        for text in [
            "(viewport: (width: 08, height: 8), polygons: [])",
            "(viewport: (width: 8, height: 8, width: 8), polygons: [])",
            "(viewport: (width: 4294967296, height: 8), polygons: [])",
            "(viewport: (width: 8, height: 8), polygons: [], extra: 1)",
            "(viewport: (width: 8, height: 8))",
            "(viewport: (width: 8, height: 8), polygons: [(id: \"a\\\"b\", vertices: [])])",
            "(viewport: (width: 8, height: 8), polygons: [(id: \"a\n\", vertices: [])])",
            "(viewport: (width: 8, height: 8), polygons: []) // no line end",
            "(viewport: (width: 8, height: 8), polygons: []) x",
            "#![enable(implicit_some)] (viewport: (width: 8, height: 8), polygons: [])",
            "SceneSpec(viewport: (width: 8, height: 8), polygons: [])",
            "(viewport: (width: 8, height: 8), viewer: Some((0.0, 0.0, 1.0)), polygons: [])",
            "(viewport: (width: 8, height: 8), lights: [Ambient(intensity: \"x\")], polygons: [])",
        ] {
            assert!(same_as_ron(text).is_none(), "{text}");
        }
        assert!(same_as_ron("(viewport: (width: 8, height: 8), polygons: [],)\n").is_some());
    }
}
