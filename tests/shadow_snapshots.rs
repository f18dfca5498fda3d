//! Snapshots of the sharp-shadow graph of every corpus scene of up to a few thousand
//! faces, with its light (`cargo insta review` to accept a change), checked against
//! the graph invariants, and the same bytes for one and two threads.

mod common;

use common::shadow::{corpus_shadow_scenes, run};
use epsvis::{assert_well_formed, check_graph, readable, to_json};

/// The largest scene snapshotted; the real scenes above it are exercised by the
/// release benchmark instead.
const MAX_SNAPSHOT_FACES: usize = 3000;

#[test]
fn graphs_of_the_corpus() {
    let scenes = corpus_shadow_scenes(MAX_SNAPSHOT_FACES);
    assert!(scenes.len() >= 6);
    for s in &scenes {
        let eps = s.scene.default_eps();
        let r = run(&s.scene, s.light, eps);
        assert_well_formed(&s.scene, &r.graph);
        println!(
            "{:32} nodes {:4} arcs {:4} refused {}",
            s.name,
            r.graph.nodes.len(),
            r.graph.arcs.len(),
            r.constraints_refused()
        );
        let name = s.name.replace('/', "__");
        insta::assert_snapshot!(name, readable(&r.graph));
    }
}

#[test]
fn same_output_for_one_and_two_threads() {
    for s in corpus_shadow_scenes(MAX_SNAPSHOT_FACES) {
        let eps = s.scene.default_eps();
        let json = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a thread pool");
            pool.install(|| {
                let r = run(&s.scene, s.light, eps);
                assert!(check_graph(&s.scene, &r.graph).is_empty(), "{}", s.name);
                let mut mesh = Vec::new();
                epsvis::write_obj(&mut mesh, &r.meshes, &r.shades).expect("in memory");
                (to_json(&r.graph).to_string(), mesh)
            })
        };
        assert!(json(1) == json(2), "{}: the output depends on the thread count", s.name);
    }
}
