//! Differential campaigns (issue 6, items 1–3): every generator family of
//! `epsvis-generators`, as small scenes with a line and a light
//! ([`CampaignFamily`]), against every check ([`CampaignCheck`]: exact signs,
//! ε-predicates and η, ESL certificates, graph invariants, ground truth, metamorphic
//! symmetries, merging as ε grows), deterministic and shardable ([`run_campaign`]);
//! each failure is minimized ([`minimize`]) and written atomically to the corpus
//! ([`write_found`]) as soon as it is found.
//!
//! Compiled with the `harness` feature (it needs the oracle and the generators).

mod campaign_check;
mod campaign_corpus;
mod campaign_family;
mod campaign_judge;
mod campaign_minimize;
mod campaign_run;

pub use campaign_check::{
    CampaignCheck, CheckFailure, CheckOutcome, MAX_ESL_EDGES, MAX_EXACT_SIGNS, MAX_TRUTH_FACES, MAX_TRUTH_SAMPLES,
    MERGE_FACTORS, MERGE_MAX_REL, PLANTED_MIN_FACES, TRUTH_SAMPLES, case_scene,
};
pub use campaign_corpus::{
    CHECK_PREFIX, FoundCase, corpus_header, fnv1a, found_text, raw_scene, read_found, write_atomic, write_found,
};
pub use campaign_family::{CampaignCase, CampaignFamily, DESC_EPS_REL, LIGHT_ABOVE};
pub use campaign_judge::{
    Agreement, ArcIds, NodeIds, ambiguous, arc_id, arc_ids, esl_certified, map_light_exact, map_scene_exact,
    metamorphic_symmetries, near_feature, node_id, node_ids, oracle_line, oracle_mesh, same_graph_ids, scene_desc,
    scene_line_agreement,
};
pub use campaign_minimize::{MAX_MINIMIZE_STEPS, SNAP_BITS, drop_unreferenced, minimize, significant_bits, snap_bits};
pub use campaign_run::{
    CampaignFailure, CampaignOptions, CampaignProgress, CampaignSummary, CaseResult, PairCounts, campaign_case,
    campaign_table, case_seed, run_campaign,
};
