# The dashboard (Fig. 51's GUI): cogil serve, over cpp-httplib (DEPENDENCIES.md: pkg-config only).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# The page and its 3-D view are files of their own (assets/), embedded into the program at build
# time.
set(embedded "")
foreach(asset index.html:dashboard_page view3d.js:dashboard_view3d)
  string(REPLACE ":" ";" parts ${asset})
  list(GET parts 0 file)
  list(GET parts 1 symbol)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${symbol}.cpp)
  add_custom_command(OUTPUT ${out}
                     COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/assets/${file}
                             -DOUTPUT=${out} -DSYMBOL=${symbol}
                             -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
                     DEPENDS assets/${file} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
                     COMMENT "Embedding the dashboard's ${file}")
  list(APPEND embedded ${out})
endforeach()
# The browser modules of the 3-D view (three.js, urdf-loader), pinned by web/package-lock.json and
# installed into the build folder with npm ci (never into the source tree).
find_program(NPM npm REQUIRED)
set(web ${CMAKE_CURRENT_BINARY_DIR}/web)
file(MAKE_DIRECTORY ${web})
add_custom_command(OUTPUT ${web}/node_modules/.package-lock.json
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/package.json
                           ${CMAKE_CURRENT_SOURCE_DIR}/web/package-lock.json ${web}
                   COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
                   WORKING_DIRECTORY ${web}
                   DEPENDS web/package.json web/package-lock.json
                   COMMENT "Installing three.js and urdf-loader (npm ci)")
add_custom_target(dashboard_modules ALL DEPENDS ${web}/node_modules/.package-lock.json)
cogil_module(server SOURCES dashboard.cpp serve.cpp events.cpp actions.cpp robot_view.cpp
                            web_modules.cpp figures.cpp limits.cpp ${embedded}
             DEPS cogil::execution cogil::teaching cogil::perception)
target_link_libraries(cogil_server PRIVATE PkgConfig::HTTPLIB)
set_source_files_properties(web_modules.cpp PROPERTIES
                            COMPILE_DEFINITIONS COGIL_WEB_MODULES="${web}/node_modules")
add_dependencies(cogil_server dashboard_modules)
cogil_test(server_test SOURCES test/dashboard_test.cpp test/actions_test.cpp
           DEPS cogil::server PkgConfig::HTTPLIB cogil_demo_tools)
add_dependencies(server_test cogil)
# The 3-D view in headless Chromium (about 15 s a test on 2 shared cores).
cogil_test(server_browser_test SOURCES test/view3d_test.cpp DEPS cogil::server LABELS slow)
# Hardening (issue 17): bad requests and slow clients; 8 clients x 2000 plans on loopback.
cogil_test(server_limits_test SOURCES test/limits_test.cpp DEPS cogil::server PkgConfig::HTTPLIB)
cogil_test(server_load_test SOURCES test/load_test.cpp DEPS cogil::server PkgConfig::HTTPLIB)
cogil_benchmark(server_load_bench SOURCES bench/load_bench.cpp DEPS cogil::server PkgConfig::HTTPLIB)
