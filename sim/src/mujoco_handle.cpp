#include "aimpc/sim/mujoco_handle.h"

#include <fmt/format.h>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#ifndef AIMPC_DEFAULT_MODELS_DIR
#error "AIMPC_DEFAULT_MODELS_DIR must be defined by the build"
#endif

namespace aimpc::sim {
namespace {

thread_local std::string g_last_warning;

void onError(const char* msg) {
  throw MujocoError(std::string("MuJoCo error: ") + msg);
}
void onWarning(const char* msg) {
  g_last_warning = msg;
}

const char* warningName(int i) {
  switch (i) {
    case mjWARN_INERTIA:
      return "mjWARN_INERTIA";
    case mjWARN_CONTACTFULL:
      return "mjWARN_CONTACTFULL";
    case mjWARN_CNSTRFULL:
      return "mjWARN_CNSTRFULL";
    case mjWARN_VGEOMFULL:
      return "mjWARN_VGEOMFULL";
    case mjWARN_BADQPOS:
      return "mjWARN_BADQPOS";
    case mjWARN_BADQVEL:
      return "mjWARN_BADQVEL";
    case mjWARN_BADQACC:
      return "mjWARN_BADQACC";
    case mjWARN_BADCTRL:
      return "mjWARN_BADCTRL";
    default:
      return "mjWARN_UNKNOWN";
  }
}

}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onError;
    mju_user_warning = onWarning;
  });
}

std::string lastMujocoWarning() {
  return g_last_warning;
}

MjModelPtr loadModel(const std::string& path) {
  installMujocoHandlers();
  if (!std::filesystem::is_regular_file(path))
    throw MujocoError(fmt::format("cannot load MJCF '{}': no such file", path));
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) throw MujocoError(fmt::format("cannot load MJCF '{}': {}", path, error));
  return MjModelPtr(m);
}

MjDataPtr makeData(const mjModel* model) {
  mjData* d = mj_makeData(model);
  if (!d) throw MujocoError("mj_makeData failed (out of memory?)");
  return MjDataPtr(d);
}

std::string modelsDirectory() {
  if (const char* env = std::getenv("AIMPC_MODELS_DIR"); env && *env) return env;
  return AIMPC_DEFAULT_MODELS_DIR;
}

std::string planningModelPath() {
  return modelsDirectory() + "/planning/ballbot.xml";
}
std::string truthModelPath() {
  return modelsDirectory() + "/truth/ballbot.xml";
}

std::string activeWarning(const mjData* data) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data->warning[i].number > 0)
      return fmt::format("{} (count {}, info {}, time {:.4f} s)", warningName(i),
                         data->warning[i].number, data->warning[i].lastinfo, data->time);
  }
  return "";
}

}  // namespace aimpc::sim
