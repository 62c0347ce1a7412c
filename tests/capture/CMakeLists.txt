speechface_test(capture_tests
  SOURCES test_csv.cpp
  LIBS speechface::capture)
