speechface_test(render_tests
  SOURCES test_face.cpp test_fap_file.cpp test_render.cpp
  LIBS speechface::render)
