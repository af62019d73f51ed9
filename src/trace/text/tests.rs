use serde::de::{self, Deserialize, Visitor};

use super::*;

/// Every step kind of every family with its sentence, told one after another by one narrator
/// (so the z-buffer and Warnock rows also show what the narrator remembers), written by hand.
const TABLE: &[(&str, usize, &str)] = &[
    // The z-buffer (notes' example: A at depth 3, then B).
    (
        "Z(Init(width: 3, height: 4, depth: inf, background: (0.0, 0.0, 0.0)))",
        0,
        "set the frame buffer to the background (0, 0, 0) and the z-buffer to ∞ at all 3 × 4 pixels",
    ),
    (
        "Z(Polygon(polygon: 0, id: \"A\"))",
        0,
        "polygon A: scan-convert it and test the depth at each of its pixels",
    ),
    (
        "Z(DepthTest(x: 2, y: 1, polygon: 0, z: 0.5, stored: inf, verdict: Replaced))",
        1,
        "pixel (2, 1): polygon A at depth 0.5 is in front of the stored ∞ (background): written to the frame buffer and the z-buffer",
    ),
    (
        "Z(Polygon(polygon: 1, id: \"B\"))",
        0,
        "polygon B: scan-convert it and test the depth at each of its pixels",
    ),
    (
        "Z(DepthTest(x: 2, y: 1, polygon: 1, z: 1.5, stored: 0.5, verdict: Behind))",
        1,
        "pixel (2, 1): polygon B at depth 1.5 is behind the stored 0.5 (A): kept, no action is taken",
    ),
    (
        "Z(DepthTest(x: 2, y: 1, polygon: 1, z: 0.5, stored: 0.5, verdict: Tie))",
        1,
        "pixel (2, 1): polygon B at depth 0.5 ties with the stored 0.5 (A): the strict test keeps A",
    ),
    ("Z(Culled(polygon: 1))", 0, "polygon B is a back face: removed before scan conversion"),
    (
        "Z(EdgeOn(polygon: 2))",
        0,
        "polygon #2 is edge-on to the screen (C = 0): seen as a line, it covers no pixel",
    ),
    // Back faces.
    (
        "BackFace(Test(polygon: 1, form: Projected, normal: (0.0, 0.0, -1.0), view: (0.0, 0.0, -1.0), dot: 1.0, verdict: Front))",
        0,
        "polygon 1: N = (0, 0, -1), in projection coordinates V = (0, 0, Vz), so only the sign of C counts, V = (0, 0, -1): N·V = 1; N·V > 0: a front face, kept",
    ),
    // The painter's sort.
    ("Painter(Sorted(order: [\"B\", \"A\"]))", 0, "sort by decreasing depth, farthest first: B, A"),
    (
        "Painter(Test(p: \"B\", q: \"A\", test: D, passed: false))",
        1,
        "P = B, Q = A, test (d): is B entirely on the opposite side of A's plane from the viewer? no",
    ),
    (
        "Painter(Reversed(p: \"B\", q: \"A\", test: D, passed: true))",
        1,
        "every test failed; reversed test (d) for A before B: is A entirely on the opposite side of B's plane from the viewer? yes: A can go before B",
    ),
    ("Painter(Swap(p: \"B\", q: \"A\"))", 1, "swap: A moves ahead of B in the list and is marked as swapped"),
    (
        "Painter(Split(polygon: \"A\", by: \"B\", normal: (0.0, 0.0, 1.0), d: -2.0, pieces: [(polygon: \"A.1\", vertices: [(0.0, 0.0, 3.0), (4.0, 0.0, 3.0), (4.0, 2.0, 2.0)]), (polygon: \"A.2\", vertices: [(4.0, 2.0, 2.0), (0.0, 4.0, 1.0), (0.0, 2.0, 2.0)])]))",
        1,
        "split A by the plane of B ((0, 0, 1)·(x, y, z) + -2 = 0) into A.1 (3 vertices) and A.2 (3 vertices)",
    ),
    (
        "Painter(SliverDropped(polygon: \"A.2\", area: 0.00001))",
        1,
        "the piece A.2 has an area of only 1.00e-5: a sliver, dropped",
    ),
    (
        "Painter(SplitBoundReached(splits: 24))",
        0,
        "the bound of 24 splits is reached: from here on P is painted where the order is unresolved",
    ),
    (
        "Painter(Unresolved(p: \"B\", q: \"A\"))",
        1,
        "no plane of B or A cuts the other: B is painted as it is",
    ),
    ("Painter(Paint(polygon: \"A\"))", 0, "every Q passed a test: paint A"),
    // Warnock: an area at level 1, what is in it one deeper, a pixel's centre two deeper.
    (
        "Warnock(Area(x: 4, y: 0, width: 4, height: 4, level: 1))",
        1,
        "area x 4–8, y 0–4 (4 × 4 pixels, level 1)",
    ),
    ("Warnock(Classify(polygon: \"B\", relation: Surrounding))", 2, "B surrounds it"),
    ("Warnock(Classify(polygon: \"T\", relation: Disjoint))", 2, "T is disjoint from it"),
    (
        "Warnock(Classify(polygon: \"I\", relation: Intersecting))",
        2,
        "I intersects it (partly inside, partly outside)",
    ),
    ("Warnock(Classify(polygon: \"C\", relation: Contained))", 2, "C is contained in it"),
    (
        "Warnock(Decide(decision: OneSurrounding, polygon: Some(\"B\")))",
        2,
        "one surrounding polygon and no other: paint B",
    ),
    (
        "Warnock(Decide(decision: AllDisjoint, polygon: None))",
        2,
        "every polygon is disjoint: the background colour",
    ),
    (
        "Warnock(Decide(decision: OneInside, polygon: Some(\"C\")))",
        2,
        "one polygon is intersecting or contained: the background, then C scan-converted within the area",
    ),
    (
        "Warnock(Decide(decision: SurroundingInFront, polygon: Some(\"B\")))",
        2,
        "B surrounds the area and is in front of every other polygon over it: paint B",
    ),
    (
        "Warnock(Decide(decision: Subdivide, polygon: None))",
        2,
        "no case settles it: divide the area into four",
    ),
    (
        "Warnock(Area(x: 5, y: 1, width: 1, height: 1, level: 3))",
        3,
        "area x 5–6, y 1–2 (1 × 1 pixels, level 3)",
    ),
    ("Warnock(CentreDepth(polygon: \"T\", z: 2.25))", 5, "T covers the pixel's centre at depth 2.25"),
    (
        "Warnock(Decide(decision: PixelCentre, polygon: Some(\"T\")))",
        4,
        "one pixel: the nearest polygon at its centre is T",
    ),
    // Scan conversion.
    (
        "Raster(Span(y: 2, x_first: 3, x_last: 7, left: (edge: 0, t: 0.25, x: 2.8), right: (edge: 2, t: 0.5, x: 7.6)))",
        1,
        "row 2: pixels 3–7 are covered, between x = 2.8 (edge 0) and x = 7.6 (edge 2) on the centre line y = 2.5",
    ),
    // Halftone: the notes' 3×3 cells (ten levels), Bayer's dither, Floyd–Steinberg.
    (
        "Halftone(Cell(x: 3, y: 2, intensity: 0.46, level: 4, pattern: [\".#.\", \"###\", \"...\"]))",
        0,
        "cell (3, 2): intensity 0.46 is level 4 of 10 (0.4 ≤ I < 0.5): pattern .#./###/...",
    ),
    (
        "Halftone(Cell(x: 6, y: 2, intensity: 1.0, level: 9, pattern: [\"###\", \"###\", \"###\"]))",
        0,
        "cell (6, 2): intensity 1 is level 9 of 10 (0.9 ≤ I ≤ 1): pattern ###/###/###",
    ),
    (
        "Halftone(Threshold(x: 1, y: 0, intensity: 0.3, entry: 2, threshold: 0.625, on: false))",
        0,
        "pixel (1, 0): intensity 0.3 against the threshold 0.625 (matrix entry 2): not above it, off",
    ),
    (
        "Halftone(Quantise(x: 0, y: 0, intensity: 0.3, value: 0.3, on: false, error: 0.3))",
        0,
        "pixel (0, 0): intensity 0.3 plus the error received is 0.3: < 0.5, off; the error 0.3 is handed on",
    ),
    (
        "Halftone(Share(to_x: 1, to_y: 0, sixteenths: 7, amount: 0.13125, inside: true))",
        1,
        "7/16 of it, 0.1313, to pixel (1, 0)",
    ),
    (
        "Halftone(Share(to_x: -1, to_y: 1, sixteenths: 3, amount: 0.05625, inside: false))",
        1,
        "3/16 of it would go to (-1, 1), off the image: lost",
    ),
    // The illumination model.
    (
        "Light(Normalised(field: \"lights[1].to_light\", given: (0.0, 3.0, 4.0), length: 5.0))",
        0,
        "lights[1].to_light = (0, 3, 4) is not of unit length (5): divided by its length",
    ),
    (
        "Light(Ambient(ka: 0.1, ia: (1.0, 1.0, 1.0), term: (0.1, 0.05, 0.0)))",
        0,
        "ambient: ka·Ia·C with ka = 0.1, Ia = 1: (0.1, 0.05, 0)",
    ),
    (
        "Light(Spot(light: 2, cos_phi: 0.9, exponent: 2.0, factor: 0.81, cut: None))",
        0,
        "light 2, a Warn spotlight: cos φ = 0.9, cos^2 φ = 0.81; Ip is scaled by 0.81",
    ),
    (
        "Light(Spot(light: 2, cos_phi: 0.5, exponent: 2.0, factor: 0.0, cut: Some(Cone)))",
        0,
        "light 2, a Warn spotlight: cos φ = 0.5, outside the cone: no light; Ip is scaled by 0",
    ),
    (
        "Light(Behind(light: 1, n_dot_l: -0.6))",
        0,
        "light 1 is behind the surface (N·L = -0.6 ≤ 0): no diffuse and no specular term",
    ),
    (
        "Light(Diffuse(light: 0, ip: (1.0, 1.0, 1.0), n_dot_l: 0.8, term: (0.56, 0.56, 0.56)))",
        0,
        "light 0, diffuse: Ip·kd·(N·L)·C with Ip = 1, N·L = 0.8: 0.56",
    ),
    (
        "Light(Specular(light: 0, r: (0.0, 0.6, -0.8), v_dot_r: 0.8, term: (0.1638, 0.1638, 0.1638)))",
        0,
        "light 0, specular: Ip·ks·(V·R)^n with R = 2(N·L)N − L = (0, 0.6, -0.8), V·R = cos φ = 0.8: 0.1638",
    ),
    (
        "Light(Distributed(light: 3, samples: 16, lit: 12, diffuse: (0.3, 0.3, 0.3), specular: (0.0, 0.0, 0.0)))",
        0,
        "light 3, distributed: 16 point samples of Ip/16, 12 in front of the surface: diffuse 0.3, specular 0",
    ),
    (
        "Light(Sum(raw: (1.2, 0.5, 0.5), overflow: Clamp, intensity: (1.0, 0.5, 0.5)))",
        0,
        "I = the sum of the terms (1.2, 0.5, 0.5), the sum clamped to [0, 1]: (1, 0.5, 0.5)",
    ),
    // Shading.
    (
        "Shade(VertexNormal(vertex: 0, polygons: [0, 1, 2], sum: (1.0, 1.0, -1.0), normal: (0.57735, 0.57735, -0.57735)))",
        0,
        "vertex 0, shared by polygons 0, 1, 2: ΣNᵢ = (1, 1, -1), N_V = ΣNᵢ / |ΣNᵢ| = (0.5774, 0.5774, -0.5774)",
    ),
    (
        "Shade(Flat(polygon: 0, normal: (0.0, 0.0, -1.0), intensity: (0.7, 0.7, 0.7)))",
        0,
        "polygon 0, flat: the model once, with N = (0, 0, -1): intensity 0.7",
    ),
    (
        "Shade(VertexIntensity(polygon: 0, vertex: 2, normal: (0.6, 0.0, -0.8), intensity: (0.2, 0.4, 0.6)))",
        0,
        "polygon 0, vertex 2: the model with N = (0.6, 0, -0.8) gives the vertex intensity (0.2, 0.4, 0.6)",
    ),
    (
        "Shade(Edge(polygon: 0, edge: 1, row: 2, start: (0.6, 0.0, -0.8), step: (-0.15, 0.0, 0.0)))",
        0,
        "polygon 0, edge 1: (0.6, 0, -0.8) at row 2's centre line, then (-0.15, 0, 0) added per scan line",
    ),
    (
        "Shade(Span(polygon: 0, row: 0, first: 2, last: 7, a_x: 2.3, a: (0.2, 0.2, 0.2), b_x: 8.3, b: (0.8, 0.8, 0.8), gradient: (0.1, 0.1, 0.1), start: (0.22, 0.22, 0.22)))",
        0,
        "polygon 0, row 0: A_x = 2.3, A_s = 0.2; B_x = 8.3, B_s = 0.8; gradient (B_s − A_s)/(B_x − A_x) = 0.1; pixels 2–7, the first (centre 2.5) at C_s = 0.22",
    ),
    (
        "Shade(NotesSpan(a_x: 2.3, c_x: 3, c_s: (0.27, 0.27, 0.27), gradient: (0.1, 0.1, 0.1)))",
        0,
        "the notes' integer form: C_x = floor(A_x) + 1 = 3 (A_x = 2.3), C_s = A_s + (1 − frac(A_x))·gradient = 0.27, gradient 0.1",
    ),
    ("Shade(Pixel(x: 2, y: 0, shade: (0.22, 0.22, 0.22)))", 1, "pixel (2, 0): shade 0.22"),
    (
        "Shade(PhongPixel(x: 4, y: 5, interpolated: (0.0, 0.0, -0.8), length: 0.8, normal: (0.0, 0.0, -1.0)))",
        1,
        "pixel (4, 5): the interpolated normal (0, 0, -0.8) has length 0.8; renormalised to (0, 0, -1)",
    ),
    // Colour models.
    (
        "Colour(Extremes(max: R, max_value: 0.8, min: B, min_value: 0.2))",
        0,
        "the largest of R, G, B is R = 0.8, the smallest B = 0.2",
    ),
    (
        "Colour(Achromatic(grey: 0.5, hue: Undefined))",
        0,
        "max = min = 0.5: a grey on the achromatic axis, where the hue is irrelevant (taken as 0) and S = 0",
    ),
    ("Colour(SaturationUndefined(at: Black))", 0, "at black the saturation is irrelevant too (taken as 0)"),
    (
        "Colour(HueSector(hue: 30.0, sector: 0, from: Red, to: Yellow, fraction: 0.5))",
        0,
        "H = 30° lies in sector 0 of the hexagon, from red to yellow, 0.5 of the way",
    ),
    (
        "Colour(DoubleHexcone(lightness: 0.6, half: Upper, max: 0.8, min: 0.4))",
        0,
        "L = (max + min)/2 = 0.6: the upper half (L > 0.5) of the double hexcone, where S = (max − min)/(2 − max − min); max = 0.8, min = 0.4",
    ),
    (
        "Colour(Hexcone(max: 0.8, min: 0.2))",
        0,
        "the largest component is V = 0.8, the smallest V(1 − S) = 0.2",
    ),
    ("Colour(HueWrapped(given: -30.0, wrapped: 330.0))", 0, "H = -30° taken round the circle: 330°"),
    (
        "Colour(HueOrigin(standard: 0.0, tektronix: 120.0))",
        0,
        "Tektronix puts blue at 0°: the hue 0° (red at 0°) is 120° (standard + 120°)",
    ),
    ("Colour(CmyFromRgb(cmy: (0.0, 1.0, 1.0)))", 0, "(C, M, Y) = (1, 1, 1) − (R, G, B) = (0, 1, 1)"),
    ("Colour(RgbFromCmy(rgb: (1.0, 0.0, 0.0)))", 0, "(R, G, B) = (1, 1, 1) − (C, M, Y) = (1, 0, 0)"),
    (
        "Colour(YiqFromRgb(matrix: NtscFoley, yiq: (0.299, 0.596, 0.211)))",
        0,
        "(Y, I, Q) = M·(R, G, B) with the NTSC matrix (Foley et al.): (0.299, 0.596, 0.211)",
    ),
    (
        "Colour(RgbFromYiq(matrix: NtscFoley, rgb: (1.0, 0.0, 0.0)))",
        0,
        "(R, G, B) = M⁻¹·(Y, I, Q) with the exact inverse of the NTSC matrix (Foley et al.): (1, 0, 0)",
    ),
    (
        "Colour(Clamped(channel: G, from: 1.0000000001, to: 1.0))",
        0,
        "G = 1 is within round-off of the unit cube: clamped to 1",
    ),
    (
        "Colour(Complement(rule: HuePlus180, of: (0.0, 1.0, 1.0), is: (180.0, 1.0, 1.0)))",
        0,
        "the complement of (0, 1, 1) by the hue turned by 180°: (180, 1, 1)",
    ),
    (
        "Colour(Mix(kind: Tone, hue: 120.0, white: 0.25, black: 0.5))",
        0,
        "a tone (white and black added) of the pure hue 120°: white 0.25, black 0.5",
    ),
    ("Colour(Named(name: Tint))", 0, "in the notes' words the colour is a tint (V = 1, white added)"),
    // CIE chromaticity.
    (
        "Cie(Normalise(xyz: (1.0, 1.0, 2.0), sum: 4.0, chromaticity: (0.25, 0.25, 0.5)))",
        0,
        "X + Y + Z = 4 for (X, Y, Z) = (1, 1, 2): normalised, (x, y, z) = (0.25, 0.25, 0.5) on the plane x + y + z = 1",
    ),
    (
        "Cie(FromChromaticity(chromaticity: (0.25, 0.25, 0.5), luminance: 1.0, xyz: (1.0, 1.0, 2.0)))",
        0,
        "z = 1 − x − y, X = (x/y)·Y, Z = (z/y)·Y for (x, y, z) = (0.25, 0.25, 0.5) and Y = 1: (X, Y, Z) = (1, 1, 2)",
    ),
    ("Cie(WhitePoint(white: (0.3101, 0.3162)))", 0, "the white point is at (0.3101, 0.3162)"),
    (
        "Cie(AtWhite(colour: (0.3101, 0.3162)))",
        0,
        "the colour (0.3101, 0.3162) is the white point itself: it has no dominant wavelength",
    ),
    (
        "Cie(Ray(from: (0.3101, 0.3162), through: (0.2, 0.5), backwards: false))",
        0,
        "draw the line from the white point (0.3101, 0.3162) through the colour (0.2, 0.5)",
    ),
    (
        "Cie(LocusCrossed(from_nm: 520.0, to_nm: 521.0, t: 0.4, wavelength_nm: 520.4, point: (0.08, 0.83)))",
        0,
        "it meets the spectral locus at (0.08, 0.83) between 520 and 521 nm (t = 0.4): 520.4 nm",
    ),
    (
        "Cie(PurpleLineCrossed(t: 0.5, point: (0.45, 0.15)))",
        0,
        "it meets the purple line at (0.45, 0.15) (0.5 of the way from violet to red), which is not part of the spectrum",
    ),
    (
        "Cie(Purity(colour_distance: 0.1, boundary_distance: 0.4, purity: 0.25, outside_locus: false))",
        0,
        "purity = |white → colour| / |white → boundary| = 0.1 / 0.4 = 0.25",
    ),
    (
        "Cie(Complement(colour: (0.5, 0.4), complement: (0.2, 0.3), proportions: (0.4, 0.6)))",
        0,
        "the complement of (0.5, 0.4) through the white point is (0.2, 0.3); mixed 0.4 and 0.6 they give white",
    ),
    (
        "Cie(GamutTest(point: (0.3, 0.3), weights: (0.2, 0.3, 0.5), inside: true))",
        0,
        "(0.3, 0.3) has the weights (0.2, 0.3, 0.5) on the red, green and blue primaries: inside the gamut triangle",
    ),
    (
        "Cie(Mix(a: (0.6, 0.3), b: (0.2, 0.7), point: (0.4, 0.5), proportions: (0.5, 0.5)))",
        0,
        "on the line from A (0.6, 0.3) to B (0.2, 0.7): (0.4, 0.5) is 0.5 of A and 0.5 of B",
    ),
    (
        "Cie(RgbMatrix(white_xyz: (1.0, 1.0, 1.0), scales: (1.0, 1.0, 1.0), matrix: ((0.5, 0.3, 0.2), (0.2, 0.7, 0.1), (0.0, 0.1, 0.9))))",
        0,
        "the RGB → XYZ matrix: the white (1, 1, 1) (Y = 1), each primary's column scaled by (1, 1, 1): rows (0.5, 0.3, 0.2), (0.2, 0.7, 0.1), (0, 0.1, 0.9)",
    ),
    (
        "Cie(ToRgb(xyz: (0.5, 0.5, 0.5), rgb: (0.6, -0.1, 0.5), in_gamut: false))",
        0,
        "(X, Y, Z) = (0.5, 0.5, 0.5) is (R, G, B) = (0.6, -0.1, 0.5): a negative value, out of the gamut",
    ),
    // The engine's choices.
    (
        "Scene(AutoCheck(check: ConvexSolid, passed: false, reason: BackFacesDrawn))",
        0,
        "automatic method: is it one closed convex solid with its back faces removed? no: back faces are drawn (no culling asked), so they take part",
    ),
    (
        "Scene(AutoChose(method: ZBuffer))",
        0,
        "automatic method: the z-buffer, the cheapest whose check passed",
    ),
    (
        "Scene(ShadingCheck(polygon: 2, check: FlatExact, passed: false, reason: Specular(ks: 0.5)))",
        0,
        "automatic shading, polygon 2: is flat shading exact? no: its material has a specular term (ks = 0.5)",
    ),
    ("Scene(ShadingChose(polygon: 2, method: Gouraud))", 0, "automatic shading, polygon 2: Gouraud"),
    // Motion.
    ("Motion(Frame(index: 3, t: 0.25))", 0, "frame 3 at t = 0.25"),
    (
        "Motion(Keyframe(object: \"cube\", t: 0.5, from: 0, to: 1, u: 0.5, s: 0.5, rotation: (0.0, 45.0, 0.0), translation: (1.0, 0.0, 0.0)))",
        1,
        "cube at t = 0.5: between keys 0 and 1, u = 0.5 (eased s = 0.5): rotation (0, 45, 0)°, translation (1, 0, 0)",
    ),
    (
        "Motion(Kinematic(object: \"ball\", t: 2.0, position: (4.0, 0.0, 0.0), velocity: (2.0, 0.0, 0.0), rotation: (0.0, 0.0, 0.0)))",
        1,
        "ball at t = 2: p = p0 + v0·t + a·t²/2 = (4, 0, 0), v = v0 + a·t = (2, 0, 0), angles (0, 0, 0)°",
    ),
    (
        "Motion(Simulate(object: \"bob\", integrator: \"SemiImplicitEuler\", h: 0.01, from_t: 0.0, to_t: 0.105, steps: 11, last_h: 0.005))",
        1,
        "bob: semi-implicit Euler from t = 0 to 0.105 in 11 steps of h = 0.01, the last of 0.005",
    ),
    (
        "Motion(Integrate(object: \"bob\", n: 1, t: 0.01, acceleration: (0.0, -9.81, 0.0), position: (0.0, -0.001, 0.0), velocity: (0.0, -0.0981, 0.0)))",
        2,
        "bob, step 1 (t = 0.01): acceleration (0, -9.81, 0), position (0, -0.001, 0), velocity (0, -0.0981, 0)",
    ),
    (
        "Motion(Energy(object: \"bob\", t: 1.0, kinetic: 0.5, potential: 0.25, dissipated: 0.0, total: 0.75, drift: 0.0))",
        1,
        "bob's energy at t = 1: kinetic 0.5, potential 0.25, lost to drag 0, total 0.75 (drift 0)",
    ),
    (
        "Motion(Maximum(object: \"bob\", axis: 0, t: 1.57))",
        1,
        "bob: a maximum of the displacement along x at t = 1.57",
    ),
    (
        "Motion(Period(object: \"bob\", axis: 0, maxima: 4, period: 6.2832))",
        1,
        "bob: the period along x, the mean spacing of 4 maxima, is 6.2832",
    ),
    (
        "Motion(Rule(object: \"dog\", rule: \"Follow\", target: \"cat\", t: 1.0, target_t: 0.5, target_position: (1.0, 0.0, 0.0), position: (1.0, 0.0, 0.0)))",
        1,
        "dog at t = 1: follow cat, which was at (1, 0, 0) at t = 0.5: position (1, 0, 0)",
    ),
    (
        "Motion(Pose(object: \"dog\", t: 1.0, position: (1.0, 0.0, 0.0), rotation: (0.0, 0.0, 90.0)))",
        1,
        "dog at t = 1: pivot at (1, 0, 0), rotation (0, 0, 90)°",
    ),
    ("Truncated(after: 1000)", 0, "the trace stops here: only its first 1000 steps were kept"),
];

fn parse(ron: &str) -> Step {
    crate::ron_io::parse_ron(ron, std::path::Path::new("the table")).unwrap_or_else(|e| panic!("{ron}: {e}"))
}

#[test]
fn every_step_kind_has_its_sentence() {
    let mut narrator = Narrator::new();
    for (ron, depth, want) in TABLE {
        let got = narrator.say(&parse(ron));
        assert_eq!(got.text, *want, "the sentence of {ron}");
        assert_eq!(got.depth, *depth, "the nesting of {ron}");
    }
}

/// The variant names of a step enum, as serde lists them.
fn variants<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    match T::deserialize(Variants) {
        Err(Listed(Some(v))) => v,
        _ => panic!("not an enum"),
    }
}

#[test]
fn the_table_covers_every_variant_of_every_family() {
    let families: [(&str, &[&str]); 12] = [
        ("Z", variants::<crate::trace::ZStep>()),
        ("BackFace", variants::<crate::trace::BackFaceStep>()),
        ("Painter", variants::<crate::trace::PainterStep>()),
        ("Warnock", variants::<crate::trace::WarnockStep>()),
        ("Raster", variants::<crate::trace::RasterStep>()),
        ("Halftone", variants::<crate::trace::HalftoneStep>()),
        ("Light", variants::<crate::trace::LightStep>()),
        ("Shade", variants::<crate::trace::ShadeStep>()),
        ("Colour", variants::<crate::trace::ColourStep>()),
        ("Cie", variants::<crate::trace::CieStep>()),
        ("Scene", variants::<crate::trace::SceneStep>()),
        ("Motion", variants::<crate::trace::MotionStep>()),
    ];
    let covered: std::collections::BTreeSet<String> =
        TABLE.iter().map(|(ron, _, _)| kind_of(&parse(ron)).to_string()).collect();
    let top = variants::<Step>();
    assert_eq!(top.len(), families.len() + 1, "a family missing from this test: {top:?}");
    for (family, names) in families {
        assert!(top.contains(&family));
        for name in names {
            assert!(
                covered.contains(&format!("{family}.{name}")),
                "no sentence in the table for {family}.{name}"
            );
        }
    }
    assert!(covered.contains("Truncated"));
}

#[test]
fn numbers_read_as_a_person_writes_them() {
    assert_eq!(num(3.0), "3");
    assert_eq!(num(0.1 + 0.2), "0.3");
    assert_eq!(num(-0.0), "0");
    assert_eq!(num(-1e-12), "-1.00e-12");
    assert_eq!(num(f64::NEG_INFINITY), "-∞");
    assert_eq!(intensity(&[0.5, 0.5, 0.5]), "0.5");
    assert_eq!(intensity(&[0.5, 0.25, 0.5]), "(0.5, 0.25, 0.5)");
}

#[test]
fn the_text_form_is_numbered_and_indented() {
    let steps: Vec<Step> = TABLE[..3].iter().map(|(ron, _, _)| parse(ron)).collect();
    let mut text = String::new();
    write_sentences(&steps, &mut text).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(lines[1].starts_with("1  polygon A:"), "{}", lines[1]);
    assert!(lines[2].starts_with("2    pixel (2, 1):"), "{}", lines[2]);
}

/// A deserializer that only answers "which variants?" (serde passes them to `deserialize_enum`).
struct Variants;

#[derive(Debug)]
struct Listed(Option<&'static [&'static str]>);

impl std::fmt::Display for Listed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:?}", self.0)
    }
}

impl std::error::Error for Listed {}

impl de::Error for Listed {
    fn custom<M: std::fmt::Display>(_: M) -> Self {
        Listed(None)
    }
}

impl<'de> de::Deserializer<'de> for Variants {
    type Error = Listed;

    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Listed> {
        Err(Listed(None))
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        variants: &'static [&'static str],
        _: V,
    ) -> Result<V::Value, Listed> {
        Err(Listed(Some(variants)))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option unit
        unit_struct newtype_struct seq tuple tuple_struct map struct identifier ignored_any
    }
}
