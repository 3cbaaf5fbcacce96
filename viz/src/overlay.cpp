#include "aimpc/viz/overlay.h"

#include <fmt/format.h>

namespace aimpc::viz {

FrameAnnotations annotations(const OverlayState& s) {
  FrameAnnotations a;
  const auto line = [&](const std::string& title, const std::string& value) {
    a.titles += title + "\n";
    a.values += value + "\n";
  };
  line("time", fmt::format("{:.2f} s (task {:.2f} s)", s.time, s.task_time));
  line("mode", s.safety.empty() || s.safety == "none" ? s.mode : s.mode + " - safety " + s.safety);
  line("tilt", fmt::format("{:.1f} deg", s.tilt_deg));
  if (s.door)
    line("door", fmt::format("desired {:.1f}  est. {:.1f}  true {:.1f} deg", s.door_desired_deg,
                             s.door_estimated_deg, s.door_true_deg));
  if (s.lift)
    line("height", fmt::format("reference {:.3f}  true {:.3f} m", s.height_reference, s.height));
  line("force", fmt::format("{:.1f} N", s.force.norm()));
  if (!s.note.empty()) line("", s.note);
  a.has_force = true;
  a.force_point = s.ee;
  a.force = s.force;
  return a;
}

}  // namespace aimpc::viz
