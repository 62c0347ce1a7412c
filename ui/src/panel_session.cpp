// The session tabs: recording, calibration, model.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>

#include "panels.h"

namespace speechface::ui::detail {

void draw_recording(const PanelSnapshot& s, std::vector<PanelCommand>& out) {
  static char speaker[64] = "";
  if (speaker[0] == 0 && !s.speaker.empty())
    std::snprintf(speaker, sizeof speaker, "%s", s.speaker.c_str());
  if (ImGui::InputText("speaker", speaker, sizeof speaker, ImGuiInputTextFlags_EnterReturnsTrue)) {
    out.push_back(SetSpeaker{speaker});
  }
  ImGui::Separator();
  // The prompt, large, for the speaker: twice the size, so that each of the
  // font's pixels is a square of four and every stroke is as wide as the next
  // (the app's window samples the font atlas nearest, not blurring it).
  ImGui::TextDisabled("Say:");
  ImGui::PushTextWrapPos(0);
  ImGui::SetWindowFontScale(2.0f);
  ImGui::TextColored({1, 1, 0.7f, 1}, "%s", s.prompt.c_str());
  ImGui::SetWindowFontScale(1.0f);
  ImGui::PopTextWrapPos();
  if (!s.schedule.empty()) {
    ImGui::Text("take %d of %zu (sentence %d, repetition %d)", s.schedule_position + 1,
                s.schedule.size(),
                s.schedule[static_cast<size_t>(std::min<int>(
                               s.schedule_position, static_cast<int>(s.schedule.size()) - 1))]
                        .first +
                    1,
                s.schedule[static_cast<size_t>(std::min<int>(
                               s.schedule_position, static_cast<int>(s.schedule.size()) - 1))]
                    .second);
    ImGui::Text("%d of %zu recorded", s.schedule_recorded, s.schedule.size());
    if (s.prompt_recorded) {
      ImGui::SameLine();
      ImGui::TextColored({1, 0.75f, 0.3f, 1}, "this one too: Record takes it again");
    }
  }
  if (ImGui::Button(s.neutral_captured ? "Neutral face: captured (again)" : "Capture neutral face"))
    out.push_back(CaptureNeutral{});
  if (s.recording) {
    if (ImGui::Button("Stop", {120, 36})) out.push_back(StopRecording{});
    ImGui::SameLine();
    ImGui::TextColored({1, 0.3f, 0.3f, 1}, "REC %.1f s", s.recording_s);
  } else {
    if (ImGui::Button("Record", {120, 36})) out.push_back(StartRecording{});
    ImGui::SameLine();
    if (ImGui::Button("<")) out.push_back(SkipPrompt{-1});
    ImGui::SameLine();
    if (ImGui::Button(">")) out.push_back(SkipPrompt{1});
  }
  if (!s.recording_error.empty())
    ImGui::TextColored({1, 0.4f, 0.3f, 1}, "%s", s.recording_error.c_str());
  ImGui::Separator();
  ImGui::Text("Takes (%zu)", s.takes.size());
  if (ImGui::BeginTable(
          "takes", 4,
          ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp,
          {0, 260})) {
    ImGui::TableSetupColumn("take");
    ImGui::TableSetupColumn("status");
    ImGui::TableSetupColumn("frames");
    ImGui::TableSetupColumn("gaps");
    ImGui::TableHeadersRow();
    for (const auto& t : s.takes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%s%s", t.id.c_str(), t.tracked ? " (tracked)" : "");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s (repetition %d)", t.sentence.c_str(), t.repetition);
      ImGui::TableNextColumn();
      ImGui::Text("%s", t.status.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%lld / %lld", static_cast<long long>(t.frames[0]),
                  static_cast<long long>(t.frames[1]));
      ImGui::TableNextColumn();
      ImGui::Text("%lld miss, %lld audio", static_cast<long long>(t.missing),
                  static_cast<long long>(t.audio_gaps));
    }
    ImGui::EndTable();
  }
}

void draw_calibration(const PanelSnapshot& s, CalibrationForm& form,
                      std::vector<PanelCommand>& out) {
  if (!form.filled) {
    form.cols = s.board_cols;
    form.rows = s.board_rows;
    form.square_mm = static_cast<float>(s.board_square_mm);
    form.filled = true;
  }
  ImGui::TextWrapped(
      "Hold the chessboard in view of both cameras and capture pairs from different angles and "
      "distances (10 or more), then calibrate.");
  if (s.simulated) {
    bool held = s.chessboard_held;
    if (ImGui::Checkbox("The simulated operator holds up the board", &held))
      out.push_back(HoldUpChessboard{held});
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Markers the board covers are lost: place them again afterwards.");
    ImGui::PopStyleColor();
  }
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("x", &form.cols);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("inner corners", &form.rows);
  ImGui::SetNextItemWidth(90);
  ImGui::InputFloat("mm a square", &form.square_mm, 0, 0, "%.2f");
  form.cols = std::clamp(form.cols, 3, 40);
  form.rows = std::clamp(form.rows, 3, 40);
  form.square_mm = std::clamp(form.square_mm, 1.0f, 500.0f);
  if (ImGui::Button("Capture pair")) out.push_back(CaptureChessboardPair{form.cols, form.rows});
  ImGui::SameLine();
  ImGui::Text("%d pairs", s.chessboard_pairs);
  // One session job at a time: no calibrating while a take records.
  ImGui::BeginDisabled(s.chessboard_pairs < 3 || !s.job.empty());
  if (ImGui::Button("Calibrate"))
    out.push_back(RunCalibration{form.cols, form.rows, static_cast<double>(form.square_mm)});
  ImGui::EndDisabled();
  if (s.simulated) {
    ImGui::SameLine();
    if (ImGui::Button("Use the simulated rig's cameras")) out.push_back(UseSimulatedCalibration{});
  }
  if (!s.job.empty()) ImGui::TextColored({1, 0.85f, 0.4f, 1}, "working: %s", s.job.c_str());
  ImGui::TextWrapped("%s", s.calibration_summary.c_str());
}

// The takes to track, train on and evaluate, each ticked or not.
void choose_takes(const PanelSnapshot& s, Controls& controls, std::vector<PanelCommand>& out) {
  size_t chosen = 0;
  for (const auto& t : s.takes) chosen += t.chosen;
  ImGui::Text("Takes to use: %zu of %zu", chosen, s.takes.size());
  if (chosen < s.takes.size()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("use all")) {
      ChooseTakes all{{}, true};
      for (const auto& t : s.takes) all.ids.push_back(t.id);
      out.push_back(all);
    }
  }
  if (s.takes.empty()) {
    ImGui::TextDisabled("none recorded yet (Recording tab)");
    return;
  }
  if (ImGui::BeginTable(
          "chosen takes", 3,
          ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp,
          {0, 180})) {
    ImGui::TableSetupColumn("take");
    ImGui::TableSetupColumn("status");
    ImGui::TableSetupColumn("tracked");
    ImGui::TableHeadersRow();
    for (const auto& t : s.takes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool on = t.chosen;
      if (ImGui::Checkbox(t.id.c_str(), &on)) out.push_back(ChooseTakes{{t.id}, on});
      mark_control(controls, "take:" + t.id);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s (repetition %d)", t.sentence.c_str(), t.repetition);
      ImGui::TableNextColumn();
      ImGui::Text("%s", t.status.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%s", t.tracked ? "yes" : "");
    }
    ImGui::EndTable();
  }
}

void draw_model(const PanelSnapshot& s, Controls& controls, std::vector<PanelCommand>& out) {
  ImGui::TextWrapped("%s", s.model_summary.c_str());
  choose_takes(s, controls, out);
  const bool busy = !s.model_job.empty();
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("Track takes")) out.push_back(TrackTakes{});
  mark_control(controls, "Track takes");
  ImGui::SameLine();
  if (ImGui::Button("Train")) out.push_back(TrainModel{});
  mark_control(controls, "Train");
  ImGui::SameLine();
  if (ImGui::Button("Evaluate")) out.push_back(EvaluateModel{});
  mark_control(controls, "Evaluate");
  if (ImGui::Button("Use the built-in demo model")) out.push_back(UseDemoModel{});
  ImGui::EndDisabled();
  if (busy) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextColored({1, 0.85f, 0.4f, 1}, "%s: %s", s.model_job_stopping ? "stopping" : "working",
                       s.model_job.c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(s.model_job_stopping);
    if (ImGui::Button("Stop")) out.push_back(StopModelJob{});
    mark_control(controls, "stop model job");
    ImGui::EndDisabled();
  }
  if (!s.job_log.empty()) ImGui::TextWrapped("%s", s.job_log.c_str());
  if (!s.scores.empty()) {
    ImGui::Separator();
    ImGui::Text("Held-out repetitions (Table 2)");
    if (ImGui::BeginTable("scores", 5, ImGuiTableFlags_Borders)) {
      for (const char* heading : {"parameter", "eps", "rho", "causal eps", "causal rho"})
        ImGui::TableSetupColumn(heading);
      ImGui::TableHeadersRow();
      for (const auto& l : s.scores) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%s", l.name.c_str());
        for (const double v : {l.eps, l.rho, l.causal_eps, l.causal_rho}) {
          ImGui::TableNextColumn();
          ImGui::Text("%.4f", v);
        }
      }
      ImGui::EndTable();
    }
    for (int p = 0; p < 4; ++p) {
      if (s.plot_true[p].empty()) continue;
      // One scale for both curves.
      float lo = s.plot_true[p][0], hi = lo;
      for (float v : s.plot_true[p]) lo = std::min(lo, v), hi = std::max(hi, v);
      for (float v : s.plot_pred[p]) lo = std::min(lo, v), hi = std::max(hi, v);
      char label[16];
      std::snprintf(label, sizeof label, "v%d", p + 1);
      const ImVec2 at = ImGui::GetCursorScreenPos();
      ImGui::PlotLines(label, s.plot_true[p].data(), static_cast<int>(s.plot_true[p].size()), 0,
                       nullptr, lo, hi, {320, 55});
      ImGui::SetCursorScreenPos(at);
      ImGui::PushStyleColor(ImGuiCol_FrameBg, 0);
      ImGui::PushStyleColor(ImGuiCol_PlotLines, ImVec4(0.35f, 0.6f, 1, 1));
      ImGui::PlotLines("##pred", s.plot_pred[p].data(), static_cast<int>(s.plot_pred[p].size()), 0,
                       nullptr, lo, hi, {320, 55});
      ImGui::PopStyleColor(2);
    }
    ImGui::TextDisabled("white: tracked   blue: predicted (first held-out take)");
  }
}

}  // namespace speechface::ui::detail
