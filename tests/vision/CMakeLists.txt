find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
add_library(speechface_opencv_reference STATIC opencv_stereo_calib_reference.cpp)
target_include_directories(speechface_opencv_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(speechface_opencv_reference SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(speechface_opencv_reference PRIVATE ${OpenCV_LIBS})

speechface_test(vision_tests
  SOURCES test_calibration.cpp test_marker_suggestion.cpp test_tracking.cpp test_virtual_camera.cpp test_virtual_chessboard.cpp
  LIBS speechface::vision speechface_opencv_reference ${OpenCV_LIBS})
target_include_directories(vision_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
