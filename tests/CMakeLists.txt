find_package(GTest REQUIRED)
include(GoogleTest)

add_library(mintime_test_support INTERFACE)
target_include_directories(mintime_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# mintime_test(<name> LABEL <label> SOURCES ... LIBS ...): one GoogleTest binary, its tests
# registered individually with CTest and labelled.
function(mintime_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} mintime_test_support GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY MINTIME_TEST_BINARIES ${name})
endfunction()

file(GLOB core_tests CONFIGURE_DEPENDS core/test_*.cpp)
mintime_test(test_core LABEL unit SOURCES ${core_tests} LIBS mintime::core)
file(GLOB ode_tests CONFIGURE_DEPENDS ode/test_*.cpp)
mintime_test(test_ode LABEL unit SOURCES ${ode_tests} LIBS mintime::ode Boost::boost)
file(GLOB bvp_tests CONFIGURE_DEPENDS bvp/test_*.cpp)
mintime_test(test_bvp LABEL unit SOURCES ${bvp_tests} LIBS mintime::bvp)
# The block LU is private to the solver: its test sees src/.
target_include_directories(test_bvp PRIVATE ${PROJECT_SOURCE_DIR}/src)
mintime_test(test_indirect LABEL unit
             SOURCES indirect/test_time_energy_solver.cpp indirect/test_pmp_jacobian.cpp
                     indirect/test_solution_samples.cpp indirect/test_small_moves.cpp
                     indirect/test_path_energy.cpp
             LIBS mintime::indirect mintime::models)
# The continuations' secant guess is private to the solver: its test sees src/.
target_include_directories(test_indirect PRIVATE ${PROJECT_SOURCE_DIR}/src)
mintime_test(test_indirect_pedro LABEL slow SOURCES indirect/test_pedro_arm_indirect.cpp
             LIBS mintime::indirect mintime::models)
mintime_test(test_continuation_start LABEL unit
             SOURCES indirect/test_continuation_start.cpp indirect/test_weight_continuation.cpp
                     indirect/test_fixed_time_start.cpp
             LIBS mintime::indirect mintime::models)
# The continuation steps' node budget is private to the solver: its test sees src/.
target_include_directories(test_continuation_start PRIVATE ${PROJECT_SOURCE_DIR}/src)
mintime_test(test_continuation_start_slow LABEL slow
             SOURCES indirect/slow/test_puma_continuation.cpp LIBS mintime::indirect mintime::models)
file(GLOB models_tests CONFIGURE_DEPENDS models/test_*.cpp)
mintime_test(test_models LABEL unit SOURCES ${models_tests} LIBS mintime::models mintime::ode)
file(GLOB ocp_tests CONFIGURE_DEPENDS ocp/test_*.cpp)
mintime_test(test_ocp LABEL unit SOURCES ${ocp_tests} LIBS mintime::ocp mintime::models mintime::ode)
file(GLOB control_tests CONFIGURE_DEPENDS control/test_*.cpp)
mintime_test(test_control LABEL unit SOURCES ${control_tests} LIBS mintime::control NLopt::nlopt)
mintime_test(test_control_slow LABEL slow SOURCES control/slow/test_nmtf_robustness_full.cpp
             LIBS mintime::control)
file(GLOB io_tests CONFIGURE_DEPENDS io/test_*.cpp)
mintime_test(test_io LABEL unit SOURCES ${io_tests} LIBS mintime::io nlohmann_json::nlohmann_json)
file(GLOB solve_tests CONFIGURE_DEPENDS solve/test_*.cpp)
mintime_test(test_solve LABEL unit SOURCES ${solve_tests}
             LIBS mintime::solve nlohmann_json::nlohmann_json)
target_compile_definitions(test_solve PRIVATE MINTIME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
file(GLOB reproduce_tests CONFIGURE_DEPENDS reproduce/test_*.cpp)
mintime_test(test_reproduce LABEL paper SOURCES ${reproduce_tests} LIBS mintime::reproduce)

# The command-line tool, end to end (label "cli").
if(MINTIME_BUILD_APPS)
  set(cli $<TARGET_FILE:mintime>)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/cli_fanni)
  find_program(MINTIME_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT MINTIME_TEST_PYTHON)
    find_program(MINTIME_TEST_PYTHON NAMES python3 REQUIRED)
  endif()
  # The CLI's own helpers, compiled from its sources.
  mintime_test(test_cli_support LABEL unit
               SOURCES cli/test_huge_page_heap.cpp ${PROJECT_SOURCE_DIR}/apps/mintime/huge_page_heap.cpp
               LIBS)
  target_include_directories(test_cli_support PRIVATE ${PROJECT_SOURCE_DIR}/apps/mintime)
  add_test(NAME cli.version COMMAND ${cli} --version)
  set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "mintime ${PROJECT_VERSION}")
  # A misspelt command is named, and exits 2 (a bad command line).
  add_test(NAME cli.unknown_command COMMAND ${cli} solv problem.yaml)
  set_tests_properties(cli.unknown_command PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
                       "unknown command 'solv' \\(expected a command, reproduce or solve")
  # reproduce --json inside its output directory, whose files are the reproduction's: refused
  # before anything runs or is written.
  add_test(NAME cli.reproduce_json_in_results
           COMMAND ${cli} reproduce kim-shin --out ${CMAKE_CURRENT_BINARY_DIR}/cli_json_in_results
                   --json ${CMAKE_CURRENT_BINARY_DIR}/cli_json_in_results/records.txt -q)
  set_tests_properties(cli.reproduce_json_in_results PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "inside the output directory")
  add_test(NAME cli.unknown_leading_option COMMAND ${cli} --bogus solve problem.yaml)
  set_tests_properties(cli.unknown_leading_option PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
                       "unknown option '--bogus'")
  # An empty path option would silently mean "not given": a bad command line.
  add_test(NAME cli.empty_json_path
           COMMAND ${cli} solve ${PROJECT_SOURCE_DIR}/examples/problems/double_integrator.yaml
                   --json "" -q)
  set_tests_properties(cli.empty_json_path PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "--json: expected a path, got an empty one")
  add_test(NAME cli.unknown_command_exit
           COMMAND sh -c "\"$0\" solv problem.yaml 2>/dev/null; test $? -eq 2" ${cli})
  set_tests_properties(cli.unknown_command_exit PROPERTIES LABELS cli)
  add_test(NAME cli.reproduce_fanni
           COMMAND ${cli} reproduce fanni --out ${out} --json ${out}.json)
  add_test(NAME cli.reproduce_fanni_files
           COMMAND ${MINTIME_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_reproduction.py
                   ${out}.json ${out} 12)
  set_tests_properties(cli.reproduce_fanni_files PROPERTIES DEPENDS cli.reproduce_fanni)
  set_tests_properties(cli.reproduce_fanni cli.reproduce_fanni_files PROPERTIES
                       LABELS cli RESOURCE_LOCK cli_fanni)
  set(out_pedro ${CMAKE_CURRENT_BINARY_DIR}/cli_pedro)
  add_test(NAME cli.reproduce_pedro
           COMMAND ${cli} reproduce pedro -q --out ${out_pedro} --json ${out_pedro}.json)
  add_test(NAME cli.reproduce_pedro_files
           COMMAND ${MINTIME_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_reproduction.py
                   ${out_pedro}.json ${out_pedro} 5)
  set_tests_properties(cli.reproduce_pedro_files PROPERTIES DEPENDS cli.reproduce_pedro)
  set_tests_properties(cli.reproduce_pedro cli.reproduce_pedro_files PROPERTIES
                       LABELS cli RESOURCE_LOCK cli_pedro)
  set(ks_out ${CMAKE_CURRENT_BINARY_DIR}/cli_kim_shin)
  add_test(NAME cli.reproduce_kim_shin
           COMMAND ${cli} reproduce kim-shin --out ${ks_out} --json ${ks_out}.json)
  add_test(NAME cli.reproduce_kim_shin_files
           COMMAND ${MINTIME_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_reproduction.py
                   ${ks_out}.json ${ks_out} 8 any)
  set_tests_properties(cli.reproduce_kim_shin_files PROPERTIES DEPENDS cli.reproduce_kim_shin)
  set_tests_properties(cli.reproduce_kim_shin cli.reproduce_kim_shin_files PROPERTIES
                       LABELS cli RESOURCE_LOCK cli_kim_shin)
  # Exit codes: 2 for a command line that does not parse, 4 for a file that cannot be written.
  foreach(case "unknown_paper|2|reproduce nosuch"
               "no_subcommand|2|"
               "unknown_option|2|reproduce fanni --bogus"
               "unwritable_json|4|reproduce fanni --no-plots --no-tuning -q --out ${out}_x --json /nonexistent/dir/r.json"
               "solve_missing_file|2|solve /nonexistent/problem.yaml"
               "solve_nan_sample_period|2|solve ${PROJECT_SOURCE_DIR}/examples/problems/double_integrator.yaml --check --sample-period nan"
               "solve_zero_sample_period|2|solve ${PROJECT_SOURCE_DIR}/examples/problems/double_integrator.yaml --check --sample-period 0"
               "solve_hex_sample_period|2|solve ${PROJECT_SOURCE_DIR}/examples/problems/double_integrator.yaml --check --sample-period 0x10"
               "solve_underflow_sample_period|2|solve ${PROJECT_SOURCE_DIR}/examples/problems/double_integrator.yaml --check --sample-period 1e-310"
               "solve_unwritable_out|4|solve ${PROJECT_SOURCE_DIR}/examples/problems/double_integrator.yaml -q --no-plots --out /proc/mintime_no_such_dir")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 code)
    list(GET parts 2 arguments)
    add_test(NAME cli.${name}
             COMMAND sh -c "\"$0\" ${arguments}; test $? -eq ${code}" ${cli})
    set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  endforeach()

  # mintime solve (docs/problem_file.md). The fast examples solve and check themselves.
  set(problems ${PROJECT_SOURCE_DIR}/examples/problems)
  set(check_solve ${MINTIME_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_solve.py)
  # The double integrator's file asks for samples (output.sample_period), the two-link arm's
  # run on the command line.
  set(solve_options_two_link_torque --sample-period 0.002)
  foreach(example double_integrator two_link_torque harmonic_oscillator)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_solve_${example})
    add_test(NAME cli.solve_${example}
             COMMAND ${cli} solve ${problems}/${example}.yaml --out ${dir} --json ${dir}.json
                     ${solve_options_${example}})
    add_test(NAME cli.solve_${example}_files COMMAND ${check_solve} success ${dir}.json ${dir} 5)
    set_tests_properties(cli.solve_${example}_files PROPERTIES DEPENDS cli.solve_${example})
    set_tests_properties(cli.solve_${example} cli.solve_${example}_files PROPERTIES
                         LABELS cli RESOURCE_LOCK cli_solve_${example})
  endforeach()
  # Every example problem is valid (--check: parse and build only); paper 001's takes about a
  # minute to solve, so its full run is labelled slow.
  file(GLOB example_problems CONFIGURE_DEPENDS ${problems}/*.yaml)
  foreach(path ${example_problems})
    get_filename_component(example ${path} NAME_WE)
    add_test(NAME cli.solve_check_${example} COMMAND ${cli} solve ${path} --check)
    set_tests_properties(cli.solve_check_${example} PROPERTIES LABELS cli)
  endforeach()
  # Minimum energy in a given time (no continuation figure): with a free end velocity; and a
  # motion unstable open-loop, whose final state from the start exceeds its limit while the
  # piecewise integration meets it (a success with a warning).
  set(solve_output_inverted_pendulum_energy
      "exceeded: unstable open-loop.*warning: the motion is unstable open-loop")
  foreach(example two_link_minimum_energy inverted_pendulum_energy)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_solve_${example})
    add_test(NAME cli.solve_${example}
             COMMAND ${cli} solve ${problems}/${example}.yaml --out ${dir} --json ${dir}.json)
    add_test(NAME cli.solve_${example}_files COMMAND ${check_solve} success ${dir}.json ${dir} 4)
    if(solve_output_${example})
      set_tests_properties(cli.solve_${example} PROPERTIES PASS_REGULAR_EXPRESSION
                           "${solve_output_${example}}")
    endif()
    set_tests_properties(cli.solve_${example}_files PROPERTIES DEPENDS cli.solve_${example})
    set_tests_properties(cli.solve_${example} cli.solve_${example}_files PROPERTIES
                         LABELS cli RESOURCE_LOCK cli_solve_${example})
  endforeach()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_solve_pedro)
  add_test(NAME cli.solve_pedro
           COMMAND ${cli} solve ${problems}/pedro.yaml -q --no-plots --out ${dir} --json ${dir}.json)
  add_test(NAME cli.solve_pedro_files COMMAND ${check_solve} success ${dir}.json ${dir} 0)
  set_tests_properties(cli.solve_pedro_files PROPERTIES DEPENDS cli.solve_pedro)
  set_tests_properties(cli.solve_pedro cli.solve_pedro_files PROPERTIES
                       LABELS slow RESOURCE_LOCK cli_solve_pedro)
  # Target equal to start: exit 0, T = 0, nothing solved, no trajectory.
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_solve_trivial)
  add_test(NAME cli.solve_trivial
           COMMAND ${cli} solve ${CMAKE_CURRENT_SOURCE_DIR}/cli/problems/trivial.yaml
                   --out ${dir} --json ${dir}.json)
  add_test(NAME cli.solve_trivial_files COMMAND ${check_solve} trivial ${dir}.json ${dir})
  # A continuation that runs out of steps: exit 10 + max_iterations, an earlier run's results removed,
  # only a summary saying it failed.
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_solve_stalls)
  add_test(NAME cli.solve_stalls
           COMMAND sh -c "mkdir -p \"$1\" && echo stale > \"$1/trajectory.csv\" && \"$0\" solve \"$2\" -q --out \"$1\" --json \"$1.json\"; test $? -eq 11"
                   ${cli} ${dir} ${CMAKE_CURRENT_SOURCE_DIR}/cli/problems/stalls.yaml)
  add_test(NAME cli.solve_stalls_files COMMAND ${check_solve} failure ${dir}.json ${dir})
  foreach(name trivial stalls)
    set_tests_properties(cli.solve_${name}_files PROPERTIES DEPENDS cli.solve_${name})
    set_tests_properties(cli.solve_${name} cli.solve_${name}_files PROPERTIES
                         LABELS cli RESOURCE_LOCK cli_solve_${name})
  endforeach()
  # Invalid problem files: exit 1, file:line:column: field: expected ..., nothing written.
  foreach(case "unknown_key|unknown_key.yaml:6:[0-9]+: solver.max_node: expected"
               "min_ge_max|min_ge_max.yaml:3:[0-9]+: bounds.upper.1.: expected lower < upper"
               "nan|nan.yaml:4:[0-9]+: target.q.1.: expected a finite number"
               "tolerance|tolerance.yaml:6:[0-9]+: solver.tolerance: expected"
               "wrong_size|wrong_size.yaml:4:[0-9]+: target.q: expected 2 values"
               "negative_mass|negative_mass.yaml:4:[0-9]+: model.dh.links.0..mass: expected"
               "sample_period|sample_period.yaml:8:[0-9]+: output.sample_period: expected a finite number > 0 .s.")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 pattern)
    add_test(NAME cli.solve_invalid_${name}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_invalid.sh ${cli}
                     ${CMAKE_CURRENT_SOURCE_DIR}/cli/problems/${name}.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/cli_solve_invalid_${name} "${pattern}")
    set_tests_properties(cli.solve_invalid_${name} PROPERTIES LABELS cli)
  endforeach()
endif()

# The exported CMake package: install, then find_package(mintime) from another project.
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_install.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS slow)
