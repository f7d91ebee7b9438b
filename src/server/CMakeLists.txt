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
cogil_module(server SOURCES dashboard.cpp ${page_cpp} DEPS cogil::executive cogil::perception)
target_link_libraries(cogil_server PRIVATE PkgConfig::HTTPLIB)
cogil_test(server_test SOURCES test/dashboard_test.cpp DEPS cogil::server PkgConfig::HTTPLIB)
add_dependencies(server_test cogil)
