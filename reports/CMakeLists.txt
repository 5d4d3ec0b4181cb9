pdr_library(reports DEPS pdr::stats nlohmann_json::nlohmann_json)

# The paper's Tables III and IV (data/paper_tables.json, facts with their source) are compiled
# into the binary so that tables.md can put them beside ours wherever pdrbench runs.
set(paper_json "${CMAKE_CURRENT_SOURCE_DIR}/data/paper_tables.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${paper_json}")
file(READ "${paper_json}" PDR_PAPER_TABLES_JSON)
configure_file(paper_tables_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/paper_tables_data.cpp" @ONLY)
target_sources(pdr_reports PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/paper_tables_data.cpp")

# Git revision for the provenance of results.json, as of configure time.
find_package(Git QUIET)
set(PDR_GIT_REVISION "")
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE PDR_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS "PDR_GIT_REVISION=\"${PDR_GIT_REVISION}\"")
