pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
speechface_test(render_tests
  SOURCES test_face.cpp test_fap_file.cpp test_render.cpp
  LIBS speechface::render PkgConfig::EPOXY)
