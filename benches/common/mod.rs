//! What several benchmarks share.

/// A small deterministic generator (xorshift64*), so every run measures the same scenes. Not
/// the library's one generator (`chiaro::random::Lcg`, which the charts, stability tables and
/// fuzz seeds use): BENCHMARKS.md's history was measured on the scenes these draws make, and
/// `scripts/` draws them again bit for bit for `chiaro render`; another generator would make
/// other scenes and break every comparison with what was measured before.
pub struct Rng(pub u64);

impl Rng {
    /// The next number in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

// Each benchmark uses part of it.
#[allow(dead_code)]
pub mod triangles;
