# Pure numerics: no files, no YAML, no JSON.
pdr_library(engine DEPS Eigen3::Eigen)
# x-io's Gait-Tracking is reproduced bit for bit (docs/methods/xio-gait-tracking.md s1): no fused
# multiply-add may be formed in its two stages, whatever -march a build uses.
# gaitmap's nominal integration is evaluated as gaitmap writes it (no FMA either).
set_source_files_properties(ins/fusion_ahrs.cpp filters/xio_gait_tracking.cpp algorithms/gaitmap.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
