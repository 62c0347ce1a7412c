find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

add_module(vision
  SOURCES
    src/face_kinematics.cpp
    src/face_reconstruction.cpp
    src/head_pose.cpp
    src/image_convert.cpp
    src/lip_parameters.cpp
    src/live_face_tracker.cpp
    src/marker_init.cpp
    src/marker_set.cpp
    src/marker_snap.cpp
    src/marker_suggestion.cpp
    src/marker_tracker.cpp
    src/stereo_calibration.cpp
    src/stereo_geometry.cpp
    src/take_tracking.cpp
    src/virtual_camera.cpp
    src/virtual_chessboard.cpp
    src/virtual_rig.cpp
  PUBLIC
    speechface::capture
  PRIVATE
    ${OpenCV_LIBS})
target_include_directories(speechface_vision SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
