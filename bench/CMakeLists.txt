# Google Benchmark programs: closed-loop simulation and gain tuning of paper 003's flexible arm
# (bench_closed_loop), the whole paper 003 reproduction (bench_reproduce), dynamics derivatives
# (bench_dynamics), the collocation solver (bench_bvp), paper 001's continuation (bench_indirect)
# and paper 002's NMTF controller on the PUMA 600 (bench_nmtf).
find_package(benchmark REQUIRED)

function(mintime_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endfunction()

mintime_benchmark(bench_closed_loop mintime::control)
mintime_benchmark(bench_reproduce mintime::reproduce)
mintime_benchmark(bench_dynamics mintime::models)
mintime_benchmark(bench_bvp mintime::bvp)
mintime_benchmark(bench_indirect mintime::indirect mintime::models)
mintime_benchmark(bench_nmtf mintime::control)
