# The dashboard (Fig. 51's GUI): cogil serve, over cpp-httplib (DEPENDENCIES.md: pkg-config only).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# The page is a file of its own (assets/index.html), embedded into the program at build time.
set(page_cpp ${CMAKE_CURRENT_BINARY_DIR}/dashboard_page.cpp)
add_custom_command(OUTPUT ${page_cpp}
                   COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/assets/index.html
                           -DOUTPUT=${page_cpp} -DSYMBOL=dashboard_page
                           -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
                   DEPENDS assets/index.html ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
                   COMMENT "Embedding the dashboard page")
cogil_module(server SOURCES dashboard.cpp limits.cpp ${page_cpp} DEPS cogil::executive cogil::perception)
target_link_libraries(cogil_server PRIVATE PkgConfig::HTTPLIB)
cogil_test(server_test SOURCES test/dashboard_test.cpp DEPS cogil::server PkgConfig::HTTPLIB)
add_dependencies(server_test cogil)
# Hardening (issue 17): bad requests and slow clients; 8 clients x 2000 plans on loopback.
cogil_test(server_limits_test SOURCES test/limits_test.cpp DEPS cogil::server PkgConfig::HTTPLIB)
cogil_test(server_load_test SOURCES test/load_test.cpp DEPS cogil::server PkgConfig::HTTPLIB)
cogil_benchmark(server_load_bench SOURCES bench/load_bench.cpp DEPS cogil::server PkgConfig::HTTPLIB)
if(TARGET server_load_bench)
  target_compile_definitions(server_load_bench PRIVATE COGIL_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()
