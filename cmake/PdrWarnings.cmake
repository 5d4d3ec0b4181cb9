# Warnings and sanitizers applied to every pdrbench target through one interface target.
add_library(pdr_options INTERFACE)
add_library(pdr::options ALIAS pdr_options)
target_compile_options(pdr_options INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion)
if(PDR_SANITIZE)
  target_compile_options(pdr_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(pdr_options INTERFACE -fsanitize=address,undefined)
endif()

# pdr_library(NAME folder DEPS ...): one library target per top-level folder, sources globbed
# so that adding a unit is adding a file.
function(pdr_library name)
  cmake_parse_arguments(ARG "" "" "DEPS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  foreach(sub ${ARG_EXCLUDE})  # a subfolder that is a target of its own
    list(FILTER srcs EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${sub}/")
  endforeach()
  if(srcs)
    add_library(pdr_${name} STATIC ${srcs})
    target_include_directories(pdr_${name} PUBLIC "${PROJECT_SOURCE_DIR}")
    target_link_libraries(pdr_${name} PUBLIC ${ARG_DEPS} PRIVATE pdr::options)
  else()  # a folder with headers only (or not yet any unit)
    add_library(pdr_${name} INTERFACE)
    target_include_directories(pdr_${name} INTERFACE "${PROJECT_SOURCE_DIR}")
    target_link_libraries(pdr_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(pdr::${name} ALIAS pdr_${name})
endfunction()
