//! The integration tests, one binary; each module is named for the
//! behaviour it checks.

mod blocking_vs_parry;
mod cli_capacity;
mod cli_design;
mod cli_fit;
mod cli_observe;
mod cli_run;
mod cli_wind;
mod common;
mod crossings;
mod engine_invariants;
mod entry_policies;
mod flow_vs_theory;
mod golden_keihin;
mod layers;
mod meetings;
mod nomoto_dynamics;
mod observe_ais;
mod observe_closed_loop;
mod one_way;
mod output_safety;
mod rejected_input;
mod replay_browser;
mod scenario_reference;
mod scenario_resolve;
mod sections_and_bottleneck;
mod stalls;
mod strip_properties;
mod sweep_shards;
mod sweep_status;
mod two_way;
mod waits_and_queues;
mod waterways;
mod wind_in_runs;
