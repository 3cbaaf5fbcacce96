#include "paper_targets.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "aimpc/sim/statistics.h"

namespace aimpc::apps {
namespace {

using Cell = std::vector<RunMetrics>;
using Metric = double (*)(const RunMetrics&);

double doorRmse(const RunMetrics& r) {
  return r.door_rmse_deg;
}
double doorFinalAbs(const RunMetrics& r) {
  return std::abs(r.door_final_deg);
}
double doorMaxAngle(const RunMetrics& r) {
  return r.door_max_angle_deg;
}
double liftRmse(const RunMetrics& r) {
  return r.lift_rmse_m;
}
double liftFinalAbs(const RunMetrics& r) {
  return std::abs(r.lift_final_m);
}

double largest(const Cell& c, Metric m) {
  double w = -std::numeric_limits<double>::infinity();
  for (const RunMetrics& r : c)
    w = std::max(w, m(r));
  return w;
}
double smallest(const Cell& c, Metric m) {
  double w = std::numeric_limits<double>::infinity();
  for (const RunMetrics& r : c)
    w = std::min(w, m(r));
  return w;
}
double median(const Cell& c, Metric m) {
  std::vector<double> v;
  for (const RunMetrics& r : c)
    v.push_back(m(r));
  return sim::percentile(std::move(v), 0.5);
}
bool allSucceeded(const Cell& c) {
  return std::all_of(c.begin(), c.end(), [](const RunMetrics& r) { return r.succeeded; });
}

struct Lookup {
  const Cells& cells;
  const Cell* operator()(const std::string& v, const std::string& s, const std::string& c,
                         const std::string& p) const {
    const auto it = cells.find(cellKey(v, s, c, p));
    return it == cells.end() || it->second.empty() ? nullptr : &it->second;
  }
};

bool has(const std::vector<std::string>& v, const char* x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Our goals, on the shipped scenarios.
void ourGoals(const Lookup& find, const std::string& p, const std::vector<std::string>& scenarios,
              std::vector<Target>& out) {
  for (const auto& [door, limit] : {std::pair{"door_light", 1.5}, std::pair{"door_heavy", 2.5}}) {
    if (!has(scenarios, door)) continue;
    const Cell *mi = find("ours", door, "miac", p), *mr = find("ours", door, "mrac", p);
    if (!mi || !mr) continue;
    const double rmse = std::max(largest(*mi, doorRmse), largest(*mr, doorRmse));
    const double final_error = std::max(largest(*mi, doorFinalAbs), largest(*mr, doorFinalAbs));
    const bool ok = allSucceeded(*mi) && allSucceeded(*mr);
    out.push_back({fmt::format("{} {}: MIAC and MRAC RMSE < {:.1f} deg", door, p, limit),
                   ok && rmse < limit, fmt::format("worst {:.2f} deg", rmse)});
    out.push_back({fmt::format("{} {}: MIAC and MRAC |final error| < 1 deg", door, p),
                   ok && final_error < 1.0, fmt::format("worst {:.2f} deg", final_error)});
  }
  if (!has(scenarios, "lift")) return;
  const Cell *mi = find("ours", "lift", "miac", p), *mr = find("ours", "lift", "mrac", p);
  if (!mi || !mr) return;
  const double final_error = std::max(largest(*mi, liftFinalAbs), largest(*mr, liftFinalAbs));
  out.push_back({fmt::format("lift {}: MIAC and MRAC |final height error| < 1 cm", p),
                 allSucceeded(*mi) && allSucceeded(*mr) && final_error < 0.01,
                 fmt::format("worst {:.1f} mm", 1e3 * final_error)});
}

// The paper's ordering at the paper-like end-effector weight.
void paperOrdering(const Lookup& find, const std::string& p, std::vector<Target>& out) {
  for (const char* door : {"door_light", "door_heavy"}) {
    const Cell *pd = find("paper_like", door, "pd", p), *mi = find("paper_like", door, "miac", p),
               *mr = find("paper_like", door, "mrac", p);
    if (!pd || !mi || !mr) continue;
    const double rp = smallest(*pd, doorRmse);
    const double ra = std::max(largest(*mi, doorRmse), largest(*mr, doorRmse));
    out.push_back(
        {fmt::format("{} {} paper-like: PD RMSE >= 2x MIAC's and MRAC's, and >= 1 deg", door, p),
         allSucceeded(*pd) && rp >= 2.0 * ra && rp >= 1.0,
         fmt::format("PD best {:.2f}, adaptive worst {:.2f} deg", rp, ra)});
    if (std::string(door) == "door_heavy") {
      const double reached = largest(*pd, doorMaxAngle);
      out.push_back({fmt::format("door_heavy {} paper-like: PD short of 70 deg by >= 3 deg", p),
                     allSucceeded(*pd) && reached <= 67.0,
                     fmt::format("largest angle {:.2f} deg{}", reached,
                                 allSucceeded(*pd) ? "" : " (a PD run failed)")});
    }
  }
  const Cell *pd = find("paper_like", "lift", "pd", p), *mi = find("paper_like", "lift", "miac", p),
             *mr = find("paper_like", "lift", "mrac", p);
  if (!pd || !mi || !mr) return;
  const double fp = smallest(*pd, liftFinalAbs);
  const double fa = std::max(largest(*mi, liftFinalAbs), largest(*mr, liftFinalAbs));
  out.push_back(
      {fmt::format("lift {} paper-like: PD sags >= 1 cm, MIAC and MRAC < 1 cm", p),
       allSucceeded(*pd) && allSucceeded(*mi) && allSucceeded(*mr) && fp >= 0.01 && fa < 0.01,
       fmt::format("PD smallest {:.1f} mm, adaptive largest {:.1f} mm", 1e3 * fp, 1e3 * fa)});
}

}  // namespace

std::string cellKey(const std::string& variant, const std::string& scenario,
                    const std::string& controller, const std::string& profile) {
  return variant + "/" + scenario + "_" + controller + "_" + profile;
}

std::vector<Target> paperTargets(const Cells& cells, const std::vector<std::string>& profiles,
                                 const std::vector<std::string>& scenarios) {
  std::vector<Target> out;
  for (const char* variant : {"ours", "paper_like"}) {
    std::string bad;
    bool any = false;
    for (const auto& [key, cell] : cells) {
      if (key.rfind(std::string(variant) + "/", 0) != 0) continue;
      any = true;
      for (const RunMetrics& r : cell)
        if (!r.succeeded) bad += (bad.empty() ? "" : ", ") + key + " " + r.failure;
    }
    if (any)
      out.push_back({fmt::format("{}: no run falls or touches the frame",
                                 std::string(variant) == "ours" ? "ours" : "paper-like"),
                     bad.empty(), bad.empty() ? "all succeeded" : bad});
  }
  const Lookup find{cells};
  for (const std::string& p : profiles) {
    ourGoals(find, p, scenarios, out);
    paperOrdering(find, p, out);
  }
  for (const std::string& s : scenarios)
    for (const char* c : {"pd", "miac", "mrac"}) {
      const Cell *sim = find("ours", s, c, "sim"), *hw = find("ours", s, c, "hardware");
      if (!sim || !hw) continue;
      const bool door = s != "lift";
      const Metric m = door ? doorRmse : liftRmse;
      const double floor = door ? 0.1 : 0.001, a = median(*sim, m), b = largest(*hw, m);
      out.push_back(
          {fmt::format("{} {}: hardware RMSE <= 1.5x sim + {}", s, c, door ? "0.1 deg" : "1 mm"),
           allSucceeded(*hw) && b <= 1.5 * a + floor,
           fmt::format("sim {:.4g}, hardware worst {:.4g} (median {:.4g})", a, b, median(*hw, m))});
    }
  return out;
}

}  // namespace aimpc::apps
