pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# Dear ImGui panels: read snapshots, send commands; no processing.
add_module(ui
  SOURCES
    src/operator_panel.cpp
    src/panel_cameras.cpp
    src/panel_devices.cpp
    src/panel_present.cpp
    src/panel_session.cpp
  PRIVATE
    PkgConfig::IMGUI PkgConfig::EPOXY)
