file(GLOB EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(coniectura_eval ${EVAL_SOURCES})
find_package(TinyGLTF REQUIRED)  # glTF 2.0 assets (Debian's libtinygltf-dev)
target_link_libraries(coniectura_eval PUBLIC coniectura_lang coniectura_geom coniectura_base
    PRIVATE tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
