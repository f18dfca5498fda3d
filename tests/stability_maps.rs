//! Stability maps (issue 6, item 5; casting §5.1): on a small grid of perturbations of
//! every degenerate ray, the production ε method (filtered signs) never disagrees with
//! the oracle's exact ε-casting, while the naive method (ε = 0, plain f64, no
//! multiface, no BlockerFan) leaks light somewhere; the pictures are deterministic
//! PNGs; the CLI rejects a bad size.

use epsvis::{
    PerturbationUnit, StabilityConfig, StabilityMap, StabilityMethod, stability_configs, stability_csv, stability_map,
    stability_png,
};
use std::process::Command;
use std::sync::OnceLock;

/// The side of the test grids: small, so the exact panel stays fast.
const SIZE: usize = 24;

/// The PNG file signature.
const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];

fn configs() -> Vec<StabilityConfig> {
    stability_configs().expect("the stability scenes are well formed")
}

/// Every map at [`SIZE`], computed once for all tests.
fn maps() -> &'static [StabilityMap] {
    static MAPS: OnceLock<Vec<StabilityMap>> = OnceLock::new();
    MAPS.get_or_init(|| {
        let mut out = Vec::new();
        for cfg in configs() {
            for unit in PerturbationUnit::ALL {
                out.push(stability_map(&cfg, unit, SIZE));
            }
        }
        out
    })
}

fn counts(map: &StabilityMap, method: StabilityMethod) -> epsvis::PanelCounts {
    map.panel(method).expect("every map has a panel per method").counts
}

#[test]
fn five_configurations_two_units() {
    let names: Vec<&str> = configs().iter().map(|c| c.name).collect();
    assert_eq!(names, ["vertex", "edge", "sliver", "t-junction", "gap"]);
    assert_eq!(maps().len(), 10);
    for m in maps() {
        assert_eq!(m.size, SIZE);
        assert!(m.judged, "the exact panel judges the others");
        assert_eq!(m.panels.len(), StabilityMethod::ALL.len());
        for p in &m.panels {
            let c = p.counts;
            assert_eq!(c.passes + c.blocked + c.generator + c.undecided, SIZE * SIZE);
            assert_eq!(c.undecided, 0, "{} {:?} {}: undecided rays", m.config, m.unit, p.method.name());
        }
    }
}

#[test]
fn eps_filtered_agrees_with_the_exact_oracle_everywhere() {
    print!("{}", epsvis::stability_table(maps()));
    for m in maps() {
        let c = counts(m, StabilityMethod::EpsFiltered);
        assert_eq!(
            c.disagreements(),
            0,
            "{} in {}: eps-filtered leaks {} and falsely blocks {} of {} rays",
            m.config,
            m.unit.name(),
            c.leaks,
            c.false_blocks,
            SIZE * SIZE
        );
    }
}

#[test]
fn naive_f64_leaks_light() {
    let leaks: usize = maps().iter().map(|m| counts(m, StabilityMethod::Naive).leaks).sum();
    assert!(
        leaks > 0,
        "the naive method never leaked: the configurations are not hard"
    );
    let exact_blocked: usize = maps()
        .iter()
        .map(|m| counts(m, StabilityMethod::Exact).blocked)
        .sum();
    assert!(exact_blocked > 0, "the oracle blocks the degenerate rays");
}

#[test]
fn csv_has_a_line_per_panel() {
    let csv = stability_csv(maps());
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("config,unit,size,method,"));
    assert_eq!(lines.len(), 1 + maps().len() * StabilityMethod::ALL.len());
    assert!(lines.iter().any(|l| l.starts_with("gap,eps,24,eps-filtered,")));
}

/// The width and height of a PNG's IHDR chunk.
fn ihdr_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(bytes[..8], PNG_SIGNATURE, "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "the first chunk is IHDR");
    let be = |at: usize| u32::from_be_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]);
    (be(16), be(20))
}

#[test]
fn pictures_are_deterministic_pngs() {
    let cfg = &configs()[3];
    for unit in PerturbationUnit::ALL {
        let a = stability_png(&stability_map(cfg, unit, SIZE)).expect("encodes");
        let b = stability_png(&stability_map(cfg, unit, SIZE)).expect("encodes");
        assert_eq!(a, b, "two runs give the same bytes");
        let (w, h) = ihdr_size(&a);
        let panels = StabilityMethod::ALL.len() as u32;
        assert!(w >= panels * SIZE as u32 && h >= SIZE as u32, "{w}x{h}");
    }
}

#[test]
fn cli_rejects_a_tiny_size_with_exit_code_2() {
    let dir = std::env::temp_dir().join(format!("epsvis-stability-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(["stability", "--size", "3", "--out"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(err.contains("size"), "{err}");
    assert!(!dir.exists(), "nothing written on a bad option");
}

#[test]
#[ignore]
fn zz_timing() {
    use epsvis::{BruteHits, CastMode, PlainKernel, cast_esl, EdgeId, VertexId};
    use glam::DVec3;
    let base = configs()[1].clone();
    let s = &base.scene;
    for e in 0..s.edge_count() as u32 {
        let [a, b] = s.edge_points(EdgeId(e));
        for &frac in &[0.3, 0.5, 0.6, 0.7] {
            let mut cfg = base.clone();
            cfg.through = a + frac * (b - a);
            cfg.origin = (a + b) * 3.0 + DVec3::new(0.31, -0.23, 0.17);
            let r = cfg.through - cfg.origin;
            cfg.t_end = (-cfg.origin).dot(r) / r.length_squared();
            let d = r.abs();
            cfg.axes = if d.x >= d.y && d.x >= d.z { [1, 2] } else if d.y >= d.z { [0, 2] } else { [0, 1] };
            let mut leaks = 0;
            for j in 0..64 { for i in 0..64 {
                let l = cfg.perturbed(PerturbationUnit::Ulps, 64, i, j);
                let c = cast_esl(&PlainKernel, s, &BruteHits { scene: s, kernel: &PlainKernel }, l, &[], 0.0, CastMode::Naive);
                if !c.blocker.is_some_and(|b| b.t <= cfg.t_end) { leaks += 1; }
            }}
            let [va, vb] = s.edge_vertices(EdgeId(e)); if va.0 != 0 && vb.0 != 0 && va.0 != 29 && vb.0 != 29 && (va.0 - 1) % 7 != 0 && (vb.0 - 1) % 7 != 0 { println!("edge {e} {}-{} frac {frac}: {leaks} leaks", va.0, vb.0); }
        }
    }
    let _ = VertexId(0);
}
