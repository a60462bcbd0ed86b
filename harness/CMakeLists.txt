# The harness library: one folder per module under src/, public headers in include/shadelab/.
file(GLOB_RECURSE SHADELAB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(shadelab_core STATIC ${SHADELAB_SOURCES})
target_include_directories(shadelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(shadelab_core PRIVATE -Wall -Wextra)
target_compile_definitions(shadelab_core PUBLIC GL_GLEXT_PROTOTYPES
  SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHADELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(shadelab_core PUBLIC glm::glm OpenImageIO::OpenImageIO fmt::fmt
  nlohmann_json::nlohmann_json PkgConfig::TOMLPP PkgConfig::OSMESA Threads::Threads)
target_link_libraries(shadelab_core PRIVATE hwy::hwy)

# Zip writing for `shadelab gradescope` (libzip-dev).
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
file(GLOB SHADELAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(shadelab ${SHADELAB_CLI_SOURCES})
target_link_libraries(shadelab PRIVATE shadelab_core CLI11::CLI11 PkgConfig::LIBZIP)
target_compile_options(shadelab PRIVATE -Wall -Wextra)
