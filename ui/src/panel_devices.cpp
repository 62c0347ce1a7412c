// The Devices tab: the devices in use with their counters and controls, the
// choice of two cameras, a microphone and the frame rate, start and stop, and
// what else this machine has.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "panels.h"

namespace speechface::ui::detail {
namespace {

const ImVec4 kOk{0.4f, 0.9f, 0.4f, 1}, kBad{1.0f, 0.4f, 0.3f, 1};

// Exposure and gain of camera `camera` over the ranges the camera states,
// sent when the operator lets go of a slider.
void camera_controls(const DeviceLine& d, int camera, std::vector<PanelCommand>& out) {
  const bool has_exposure = d.exposure_us >= 0 && d.exposure_max_us > d.exposure_min_us;
  const bool has_gain = d.gain >= 0 && d.gain_max > d.gain_min;
  if (camera < 0 || camera > 1 || (!has_exposure && !has_gain)) return;
  static float exposure[2], gain[2];
  static bool held[2][2];  // a slider in the operator's hand keeps its own value
  ImGui::PushID(camera);
  if (has_exposure) {
    if (!held[camera][0]) exposure[camera] = static_cast<float>(d.exposure_us);
    ImGui::SetNextItemWidth(220);
    ImGui::SliderFloat("exposure us", &exposure[camera],
                       static_cast<float>(std::max(1.0, d.exposure_min_us)),
                       static_cast<float>(d.exposure_max_us), "%.0f", ImGuiSliderFlags_Logarithmic);
    held[camera][0] = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit())
      out.push_back(SetExposureGain{camera, exposure[camera], -1});
  }
  if (has_gain) {
    if (!held[camera][1]) gain[camera] = static_cast<float>(d.gain);
    const std::string label = "gain " + d.gain_unit;
    ImGui::SetNextItemWidth(220);
    ImGui::SliderFloat(label.c_str(), &gain[camera], static_cast<float>(d.gain_min),
                       static_cast<float>(d.gain_max), d.gain_unit == "dB" ? "%.1f" : "%.0f");
    held[camera][1] = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit())
      out.push_back(SetExposureGain{camera, -1, gain[camera]});
  }
  if (!d.control_message.empty()) ImGui::TextColored(kBad, "   %s", d.control_message.c_str());
  ImGui::PopID();
}

}  // namespace

void level_meter(const PanelSnapshot& s, float width) {
  const float level = static_cast<float>(std::clamp((s.audio_level_db + 60.0) / 60.0, 0.0, 1.0));
  char label[32];
  std::snprintf(label, sizeof label, "%.0f dBFS", s.audio_level_db);
  ImGui::ProgressBar(level, {width, 0}, label);
}

namespace {

void device_row(const DeviceLine& d, bool camera) {
  ImGui::TextColored(d.running ? kOk : kBad, "%s %s", d.running ? "[on] " : "[off]", d.id.c_str());
  if (camera) {
    ImGui::Text("   %.1f fps   %llu frames   %llu incomplete   %llu dropped", d.fps,
                static_cast<unsigned long long>(d.frames),
                static_cast<unsigned long long>(d.incomplete),
                static_cast<unsigned long long>(d.dropped));
    if (d.missing_packets || d.resent) {
      ImGui::Text("   packets: %llu missing, %llu resent",
                  static_cast<unsigned long long>(d.missing_packets),
                  static_cast<unsigned long long>(d.resent));
    }
  } else {
    ImGui::Text("   %llu samples   %llu xruns", static_cast<unsigned long long>(d.frames),
                static_cast<unsigned long long>(d.dropped));
  }
  if (!d.error.empty()) ImGui::TextColored(kBad, "   %s", d.error.c_str());
}

// The devices in use, with their counters, controls and the audio level.
void devices_in_use(const PanelSnapshot& s, std::vector<PanelCommand>& out) {
  if (!s.devices_running) {
    ImGui::TextColored(kBad, "%s", s.devices_changing ? "Devices changing..." : "Devices stopped");
    return;
  }
  ImGui::Text("Cameras");
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    device_row(s.cameras[i], true);
    camera_controls(s.cameras[i], static_cast<int>(i), out);
  }
  ImGui::Spacing();
  ImGui::Text("Microphone");
  device_row(s.microphone, false);
  level_meter(s, -1);
  ImGui::Text("audio clock drift %.1f ppm", s.drift_ppm);
}

// One spec field: typed, or picked from the devices found on this machine.
void spec_field(const char* label, char* buf, size_t size,
                const std::vector<FoundDeviceLine>& found, bool allow_none) {
  ImGui::PushID(label);
  ImGui::SetNextItemWidth(210);
  ImGui::InputText("##spec", buf, size);
  ImGui::SameLine();
  if (ImGui::BeginCombo("##found", nullptr, ImGuiComboFlags_NoPreview)) {
    if (allow_none && ImGui::Selectable("(none)")) buf[0] = 0;
    for (const auto& d : found) {
      if (ImGui::Selectable(d.spec.c_str())) std::snprintf(buf, size, "%s", d.spec.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.description.c_str());
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::TextUnformatted(label);
  ImGui::PopID();
}

// Two cameras, a microphone and the frame rate; start and stop.
void device_choice(const PanelSnapshot& s, DeviceForm& form, Controls& controls,
                   std::vector<PanelCommand>& out) {
  // Refilled from the devices in use whenever they change (a switch, or at start).
  if (form.filled_from_cameras != s.camera_specs ||
      form.filled_from_microphone != s.microphone_spec || form.filled_from_rate != s.frame_rate) {
    for (size_t c = 0; c < 2; ++c) {
      std::snprintf(form.cameras[c], sizeof form.cameras[c], "%s",
                    c < s.camera_specs.size() ? s.camera_specs[c].c_str() : "");
    }
    std::snprintf(form.microphone, sizeof form.microphone, "%s", s.microphone_spec.c_str());
    form.frame_rate = s.frame_rate;
    form.filled_from_cameras = s.camera_specs;
    form.filled_from_microphone = s.microphone_spec;
    form.filled_from_rate = s.frame_rate;
  }
  ImGui::Text("Choose devices");
  ImGui::BeginDisabled(s.devices_changing);
  spec_field("left camera", form.cameras[0], sizeof form.cameras[0], s.found_cameras, false);
  spec_field("right camera", form.cameras[1], sizeof form.cameras[1], s.found_cameras, true);
  spec_field("microphone", form.microphone, sizeof form.microphone, s.found_microphones, false);
  static const double kRates[] = {25, 30, 50, 60, 100, 120};
  char preview[32];
  std::snprintf(preview, sizeof preview, "%g fps%s", form.frame_rate,
                form.frame_rate == 60 ? " (the paper's)" : "");
  ImGui::SetNextItemWidth(210);
  const bool rates_open = ImGui::BeginCombo("frame rate", preview);
  mark_control(controls, "frame rate");
  if (rates_open) {
    for (const double r : kRates) {
      char item[32];
      std::snprintf(item, sizeof item, "%g fps", r);
      const std::string name = std::string("frame rate/") + item;
      if (r == 60) std::snprintf(item, sizeof item, "%g fps (the paper's)", r);
      if (ImGui::Selectable(item, r == form.frame_rate)) form.frame_rate = r;
      mark_control(controls, name);
    }
    ImGui::EndCombo();
  }
  const bool use = ImGui::Button("Use these devices");
  mark_control(controls, "Use these devices");
  if (use) {
    UseDevices want{{}, form.microphone, form.frame_rate};
    for (const auto& c : form.cameras)
      if (c[0]) want.cameras.emplace_back(c);
    out.push_back(want);
  }
  ImGui::SameLine();
  const char* on_off = s.devices_running ? "Stop devices" : "Start devices";
  if (ImGui::Button(on_off)) out.push_back(SetDevicesRunning{!s.devices_running});
  mark_control(controls, on_off);
  ImGui::EndDisabled();
  if (s.frame_rate != 60) {
    ImGui::TextWrapped(
        "Not the paper's 60 fps: takes are tracked at this rate and resampled to the 1/60 s audio "
        "blocks for training.");
  }
}

// What this machine has, as the specs the fields above and --camera / --mic take.
void found_on_this_machine(const PanelSnapshot& s, std::vector<PanelCommand>& out) {
  ImGui::Text("Found on this machine");
  ImGui::SameLine();
  ImGui::BeginDisabled(s.scanning_devices);
  if (ImGui::SmallButton(s.scanning_devices ? "looking..." : "Rescan"))
    out.push_back(RescanDevices{});
  ImGui::EndDisabled();
  const auto in_use = [&](const std::string& spec) {  // "virtual" runs as "virtual:speaker"
    const auto is = [&](const std::string& id) {
      return id == spec || id.rfind(spec + ":", 0) == 0;
    };
    if (is(s.microphone.id)) return true;
    for (const auto& c : s.cameras)
      if (c.id == spec) return true;
    return false;
  };
  const auto found = [&](const char* title, const std::vector<FoundDeviceLine>& devices) {
    ImGui::TextDisabled("%s", title);
    for (const auto& d : devices) {
      const bool used = s.devices_running && in_use(d.spec);
      ImGui::TextColored(used ? ImVec4{0.5f, 0.9f, 0.5f, 1} : ImVec4{0.85f, 0.85f, 0.85f, 1},
                         "%s %s", used ? "*" : " ", d.spec.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", d.description.c_str());
    }
  };
  found("cameras (--camera)", s.found_cameras);
  found("microphones (--mic)", s.found_microphones);
  ImGui::TextWrapped("* in use. `speechface devices` lists them too.");
}

}  // namespace

void draw_devices(const PanelSnapshot& s, DeviceForm& form, Controls& controls,
                  std::vector<PanelCommand>& out) {
  devices_in_use(s, out);
  ImGui::Separator();
  device_choice(s, form, controls, out);
  ImGui::Separator();
  found_on_this_machine(s, out);
}

}  // namespace speechface::ui::detail
