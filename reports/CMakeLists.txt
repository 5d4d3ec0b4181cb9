pdr_library(reports DEPS pdr::stats nlohmann_json::nlohmann_json)
