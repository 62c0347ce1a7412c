pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)

# render knows nothing of the other modules: it takes FAPs.
add_module(render
  SOURCES
    src/antialiasing.cpp
    src/default_face.cpp
    src/face_mesh.cpp
    src/face_renderer.cpp
    src/fap_deformer.cpp
    src/fap_file.cpp
    src/gl_program.cpp
    src/lip_faps.cpp
    src/marker_faps.cpp
    src/mpeg4.cpp
    src/offscreen.cpp
    src/scene_framebuffer.cpp
    src/window_region.cpp
  PUBLIC
    glm::glm
  PRIVATE
    PkgConfig::GLFW PkgConfig::EPOXY PkgConfig::ASSIMP PkgConfig::STB)
