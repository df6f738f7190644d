# One static library per module of DESIGN.md: mintime_<name>, aliased mintime::<name>, built from
# src/<name>/*.cpp with include/ as its public interface and src/ for private headers.
function(mintime_module name)
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
  add_library(mintime_${name} ${sources})
  add_library(mintime::${name} ALIAS mintime_${name})
  set_target_properties(mintime_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(mintime_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(mintime_${name} PRIVATE -Wall -Wextra -Wpedantic
    $<$<BOOL:${MINTIME_WARNINGS_AS_ERRORS}>:-Werror>)
  set_property(GLOBAL APPEND PROPERTY MINTIME_MODULES mintime_${name})
endfunction()
