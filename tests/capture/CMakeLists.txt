speechface_test(capture_tests
  SOURCES test_csv.cpp test_device_clock.cpp test_line_file.cpp test_ring.cpp test_take.cpp
  LIBS speechface::capture)

# Devices through the whole session (links the application library).
speechface_test(capture_device_tests SERIAL
  SOURCES test_devices.cpp
  LIBS speechface_app)
add_dependencies(capture_device_tests speechface)
