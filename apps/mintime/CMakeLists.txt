add_executable(mintime main.cpp huge_page_heap.cpp plot_script.cpp reproduce_command.cpp solve_command.cpp)
target_link_libraries(mintime PRIVATE mintime::reproduce mintime::solve CLI11::CLI11)
target_compile_definitions(mintime PRIVATE MINTIME_SCRIPT_DIR="${MINTIME_SCRIPT_DIR}"
                                           MINTIME_VERSION="${PROJECT_VERSION}")
target_compile_options(mintime PRIVATE -Wall -Wextra)
install(TARGETS mintime RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
