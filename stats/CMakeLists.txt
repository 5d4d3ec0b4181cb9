# Pure statistics on Boost.Math distributions: no files, no YAML, no JSON.
pdr_library(stats DEPS Boost::boost)
