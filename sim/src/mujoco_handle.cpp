#include "aimpc/sim/mujoco_handle.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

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

namespace {

// A set, non-empty environment variable, or nullptr.
const char* environmentValue(const std::string& name) {
  if (name.empty()) return nullptr;
  const char* value = std::getenv(name.c_str());
  return value && *value ? value : nullptr;
}

std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path r = std::filesystem::canonical(p, ec);
  return ec ? p.lexically_normal() : r;
}

// The file of the loaded object that holds this code: libaimpc_sim.so, or the executable when
// linked statically (then glibc reports argv[0], skipped unless it is a path).
std::filesystem::path thisObjectFile() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&thisObjectFile), &info) == 0 || !info.dli_fname) return {};
  const std::string file = info.dli_fname;
  if (file.find('/') == std::string::npos) return {};
  return resolved(file);
}

}  // namespace

std::string findDataDirectory(const std::string& sub, const std::string& env_var) {
  if (const char* env = environmentValue(env_var)) return env;
  if (const char* data = environmentValue("AIMPC_DATA_DIR"))
    return (std::filesystem::path(data) / sub).string();

  // <prefix>/share/aimpc/<sub>: <prefix> is the folder above the library's (two above for a
  // multiarch lib/<triplet>), then the folder above the executable's.
  struct Candidate {
    std::filesystem::path dir;
    std::string from;
  };
  std::vector<Candidate> candidates;
  const auto add = [&](const std::filesystem::path& prefix, const std::string& from) {
    const std::filesystem::path dir = (prefix / "share" / "aimpc" / sub).lexically_normal();
    for (const Candidate& c : candidates)
      if (c.dir == dir) return;
    candidates.push_back({dir, from});
  };
  if (const std::filesystem::path lib = thisObjectFile(); !lib.empty()) {
    const std::filesystem::path libdir = lib.parent_path();
    add(libdir.parent_path(), lib.string());
    if (libdir.parent_path().filename().string().starts_with("lib"))
      add(libdir.parent_path().parent_path(), lib.string());
  }
  std::error_code ec;
  if (const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
      !ec && !exe.empty()) {
    const std::filesystem::path real = resolved(exe);
    add(real.parent_path().parent_path(), real.string());
  }

  std::string tried;
  for (const Candidate& c : candidates) {
    if (std::filesystem::is_directory(c.dir, ec)) return c.dir.string();
    tried += fmt::format("{}{} (from {})", tried.empty() ? "" : ", ", c.dir.string(), c.from);
  }
  const bool own_var = !env_var.empty();
  throw std::runtime_error(fmt::format(
      "aimpc: cannot find the shipped '{}' folder: {}$AIMPC_DATA_DIR {} unset and none of [{}] "
      "exists; set {}AIMPC_DATA_DIR to the share/aimpc folder of an aimpc install or build tree",
      sub, own_var ? "$" + env_var + " and " : "", own_var ? "are" : "is", tried,
      own_var ? env_var + " to the " + sub + " folder or " : ""));
}

std::string modelsDirectory() {
  return findDataDirectory("models", "AIMPC_MODELS_DIR");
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

int requireJoint(const mjModel* m, const std::string& name, int type) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (j < 0) throw MujocoError("truth model: joint '" + name + "' is missing");
  if (m->jnt_type[j] != type)
    throw MujocoError("truth model: joint '" + name + "' has the wrong type");
  return j;
}

}  // namespace aimpc::sim
