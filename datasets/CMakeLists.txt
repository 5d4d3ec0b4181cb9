pdr_library(datasets DEPS pdr::engine)
