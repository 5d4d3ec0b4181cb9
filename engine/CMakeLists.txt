# Pure numerics: no files, no YAML, no JSON.
pdr_library(engine DEPS Eigen3::Eigen)
