# render: Embree scenes, path tracing, thumbnails, contact sheets, frequency maps and
# image I/O. Sees meshes, element keys, labels and frequencies — never the rule language.
find_package(embree 3 REQUIRED)
find_package(OpenImageIO REQUIRED)

# Debian's OpenImageIO target lists /usr/include/opencv4, which does not exist, and
# CMake's generate step then fails: keep only the include directories that exist.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
    if(TARGET ${oiio_target})
        get_target_property(oiio_dirs ${oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
        if(oiio_dirs)
            set(oiio_kept "")
            foreach(dir ${oiio_dirs})
                if(EXISTS "${dir}")
                    list(APPEND oiio_kept "${dir}")
                endif()
            endforeach()
            set_target_properties(${oiio_target} PROPERTIES
                INTERFACE_INCLUDE_DIRECTORIES "${oiio_kept}")
        endif()
    endif()
endforeach()

# The image codec module: OpenImageIO's encoders, readers and text renderer,
# linked into a module of its own and loaded on first use (render/codec.h), so
# that commands that touch no image never map OpenImageIO and its ~260 shared
# libraries. It sees only render's image structs (header-only), nothing else.
add_library(coniectura_codec MODULE codec/oiio_codec.cpp)
target_link_libraries(coniectura_codec PRIVATE coniectura_options glm::glm
    OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
set_target_properties(coniectura_codec PROPERTIES
    OUTPUT_NAME coniectura_codec CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(coniectura_render ${RENDER_SOURCES})
target_link_libraries(coniectura_render
    PUBLIC coniectura_geom coniectura_base TBB::tbb
    PRIVATE embree)
add_dependencies(coniectura_render coniectura_codec)
# Where the loader looks: beside the executable first, then this build's module.
set_source_files_properties(codec.cpp PROPERTIES COMPILE_DEFINITIONS
    "CONIECTURA_CODEC_FILE=\"$<TARGET_FILE_NAME:coniectura_codec>\";CONIECTURA_CODEC_MODULE=\"$<TARGET_FILE:coniectura_codec>\"")
# The kernels are a study's hot loop. -fno-math-errno lets sqrt compile to one
# instruction (no errno branch) and changes no result; -ffast-math would, and
# is never used: images must be reproducible bit for bit.
target_compile_options(coniectura_render PRIVATE -fno-math-errno)
