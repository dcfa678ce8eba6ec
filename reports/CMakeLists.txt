# reports: HTML report, table reader, SVG plots (sees results, never rules).
file(GLOB REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(coniectura_reports ${REPORTS_SOURCES})
target_link_libraries(coniectura_reports PUBLIC coniectura_sampler coniectura_base
    nlohmann_json::nlohmann_json)

# The hypothesis browser's script, embedded from its .js file (reconfigures
# when it changes).
set(BROWSER_JS ${CMAKE_CURRENT_SOURCE_DIR}/browser_assets/hypothesis_browser.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BROWSER_JS})
file(READ ${BROWSER_JS} BROWSER_JS_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/browser_script.cpp
     CONTENT "// Generated from reports/browser_assets/hypothesis_browser.js by CMake.\n#include \"reports/browser_section.h\"\n#pragma GCC diagnostic ignored \"-Woverlength-strings\"\nnamespace coniectura::reports::detail {\nconst char *const kBrowserScript = R\"coniectura_js(@BROWSER_JS_TEXT@)coniectura_js\";\n}\n"
     @ONLY)
target_sources(coniectura_reports PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/browser_script.cpp)
