# Google Benchmark binaries; figures go to bench/README.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE coniectura_studies benchmark::benchmark)
endforeach()
# The start-up benchmark runs the command itself.
add_dependencies(startup_bench coniectura)
target_compile_definitions(startup_bench PRIVATE CONIECTURA_BIN="$<TARGET_FILE:coniectura>")
