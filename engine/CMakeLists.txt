# Pure numerics: no files, no YAML, no JSON.
pdr_library(engine DEPS Eigen3::Eigen)
# x-io's Gait-Tracking is reproduced bit for bit (docs/methods/xio-gait-tracking.md s1): no fused
# multiply-add may be formed in its two stages, whatever -march a build uses.
set_source_files_properties(fusion_ahrs.cpp xio_gait_tracking.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
