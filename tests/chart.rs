//! The speed–accuracy chart (issue 6, item 4) on a quick run: one scene per
//! generated family and the small shadow scenes of the corpus. The CSV has a row for
//! every (input, method, ε) with consistent counts and rates, the naive method
//! disagrees with the oracle on the degenerate inputs, the production engine does not
//! at ε ≥ 1e-8 of the scene size, the counts do not depend on the run, and the SVG is
//! well-formed XML.

mod common;

use std::collections::BTreeSet;
use std::process::Command;

use epsvis::{
    CHART_EPS_FRACTIONS, ChartRow, ChartSize, InputKind, StabilityMethod, chart_csv, chart_inputs, chart_rows,
    chart_svg,
};

fn quick_rows() -> Vec<ChartRow> {
    let inputs = chart_inputs(&common::corpus_dir(), ChartSize::QUICK).expect("the corpus loads");
    assert!(inputs.iter().any(|i| i.kind == InputKind::Generated));
    assert!(inputs.iter().any(|i| i.kind == InputKind::Real));
    chart_rows(&inputs, ChartSize::QUICK.repeats, &|_| {})
}

/// The (method, ε fraction) pairs every input must have.
fn expected_pairs() -> Vec<(String, String)> {
    let mut out = vec![
        ("exact".to_owned(), format!("{:e}", 0.0)),
        ("naive".to_owned(), format!("{:e}", 0.0)),
    ];
    for f in CHART_EPS_FRACTIONS {
        for m in ["exact", "eps-plain", "eps-filtered"] {
            out.push((m.to_owned(), format!("{f:e}")));
        }
    }
    out
}

/// A rate column: empty, or a number in [0, 1] equal to `mismatches / judged`.
fn check_rate(text: &str, mismatches: usize, judged: usize, what: &str) {
    if text.is_empty() {
        assert_eq!(judged, 0, "{what}: a rate is missing");
        return;
    }
    let r: f64 = text
        .parse()
        .unwrap_or_else(|_| panic!("{what}: `{text}` is not a rate"));
    assert!((0.0..=1.0).contains(&r), "{what}: rate {r} out of [0, 1]");
    let want = mismatches as f64 / judged as f64;
    assert!((r - want).abs() <= 1e-6, "{what}: rate {r}, counts give {want}");
}

fn check_csv(csv: &str, inputs: &BTreeSet<String>) {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let mut seen = BTreeSet::new();
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), header.len(), "a row with the header's columns: {line}");
        let n = |name: &str| -> usize { f[col(name)].parse().unwrap_or(0) };
        let what = format!("{} {} {}", f[0], f[2], f[3]);
        assert!(
            seen.insert((f[0].to_owned(), f[2].to_owned(), f[3].to_owned())),
            "{what}: one row only"
        );
        let judged = n("ray_queries") - n("ray_undecided");
        check_rate(
            f[col("disagreement_rate")],
            n("ray_leaks") + n("ray_false_blocks"),
            judged,
            &what,
        );
        let judged = n("samples") - n("gt_undecided");
        check_rate(
            f[col("gt_mismatch_rate")],
            n("gt_leaks") + n("gt_false_shadows"),
            judged,
            &what,
        );
        assert!(
            n("landing_samples") <= n("samples"),
            "{what}: landing samples are samples"
        );
        let t: f64 = f[col("time_per_query_ns")].parse().expect("a time");
        assert!(t.is_finite() && t > 0.0, "{what}: a time per query");
    }
    for input in inputs {
        for (m, e) in expected_pairs() {
            assert!(
                seen.contains(&(input.clone(), m.clone(), e.clone())),
                "the row {input} {m} {e} is missing"
            );
        }
    }
}

/// A minimal well-formedness check: every tag closes in order, attributes are
/// quoted, and the document is one `<svg>` element.
fn assert_well_formed_xml(text: &str) {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = text.trim();
    let mut roots = 0;
    while let Some(start) = rest.find('<') {
        let after = &rest[start + 1..];
        let end = after.find('>').expect("every tag ends");
        let tag = &after[..end];
        rest = &after[end + 1..];
        if tag.starts_with('?') || tag.starts_with('!') {
            continue;
        }
        assert_eq!(tag.matches('"').count() % 2, 0, "quoted attributes in <{tag}>");
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(name.trim()), "tags close in order");
            continue;
        }
        let name = tag
            .split_whitespace()
            .next()
            .unwrap_or("")
            .trim_end_matches('/')
            .to_owned();
        if stack.is_empty() {
            roots += 1;
            assert_eq!(name, "svg", "the root is <svg>");
        }
        if !tag.ends_with('/') {
            stack.push(name);
        }
    }
    assert!(stack.is_empty(), "unclosed tags: {stack:?}");
    assert_eq!(roots, 1, "one root element");
}

fn row<'a>(rows: &'a [ChartRow], input: &str, m: StabilityMethod, f: f64) -> &'a ChartRow {
    rows.iter()
        .find(|r| r.input == input && r.method == m && r.eps_fraction == f)
        .unwrap_or_else(|| panic!("a row for {input} {} {f:e}", m.name()))
}

#[test]
fn a_quick_chart_has_every_row_and_shows_the_trade_off() {
    let rows = quick_rows();
    let inputs: BTreeSet<String> = rows.iter().map(|r| r.input.clone()).collect();
    assert!(inputs.contains("generated") && inputs.contains("real"), "pooled rows");
    let csv = chart_csv(&rows);
    check_csv(&csv, &inputs);
    print!("{}", epsvis::chart_table(&rows));

    let naive = row(&rows, "generated", StabilityMethod::Naive, 0.0);
    let d = naive.disagreement.expect("naive is judged");
    assert!(
        d.mismatches() > 0,
        "naive f64 never disagrees with the oracle on degenerate scenes"
    );
    for &f in CHART_EPS_FRACTIONS.iter().filter(|f| **f >= 1e-8) {
        let r = row(&rows, "generated", StabilityMethod::EpsFiltered, f);
        let d = r.disagreement.expect("the engine is judged");
        assert_eq!(
            d.mismatches(),
            0,
            "the production engine disagrees with the oracle at eps {f:e}"
        );
        assert!(d.queries > 100, "enough ray queries");
    }
    // The reference agrees with itself, and the oracle at a large ε is judged too.
    assert_eq!(
        row(&rows, "real", StabilityMethod::Exact, 0.0)
            .ground_truth
            .mismatches(),
        0
    );
    assert!(row(&rows, "real", StabilityMethod::Exact, 1e-2).ground_truth.queries > 0);

    let svg = chart_svg(&rows, "quick chart").expect("the chart draws");
    assert_well_formed_xml(&svg);
    for m in StabilityMethod::ALL {
        assert!(svg.contains(m.name()), "the legend names {}", m.name());
    }

    // Same inputs, same counts (times aside).
    let again = quick_rows();
    let counts = |rs: &[ChartRow]| -> Vec<String> {
        rs.iter()
            .map(|r| {
                format!(
                    "{} {:?} {} {:?} {:?}",
                    r.input, r.method, r.eps_fraction, r.disagreement, r.ground_truth
                )
            })
            .collect()
    };
    assert_eq!(counts(&rows), counts(&again), "the counts do not depend on the run");
}

#[test]
fn a_missing_corpus_is_a_one_line_error() {
    let dir = std::env::temp_dir().join("epsvis-chart-no-corpus");
    let out = Command::new(env!("CARGO_BIN_EXE_epsvis"))
        .args(["chart", "--quick", "--corpus"])
        .arg(&dir)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    assert!(err.contains("cannot read"), "{err}");
}
